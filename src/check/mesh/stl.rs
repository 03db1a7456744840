//! STL, strictly. A file is binary when its size is exactly 84 + 50 n for the count n in
//! bytes 80..84, and then it must not also read as ASCII STL (such bytes would be two
//! solids); otherwise it is ASCII: `solid [name]`, then per triangle `facet normal x y z`,
//! `outer loop`, three `vertex x y z`, `endloop`, `endfacet`, each on its own line, and
//! `endsolid [name]` with nothing after it but blank lines. Keywords are case-insensitive.

use super::{point, text, V};
use crate::num::Q;

pub fn parse(bytes: &[u8]) -> Result<Vec<[V; 3]>, String> {
    let announced = bytes
        .get(80..84)
        .map(|c| u64::from(u32::from_le_bytes([c[0], c[1], c[2], c[3]])));
    match announced {
        Some(n) if bytes.len() as u64 == 84 + 50 * n => {
            if ascii(bytes).is_ok() {
                return Err(format!(
                    "the file reads both as binary STL ({n} triangles) and as ASCII STL"
                ));
            }
            binary(bytes)
        }
        // Not binary by its size, and not text: say so, or a binary file whose size does not
        // match its count is reported as bad ASCII.
        Some(n) if std::str::from_utf8(bytes).is_err() => ascii(bytes).map_err(|e| {
            format!(
                "not a binary STL (its header announces {n} triangles, {} bytes, the file has \
                 {}) and not an ASCII STL ({e})",
                84 + 50 * n,
                bytes.len()
            )
        }),
        _ => ascii(bytes),
    }
}

fn binary(bytes: &[u8]) -> Result<Vec<[V; 3]>, String> {
    let float = |at: usize| {
        let b = &bytes[at..at + 4];
        let x = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        Q::from_f64_exact(f64::from(x)).ok_or(format!("binary STL: non-finite number at byte {at}"))
    };
    let mut triangles = Vec::new();
    for base in (84..bytes.len()).step_by(50) {
        let corner = |k: usize| -> Result<V, String> {
            let at = base + 12 + 12 * k;
            Ok([float(at)?, float(at + 4)?, float(at + 8)?])
        };
        triangles.push([corner(0)?, corner(1)?, corner(2)?]);
    }
    Ok(triangles)
}

/// The next non-blank line, which must start with the words of `what` and then hold
/// exactly `arity` more tokens (any number when `None`); returns those tokens.
fn expect<'a>(
    lines: &mut impl Iterator<Item = (usize, Vec<&'a str>)>,
    what: &str,
    arity: Option<usize>,
) -> Result<(usize, Vec<&'a str>), String> {
    let (line, t) = lines.next().ok_or(format!(
        "ASCII STL: the file ends where '{what}' is expected"
    ))?;
    let words: Vec<&str> = what.split(' ').collect();
    let starts =
        t.len() >= words.len() && t.iter().zip(&words).all(|(a, b)| a.eq_ignore_ascii_case(b));
    if !starts || arity.is_some_and(|n| t.len() != words.len() + n) {
        return Err(format!("line {line}: expected '{what}'"));
    }
    Ok((line, t[words.len()..].to_vec()))
}

fn ascii(bytes: &[u8]) -> Result<Vec<[V; 3]>, String> {
    let source = text(bytes)?;
    let mut lines = source
        .lines()
        .enumerate()
        .map(|(k, l)| (k + 1, l.split_whitespace().collect::<Vec<_>>()))
        .filter(|(_, t)| !t.is_empty());
    let (line, _) = expect(&mut lines, "solid", None)?;
    if line != 1 {
        return Err(format!("line {line}: 'solid' must be the first line"));
    }
    let mut triangles = Vec::new();
    loop {
        let (line, t) = lines
            .next()
            .ok_or("ASCII STL: the file ends before 'endsolid'")?;
        let is = |k: usize, word: &str| t.get(k).is_some_and(|w| w.eq_ignore_ascii_case(word));
        if is(0, "endsolid") {
            break;
        }
        if !(is(0, "facet") && is(1, "normal")) {
            return Err(format!(
                "line {line}: expected 'facet normal' or 'endsolid'"
            ));
        }
        point(&t[2..], line)?;
        expect(&mut lines, "outer loop", Some(0))?;
        let mut corners = Vec::new();
        for _ in 0..3 {
            let (line, c) = expect(&mut lines, "vertex", Some(3))?;
            corners.push(point(&c, line)?);
        }
        expect(&mut lines, "endloop", Some(0))?;
        expect(&mut lines, "endfacet", Some(0))?;
        let [a, b, c]: [V; 3] = corners
            .try_into()
            .map_err(|_| "a facet needs three vertices".to_string())?;
        triangles.push([a, b, c]);
    }
    if let Some((line, _)) = lines.next() {
        return Err(format!("line {line}: content after 'endsolid'"));
    }
    Ok(triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FACET: &str = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n\
                         vertex 0 1 0\nendloop\nendfacet\n";

    fn solid(body: &str) -> Vec<u8> {
        format!("solid t\n{body}endsolid t\n").into_bytes()
    }

    #[test]
    fn a_binary_file_of_the_wrong_size_is_not_called_bad_text() {
        let mut bytes = vec![0u8; 80];
        bytes.extend_from_slice(&u32::MAX.to_le_bytes());
        assert_eq!(
            parse(&bytes).unwrap_err(),
            "not a binary STL (its header announces 4294967295 triangles, 214748364834 bytes, \
             the file has 84) and not an ASCII STL (line 1: not UTF-8 text)"
        );
        // An ASCII file with an error keeps the ASCII message alone.
        let typo = String::from_utf8(solid(FACET))
            .unwrap()
            .replace("endloop", "endlop");
        assert!(typo.len() >= 84);
        assert_eq!(
            parse(typo.as_bytes()).unwrap_err(),
            "line 7: expected 'endloop'"
        );
    }

    #[test]
    fn ascii_facets_in_any_case() {
        assert_eq!(parse(&solid(FACET)).unwrap().len(), 1);
        let upper = String::from_utf8(solid(FACET)).unwrap().to_uppercase();
        assert_eq!(parse(upper.as_bytes()).unwrap().len(), 1);
    }

    #[test]
    fn a_facet_without_its_loop_or_with_extra_content_is_an_error() {
        let no_loop = FACET.replace("outer loop\n", "").replace("endloop\n", "");
        assert_eq!(
            parse(&solid(&no_loop)).unwrap_err(),
            "line 3: expected 'outer loop'"
        );
        let no_endloop = FACET.replace("endloop\n", "");
        assert_eq!(
            parse(&solid(&no_endloop)).unwrap_err(),
            "line 7: expected 'endloop'"
        );
        let four = FACET.replace("endloop", "vertex 1 1 1\nendloop");
        assert!(parse(&solid(&four))
            .unwrap_err()
            .starts_with("line 7: expected 'endloop'"));
        let mut trailing = solid(FACET);
        trailing.extend_from_slice(b"v 0 0 0\n");
        assert_eq!(
            parse(&trailing).unwrap_err(),
            "line 10: content after 'endsolid'"
        );
        let unended = format!("solid t\n{FACET}");
        assert!(parse(unended.as_bytes()).unwrap_err().contains("file ends"));
        let junk = solid(&format!("{FACET}color 1 2 3\n"));
        assert!(parse(&junk)
            .unwrap_err()
            .starts_with("line 9: expected 'facet normal'"));
    }

    /// A binary STL of the given triangles.
    fn binary_file(header: &[u8], triangles: &[[[f32; 3]; 3]]) -> Vec<u8> {
        let mut bytes = header.to_vec();
        bytes.resize(80, b' ');
        bytes.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
        for t in triangles {
            bytes.extend_from_slice(&[0; 12]);
            for c in t.iter().flatten() {
                bytes.extend_from_slice(&c.to_le_bytes());
            }
            bytes.extend_from_slice(&[0; 2]);
        }
        bytes
    }

    #[test]
    fn binary_triangles_are_exact_and_sizes_must_match() {
        let t = [[0.1f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let bytes = binary_file(b"solid but binary", &[t]);
        let read = parse(&bytes).unwrap();
        assert_eq!(read[0][0][0], Q::from_f64_exact(f64::from(0.1f32)).unwrap());
        let mut longer = bytes.clone();
        longer.push(0);
        // Not binary by size, and not ASCII STL either.
        assert!(parse(&longer).is_err());
        let mut nan = bytes;
        nan[96..100].copy_from_slice(&f32::NAN.to_le_bytes());
        assert!(parse(&nan)
            .unwrap_err()
            .contains("non-finite number at byte 96"));
    }

    #[test]
    fn bytes_that_read_as_both_kinds_are_refused() {
        // 84 bytes whose count (bytes 80..84) is 0: binary with no triangle by size. As
        // text, 'solid aaa...' with its four NUL bytes and no 'endsolid' is not ASCII STL.
        let mut bytes = b"solid ".to_vec();
        bytes.resize(80, b'a');
        bytes.extend_from_slice(&[0, 0, 0, 0]);
        assert!(parse(&bytes).unwrap().is_empty());
        // The same size and count, but the text is a complete ASCII STL of no triangle
        // ('endsolid' named by the four NUL bytes): refused, whichever reading is meant.
        let mut both = b"solid ".to_vec();
        both.resize(70, b'a');
        both.extend_from_slice(b"\nendsolid ");
        both.extend_from_slice(&[0, 0, 0, 0]);
        assert_eq!(both.len(), 84);
        let err = parse(&both).unwrap_err();
        assert!(
            err.contains("both as binary STL (0 triangles) and as ASCII"),
            "{err}"
        );
    }
}
