//! STL reader, ASCII and binary. A file is binary when its size is exactly `84 + 50 n` for
//! the triangle count `n` in its header; otherwise it is ASCII if it starts with `solid`.
//! Binary `f32` coordinates convert exactly; ASCII decimals are parsed exactly. Each
//! triangle gets its own three vertices here; equal coordinates are welded later.

use super::{coordinate, malformed, MeshError, MeshErrorKind, Origin, RawMesh};
use crate::linalg::Vec3;
use crate::num::Q;

/// Parses STL bytes (binary or ASCII).
pub fn parse(bytes: &[u8]) -> Result<RawMesh, MeshError> {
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
        .is_some_and(|at| bytes[at..].starts_with(b"solid"));
    match (starts_solid, announced) {
        (true, _) => parse_ascii(&super::text_of(bytes)?),
        (false, Some(triangles)) => Err(MeshError::new(MeshErrorKind::TruncatedStl {
            triangle: usize::try_from(size.saturating_sub(84) / 50).unwrap_or(usize::MAX),
            triangles,
            bytes: size,
        })),
        (false, None) => Err(MeshError::new(MeshErrorKind::TruncatedStl {
            triangle: 0,
            triangles: 0,
            bytes: size,
        })),
    }
}

/// Binary STL: 80-byte header, u32 count, then 50 bytes per triangle
/// (normal, three vertices, attribute).
fn parse_binary(bytes: &[u8], n: u64) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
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
            polygon.push(mesh.vertices.len());
            mesh.vertices.push(Vec3::new(x, y, z));
        }
        mesh.polygons.push(polygon);
        mesh.origins.push(Origin::Triangle(t));
    }
    debug_assert_eq!(mesh.polygons.len() as u64, n);
    Ok(mesh)
}

/// ASCII STL: `solid`, then `facet normal .. / outer loop / vertex x y z (x3) / endloop /
/// endfacet` blocks, then `endsolid`. Facet normals are ignored (the winding decides).
fn parse_ascii(text: &str) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    let mut facet: Option<(usize, Vec<usize>)> = None;
    let mut ended = false;
    let mut last_line = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        last_line = line;
        let tokens: Vec<&str> = raw.split_whitespace().collect();
        let Some(&keyword) = tokens.first() else {
            continue;
        };
        if ended {
            return Err(malformed(line, "text after 'endsolid'"));
        }
        match (keyword, facet.as_mut()) {
            ("solid", None) if mesh.polygons.is_empty() && line_is_first(text, i) => {}
            ("facet", None) => facet = Some((line, Vec::new())),
            ("outer", Some(_)) | ("endloop", Some(_)) => {}
            ("vertex", Some((_, corners))) => {
                if tokens.len() != 4 {
                    return Err(malformed(line, "expected 'vertex x y z'"));
                }
                corners.push(mesh.vertices.len());
                mesh.vertices.push(Vec3::new(
                    coordinate(tokens[1], line)?,
                    coordinate(tokens[2], line)?,
                    coordinate(tokens[3], line)?,
                ));
            }
            ("endfacet", Some(_)) => {
                if let Some((start, corners)) = facet.take() {
                    if corners.len() != 3 {
                        return Err(malformed(
                            line,
                            format!("facet has {} vertices, expected 3", corners.len()),
                        ));
                    }
                    mesh.polygons.push(corners);
                    mesh.origins.push(Origin::Line(start));
                }
            }
            ("endsolid", None) => ended = true,
            _ => return Err(malformed(line, format!("unexpected '{keyword}'"))),
        }
    }
    if facet.is_some() || !ended {
        return Err(malformed(
            last_line.max(1),
            "unexpected end of file (missing 'endfacet' or 'endsolid')",
        ));
    }
    Ok(mesh)
}

/// Whether line `i` is the first non-blank line of `text`.
fn line_is_first(text: &str, i: usize) -> bool {
    text.lines().take(i).all(|l| l.trim().is_empty())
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
    }
}
