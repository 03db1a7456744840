//! OBJ reader: `v x y z [w]` and `f` lines (`i`, `i/t`, `i/t/n`, `i//n`, negative indices
//! relative to the vertices, texture coordinates or normals defined so far). The statements
//! that do not change the solid are read and checked but not used: `vn x y z`,
//! `vt u [v [w]]`, `g`, `o`, `s`, `usemtl`, `mtllib`. `#` starts a comment; blank lines are
//! skipped. Any other statement (`l`, `p`, curves, ...) is an error.

use super::{
    coordinate, malformed, too_many, MeshError, MeshErrorKind, Origin, PolygonRef, RawMesh,
    MAX_POLYGONS, MAX_VERTICES,
};
use crate::linalg::Vec3;

/// Parses OBJ text.
pub fn parse(text: &str) -> Result<RawMesh, MeshError> {
    let mut mesh = RawMesh::default();
    let mut textures = 0;
    let mut normals = 0;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("");
        let tokens: Vec<&str> = content.split_whitespace().collect();
        let Some((&keyword, args)) = tokens.split_first() else {
            continue;
        };
        match keyword {
            "v" => mesh.vertices.push(vertex(args, line)?),
            "vn" => {
                numbers(args, 3..=3, line, "a normal needs 'vn x y z'")?;
                normals += 1;
            }
            "vt" => {
                numbers(
                    args,
                    1..=3,
                    line,
                    "a texture coordinate needs 'vt u [v [w]]'",
                )?;
                textures += 1;
            }
            "f" => {
                let face = PolygonRef {
                    index: mesh.polygons.len(),
                    origin: Origin::Line(line),
                };
                let counts = Counts {
                    vertices: mesh.vertices.len(),
                    textures,
                    normals,
                };
                let polygon = args
                    .iter()
                    .map(|t| corner(t, line, face, &counts))
                    .collect::<Result<Vec<usize>, MeshError>>()?;
                mesh.polygons.push(polygon);
                mesh.origins.push(Origin::Line(line));
            }
            "g" | "o" | "s" | "usemtl" | "mtllib" => {}
            other => {
                return Err(malformed(
                    line,
                    format!(
                        "unknown OBJ statement '{other}' (read: v, f; allowed: vn, vt, g, o, s, \
                         usemtl, mtllib)"
                    ),
                ))
            }
        }
        let over = too_many(mesh.vertices.len() as u64, MAX_VERTICES, "vertices")
            .or_else(|| too_many(mesh.polygons.len() as u64, MAX_POLYGONS, "faces"));
        if let Some(message) = over {
            return Err(malformed(line, format!("the file has {message}")));
        }
    }
    Ok(mesh)
}

/// How many vertices, texture coordinates and normals are defined so far.
struct Counts {
    vertices: usize,
    textures: usize,
    normals: usize,
}

/// Checks that `tokens` are between `range` exact numbers.
fn numbers(
    tokens: &[&str],
    range: std::ops::RangeInclusive<usize>,
    line: usize,
    usage: &str,
) -> Result<(), MeshError> {
    if !range.contains(&tokens.len()) {
        return Err(malformed(line, usage));
    }
    for t in tokens {
        coordinate(t, line)?;
    }
    Ok(())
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

/// The 0-based vertex index of one `f` token `i`, `i/t`, `i/t/n` or `i//n`; the texture and
/// normal references must exist too.
fn corner(token: &str, line: usize, face: PolygonRef, counts: &Counts) -> Result<usize, MeshError> {
    let parts: Vec<&str> = token.split('/').collect();
    let bad = || {
        malformed(
            line,
            format!("'{token}' is not a vertex reference (i, i/t, i/t/n or i//n)"),
        )
    };
    let (t, n) = match parts[..] {
        [_] => (None, None),
        [_, t] => (Some(t), None),
        [_, "", n] => (None, Some(n)),
        [_, t, n] => (Some(t), Some(n)),
        _ => return Err(bad()),
    };
    for (part, count, what) in [
        (t, counts.textures, "texture coordinate"),
        (n, counts.normals, "normal"),
    ] {
        if let Some(part) = part {
            let value: i64 = part.parse().map_err(|_| bad())?;
            if resolve(value, count).is_none() {
                return Err(malformed(
                    line,
                    format!("'{token}': {what} {value} does not exist ({count} defined so far)"),
                ));
            }
        }
    }
    let value: i64 = parts[0].parse().map_err(|_| bad())?;
    match resolve(value, counts.vertices) {
        Some(i) => Ok(i),
        None => Err(MeshError::new(MeshErrorKind::IndexOutOfRange {
            face,
            index: value,
            vertex_count: counts.vertices,
        })),
    }
}

/// The 0-based index of the OBJ reference `value` (1-based, or negative: counted back from
/// the `count` items defined so far), if it exists.
fn resolve(value: i64, count: usize) -> Option<usize> {
    let resolved = if value > 0 {
        usize::try_from(value - 1).ok()
    } else if value < 0 {
        usize::try_from(value.unsigned_abs())
            .ok()
            .and_then(|back| count.checked_sub(back))
    } else {
        None
    };
    resolved.filter(|&i| i < count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_index_forms_and_negative_indices() {
        let text = "v 0 0 0\nv 1 0 0\nvt 0 0\nvn 0 0 1\nv 0 1 0\nf 1/1 2/1/1 3//1\nf -1 -2 -3\n";
        let mesh = parse(text).unwrap();
        assert_eq!(mesh.polygons, vec![vec![0, 1, 2], vec![2, 1, 0]]);
        assert_eq!(mesh.origins, vec![Origin::Line(6), Origin::Line(7)]);
    }

    #[test]
    fn unknown_statements_and_bad_references_are_errors() {
        let head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
        let ok = format!(
            "{head}o t\ng a b\ns off\nusemtl m\nmtllib t.mtl\n\n# c\nf 1/1/1 2/1/1 3/-1/-1\n"
        );
        assert_eq!(parse(&ok).unwrap().polygons, vec![vec![0, 1, 2]]);
        let cases = [
            ("l 1 2", "unknown OBJ statement 'l'"),
            ("p 1", "unknown OBJ statement 'p'"),
            ("F 1 2 3", "unknown OBJ statement 'F'"),
            ("f 3/x/ 1 2", "'3/x/' is not a vertex reference"),
            ("f 3/ 1 2", "'3/' is not a vertex reference"),
            ("f 3// 1 2", "'3//' is not a vertex reference"),
            ("f 3/1/1/1 1 2", "'3/1/1/1' is not a vertex reference"),
            ("f 1/2 2 3", "texture coordinate 2 does not exist"),
            ("f 1//0 2 3", "normal 0 does not exist"),
            ("vn 0 0", "'vn x y z'"),
            ("vt 0 x", "'x' is not a number"),
        ];
        for (last, message) in cases {
            let e = parse(&format!("{head}{last}\n")).unwrap_err().to_string();
            assert!(e.contains("line 6") && e.contains(message), "{last}: {e}");
        }
    }

    #[test]
    fn index_zero_and_too_large_are_out_of_range() {
        let e = parse("v 0 0 0\nf 0 1 1\n").unwrap_err();
        assert!(e.to_string().contains("out of range"), "{e}");
        let e = parse("v 0 0 0\nf 1 -2 1\n").unwrap_err();
        assert!(e.to_string().contains("line 2"), "{e}");
    }
}
