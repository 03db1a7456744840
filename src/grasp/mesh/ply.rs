//! PLY reader: ASCII, binary little endian and binary big endian.
//!
//! ```text
//! ply
//! format ascii 1.0            (or binary_little_endian 1.0, binary_big_endian 1.0)
//! comment ...                 (comment and obj_info lines anywhere in the header)
//! element vertex 8
//! property float x            (x, y, z of any scalar type; other properties skipped)
//! property float y
//! property float z
//! element face 6
//! property list uchar int vertex_indices   (or vertex_index; integer count and index types)
//! end_header
//! ```
//!
//! Scalar types: `char uchar short ushort int uint float double` and their sized names
//! `int8 uint8 int16 uint16 int32 uint32 float32 float64`. Elements other than `vertex` and
//! `face` are read past by their declared types and counts. Coordinates are exact: ASCII
//! numbers as every reader reads them (integers, decimals, exponents, `p/q`), binary floats
//! as the dyadic rationals they are. ASCII data holds one element per line (blank lines are
//! skipped); binary data has exactly the bytes the header declares. Anything else (an unknown
//! header line or type, a missing or repeated property, a value out of its type's range, a
//! non-finite coordinate, bytes or lines after the last element) is an error naming the line
//! (ASCII) or byte (binary) and the element.

use super::{
    malformed, too_many, MeshError, MeshErrorKind, Origin, PolygonRef, RawMesh, MAX_POLYGONS,
    MAX_VERTICES,
};
use crate::linalg::Vec3;
use crate::num::Q;

/// A PLY scalar type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn named(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> u64 {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }

    fn is_integer(self) -> bool {
        !matches!(self, Scalar::F32 | Scalar::F64)
    }

    /// The range of an integer type.
    fn range(self) -> (i64, i64) {
        match self {
            Scalar::I8 => (i8::MIN.into(), i8::MAX.into()),
            Scalar::U8 => (0, u8::MAX.into()),
            Scalar::I16 => (i16::MIN.into(), i16::MAX.into()),
            Scalar::U16 => (0, u16::MAX.into()),
            Scalar::I32 => (i32::MIN.into(), i32::MAX.into()),
            Scalar::U32 => (0, u32::MAX.into()),
            Scalar::F32 | Scalar::F64 => (i64::MIN, i64::MAX),
        }
    }
}

/// A property: a scalar, or a list with an integer count type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Scalar(Scalar),
    List { count: Scalar, item: Scalar },
}

#[derive(Clone, Debug)]
struct Property {
    name: String,
    kind: Kind,
}

#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: u64,
    properties: Vec<Property>,
    /// The header line that declared it.
    line: usize,
}

impl Element {
    /// The fewest bytes one binary instance takes (lists empty).
    fn min_size(&self) -> u64 {
        self.properties
            .iter()
            .map(|p| match p.kind {
                Kind::Scalar(s) => s.size(),
                Kind::List { count, .. } => count.size(),
            })
            .sum()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Encoding {
    Ascii,
    Little,
    Big,
}

struct Header {
    encoding: Encoding,
    elements: Vec<Element>,
    /// Where the data starts.
    body: usize,
    /// The number of header lines.
    lines: usize,
}

/// Parses PLY bytes.
pub fn parse(bytes: &[u8]) -> Result<RawMesh, MeshError> {
    let header = parse_header(bytes)?;
    let layout = Layout::of(&header.elements)?;
    let body = &bytes[header.body..];
    match header.encoding {
        Encoding::Ascii => {
            let text = std::str::from_utf8(body).map_err(|e| {
                let line = header.lines
                    + 1
                    + body[..e.valid_up_to()]
                        .iter()
                        .filter(|&&b| b == b'\n')
                        .count();
                malformed(line, "not UTF-8 text")
            })?;
            let mut source = Ascii::new(text, header.lines);
            read_elements(&header.elements, &layout, &mut source)
        }
        Encoding::Little | Encoding::Big => {
            let mut source = Binary {
                bytes,
                at: header.body,
                big_endian: header.encoding == Encoding::Big,
                context: String::new(),
            };
            read_elements(&header.elements, &layout, &mut source)
        }
    }
}

/// The header, up to and including its `end_header` line.
fn parse_header(bytes: &[u8]) -> Result<Header, MeshError> {
    let mut at = 0;
    let mut line = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let Some(length) = bytes[at..].iter().position(|&b| b == b'\n') else {
            return Err(malformed(
                line.max(1),
                "the header ends without an 'end_header' line",
            ));
        };
        line += 1;
        let raw = &bytes[at..at + length];
        at += length + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let text = std::str::from_utf8(raw)
            .ok()
            .filter(|t| t.is_ascii())
            .ok_or_else(|| malformed(line, "a header line is not ASCII text"))?;
        let tokens: Vec<&str> = text.split_whitespace().collect();
        if line == 1 {
            if text != "ply" {
                return Err(malformed(1, "expected 'ply' (a PLY file starts with it)"));
            }
            continue;
        }
        match tokens.first().copied() {
            Some("comment") | Some("obj_info") => {}
            Some("format") => {
                if encoding.is_some() {
                    return Err(malformed(line, "a second 'format' line"));
                }
                encoding =
                    Some(match tokens[1..] {
                        ["ascii", "1.0"] => Encoding::Ascii,
                        ["binary_little_endian", "1.0"] => Encoding::Little,
                        ["binary_big_endian", "1.0"] => Encoding::Big,
                        _ => return Err(malformed(
                            line,
                            "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'",
                        )),
                    });
            }
            Some("element") => {
                let [name, count] = tokens[1..] else {
                    return Err(malformed(line, "expected 'element NAME COUNT'"));
                };
                let count: u64 = count
                    .parse()
                    .map_err(|_| malformed(line, format!("'{count}' is not an element count")))?;
                if elements.iter().any(|e| e.name == name) {
                    return Err(malformed(line, format!("element '{name}' declared twice")));
                }
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                    line,
                });
            }
            Some("property") => {
                let element = elements.last_mut().ok_or_else(|| {
                    malformed(line, "a 'property' line before any 'element' line")
                })?;
                let property = parse_property(&tokens[1..], line)?;
                if element.properties.iter().any(|p| p.name == property.name) {
                    return Err(malformed(
                        line,
                        format!(
                            "property '{}' of element '{}' declared twice",
                            property.name, element.name
                        ),
                    ));
                }
                element.properties.push(property);
            }
            Some("end_header") if tokens.len() == 1 => break,
            _ => {
                return Err(malformed(
                    line,
                    format!("unknown header line '{}'", text.trim()),
                ))
            }
        }
    }
    let encoding = encoding.ok_or_else(|| malformed(line, "the header has no 'format' line"))?;
    if let Some(empty) = elements.iter().find(|e| e.properties.is_empty()) {
        return Err(malformed(
            empty.line,
            format!("element '{}' has no properties", empty.name),
        ));
    }
    Ok(Header {
        encoding,
        elements,
        body: at,
        lines: line,
    })
}

/// `TYPE NAME` or `list COUNT_TYPE ITEM_TYPE NAME`.
fn parse_property(tokens: &[&str], line: usize) -> Result<Property, MeshError> {
    let scalar = |name: &str| {
        Scalar::named(name).ok_or_else(|| malformed(line, format!("unknown PLY type '{name}'")))
    };
    let (kind, name) = match tokens {
        ["list", count, item, name] => {
            let count = scalar(count)?;
            if !count.is_integer() {
                return Err(malformed(
                    line,
                    "a list's count type must be an integer type",
                ));
            }
            (
                Kind::List {
                    count,
                    item: scalar(item)?,
                },
                name,
            )
        }
        [ty, name] if *ty != "list" => (Kind::Scalar(scalar(ty)?), name),
        _ => {
            return Err(malformed(
                line,
                "expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'",
            ))
        }
    };
    Ok(Property {
        name: name.to_string(),
        kind,
    })
}

/// What each property is for: the positions of the vertex and face elements, and of the
/// properties they are read from.
struct Layout {
    vertex: usize,
    /// The positions of x, y, z among the vertex properties.
    xyz: [usize; 3],
    face: usize,
    /// The position of the vertex index list among the face properties.
    indices: usize,
}

impl Layout {
    fn of(elements: &[Element]) -> Result<Layout, MeshError> {
        let last_line = elements.last().map_or(1, |e| e.line);
        let find = |name: &str| {
            elements
                .iter()
                .position(|e| e.name == name)
                .ok_or_else(|| malformed(last_line, format!("no 'element {name}' in the header")))
        };
        let vertex = find("vertex")?;
        let element = &elements[vertex];
        let mut xyz = [0; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let at = element
                .properties
                .iter()
                .position(|p| p.name == *axis)
                .ok_or_else(|| {
                    malformed(
                        element.line,
                        format!("element 'vertex' has no property '{axis}'"),
                    )
                })?;
            if !matches!(element.properties[at].kind, Kind::Scalar(_)) {
                return Err(malformed(
                    element.line,
                    format!("vertex property '{axis}' is a list, not a number"),
                ));
            }
            xyz[k] = at;
        }
        let face = find("face")?;
        for (at, limit, what) in [
            (vertex, MAX_VERTICES, "vertices"),
            (face, MAX_POLYGONS, "faces"),
        ] {
            if let Some(message) = too_many(elements[at].count, limit, what) {
                return Err(malformed(
                    elements[at].line,
                    format!("the header declares {message}"),
                ));
            }
        }
        let element = &elements[face];
        let lists: Vec<usize> = (0..element.properties.len())
            .filter(|&k| {
                let name = element.properties[k].name.as_str();
                name == "vertex_indices" || name == "vertex_index"
            })
            .collect();
        let [indices] = lists[..] else {
            return Err(malformed(
                element.line,
                "element 'face' needs exactly one property 'vertex_indices' or 'vertex_index'",
            ));
        };
        match element.properties[indices].kind {
            Kind::List { item, .. } if item.is_integer() => {}
            _ => {
                return Err(malformed(
                    element.line,
                    "the face's vertex index property must be a list of an integer type",
                ))
            }
        }
        Ok(Layout {
            vertex,
            xyz,
            face,
            indices,
        })
    }
}

/// A value as read: integer types exactly as integers, float types as exact rationals.
enum Value {
    Int(i64),
    Real(Q),
}

/// Where element data comes from: the lines of an ASCII body, or the bytes of a binary one.
trait Source {
    /// Starts instance `index` of `element`; returns where it is.
    fn begin(&mut self, element: &Element, index: u64) -> Result<Origin, MeshError>;
    /// Reads one value of type `ty` of the property `name` (a float must be finite).
    fn value(&mut self, ty: Scalar, name: &str) -> Result<Value, MeshError>;
    /// Reads past one value of type `ty` that is not used.
    fn skip(&mut self, ty: Scalar) -> Result<(), MeshError>;
    /// Ends the instance begun last.
    fn end(&mut self) -> Result<(), MeshError>;
    /// Checks that nothing follows the last element.
    fn finish(&mut self) -> Result<(), MeshError>;
    /// An error at the current position.
    fn error(&self, message: String) -> MeshError;
    /// Checks that `count` instances of `element` can fit in what is left, before reading.
    fn can_hold(&self, element: &Element) -> Result<(), MeshError>;
}

/// Reads every element; keeps the vertices and faces.
fn read_elements(
    elements: &[Element],
    layout: &Layout,
    source: &mut dyn Source,
) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    let vertex_count = elements[layout.vertex].count;
    for (e, element) in elements.iter().enumerate() {
        source.can_hold(element)?;
        let what = &element.name;
        for index in 0..element.count {
            let origin = source.begin(element, index)?;
            let mut xyz: [Option<Q>; 3] = [None, None, None];
            let mut polygon = None;
            for (k, property) in element.properties.iter().enumerate() {
                let axis = if e == layout.vertex {
                    layout.xyz.iter().position(|&at| at == k)
                } else {
                    None
                };
                match (property.kind, axis) {
                    (Kind::Scalar(ty), Some(axis)) => {
                        xyz[axis] = Some(match source.value(ty, &property.name)? {
                            Value::Int(i) => Q::from_int(i),
                            Value::Real(q) => q,
                        });
                    }
                    (Kind::Scalar(ty), None) => source.skip(ty)?,
                    (Kind::List { count, item }, _) => {
                        let n = match source.value(count, &property.name)? {
                            Value::Int(n) => u64::try_from(n).map_err(|_| {
                                source.error(format!(
                                    "{what} {index}: {}: negative list length {n}",
                                    property.name
                                ))
                            })?,
                            Value::Real(_) => 0,
                        };
                        if e == layout.face && k == layout.indices {
                            let face = PolygonRef {
                                index: usize::try_from(index).unwrap_or(usize::MAX),
                                origin,
                            };
                            let mut corners = Vec::new();
                            for _ in 0..n {
                                let Value::Int(i) = source.value(item, &property.name)? else {
                                    return Err(source.error(format!(
                                        "{what} {index}: vertex indices must be integers"
                                    )));
                                };
                                match u64::try_from(i) {
                                    Ok(i) if i < vertex_count => {
                                        corners.push(usize::try_from(i).unwrap_or(usize::MAX))
                                    }
                                    _ => {
                                        return Err(MeshError::new(
                                            MeshErrorKind::IndexOutOfRange {
                                                face,
                                                index: i,
                                                vertex_count: usize::try_from(vertex_count)
                                                    .unwrap_or(usize::MAX),
                                            },
                                        ))
                                    }
                                }
                            }
                            polygon = Some(corners);
                        } else {
                            for _ in 0..n {
                                source.skip(item)?;
                            }
                        }
                    }
                }
            }
            source.end()?;
            if let [Some(x), Some(y), Some(z)] = xyz {
                mesh.vertices.push(Vec3::new(x, y, z));
            }
            if let Some(corners) = polygon {
                mesh.polygons.push(corners);
                mesh.origins.push(origin);
            }
        }
    }
    source.finish()?;
    Ok(mesh)
}

/// An ASCII body: one element per line, tokens separated by white space.
struct Ascii<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    /// The number of header lines (body line k is file line `offset + k + 1`).
    offset: usize,
    /// The current line and its tokens not read yet.
    line: usize,
    tokens: std::str::SplitWhitespace<'a>,
    /// The element and index being read, for messages.
    context: String,
    /// The lines left, counted once (an upper bound on the instances left).
    lines_left: usize,
}

impl<'a> Ascii<'a> {
    fn new(text: &'a str, offset: usize) -> Ascii<'a> {
        Ascii {
            lines: text.lines().enumerate(),
            offset,
            line: offset,
            tokens: "".split_whitespace(),
            context: String::new(),
            lines_left: text.lines().count(),
        }
    }

    fn token(&mut self) -> Result<&'a str, MeshError> {
        self.tokens
            .next()
            .ok_or_else(|| self.error(format!("{}: too few values on the line", self.context)))
    }
}

impl Source for Ascii<'_> {
    fn begin(&mut self, element: &Element, index: u64) -> Result<Origin, MeshError> {
        self.context = format!("{} {index}", element.name);
        loop {
            let Some((k, text)) = self.lines.next() else {
                return Err(self.error(format!(
                    "the file ends after {index} of {} '{}' elements",
                    element.count, element.name
                )));
            };
            self.line = self.offset + k + 1;
            self.lines_left = self.lines_left.saturating_sub(1);
            if !text.trim().is_empty() {
                self.tokens = text.split_whitespace();
                return Ok(Origin::Line(self.line));
            }
        }
    }

    fn value(&mut self, ty: Scalar, name: &str) -> Result<Value, MeshError> {
        let token = self.token()?;
        if ty.is_integer() {
            let (lo, hi) = ty.range();
            let value = token
                .parse::<i64>()
                .ok()
                .filter(|v| (lo..=hi).contains(v))
                .ok_or_else(|| {
                    self.error(format!(
                        "{}: {name}: '{token}' is not an integer from {lo} to {hi}",
                        self.context
                    ))
                })?;
            Ok(Value::Int(value))
        } else {
            let value = Q::parse(token)
                .map_err(|e| self.error(format!("{}: {name}: {e}", self.context)))?;
            Ok(Value::Real(value))
        }
    }

    fn skip(&mut self, _ty: Scalar) -> Result<(), MeshError> {
        self.token().map(|_| ())
    }

    fn end(&mut self) -> Result<(), MeshError> {
        match self.tokens.next() {
            None => Ok(()),
            Some(extra) => Err(self.error(format!(
                "{}: '{extra}' after the element's last property",
                self.context
            ))),
        }
    }

    fn finish(&mut self) -> Result<(), MeshError> {
        for (k, text) in self.lines.by_ref() {
            if !text.trim().is_empty() {
                self.line = self.offset + k + 1;
                return Err(self.error("content after the last element".to_string()));
            }
        }
        Ok(())
    }

    fn error(&self, message: String) -> MeshError {
        malformed(self.line.max(1), message)
    }

    fn can_hold(&self, element: &Element) -> Result<(), MeshError> {
        if element.count > self.lines_left as u64 {
            return Err(malformed(
                element.line,
                format!(
                    "element '{}' declares {} instances, but only {} lines follow",
                    element.name, element.count, self.lines_left
                ),
            ));
        }
        Ok(())
    }
}

/// A binary body.
struct Binary<'a> {
    bytes: &'a [u8],
    at: usize,
    big_endian: bool,
    /// The element and index being read, for messages.
    context: String,
}

impl Binary<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], MeshError> {
        let chunk = self
            .bytes
            .get(self.at..self.at + N)
            .ok_or_else(|| self.error(format!("{}: the file ends inside a value", self.context)))?;
        let mut out = [0u8; N];
        out.copy_from_slice(chunk);
        if !self.big_endian {
            out.reverse();
        }
        self.at += N;
        Ok(out)
    }
}

impl Source for Binary<'_> {
    fn begin(&mut self, element: &Element, index: u64) -> Result<Origin, MeshError> {
        self.context = format!("{} {index}", element.name);
        Ok(Origin::Byte(self.at as u64))
    }

    fn value(&mut self, ty: Scalar, name: &str) -> Result<Value, MeshError> {
        let start = self.at;
        let int = |i: i64| Some(Value::Int(i));
        let real = |x: f64| Q::from_f64_exact(x).map(Value::Real);
        // `take` returns big-endian bytes.
        let value = match ty {
            Scalar::I8 => int(i8::from_be_bytes(self.take()?).into()),
            Scalar::U8 => int(u8::from_be_bytes(self.take()?).into()),
            Scalar::I16 => int(i16::from_be_bytes(self.take()?).into()),
            Scalar::U16 => int(u16::from_be_bytes(self.take()?).into()),
            Scalar::I32 => int(i32::from_be_bytes(self.take()?).into()),
            Scalar::U32 => int(u32::from_be_bytes(self.take()?).into()),
            Scalar::F32 => real(f64::from(f32::from_be_bytes(self.take()?))),
            Scalar::F64 => real(f64::from_be_bytes(self.take()?)),
        };
        value.ok_or_else(|| {
            MeshError::new(MeshErrorKind::MalformedBinary {
                offset: start as u64,
                message: format!("{}: {name} is NaN or infinite", self.context),
            })
        })
    }

    fn skip(&mut self, ty: Scalar) -> Result<(), MeshError> {
        let end = self.at + ty.size() as usize;
        if end > self.bytes.len() {
            return Err(self.error(format!("{}: the file ends inside a value", self.context)));
        }
        self.at = end;
        Ok(())
    }

    fn end(&mut self) -> Result<(), MeshError> {
        Ok(())
    }

    fn finish(&mut self) -> Result<(), MeshError> {
        let extra = self.bytes.len() - self.at;
        if extra > 0 {
            return Err(self.error(format!("{extra} bytes after the last element")));
        }
        Ok(())
    }

    fn error(&self, message: String) -> MeshError {
        MeshError::new(MeshErrorKind::MalformedBinary {
            offset: self.at as u64,
            message,
        })
    }

    fn can_hold(&self, element: &Element) -> Result<(), MeshError> {
        let left = (self.bytes.len() - self.at) as u128;
        let needed = u128::from(element.count) * u128::from(element.min_size());
        if needed > left {
            return Err(self.error(format!(
                "element '{}' declares {} instances of at least {} bytes each, but only {left} \
                 bytes are left",
                element.name,
                element.count,
                element.min_size()
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ASCII: &str = "ply\nformat ascii 1.0\ncomment unit tetrahedron\n\
        element vertex 4\nproperty float x\nproperty double y\nproperty int z\n\
        property uchar red\nelement face 4\nproperty list uchar int vertex_indices\n\
        property float quality\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n\
        end_header\n0 0 0 255\n1 0 0 0\n0 1/2 0 0\n0.5 0 1 7\n3 0 2 1 1.5\n3 0 1 3 0\n\
        3 0 3 2 0\n3 1 2 3 0\n0 1\n";

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    /// The binary body of the same tetrahedron: float x y z, uchar count, int indices.
    fn binary(big_endian: bool) -> Vec<u8> {
        let format = if big_endian {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let mut out = format!(
            "ply\nformat {format} 1.0\nelement vertex 4\nproperty float x\nproperty float y\n\
             property float z\nproperty float nx\nelement face 4\n\
             property list uchar uint vertex_index\nend_header\n"
        )
        .into_bytes();
        let points: [[f32; 4]; 4] = [
            [0.0, 0.0, 0.0, f32::NAN],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.1, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
        ];
        for p in points {
            for c in p {
                out.extend(if big_endian {
                    c.to_be_bytes()
                } else {
                    c.to_le_bytes()
                });
            }
        }
        for face in [[0u32, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
            out.push(3);
            for i in face {
                out.extend(if big_endian {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
        }
        out
    }

    fn header_length(bytes: &[u8]) -> u64 {
        let end = b"end_header\n";
        let at = bytes.windows(end.len()).position(|w| w == end).unwrap();
        (at + end.len()) as u64
    }

    #[test]
    fn ascii_is_read_exactly_and_other_properties_skipped() {
        let mesh = parse(ASCII.as_bytes()).unwrap();
        assert_eq!(mesh.vertices.len(), 4);
        assert_eq!(mesh.vertices[2].0[1], q(1, 2));
        assert_eq!(mesh.vertices[3].0[0], q(1, 2));
        assert_eq!(mesh.polygons[0], vec![0, 2, 1]);
        assert_eq!(mesh.origins[1], Origin::Line(21));
    }

    #[test]
    fn binary_floats_are_exact_in_both_byte_orders() {
        for big_endian in [false, true] {
            let mesh = parse(&binary(big_endian)).unwrap();
            // 0.1f32 = 13421773 / 2^27 exactly.
            assert_eq!(mesh.vertices[2].0[1], q(13_421_773, 1 << 27));
            assert_eq!(mesh.polygons[3], vec![1, 2, 3]);
            // The faces follow the header and the 4 vertices of 16 bytes.
            let body = header_length(&binary(big_endian));
            assert_eq!(mesh.origins[0], Origin::Byte(body + 64));
        }
    }

    #[test]
    fn ascii_errors_name_line_and_element() {
        let cases = [
            (
                ASCII.replace("0.5 0 1 7", "0.5 0 1"),
                "line 19",
                "vertex 3: too few values",
            ),
            (
                ASCII.replace("0.5 0 1 7", "0.5 0 1 7 8"),
                "line 19",
                "'8' after",
            ),
            (
                ASCII.replace("0.5 0 1 7", "0.5 0 x 7"),
                "line 19",
                "'x' is not an integer",
            ),
            (
                ASCII.replace("0.5 0 1 7", "0.5 0 3000000000 7"),
                "line 19",
                "to 2147483647",
            ),
            (
                ASCII.replace("0.5 0 1 7", "nan 0 1 7"),
                "line 19",
                "'nan' is not a number",
            ),
            (
                ASCII.replace("3 1 2 3 0", "3 1 2 4 0"),
                "face 3 (line 23)",
                "out of range",
            ),
            (
                ASCII.replace("3 1 2 3 0", "-3 1 2 3 0"),
                "line 23",
                "from 0 to 255",
            ),
            (ASCII.replace("0 1\n", ""), "line 12", "only 0 lines follow"),
            (
                format!("{ASCII}3\n"),
                "line 25",
                "content after the last element",
            ),
            (ASCII.replace("ply\n", "PLY\n"), "line 1", "expected 'ply'"),
            (
                ASCII.replace("ascii 1.0", "ascii 2.0"),
                "line 2",
                "format ascii",
            ),
            (
                ASCII.replace("float x", "float32 y"),
                "line 6",
                "'y' of element 'vertex' declared twice",
            ),
            (
                ASCII.replace("float x", "real x"),
                "line 5",
                "unknown PLY type 'real'",
            ),
            (
                ASCII.replace("float x", "float w"),
                "line 4",
                "no property 'x'",
            ),
            (
                ASCII.replace("comment", "remark"),
                "line 3",
                "unknown header line",
            ),
            (
                ASCII.replace("vertex_indices", "indices"),
                "line 9",
                "'vertex_indices' or 'vertex_index'",
            ),
            (
                ASCII.replace("uchar int vertex", "uchar float vertex"),
                "line 9",
                "integer type",
            ),
            (
                ASCII.replace("list uchar", "list float"),
                "line 10",
                "count type",
            ),
            (
                ASCII.replace("end_header\n", ""),
                "line 15",
                "unknown header line '0 0 0 255'",
            ),
            (
                "ply\nformat ascii 1.0\n".to_string(),
                "line 2",
                "without an 'end_header'",
            ),
            (
                ASCII.replace("element edge 1", "element vertex 1"),
                "line 12",
                "declared twice",
            ),
        ];
        for (text, at, message) in cases {
            let e = match parse(text.as_bytes()) {
                Ok(_) => panic!("accepted: {text:?}"),
                Err(e) => e.to_string(),
            };
            assert!(e.contains(at) && e.contains(message), "{text:?}: {e}");
        }
    }

    #[test]
    fn binary_errors_name_the_byte() {
        let good = binary(false);
        let mut extra = good.clone();
        extra.push(0);
        let e = parse(&extra).unwrap_err().to_string();
        assert!(e.contains("1 bytes after the last element"), "{e}");
        let e = parse(&good[..good.len() - 2]).unwrap_err().to_string();
        assert!(e.contains("ends inside a value"), "{e}");
        let huge = String::from_utf8_lossy(&good).replace("vertex 4", "vertex 4000000000000");
        let e = parse(huge.as_bytes()).unwrap_err().to_string();
        let limit = "4000000000000 vertices, more than the limit of 1000000";
        assert!(e.contains("line 3") && e.contains(limit), "{e}");
        let large = String::from_utf8_lossy(&good).replace("vertex 4", "vertex 900000");
        let e = parse(large.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("900000 instances of at least 16 bytes"), "{e}");
        // A NaN in a used coordinate is an error, in a skipped one it is not.
        let mut nan = good.clone();
        let x0 = header_length(&good) as usize;
        nan[x0..x0 + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let e = parse(&nan).unwrap_err().to_string();
        assert!(e.contains("vertex 0: x is NaN or infinite"), "{e}");
    }
}
