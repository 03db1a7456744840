//! OFF reader: `OFF`, counts `nv nf [ne]`, `nv` vertex lines `x y z`, `nf` face lines
//! `k i1 .. ik [colour]` (a colour is 3 or 4 numbers), and nothing after the last face.
//! `#` starts a comment; blank lines are skipped. Anything else is an error.

use super::{
    coordinate, malformed, too_many, MeshError, MeshErrorKind, Origin, PolygonRef, RawMesh,
    MAX_POLYGONS, MAX_VERTICES,
};
use crate::linalg::Vec3;

/// Parses OFF text.
pub fn parse(text: &str) -> Result<RawMesh, MeshError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.split('#').next().unwrap_or("").trim()))
        .filter(|(_, l)| !l.is_empty());
    let last_line = text.lines().count().max(1);
    let (header_line, header) = lines
        .next()
        .ok_or_else(|| malformed(last_line, "empty file, expected 'OFF'"))?;
    let mut header_tokens = header.split_whitespace();
    if header_tokens.next() != Some("OFF") {
        return Err(malformed(header_line, "expected 'OFF' header"));
    }
    let rest: Vec<&str> = header_tokens.collect();
    let (counts_line, counts): (usize, Vec<&str>) = if rest.is_empty() {
        let (n, l) = lines
            .next()
            .ok_or_else(|| malformed(last_line, "missing vertex and face counts"))?;
        (n, l.split_whitespace().collect())
    } else {
        (header_line, rest)
    };
    if counts.len() != 2 && counts.len() != 3 {
        return Err(malformed(counts_line, "expected 'vertices faces [edges]'"));
    }
    let count = |t: &str| {
        t.parse::<usize>()
            .map_err(|_| malformed(counts_line, format!("'{t}' is not a count")))
    };
    let nv = count(counts[0])?;
    let nf = count(counts[1])?;
    if let Some(edges) = counts.get(2) {
        count(edges)?;
    }
    let over = too_many(nv as u64, MAX_VERTICES, "vertices")
        .or_else(|| too_many(nf as u64, MAX_POLYGONS, "faces"));
    if let Some(message) = over {
        return Err(malformed(
            counts_line,
            format!("the file declares {message}"),
        ));
    }
    let mut mesh = RawMesh::default();
    for k in 0..nv {
        let (line, l) = lines
            .next()
            .ok_or_else(|| malformed(last_line, format!("file ends after {k} of {nv} vertices")))?;
        let tokens: Vec<&str> = l.split_whitespace().collect();
        if tokens.len() != 3 {
            return Err(malformed(
                line,
                format!(
                    "a vertex is three coordinates 'x y z', found {} tokens",
                    tokens.len()
                ),
            ));
        }
        mesh.vertices.push(Vec3::new(
            coordinate(tokens[0], line)?,
            coordinate(tokens[1], line)?,
            coordinate(tokens[2], line)?,
        ));
    }
    for k in 0..nf {
        let (line, l) = lines
            .next()
            .ok_or_else(|| malformed(last_line, format!("file ends after {k} of {nf} faces")))?;
        let tokens: Vec<&str> = l.split_whitespace().collect();
        let n: usize = tokens
            .first()
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| malformed(line, "a face starts with its vertex count"))?;
        if tokens.len() < n + 1 {
            return Err(malformed(
                line,
                format!(
                    "face {k} announces {n} vertices but lists {}",
                    tokens.len() - 1
                ),
            ));
        }
        let colour = &tokens[n + 1..];
        if !colour.is_empty() && colour.len() != 3 && colour.len() != 4 {
            return Err(malformed(
                line,
                format!(
                    "face {k} has {} tokens after its {n} vertex indices (a colour is 3 or 4 numbers)",
                    colour.len()
                ),
            ));
        }
        for t in colour {
            coordinate(t, line)?;
        }
        let mut polygon = Vec::with_capacity(n);
        for t in &tokens[1..=n] {
            let index: i64 = t
                .parse()
                .map_err(|_| malformed(line, format!("'{t}' is not a vertex index")))?;
            let face = PolygonRef {
                index: k,
                origin: Origin::Line(line),
            };
            match usize::try_from(index) {
                Ok(i) if i < nv => polygon.push(i),
                _ => {
                    return Err(MeshError::new(MeshErrorKind::IndexOutOfRange {
                        face,
                        index,
                        vertex_count: nv,
                    }))
                }
            }
        }
        mesh.polygons.push(polygon);
        mesh.origins.push(Origin::Line(line));
    }
    if let Some((line, _)) = lines.next() {
        return Err(malformed(
            line,
            format!("content after the {nf} declared faces"),
        ));
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::Q;

    #[test]
    fn reads_exact_coordinates_and_faces() {
        let text = "OFF\n# comment\n3 1 0\n0.1 0 0\n0 1/3 0\n0 0 1e-2\n3 0 1 2\n";
        let mesh = parse(text).unwrap();
        assert_eq!(mesh.vertices[0].0[0], Q::new(1, 10).unwrap());
        assert_eq!(mesh.vertices[1].0[1], Q::new(1, 3).unwrap());
        assert_eq!(mesh.vertices[2].0[2], Q::new(1, 100).unwrap());
        assert_eq!(mesh.polygons, vec![vec![0, 1, 2]]);
        assert_eq!(mesh.origins, vec![Origin::Line(7)]);
    }

    #[test]
    fn errors_name_the_line() {
        let bad = parse("OFF\n3 1 0\n0 0 0\n1 x 0\n0 0 1\n3 0 1 2\n").unwrap_err();
        assert!(bad.to_string().contains("line 4"), "{bad}");
        let range = parse("OFF\n3 1 0\n0 0 0\n1 0 0\n0 0 1\n3 0 1 7\n").unwrap_err();
        assert!(range.to_string().contains("out of range"), "{range}");
        assert!(range.to_string().contains("line 6"), "{range}");
        let short = parse("OFF\n3 2 0\n0 0 0\n1 0 0\n0 0 1\n3 0 1 2\n").unwrap_err();
        assert!(short.to_string().contains("1 of 2 faces"), "{short}");
    }

    #[test]
    fn nothing_but_the_declared_data() {
        let base = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0 1\n3 0 1 2";
        assert!(parse(&format!("{base}\n\n# end\n")).is_ok());
        assert!(parse(&format!("{base} 255 0 0\n")).is_ok());
        assert!(parse(&format!("{base} 1 0 0 1/2\n")).is_ok());
        let cases = [
            (
                format!("{base}\n3 0 1 2\n"),
                "line 7",
                "after the 1 declared faces",
            ),
            (format!("{base} 7\n"), "line 6", "1 tokens after"),
            (format!("{base} red green blue\n"), "line 6", "'red'"),
            (
                base.replace("1 0 0\n", "1 0 0 1\n"),
                "line 4",
                "found 4 tokens",
            ),
            (
                base.replace("3 1 0", "3 1 0 5"),
                "line 2",
                "'vertices faces [edges]'",
            ),
            (
                base.replace("3 1 0", "3 1 x"),
                "line 2",
                "'x' is not a count",
            ),
        ];
        for (text, line, message) in cases {
            let e = parse(&text).unwrap_err().to_string();
            assert!(e.contains(line) && e.contains(message), "{text:?}: {e}");
        }
    }
}
