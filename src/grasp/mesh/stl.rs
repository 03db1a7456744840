//! STL reader, ASCII and binary. A file is binary when its size is exactly `84 + 50 n` for
//! the triangle count `n` in its header; otherwise it is ASCII if it starts with `solid`
//! (any case) and holds no NUL byte, and else a binary file of the wrong size. Binary `f32` coordinates convert
//! exactly; ASCII decimals are parsed exactly. STL repeats every vertex in each triangle
//! that uses it (six times on average); equal coordinates are welded as they are read, so
//! that a large file does not hold six copies of its vertices.

use super::{
    coordinate, malformed, too_many, MeshError, MeshErrorKind, Origin, RawMesh, MAX_POLYGONS,
    MAX_VERTICES,
};
use crate::linalg::Vec3;
use crate::num::Q;
use std::collections::BTreeMap;

/// The vertices read so far, each once, with their indices.
#[derive(Default)]
struct Welded {
    index: BTreeMap<Vec3, usize>,
}

impl Welded {
    /// The index of `p` in `mesh.vertices`, adding it if it is new; the message of an error
    /// when that makes more than [`MAX_VERTICES`].
    fn add(&mut self, mesh: &mut RawMesh, p: Vec3) -> Result<usize, String> {
        let next = mesh.vertices.len();
        let index = *self.index.entry(p).or_insert_with_key(|p| {
            mesh.vertices.push(p.clone());
            next
        });
        match too_many(
            mesh.vertices.len() as u64,
            MAX_VERTICES,
            "distinct vertices",
        ) {
            Some(message) => Err(format!("the file has {message}")),
            None => Ok(index),
        }
    }
}

/// Parses STL bytes (binary or ASCII).
pub fn parse(bytes: &[u8]) -> Result<RawMesh, MeshError> {
    if bytes.is_empty() {
        return Err(MeshError::new(MeshErrorKind::EmptyFile));
    }
    let announced = bytes
        .get(80..84)
        .map(|c| u64::from(u32::from_le_bytes([c[0], c[1], c[2], c[3]])));
    let size = bytes.len() as u64;
    if let Some(n) = announced {
        if size == 84 + 50 * n {
            return parse_binary(bytes, n);
        }
    }
    let starts_solid = bytes
        .iter()
        .position(|b| !b.is_ascii_whitespace())
        .and_then(|at| bytes.get(at..at + 5))
        .is_some_and(|word| word.eq_ignore_ascii_case(b"solid"));
    // A binary STL's header may start with `solid` too; text has no NUL byte.
    let ascii = starts_solid && !bytes.contains(&0);
    match (ascii, announced) {
        (true, _) => parse_ascii(&super::text_of(bytes)?),
        (false, Some(triangles)) if size > 84 + 50 * triangles => {
            Err(MeshError::new(MeshErrorKind::ExtraBytesStl {
                triangles,
                bytes: size,
            }))
        }
        (false, Some(triangles)) => Err(MeshError::new(MeshErrorKind::TruncatedStl {
            triangle: usize::try_from(size.saturating_sub(84) / 50).unwrap_or(usize::MAX),
            triangles,
            bytes: size,
        })),
        (false, None) => Err(MeshError::new(MeshErrorKind::MalformedBinary {
            offset: 0,
            message: format!(
                "{size} bytes: neither an ASCII STL (it does not start with 'solid') nor a \
                 binary STL (shorter than the 84-byte header)"
            ),
        })),
    }
}

/// Binary STL: 80-byte header, u32 count, then 50 bytes per triangle
/// (normal, three vertices, attribute).
fn parse_binary(bytes: &[u8], n: u64) -> Result<RawMesh, MeshError> {
    if let Some(message) = too_many(n, MAX_POLYGONS, "triangles") {
        return Err(MeshError::new(MeshErrorKind::MalformedBinary {
            offset: 80,
            message: format!("the header announces {message}"),
        }));
    }
    let mut mesh = RawMesh::default();
    let mut welded = Welded::default();
    for (t, record) in bytes[84..].chunks_exact(50).enumerate() {
        let mut polygon = Vec::with_capacity(3);
        for corner in 0..3 {
            let mut xyz = Vec::with_capacity(3);
            for axis in 0..3 {
                let at = 12 + 12 * corner + 4 * axis;
                let b = &record[at..at + 4];
                let value = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
                let exact = Q::from_f64_exact(f64::from(value)).ok_or(MeshError::new(
                    MeshErrorKind::NonFiniteCoordinate { triangle: t },
                ))?;
                xyz.push(exact);
            }
            let [x, y, z]: [Q; 3] = xyz
                .try_into()
                .map_err(|_| MeshError::new(MeshErrorKind::NonFiniteCoordinate { triangle: t }))?;
            let at = 84 + 50 * t as u64;
            polygon.push(
                welded
                    .add(&mut mesh, Vec3::new(x, y, z))
                    .map_err(|message| {
                        MeshError::new(MeshErrorKind::MalformedBinary {
                            offset: at,
                            message,
                        })
                    })?,
            );
        }
        mesh.polygons.push(polygon);
        mesh.origins.push(Origin::Triangle(t));
    }
    debug_assert_eq!(mesh.polygons.len() as u64, n);
    Ok(mesh)
}

/// Where an ASCII STL reader is: the keyword it expects next decides what a line may be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Expect {
    /// `solid [name]`.
    Solid,
    /// `facet normal nx ny nz` or `endsolid [name]`.
    Facet,
    /// `outer loop`.
    OuterLoop,
    /// `vertex x y z` (the count read so far), or `endloop` after three.
    Vertex(usize),
    /// `endfacet`.
    EndFacet,
    /// Nothing: the solid has ended.
    End,
}

/// ASCII STL: `solid [name]`, then `facet normal nx ny nz / outer loop / vertex x y z (x3) /
/// endloop / endfacet` blocks, then `endsolid [name]`, and nothing else. Keywords are read
/// in any case (`SOLID`, `Vertex`); facet normals are checked to be numbers and ignored
/// (the winding decides).
fn parse_ascii(text: &str) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    let mut welded = Welded::default();
    let mut expect = Expect::Solid;
    let mut facet_line = 0;
    let mut corners: Vec<usize> = Vec::with_capacity(3);
    let mut last_line = 1;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let tokens: Vec<&str> = raw.split_whitespace().collect();
        let Some((first, args)) = tokens.split_first() else {
            continue;
        };
        last_line = line;
        let keyword = first.to_ascii_lowercase();
        let unexpected = || {
            malformed(
                line,
                format!("'{first}' where {} was expected", expected_text(expect)),
            )
        };
        expect = match (expect, keyword.as_str()) {
            (Expect::Solid, "solid") => Expect::Facet,
            (Expect::Facet, "facet") => {
                if args.len() != 4 || !args[0].eq_ignore_ascii_case("normal") {
                    return Err(malformed(line, "expected 'facet normal nx ny nz'"));
                }
                for t in &args[1..] {
                    coordinate(t, line)?;
                }
                facet_line = line;
                Expect::OuterLoop
            }
            (Expect::Facet, "endsolid") => Expect::End,
            (Expect::OuterLoop, "outer") => {
                if args.len() != 1 || !args[0].eq_ignore_ascii_case("loop") {
                    return Err(malformed(line, "expected 'outer loop'"));
                }
                Expect::Vertex(0)
            }
            (Expect::Vertex(k), "vertex") if k < 3 => {
                if args.len() != 3 {
                    return Err(malformed(line, "expected 'vertex x y z'"));
                }
                let p = Vec3::new(
                    coordinate(args[0], line)?,
                    coordinate(args[1], line)?,
                    coordinate(args[2], line)?,
                );
                corners.push(welded.add(&mut mesh, p).map_err(|m| malformed(line, m))?);
                Expect::Vertex(k + 1)
            }
            (Expect::Vertex(3), "endloop") if args.is_empty() => Expect::EndFacet,
            (Expect::EndFacet, "endfacet") if args.is_empty() => {
                if let Some(message) =
                    too_many(mesh.polygons.len() as u64 + 1, MAX_POLYGONS, "facets")
                {
                    return Err(malformed(line, format!("the file has {message}")));
                }
                mesh.polygons.push(std::mem::take(&mut corners));
                mesh.origins.push(Origin::Line(facet_line));
                Expect::Facet
            }
            (Expect::End, _) => return Err(malformed(line, "text after 'endsolid'")),
            _ => return Err(unexpected()),
        };
    }
    if expect != Expect::End {
        return Err(malformed(
            last_line,
            format!(
                "unexpected end of file ({} expected)",
                expected_text(expect)
            ),
        ));
    }
    Ok(mesh)
}

/// What an ASCII STL reader in state `expect` needs next, for messages.
fn expected_text(expect: Expect) -> &'static str {
    match expect {
        Expect::Solid => "'solid'",
        Expect::Facet => "'facet normal' or 'endsolid'",
        Expect::OuterLoop => "'outer loop'",
        Expect::Vertex(3) => "'endloop' (a facet has three vertices)",
        Expect::Vertex(_) => "'vertex x y z'",
        Expect::EndFacet => "'endfacet'",
        Expect::End => "nothing",
    }
}

/// The bytes of a binary STL holding `triangles` (each three corners), with zero normals:
/// used to build test files.
pub fn binary_stl_bytes(triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in triangles {
        out.extend_from_slice(&[0u8; 12]);
        for corner in t {
            for c in corner {
                out.extend_from_slice(&c.to_le_bytes());
            }
        }
        out.extend_from_slice(&[0u8; 2]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binary_floats_are_exact() {
        let bytes = binary_stl_bytes(&[[[0.1, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]]);
        let mesh = parse(&bytes).unwrap();
        assert_eq!(mesh.polygons.len(), 1);
        // 0.1f32 = 13421773 / 2^27 exactly.
        assert_eq!(mesh.vertices[0].0[0], Q::new(13_421_773, 1 << 27).unwrap());
        assert_eq!(mesh.origins, vec![Origin::Triangle(0)]);
    }

    #[test]
    fn truncated_binary_names_the_triangle() {
        let mut bytes = binary_stl_bytes(&[[[0.0; 3]; 3], [[1.0; 3]; 3]]);
        bytes.truncate(84 + 50 + 20);
        let e = parse(&bytes).unwrap_err().to_string();
        assert!(e.contains("truncated") && e.contains("triangle 1"), "{e}");
    }

    #[test]
    fn ascii_reads_decimals_exactly() {
        let text = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0.1 0 0\nvertex 1 0 0\n\
                    vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        let mesh = parse(text.as_bytes()).unwrap();
        assert_eq!(mesh.vertices[0].0[0], Q::new(1, 10).unwrap());
        assert_eq!(mesh.origins, vec![Origin::Line(2)]);
        let cut: String = text.lines().take(5).map(|l| format!("{l}\n")).collect();
        let e = parse(cut.as_bytes()).unwrap_err().to_string();
        assert!(e.contains("end of file"), "{e}");
        let upper = text.to_ascii_uppercase();
        assert_eq!(parse(upper.as_bytes()).unwrap().vertices, mesh.vertices);
    }

    #[test]
    fn ascii_needs_every_keyword_in_order() {
        let text = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0.1 0 0\nvertex 1 0 0\n\
                    vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
        let cases = [
            (text.replace("outer loop\n", ""), "line 3", "'outer loop'"),
            (text.replace("endloop\n", ""), "line 7", "'endloop'"),
            (
                text.replace("vertex 0 1 0\n", ""),
                "line 6",
                "'vertex x y z'",
            ),
            (
                text.replace("endloop\n", "vertex 1 1 1\nendloop\n"),
                "line 7",
                "three vertices",
            ),
            (
                text.replace("facet normal 0 0 1", "facet 0 0 1"),
                "line 2",
                "'facet normal nx ny nz'",
            ),
            (
                text.replace("normal 0 0 1", "normal 0 0 x"),
                "line 2",
                "'x' is not a number",
            ),
            (
                text.replace("endsolid t\n", "endsolid t\nsolid u\n"),
                "line 10",
                "after 'endsolid'",
            ),
            (
                text.replace("endfacet\n", "color 1\nendfacet\n"),
                "line 8",
                "'color'",
            ),
        ];
        for (text, line, message) in cases {
            let e = parse(text.as_bytes()).unwrap_err().to_string();
            assert!(e.contains(line) && e.contains(message), "{text:?}: {e}");
        }
    }

    #[test]
    fn sizes_that_fit_no_format_are_named() {
        let e = parse(b"").unwrap_err().to_string();
        assert_eq!(e, "the file is empty");
        let mut bytes = binary_stl_bytes(&[[[0.0; 3]; 3]]);
        bytes.extend_from_slice(&[0; 7]);
        let e = parse(&bytes).unwrap_err().to_string();
        assert!(e.contains("7 bytes after its last triangle"), "{e}");
        let e = parse(b"xyz").unwrap_err().to_string();
        assert!(e.contains("neither an ASCII STL"), "{e}");
    }
}
