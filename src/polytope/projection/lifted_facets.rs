//! The exact facet test of a projection candidate, decided in the lifted space (the
//! paper's step 2 of section 3.2.1, refined as in 4.1.1 to reject planes touching only
//! along a lower-dimensional face), with one small LP per candidate instead of an LP over
//! all the candidates in the projected space.
//!
//! Let `P = { x : r_j . x <= b_j }` be full-dimensional in `Q^n`, with no equalities, and
//! let `pi` drop the `k` eliminated coordinates, so `pi(P)` is full-dimensional in
//! `Q^(n-k)` (the general case, [`LiftedFaces::general`], is at the end of this text). A candidate is `c = sum_{i in S} l_i r_i` with every `l_i > 0` and zero
//! eliminated coefficients (a positive circuit `S`). On `P`, `c . x <= sum l_i b_i`, with
//! equality exactly on the face `F_S = { x in P : r_i . x = b_i, i in S }`; so the face of
//! `pi(P)` that the candidate defines is `pi(F_S)`, and the candidate is a facet iff
//! `dim pi(F_S) = n - k - 1` (its row then is the facet's, up to a positive factor).
//!
//! With `E` the equality set of `F_S` (the rows tight on all of it), `aff F_S` has the
//! directions `L = ker A_E`, and `dim pi(F_S) = dim L - dim (L n ker pi)`, that is
//! `n - k - (rank A_E - rank A_E[:, elim])`. The *excess* `rank A_E - rank A_E[:, elim]` is
//! the dimension of the row space of `A_E` inside the vertical rows, so it never decreases
//! as rows are added to `E`, and it is at least 1 (it holds `c`, which is not zero). The
//! candidate is a facet iff `F_S` is not empty and the excess of its equality set is 1.
//!
//! `E` is found exactly. The rows outside `E` are first restricted to `aff F_S` (the
//! equalities substituted out, fraction-free); a restricted row reading `0 <= negative`
//! proves `F_S` empty, one reading `0 <= 0` is tight on all of `F_S`, and so are both rows of
//! a pair reading `w . y <= beta` and `-w . y <= -beta`: these join `E` without an LP (in
//! the grasp polytopes most zero-distance candidates are rejected this way). Otherwise the
//! LP `max t` subject to `r_j . x + t <= b_j` over the restricted rows and `t <= 1` is
//! infeasible or has `t* < 0` when `F_S` is empty, has `t* > 0` when `E` is the whole
//! equality set, and when `t* = 0` the rows with a positive dual multiplier are tight on all
//! of `F_S` (complementary slackness against every optimal point `(x, 0)`, `x` in `F_S`).
//! Whenever `E` grows the excess is checked again (a rise to 2 rejects the candidate at
//! once). Every decision is an exact LP answer, an exact rank or an exact comparison.
//!
//! The float LP helps twice, never deciding (`float::interior`). It proposes a point; when
//! that point satisfies every restricted row strictly (checked exactly, in integers), the
//! optimum is positive without an exact LP. Otherwise its tight rows are the exact simplex's
//! starting basis. For both, row `j` of the face LP is `r_j . y + 2^(e_j) t <= b_j`, with
//! `2^(e_j)` near `|r_j|` (positive weights on `t` change neither the sign of `t*` nor the
//! argument above), so that the float and the exact LP are the same problem. Measured:
//! 1.1x to 1.6x on quadruples sampled from four objects (`benches/facet_hints.rs`, which
//! also checks that every record is the same without the proposals), and 3x as many
//! quadruples per second on the strongest quadruples of a 6-decimal 32-sided cylinder
//! planned with tilted pyramids.
//!
//! In general (equalities given as pairs of rows, `P` lower-dimensional or not), the same
//! search from the equalities alone gives the equality set `E0` of `P`; then
//! `dim pi(P) = n - k - excess(E0)`, every face `F_S` has `E_S` containing `E0`, and the
//! candidate is a facet iff `F_S` is non-empty and `excess(E_S) = excess(E0) + 1`
//! (`excess(E0)` itself means the candidate holds with equality on all of `pi(P)`). The
//! affine hull of `pi(P)` is `pi(aff P)`: the combinations of the rows of `E0` with zero
//! eliminated coefficients.

use crate::float::interior::{face_hint, DyadicPoint, FaceHint};
use crate::linalg::integer::{bareiss_echelon, integer_row, make_primitive};
use crate::lp::{maximize_inequalities_from, LpOutcome};
use crate::num::{Sign, Q};
use crate::polytope::hrep::HPolytope;
use crate::polytope::redundancy::RedundancyError;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};

/// The lifted system prepared for facet tests of candidates (see the module documentation).
pub struct LiftedFaces {
    /// Primitive integer rows `(r_j, b_j)` of the lifted polytope.
    rows: Vec<Vec<BigInt>>,
    /// The same rows in machine integers, when every entry is below [`SMALL_LIMIT`].
    small: Option<Vec<Vec<i128>>>,
    dim: usize,
    eliminated: Vec<usize>,
    /// The equality set `E0` of the lifted polytope (empty when it is full-dimensional).
    base: Vec<usize>,
    /// `rank A_E0 - rank A_E0[:, elim]`: the projection has dimension `n - k - base_excess`.
    base_excess: usize,
}

/// The rows of one facet LP: `(coefficients of x then t, rhs)`.
type LpRows = Vec<(Vec<Q>, Q)>;

/// See [`LiftedFaces::restrict`].
type Restricted = (usize, Vec<(Vec<BigInt>, BigInt)>, Vec<usize>);

/// Entries of magnitude below this take the machine-integer path.
const SMALL_LIMIT: i64 = 1 << 31;

impl LiftedFaces {
    /// The rows (primitive integer vectors `(coeffs.., rhs)`) prepared for face tests.
    fn prepare(rows: &[Vec<BigInt>], dim: usize, eliminated: &[usize]) -> LiftedFaces {
        let small = rows
            .iter()
            .map(|row| {
                row.iter()
                    .map(|x| {
                        i64::try_from(x)
                            .ok()
                            .filter(|v| v.abs() < SMALL_LIMIT)
                            .map(i128::from)
                    })
                    .collect::<Option<Vec<i128>>>()
            })
            .collect();
        LiftedFaces {
            rows: rows.to_vec(),
            small,
            dim,
            eliminated: eliminated.to_vec(),
            base: Vec::new(),
            base_excess: 0,
        }
    }

    /// The test for any polyhedron, with equalities or lower-dimensional: `rows` are
    /// primitive integer vectors `(coeffs.., rhs)`, each equality given as two rows whose
    /// indices are `equalities`. `None` when the polyhedron is empty. Its equality set `E0` is
    /// found first; a candidate is then a facet of the projection iff its face is non-empty
    /// and has excess `base_excess + 1` (dimension one below the projection's), and the
    /// projection's affine hull is [`Self::hull_equalities`].
    pub fn general(
        rows: &[Vec<BigInt>],
        dim: usize,
        eliminated: &[usize],
        equalities: &[usize],
    ) -> Result<Option<LiftedFaces>, RedundancyError> {
        let mut faces = LiftedFaces::prepare(rows, dim, eliminated);
        let Some((base, base_excess)) = faces.face_equality_set(equalities, usize::MAX)? else {
            return Ok(None);
        };
        faces.base = base;
        faces.base_excess = base_excess;
        Ok(Some(faces))
    }

    /// Whether the candidate with positive circuit `support` (indices of lifted rows) is a
    /// facet of the projection.
    pub fn is_facet(&self, support: &[usize]) -> Result<bool, RedundancyError> {
        let facet = self.base_excess + 1;
        let with_base: Vec<usize> = support.iter().chain(&self.base).copied().collect();
        let found = self.face_equality_set(&with_base, facet)?;
        Ok(found.is_some_and(|(_, excess)| excess == facet))
    }

    /// The equalities of the projection's affine hull: the part of the row space of
    /// `(A_E0 | b_E0)` with zero eliminated coefficients (Gaussian elimination on the
    /// eliminated columns; the rows left with none are a basis), over the kept and the
    /// eliminated columns (the latter zero) with the right-hand side last.
    pub fn hull_equalities(&self) -> Vec<Vec<BigInt>> {
        // Pivots on eliminated columns first, then the vertical rows in echelon form among
        // themselves, so that dependent rows (such as both rows of an equality) vanish.
        let mut pivots: Vec<(usize, Vec<BigInt>)> = Vec::new();
        let mut vertical: Vec<(usize, Vec<BigInt>)> = Vec::new();
        for &i in &self.base {
            let mut row = self.rows[i].clone();
            for (p, e) in pivots.iter().chain(&vertical) {
                eliminate_with(&mut row, *p, e);
            }
            let on_eliminated = self.eliminated.iter().find(|&&v| !row[v].is_zero());
            let pivot = on_eliminated
                .copied()
                .or_else(|| (0..self.dim).find(|&v| !row[v].is_zero()));
            let Some(p) = pivot else {
                continue;
            };
            if row[p].is_negative() {
                row.iter_mut().for_each(|x| *x = -std::mem::take(x));
            }
            if on_eliminated.is_some() {
                pivots.push((p, row));
            } else {
                vertical.push((p, row));
            }
        }
        vertical.into_iter().map(|(_, row)| row).collect()
    }

    /// The equality set `E` of the face `F_S` (rows `support` tight) and its excess, `None`
    /// when the face is empty. The search stops early, with an excess above `limit` (and `E`
    /// incomplete), once the excess exceeds `limit` (it only grows as `E` does); the face may
    /// then be empty too.
    fn face_equality_set(
        &self,
        support: &[usize],
        limit: usize,
    ) -> Result<Option<(Vec<usize>, usize)>, RedundancyError> {
        let mut equal: Vec<usize> = support.to_vec();
        equal.sort_unstable();
        equal.dedup();
        loop {
            let excess = self.excess(&equal);
            if excess > limit {
                return Ok(Some((equal, excess)));
            }
            let restricted = match self.restrict_small(&equal) {
                Some(r) => r,
                None => self.restrict(&equal),
            };
            let Some(mut restricted) = restricted else {
                return Ok(None);
            };
            match implied_equalities(&mut restricted) {
                Implied::Empty => return Ok(None),
                Implied::Rows(rows) if !rows.is_empty() => {
                    equal.extend(rows);
                    equal.sort_unstable();
                    continue;
                }
                Implied::Rows(_) => {}
            }
            let exponents: Vec<u64> = restricted
                .1
                .iter()
                .map(|(coeffs, _)| depth_weight_exponent(coeffs))
                .collect();
            let hint = if float_hints_enabled() {
                face_hint(&restricted.1, &exponents, restricted.0)
            } else {
                FaceHint::default()
            };
            if strictly_inside(&restricted, hint.point.as_ref()) {
                return Ok(Some((equal, excess)));
            }
            match self.interior_depth(restricted, &exponents, &hint.tight)? {
                Depth::Positive => return Ok(Some((equal, excess))),
                Depth::Empty => return Ok(None),
                Depth::Zero(newly) => {
                    equal.extend(newly);
                    equal.sort_unstable();
                }
            }
        }
    }

    /// The rows other than `equal`, restricted to `aff { r_i . x = b_i, i in equal }`: the
    /// number of free variables, the rows `(coefficients over the free variables, rhs)`, each
    /// a positive multiple of the restricted row, and the lifted row each comes from. `None`
    /// when the equalities are inconsistent.
    fn restrict(&self, equal: &[usize]) -> Option<Restricted> {
        let d = self.dim;
        let reduced = echelon(equal.iter().map(|&i| self.rows[i].clone()), d)?;
        let free: Vec<usize> = (0..d)
            .filter(|v| reduced.iter().all(|(p, _)| p != v))
            .collect();
        let mut restricted = Vec::with_capacity(self.rows.len());
        let mut owner = Vec::with_capacity(self.rows.len());
        for (j, row) in self.rows.iter().enumerate() {
            if equal.binary_search(&j).is_ok() {
                continue;
            }
            let mut row = row.clone();
            for (p, e) in &reduced {
                eliminate_with(&mut row, *p, e);
            }
            let coeffs = free.iter().map(|&f| std::mem::take(&mut row[f])).collect();
            restricted.push((coeffs, std::mem::take(&mut row[d])));
            owner.push(j);
        }
        Some((free.len(), restricted, owner))
    }

    /// [`Self::restrict`] in machine integers; `None` when a number would not fit (the
    /// caller then uses big integers), `Some(None)` when the equalities are inconsistent.
    fn restrict_small(&self, equal: &[usize]) -> Option<Option<Restricted>> {
        let small = self.small.as_ref()?;
        let d = self.dim;
        let Some(reduced) = small_echelon(equal.iter().map(|&i| small[i].clone()), d)? else {
            return Some(None);
        };
        let free: Vec<usize> = (0..d)
            .filter(|v| reduced.iter().all(|(p, _)| p != v))
            .collect();
        let mut restricted = Vec::with_capacity(small.len());
        let mut owner = Vec::with_capacity(small.len());
        for (j, row) in small.iter().enumerate() {
            if equal.binary_search(&j).is_ok() {
                continue;
            }
            let mut row = row.clone();
            for (p, e) in &reduced {
                small_eliminate_with(&mut row, *p, e)?;
            }
            let coeffs = free.iter().map(|&f| BigInt::from(row[f])).collect();
            restricted.push((coeffs, BigInt::from(row[d])));
            owner.push(j);
        }
        Some(Some((free.len(), restricted, owner)))
    }

    /// `rank A_E - rank A_E[:, elim]` for the rows `equal`.
    fn excess(&self, equal: &[usize]) -> usize {
        let mut full: Vec<Vec<BigInt>> = equal
            .iter()
            .map(|&i| self.rows[i][..self.dim].to_vec())
            .collect();
        let mut elim: Vec<Vec<BigInt>> = equal
            .iter()
            .map(|&i| {
                self.eliminated
                    .iter()
                    .map(|&v| self.rows[i][v].clone())
                    .collect()
            })
            .collect();
        let r_full = bareiss_echelon(&mut full, self.dim).pivots.len();
        let r_elim = bareiss_echelon(&mut elim, self.eliminated.len())
            .pivots
            .len();
        r_full - r_elim
    }

    /// The LP of the module documentation over the rows restricted to the affine hull of
    /// the current equalities (see [`Self::restrict`]).
    /// Row `j`'s weight on `t` is `2^exponents[j]` ([`depth_weight_exponent`]); `basis`
    /// (row indices, `restricted.len()` for the cap `t <= 1`) is where the exact simplex
    /// starts (a hint: a wrong one costs pivots only).
    fn interior_depth(
        &self,
        restricted: Restricted,
        exponents: &[u64],
        basis: &[usize],
    ) -> Result<Depth, RedundancyError> {
        let (free_len, restricted, owner) = restricted;
        let weights: Vec<Q> = exponents
            .iter()
            .map(|&e| Q::from_bigint(BigInt::one() << e))
            .collect();
        // t = s + t0 with t0 the least of 1 and every b / w: the origin is feasible, so the
        // solver needs no phase 1 when it starts from its own basis.
        let t0 = restricted
            .iter()
            .zip(&weights)
            .map(|((_, b), w)| &Q::from_bigint(b.clone()) / w)
            .chain([Q::one()])
            .min()
            .unwrap_or_else(Q::one);
        let mut lp: LpRows = restricted
            .into_iter()
            .zip(weights)
            .map(|((coeffs, b), w)| {
                let rhs = &Q::from_bigint(b) - &(&w * &t0);
                let row = coeffs.into_iter().map(Q::from_bigint).chain([w]).collect();
                (row, rhs)
            })
            .collect();
        let mut cap = vec![Q::zero(); free_len + 1];
        cap[free_len] = Q::one();
        lp.push((cap.clone(), &Q::one() - &t0));
        // The origin is feasible, so `Infeasible` can only come from a start at the hinted
        // basis whose repair failed: then the solver starts again from its own basis.
        let mut outcome = maximize_inequalities_from(&cap, &lp, basis);
        if matches!(outcome, LpOutcome::Infeasible(_)) && !basis.is_empty() {
            outcome = maximize_inequalities_from(&cap, &lp, &[]);
        }
        match outcome {
            LpOutcome::Infeasible(_) => Err(RedundancyError::Internal(
                "face LP infeasible although the origin is feasible".into(),
            )),
            LpOutcome::Optimal(s) => match (&s.value + &t0).sign() {
                Sign::Negative => Ok(Depth::Empty),
                Sign::Positive => Ok(Depth::Positive),
                Sign::Zero => {
                    let newly: Vec<usize> = owner
                        .iter()
                        .zip(&s.duals)
                        .filter(|(_, y)| y.is_positive())
                        .map(|(&j, _)| j)
                        .collect();
                    if newly.is_empty() {
                        return Err(RedundancyError::Internal(
                            "face LP optimum zero without a tight row".into(),
                        ));
                    }
                    Ok(Depth::Zero(newly))
                }
            },
            LpOutcome::Unbounded(_) => Err(RedundancyError::Internal(
                "face LP unbounded although t <= 1".into(),
            )),
        }
    }
}

/// Whether the projection of `p` dropping the coordinates `eliminated` is full-dimensional,
/// or `None` when `p` is empty. With `E` the equality set of `p` (found as in the module
/// documentation, starting from no tight row), the projection of `aff p` is the whole
/// space iff `rank A_E = rank A_E[:, elim]` (excess 0), and `p` is full-dimensional in
/// `aff p`, so its projection is full-dimensional exactly then. One LP when `p` is
/// full-dimensional; bounded or not does not matter (`t <= 1` bounds the LP).
pub fn projection_is_full_dimensional(
    p: &HPolytope,
    eliminated: &[usize],
) -> Result<Option<bool>, RedundancyError> {
    let (rows, equalities) = integer_system(p);
    let faces = LiftedFaces::general(&rows, p.dim, eliminated, &equalities)?;
    Ok(faces.map(|f| f.base_excess == 0))
}

/// The rows of `p` as primitive integer vectors `(coeffs.., rhs)`: the inequalities in order,
/// then each equality as two rows, whose indices are returned too (the input of
/// [`LiftedFaces::general`]).
pub fn integer_system(p: &HPolytope) -> (Vec<Vec<BigInt>>, Vec<usize>) {
    let row_of = |r: &crate::polytope::Inequality| {
        let values: Vec<Q> = r.coeffs.iter().chain([&r.rhs]).cloned().collect();
        integer_row(&values).0
    };
    let mut rows: Vec<Vec<BigInt>> = p.inequalities.iter().map(row_of).collect();
    let mut equalities = Vec::new();
    for e in &p.equalities {
        let row = row_of(e);
        let negated: Vec<BigInt> = row.iter().map(|x| -x).collect();
        equalities.extend([rows.len(), rows.len() + 1]);
        rows.extend([row, negated]);
    }
    (rows, equalities)
}

/// `row := e[p] * row - row[p] * e` (with `e[p] > 0`, a positive scaling of `row`), which
/// clears column `p`; then `row` is made primitive.
fn eliminate_with(row: &mut [BigInt], p: usize, e: &[BigInt]) {
    if row[p].is_zero() {
        return;
    }
    let factor = std::mem::take(&mut row[p]);
    for (x, y) in row.iter_mut().zip(e) {
        if !y.is_zero() || !x.is_zero() {
            *x = &e[p] * &*x - &factor * y;
        }
    }
    row[p] = BigInt::zero();
    make_primitive(row);
}

/// Fraction-free Gauss-Jordan elimination of the equality rows `(coeffs.., rhs)` over the
/// first `d` columns: `(pivot column, row)` pairs, each row primitive with a positive entry
/// at its pivot and zeros at the other pivots. `None` when the rows are inconsistent
/// (some combination reads `0 = nonzero`).
fn echelon(rows: impl Iterator<Item = Vec<BigInt>>, d: usize) -> Option<Vec<(usize, Vec<BigInt>)>> {
    let mut reduced: Vec<(usize, Vec<BigInt>)> = Vec::new();
    for mut row in rows {
        for (p, e) in &reduced {
            eliminate_with(&mut row, *p, e);
        }
        let Some(p) = (0..d).find(|&v| !row[v].is_zero()) else {
            if row[d].is_zero() {
                continue;
            }
            return None;
        };
        if row[p].is_negative() {
            row.iter_mut().for_each(|x| *x = -std::mem::take(x));
        }
        for (_, e) in reduced.iter_mut() {
            eliminate_with(e, p, &row);
        }
        reduced.push((p, row));
    }
    Some(reduced)
}

/// [`eliminate_with`] in `i128`; `None` on overflow.
fn small_eliminate_with(row: &mut [i128], p: usize, e: &[i128]) -> Option<()> {
    let factor = row[p];
    if factor == 0 {
        return Some(());
    }
    for (x, &y) in row.iter_mut().zip(e) {
        *x = e[p].checked_mul(*x)?.checked_sub(factor.checked_mul(y)?)?;
    }
    row[p] = 0;
    let g = row.iter().fold(0i128, |g, &x| gcd(g, x));
    if g > 1 {
        row.iter_mut().for_each(|x| *x /= g);
    }
    Some(())
}

/// The gcd of `|a|` and `|b|` (`gcd(0, 0) = 0`); 1 when it does not fit (`2^127`, only for
/// entries `i128::MIN`), which leaves the row unscaled.
fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(1)
}

/// Pivot rows `(pivot column, row)` in machine integers.
type SmallEchelon = Vec<(usize, Vec<i128>)>;

/// [`echelon`] in `i128`; `None` on overflow, `Some(None)` when inconsistent.
fn small_echelon(rows: impl Iterator<Item = Vec<i128>>, d: usize) -> Option<Option<SmallEchelon>> {
    let mut reduced: SmallEchelon = Vec::new();
    for mut row in rows {
        for (p, e) in &reduced {
            small_eliminate_with(&mut row, *p, e)?;
        }
        let Some(p) = (0..d).find(|&v| row[v] != 0) else {
            if row[d] == 0 {
                continue;
            }
            return Some(None);
        };
        if row[p] < 0 {
            for x in row.iter_mut() {
                *x = x.checked_neg()?;
            }
        }
        for (_, e) in reduced.iter_mut() {
            small_eliminate_with(e, p, &row)?;
        }
        reduced.push((p, row));
    }
    Some(Some(reduced))
}

/// What the restricted rows alone show.
enum Implied {
    /// Some row reads `0 <= negative` on the affine hull: the face is empty.
    Empty,
    /// These lifted rows are tight on the whole face: a row that reads `0 <= 0`, and both
    /// rows of every pair reading `w . y <= beta` and `-w . y <= -beta` (so `w . y = beta`).
    Rows(Vec<usize>),
}

/// The implied equalities of [`Implied`], found by exact comparison of primitive rows (the
/// rows are made primitive in place).
fn implied_equalities(restricted: &mut Restricted) -> Implied {
    let (_, rows, owner) = restricted;
    let mut tight = Vec::new();
    let mut seen: BTreeMap<Vec<BigInt>, usize> = BTreeMap::new();
    for (k, (coeffs, rhs)) in rows.iter_mut().enumerate() {
        if coeffs.iter().all(Zero::is_zero) {
            match rhs.sign() {
                num_bigint::Sign::Minus => return Implied::Empty,
                num_bigint::Sign::NoSign => tight.push(owner[k]),
                num_bigint::Sign::Plus => {}
            }
            continue;
        }
        let mut key: Vec<BigInt> = coeffs.iter().chain([&*rhs]).cloned().collect();
        make_primitive(&mut key);
        let negated: Vec<BigInt> = key.iter().map(|x| -x).collect();
        if let Some(&other) = seen.get(&negated) {
            tight.push(owner[k]);
            tight.push(owner[other]);
        }
        seen.entry(key).or_insert(k);
    }
    tight.sort_unstable();
    tight.dedup();
    Implied::Rows(tight)
}

/// Whether facet tests ask the float LP for a proposal first (on unless a benchmark or a
/// test turns it off to compare: the answers are the same either way).
static FLOAT_HINTS: AtomicBool = AtomicBool::new(true);

/// Turns the float proposals of the facet tests on or off, for the whole process.
pub fn set_float_hints(enabled: bool) {
    FLOAT_HINTS.store(enabled, Ordering::Relaxed);
}

fn float_hints_enabled() -> bool {
    FLOAT_HINTS.load(Ordering::Relaxed)
}

/// The face LP gives row `r . y <= b` the weight `2^e` on `t` (`r . y + 2^e t <= b`), `e` the
/// bit length of the largest coefficient: near `|r|`, so that `t` is about a distance and the
/// float LP's optimum is a well-centred point. Positive weights change neither the sign of
/// the optimum nor which rows can be tight on the whole face.
fn depth_weight_exponent(coeffs: &[BigInt]) -> u64 {
    coeffs.iter().map(BigInt::bits).max().unwrap_or(0)
}

/// Whether `point` (the float LP's proposal, `float::interior`) satisfies every restricted
/// row strictly, decided exactly: then the face LP's optimum is positive (the point with a
/// small enough `t > 0` is feasible), so the equalities given are the whole equality set.
/// `false` says nothing (no proposal, or a wrong one), and the exact LP decides.
fn strictly_inside(restricted: &Restricted, point: Option<&DyadicPoint>) -> bool {
    let Some(point) = point else {
        return false;
    };
    let (_, rows, _) = restricted;
    // y = z 2^e, so r . y < b is r . z < b 2^-e for e <= 0, and r . z 2^e < b otherwise.
    let shift = point.exponent.unsigned_abs() as usize;
    rows.iter().all(|(coeffs, rhs)| {
        let mut lhs = BigInt::zero();
        for (a, z) in coeffs.iter().zip(&point.numerators) {
            if !a.is_zero() && !z.is_zero() {
                lhs += a * z;
            }
        }
        if point.exponent <= 0 {
            lhs < (rhs << shift)
        } else {
            (lhs << shift) < *rhs
        }
    })
}

/// The optimum of the face LP.
enum Depth {
    /// `t* > 0`: the equalities given are the whole equality set.
    Positive,
    /// `t* = 0`: these further rows are tight on the whole face.
    Zero(Vec<usize>),
    /// The face is empty.
    Empty,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::polytope::hrep::Inequality;

    fn restricted(rows: &[(&[i64], i64)]) -> Restricted {
        let rows: Vec<(Vec<BigInt>, BigInt)> = rows
            .iter()
            .map(|(c, b)| {
                (
                    c.iter().map(|&x| BigInt::from(x)).collect(),
                    BigInt::from(*b),
                )
            })
            .collect();
        let owner = (0..rows.len()).collect();
        (2, rows, owner)
    }

    fn point(numerators: [i64; 2], exponent: i32) -> DyadicPoint {
        DyadicPoint {
            numerators: numerators.iter().map(|&x| BigInt::from(x)).collect(),
            exponent,
        }
    }

    #[test]
    fn a_proposed_point_counts_only_when_strictly_inside() {
        // 0 <= x <= 1, 0 <= y <= 1.
        let square = restricted(&[(&[1, 0], 1), (&[-1, 0], 0), (&[0, 1], 1), (&[0, -1], 0)]);
        // (1/2, 1/4) is inside; (1, 1/2) is on the boundary; (3/2, 0) is outside.
        assert!(strictly_inside(&square, Some(&point([2, 1], -2))));
        assert!(!strictly_inside(&square, Some(&point([2, 1], -1))));
        assert!(!strictly_inside(&square, Some(&point([3, 0], -1))));
        assert!(!strictly_inside(&square, None));
        // A positive exponent: (2, 2) in 0 <= x, y <= 3 but not in the unit square.
        let big = restricted(&[(&[1, 0], 3), (&[-1, 0], 0), (&[0, 1], 3), (&[0, -1], 0)]);
        assert!(strictly_inside(&big, Some(&point([1, 1], 1))));
        assert!(!strictly_inside(&square, Some(&point([1, 1], 1))));
    }

    /// The prepared test for the polytope of `rows`, built as tuple elimination builds it.
    fn setup(rows: &[(&[i64], i64)], eliminate: &[usize]) -> Option<LiftedFaces> {
        let p = polytope(rows);
        let (ints, equalities) = integer_system(&p);
        LiftedFaces::general(&ints, p.dim, eliminate, &equalities).unwrap()
    }

    fn polytope(rows: &[(&[i64], i64)]) -> HPolytope {
        let ineqs = rows
            .iter()
            .map(|(a, b)| Inequality::from_ints(a, *b))
            .collect();
        HPolytope::from_inequalities(rows[0].0.len(), ineqs)
    }

    #[test]
    fn flat_lift_facets_and_hull_equalities() {
        // The unit square in the plane z = 0 (rows 4 and 5 are the equality z = 0 as a pair),
        // eliminating x: the segment 0 <= y <= 1 at z = 0.
        let rows: Vec<Vec<BigInt>> = [
            [-1, 0, 0, 0],
            [1, 0, 0, 1],
            [0, -1, 0, 0],
            [0, 1, 0, 1],
            [0, 0, 1, 0],
            [0, 0, -1, 0],
        ]
        .iter()
        .map(|r| r.iter().map(|&v| BigInt::from(v)).collect())
        .collect();
        let faces = LiftedFaces::general(&rows, 3, &[0], &[4, 5])
            .unwrap()
            .unwrap();
        assert_eq!(faces.base_excess, 1);
        let hull = faces.hull_equalities();
        assert_eq!(hull.len(), 1);
        let z: Vec<BigInt> = [0, 0, 1, 0].iter().map(|&v| BigInt::from(v)).collect();
        let minus_z: Vec<BigInt> = z.iter().map(|v| -v).collect();
        assert!(hull[0] == z || hull[0] == minus_z, "{:?}", hull[0]);
        // y >= 0 and y <= 1 are facets of the segment; z <= 0 holds with equality on it.
        assert!(faces.is_facet(&[2]).unwrap());
        assert!(faces.is_facet(&[3]).unwrap());
        assert!(!faces.is_facet(&[4]).unwrap());
        // x <= 0 and x >= 1 together: empty.
        let mut empty = rows.clone();
        empty[1] = [1, 0, 0, -1].iter().map(|&v| BigInt::from(v)).collect();
        assert!(LiftedFaces::general(&empty, 3, &[0], &[4, 5])
            .unwrap()
            .is_none());
    }

    #[test]
    fn full_dimensional_projections_are_told_from_flat_ones() {
        // The unit square in the plane z = 0 of R^3 (z = 0 as two inequalities).
        let flat: &[(&[i64], i64)] = &[
            (&[-1, 0, 0], 0),
            (&[1, 0, 0], 1),
            (&[0, -1, 0], 0),
            (&[0, 1, 0], 1),
            (&[0, 0, 1], 0),
            (&[0, 0, -1], 0),
        ];
        let p = polytope(flat);
        // Onto (x, y): the square itself; onto (y, z) or (x, z): a segment.
        assert_eq!(
            projection_is_full_dimensional(&p, &[2]).unwrap(),
            Some(true)
        );
        assert_eq!(
            projection_is_full_dimensional(&p, &[0]).unwrap(),
            Some(false)
        );
        assert_eq!(
            projection_is_full_dimensional(&p, &[1]).unwrap(),
            Some(false)
        );
        // The same plane as an equality, and tilted: z = x + y is flat over (x, y, z) but
        // every projection onto two coordinates is full-dimensional.
        let mut q = polytope(&flat[..4]);
        q.equalities.push(Inequality::from_ints(&[1, 1, -1], 0));
        for drop in 0..3 {
            assert_eq!(
                projection_is_full_dimensional(&q, &[drop]).unwrap(),
                Some(true)
            );
        }
        // A full-dimensional box: one LP, true for any projection.
        let cube: Vec<(&[i64], i64)> = vec![
            (&[-1, 0, 0], 0),
            (&[1, 0, 0], 1),
            (&[0, -1, 0], 0),
            (&[0, 1, 0], 1),
            (&[0, 0, -1], 0),
            (&[0, 0, 1], 1),
        ];
        assert_eq!(
            projection_is_full_dimensional(&polytope(&cube), &[0, 1]).unwrap(),
            Some(true)
        );
        // x <= 0 and x >= 1: empty.
        let empty: &[(&[i64], i64)] = &[(&[1, 0, 0], 0), (&[-1, 0, 0], -1)];
        assert_eq!(
            projection_is_full_dimensional(&polytope(empty), &[2]).unwrap(),
            None
        );
    }

    #[test]
    fn square_pyramid_shadow() {
        // Base [-1, 1]^2 at z = 0, apex (0, 0, 1); eliminating z gives the square.
        let rows: &[(&[i64], i64)] = &[
            (&[0, 0, -1], 0), // 0: z >= 0
            (&[1, 0, 1], 1),  // 1
            (&[-1, 0, 1], 1), // 2
            (&[0, 1, 1], 1),  // 3
            (&[0, -1, 1], 1), // 4
            (&[1, 1, 1], 2),  // 5: touches only the base corner (1, 1, 0)
            (&[1, 0, 1], 3),  // 6: never tight
        ];
        let faces = setup(rows, &[2]).unwrap();
        // x <= 1 from rows 0 and 1: the face is the base edge x = 1, a facet of the square.
        assert!(faces.is_facet(&[0, 1]).unwrap());
        // x + y <= 2 from rows 0 and 5: touches the square only at (1, 1).
        assert!(!faces.is_facet(&[0, 5]).unwrap());
        // x <= 3 from rows 0 and 6: never tight.
        assert!(!faces.is_facet(&[0, 6]).unwrap());
        // A non-vertical row alone: no vertical row in its span (excess 0).
        assert!(!faces.is_facet(&[0]).unwrap());
    }

    #[test]
    fn vertical_rows_and_hidden_equalities() {
        // The unit cube in (x, y, z) with the extra row x + z <= 1, eliminating z: on the
        // face x = 1 the rows x <= 1 and z >= 0 force z = 0 and x + z <= 1 is tight too.
        let rows: &[(&[i64], i64)] = &[
            (&[1, 0, 0], 1),
            (&[-1, 0, 0], 0),
            (&[0, 1, 0], 1),
            (&[0, -1, 0], 0),
            (&[0, 0, 1], 1),
            (&[0, 0, -1], 0),
            (&[1, 0, 1], 1),
        ];
        let faces = setup(rows, &[2]).unwrap();
        for vertical in 0..4 {
            assert!(faces.is_facet(&[vertical]).unwrap());
        }
        // x <= 1 again, from rows 5 and 6: its face {x = 1, z = 0} projects onto a facet.
        assert!(faces.is_facet(&[5, 6]).unwrap());
    }

    #[test]
    fn hidden_equalities_found_by_the_lp() {
        // x in [-1, 0], y <= -x, z <= -x, y + z >= x: on x = 0 the last three force
        // y = z = 0 with no two of them opposite, so only the LP (t* = 0) sees it. The
        // shadow in (x, y) is the triangle (0, 0), (-1, -2), (-1, 1).
        let rows: &[(&[i64], i64)] = &[
            (&[1, 0, 0], 0),
            (&[1, 1, 0], 0),
            (&[1, 0, 1], 0),
            (&[1, -1, -1], 0),
            (&[-1, 0, 0], 1),
        ];
        let faces = setup(rows, &[2]).unwrap();
        // x <= 0 touches the triangle at its vertex (0, 0) only.
        assert!(!faces.is_facet(&[0]).unwrap());
        // x >= -1 is the edge from (-1, -2) to (-1, 1).
        assert!(faces.is_facet(&[4]).unwrap());
        // y <= -x (rows 1 alone: vertical) is the edge from (0, 0) to (-1, 1).
        assert!(faces.is_facet(&[1]).unwrap());
        // y >= 2x from rows 2 and 3 (z eliminated) is the edge from (0, 0) to (-1, -2).
        assert!(faces.is_facet(&[2, 3]).unwrap());
    }

    #[test]
    fn machine_and_big_integer_paths_agree() {
        let rows: &[(&[i64], i64)] = &[
            (&[0, 0, -1], 0),
            (&[1, 0, 1], 1),
            (&[-1, 0, 1], 1),
            (&[0, 1, 1], 1),
            (&[0, -1, 1], 1),
            (&[1, 1, 1], 2),
            (&[1, 0, 1], 3),
            (&[2, 3, -5], 7),
        ];
        let small = setup(rows, &[2]).unwrap();
        let mut big = setup(rows, &[2]).unwrap();
        big.small = None;
        for equal in [
            &[][..],
            &[0],
            &[0, 1],
            &[0, 5],
            &[1, 2, 3],
            &[0, 1, 2],
            &[0, 6],
        ] {
            assert_eq!(
                small.restrict_small(equal),
                Some(big.restrict(equal)),
                "{equal:?}"
            );
        }
        for support in [&[0, 1][..], &[0, 5], &[0, 6], &[0, 7]] {
            assert_eq!(
                small.is_facet(support).unwrap(),
                big.is_facet(support).unwrap(),
                "{support:?}"
            );
        }
        // Overflow falls back: entries near 2^126 cannot be multiplied in i128.
        let mut row = vec![1i128 << 100, 1];
        assert_eq!(small_eliminate_with(&mut row, 0, &[1i128 << 100, 3]), None);
    }

    #[test]
    fn lower_dimensional_input_has_a_base_excess_and_empty_input_none() {
        // x = 0, y <= 1, eliminating y: the point x = 0, of dimension 2 - 1 - 1 = 0.
        let flat = setup(&[(&[1, 0], 0), (&[-1, 0], 0), (&[0, 1], 1)], &[1]).unwrap();
        assert_eq!((flat.base.clone(), flat.base_excess), (vec![0, 1], 1));
        assert!(setup(&[(&[1, 0], -1), (&[-1, 0], -1)], &[1]).is_none());
    }
}
