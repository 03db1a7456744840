//! The input files a user or a foreign tool writes (docs/FORMATS.md): contact files, claims
//! files about grasps, and claims files about regions. Each is a typed serde record with
//! `deny_unknown_fields`, read from JSON text (the command line) or from a JSON value (the
//! Python bindings), then turned into the library's types. Numbers are exact ([`Exact`]).
//!
//! The module sits above `grasp` and `regions` (a region claim becomes a
//! `regions::claim::BoxClaim`), so it is a top-level module rather than part of either.
//!
//! Errors name the file and the place in it as a JSON path (`grasps[3].contacts[1].point[2]`),
//! with the line and column when the input was text.

/// `impl Deserialize` for a record whose derived deserializer is `#[serde(remote = "Self")]`,
/// accepting a JSON object only (serde's derive also takes a list of the fields in order,
/// which would read `[[0, 0, 0], [1, 0, 0]]` as a contact).
macro_rules! json_object {
    ($record:ident, $what:literal) => {
        impl<'de> serde::Deserialize<'de> for $record {
            fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<$record, D::Error> {
                struct Fields;
                impl<'de> serde::de::Visitor<'de> for Fields {
                    type Value = $record;
                    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                        f.write_str($what)
                    }
                    fn visit_map<A: serde::de::MapAccess<'de>>(
                        self,
                        map: A,
                    ) -> Result<$record, A::Error> {
                        $record::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    }
                }
                d.deserialize_map(Fields)
            }
        }
    };
}

pub mod claims;
pub mod contacts;
pub mod exact;
pub mod quality_claims;
pub mod region_claims;

pub use exact::{Count, Exact};

use serde::de::DeserializeOwned;
use serde_json::error::Category;
use std::fmt;
use std::path::{Path, PathBuf};

/// What is wrong with an input file: the file, the place in it, and the message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormatError {
    pub file: Option<PathBuf>,
    /// A JSON path (`regions[0].box[1].a[0]`), empty for the whole file.
    pub place: String,
    pub message: String,
}

impl FormatError {
    pub fn new(message: impl Into<String>) -> FormatError {
        FormatError {
            file: None,
            place: String::new(),
            message: message.into(),
        }
    }

    /// An error at `place` (a field name or a JSON path).
    pub fn at(place: impl Into<String>, message: impl Into<String>) -> FormatError {
        FormatError::new(message).within(&place.into())
    }

    /// The same error, its place taken as relative to `outer` (`contacts[2]` + `normal` is
    /// `contacts[2].normal`).
    pub fn within(mut self, outer: &str) -> FormatError {
        self.place = match (outer.is_empty(), self.place.is_empty()) {
            (true, _) => self.place,
            (false, true) => outer.to_string(),
            (false, false) if self.place.starts_with('[') => format!("{outer}{}", self.place),
            (false, false) => format!("{outer}.{}", self.place),
        };
        self
    }

    /// The same error, located in `file`.
    pub fn in_file(mut self, file: &Path) -> FormatError {
        self.file = Some(file.to_path_buf());
        self
    }
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}: ", crate::io::shown(file))?;
        }
        if !self.place.is_empty() {
            write!(f, "{}: ", self.place)?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for FormatError {}

/// Reads an input file as text through [`crate::io`]: a regular file (a FIFO or a device
/// is refused before it is opened) of at most [`crate::io::JSON_CAP`] bytes, UTF-8.
pub fn read_text(path: &Path) -> Result<String, FormatError> {
    // The reading error's kind only: `in_file` adds the path, which the whole error has too.
    crate::io::read_text(path, crate::io::JSON_CAP)
        .map_err(|e| FormatError::new(e.kind.to_string()).in_file(path))
}

/// A typed record from JSON text; the error has the JSON path, line and column.
pub fn from_text<T: DeserializeOwned>(text: &str) -> Result<T, FormatError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut de).map_err(path_error)?;
    de.end()
        .map_err(|e| FormatError::new(format!("malformed JSON: {e}")))?;
    Ok(value)
}

/// A typed record from a JSON value (the Python bindings build one); the error has the
/// JSON path.
pub fn from_value<T: DeserializeOwned>(value: serde_json::Value) -> Result<T, FormatError> {
    serde_path_to_error::deserialize(value).map_err(path_error)
}

fn path_error(e: serde_path_to_error::Error<serde_json::Error>) -> FormatError {
    let path = e.path().to_string();
    let inner = e.into_inner();
    match inner.classify() {
        Category::Data => {
            let place = if path == "." { String::new() } else { path };
            FormatError {
                file: None,
                place,
                message: inner.to_string(),
            }
        }
        Category::Io | Category::Syntax | Category::Eof => {
            FormatError::new(format!("malformed JSON: {inner}"))
        }
    }
}

/// The directory relative paths in `file` start from.
pub fn base_dir(file: &Path) -> &Path {
    file.parent().unwrap_or(Path::new(""))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn places_compose_as_json_paths() {
        let e = FormatError::at("normal", "zero").within("contacts[2]");
        assert_eq!(e.place, "contacts[2].normal");
        let e = FormatError::at("[1]", "bad").within("point");
        assert_eq!(e.place, "point[1]");
        let e = FormatError::new("bad")
            .within("mu")
            .in_file(Path::new("f.json"));
        assert_eq!(e.to_string(), "f.json: mu: bad");
    }

    #[test]
    fn an_unreadable_file_is_named_once() {
        let path = Path::new("/nonexistent/claims.json");
        let message = read_text(path).unwrap_err().to_string();
        assert!(
            message.starts_with("/nonexistent/claims.json: cannot read: "),
            "{message}"
        );
        assert_eq!(message.matches("claims.json").count(), 1, "{message}");
    }

    #[test]
    fn syntax_errors_are_malformed_json_and_data_errors_have_a_path() {
        #[derive(serde::Deserialize, Debug)]
        #[serde(deny_unknown_fields)]
        struct R {
            #[allow(dead_code)]
            xs: Vec<Exact>,
        }
        let e = from_text::<R>("{\"xs\": [").unwrap_err();
        assert!(e.message.starts_with("malformed JSON"), "{e}");
        let e = from_text::<R>("{\"xs\": [\"1\"]} x").unwrap_err();
        assert!(e.message.starts_with("malformed JSON"), "{e}");
        let e = from_text::<R>("{\"xs\": [\"1\", \"z\"]}").unwrap_err();
        assert_eq!(e.place, "xs[1]");
        assert!(e.message.contains("'z' is not a number"), "{e}");
        assert!(e.message.contains("line 1 column"), "{e}");
        let e = from_text::<R>("{\"xs\": [], \"y\": 1}").unwrap_err();
        assert!(e.message.starts_with("unknown field `y`"), "{e}");
    }
}
