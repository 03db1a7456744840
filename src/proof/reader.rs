//! Reading a proof file: the envelope first (format, version, kind), then the body, so that
//! a wrong version is reported as such and not as a field the reader does not know.

use super::types::{
    GraspVerdictProof, Proof, RegionsProof, FORMAT, KIND_GRASP_VERDICT, KIND_REGIONS, VERSION,
};
use serde_json::Value;
use std::fmt;

/// Why bytes are not a proof this build can read.
#[derive(Debug)]
pub enum ReadError {
    /// Not a complete JSON document (for example a truncated file).
    NotJson(serde_json::Error),
    /// The `format` field is missing or is not [`FORMAT`].
    Format(String),
    /// The `version` field is missing or is not [`VERSION`].
    Version(String),
    /// The `kind` field is missing or unknown.
    Kind(String),
    /// The document has the right envelope but a body that does not fit the format.
    Body(serde_json::Error),
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotJson(e) => write!(f, "not a complete JSON document: {e}"),
            ReadError::Format(found) => {
                write!(f, "format is {found}, expected \"{FORMAT}\"")
            }
            ReadError::Version(found) => write!(
                f,
                "unknown version {found}: this checker reads version {VERSION}"
            ),
            ReadError::Kind(found) => write!(
                f,
                "unknown kind {found}: expected \"{KIND_REGIONS}\" or \"{KIND_GRASP_VERDICT}\""
            ),
            ReadError::Body(e) => write!(f, "malformed proof: {e}"),
        }
    }
}

impl std::error::Error for ReadError {}

/// Parses a proof file's bytes.
pub fn read_proof(bytes: &[u8]) -> Result<Proof, ReadError> {
    let value: Value = serde_json::from_slice(bytes).map_err(ReadError::NotJson)?;
    let field = |name: &str| {
        value
            .get(name)
            .map_or_else(|| "missing".to_string(), Value::to_string)
    };
    if value.get("format").and_then(Value::as_str) != Some(FORMAT) {
        return Err(ReadError::Format(field("format")));
    }
    if value.get("version").and_then(Value::as_u64) != Some(VERSION) {
        return Err(ReadError::Version(field("version")));
    }
    match value.get("kind").and_then(Value::as_str) {
        Some(KIND_REGIONS) => serde_json::from_value::<RegionsProof>(value)
            .map(|p| Proof::Regions(Box::new(p)))
            .map_err(ReadError::Body),
        Some(KIND_GRASP_VERDICT) => serde_json::from_value::<GraspVerdictProof>(value)
            .map(|p| Proof::GraspVerdict(Box::new(p)))
            .map_err(ReadError::Body),
        _ => Err(ReadError::Kind(field("kind"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn envelope_errors_are_told_apart() {
        let truncated = br#"{"format": "certify-grasp-proof", "vers"#;
        assert!(matches!(read_proof(truncated), Err(ReadError::NotJson(_))));
        let other = br#"{"format": "something-else", "version": 1}"#;
        assert!(matches!(read_proof(other), Err(ReadError::Format(_))));
        let future = br#"{"format": "certify-grasp-proof", "version": 2, "kind": "regions"}"#;
        let err = read_proof(future).unwrap_err();
        assert!(err.to_string().contains("unknown version 2"), "{err}");
        let kind = br#"{"format": "certify-grasp-proof", "version": 1, "kind": "x"}"#;
        assert!(matches!(read_proof(kind), Err(ReadError::Kind(_))));
        let body = br#"{"format": "certify-grasp-proof", "version": 1, "kind": "regions"}"#;
        assert!(matches!(read_proof(body), Err(ReadError::Body(_))));
    }
}
