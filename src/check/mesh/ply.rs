//! PLY, strictly: the header (`ply`, one `format ascii|binary_little_endian|
//! binary_big_endian 1.0` line, `comment` / `obj_info` lines, `element NAME COUNT` each
//! followed by its `property TYPE NAME` or `property list COUNT_TYPE ITEM_TYPE NAME` lines,
//! `end_header`), then the elements in header order. The `vertex` element must have the
//! scalar properties x, y and z (any type; its other properties are skipped); the `face`
//! element must have one integer list property `vertex_indices` or `vertex_index` (its
//! other properties are skipped); other elements are skipped by their declared types. In
//! ASCII every element is one line holding exactly its values; nothing may follow the last
//! element but blank lines (ASCII) or nothing at all (binary).

use super::{number, Mesh, V};
use crate::num::Q;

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
    fn of(name: &str) -> Option<Scalar> {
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

    fn size(self) -> usize {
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
            Scalar::U32 | Scalar::F32 | Scalar::F64 => (0, u32::MAX.into()),
        }
    }
}

#[derive(Clone, Debug)]
enum Property {
    Scalar(String, Scalar),
    List(String, Scalar, Scalar),
}

impl Property {
    fn name(&self) -> &str {
        match self {
            Property::Scalar(name, _) | Property::List(name, _, _) => name,
        }
    }
}

struct Element {
    name: String,
    count: u64,
    properties: Vec<Property>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Encoding {
    Ascii,
    Little,
    Big,
}

/// The header: the encoding, the elements, and where the body starts.
fn header(bytes: &[u8]) -> Result<(Encoding, Vec<Element>, usize, usize), String> {
    let mut at = 0;
    let mut line = 0;
    let mut encoding = None;
    let mut elements: Vec<Element> = Vec::new();
    loop {
        let end = bytes[at..]
            .iter()
            .position(|&b| b == b'\n')
            .ok_or("PLY: the header has no 'end_header' line")?;
        line += 1;
        let raw = &bytes[at..at + end];
        at += end + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let text = std::str::from_utf8(raw)
            .ok()
            .filter(|t| t.is_ascii())
            .ok_or(format!("line {line}: the PLY header is not ASCII text"))?;
        let t: Vec<&str> = text.split_whitespace().collect();
        let bad = |what: &str| Err(format!("line {line}: {what}"));
        if line == 1 {
            if t != ["ply"] {
                return bad("expected 'ply'");
            }
            continue;
        }
        match t.as_slice() {
            ["comment", ..] | ["obj_info", ..] => {}
            ["format", kind, "1.0"] if encoding.is_none() && elements.is_empty() => {
                encoding = Some(match *kind {
                    "ascii" => Encoding::Ascii,
                    "binary_little_endian" => Encoding::Little,
                    "binary_big_endian" => Encoding::Big,
                    _ => return bad("unknown PLY format"),
                });
            }
            ["element", name, count] if encoding.is_some() => {
                let count = count
                    .parse::<u64>()
                    .map_err(|_| format!("line {line}: '{count}' is not a count"))?;
                if elements.iter().any(|e| e.name == *name) {
                    return bad("an element is declared twice");
                }
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    properties: Vec::new(),
                });
            }
            ["property", rest @ ..] => {
                let property = match rest {
                    [ty, name] => Scalar::of(ty).map(|s| Property::Scalar(name.to_string(), s)),
                    ["list", count, item, name] => match (Scalar::of(count), Scalar::of(item)) {
                        (Some(c), Some(i)) if c.is_integer() => {
                            Some(Property::List(name.to_string(), c, i))
                        }
                        _ => None,
                    },
                    _ => None,
                };
                let property = property.ok_or(format!("line {line}: bad property"))?;
                let element = elements
                    .last_mut()
                    .ok_or(format!("line {line}: a property before any element"))?;
                if element
                    .properties
                    .iter()
                    .any(|p| p.name() == property.name())
                {
                    return bad("a property is declared twice");
                }
                element.properties.push(property);
            }
            ["end_header"] => break,
            _ => return bad("unknown or misplaced PLY header line"),
        }
    }
    let encoding = encoding.ok_or("PLY: no format line")?;
    if let Some(e) = elements.iter().find(|e| e.properties.is_empty()) {
        return Err(format!("PLY: element '{}' has no properties", e.name));
    }
    Ok((encoding, elements, at, line))
}

/// Where the values of one element are read from.
trait Values {
    /// Starts the next instance of an element (ASCII: the next line).
    fn begin(&mut self) -> Result<(), String>;
    /// The next value as an exact number.
    fn value(&mut self, ty: Scalar) -> Result<Q, String>;
    /// The next value as an integer of an integer type.
    fn integer(&mut self, ty: Scalar) -> Result<i64, String>;
    /// Skips `n` values (after a list count), refusing counts the data cannot hold.
    fn skip(&mut self, ty: Scalar, n: i64) -> Result<(), String>;
    /// Ends an instance (ASCII: the line must be used up).
    fn end(&mut self) -> Result<(), String>;
    /// Nothing may follow the last element.
    fn finish(&mut self) -> Result<(), String>;
}

struct Ascii<'a> {
    lines: std::iter::Enumerate<std::str::Lines<'a>>,
    first_line: usize,
    line: usize,
    tokens: std::vec::IntoIter<&'a str>,
}

impl Ascii<'_> {
    fn token(&mut self) -> Result<&str, String> {
        let line = self.line;
        self.tokens
            .next()
            .ok_or(format!("line {line}: too few values for the element"))
    }
}

impl Values for Ascii<'_> {
    fn begin(&mut self) -> Result<(), String> {
        let (k, text) = self
            .lines
            .next()
            .ok_or("PLY: the file ends inside an element")?;
        self.line = self.first_line + k;
        self.tokens = text.split_whitespace().collect::<Vec<_>>().into_iter();
        Ok(())
    }

    fn value(&mut self, ty: Scalar) -> Result<Q, String> {
        if ty.is_integer() {
            return self.integer(ty).map(Q::from_int);
        }
        let line = self.line;
        let token = self.token()?;
        number(token, line)
    }

    fn integer(&mut self, ty: Scalar) -> Result<i64, String> {
        let line = self.line;
        let token = self.token()?;
        let (lo, hi) = ty.range();
        token
            .parse::<i64>()
            .ok()
            .filter(|v| ty.is_integer() && (lo..=hi).contains(v))
            .ok_or(format!("line {line}: '{token}' is not a {ty:?} integer"))
    }

    fn skip(&mut self, ty: Scalar, n: i64) -> Result<(), String> {
        for _ in 0..n {
            self.value(ty)?;
        }
        Ok(())
    }

    fn end(&mut self) -> Result<(), String> {
        match self.tokens.next() {
            None => Ok(()),
            Some(_) => Err(format!(
                "line {}: too many values for the element",
                self.line
            )),
        }
    }

    fn finish(&mut self) -> Result<(), String> {
        match self.lines.find(|(_, l)| !l.trim().is_empty()) {
            None => Ok(()),
            Some((k, _)) => Err(format!(
                "line {}: content after the last element",
                self.first_line + k
            )),
        }
    }
}

struct Binary<'a> {
    bytes: &'a [u8],
    at: usize,
    big: bool,
}

impl Binary<'_> {
    fn take<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let chunk = self.bytes.get(self.at..self.at + N).ok_or(format!(
            "PLY: the file ends at byte {} inside an element",
            self.at
        ))?;
        self.at += N;
        let mut out = [0; N];
        out.copy_from_slice(chunk);
        if !self.big {
            out.reverse();
        }
        Ok(out)
    }
}

impl Values for Binary<'_> {
    fn begin(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn value(&mut self, ty: Scalar) -> Result<Q, String> {
        let at = self.at;
        let float = match ty {
            Scalar::F32 => f64::from(f32::from_be_bytes(self.take()?)),
            Scalar::F64 => f64::from_be_bytes(self.take()?),
            _ => return self.integer(ty).map(Q::from_int),
        };
        Q::from_f64_exact(float).ok_or(format!("PLY: non-finite number at byte {at}"))
    }

    fn integer(&mut self, ty: Scalar) -> Result<i64, String> {
        Ok(match ty {
            Scalar::I8 => i8::from_be_bytes(self.take()?).into(),
            Scalar::U8 => u8::from_be_bytes(self.take()?).into(),
            Scalar::I16 => i16::from_be_bytes(self.take()?).into(),
            Scalar::U16 => u16::from_be_bytes(self.take()?).into(),
            Scalar::I32 => i32::from_be_bytes(self.take()?).into(),
            Scalar::U32 => u32::from_be_bytes(self.take()?).into(),
            Scalar::F32 | Scalar::F64 => {
                return Err(format!(
                    "PLY: byte {}: {ty:?} is not an integer type",
                    self.at
                ))
            }
        })
    }

    fn skip(&mut self, ty: Scalar, n: i64) -> Result<(), String> {
        let bytes = usize::try_from(n)
            .ok()
            .and_then(|n| n.checked_mul(ty.size()))
            .and_then(|b| b.checked_add(self.at))
            .filter(|&end| end <= self.bytes.len())
            .ok_or(format!("PLY: a list at byte {} runs past the end", self.at))?;
        self.at = bytes;
        Ok(())
    }

    fn end(&mut self) -> Result<(), String> {
        Ok(())
    }

    fn finish(&mut self) -> Result<(), String> {
        if self.at == self.bytes.len() {
            Ok(())
        } else {
            Err(format!(
                "PLY: {} bytes after the last element",
                self.bytes.len() - self.at
            ))
        }
    }
}

/// What the reader keeps of one element instance.
#[derive(Default)]
struct Kept {
    xyz: [Option<Q>; 3],
    indices: Option<Vec<usize>>,
}

/// Reads one instance of `element`, keeping x, y, z of a vertex and the indices of a face.
fn instance(values: &mut dyn Values, element: &Element) -> Result<Kept, String> {
    let mut kept = Kept::default();
    values.begin()?;
    for property in &element.properties {
        match (element.name.as_str(), property) {
            ("vertex", Property::Scalar(name, ty)) if ["x", "y", "z"].contains(&name.as_str()) => {
                let k = usize::from(name.as_str() != "x") + usize::from(name.as_str() == "z");
                kept.xyz[k] = Some(values.value(*ty)?);
            }
            ("face", Property::List(name, count, item))
                if name == "vertex_indices" || name == "vertex_index" =>
            {
                if !item.is_integer() {
                    return Err(format!("PLY: the face list '{name}' is not of integers"));
                }
                let n = values.integer(*count)?;
                let mut polygon = Vec::new();
                for _ in 0..n {
                    let i = values.integer(*item)?;
                    polygon.push(usize::try_from(i).map_err(|_| format!("PLY: vertex index {i}"))?);
                }
                kept.indices = Some(polygon);
            }
            (_, Property::Scalar(_, ty)) => {
                values.value(*ty)?;
            }
            (_, Property::List(_, count, item)) => {
                let n = values.integer(*count)?;
                if n < 0 {
                    return Err(format!("PLY: a list of {n} values"));
                }
                values.skip(*item, n)?;
            }
        }
    }
    values.end()?;
    Ok(kept)
}

pub fn parse(bytes: &[u8]) -> Result<Mesh, String> {
    let (encoding, elements, body, header_lines) = header(bytes)?;
    let find = |name: &str| elements.iter().find(|e| e.name == name);
    let vertex = find("vertex").ok_or("PLY: no 'vertex' element")?;
    for axis in ["x", "y", "z"] {
        if !vertex
            .properties
            .iter()
            .any(|p| matches!(p, Property::Scalar(n, _) if n == axis))
        {
            return Err(format!(
                "PLY: the vertex element has no scalar property '{axis}'"
            ));
        }
    }
    let face = find("face").ok_or("PLY: no 'face' element")?;
    let lists = face
        .properties
        .iter()
        .filter(|p| matches!(p, Property::List(n, _, _) if n == "vertex_indices" || n == "vertex_index"))
        .count();
    if lists != 1 {
        return Err(
            "PLY: the face element needs exactly one list 'vertex_indices' or 'vertex_index'"
                .to_string(),
        );
    }
    let mut ascii;
    let mut binary;
    let values: &mut dyn Values = match encoding {
        Encoding::Ascii => {
            let text = std::str::from_utf8(&bytes[body..])
                .map_err(|_| "PLY: the ASCII body is not UTF-8 text".to_string())?;
            ascii = Ascii {
                lines: text.lines().enumerate(),
                first_line: header_lines + 1,
                line: header_lines,
                tokens: Vec::new().into_iter(),
            };
            &mut ascii
        }
        Encoding::Little | Encoding::Big => {
            binary = Binary {
                bytes,
                at: body,
                big: encoding == Encoding::Big,
            };
            &mut binary
        }
    };
    let mut vertices: Vec<V> = Vec::new();
    let mut polygons = Vec::new();
    for element in &elements {
        for _ in 0..element.count {
            let kept = instance(values, element)?;
            if let [Some(x), Some(y), Some(z)] = kept.xyz {
                vertices.push([x, y, z]);
            }
            if let Some(polygon) = kept.indices {
                polygons.push(polygon);
            }
        }
    }
    values.finish()?;
    Ok(Mesh { vertices, polygons })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "ply\nformat ascii 1.0\ncomment c\nelement vertex 4\n\
                          property float x\nproperty float y\nproperty float z\n\
                          property uchar red\nelement face 4\n\
                          property list uchar int vertex_indices\nend_header\n";
    const BODY: &str = "1 1 1 0\n1 -1 -1 0\n-1 1 -1 0\n-1 -1 1 255\n\
                        3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";

    fn tetrahedron() -> Mesh {
        let off = "OFF\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n\
                   3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
        super::super::off::parse(off).unwrap()
    }

    /// The ASCII file re-encoded in binary, x y z as doubles and the colour as uchar.
    fn binary(big: bool) -> Vec<u8> {
        let kind = if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let header = HEADER
            .replace("format ascii", &format!("format {kind}"))
            .replace("float", "double");
        let mut bytes = header.into_bytes();
        let t = tetrahedron();
        for v in &t.vertices {
            for c in v {
                let x = c.to_f64();
                bytes.extend(if big {
                    x.to_be_bytes()
                } else {
                    x.to_le_bytes()
                });
            }
            bytes.push(7);
        }
        for p in &t.polygons {
            bytes.push(3);
            for &i in p {
                let i = i as i32;
                bytes.extend(if big {
                    i.to_be_bytes()
                } else {
                    i.to_le_bytes()
                });
            }
        }
        bytes
    }

    #[test]
    fn ascii_and_binary_read_the_same_solid_as_off() {
        let t = tetrahedron();
        for bytes in [
            format!("{HEADER}{BODY}").into_bytes(),
            binary(false),
            binary(true),
        ] {
            let mesh = parse(&bytes).unwrap();
            assert_eq!(mesh.vertices, t.vertices);
            assert_eq!(mesh.polygons, t.polygons);
        }
        // Another element (skipped by its declared types) and vertex_index.
        let extra = HEADER
            .replace(
                "end_header",
                "element edge 1\nproperty int a\nproperty list uchar float w\nend_header",
            )
            .replace("vertex_indices", "vertex_index");
        let mesh = parse(format!("{extra}{BODY}5 2 0.5 1e3\n\n").as_bytes()).unwrap();
        assert_eq!(mesh.polygons, t.polygons);
    }

    #[test]
    fn everything_else_is_an_error() {
        let ascii = |h: &str, b: &str| parse(format!("{h}{b}").as_bytes()).map(|_| ());
        let err = |h: &str, b: &str| ascii(h, b).unwrap_err();
        assert_eq!(
            err(HEADER, &format!("{BODY}3 0 1 2\n")),
            "line 20: content after the last element"
        );
        assert!(err(HEADER, &BODY.replace("1 1 1 0", "1 1 1")).starts_with("line 12: too few"));
        assert!(err(HEADER, &BODY.replace("1 1 1 0", "1 1 1 0 0")).starts_with("line 12: too many"));
        assert!(err(HEADER, &BODY.replace("1 1 1 0", "1 1 1 256")).contains("not a U8 integer"));
        assert!(err(HEADER, &BODY.replace("3 0 1 2", "3 0 1 2.5")).contains("not a I32"));
        assert!(err(HEADER, &BODY.replace("3 0 1 2\n", "3 0 1\n")).starts_with("line 16: too few"));
        assert!(err(HEADER, &BODY[..BODY.len() - 8]).contains("file ends inside"));
        assert!(err(&HEADER.replace("comment c", "bogus"), BODY).starts_with("line 3: unknown"));
        assert!(err(&HEADER.replace("ply", "PLY"), BODY).starts_with("line 1: expected 'ply'"));
        assert!(
            err(&HEADER.replace("property float z\n", ""), BODY).contains("no scalar property 'z'")
        );
        assert!(
            err(&HEADER.replace("vertex_indices", "indices"), BODY).contains("exactly one list")
        );
        assert!(err(&HEADER.replace("1.0", "2.0"), BODY).starts_with("line 2: unknown"));
        assert!(err(&HEADER.replace("end_header\n", ""), "").contains("no 'end_header'"));
        let no_end = err(&HEADER.replace("end_header\n", ""), BODY);
        assert!(
            no_end.starts_with("line 11: unknown or misplaced"),
            "{no_end}"
        );
        assert!(err(&HEADER.replace("uchar red", "uchar x"), BODY).contains("declared twice"));
        let mut b = binary(false);
        b.push(0);
        assert_eq!(
            parse(&b).unwrap_err(),
            "PLY: 1 bytes after the last element"
        );
        let b = binary(true);
        assert!(parse(&b[..b.len() - 1])
            .unwrap_err()
            .contains("file ends at byte"));
        // A huge declared count with no data fails at the end of the file, not in memory.
        let huge = HEADER.replace("element face 4", "element face 1000000000000");
        assert!(err(&huge, BODY).contains("file ends inside"));
        // A face list announcing 255 indices in a binary file that holds 3.
        let mut b = binary(false);
        let at = b.len() - 13;
        assert_eq!(b[at], 3);
        b[at] = 255;
        assert!(parse(&b).unwrap_err().contains("file ends at byte"));
    }
}
