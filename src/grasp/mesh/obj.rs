//! OBJ reader: `v x y z [w]` and `f` lines (`i`, `i/t`, `i/t/n`, `i//n`, negative indices
//! relative to the vertices defined so far). Other statements are ignored.

use super::{coordinate, malformed, MeshError, MeshErrorKind, Origin, PolygonRef, RawMesh};
use crate::linalg::Vec3;

/// Parses OBJ text.
pub fn parse(text: &str) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("");
        let tokens: Vec<&str> = content.split_whitespace().collect();
        match tokens.first() {
            Some(&"v") => mesh.vertices.push(vertex(&tokens[1..], line)?),
            Some(&"f") => {
                let face = PolygonRef {
                    index: mesh.polygons.len(),
                    origin: Origin::Line(line),
                };
                let mut polygon = Vec::with_capacity(tokens.len() - 1);
                for t in &tokens[1..] {
                    polygon.push(index(t, line, face, mesh.vertices.len())?);
                }
                mesh.polygons.push(polygon);
                mesh.origins.push(Origin::Line(line));
            }
            _ => {}
        }
    }
    Ok(mesh)
}

/// `x y z [w]`, divided by `w` when given.
fn vertex(tokens: &[&str], line: usize) -> Result<Vec3, MeshError> {
    if tokens.len() < 3 || tokens.len() > 4 {
        return Err(malformed(line, "a vertex needs 'v x y z [w]'"));
    }
    let mut p = Vec3::new(
        coordinate(tokens[0], line)?,
        coordinate(tokens[1], line)?,
        coordinate(tokens[2], line)?,
    );
    if let Some(w) = tokens.get(3) {
        let w = coordinate(w, line)?;
        let inv = w
            .recip()
            .ok_or_else(|| malformed(line, "homogeneous coordinate w is zero"))?;
        p = p.scale(&inv);
    }
    Ok(p)
}

/// The 0-based vertex index of one `f` token.
fn index(token: &str, line: usize, face: PolygonRef, count: usize) -> Result<usize, MeshError> {
    let first = token.split('/').next().unwrap_or("");
    let value: i64 = first
        .parse()
        .map_err(|_| malformed(line, format!("'{token}' is not a vertex reference")))?;
    let resolved = if value > 0 {
        usize::try_from(value - 1).ok()
    } else if value < 0 {
        usize::try_from(value.unsigned_abs())
            .ok()
            .and_then(|back| count.checked_sub(back))
    } else {
        None
    };
    match resolved {
        Some(i) if i < count => Ok(i),
        _ => Err(MeshError::new(MeshErrorKind::IndexOutOfRange {
            face,
            index: value,
            vertex_count: count,
        })),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_index_forms_and_negative_indices() {
        let text = "v 0 0 0\nv 1 0 0\nvt 0 0\nv 0 1 0\nf 1/1 2/1/1 3//1\nf -1 -2 -3\n";
        let mesh = parse(text).unwrap();
        assert_eq!(mesh.polygons, vec![vec![0, 1, 2], vec![2, 1, 0]]);
        assert_eq!(mesh.origins, vec![Origin::Line(5), Origin::Line(6)]);
    }

    #[test]
    fn index_zero_and_too_large_are_out_of_range() {
        let e = parse("v 0 0 0\nf 0 1 1\n").unwrap_err();
        assert!(e.to_string().contains("out of range"), "{e}");
        let e = parse("v 0 0 0\nf 1 -2 1\n").unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }
}
