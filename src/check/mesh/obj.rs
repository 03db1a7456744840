//! OBJ, strictly: `v x y z [w]` and `f` with references `i`, `i/t`, `i//n` or `i/t/n`
//! (negative i counts back from the last vertex defined so far). Statements that do not
//! change the solid (`vn`, `vt`, `g`, `o`, `s`, `usemtl`, `mtllib`), comments and blank
//! lines are allowed; any other statement is an error.

use super::{number, tokens, Mesh};

/// Statements that are allowed and ignored.
const HARMLESS: [&str; 7] = ["vn", "vt", "g", "o", "s", "usemtl", "mtllib"];

pub fn parse(source: &str) -> Result<Mesh, String> {
    let mut vertices = Vec::new();
    let mut polygons = Vec::new();
    for (k, text) in source.lines().enumerate() {
        let line = k + 1;
        let t = tokens(text);
        match t.split_first() {
            None => {}
            Some((&"v", rest)) => vertices.push(vertex(rest, line)?),
            Some((&"f", rest)) => {
                let polygon = rest
                    .iter()
                    .map(|r| reference(r, line, vertices.len()))
                    .collect::<Result<Vec<usize>, String>>()?;
                polygons.push(polygon);
            }
            Some((s, _)) if HARMLESS.contains(s) => {}
            Some((s, _)) => return Err(format!("line {line}: unknown OBJ statement '{s}'")),
        }
    }
    Ok(Mesh { vertices, polygons })
}

/// `x y z [w]`, divided by a non-zero `w` when given.
fn vertex(t: &[&str], line: usize) -> Result<super::V, String> {
    if !(3..=4).contains(&t.len()) {
        return Err(format!("line {line}: a vertex is 'v x y z [w]'"));
    }
    let p = [
        number(t[0], line)?,
        number(t[1], line)?,
        number(t[2], line)?,
    ];
    match t.get(3) {
        None => Ok(p),
        Some(w) => {
            let inv = number(w, line)?
                .recip()
                .ok_or(format!("line {line}: the weight w is 0"))?;
            Ok(p.map(|c| c * &inv))
        }
    }
}

/// The 0-based vertex of a face reference, with the texture and normal parts checked.
fn reference(token: &str, line: usize, count: usize) -> Result<usize, String> {
    let bad = || format!("line {line}: bad vertex reference '{token}'");
    let parts: Vec<&str> = token.split('/').collect();
    let integer = |s: &str| s.parse::<i64>().ok();
    let well_formed = match parts.as_slice() {
        [_] => true,
        [_, t] => integer(t).is_some(),
        [_, t, n] => (t.is_empty() || integer(t).is_some()) && integer(n).is_some(),
        _ => false,
    };
    let i = integer(parts[0]).filter(|_| well_formed).ok_or_else(bad)?;
    let index = if i > 0 {
        usize::try_from(i - 1).ok()
    } else {
        usize::try_from(i.unsigned_abs())
            .ok()
            .and_then(|back| count.checked_sub(back))
    };
    match index {
        Some(index) if i != 0 && index < count => Ok(index),
        _ => Err(format!(
            "line {line}: vertex reference {i} out of range ({count} vertices so far)"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

    #[test]
    fn references_and_harmless_statements() {
        let text = format!(
            "# c\nmtllib m.mtl\no t\ng g\ns off\nusemtl x\n{TRIANGLE}vn 0 0 1\nvt 0 0\n\n\
             f 1/1/1 2//1 -1/1\n"
        );
        let mesh = parse(&text).unwrap();
        assert_eq!(mesh.polygons, vec![vec![0, 1, 2]]);
        let weighted = parse("v 2 4 6 2\n").unwrap();
        assert_eq!(weighted.vertices[0][2], crate::num::Q::from_int(3));
    }

    #[test]
    fn unknown_statements_and_bad_references_are_errors() {
        let off = parse("OFF\n3 1 0\n").unwrap_err();
        assert_eq!(off, "line 1: unknown OBJ statement 'OFF'");
        for (r, message) in [
            ("3/x/", "bad vertex reference '3/x/'"),
            ("3/", "bad vertex reference '3/'"),
            ("3//", "bad vertex reference '3//'"),
            ("3/1/1/1", "bad vertex reference"),
            ("x", "bad vertex reference"),
            ("0", "out of range"),
            ("4", "out of range"),
            ("-4", "out of range"),
        ] {
            let err = parse(&format!("{TRIANGLE}f 1 2 {r}\n")).unwrap_err();
            assert!(
                err.starts_with("line 4: ") && err.contains(message),
                "{r}: {err}"
            );
        }
        let err = parse(&format!("{TRIANGLE}l 1 2\n")).unwrap_err();
        assert_eq!(err, "line 4: unknown OBJ statement 'l'");
        assert!(parse("v 1 2\n")
            .unwrap_err()
            .starts_with("line 1: a vertex"));
        assert!(parse("v 1 2 3 0\n").unwrap_err().contains("w is 0"));
        // A face may only use vertices defined before it.
        assert!(parse("f 1 2 3\nv 0 0 0\n")
            .unwrap_err()
            .contains("out of range"));
    }
}
