//! Reading a proof file: UTF-8 and JSON first (checked without building anything), then
//! the string lengths (every number is a string, and a huge one is refused before it is
//! parsed), then the envelope (format, version, kind), then the body, so that a wrong
//! version is reported as such and not as a field the reader does not know.
//!
//! Nothing is built before its size is bounded: every list of the format has a limit
//! (256 vertex certificates, 4 directions, 64 pyramid edges, [`MAX_FACE_ITEMS`] points in
//! the face list, [`MAX_WRENCHES`] directions in a verdict) and is refused at the first item
//! beyond it, read as `IgnoredAny`. The regions, the one list a proof may hold any number
//! of, are streamed: [`read_proof_head`] reads the whole file once keeping everything but
//! the regions (each is parsed, checked for its version's fields and dropped), and
//! [`for_each_region`] reads it again handing over one region at a time, so a checker holds
//! one region, never all of them.

use super::types::{
    face_items, misplaced_forces_in, Budgeted, FaceRecord, GraspVerdictProof, MisplacedForces,
    ObjectRef, Proof, Rat, RegionRecord, RegionsHeader, FORMAT, KIND_GRASP_VERDICT, KIND_REGIONS,
    MAX_FACE_ITEMS, MAX_STRING_CHARS, VERSIONS_READ,
};
use serde::de::{self, DeserializeSeed, IgnoredAny, MapAccess, SeqAccess, Visitor};
use std::fmt;

#[cfg(doc)]
use super::types::MAX_WRENCHES;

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
    /// The document has the right envelope but a body that does not fit the format
    /// (including a list longer than its limit).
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

/// The byte length of the JSON string starting at `b[start] == '"'` once decoded, and the
/// index after its closing quote; `None` if it is not a well-formed string (the document
/// is valid JSON when this runs, so that does not happen).
fn json_string(b: &[u8], start: usize) -> Option<(usize, usize)> {
    let hex = |at: usize| -> Option<u32> {
        let digits = std::str::from_utf8(b.get(at..at + 4)?).ok()?;
        u32::from_str_radix(digits, 16).ok()
    };
    let (mut j, mut len) = (start + 1, 0usize);
    loop {
        match *b.get(j)? {
            b'"' => return Some((len, j + 1)),
            b'\\' => {
                if *b.get(j + 1)? == b'u' {
                    let unit = hex(j + 2)?;
                    let pair = (0xD800..0xDC00).contains(&unit)
                        && b.get(j + 6..j + 8) == Some(b"\\u".as_slice());
                    if pair {
                        len += 4;
                        j += 12;
                    } else {
                        len += char::from_u32(unit).map_or(3, char::len_utf8);
                        j += 6;
                    }
                } else {
                    len += 1;
                    j += 2;
                }
            }
            _ => {
                len += 1;
                j += 1;
            }
        }
    }
}

/// The first string of the (valid) JSON `text` longer than [`MAX_STRING_CHARS`] once
/// decoded, keys included, in document order, as a JSON path such as
/// `regions[0].vertices[5].focus[1]`, with its length. One pass over the bytes, keeping a
/// stack of the open lists (with the item number) and objects (with the current key).
fn too_long(text: &str) -> Option<(String, usize)> {
    enum Frame<'t> {
        List(usize),
        Object(&'t str),
    }
    let path = |stack: &[Frame]| {
        let mut out = String::new();
        for frame in stack {
            match frame {
                Frame::List(i) => out.push_str(&format!("[{i}]")),
                Frame::Object(key) => {
                    if !out.is_empty() {
                        out.push('.');
                    }
                    out.push_str(key);
                }
            }
        }
        out
    };
    let here = |p: String| if p.is_empty() { "(top)".to_string() } else { p };
    let b = text.as_bytes();
    let mut stack: Vec<Frame> = Vec::new();
    let mut expect_key = false;
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'"' => {
                let (len, end) = json_string(b, i)?;
                if expect_key {
                    if len > MAX_STRING_CHARS {
                        let outer = &stack[..stack.len().saturating_sub(1)];
                        return Some((format!("{}(a key)", here(path(outer))), len));
                    }
                    if let Some(Frame::Object(key)) = stack.last_mut() {
                        *key = text.get(i + 1..end - 1).unwrap_or("");
                    }
                    expect_key = false;
                } else if len > MAX_STRING_CHARS {
                    return Some((here(path(&stack)), len));
                }
                i = end;
                continue;
            }
            b'[' => {
                stack.push(Frame::List(0));
                expect_key = false;
            }
            b'{' => {
                stack.push(Frame::Object(""));
                expect_key = true;
            }
            b']' | b'}' => {
                stack.pop();
                expect_key = false;
            }
            b',' => match stack.last_mut() {
                Some(Frame::List(n)) => *n += 1,
                Some(Frame::Object(_)) => expect_key = true,
                None => {}
            },
            _ => {}
        }
        i += 1;
    }
    None
}

/// A top-level field's value as the envelope messages show it (JSON text for a scalar).
#[derive(Clone, Debug, PartialEq)]
enum Peek {
    Str(String),
    U64(u64),
    Other(String),
}

impl Peek {
    fn show(&self) -> String {
        match self {
            Peek::Str(s) => serde_json::to_string(s).unwrap_or_default(),
            Peek::U64(n) => n.to_string(),
            Peek::Other(s) => s.clone(),
        }
    }
}

impl<'de> de::Deserialize<'de> for Peek {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Peek, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Peek;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("any JSON value")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<Peek, E> {
                Ok(Peek::Str(s.to_string()))
            }
            fn visit_u64<E: de::Error>(self, n: u64) -> Result<Peek, E> {
                Ok(Peek::U64(n))
            }
            fn visit_i64<E: de::Error>(self, n: i64) -> Result<Peek, E> {
                Ok(Peek::Other(n.to_string()))
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Peek, E> {
                let shown =
                    serde_json::Number::from_f64(x).map_or("a number".into(), |n| n.to_string());
                Ok(Peek::Other(shown))
            }
            fn visit_bool<E: de::Error>(self, b: bool) -> Result<Peek, E> {
                Ok(Peek::Other(b.to_string()))
            }
            fn visit_unit<E: de::Error>(self) -> Result<Peek, E> {
                Ok(Peek::Other("null".into()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Peek, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(Peek::Other("a list".into()))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Peek, A::Error> {
                while map.next_entry::<IgnoredAny, IgnoredAny>()?.is_some() {}
                Ok(Peek::Other("an object".into()))
            }
        }
        d.deserialize_any(V)
    }
}

/// The envelope: the top-level `format`, `version` and `kind` (the last occurrence of each,
/// as a JSON object's value; everything else skipped unread). A document that is not an
/// object has none.
#[derive(Default)]
struct Envelope {
    format: Option<Peek>,
    version: Option<Peek>,
    kind: Option<Peek>,
}

impl<'de> de::Deserialize<'de> for Envelope {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Envelope, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Envelope;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a JSON document")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Envelope, A::Error> {
                let mut e = Envelope::default();
                while let Some(key) = map.next_key::<std::borrow::Cow<'de, str>>()? {
                    match key.as_ref() {
                        "format" => e.format = Some(map.next_value()?),
                        "version" => e.version = Some(map.next_value()?),
                        "kind" => e.kind = Some(map.next_value()?),
                        _ => {
                            map.next_value::<IgnoredAny>()?;
                        }
                    }
                }
                Ok(e)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Envelope, A::Error> {
                while seq.next_element::<IgnoredAny>()?.is_some() {}
                Ok(Envelope::default())
            }
            fn visit_str<E: de::Error>(self, _: &str) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
            fn visit_u64<E: de::Error>(self, _: u64) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
            fn visit_i64<E: de::Error>(self, _: i64) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
            fn visit_f64<E: de::Error>(self, _: f64) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
            fn visit_bool<E: de::Error>(self, _: bool) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
            fn visit_unit<E: de::Error>(self) -> Result<Envelope, E> {
                Ok(Envelope::default())
            }
        }
        d.deserialize_any(V)
    }
}

/// The kinds of proof the envelope names.
enum Kind {
    Regions { version: u64 },
    GraspVerdict,
}

/// UTF-8, complete JSON, string lengths and the envelope, in that order.
fn prelude(bytes: &[u8]) -> Result<(&str, Kind), ReadError> {
    let text = std::str::from_utf8(bytes).map_err(|e| ReadError::NotUtf8 {
        offset: e.valid_up_to(),
    })?;
    // Validates the whole document (syntax, nesting limit) and builds nothing.
    serde_json::from_str::<IgnoredAny>(text).map_err(ReadError::NotJson)?;
    if let Some((field, chars)) = too_long(text) {
        return Err(ReadError::TooLong { field, chars });
    }
    let envelope: Envelope = serde_json::from_str(text).map_err(ReadError::NotJson)?;
    let shown = |p: &Option<Peek>| p.as_ref().map_or_else(|| "missing".to_string(), Peek::show);
    if envelope.format != Some(Peek::Str(FORMAT.to_string())) {
        return Err(ReadError::Format(shown(&envelope.format)));
    }
    let version = match envelope.version {
        Some(Peek::U64(v)) if VERSIONS_READ.contains(&v) => v,
        ref other => return Err(ReadError::Version(shown(other))),
    };
    match &envelope.kind {
        Some(Peek::Str(k)) if k == KIND_REGIONS => Ok((text, Kind::Regions { version })),
        Some(Peek::Str(k)) if k == KIND_GRASP_VERDICT => Ok((text, Kind::GraspVerdict)),
        other => Err(ReadError::Kind(shown(other))),
    }
}

/// What happens to each region as the body is read.
trait RegionSink {
    /// Takes region `index`; `false` stops the reading (the caller knows why).
    fn region(&mut self, index: usize, region: RegionRecord) -> bool;
}

/// The message of the error that stops a reading on purpose (never shown).
const STOPPED: &str = "reading stopped by its caller";

/// The body of a region proof: every field typed, in any order, each at most once, none
/// unknown; the regions handed to the sink one at a time as they are parsed.
struct Body<'s, S> {
    sink: &'s mut S,
    /// Whether to build the fields other than the regions (a second reading of bytes
    /// already read skips them, so the face list is not held twice).
    header: bool,
}

const FIELDS: &[&str] = &[
    "format", "version", "kind", "object", "mu", "m", "faces", "regions",
];

impl<'de, S: RegionSink> DeserializeSeed<'de> for Body<'_, S> {
    type Value = Option<RegionsHeader>;

    fn deserialize<D: de::Deserializer<'de>>(
        self,
        d: D,
    ) -> Result<Option<RegionsHeader>, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de, S: RegionSink> Visitor<'de> for Body<'_, S> {
    type Value = Option<RegionsHeader>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a region proof")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Option<RegionsHeader>, A::Error> {
        fn once<T, E: de::Error>(slot: &Option<T>, name: &'static str) -> Result<(), E> {
            match slot {
                Some(_) => Err(E::duplicate_field(name)),
                None => Ok(()),
            }
        }
        let mut format: Option<String> = None;
        let mut version: Option<u64> = None;
        let mut kind: Option<String> = None;
        let mut object: Option<ObjectRef> = None;
        let mut mu: Option<Rat> = None;
        let mut m: Option<usize> = None;
        let mut faces: Option<Vec<FaceRecord>> = None;
        let mut regions: Option<()> = None;
        while let Some(key) = map.next_key::<std::borrow::Cow<'de, str>>()? {
            if !self.header && key != "regions" {
                map.next_value::<IgnoredAny>()?;
                continue;
            }
            match key.as_ref() {
                "format" => {
                    once(&format, "format")?;
                    format = Some(map.next_value()?);
                }
                "version" => {
                    once(&version, "version")?;
                    version = Some(map.next_value()?);
                }
                "kind" => {
                    once(&kind, "kind")?;
                    kind = Some(map.next_value()?);
                }
                "object" => {
                    once(&object, "object")?;
                    object = Some(map.next_value()?);
                }
                "mu" => {
                    once(&mu, "mu")?;
                    mu = Some(map.next_value()?);
                }
                "m" => {
                    once(&m, "m")?;
                    m = Some(map.next_value()?);
                }
                "faces" => {
                    once(&faces, "faces")?;
                    faces = Some(map.next_value_seed(Budgeted {
                        budget: MAX_FACE_ITEMS,
                        what: "face records (points and source polygons)",
                        cost: face_items,
                    })?);
                }
                "regions" => {
                    once(&regions, "regions")?;
                    map.next_value_seed(Regions {
                        sink: &mut *self.sink,
                    })?;
                    regions = Some(());
                }
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        regions.ok_or_else(|| de::Error::missing_field("regions"))?;
        if !self.header {
            return Ok(None);
        }
        Ok(Some(RegionsHeader {
            format: format.ok_or_else(|| de::Error::missing_field("format"))?,
            version: version.ok_or_else(|| de::Error::missing_field("version"))?,
            kind: kind.ok_or_else(|| de::Error::missing_field("kind"))?,
            object: object.ok_or_else(|| de::Error::missing_field("object"))?,
            mu: mu.ok_or_else(|| de::Error::missing_field("mu"))?,
            m: m.ok_or_else(|| de::Error::missing_field("m"))?,
            faces: faces.ok_or_else(|| de::Error::missing_field("faces"))?,
        }))
    }
}

/// The `regions` list, streamed into the sink.
struct Regions<'s, S> {
    sink: &'s mut S,
}

impl<'de, S: RegionSink> DeserializeSeed<'de> for Regions<'_, S> {
    type Value = ();

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, S: RegionSink> Visitor<'de> for Regions<'_, S> {
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a list of regions")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let mut index = 0;
        while let Some(region) = seq.next_element::<RegionRecord>()? {
            if !self.sink.region(index, region) {
                return Err(de::Error::custom(STOPPED));
            }
            index += 1;
        }
        Ok(())
    }
}

/// Reads a region proof's body with `sink`, building the header if `header`; `Ok(None)` if
/// the sink stopped it or the header was not built.
fn read_body<S: RegionSink>(
    text: &str,
    sink: &mut S,
    header: bool,
    stopped: impl Fn(&S) -> bool,
) -> Result<Option<RegionsHeader>, ReadError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let read = Body {
        sink: &mut *sink,
        header,
    }
    .deserialize(&mut de)
    .and_then(|header| de.end().map(|()| header));
    match read {
        Ok(header) => Ok(header),
        Err(_) if stopped(sink) => Ok(None),
        Err(e) => Err(ReadError::Body(e)),
    }
}

/// Keeps each region (for [`read_proof`]), noting the first with fields of another version.
struct Collect {
    version: u64,
    regions: Vec<RegionRecord>,
    misplaced: Option<MisplacedForces>,
}

impl RegionSink for Collect {
    fn region(&mut self, index: usize, region: RegionRecord) -> bool {
        if self.misplaced.is_none() {
            self.misplaced = misplaced_forces_in(self.version, index, &region);
        }
        self.regions.push(region);
        true
    }
}

/// Keeps each region's number only (for [`read_proof_head`]).
struct Numbers {
    version: u64,
    numbers: Vec<usize>,
    misplaced: Option<MisplacedForces>,
}

impl RegionSink for Numbers {
    fn region(&mut self, index: usize, region: RegionRecord) -> bool {
        if self.misplaced.is_none() {
            self.misplaced = misplaced_forces_in(self.version, index, &region);
        }
        self.numbers.push(region.number);
        true
    }
}

fn misplaced_error(m: MisplacedForces) -> ReadError {
    ReadError::WrongVersionField {
        field: format!("regions[{}].vertices[{}]", m.region, m.vertex),
        detail: m.detail,
    }
}

/// Parses a proof file's bytes, every region in memory.
pub fn read_proof(bytes: &[u8]) -> Result<Proof, ReadError> {
    let (text, kind) = prelude(bytes)?;
    match kind {
        Kind::Regions { version } => {
            let mut sink = Collect {
                version,
                regions: Vec::new(),
                misplaced: None,
            };
            let header = read_body(text, &mut sink, true, |_| false)?;
            if let Some(m) = sink.misplaced {
                return Err(misplaced_error(m));
            }
            let header = header.ok_or_else(|| ReadError::Kind("stopped".into()))?;
            Ok(Proof::Regions(Box::new(header.with_regions(sink.regions))))
        }
        Kind::GraspVerdict => serde_json::from_str::<GraspVerdictProof>(text)
            .map(|p| Proof::GraspVerdict(Box::new(p)))
            .map_err(ReadError::Body),
    }
}

/// A proof file read in full but for its regions.
#[derive(Debug)]
pub enum ProofHead {
    /// A region proof: everything but the regions, and the regions' numbers in file order.
    Regions {
        header: Box<RegionsHeader>,
        numbers: Vec<usize>,
    },
    GraspVerdict(Box<GraspVerdictProof>),
}

/// Reads and validates a whole proof file as [`read_proof`] does (the same errors), keeping
/// of the regions only their numbers: memory for one region at a time.
pub fn read_proof_head(bytes: &[u8]) -> Result<ProofHead, ReadError> {
    let (text, kind) = prelude(bytes)?;
    match kind {
        Kind::Regions { version } => {
            let mut sink = Numbers {
                version,
                numbers: Vec::new(),
                misplaced: None,
            };
            let header = read_body(text, &mut sink, true, |_| false)?;
            if let Some(m) = sink.misplaced {
                return Err(misplaced_error(m));
            }
            let header = header.ok_or_else(|| ReadError::Kind("stopped".into()))?;
            Ok(ProofHead::Regions {
                header: Box::new(header),
                numbers: sink.numbers,
            })
        }
        Kind::GraspVerdict => serde_json::from_str::<GraspVerdictProof>(text)
            .map(|p| ProofHead::GraspVerdict(Box::new(p)))
            .map_err(ReadError::Body),
    }
}

/// Hands the regions of a region proof to `each` one at a time, in file order, each
/// dropped after it; stops early when `each` returns `false`. Meant for bytes that
/// [`read_proof_head`] accepted: the regions are read the same way (and so fail the same
/// way), but the other fields are skipped unbuilt and the misplaced-field checks of the
/// regions are not repeated, so bytes not accepted by [`read_proof_head`] first are not
/// validated by this alone.
pub fn for_each_region(
    bytes: &[u8],
    each: impl FnMut(usize, RegionRecord) -> bool,
) -> Result<(), ReadError> {
    struct Each<F> {
        each: F,
        stopped: bool,
    }
    impl<F: FnMut(usize, RegionRecord) -> bool> RegionSink for Each<F> {
        fn region(&mut self, index: usize, region: RegionRecord) -> bool {
            self.stopped = !(self.each)(index, region);
            !self.stopped
        }
    }
    let text = std::str::from_utf8(bytes).map_err(|e| ReadError::NotUtf8 {
        offset: e.valid_up_to(),
    })?;
    let mut sink = Each {
        each,
        stopped: false,
    };
    read_body(text, &mut sink, false, |s| s.stopped).map(|_| ())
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
        // Not an object, and values that are no strings or numbers.
        assert_eq!(
            read_proof(b"[1, 2]").unwrap_err().to_string(),
            "format is missing, expected \"certify-grasp-proof\""
        );
        let text = br#"{"format": "certify-grasp-proof", "version": "3", "kind": "regions"}"#;
        assert_eq!(
            read_proof(text).unwrap_err().to_string(),
            "unknown version \"3\": this checker reads versions 2 and 3"
        );
        let text = br#"{"format": ["certify-grasp-proof"]}"#;
        assert_eq!(
            read_proof(text).unwrap_err().to_string(),
            "format is a list, expected \"certify-grasp-proof\""
        );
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
        let head = read_proof_head(with_vertices(3, &format!("[{focus}, {forces}]")).as_bytes());
        assert!(matches!(head, Err(ReadError::WrongVersionField { .. })));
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

    #[test]
    fn string_lengths_are_counted_decoded_and_paths_follow_the_document() {
        // An escape is one character: 10,000 decoded characters written as 10,006 bytes.
        let at_limit = format!("\\u0031{}", "1".repeat(MAX_STRING_CHARS - 1));
        assert_eq!(too_long(&format!(r#"["{at_limit}"]"#)), None);
        let over = format!("\\u0031{}", "1".repeat(MAX_STRING_CHARS));
        assert_eq!(
            too_long(&format!(r#"{{"a": [{{}}, 1, {{"b": ["x", "{over}"]}}]}}"#)),
            Some(("a[2].b[1]".to_string(), MAX_STRING_CHARS + 1))
        );
        // A surrogate pair is four bytes, other escapes one, non-ASCII its UTF-8 bytes.
        assert_eq!(json_string(br#""\ud83d\ude00\n""#, 0), Some((5, 16)));
        assert_eq!(json_string("\"é\"".as_bytes(), 0), Some((2, 4)));
        let key = "k".repeat(MAX_STRING_CHARS + 1);
        assert_eq!(
            too_long(&format!(r#"{{"x": {{"{key}": 1}}}}"#)),
            Some(("x(a key)".to_string(), MAX_STRING_CHARS + 1))
        );
        assert_eq!(
            too_long(&format!(r#"{{"{key}": 1}}"#)),
            Some(("(top)(a key)".to_string(), MAX_STRING_CHARS + 1))
        );
    }
}
