//! Small adapters to the rest of the crate used by the planner's command-line front ends.

use crate::grasp::faces::build_object;
use crate::grasp::mesh::repair::repair;
use crate::grasp::mesh::{parse_mesh, read_mesh_bytes, Format, MeshError};
use crate::grasp::Object;
use sha2::{Digest, Sha256};
use std::path::Path;

/// Loads an object file (OFF, OBJ, PLY, STL).
pub fn load_object(path: &Path) -> Result<Object, Box<dyn std::error::Error>> {
    crate::grasp::faces::load_object(path).map_err(|e| with_repair_hint(path, e))
}

/// Loads an object file, read once, with its bytes.
pub fn load_object_and_bytes(path: &Path) -> Result<(Object, Vec<u8>), Box<dyn std::error::Error>> {
    crate::grasp::faces::load_object_and_bytes(path).map_err(|e| with_repair_hint(path, e))
}

/// A mesh error, followed by the `repair` command that fixes it where `repair` would
/// (the file read again and repaired in memory, the result read as `plan` reads it).
fn with_repair_hint(path: &Path, error: MeshError) -> Box<dyn std::error::Error> {
    use crate::grasp::mesh::MeshErrorKind::*;
    let repairable = matches!(
        error.kind.as_ref(),
        TooFewVertices { .. }
            | RepeatedVertex { .. }
            | Degenerate { .. }
            | OpenMesh { .. }
            | InconsistentWinding { .. }
            | NonManifoldEdge { .. }
    );
    let fixed = || -> Option<String> {
        let format = Format::of_path(path).ok()?;
        let bytes = read_mesh_bytes(path).ok()?;
        let repaired = repair(parse_mesh(format, &bytes).ok()?).ok()?;
        let summary = repaired.report.summary();
        (repaired.report.changed() && build_object(repaired.mesh).is_ok()).then_some(summary)
    };
    match repairable.then(fixed).flatten() {
        Some(summary) => {
            let out = path.with_extension("repaired.off");
            let command = crate::plan::interrupt::shell_words(
                [
                    "repair",
                    &path.to_string_lossy(),
                    "-o",
                    &out.to_string_lossy(),
                ]
                .map(str::to_string),
            );
            format!(
                "{error}; `certify-grasp {command}` fixes it exactly ({summary}; no vertex \
                 moves, every change reported)"
            )
            .into()
        }
        None => error.into(),
    }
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
