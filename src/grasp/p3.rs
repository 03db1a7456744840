//! Condition P3, exactly: four friction pyramids whose every choice of internal directions
//! positively spans R^3 (SPEC section 4, the paper's Definition 6 applied to pyramids).
//!
//! Four vectors u_0..u_3 positively span R^3 iff the cofactors
//! lambda_i = (-1)^i det(u_j, j != i) are all non-zero and of one sign; then
//! sum_i lambda_i u_i = 0 is the strictly positive combination (up to a global sign). By
//! multilinearity of the determinant it suffices to check every choice of one edge from each
//! pyramid (m^4 choices): if all of them pass, each cofactor keeps one strict sign over all
//! non-zero directions of the pyramids.

use super::friction::{inscribed_pyramid, FrictionError, Pyramid};
use super::object::Object;
use crate::linalg::Vec3;
use crate::num::{Sign, Q};
use num_bigint::BigInt;
use num_traits::One;
use std::fmt;

/// The answer of a P3 test.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum P3Result {
    /// Every choice of directions positively spans R^3; `sign` is the common sign of the
    /// cofactors (a property of the ordering of the four pyramids, not of the geometry).
    Holds { sign: Sign },
    /// A failing choice (found in `O(m^3)`, not necessarily the first in lexicographic
    /// order).
    Fails(P3Failure),
}

impl P3Result {
    pub fn holds(&self) -> bool {
        matches!(self, P3Result::Holds { .. })
    }
}

/// Why P3 fails.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct P3Failure {
    /// The edge index chosen in each pyramid (all zero for a failure of the normals).
    pub choice: [usize; 4],
    /// The cofactors lambda_0..lambda_3 of the chosen directions (or of the normals).
    pub cofactors: Vec<Q>,
    pub reason: P3Reason,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum P3Reason {
    /// The four face normals themselves do not positively span R^3 (as for any four faces
    /// of a cube, a prism or a frustum): no pyramid of any friction coefficient helps.
    NormalsDoNotSpan,
    /// Pyramid `pyramid` has no edges.
    EmptyPyramid { pyramid: usize },
    /// Cofactor `index` is zero: the other three directions are coplanar.
    ZeroCofactor { index: usize },
    /// Cofactor `index` has the sign opposite to cofactor 0.
    WrongSign { index: usize },
}

impl fmt::Display for P3Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [i, j, k, l] = self.choice;
        let lambda: Vec<String> = self.cofactors.iter().map(Q::to_string).collect();
        let all = lambda.join(", ");
        match &self.reason {
            P3Reason::NormalsDoNotSpan => write!(
                f,
                "the four face normals do not positively span R^3 (cofactors {all}): \
                 no friction pyramid can satisfy P3"
            ),
            P3Reason::EmptyPyramid { pyramid } => write!(f, "pyramid {pyramid} has no edges"),
            P3Reason::ZeroCofactor { index } => write!(
                f,
                "edge choice ({i}, {j}, {k}, {l}): cofactor lambda_{index} is 0 (the other three \
                 directions are coplanar); cofactors {all}"
            ),
            P3Reason::WrongSign { index } => write!(
                f,
                "edge choice ({i}, {j}, {k}, {l}): cofactor lambda_{index} has the sign opposite \
                 to lambda_0 (the four directions lie in a closed half-space); cofactors {all}"
            ),
        }
    }
}

/// lambda_i = (-1)^i det(u_j, j != i); they satisfy sum_i lambda_i u_i = 0.
pub fn cofactors(u: [&Vec3; 4]) -> [Q; 4] {
    let [u0, u1, u2, u3] = u;
    [
        Vec3::triple(u1, u2, u3),
        -Vec3::triple(u0, u2, u3),
        Vec3::triple(u0, u1, u3),
        -Vec3::triple(u0, u1, u2),
    ]
}

/// Why four vectors do not positively span R^3, or `Ok(sign)` of their cofactors if they do.
pub fn positively_span(u: [&Vec3; 4]) -> Result<Sign, P3Reason> {
    let lambda = cofactors(u);
    let sign = lambda[0].sign();
    for (index, l) in lambda.iter().enumerate() {
        let reason = match l.sign() {
            Sign::Zero => P3Reason::ZeroCofactor { index },
            s if s != sign => P3Reason::WrongSign { index },
            _ => continue,
        };
        return Err(reason);
    }
    Ok(sign)
}

/// A positive multiple of `v` with integer coordinates (`v` times the least common multiple
/// of its denominators): the signs of determinants are unchanged, and integer determinants
/// need no gcd reductions.
fn integer_direction(v: &Vec3) -> [BigInt; 3] {
    let scale =
        v.0.iter()
            .fold(BigInt::one(), |acc, c| crate::num::lcm(&acc, c.denom()));
    std::array::from_fn(|k| v.0[k].numer() * (&scale / v.0[k].denom()))
}

fn integer_cross(a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

fn integer_dot_sign(a: &[BigInt; 3], b: &[BigInt; 3]) -> Sign {
    let d = &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
    Sign::from_ordering(d.sign().cmp(&num_bigint::Sign::NoSign))
}

/// Why `det(a, b, c)` is not one non-zero sign over the choices of one vector per set.
enum TripleFailure {
    /// Zero at these indices (into a, b, c).
    Zero([usize; 3]),
    /// Of opposite signs at these two choices.
    Mixed([usize; 3], [usize; 3]),
}

/// The sign of `det(a, b, c)` when it is the same non-zero sign for every choice of one
/// vector from each set, else the choices that show it is not.
fn determinant_sign(
    a: &[[BigInt; 3]],
    b: &[[BigInt; 3]],
    c: &[[BigInt; 3]],
) -> Result<Sign, TripleFailure> {
    let crosses: Vec<([usize; 2], [BigInt; 3])> = b
        .iter()
        .enumerate()
        .flat_map(|(j, y)| {
            c.iter()
                .enumerate()
                .map(move |(k, z)| ([j, k], integer_cross(y, z)))
        })
        .collect();
    let mut common: Option<(Sign, [usize; 3])> = None;
    for (i, x) in a.iter().enumerate() {
        for ([j, k], cross) in &crosses {
            let at = [i, *j, *k];
            let sign = integer_dot_sign(x, cross);
            match common {
                _ if sign == Sign::Zero => return Err(TripleFailure::Zero(at)),
                Some((s, first)) if s != sign => return Err(TripleFailure::Mixed(first, at)),
                None => common = Some((sign, at)),
                Some(_) => {}
            }
        }
    }
    common.map(|(s, _)| s).ok_or(TripleFailure::Zero([0; 3]))
}

/// The sign of `det(a, b, c)` when it is the same non-zero sign for every choice of one
/// vector from each set, else `None`.
fn constant_determinant_sign(
    a: &[[BigInt; 3]],
    b: &[[BigInt; 3]],
    c: &[[BigInt; 3]],
) -> Option<Sign> {
    determinant_sign(a, b, c).ok()
}

/// The edge choice with `at` for the three pyramids other than `skip` (in increasing order)
/// and edge 0 for pyramid `skip`.
fn choice_without(skip: usize, at: [usize; 3]) -> [usize; 4] {
    let mut c = [0; 4];
    let mut next = at.into_iter();
    for (p, slot) in c.iter_mut().enumerate() {
        if p != skip {
            *slot = next.next().unwrap_or(0);
        }
    }
    c
}

/// An edge choice that does not positively span R^3 when P3 fails, found from the `m^3`
/// analysis of [`p3_sign`] (no `m^4` search): a choice where a cofactor is zero; or, where
/// cofactor `lambda_p` has opposite signs at two choices, one on the path between them that
/// changes one pyramid's edge at a time (if all of them passed, each step would keep the
/// common sign, since it keeps the cofactor of the pyramid whose edge changes); or, where
/// two cofactors are of different constant signs, the choice (0, 0, 0, 0).
fn failing_choice(edges: [&[Vec3]; 4]) -> [usize; 4] {
    let integer: Vec<Vec<[BigInt; 3]>> = edges
        .iter()
        .map(|e| e.iter().map(integer_direction).collect())
        .collect();
    let spans = |c: &[usize; 4]| positively_span(std::array::from_fn(|q| &edges[q][c[q]])).is_ok();
    let mut common: Option<Sign> = None;
    for p in 0..4 {
        let others: Vec<&[[BigInt; 3]]> = (0..4)
            .filter(|&j| j != p)
            .map(|j| integer[j].as_slice())
            .collect();
        match determinant_sign(others[0], others[1], others[2]) {
            Err(TripleFailure::Zero(at)) => return choice_without(p, at),
            Err(TripleFailure::Mixed(from, to)) => {
                let (from, to) = (choice_without(p, from), choice_without(p, to));
                let mut at = from;
                let mut path = vec![from];
                for q in 0..4 {
                    if at[q] != to[q] {
                        at[q] = to[q];
                        path.push(at);
                    }
                }
                return path.into_iter().find(|c| !spans(c)).unwrap_or(from);
            }
            Ok(det) => {
                let lambda = if p % 2 == 0 { det } else { det.flip() };
                if common.is_some_and(|s| s != lambda) {
                    return [0; 4];
                }
                common = Some(lambda);
            }
        }
    }
    [0; 4]
}

/// P3 as a yes/no answer, with `4 m^3` determinants instead of `4 m^4`: cofactor
/// `lambda_i` does not depend on the edge chosen in pyramid `i`, so every one of the `m^4`
/// choices has four non-zero cofactors of one common sign iff each `lambda_i` keeps one
/// non-zero sign over the `m^3` choices of the other three edges and the four signs agree.
/// `Some(sign)` (the common sign) iff P3 holds.
pub fn p3_sign(edges: [&[Vec3]; 4]) -> Option<Sign> {
    if edges.iter().any(|e| e.is_empty()) {
        return None;
    }
    let integer: Vec<Vec<[BigInt; 3]>> = edges
        .iter()
        .map(|e| e.iter().map(integer_direction).collect())
        .collect();
    let mut common: Option<Sign> = None;
    for i in 0..4 {
        let others: Vec<&[[BigInt; 3]]> = (0..4)
            .filter(|&j| j != i)
            .map(|j| integer[j].as_slice())
            .collect();
        let det = constant_determinant_sign(others[0], others[1], others[2])?;
        let lambda = if i % 2 == 0 { det } else { det.flip() };
        if common.is_some_and(|s| s != lambda) {
            return None;
        }
        common = Some(lambda);
    }
    common
}

/// P3 for four pyramids given by their edges: all m^4 edge choices must positively span R^3.
pub fn p3_holds(edges: [&[Vec3]; 4]) -> P3Result {
    if let Some(pyramid) = edges.iter().position(|e| e.is_empty()) {
        return P3Result::Fails(P3Failure {
            choice: [0; 4],
            cofactors: Vec::new(),
            reason: P3Reason::EmptyPyramid { pyramid },
        });
    }
    if let Some(sign) = p3_sign(edges) {
        return P3Result::Holds { sign };
    }
    // P3 fails: a failing choice from the m^3 analysis (an m^4 search took minutes at
    // m = 64).
    let choice = failing_choice(edges);
    let chosen: [&Vec3; 4] = std::array::from_fn(|q| &edges[q][choice[q]]);
    let reason = match positively_span(chosen) {
        Err(reason) => reason,
        // Cannot happen by the argument of `failing_choice`; reported rather than assumed.
        Ok(_) => P3Reason::WrongSign { index: 0 },
    };
    P3Result::Fails(P3Failure {
        choice,
        cofactors: cofactors(chosen).to_vec(),
        reason,
    })
}

/// P3 for four faces: first whether the face normals positively span R^3 (if not, the
/// failure says so), then every edge choice of the pyramids.
pub fn p3_holds_with_normals(normals: [&Vec3; 4], edges: [&[Vec3]; 4]) -> P3Result {
    if positively_span(normals).is_err() {
        return P3Result::Fails(P3Failure {
            choice: [0; 4],
            cofactors: cofactors(normals).to_vec(),
            reason: P3Reason::NormalsDoNotSpan,
        });
    }
    p3_holds(edges)
}

/// P3 for four pyramids with the normals of their faces.
pub fn p3_holds_pyramids(normals: [&Vec3; 4], pyramids: [&Pyramid; 4]) -> P3Result {
    let [a, b, c, d] = pyramids;
    p3_holds_with_normals(normals, [&a.edges, &b.edges, &c.edges, &d.edges])
}

/// Why P3 could not be evaluated on an object.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum P3Error {
    /// Face `face` does not exist; the object has `count` faces.
    NoSuchFace { face: usize, count: usize },
    /// The friction pyramid of face `face` cannot be built.
    Friction { face: usize, error: FrictionError },
    /// The bisection precision must be positive.
    NonPositivePrecision(Q),
}

impl fmt::Display for P3Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            P3Error::NoSuchFace { face, count } => {
                write!(
                    f,
                    "face {face} does not exist (the object has {count} faces)"
                )
            }
            P3Error::Friction { face, error } => write!(f, "face {face}: {error}"),
            P3Error::NonPositivePrecision(p) => write!(f, "precision {p} must be positive"),
        }
    }
}

impl std::error::Error for P3Error {}

/// The inscribed pyramids of every face of the object.
fn all_pyramids(object: &Object, mu: &Q, m: usize) -> Result<Vec<Pyramid>, P3Error> {
    object
        .faces
        .iter()
        .enumerate()
        .map(|(face, f)| {
            inscribed_pyramid(f, mu, m).map_err(|error| P3Error::Friction { face, error })
        })
        .collect()
}

/// P3 for four faces of an object with their inscribed pyramids of coefficient `mu`.
pub fn p3_of_faces(
    object: &Object,
    faces: [usize; 4],
    mu: &Q,
    m: usize,
) -> Result<P3Result, P3Error> {
    let count = object.faces.len();
    let mut normals = Vec::with_capacity(4);
    let mut pyramids = Vec::with_capacity(4);
    for face in faces {
        let f = object
            .faces
            .get(face)
            .ok_or(P3Error::NoSuchFace { face, count })?;
        normals.push(&f.normal);
        pyramids
            .push(inscribed_pyramid(f, mu, m).map_err(|error| P3Error::Friction { face, error })?);
    }
    Ok(p3_holds_with_normals(
        [normals[0], normals[1], normals[2], normals[3]],
        [
            &pyramids[0].edges,
            &pyramids[1].edges,
            &pyramids[2].edges,
            &pyramids[3].edges,
        ],
    ))
}

/// Every set of four distinct faces (increasing indices) whose inscribed pyramids of
/// coefficient `mu` satisfy P3. P3 does not depend on the order of the four faces, and a
/// repeated face never satisfies it (two equal edges make a cofactor zero).
pub fn p3_quadruples(object: &Object, mu: &Q, m: usize) -> Result<Vec<[usize; 4]>, P3Error> {
    let pyramids = all_pyramids(object, mu, m)?;
    let n = pyramids.len();
    let normals: Vec<&Vec3> = object.faces.iter().map(|f| &f.normal).collect();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                for l in k + 1..n {
                    let r = p3_holds_with_normals(
                        [normals[i], normals[j], normals[k], normals[l]],
                        [
                            &pyramids[i].edges,
                            &pyramids[j].edges,
                            &pyramids[k].edges,
                            &pyramids[l].edges,
                        ],
                    );
                    if r.holds() {
                        out.push([i, j, k, l]);
                    }
                }
            }
        }
    }
    Ok(out)
}

/// The largest mu' <= mu (to within `precision`) for which the four faces' inscribed
/// pyramids of coefficient mu' satisfy P3, by exact bisection on rationals: `Some(mu)` if P3
/// holds at mu; otherwise a mu' at which P3 holds while it fails at some mu'' <= mu' +
/// precision. `None` when the face normals do not positively span R^3 (no mu' works) or
/// when no mu' >= precision / 2^64 was found.
pub fn largest_p3_mu(
    object: &Object,
    faces: [usize; 4],
    mu: &Q,
    m: usize,
    precision: &Q,
) -> Result<Option<Q>, P3Error> {
    if !precision.is_positive() {
        return Err(P3Error::NonPositivePrecision(precision.clone()));
    }
    let count = object.faces.len();
    let mut chosen = Vec::with_capacity(4);
    for face in faces {
        chosen.push(
            object
                .faces
                .get(face)
                .ok_or(P3Error::NoSuchFace { face, count })?,
        );
    }
    if positively_span([
        &chosen[0].normal,
        &chosen[1].normal,
        &chosen[2].normal,
        &chosen[3].normal,
    ])
    .is_err()
    {
        return Ok(None);
    }
    let holds = |mu: &Q| -> Result<Option<bool>, P3Error> {
        let mut pyramids = Vec::with_capacity(4);
        for (&face, f) in faces.iter().zip(&chosen) {
            pyramids.push(
                inscribed_pyramid(f, mu, m).map_err(|error| P3Error::Friction { face, error })?,
            );
        }
        let edges: [&[Vec3]; 4] = std::array::from_fn(|i| pyramids[i].edges.as_slice());
        Ok(Some(p3_sign(edges).is_some()))
    };
    match holds(mu)? {
        None => return Ok(None),
        Some(true) => return Ok(Some(mu.clone())),
        Some(false) => {}
    }
    let two = Q::from_int(2);
    let (mut lo, mut hi) = (Q::zero(), mu.clone());
    while &hi - &lo > *precision {
        let mid = (&lo + &hi) / &two;
        if holds(&mid)? == Some(true) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // P3 fails everywhere above `precision`: look further down, a bounded number of times.
    for _ in 0..64 {
        if lo.is_positive() {
            break;
        }
        let mid = &hi / &two;
        if holds(&mid)? == Some(true) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(if lo.is_positive() { Some(lo) } else { None })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::from_ints(x, y, z)
    }

    #[test]
    fn cofactors_combine_the_vectors_to_zero() {
        let u = [v(2, -1, 3), v(0, 4, 1), v(-5, 1, 1), v(1, 1, -7)];
        let l = cofactors([&u[0], &u[1], &u[2], &u[3]]);
        let sum = (0..4).fold(Vec3::zero(), |acc, i| acc.add(&u[i].scale(&l[i])));
        assert!(sum.is_zero());
    }

    #[test]
    fn simplex_directions_positively_span_and_a_half_space_does_not() {
        // e_x, e_y, e_z and -(1,1,1): 0 = 1 e_x + 1 e_y + 1 e_z + 1 (-(1,1,1)).
        let (a, b, c) = (v(1, 0, 0), v(0, 1, 0), v(0, 0, 1));
        assert!(positively_span([&a, &b, &c, &v(-1, -1, -1)]).is_ok());
        // All four in the half-space z >= 0 (h = e_z): no positive combination is zero.
        let r = positively_span([&a, &b, &c, &v(-1, -1, 0)]);
        assert!(matches!(r, Err(P3Reason::ZeroCofactor { .. })), "{r:?}");
        let r = positively_span([&a, &b, &c, &v(-1, -1, 1)]);
        assert!(matches!(r, Err(P3Reason::WrongSign { .. })), "{r:?}");
    }

    #[test]
    fn p3_reports_a_failing_edge_choice() {
        let a = [v(1, 0, 0)];
        let b = [v(0, 1, 0)];
        let c = [v(0, 0, 1)];
        // Second edge of the last pyramid lies in the plane of e_x, e_y.
        let d = [v(-1, -1, -1), v(-1, -1, 0)];
        match p3_holds([&a, &b, &c, &d]) {
            P3Result::Fails(f) => {
                assert_eq!(f.choice, [0, 0, 0, 1]);
                // e_x, e_y and (-1,-1,0) are coplanar: the cofactor without u_2 = e_z.
                assert_eq!(f.reason, P3Reason::ZeroCofactor { index: 2 });
            }
            other => panic!("expected a failure, got {other:?}"),
        }
        assert!(p3_holds([&a, &b, &c, &d[..1]]).holds());
        assert!(!p3_holds([&a, &b, &c, &[]]).holds());
    }

    /// The m^3 shortcut against the definition (every one of the m^4 choices positively
    /// spans), on pseudo-random small edge sets with rational scalings, many of them
    /// degenerate (zero and opposite cofactors).
    #[test]
    fn p3_sign_agrees_with_every_edge_choice() {
        let mut state = 12345u64;
        let mut next = |range: i64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) as i64).rem_euclid(2 * range + 1) - range
        };
        let (mut holds, mut fails) = (0, 0);
        for trial in 0..400 {
            let centres = [v(1, 0, 0), v(0, 1, 0), v(0, 0, 1), v(-1, -1, -1)];
            let spread = if trial % 2 == 0 { 1 } else { 3 };
            let sets: Vec<Vec<Vec3>> = centres
                .iter()
                .map(|c| {
                    (0..1 + trial % 3)
                        .map(|_| {
                            let w = Q::new(next(4).abs() + 1, next(4).abs() + 1).unwrap();
                            c.scale(&Q::from_int(4))
                                .add(&v(next(spread), next(spread), next(spread)))
                                .scale(&w)
                        })
                        .collect()
                })
                .collect();
            let edges: [&[Vec3]; 4] = std::array::from_fn(|i| sets[i].as_slice());
            let mut common = None;
            let mut every = true;
            for e0 in edges[0] {
                for e1 in edges[1] {
                    for e2 in edges[2] {
                        for e3 in edges[3] {
                            match positively_span([e0, e1, e2, e3]) {
                                Ok(s) if common.is_none() || common == Some(s) => common = Some(s),
                                _ => every = false,
                            }
                        }
                    }
                }
            }
            let expected = if every { common } else { None };
            assert_eq!(p3_sign(edges), expected, "trial {trial}: {sets:?}");
            match p3_holds(edges) {
                P3Result::Holds { .. } => assert!(every, "trial {trial}"),
                P3Result::Fails(f) => {
                    // The reported choice is one that fails.
                    assert!(!every, "trial {trial}");
                    let c = f.choice;
                    let chosen = [0, 1, 2, 3].map(|q| &edges[q][c[q]]);
                    assert!(positively_span(chosen).is_err(), "trial {trial}: {c:?}");
                }
            }
            if every {
                holds += 1;
            } else {
                fails += 1;
            }
        }
        // Both answers occur, so the comparison tests something either way.
        assert!(holds > 20 && fails > 20, "{holds} hold, {fails} fail");
    }

    /// Four of the six axis directions omit two. If the omitted pair is +-d, the four lie in
    /// the plane orthogonal to d; otherwise some omitted d has -d among the four, and h = -d
    /// has h . u >= 0 for all four (1 for -d, 0 for the rest). Either way no positive span.
    #[test]
    fn cube_normals_never_positively_span() {
        let normals = [
            v(1, 0, 0),
            v(-1, 0, 0),
            v(0, 1, 0),
            v(0, -1, 0),
            v(0, 0, 1),
            v(0, 0, -1),
        ];
        for i in 0..6 {
            for j in i + 1..6 {
                for k in j + 1..6 {
                    for l in k + 1..6 {
                        let n = [&normals[i], &normals[j], &normals[k], &normals[l]];
                        let edges = [
                            std::slice::from_ref(n[0]),
                            std::slice::from_ref(n[1]),
                            std::slice::from_ref(n[2]),
                            std::slice::from_ref(n[3]),
                        ];
                        let r = p3_holds_with_normals(n, edges);
                        match r {
                            P3Result::Fails(f) => assert_eq!(f.reason, P3Reason::NormalsDoNotSpan),
                            other => panic!("{i} {j} {k} {l}: {other:?}"),
                        }
                    }
                }
            }
        }
    }
}
