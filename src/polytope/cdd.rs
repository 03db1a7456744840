//! cdd / lrslib / polymake text files: `.ine` (H-representation) and `.ext`
//! (V-representation).
//!
//! ```text
//! optional name line
//! * comments start with '*'
//! H-representation            (or V-representation; H is the default)
//! linearity k i1 .. ik        (optional: rows i1..ik, 1-based, are equalities / lines)
//! begin
//!  m n rational               (m rows of n = d + 1 numbers; integer, rational or real)
//!  b -a1 .. -ad               (H: the row b - a.x >= 0, our a.x <= b)
//!  t x1 .. xd                 (V: t = 1 a point, t = 0 a ray, or a line if in linearity)
//! end
//! options lines (ignored)
//! ```
//! Numbers are read exactly: `real` decimals such as `0.1` are the rational 1/10. Writing
//! is deterministic: equalities first (as the `linearity` rows), then inequalities, in the
//! order stored.

use super::hrep::{HPolytope, Inequality};
use super::vrep::VPolytope;
use crate::num::Q;
use std::fmt;
use std::fmt::Write as _;

/// What went wrong reading a cdd file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CddErrorKind {
    /// The file ended before `begin`, the size line, all rows, or `end`.
    Truncated(String),
    /// A number could not be read exactly.
    BadNumber(String),
    /// A non-integer in a file whose number type is `integer`.
    NotInteger(String),
    /// A row has the wrong number of entries.
    RowLength { expected: usize, found: usize },
    /// The `m n type` line is malformed.
    BadSize(String),
    /// The number of rows differs from the header's `m`.
    RowCount { declared: usize, found: usize },
    /// The `linearity` line is malformed or names a row that does not exist.
    BadLinearity(String),
    /// The file is of the other representation (V instead of H or back).
    WrongRepresentation(String),
    /// Anything else that is not part of the format.
    Unexpected(String),
}

/// An error with the 1-based line it was found on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CddError {
    pub line: usize,
    pub kind: CddErrorKind,
}

impl fmt::Display for CddError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: ", self.line)?;
        match &self.kind {
            CddErrorKind::Truncated(what) => write!(f, "file ends early: {what}"),
            CddErrorKind::BadNumber(text) => write!(f, "bad number `{text}`"),
            CddErrorKind::NotInteger(text) => {
                write!(
                    f,
                    "`{text}` is not an integer but the number type is integer"
                )
            }
            CddErrorKind::RowLength { expected, found } => {
                write!(
                    f,
                    "row has {found} entries, expected {expected} (n from the size line)"
                )
            }
            CddErrorKind::BadSize(what) => write!(f, "bad size line: {what}"),
            CddErrorKind::RowCount { declared, found } => write!(
                f,
                "size line declares m = {declared} rows but {found} rows were given"
            ),
            CddErrorKind::BadLinearity(what) => write!(f, "bad linearity line: {what}"),
            CddErrorKind::WrongRepresentation(what) => write!(f, "wrong representation: {what}"),
            CddErrorKind::Unexpected(what) => write!(f, "{what}"),
        }
    }
}

impl std::error::Error for CddError {}

/// Which kind of matrix a file holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Representation {
    H,
    V,
}

/// The number type named on the size line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumberType {
    Integer,
    Rational,
    Real,
}

/// A cdd matrix as read, before interpretation as H or V data.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CddMatrix {
    pub name: Option<String>,
    pub representation: Representation,
    pub number_type: NumberType,
    /// 0-based indices of the linearity rows, sorted.
    pub linearity: Vec<usize>,
    /// Each row has `n = d + 1` entries.
    pub rows: Vec<Vec<Q>>,
    pub columns: usize,
}

fn err(line: usize, kind: CddErrorKind) -> CddError {
    CddError { line, kind }
}

fn is_comment_or_blank(text: &str) -> bool {
    let t = text.trim();
    t.is_empty() || t.starts_with('*')
}

fn parse_count(token: &str, line: usize, what: &str) -> Result<usize, CddError> {
    token.parse::<usize>().map_err(|_| {
        err(
            line,
            CddErrorKind::BadSize(format!("{what} `{token}` is not a count")),
        )
    })
}

/// Parses `linearity k i1 .. ik` (1-based) into sorted 0-based indices (checked later).
fn parse_linearity(rest: &[&str], line: usize) -> Result<Vec<usize>, CddError> {
    let bad = |what: String| err(line, CddErrorKind::BadLinearity(what));
    let (count, indices) = rest
        .split_first()
        .ok_or_else(|| bad("missing the count k".into()))?;
    let k: usize = count
        .parse()
        .map_err(|_| bad(format!("count `{count}` is not a number")))?;
    if indices.len() != k {
        return Err(bad(format!("says {k} rows but lists {}", indices.len())));
    }
    let mut out = Vec::with_capacity(k);
    for token in indices {
        let i: usize = token
            .parse()
            .map_err(|_| bad(format!("row index `{token}` is not a number")))?;
        if i == 0 {
            return Err(bad("row indices start at 1".into()));
        }
        out.push(i - 1);
    }
    out.sort_unstable();
    if out.windows(2).any(|w| w[0] == w[1]) {
        return Err(bad("a row is listed twice".into()));
    }
    Ok(out)
}

fn parse_number(token: &str, number_type: NumberType, line: usize) -> Result<Q, CddError> {
    let value = Q::parse(token).map_err(|_| err(line, CddErrorKind::BadNumber(token.into())))?;
    if number_type == NumberType::Integer && !value.is_integer() {
        return Err(err(line, CddErrorKind::NotInteger(token.into())));
    }
    Ok(value)
}

/// Reads the size line `m n type`.
fn parse_size(text: &str, line: usize) -> Result<(usize, usize, NumberType), CddError> {
    let tokens: Vec<&str> = text.split_whitespace().collect();
    let [m, n, kind] = tokens.as_slice() else {
        return Err(err(
            line,
            CddErrorKind::BadSize(format!(
                "expected `m n integer|rational|real`, found `{}`",
                text.trim()
            )),
        ));
    };
    let m = parse_count(m, line, "m")?;
    let n = parse_count(n, line, "n")?;
    if n == 0 {
        return Err(err(
            line,
            CddErrorKind::BadSize("n must be at least 1".into()),
        ));
    }
    let number_type = match *kind {
        "integer" => NumberType::Integer,
        "rational" => NumberType::Rational,
        "real" => NumberType::Real,
        other => {
            return Err(err(
                line,
                CddErrorKind::BadSize(format!(
                    "number type `{other}` is not integer, rational or real"
                )),
            ))
        }
    };
    Ok((m, n, number_type))
}

/// Reads a cdd matrix (either representation).
pub fn read_matrix(text: &str) -> Result<CddMatrix, CddError> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    let mut name = None;
    let mut representation = Representation::H;
    let mut linearity: Option<(usize, Vec<usize>)> = None;
    let mut last_line = 0;
    // Preamble, up to `begin`.
    loop {
        let Some((line, content)) = lines.next() else {
            let (line, what) = if text.trim().is_empty() {
                (1, "the file is empty (no `begin` line)")
            } else {
                (last_line, "no `begin` line")
            };
            return Err(err(line, CddErrorKind::Truncated(what.into())));
        };
        last_line = line;
        if is_comment_or_blank(content) {
            continue;
        }
        let tokens: Vec<&str> = content.split_whitespace().collect();
        match tokens.first().copied() {
            Some("begin") => break,
            Some("H-representation") => representation = Representation::H,
            Some("V-representation") => representation = Representation::V,
            Some("linearity") => linearity = Some((line, parse_linearity(&tokens[1..], line)?)),
            _ if name.is_none() => name = Some(content.trim().to_string()),
            _ => {}
        }
    }
    // Size line.
    let (m, n, number_type) = loop {
        let Some((line, content)) = lines.next() else {
            return Err(err(
                last_line,
                CddErrorKind::Truncated("no size line `m n type` after `begin`".into()),
            ));
        };
        last_line = line;
        if !is_comment_or_blank(content) {
            break parse_size(content, line)?;
        }
    };
    // Rows, then `end`. The rows are stored as they come: `m` is only a claim (a size line
    // may declare 10^10 rows), checked against the rows actually given.
    let mut rows: Vec<Vec<Q>> = Vec::new();
    loop {
        let Some((line, content)) = lines.next() else {
            return Err(err(
                last_line,
                CddErrorKind::Truncated(format!("no `end` line ({} of {m} rows read)", rows.len())),
            ));
        };
        last_line = line;
        if is_comment_or_blank(content) {
            continue;
        }
        let tokens: Vec<&str> = content.split_whitespace().collect();
        if tokens.first() == Some(&"end") {
            if rows.len() != m {
                return Err(err(
                    line,
                    CddErrorKind::RowCount {
                        declared: m,
                        found: rows.len(),
                    },
                ));
            }
            break;
        }
        if rows.len() == m {
            return Err(err(
                line,
                CddErrorKind::RowCount {
                    declared: m,
                    found: m + 1,
                },
            ));
        }
        if tokens.len() != n {
            return Err(err(
                line,
                CddErrorKind::RowLength {
                    expected: n,
                    found: tokens.len(),
                },
            ));
        }
        let row = tokens
            .iter()
            .map(|t| parse_number(t, number_type, line))
            .collect::<Result<Vec<Q>, CddError>>()?;
        rows.push(row);
    }
    let linearity = match linearity {
        None => Vec::new(),
        Some((line, indices)) => {
            if let Some(&bad) = indices.iter().find(|&&i| i >= m) {
                return Err(err(
                    line,
                    CddErrorKind::BadLinearity(format!("row {} does not exist (m = {m})", bad + 1)),
                ));
            }
            indices
        }
    };
    Ok(CddMatrix {
        name,
        representation,
        number_type,
        linearity,
        rows,
        columns: n,
    })
}

/// Reads an `.ine` file: the H-representation `b - A x >= 0` as rows `A x <= b`.
pub fn read_ine(text: &str) -> Result<HPolytope, CddError> {
    let matrix = read_matrix(text)?;
    if matrix.representation != Representation::H {
        return Err(err(
            1,
            CddErrorKind::WrongRepresentation("expected an H-representation, found V".into()),
        ));
    }
    Ok(hpolytope_of(&matrix))
}

/// The H-polytope of a matrix read as H-representation.
pub fn hpolytope_of(matrix: &CddMatrix) -> HPolytope {
    let dim = matrix.columns - 1;
    let mut p = HPolytope::new(dim);
    for (i, row) in matrix.rows.iter().enumerate() {
        let rhs = row[0].clone();
        let coeffs = row[1..].iter().map(|v| -v.clone()).collect();
        let ineq = Inequality::new(coeffs, rhs);
        if matrix.linearity.binary_search(&i).is_ok() {
            p.equalities.push(ineq);
        } else {
            p.inequalities.push(ineq);
        }
    }
    p
}

/// Reads an `.ext` file. Rows `t x` with `t > 0` are the points `x / t`, `t = 0` rays;
/// linearity rows are lines and must have `t = 0`.
pub fn read_ext(text: &str) -> Result<VPolytope, CddError> {
    let matrix = read_matrix(text)?;
    if matrix.representation != Representation::V {
        return Err(err(
            1,
            CddErrorKind::WrongRepresentation("expected `V-representation` before `begin`".into()),
        ));
    }
    let dim = matrix.columns - 1;
    let mut v = VPolytope::new(dim);
    for (i, row) in matrix.rows.iter().enumerate() {
        let t = &row[0];
        let rest: Vec<Q> = row[1..].to_vec();
        let is_line = matrix.linearity.binary_search(&i).is_ok();
        if is_line {
            if !t.is_zero() {
                return Err(err(
                    1,
                    CddErrorKind::BadLinearity(format!(
                        "row {} is a line but its first entry is {t}, not 0",
                        i + 1
                    )),
                ));
            }
            v.lines.push(rest);
        } else if t.is_zero() {
            v.rays.push(rest);
        } else if t.is_positive() {
            let inv = t.recip().unwrap_or_else(Q::one);
            v.points.push(rest.iter().map(|x| x * &inv).collect());
        } else {
            return Err(err(
                1,
                CddErrorKind::Unexpected(format!(
                    "row {} has a negative first entry {t} (a point needs t > 0)",
                    i + 1
                )),
            ));
        }
    }
    Ok(v)
}

fn write_matrix(
    out: &mut String,
    name: Option<&str>,
    header: &str,
    linearity_count: usize,
    rows: &[Vec<Q>],
    columns: usize,
) {
    if let Some(name) = name {
        let _ = writeln!(out, "{}", name.replace('\n', " "));
    }
    let _ = writeln!(out, "{header}");
    if linearity_count > 0 {
        let indices: Vec<String> = (1..=linearity_count).map(|i| i.to_string()).collect();
        let _ = writeln!(out, "linearity {linearity_count} {}", indices.join(" "));
    }
    let all_integer = rows.iter().flatten().all(Q::is_integer);
    let kind = if all_integer { "integer" } else { "rational" };
    let _ = writeln!(out, "begin");
    let _ = writeln!(out, "{} {} {kind}", rows.len(), columns);
    for row in rows {
        for v in row {
            let _ = write!(out, " {v}");
        }
        out.push('\n');
    }
    let _ = writeln!(out, "end");
}

fn cdd_row(row: &Inequality) -> Vec<Q> {
    let mut v = Vec::with_capacity(row.coeffs.len() + 1);
    v.push(row.rhs.clone());
    v.extend(row.coeffs.iter().map(|c| -c.clone()));
    v
}

/// Writes an `.ine` file: equalities first (the `linearity` rows), then inequalities.
pub fn write_ine(p: &HPolytope, name: Option<&str>) -> String {
    let rows: Vec<Vec<Q>> = p
        .equalities
        .iter()
        .chain(&p.inequalities)
        .map(cdd_row)
        .collect();
    let mut out = String::new();
    write_matrix(
        &mut out,
        name,
        "H-representation",
        p.equalities.len(),
        &rows,
        p.dim + 1,
    );
    out
}

/// Writes an `.ext` file: lines first (the `linearity` rows), then points, then rays.
pub fn write_ext(v: &VPolytope, name: Option<&str>) -> String {
    let with = |t: Q, x: &Vec<Q>| {
        let mut row = vec![t];
        row.extend(x.iter().cloned());
        row
    };
    let rows: Vec<Vec<Q>> = v
        .lines
        .iter()
        .map(|l| with(Q::zero(), l))
        .chain(v.points.iter().map(|p| with(Q::one(), p)))
        .chain(v.rays.iter().map(|r| with(Q::zero(), r)))
        .collect();
    let mut out = String::new();
    write_matrix(
        &mut out,
        name,
        "V-representation",
        v.lines.len(),
        &rows,
        v.dim + 1,
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: &str = "square\n* the unit square\nH-representation\nbegin\n4 3 rational\n0 1 0\n0 0 1\n1 -1 0\n1 0 -1\nend\nincidence\n";

    #[test]
    fn reads_a_square() {
        let p = read_ine(SQUARE).unwrap();
        assert_eq!(p.dim, 2);
        // 0 + x >= 0 is -x <= 0.
        assert_eq!(p.inequalities[0], Inequality::from_ints(&[-1, 0], 0));
        assert_eq!(p.inequalities[2], Inequality::from_ints(&[1, 0], 1));
        let m = read_matrix(SQUARE).unwrap();
        assert_eq!(m.name.as_deref(), Some("square"));
    }

    #[test]
    fn real_decimals_are_exact() {
        let text = "begin\n1 2 real\n0.1 -2.5e-1\nend\n";
        let p = read_ine(text).unwrap();
        assert_eq!(p.inequalities[0].rhs, Q::new(1, 10).unwrap());
        assert_eq!(p.inequalities[0].coeffs[0], Q::new(1, 4).unwrap());
    }

    #[test]
    fn linearity_rows_become_equalities() {
        let text = "H-representation\nlinearity 1 2\nbegin\n2 3 integer\n1 -1 0\n0 1 -1\nend\n";
        let p = read_ine(text).unwrap();
        assert_eq!(p.equalities, vec![Inequality::from_ints(&[-1, 1], 0)]);
        assert_eq!(p.inequalities, vec![Inequality::from_ints(&[1, 0], 1)]);
    }

    #[test]
    fn errors_name_the_line() {
        let cases = [
            ("begin\n2 3 rational\n1 0 0\n", 3, "file ends early"),
            (
                "begin\n2 3 rational\n1 0\n0 1 1\nend\n",
                3,
                "row has 2 entries",
            ),
            ("begin\n1 3 rational\n1 x 0\nend\n", 3, "bad number `x`"),
            ("begin\n2 3 rational\n1 0 0\nend\n", 4, "declares m = 2"),
            (
                "begin\n1 3 rational\n1 0 0\n1 0 0\nend\n",
                4,
                "declares m = 1",
            ),
            ("begin\n1 3 float\n1 0 0\nend\n", 2, "number type `float`"),
            ("begin\n1 3 integer\n1/2 0 0\nend\n", 3, "not an integer"),
            (
                "linearity 1 5\nbegin\n1 3 rational\n1 0 0\nend\n",
                1,
                "row 5 does not exist",
            ),
            ("H-representation\n", 1, "no `begin`"),
            ("", 1, "the file is empty"),
            ("\n\n", 1, "the file is empty"),
            (
                "begin\n10000000000 3 rational\n1 0 0\nend\n",
                4,
                "declares m = 10000000000 rows but 1 rows",
            ),
        ];
        for (text, line, message) in cases {
            let e = read_ine(text).unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.to_string().contains(message), "{text:?}: {e}");
        }
    }

    #[test]
    fn writing_is_exact_and_reads_back() {
        let mut p = HPolytope::from_inequalities(
            2,
            vec![Inequality::new(
                vec![Q::new(1, 3).unwrap(), Q::zero()],
                Q::one(),
            )],
        );
        p.equalities.push(Inequality::from_ints(&[1, 1], 0));
        let text = write_ine(&p, Some("t"));
        assert_eq!(
            text,
            "t\nH-representation\nlinearity 1 1\nbegin\n2 3 rational\n 0 -1 -1\n 1 -1/3 0\nend\n"
        );
        assert_eq!(read_ine(&text).unwrap(), p);
    }

    #[test]
    fn ext_round_trip() {
        let mut v = VPolytope::new(2);
        v.points.push(vec![Q::zero(), Q::new(1, 2).unwrap()]);
        v.rays.push(vec![Q::one(), Q::zero()]);
        v.lines.push(vec![Q::zero(), Q::one()]);
        let text = write_ext(&v, None);
        assert_eq!(read_ext(&text).unwrap(), v);
        let scaled = "V-representation\nbegin\n1 3 integer\n2 1 4\nend\n";
        let w = read_ext(scaled).unwrap();
        assert_eq!(w.points, vec![vec![Q::new(1, 2).unwrap(), Q::from_int(2)]]);
    }
}
