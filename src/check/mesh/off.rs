//! OFF, strictly: `OFF` (the counts may follow on its line), `nv nf [ne]`, `nv` lines of
//! exactly three coordinates, `nf` lines `k i1 .. ik` optionally followed by a colour of 3
//! or 4 numbers, and nothing after the last face but comments and blank lines.

use super::{number, point, tokens, Mesh};

pub fn parse(source: &str) -> Result<Mesh, String> {
    let mut lines = source
        .lines()
        .enumerate()
        .map(|(k, line)| (k + 1, tokens(line)))
        .filter(|(_, t)| !t.is_empty());
    let (line, header) = lines.next().ok_or("empty file, expected OFF")?;
    if header[0] != "OFF" {
        return Err(format!("line {line}: expected OFF"));
    }
    let (line, counts) = if header.len() > 1 {
        (line, header[1..].to_vec())
    } else {
        lines.next().ok_or("the file ends before the counts")?
    };
    if !(2..=3).contains(&counts.len()) {
        return Err(format!("line {line}: expected 'vertices faces [edges]'"));
    }
    let count = |t: &str| {
        t.parse::<usize>()
            .map_err(|_| format!("line {line}: '{t}' is not a count"))
    };
    let (nv, nf) = (count(counts[0])?, count(counts[1])?);
    if let Some(edges) = counts.get(2) {
        count(edges)?;
    }
    let mut vertices = Vec::new();
    for k in 0..nv {
        let (line, t) = lines
            .next()
            .ok_or(format!("the file ends after {k} of {nv} vertices"))?;
        vertices.push(point(&t, line)?);
    }
    let mut polygons = Vec::new();
    for k in 0..nf {
        let (line, t) = lines
            .next()
            .ok_or(format!("the file ends after {k} of {nf} faces"))?;
        let n: usize = t[0]
            .parse()
            .map_err(|_| format!("line {line}: bad face size '{}'", t[0]))?;
        let colour = t.len().checked_sub(n + 1);
        if !matches!(colour, Some(0 | 3 | 4)) {
            return Err(format!(
                "line {line}: a face of {n} vertices takes {n} indices and an optional \
                 colour of 3 or 4 numbers, found {} tokens after the size",
                t.len() - 1
            ));
        }
        let mut polygon = Vec::new();
        for index in &t[1..=n] {
            let i: usize = index
                .parse()
                .map_err(|_| format!("line {line}: bad index '{index}'"))?;
            if i >= nv {
                return Err(format!(
                    "line {line}: index {i} out of range ({nv} vertices)"
                ));
            }
            polygon.push(i);
        }
        for c in &t[n + 1..] {
            number(c, line)?;
        }
        polygons.push(polygon);
    }
    if let Some((line, _)) = lines.next() {
        return Err(format!(
            "line {line}: content after the last of the {nf} faces"
        ));
    }
    Ok(Mesh { vertices, polygons })
}

#[cfg(test)]
mod tests {
    use super::*;

    const CUBE_HEADER: &str = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

    #[test]
    fn a_face_line_may_carry_a_colour_and_comments_may_follow() {
        let mesh = parse(&format!("{CUBE_HEADER}# end\n\n")).unwrap();
        assert_eq!(mesh.polygons, vec![vec![0, 1, 2]]);
        let coloured = CUBE_HEADER.replace("3 0 1 2", "3 0 1 2 255 0 0");
        assert!(parse(&coloured).is_ok());
        let counts_on_header = CUBE_HEADER.replace("OFF\n3 1 0", "OFF 3 1 0");
        assert!(parse(&counts_on_header).is_ok());
    }

    #[test]
    fn anything_else_is_an_error_naming_the_line() {
        let trailing = format!("{CUBE_HEADER}v 0 0 0\n");
        assert_eq!(
            parse(&trailing).unwrap_err(),
            "line 7: content after the last of the 1 faces"
        );
        let extra = format!("{CUBE_HEADER}3 0 1 2\n");
        assert!(parse(&extra)
            .unwrap_err()
            .starts_with("line 7: content after"));
        let two_extra = CUBE_HEADER.replace("3 0 1 2", "3 0 1 2 7 7");
        assert!(parse(&two_extra)
            .unwrap_err()
            .starts_with("line 6: a face of 3"));
        let short = CUBE_HEADER.replace("3 0 1 2", "3 0 1");
        assert!(parse(&short)
            .unwrap_err()
            .starts_with("line 6: a face of 3"));
        let four_coords = CUBE_HEADER.replace("1 0 0\n", "1 0 0 1\n");
        assert!(parse(&four_coords)
            .unwrap_err()
            .starts_with("line 4: expected three"));
        let bad_colour = CUBE_HEADER.replace("3 0 1 2", "3 0 1 2 red green blue");
        assert!(parse(&bad_colour).unwrap_err().starts_with("line 6:"));
        assert!(parse("OFF\n3 1 0 9\n")
            .unwrap_err()
            .starts_with("line 2: expected"));
        assert!(parse("OFF\n1 0\n0 0 0\n1 1 1\n")
            .unwrap_err()
            .starts_with("line 4"));
        assert!(parse("").is_err());
        assert!(parse("COFF\n")
            .unwrap_err()
            .starts_with("line 1: expected OFF"));
        let range = CUBE_HEADER.replace("3 0 1 2", "3 0 1 3");
        assert!(parse(&range).unwrap_err().contains("out of range"));
    }
}
