//! Reading a proof file: UTF-8 and JSON first, then the string lengths (every number is a
//! string, and a huge one is refused before it is parsed), then the envelope (format,
//! version, kind), then the body, so that a wrong version is reported as such and not as a
//! field the reader does not know.

use super::types::{
    GraspVerdictProof, Proof, RegionsProof, FORMAT, KIND_GRASP_VERDICT, KIND_REGIONS,
    MAX_STRING_CHARS, VERSIONS_READ,
};
use serde_json::Value;
use std::fmt;

/// Why bytes are not a proof this build can read.
#[derive(Debug)]
pub enum ReadError {
    /// The bytes are not UTF-8 text; `offset` is the first byte that is not.
    NotUtf8 { offset: usize },
    /// Not a complete JSON document (for example a truncated file).
    NotJson(serde_json::Error),
    /// A string longer than [`MAX_STRING_CHARS`], at the JSON path `field`.
    TooLong { field: String, chars: usize },
    /// The `format` field is missing or is not [`FORMAT`].
    Format(String),
    /// The `version` field is missing or is not one of [`VERSIONS_READ`].
    Version(String),
    /// The `kind` field is missing or unknown.
    Kind(String),
    /// The document has the right envelope but a body that does not fit the format.
    Body(serde_json::Error),
    /// A field of one version in a file of another (forces in version 3, none in 2), at the
    /// JSON path `field`.
    WrongVersionField { field: String, detail: String },
}

/// "versions 2 and 3" (the versions read).
fn versions_read() -> String {
    let names: Vec<String> = VERSIONS_READ.iter().map(u64::to_string).collect();
    match names.split_last() {
        Some((last, [])) => format!("version {last}"),
        Some((last, rest)) => format!("versions {} and {last}", rest.join(", ")),
        None => "no version".to_string(),
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::NotUtf8 { offset } => {
                write!(f, "not UTF-8 text (byte {offset} is not valid UTF-8)")
            }
            ReadError::NotJson(e) => write!(f, "not a complete JSON document: {e}"),
            ReadError::TooLong { field, chars } => write!(
                f,
                "{field}: a string of {chars} characters; the limit is {MAX_STRING_CHARS}"
            ),
            ReadError::Format(found) => {
                write!(f, "format is {found}, expected \"{FORMAT}\"")
            }
            ReadError::Version(found) if found == "1" => write!(
                f,
                "version 1 is no longer read (it does not record the object's mesh format): \
                 this checker reads {}; rebuild the proof",
                versions_read()
            ),
            ReadError::Version(found) => write!(
                f,
                "unknown version {found}: this checker reads {}",
                versions_read()
            ),
            ReadError::Kind(found) => write!(
                f,
                "unknown kind {found}: expected \"{KIND_REGIONS}\" or \"{KIND_GRASP_VERDICT}\""
            ),
            ReadError::Body(e) => write!(f, "malformed proof: {e}"),
            ReadError::WrongVersionField { field, detail } => {
                write!(f, "malformed proof: {field}: {detail}")
            }
        }
    }
}

impl std::error::Error for ReadError {}

/// The first string in `value` longer than [`MAX_STRING_CHARS`] (keys included), as a
/// JSON path such as `regions[0].vertices[5].focus[1]`, with its length.
fn too_long(value: &Value, path: &mut String) -> Option<(String, usize)> {
    let here = |path: &str| {
        if path.is_empty() {
            "(top)".to_string()
        } else {
            path.to_string()
        }
    };
    match value {
        Value::String(s) if s.len() > MAX_STRING_CHARS => Some((here(path), s.len())),
        Value::Array(items) => items.iter().enumerate().find_map(|(i, item)| {
            let len = path.len();
            path.push_str(&format!("[{i}]"));
            let found = too_long(item, path);
            path.truncate(len);
            found
        }),
        Value::Object(map) => map.iter().find_map(|(key, item)| {
            if key.len() > MAX_STRING_CHARS {
                return Some((format!("{}(a key)", here(path)), key.len()));
            }
            let len = path.len();
            if !path.is_empty() {
                path.push('.');
            }
            path.push_str(key);
            let found = too_long(item, path);
            path.truncate(len);
            found
        }),
        _ => None,
    }
}

/// Parses a proof file's bytes.
pub fn read_proof(bytes: &[u8]) -> Result<Proof, ReadError> {
    let text = std::str::from_utf8(bytes).map_err(|e| ReadError::NotUtf8 {
        offset: e.valid_up_to(),
    })?;
    let value: Value = serde_json::from_str(text).map_err(ReadError::NotJson)?;
    if let Some((field, chars)) = too_long(&value, &mut String::new()) {
        return Err(ReadError::TooLong { field, chars });
    }
    let field = |name: &str| {
        value
            .get(name)
            .map_or_else(|| "missing".to_string(), Value::to_string)
    };
    if value.get("format").and_then(Value::as_str) != Some(FORMAT) {
        return Err(ReadError::Format(field("format")));
    }
    let version = value.get("version").and_then(Value::as_u64);
    if !version.is_some_and(|v| VERSIONS_READ.contains(&v)) {
        return Err(ReadError::Version(field("version")));
    }
    // The body is read from the text, not the value, so that errors give line and column.
    match value.get("kind").and_then(Value::as_str) {
        Some(KIND_REGIONS) => {
            let proof = serde_json::from_str::<RegionsProof>(text).map_err(ReadError::Body)?;
            if let Some(m) = proof.misplaced_forces() {
                let field = format!("regions[{}].vertices[{}]", m.region, m.vertex);
                return Err(ReadError::WrongVersionField {
                    field,
                    detail: m.detail,
                });
            }
            Ok(Proof::Regions(Box::new(proof)))
        }
        Some(KIND_GRASP_VERDICT) => serde_json::from_str::<GraspVerdictProof>(text)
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
        let other = br#"{"format": "something-else", "version": 2}"#;
        assert!(matches!(read_proof(other), Err(ReadError::Format(_))));
        let future = br#"{"format": "certify-grasp-proof", "version": 4, "kind": "regions"}"#;
        let err = read_proof(future).unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown version 4: this checker reads versions 2 and 3"
        );
        let old = br#"{"format": "certify-grasp-proof", "version": 1, "kind": "regions"}"#;
        let err = read_proof(old).unwrap_err();
        assert!(
            err.to_string().starts_with("version 1 is no longer read"),
            "{err}"
        );
        let kind = br#"{"format": "certify-grasp-proof", "version": 2, "kind": "x"}"#;
        assert!(matches!(read_proof(kind), Err(ReadError::Kind(_))));
        for version in [2, 3] {
            let body = format!(
                r#"{{"format": "certify-grasp-proof", "version": {version}, "kind": "regions"}}"#
            );
            assert!(matches!(
                read_proof(body.as_bytes()),
                Err(ReadError::Body(_))
            ));
        }
    }

    /// A region proof of `version` whose one region has the vertex certificates `vertices`
    /// (a JSON list); everything else is a placeholder the reader does not judge.
    fn with_vertices(version: u64, vertices: &str) -> String {
        format!(
            r#"{{"format": "certify-grasp-proof", "version": {version}, "kind": "regions",
              "object": {{"path": "x.off", "format": "off", "sha256": "",
                         "centre_of_mass": ["0", "0", "0"]}},
              "mu": "1", "m": 4, "faces": [],
              "regions": [{{"number": 1, "claim": "", "faces": [0, 1, 2, 3],
                "signs": [1, 1, 1, 1],
                "box": [{{"a": ["0", "0"], "b": ["0", "0"]}}, {{"a": ["0", "0"], "b": ["0", "0"]}},
                        {{"a": ["0", "0"], "b": ["0", "0"]}}, {{"a": ["0", "0"], "b": ["0", "0"]}}],
                "vertices": {vertices}}}]}}"#
        )
    }

    #[test]
    fn forces_are_read_in_version_2_only() {
        let zero = r#"["0", "0", "0"]"#;
        let focus = format!(r#"{{"focus": {zero}}}"#);
        let forces = format!(r#"{{"focus": {zero}, "forces": [{zero}, {zero}, {zero}, {zero}]}}"#);
        let read =
            |version, vertices: &str| read_proof(with_vertices(version, vertices).as_bytes());
        assert!(read(3, &format!("[{focus}, {focus}]")).is_ok());
        assert!(read(2, &format!("[{forces}, {forces}]")).is_ok());
        assert_eq!(
            read(3, &format!("[{focus}, {forces}]"))
                .unwrap_err()
                .to_string(),
            "malformed proof: regions[0].vertices[1]: version 3 records no forces (the checker \
             derives them from the focus point); remove them or declare version 2"
        );
        assert_eq!(
            read(2, &format!("[{forces}, {focus}]"))
                .unwrap_err()
                .to_string(),
            "malformed proof: regions[0].vertices[1]: version 2 records the forces at every \
             vertex; they are missing"
        );
    }

    #[test]
    fn non_utf8_and_overlong_strings_are_named() {
        let bytes = b"{\"format\": \"certify-grasp-proof\xff\"}";
        let err = read_proof(bytes).unwrap_err();
        // `{"format": "` is 12 bytes and `certify-grasp-proof` 19 more.
        assert_eq!(
            err.to_string(),
            "not UTF-8 text (byte 31 is not valid UTF-8)"
        );
        let long = "1".repeat(MAX_STRING_CHARS + 1);
        let text = format!(
            r#"{{"format": "certify-grasp-proof", "version": 2, "mu": "1", "regions": [{{"box": ["0", "{long}"]}}]}}"#
        );
        let err = read_proof(text.as_bytes()).unwrap_err();
        assert_eq!(
            err.to_string(),
            "regions[0].box[1]: a string of 10001 characters; the limit is 10000"
        );
        // At the limit the string passes this test (and fails later for other reasons).
        let text = text.replace(&long, &long[1..]);
        assert!(matches!(
            read_proof(text.as_bytes()),
            Err(ReadError::Kind(_))
        ));
    }
}
