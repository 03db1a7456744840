//! Small adapters to the rest of the crate used by the planner's command-line front ends.

use crate::grasp::Object;
use sha2::{Digest, Sha256};
use std::path::Path;

/// Loads an object file (OFF, OBJ, PLY, STL).
pub fn load_object(path: &Path) -> Result<Object, Box<dyn std::error::Error>> {
    Ok(crate::grasp::faces::load_object(path)?)
}

/// Loads an object file, read once, with its bytes.
pub fn load_object_and_bytes(path: &Path) -> Result<(Object, Vec<u8>), Box<dyn std::error::Error>> {
    Ok(crate::grasp::faces::load_object_and_bytes(path)?)
}

/// SHA-256 of `bytes`, lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn sha256_of_abc() {
        // FIPS 180-2 test vector.
        assert_eq!(
            super::sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
