//! Exact force-closure verdicts for a system of primitive wrenches, each with a certificate
//! that [`verify_certificate`] re-checks with exact arithmetic only.
//!
//! For wrenches w_1..w_n in Q^6 exactly one verdict holds:
//! - `force-closure`: the wrenches positively span R^6. Certificate: six indices whose 6x6
//!   determinant is non-zero (rank 6) and multipliers lambda_k > 0 with sum lambda_k w_k = 0
//!   (so the cone they generate is a linear subspace, and by the rank it is R^6).
//! - `marginal`: equilibrium but not force closure. Certificate: lambda >= 0, not all zero,
//!   with sum lambda_k w_k = 0, and h != 0 with h . w_k >= 0 for all k (so -h is not in the
//!   cone: h . (-h) < 0 while h . (any non-negative combination) >= 0).
//! - `none`: no equilibrium. Certificate (Gordan): h with h . w_k > 0 for all k.
//!
//! The verdict is found by two exact LPs in the six coordinates of h (each wrench first
//! scaled to a primitive integer vector, which keeps its ray) and exact elimination, with no
//! assumption of general position: rank < 6, wrenches in a hyperplane, zero wrenches and
//! repeated wrenches are all decided like any other input.
//! 1. Gordan: -w_k . h <= -1 for all k. Feasible: `none`. Infeasible: the Farkas
//!    multipliers are an equilibrium.
//! 2. Maximise (sum_k w_k) . h s.t. 0 <= w_k . h <= 1. Optimum > 0: h supports, so
//!    `marginal`. Optimum 0: the duals give a strictly positive combination; with rank 6
//!    (pivot columns of the elimination) `force-closure`, else `marginal` with a left null
//!    vector of the wrench matrix as h.
//!
//! Every certificate is re-checked by [`verify_certificate`] before it is returned.

use super::wrench::{Grasp, Wrench};
use crate::lp::{self, LpOutcome};
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Zero};
use serde::{Deserialize, Serialize};
use std::fmt;

/// The three exact verdicts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Verdict {
    /// The primitive wrenches positively span R^6.
    ForceClosure,
    /// Equilibrium (a non-trivial non-negative combination is zero) but not force closure.
    Marginal,
    /// No equilibrium.
    None,
}

impl Verdict {
    /// All verdicts, in display order.
    pub const ALL: [Verdict; 3] = [Verdict::ForceClosure, Verdict::Marginal, Verdict::None];

    /// The name used in files and output: `force-closure`, `marginal`, `none`.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::ForceClosure => "force-closure",
            Verdict::Marginal => "marginal",
            Verdict::None => "none",
        }
    }

    /// The verdict of a name as [`Verdict::name`] writes it.
    pub fn from_name(name: &str) -> Option<Verdict> {
        Verdict::ALL.into_iter().find(|v| v.name() == name)
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The evidence for a verdict; indices refer to the primitive wrenches in order.
/// Serialised as JSON with every rational a string `"p/q"`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "verdict", rename_all = "kebab-case")]
pub enum Certificate {
    ForceClosure {
        /// Six wrench indices whose 6x6 determinant is non-zero.
        basis: [usize; 6],
        /// One strictly positive multiplier per wrench, combining them to zero.
        #[serde(with = "q_serde::vec")]
        multipliers: Vec<Q>,
    },
    Marginal {
        /// One non-negative multiplier per wrench, not all zero, combining them to zero.
        #[serde(with = "q_serde::vec")]
        equilibrium: Vec<Q>,
        /// A non-zero h with h . w >= 0 for every primitive wrench w.
        #[serde(with = "q_serde::six")]
        separating: [Q; 6],
    },
    None {
        /// An h with h . w > 0 for every primitive wrench w.
        #[serde(with = "q_serde::six")]
        separating: [Q; 6],
    },
}

impl Certificate {
    /// The verdict this certificate claims.
    pub fn verdict(&self) -> Verdict {
        match self {
            Certificate::ForceClosure { .. } => Verdict::ForceClosure,
            Certificate::Marginal { .. } => Verdict::Marginal,
            Certificate::None { .. } => Verdict::None,
        }
    }

    /// The certificate as pretty JSON.
    pub fn to_json(&self) -> String {
        // Serialising plain strings, integers and enums cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Reads a certificate from JSON.
    pub fn from_json(text: &str) -> Result<Certificate, VerdictError> {
        serde_json::from_str(text).map_err(|e| VerdictError::Json(e.to_string()))
    }
}

/// Why a certificate is rejected, or why a verdict could not be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VerdictError {
    /// The certificate has `found` multipliers for `expected` wrenches.
    WrongLength { expected: usize, found: usize },
    /// Basis entry `position` names wrench `index`, but there are only `count`.
    IndexOutOfRange {
        position: usize,
        index: usize,
        count: usize,
    },
    /// The six basis columns have determinant zero.
    SingularBasis { basis: [usize; 6] },
    /// Multiplier `index` should be strictly positive (force closure) or non-negative.
    BadMultiplier {
        index: usize,
        value: Q,
        strict: bool,
    },
    /// Every multiplier of the equilibrium is zero.
    TrivialCombination,
    /// The combination is not zero: `sum` is what it adds up to.
    CombinationNotZero { sum: Vec<Q> },
    /// The separating wrench of a marginal certificate is zero.
    ZeroSeparator,
    /// `h . w_index` is `value`, which violates `>= 0` (marginal) or `> 0` (none).
    SeparatorViolated {
        index: usize,
        value: Q,
        strict: bool,
    },
    /// A certificate file that is not valid JSON for a certificate.
    Json(String),
    /// The exact LP contradicted itself (a solver bug, never an input problem).
    Internal(String),
}

impl fmt::Display for VerdictError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VerdictError::WrongLength { expected, found } => write!(
                f,
                "the certificate has {found} multipliers but the grasp has {expected} primitive wrenches"
            ),
            VerdictError::IndexOutOfRange {
                position,
                index,
                count,
            } => write!(
                f,
                "basis entry {position} is wrench {index}, but there are only {count} wrenches"
            ),
            VerdictError::SingularBasis { basis } => {
                write!(f, "the basis wrenches {basis:?} have determinant 0")
            }
            VerdictError::BadMultiplier {
                index,
                value,
                strict,
            } => {
                let need = if *strict { "> 0" } else { ">= 0" };
                write!(f, "multiplier {index} is {value}, not {need}")
            }
            VerdictError::TrivialCombination => write!(f, "every multiplier is zero"),
            VerdictError::CombinationNotZero { sum } => {
                let parts: Vec<String> = sum.iter().map(Q::to_string).collect();
                write!(f, "the combination of wrenches is ({}), not 0", parts.join(", "))
            }
            VerdictError::ZeroSeparator => write!(f, "the separating wrench is zero"),
            VerdictError::SeparatorViolated {
                index,
                value,
                strict,
            } => {
                let need = if *strict { "> 0" } else { ">= 0" };
                write!(f, "h . w_{index} is {value}, not {need}")
            }
            VerdictError::Json(message) => write!(f, "not a certificate: {message}"),
            VerdictError::Internal(message) => write!(f, "internal error: {message}"),
        }
    }
}

impl std::error::Error for VerdictError {}

/// Checks a certificate against the wrenches with exact arithmetic only (no LP).
pub fn verify_certificate(
    wrenches: &[Wrench],
    certificate: &Certificate,
) -> Result<(), VerdictError> {
    match certificate {
        Certificate::ForceClosure { basis, multipliers } => {
            check_basis(wrenches, basis)?;
            check_combination(wrenches, multipliers, true)
        }
        Certificate::Marginal {
            equilibrium,
            separating,
        } => {
            check_combination(wrenches, equilibrium, false)?;
            check_separator(wrenches, separating, false)
        }
        Certificate::None { separating } => check_separator(wrenches, separating, true),
    }
}

/// [`verify_certificate`] on the primitive wrenches of a grasp.
pub fn verify_grasp_certificate(
    grasp: &Grasp,
    certificate: &Certificate,
) -> Result<(), VerdictError> {
    verify_certificate(&grasp.primitive_wrenches(), certificate)
}

fn check_basis(wrenches: &[Wrench], basis: &[usize; 6]) -> Result<(), VerdictError> {
    let mut columns = Vec::with_capacity(6);
    for (position, &index) in basis.iter().enumerate() {
        let w = wrenches.get(index).ok_or(VerdictError::IndexOutOfRange {
            position,
            index,
            count: wrenches.len(),
        })?;
        columns.push(w.0.to_vec());
    }
    if determinant(columns).is_zero() {
        return Err(VerdictError::SingularBasis { basis: *basis });
    }
    Ok(())
}

fn check_combination(
    wrenches: &[Wrench],
    multipliers: &[Q],
    strict: bool,
) -> Result<(), VerdictError> {
    if multipliers.len() != wrenches.len() {
        return Err(VerdictError::WrongLength {
            expected: wrenches.len(),
            found: multipliers.len(),
        });
    }
    for (index, value) in multipliers.iter().enumerate() {
        let bad = if strict {
            !value.is_positive()
        } else {
            value.is_negative()
        };
        if bad {
            return Err(VerdictError::BadMultiplier {
                index,
                value: value.clone(),
                strict,
            });
        }
    }
    if multipliers.iter().all(Q::is_zero) {
        return Err(VerdictError::TrivialCombination);
    }
    let sum = combine(wrenches, multipliers);
    if !sum.iter().all(Q::is_zero) {
        return Err(VerdictError::CombinationNotZero { sum: sum.to_vec() });
    }
    Ok(())
}

fn check_separator(wrenches: &[Wrench], h: &[Q; 6], strict: bool) -> Result<(), VerdictError> {
    if !strict && h.iter().all(Q::is_zero) {
        return Err(VerdictError::ZeroSeparator);
    }
    for (index, w) in wrenches.iter().enumerate() {
        let value = w.dot(h);
        let bad = if strict {
            !value.is_positive()
        } else {
            value.is_negative()
        };
        if bad {
            return Err(VerdictError::SeparatorViolated {
                index,
                value,
                strict,
            });
        }
    }
    Ok(())
}

/// `sum_k lambda_k w_k`.
fn combine(wrenches: &[Wrench], multipliers: &[Q]) -> [Q; 6] {
    let mut sum: [Q; 6] = Default::default();
    for (w, lambda) in wrenches.iter().zip(multipliers) {
        if lambda.is_zero() {
            continue;
        }
        for (s, x) in sum.iter_mut().zip(&w.0) {
            *s += x * lambda;
        }
    }
    sum
}

/// The determinant of a square matrix by Gaussian elimination over Q.
fn determinant(mut rows: Vec<Vec<Q>>) -> Q {
    let n = rows.len();
    let mut det = Q::one();
    for col in 0..n {
        let Some(pivot) = (col..n).find(|&r| !rows[r][col].is_zero()) else {
            return Q::zero();
        };
        if pivot != col {
            rows.swap(pivot, col);
            det = -det;
        }
        det *= &rows[col][col];
        eliminate_below(&mut rows, col, col);
    }
    det
}

/// Subtracts multiples of row `pivot` from the rows below it to zero their column `col`.
fn eliminate_below(rows: &mut [Vec<Q>], pivot: usize, col: usize) {
    let (top, below) = rows.split_at_mut(pivot + 1);
    let pivot_row = &top[pivot];
    let p = &pivot_row[col];
    for row in below {
        if row[col].is_zero() {
            continue;
        }
        let factor = &row[col] / p;
        for (x, y) in row.iter_mut().zip(pivot_row).skip(col) {
            *x -= &factor * y;
        }
    }
}

/// What elimination on the 6 x n matrix with columns w_k tells: its rank, a set of
/// independent columns, and (when the rank is below 6) an h != 0 with h . w_k = 0 for all k.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RankProfile {
    /// Indices of `rank` linearly independent wrenches (the pivot columns).
    pub pivots: Vec<usize>,
    /// A non-zero vector orthogonal to every wrench, when the rank is below 6.
    pub left_null: Option<[Q; 6]>,
}

impl RankProfile {
    pub fn rank(&self) -> usize {
        self.pivots.len()
    }
}

/// Row-reduces the 6 x n wrench matrix, tracking the row operations, so that a zero row
/// gives a left null vector.
pub fn rank_profile(wrenches: &[Wrench]) -> RankProfile {
    let n = wrenches.len();
    // Row i: the i-th coordinate of every wrench, followed by the identity's row i.
    let mut rows: Vec<Vec<Q>> = (0..6)
        .map(|i| {
            let mut row: Vec<Q> = wrenches.iter().map(|w| w.0[i].clone()).collect();
            row.extend((0..6).map(|j| if i == j { Q::one() } else { Q::zero() }));
            row
        })
        .collect();
    let mut pivots = Vec::new();
    let mut next_row = 0;
    for col in 0..n {
        if next_row == 6 {
            break;
        }
        let Some(pivot) = (next_row..6).find(|&r| !rows[r][col].is_zero()) else {
            continue;
        };
        rows.swap(pivot, next_row);
        eliminate_below(&mut rows, next_row, col);
        pivots.push(col);
        next_row += 1;
    }
    let left_null = rows.get(next_row).map(|row| {
        let mut h: [Q; 6] = Default::default();
        for (hj, x) in h.iter_mut().zip(&row[n..]) {
            *hj = x.clone();
        }
        h
    });
    RankProfile { pivots, left_null }
}

/// The exact verdict of a system of primitive wrenches, with its certificate (already
/// re-checked by [`verify_certificate`]).
pub fn decide(wrenches: &[Wrench]) -> Result<Certificate, VerdictError> {
    decide_from(wrenches, &mut Vec::new())
}

/// [`decide`] with a warm start: `hint` holds rows of the supporting-hyperplane LP (see
/// `supporting_or_strict`) to start from, and is replaced by the rows of its optimal basis,
/// so that a sequence of similar grasps (the 256 vertices of a box) starts each LP at or
/// near the previous optimum. The verdict does not depend on the hint (a wrong one costs
/// pivots); the multipliers of a force-closure certificate may.
pub fn decide_from(
    wrenches: &[Wrench],
    hint: &mut Vec<usize>,
) -> Result<Certificate, VerdictError> {
    let certificate = decide_unchecked(wrenches, hint)?;
    verify_certificate(wrenches, &certificate)
        .map_err(|e| VerdictError::Internal(format!("computed certificate rejected: {e}")))?;
    Ok(certificate)
}

/// [`decide`] on the primitive wrenches of a grasp.
pub fn decide_grasp(grasp: &Grasp) -> Result<Certificate, VerdictError> {
    decide(&grasp.primitive_wrenches())
}

/// [`decide_from`] on the primitive wrenches of a grasp.
pub fn decide_grasp_from(
    grasp: &Grasp,
    hint: &mut Vec<usize>,
) -> Result<Certificate, VerdictError> {
    decide_from(&grasp.primitive_wrenches(), hint)
}

/// The positive factor c making c w a primitive integer vector (1 for the zero wrench).
fn primitive_scale(w: &Wrench) -> Q {
    let lcm =
        w.0.iter()
            .fold(BigInt::one(), |acc, x| crate::num::lcm(&acc, x.denom()));
    let gcd = w.0.iter().fold(BigInt::zero(), |acc, x| {
        crate::num::gcd(&acc, &(x.numer() * (&lcm / x.denom())))
    });
    if gcd.is_zero() {
        Q::one()
    } else {
        Q::from_bigints(lcm, gcd).unwrap_or_else(Q::one)
    }
}

/// Decides on the primitive integer multiples c_k w_k (the same rays, so the same
/// verdict; the LPs stay small), then maps the multipliers back: lambda_k c_k.
fn decide_unchecked(
    wrenches: &[Wrench],
    hint: &mut Vec<usize>,
) -> Result<Certificate, VerdictError> {
    let scales: Vec<Q> = wrenches.iter().map(primitive_scale).collect();
    let scaled: Vec<Wrench> = wrenches
        .iter()
        .zip(&scales)
        .map(|(w, c)| Wrench(w.0.clone().map(|x| x * c)))
        .collect();
    let back = |lambda: Vec<Q>| -> Vec<Q> {
        lambda
            .into_iter()
            .zip(&scales)
            .map(|(l, c)| l * c)
            .collect()
    };
    Ok(match decide_scaled(&scaled, hint)? {
        Certificate::ForceClosure { basis, multipliers } => Certificate::ForceClosure {
            basis,
            multipliers: back(multipliers),
        },
        Certificate::Marginal {
            equilibrium,
            separating,
        } => Certificate::Marginal {
            equilibrium: back(equilibrium),
            separating,
        },
        none => none,
    })
}

/// The supporting-hyperplane LP first: a strictly positive combination with rank 6 is
/// force closure and needs no more (the equilibrium Gordan's LP would find is implied);
/// otherwise Gordan's alternative tells marginal from none. (Either order gives the same
/// certificates; this one solves one LP, not two, for a force-closure grasp.)
fn decide_scaled(wrenches: &[Wrench], hint: &mut Vec<usize>) -> Result<Certificate, VerdictError> {
    if wrenches.is_empty() {
        // The supporting LP's "strictly positive combination" of no wrench is the empty
        // sum, no equilibrium: Gordan's LP decides (none, with any separator).
        return match gordan(wrenches)? {
            Gordan::Separator(g) => Ok(Certificate::None { separating: *g }),
            Gordan::Equilibrium(_) => {
                Err(VerdictError::Internal("an equilibrium of no wrench".into()))
            }
        };
    }
    match supporting_or_strict(wrenches, hint)? {
        Support::Strict(multipliers) => {
            let profile = rank_profile(wrenches);
            match <[usize; 6]>::try_from(profile.pivots.as_slice()) {
                Ok(basis) => Ok(Certificate::ForceClosure { basis, multipliers }),
                // A strictly positive combination but rank < 6: the cone is a proper subspace.
                Err(_) => Ok(Certificate::Marginal {
                    equilibrium: multipliers,
                    separating: profile.left_null.ok_or_else(|| {
                        VerdictError::Internal("rank below 6 without a left null vector".into())
                    })?,
                }),
            }
        }
        Support::Separator(h) => match gordan(wrenches)? {
            Gordan::Separator(g) => Ok(Certificate::None { separating: *g }),
            Gordan::Equilibrium(equilibrium) => Ok(Certificate::Marginal {
                equilibrium,
                separating: *h,
            }),
        },
    }
}

/// Gordan's alternative: an h with h . w_k > 0 for all k, or an equilibrium.
enum Gordan {
    Separator(Box<[Q; 6]>),
    Equilibrium(Vec<Q>),
}

/// Either lambda > 0 with sum lambda_k w_k = 0, or h with h . w_k >= 0 for all k and > 0
/// for some k.
enum Support {
    Strict(Vec<Q>),
    Separator(Box<[Q; 6]>),
}

fn six(x: &[Q]) -> [Q; 6] {
    let mut h: [Q; 6] = Default::default();
    for (hj, v) in h.iter_mut().zip(x) {
        *hj = v.clone();
    }
    h
}

fn negated(w: &Wrench) -> Vec<Q> {
    w.0.iter().map(|x| -x).collect()
}

/// The LP in h: -w_k . h <= -1 for all k. Feasible: h separates strictly. Infeasible: the
/// Farkas multipliers y >= 0 have sum_k y_k (-w_k) = 0 and sum_k y_k (-1) < 0, i.e. they
/// are a non-trivial non-negative combination of the wrenches equal to 0.
fn gordan(wrenches: &[Wrench]) -> Result<Gordan, VerdictError> {
    let rows: Vec<(Vec<Q>, Q)> = wrenches.iter().map(|w| (negated(w), -Q::one())).collect();
    match lp::maximize_inequalities(
        &[
            Q::zero(),
            Q::zero(),
            Q::zero(),
            Q::zero(),
            Q::zero(),
            Q::zero(),
        ],
        &rows,
    ) {
        LpOutcome::Optimal(solution) => Ok(Gordan::Separator(Box::new(six(&solution.x)))),
        LpOutcome::Infeasible(farkas) => Ok(Gordan::Equilibrium(farkas.multipliers)),
        LpOutcome::Unbounded(_) => Err(VerdictError::Internal(
            "the LP of Gordan's alternative has a zero objective yet was reported unbounded".into(),
        )),
    }
}

/// The LP in h: maximise (sum_k w_k) . h subject to 0 <= w_k . h <= 1. It is feasible (h = 0)
/// and bounded (by the number of wrenches). An optimum > 0 gives a supporting h. At
/// optimum 0 the duals y_k (rows -w_k . h <= 0) and y'_k (rows w_k . h <= 1) satisfy
/// sum_k (y'_k - y_k) w_k = sum_k w_k and sum_k y'_k = 0, so y' = 0 and
/// sum_k (1 + y_k) w_k = 0 with every multiplier 1 + y_k >= 1.
fn supporting_or_strict(
    wrenches: &[Wrench],
    hint: &mut Vec<usize>,
) -> Result<Support, VerdictError> {
    let n = wrenches.len();
    let mut rows: Vec<(Vec<Q>, Q)> = wrenches.iter().map(|w| (negated(w), Q::zero())).collect();
    rows.extend(wrenches.iter().map(|w| (w.0.to_vec(), Q::one())));
    let total: Vec<Q> = (0..6)
        .map(|i| wrenches.iter().map(|w| &w.0[i]).sum())
        .collect();
    let outcome = lp::maximize_inequalities_from(&total, &rows, hint);
    if let LpOutcome::Optimal(solution) = &outcome {
        // The rows with non-zero duals: the optimal basis (or part of it) to start from
        // next time.
        *hint = (0..solution.duals.len())
            .filter(|&k| !solution.duals[k].is_zero())
            .collect();
    }
    match outcome {
        LpOutcome::Optimal(solution) if solution.value.is_positive() => {
            Ok(Support::Separator(Box::new(six(&solution.x))))
        }
        LpOutcome::Optimal(solution) if solution.duals.len() == 2 * n => {
            let multipliers = solution.duals[..n].iter().map(|y| Q::one() + y).collect();
            Ok(Support::Strict(multipliers))
        }
        _ => Err(VerdictError::Internal(
            "the bounded LP for a supporting hyperplane gave no usable optimum".into(),
        )),
    }
}

/// Serde helpers: rationals as strings `"p/q"`.
mod q_serde {
    use crate::num::Q;
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    fn parse<'de, D: Deserializer<'de>>(text: &str) -> Result<Q, D::Error> {
        Q::parse(text).map_err(D::Error::custom)
    }

    pub mod vec {
        use super::*;

        pub fn serialize<S: Serializer>(values: &[Q], s: S) -> Result<S::Ok, S::Error> {
            s.collect_seq(values.iter().map(|q| q.to_string()))
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Q>, D::Error> {
            let texts = Vec::<String>::deserialize(d)?;
            texts.iter().map(|t| parse::<D>(t)).collect()
        }
    }

    pub mod six {
        use super::*;

        pub fn serialize<S: Serializer>(values: &[Q; 6], s: S) -> Result<S::Ok, S::Error> {
            s.collect_seq(values.iter().map(|q| q.to_string()))
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[Q; 6], D::Error> {
            let values = vec::deserialize(d)?;
            let found = values.len();
            <[Q; 6]>::try_from(values)
                .map_err(|_| D::Error::custom(format!("expected 6 numbers, found {found}")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Vec3;

    fn q(n: i64) -> Q {
        Q::from_int(n)
    }

    /// The twelve wrenches +-e_i: they positively span R^6 by construction.
    fn axis_wrenches() -> Vec<Wrench> {
        let mut out = Vec::new();
        for i in 0..6 {
            for s in [1, -1] {
                let mut c: [Q; 6] = Default::default();
                c[i] = q(s);
                out.push(Wrench(c));
            }
        }
        out
    }

    #[test]
    fn determinant_matches_hand_values() {
        let m = |rows: &[[i64; 3]]| rows.iter().map(|r| r.map(q).to_vec()).collect::<Vec<_>>();
        // det [[2,0,1],[1,3,2],[1,1,1]] = 2(3-2) - 0 + 1(1-3) = 0.
        assert_eq!(determinant(m(&[[2, 0, 1], [1, 3, 2], [1, 1, 1]])), q(0));
        // det [[0,1,0],[1,0,0],[0,0,5]] = -5 (one swap).
        assert_eq!(determinant(m(&[[0, 1, 0], [1, 0, 0], [0, 0, 5]])), q(-5));
    }

    #[test]
    fn rank_profile_finds_independent_columns_and_left_null_vector() {
        let all = axis_wrenches();
        let p = rank_profile(&all);
        assert_eq!(p.pivots, vec![0, 2, 4, 6, 8, 10]);
        assert_eq!(p.left_null, None);
        // Drop the last coordinate's wrenches: rank 5, left null vector along e_6.
        let five: Vec<Wrench> = all[..10].to_vec();
        let p = rank_profile(&five);
        assert_eq!(p.rank(), 5);
        let h = p.left_null.unwrap();
        assert!(five.iter().all(|w| w.dot(&h).is_zero()));
        assert!(!h[5].is_zero());
    }

    #[test]
    fn verifier_accepts_hand_made_certificates() {
        let w = axis_wrenches();
        let fc = Certificate::ForceClosure {
            basis: [0, 2, 4, 6, 8, 10],
            multipliers: vec![q(1); 12],
        };
        assert_eq!(verify_certificate(&w, &fc), Ok(()));
        // Only +e_1 .. +e_6: no equilibrium; h = (1, ..., 1) is positive on all.
        let plus: Vec<Wrench> = w.iter().step_by(2).cloned().collect();
        let none = Certificate::None {
            separating: [1, 1, 1, 1, 1, 1].map(q),
        };
        assert_eq!(verify_certificate(&plus, &none), Ok(()));
        // +-e_1 only: equilibrium (1, 1), separator e_2 (h . w = 0).
        let pair = w[..2].to_vec();
        let marginal = Certificate::Marginal {
            equilibrium: vec![q(1), q(1)],
            separating: [0, 1, 0, 0, 0, 0].map(q),
        };
        assert_eq!(verify_certificate(&pair, &marginal), Ok(()));
    }

    #[test]
    fn verifier_rejects_tampered_certificates() {
        let w = axis_wrenches();
        let mut multipliers = vec![q(1); 12];
        multipliers[3] = q(2);
        let bad_sum = Certificate::ForceClosure {
            basis: [0, 2, 4, 6, 8, 10],
            multipliers,
        };
        assert!(matches!(
            verify_certificate(&w, &bad_sum),
            Err(VerdictError::CombinationNotZero { .. })
        ));
        let singular = Certificate::ForceClosure {
            basis: [0, 1, 4, 6, 8, 10],
            multipliers: vec![q(1); 12],
        };
        assert!(matches!(
            verify_certificate(&w, &singular),
            Err(VerdictError::SingularBasis { .. })
        ));
        let out_of_range = Certificate::ForceClosure {
            basis: [0, 2, 4, 6, 8, 12],
            multipliers: vec![q(1); 12],
        };
        assert!(matches!(
            verify_certificate(&w, &out_of_range),
            Err(VerdictError::IndexOutOfRange { index: 12, .. })
        ));
        let mut zero_multiplier = vec![q(1); 12];
        zero_multiplier[0] = q(0);
        zero_multiplier[1] = q(0);
        let not_strict = Certificate::ForceClosure {
            basis: [0, 2, 4, 6, 8, 10],
            multipliers: zero_multiplier,
        };
        assert!(matches!(
            verify_certificate(&w, &not_strict),
            Err(VerdictError::BadMultiplier { index: 0, .. })
        ));
        let weak_gordan = Certificate::None {
            separating: [1, 0, 0, 0, 0, 0].map(q),
        };
        assert!(matches!(
            verify_certificate(&w, &weak_gordan),
            Err(VerdictError::SeparatorViolated { index: 1, .. })
        ));
        let zero_h = Certificate::Marginal {
            equilibrium: vec![q(1); 12],
            separating: Default::default(),
        };
        assert_eq!(
            verify_certificate(&w, &zero_h),
            Err(VerdictError::ZeroSeparator)
        );
    }

    #[test]
    fn certificates_round_trip_through_json_with_rational_strings() {
        let c = Certificate::Marginal {
            equilibrium: vec![Q::new(1, 3).unwrap(), q(0)],
            separating: [0, 1, 0, 0, 0, 0].map(q),
        };
        let text = c.to_json();
        assert!(text.contains("\"1/3\""), "{text}");
        assert!(text.contains("\"verdict\": \"marginal\""), "{text}");
        assert_eq!(Certificate::from_json(&text), Ok(c));
        assert!(
            Certificate::from_json("{\"verdict\": \"none\", \"separating\": [\"1\"]}").is_err()
        );
    }

    #[test]
    fn moment_rows_use_the_contact_point() {
        // A wrench of a force at a point carries the moment; check the combination helper.
        let w = Wrench::of_force(&Vec3::from_ints(0, 0, 1), &Vec3::from_ints(1, 0, 0));
        let sum = combine(&[w.clone(), w], &[q(1), q(-1)]);
        assert!(sum.iter().all(Q::is_zero));
    }
}
