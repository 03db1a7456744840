//! The exact candidate filter: the face quadruples that can pass P3, found without visiting
//! the others one by one.
//!
//! P3 for centred pyramids (SPEC section 4) asks that every choice of one edge per pyramid
//! has four non-zero cofactors of one sign. Cofactor `lambda_i` does not depend on the edge
//! of pyramid `i`, so (as in `grasp::p3::p3_sign`) P3 holds iff for each of the four triples
//! of the quadruple `det(e_x, e_y, e_z)` has one constant non-zero sign over the `m^3` edge
//! choices, and the four signs agree: with positions `a < b < c < d` and
//! `sigma = s(a, b, c)`, `s(a, b, d) = -sigma`, `s(a, c, d) = sigma`, `s(b, c, d) = -sigma`.
//! The sign of a triple depends on three faces only, so it is computed once per triple (not
//! once per quadruple), and stored as two bitsets per pair of faces (the third faces of
//! positive and of negative sign). The quadruples of a pair `(a, b)` and a last face `d`
//! are then the bits of `S_ab[sigma] & S_ad[-sigma] & S_bd[sigma]` between `b` and `d`,
//! 64 third faces per word: a pair or triple that cannot complete costs one AND, not one
//! P3 each. The filter is exactly P3, so it drops no P3 quadruple, and every quadruple it
//! returns is still planned (and its P3 decided again) by the pipeline.
//!
//! Determinants use the edges as primitive integer vectors. When every coordinate is below
//! 2^40 in absolute value, a cross product has coordinates below 2 * 2^80 and a dot product
//! with a third vector is below 3 * 2 * 2^120 < 2^123, so `i128` is exact without
//! overflow checks. Up to `Wide::DET3_BITS` (192) bits they are computed in the
//! stack-allocated 640-bit `num::Wide` (its bound is argued there): float32 meshes have
//! pyramid edges of 160 to 175 bits, and this is 2.5 times faster than `BigInt`, whose
//! every product allocates. Beyond that every determinant is a `BigInt` one.
//!
//! Which directions: the centred pyramids at mu (`--pyramids full`), the face normals
//! (`shrunk`: a quadruple is planned at some mu' iff its normals positively span R^3, the
//! m = 1 case of the same test), or, where tilted sub-pyramids may be planned (`best`,
//! `tilted`), the square pyramids circumscribed about the Coulomb cones of `mu / divisor`
//! read as *cones*: a triple then allows every sign that some choice of its directions gives
//! (the determinant is multilinear, so the signs it takes over the cones are those at
//! their edges), and a quadruple passes if for some sign `sigma` each of its four triples
//! allows the sign P3 needs. That is necessary for some directions in the cones to
//! positively span R^3 (the cofactors of spanning directions have one sign), hence for any
//! pyramids inside them to satisfy P3: centred ones (the normals are in the cones) and the
//! tilted ones of `plan::pyramids` (`best` tilts a quadruple only when directions inside the
//! cones of `mu / TILT_BELOW` balance, and balancing directions in open cones can be chosen
//! spanning, `grasp::tilt`). So the filter drops no quadruple the planner would plan.

use super::pipeline::{PlanError, PlanOptions};
use super::pyramids::PyramidMode;
use super::quadruples::quadruple_index;
use crate::grasp::friction::inscribed_pyramid;
use crate::grasp::tilt::circumscribed_pyramid;
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::num::Wide;
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use rayon::prelude::*;

/// Below this many quadruples a plan visits every quadruple and keeps a record of each
/// (with the largest mu' of those that fail P3, which takes a bisection per quadruple);
/// from it on the filter skips the quadruples that fail P3 without records, and the
/// summary counts them (`p3_filtered`). Corpus objects (up to 20 faces, 4,845 quadruples)
/// stay below.
pub const FILTER_FROM_QUADRUPLES: u128 = 100_000;

/// Coordinates below this bound (in absolute value) take the `i128` determinant.
const SMALL: i64 = 1 << 40;

/// The directions of every face (pyramid edges or the normal) as primitive integer vectors.
#[derive(Clone, Debug)]
pub struct Directions {
    big: Vec<Vec<[BigInt; 3]>>,
    /// The same vectors in the smallest fixed-width integers that compute their
    /// determinants exactly, if any do.
    fast: Fast,
    /// Whether a triple allows a sign that some choice of directions gives (cones), rather
    /// than the one sign every choice gives (P3 of pyramids).
    possible: bool,
}

/// The directions in fixed-width integers.
#[derive(Clone, Debug)]
enum Fast {
    /// Every coordinate below [`SMALL`].
    I128(Vec<Vec<[i128; 3]>>),
    /// Every coordinate below `2^Wide::DET3_BITS`.
    Wide(Vec<Vec<[Wide; 3]>>),
    /// Some coordinate too large for either: `BigInt` determinants.
    None,
}

/// The integers a [`Directions`] computes its determinants in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Arithmetic {
    I128,
    Wide,
    BigInt,
}

/// What the filter tests, for a plan's options.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilterKind {
    /// P3 of the centred pyramids at mu (`--pyramids full`).
    Pyramids,
    /// The face normals positively span R^3 (`--pyramids shrunk`).
    Normals,
    /// Some directions in the square pyramids circumscribed about the Coulomb cones of
    /// `mu / divisor` can positively span R^3: for some common sign, each triple's
    /// determinant can take it (`--pyramids best` with divisor `TILT_BELOW`, `tilted`
    /// with 1; see the module comment).
    Cones { divisor: i64 },
}

/// The filter that is sound for a plan's pyramid mode, or `None` when tilted sub-pyramids
/// may plan quadruples that fail centred P3.
pub fn filter_kind(options: &PlanOptions) -> Option<FilterKind> {
    filter_kind_of(options.pyramids)
}

/// [`filter_kind`] from the pyramid mode.
pub fn filter_kind_of(mode: PyramidMode) -> Option<FilterKind> {
    Some(match mode {
        PyramidMode::Full => FilterKind::Pyramids,
        PyramidMode::Shrunk => FilterKind::Normals,
        PyramidMode::Best => FilterKind::Cones {
            divisor: super::pyramids::TILT_BELOW,
        },
        PyramidMode::Tilted => FilterKind::Cones { divisor: 1 },
    })
}

/// The number of quadruples of a full run (or of a merge of its shards) that the filter
/// rejects: none below [`FILTER_FROM_QUADRUPLES`] or without a sound filter, else all but
/// the candidates.
pub fn filtered_count(
    object: &Object,
    mu: &crate::num::Q,
    cone: usize,
    kind: Option<FilterKind>,
) -> Result<u64, PlanError> {
    let total = crate::plan::quadruples::quadruple_count(object.faces.len()).unwrap_or(0);
    let Some(kind) = kind.filter(|_| total >= FILTER_FROM_QUADRUPLES) else {
        return Ok(0);
    };
    let directions = Directions::new(object, mu, cone, kind)?;
    Ok((total - candidate_count(&directions)) as u64)
}

/// The positive multiple of `v` with integer coordinates (times the lcm of denominators).
fn integer_vector(v: &Vec3) -> [BigInt; 3] {
    let scale =
        v.0.iter()
            .fold(BigInt::one(), |acc, c| crate::num::lcm(&acc, c.denom()));
    let ints: [BigInt; 3] = std::array::from_fn(|k| v.0[k].numer() * (&scale / v.0[k].denom()));
    let g = ints
        .iter()
        .fold(BigInt::zero(), |acc, c| crate::num::gcd(&acc, c));
    if g.is_zero() {
        return ints;
    }
    let g = g.abs();
    ints.map(|c| c / &g)
}

impl Directions {
    /// The directions `kind` tests, for every face of `object` at the options' mu and m.
    pub fn new(
        object: &Object,
        mu: &crate::num::Q,
        cone: usize,
        kind: FilterKind,
    ) -> Result<Directions, PlanError> {
        let mut vectors = Vec::with_capacity(object.faces.len());
        for (face, f) in object.faces.iter().enumerate() {
            let friction = |error| PlanError::Friction { face, error };
            let dirs = match kind {
                FilterKind::Normals => vec![f.normal.clone()],
                FilterKind::Pyramids => inscribed_pyramid(f, mu, cone).map_err(friction)?.edges,
                FilterKind::Cones { divisor } => {
                    let small = mu / &crate::num::Q::from_int(divisor.max(1));
                    circumscribed_pyramid(f, &small).map_err(friction)?.edges
                }
            };
            vectors.push(dirs);
        }
        let directions = Directions::from_vectors(&vectors);
        Ok(match kind {
            FilterKind::Cones { .. } => directions.possible_signs(),
            _ => directions,
        })
    }

    /// The directions of faces given as lists of rational vectors.
    pub fn from_vectors(vectors: &[Vec<Vec3>]) -> Directions {
        let big: Vec<Vec<[BigInt; 3]>> = vectors
            .iter()
            .map(|dirs| dirs.iter().map(integer_vector).collect())
            .collect();
        let bits = big.iter().flatten().flatten().map(|c| c.bits()).max();
        let arithmetic = match bits.unwrap_or(0) {
            b if b <= u64::from(SMALL.trailing_zeros()) => Arithmetic::I128,
            b if b <= Wide::DET3_BITS => Arithmetic::Wide,
            _ => Arithmetic::BigInt,
        };
        let directions = Directions {
            big,
            fast: Fast::None,
            possible: false,
        };
        directions.computed_in(arithmetic)
    }

    /// The same directions with determinants computed in `arithmetic`. Panics if the
    /// coordinates are too large for it (tests use it to compare the three).
    pub fn computed_in(mut self, arithmetic: Arithmetic) -> Directions {
        self.fast = match arithmetic {
            Arithmetic::I128 => {
                Fast::I128(self.converted(|c| c.to_i128().filter(|x| x.abs() < i128::from(SMALL))))
            }
            Arithmetic::Wide => Fast::Wide(self.converted(|c| {
                Some(c)
                    .filter(|c| c.bits() <= Wide::DET3_BITS)
                    .and_then(Wide::from_bigint)
            })),
            Arithmetic::BigInt => Fast::None,
        };
        self
    }

    fn converted<T>(&self, convert: impl Fn(&BigInt) -> Option<T>) -> Vec<Vec<[T; 3]>> {
        self.big
            .iter()
            .map(|dirs| {
                dirs.iter()
                    .map(|v| {
                        let [x, y, z] = v.each_ref().map(&convert);
                        [x, y, z].map(|c| c.expect("coordinate too large for the arithmetic"))
                    })
                    .collect()
            })
            .collect()
    }

    /// The integers the determinants are computed in.
    pub fn arithmetic(&self) -> Arithmetic {
        match self.fast {
            Fast::I128(_) => Arithmetic::I128,
            Fast::Wide(_) => Arithmetic::Wide,
            Fast::None => Arithmetic::BigInt,
        }
    }

    /// The same directions read as cones: a triple allows every sign some choice of its
    /// directions gives.
    pub fn possible_signs(mut self) -> Directions {
        self.possible = true;
        self
    }

    /// The same directions with `BigInt` determinants (to test the fixed-width paths).
    pub fn big_only(self) -> Directions {
        self.computed_in(Arithmetic::BigInt)
    }

    /// The number of faces.
    pub fn faces(&self) -> usize {
        self.big.len()
    }

    /// The sign of `det(x, y, z)` when it is one non-zero sign for every choice of a
    /// direction of face `x`, `y` and `z`: 1 or -1; 0 otherwise (some zero or both signs).
    pub fn triple_sign(&self, x: usize, y: usize, z: usize) -> i8 {
        match &self.fast {
            Fast::I128(d) => constant_sign(&d[x], &d[y], &d[z]),
            Fast::Wide(d) => constant_sign(&d[x], &d[y], &d[z]),
            Fast::None => constant_sign(&self.big[x], &self.big[y], &self.big[z]),
        }
    }

    /// The signs triple `(x, y, z)` allows, as `(positive, negative)`: the one constant
    /// sign of [`triple_sign`](Self::triple_sign), or for cones every sign some choice of
    /// directions gives (the determinant is multilinear, so its extremes over the cones are
    /// at their edges).
    pub fn allowed_signs(&self, x: usize, y: usize, z: usize) -> (bool, bool) {
        if !self.possible {
            let s = self.triple_sign(x, y, z);
            return (s > 0, s < 0);
        }
        match &self.fast {
            Fast::I128(d) => possible_signs(&d[x], &d[y], &d[z]),
            Fast::Wide(d) => possible_signs(&d[x], &d[y], &d[z]),
            Fast::None => possible_signs(&self.big[x], &self.big[y], &self.big[z]),
        }
    }

    /// Whether faces `q` (distinct, increasing) pass the filter: for some sign `sigma`,
    /// `s(a, b, c) = sigma`, `s(a, b, d) = -sigma`, `s(a, c, d) = sigma`, `s(b, c, d) =
    /// -sigma` are allowed (the module comment). For pyramids this is P3.
    pub fn passes(&self, q: [usize; 4]) -> bool {
        let [a, b, c, d] = q;
        let allows = |x, y, z, sign: i8| {
            let (p, n) = self.allowed_signs(x, y, z);
            if sign > 0 {
                p
            } else {
                n
            }
        };
        [1i8, -1].iter().any(|&sigma| {
            allows(a, b, c, sigma)
                && allows(a, b, d, -sigma)
                && allows(a, c, d, sigma)
                && allows(b, c, d, -sigma)
        })
    }
}

/// The signs `det(a, b, c)` takes over choices of one vector from each set.
#[derive(Clone, Copy, Debug, Default)]
struct Taken {
    positive: bool,
    negative: bool,
    zero: bool,
}

/// Integers in which `det(a, b, c) = a . (b x c)` is computed exactly.
trait DetInteger: Sized {
    fn cross(b: &[Self; 3], c: &[Self; 3]) -> [Self; 3];
    /// The sign of `a . w`.
    fn dot_sign(a: &[Self; 3], w: &[Self; 3]) -> i8;
}

/// Coordinates below [`SMALL`]: products and sums stay below 2^123 (module comment).
impl DetInteger for i128 {
    fn cross(b: &[i128; 3], c: &[i128; 3]) -> [i128; 3] {
        [
            b[1] * c[2] - b[2] * c[1],
            b[2] * c[0] - b[0] * c[2],
            b[0] * c[1] - b[1] * c[0],
        ]
    }
    fn dot_sign(a: &[i128; 3], w: &[i128; 3]) -> i8 {
        (a[0] * w[0] + a[1] * w[1] + a[2] * w[2]).signum() as i8
    }
}

/// Coordinates below `2^Wide::DET3_BITS`.
impl DetInteger for Wide {
    fn cross(b: &[Wide; 3], c: &[Wide; 3]) -> [Wide; 3] {
        [
            b[1].mul(&c[2]).sub(&b[2].mul(&c[1])),
            b[2].mul(&c[0]).sub(&b[0].mul(&c[2])),
            b[0].mul(&c[1]).sub(&b[1].mul(&c[0])),
        ]
    }
    fn dot_sign(a: &[Wide; 3], w: &[Wide; 3]) -> i8 {
        a[0].mul(&w[0])
            .add(&a[1].mul(&w[1]))
            .add(&a[2].mul(&w[2]))
            .signum()
    }
}

impl DetInteger for BigInt {
    fn cross(b: &[BigInt; 3], c: &[BigInt; 3]) -> [BigInt; 3] {
        [
            &b[1] * &c[2] - &b[2] * &c[1],
            &b[2] * &c[0] - &b[0] * &c[2],
            &b[0] * &c[1] - &b[1] * &c[0],
        ]
    }
    fn dot_sign(a: &[BigInt; 3], w: &[BigInt; 3]) -> i8 {
        let d = &a[0] * &w[0] + &a[1] * &w[1] + &a[2] * &w[2];
        if d.is_positive() {
            1
        } else if d.is_negative() {
            -1
        } else {
            0
        }
    }
}

/// The signs of `det(a, b, c)` over every choice of `a` in `x`, `b` in `y`, `c` in `z`,
/// stopping as soon as `known` says the rest cannot change the answer.
fn signs_taken<T: DetInteger>(
    x: &[[T; 3]],
    y: &[[T; 3]],
    z: &[[T; 3]],
    known: fn(&Taken) -> bool,
) -> Taken {
    let mut taken = Taken::default();
    for b in y {
        for c in z {
            let cross = T::cross(b, c);
            for a in x {
                match T::dot_sign(a, &cross) {
                    1 => taken.positive = true,
                    -1 => taken.negative = true,
                    _ => taken.zero = true,
                }
                if known(&taken) {
                    return taken;
                }
            }
        }
    }
    taken
}

/// The one non-zero sign every choice gives, else 0.
fn constant_sign<T: DetInteger>(x: &[[T; 3]], y: &[[T; 3]], z: &[[T; 3]]) -> i8 {
    let taken = signs_taken(x, y, z, |t| t.zero || (t.positive && t.negative));
    match taken {
        Taken { zero: true, .. } => 0,
        Taken {
            positive: true,
            negative: false,
            ..
        } => 1,
        Taken {
            positive: false,
            negative: true,
            ..
        } => -1,
        _ => 0,
    }
}

/// Which of the signs (positive, negative) some choice gives.
fn possible_signs<T: DetInteger>(x: &[[T; 3]], y: &[[T; 3]], z: &[[T; 3]]) -> (bool, bool) {
    let taken = signs_taken(x, y, z, |t| t.positive && t.negative);
    (taken.positive, taken.negative)
}

/// The triple signs of the faces added so far, in the order they were added (positions),
/// as bitsets per pair of positions: for `x < y`, bit `z` of `plus[pair(x, y)]` is set iff
/// `s(x, y, z) = 1`, of `minus[...]` iff it is -1.
#[derive(Debug)]
pub struct TripleTable<'a> {
    directions: &'a Directions,
    /// The face at each position.
    order: Vec<usize>,
    plus: Vec<Vec<u64>>,
    minus: Vec<Vec<u64>>,
}

fn pair(x: usize, y: usize) -> usize {
    y * (y - 1) / 2 + x
}

fn set_bit(set: &mut Vec<u64>, bit: usize) {
    let word = bit / 64;
    if set.len() <= word {
        set.resize(word + 1, 0);
    }
    set[word] |= 1 << (bit % 64);
}

fn word(set: &[u64], w: usize) -> u64 {
    set.get(w).copied().unwrap_or(0)
}

impl<'a> TripleTable<'a> {
    pub fn new(directions: &'a Directions) -> TripleTable<'a> {
        TripleTable {
            directions,
            order: Vec::new(),
            plus: Vec::new(),
            minus: Vec::new(),
        }
    }

    /// The faces added so far, by position.
    pub fn order(&self) -> &[usize] {
        &self.order
    }

    fn set(&mut self, x: usize, y: usize, z: usize, sign: i8) {
        let p = pair(x, y);
        match sign {
            1 => set_bit(&mut self.plus[p], z),
            -1 => set_bit(&mut self.minus[p], z),
            _ => {}
        }
    }

    fn sets(&self, x: usize, y: usize, sign: i8) -> &[u64] {
        if sign > 0 {
            &self.plus[pair(x, y)]
        } else {
            &self.minus[pair(x, y)]
        }
    }

    /// Adds `face` as the next position `d` and returns the quadruples whose last position
    /// is `d` and that pass P3, as faces (increasing).
    pub fn add(&mut self, face: usize) -> Vec<[usize; 4]> {
        let d = self.order.len();
        self.order.push(face);
        for _ in 0..d {
            self.plus.push(Vec::new());
            self.minus.push(Vec::new());
        }
        // s(a, b, d) for all a < b < d, in parallel over a.
        let directions = self.directions;
        let order = self.order.clone();
        let signs: Vec<Vec<(bool, bool)>> = (0..d)
            .into_par_iter()
            .map(|a| {
                (a + 1..d)
                    .map(|b| directions.allowed_signs(order[a], order[b], order[d]))
                    .collect()
            })
            .collect();
        for (a, row) in signs.iter().enumerate() {
            for (offset, &(positive, negative)) in row.iter().enumerate() {
                let b = a + 1 + offset;
                for (allowed, s) in [(positive, 1i8), (negative, -1)] {
                    if allowed {
                        // det(a, b, d) = s, det(a, d, b) = -s, det(b, d, a) = s.
                        self.set(a, b, d, s);
                        self.set(a, d, b, -s);
                        self.set(b, d, a, s);
                    }
                }
            }
        }
        let mut found = Vec::new();
        for (a, row) in signs.iter().enumerate() {
            for (offset, &(positive, negative)) in row.iter().enumerate() {
                let b = a + 1 + offset;
                // s(a, b, d) = tau = -sigma.
                for (allowed, tau) in [(positive, 1i8), (negative, -1)] {
                    if !allowed {
                        continue;
                    }
                    let sigma = -tau;
                    let (ab, ad, bd) = (
                        self.sets(a, b, sigma),
                        self.sets(a, d, -sigma),
                        self.sets(b, d, sigma),
                    );
                    // Third positions c with b < c < d.
                    for w in (b + 1) / 64..d.div_ceil(64) {
                        let mut bits = word(ab, w) & word(ad, w) & word(bd, w);
                        while bits != 0 {
                            let c = w * 64 + bits.trailing_zeros() as usize;
                            bits &= bits - 1;
                            if c > b && c < d {
                                let mut q = [order[a], order[b], order[c], order[d]];
                                q.sort_unstable();
                                found.push(q);
                            }
                        }
                    }
                }
            }
        }
        if self.directions.possible {
            // A quadruple may pass with both signs.
            found.sort_unstable();
            found.dedup();
        }
        found
    }
}

/// Every quadruple of `directions`' faces that passes P3, in lexicographic order.
pub fn all_candidates(directions: &Directions) -> Vec<[usize; 4]> {
    let mut table = TripleTable::new(directions);
    let mut found = Vec::new();
    for face in 0..directions.faces() {
        found.extend(table.add(face));
    }
    found.sort_unstable();
    found
}

/// The number of quadruples that pass P3, counted a level at a time (memory of one level).
pub fn candidate_count(directions: &Directions) -> u128 {
    let mut table = TripleTable::new(directions);
    (0..directions.faces())
        .map(|face| table.add(face).len() as u128)
        .sum()
}

/// The candidates of `shard` with their indices, by increasing index, if there are at most
/// `limit`; otherwise `Err(k)`, `k > limit` the count when enumeration stopped (memory of one
/// level beyond the limit).
pub fn shard_candidates(
    directions: &Directions,
    shard: &crate::plan::quadruples::Shard,
    limit: u64,
) -> Result<Vec<(u64, [usize; 4])>, u64> {
    let n = directions.faces();
    let mut table = TripleTable::new(directions);
    let mut found = Vec::new();
    for face in 0..n {
        found.extend(
            table
                .add(face)
                .into_iter()
                .map(|q| (quadruple_index(&q, n).unwrap_or(0) as u64, q))
                .filter(|(i, _)| shard.contains(*i)),
        );
        if found.len() as u64 > limit {
            return Err(found.len() as u64);
        }
    }
    found.sort_unstable();
    Ok(found)
}

/// A deterministic sample of `count` quadruples (four distinct faces, sorted) of `faces`
/// faces (a fixed linear congruential generator), for estimates.
pub fn sample_quadruples(faces: usize, count: usize) -> Vec<[usize; 4]> {
    if faces < 4 {
        return Vec::new();
    }
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((state >> 33) % faces as u64) as usize
    };
    let mut out = Vec::with_capacity(count);
    while out.len() < count {
        let mut q = [next(), next(), next(), next()];
        q.sort_unstable();
        if q.windows(2).all(|w| w[0] < w[1]) {
            out.push(q);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::Q;

    fn v(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::from_ints(x, y, z)
    }

    /// The six axis directions and the four tetrahedron normals, as single directions.
    fn axes_and_tetrahedron() -> Vec<Vec<Vec3>> {
        vec![
            vec![v(1, 0, 0)],
            vec![v(-1, 0, 0)],
            vec![v(0, 1, 0)],
            vec![v(0, -1, 0)],
            vec![v(0, 0, 1)],
            vec![v(0, 0, -1)],
            vec![v(1, 1, 1)],
            vec![v(1, -1, -1)],
            vec![v(-1, 1, -1)],
            vec![v(-1, -1, 1)],
        ]
    }

    /// Four vectors positively span R^3 iff some positive combination is zero and they
    /// span: decided here by brute force over small positive integer multipliers (enough
    /// for these unit-ish vectors) and the rank, independently of cofactors.
    fn spans_by_brute_force(vectors: [&Vec3; 4]) -> bool {
        let rank_three = (0..4).any(|skip| {
            let rest: Vec<&Vec3> = (0..4).filter(|&i| i != skip).map(|i| vectors[i]).collect();
            !Vec3::triple(rest[0], rest[1], rest[2]).is_zero()
        });
        if !rank_three {
            return false;
        }
        for a in 1..=4 {
            for b in 1..=4 {
                for c in 1..=4 {
                    for d in 1..=4 {
                        let sum = vectors[0]
                            .scale(&Q::from_int(a))
                            .add(&vectors[1].scale(&Q::from_int(b)))
                            .add(&vectors[2].scale(&Q::from_int(c)))
                            .add(&vectors[3].scale(&Q::from_int(d)));
                        if sum.is_zero() {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    #[test]
    fn single_directions_match_brute_force_positive_spanning() {
        let vectors = axes_and_tetrahedron();
        let directions = Directions::from_vectors(&vectors);
        let expected: Vec<[usize; 4]> = crate::plan::quadruples(vectors.len())
            .filter(|q| spans_by_brute_force(q.map(|i| &vectors[i][0])))
            .collect();
        // +x, -x, +y... never span with only one of +-z; the tetrahedron's four do.
        assert!(expected.contains(&[6, 7, 8, 9]));
        assert!(!expected.contains(&[0, 1, 2, 3]));
        assert_eq!(all_candidates(&directions), expected);
        assert_eq!(all_candidates(&directions.clone().big_only()), expected);
        let wide = directions.computed_in(Arithmetic::Wide);
        assert_eq!(all_candidates(&wide), expected);
    }

    #[test]
    fn large_coordinates_take_wide_then_bigint_determinants_with_the_same_answer() {
        // The axes and tetrahedron directions scaled by 2^k and each moved by a different
        // small integer vector: at k = 60 every coordinate is past the i128 bound, at
        // k = 200 past Wide's. Which quadruples positively span is decided in Q by
        // `grasp::p3::positively_span`.
        for (k, arithmetic) in [(60, Arithmetic::Wide), (200, Arithmetic::BigInt)] {
            let scale = Q::from_bigint(BigInt::one() << k);
            let vectors: Vec<Vec<Vec3>> = axes_and_tetrahedron()
                .iter()
                .enumerate()
                .map(|(i, dirs)| {
                    let i = i as i64;
                    let wobble = v(i + 1, 2 * i - 3, 7 - i);
                    dirs.iter().map(|d| d.scale(&scale).add(&wobble)).collect()
                })
                .collect();
            let expected: Vec<[usize; 4]> = crate::plan::quadruples(vectors.len())
                .filter(|q| crate::grasp::p3::positively_span(q.map(|i| &vectors[i][0])).is_ok())
                .collect();
            assert!(
                expected.len() > 5 && expected.len() < 200,
                "{}",
                expected.len()
            );
            let directions = Directions::from_vectors(&vectors);
            assert_eq!(directions.arithmetic(), arithmetic, "2^{k}");
            assert_eq!(all_candidates(&directions), expected, "2^{k}");
            assert_eq!(all_candidates(&directions.big_only()), expected, "2^{k}");
        }
    }

    #[test]
    fn bitset_words_beyond_64_faces_are_searched() {
        // 70 faces: tetrahedron normals at positions 0, 65, 66, 69, filler directions
        // (all along +x, never spanning) elsewhere, so the only candidate needs words 0
        // and 1 of the bitsets.
        let mut vectors: Vec<Vec<Vec3>> = (0..70).map(|i| vec![v(1, i, 0)]).collect();
        vectors[0] = vec![v(1, 1, 1)];
        vectors[65] = vec![v(1, -1, -1)];
        vectors[66] = vec![v(-1, 1, -1)];
        vectors[69] = vec![v(-1, -1, 1)];
        let directions = Directions::from_vectors(&vectors);
        let found = all_candidates(&directions);
        let brute: Vec<[usize; 4]> = crate::plan::quadruples(70)
            .filter(|&q| directions.passes(q))
            .collect();
        assert!(found.contains(&[0, 65, 66, 69]), "{found:?}");
        assert_eq!(found, brute);
    }

    #[test]
    fn cones_pass_every_quadruple_some_choice_spans_and_enumerate_what_they_pass() {
        // Random cones given by 1 to 3 integer directions each, around random axes: the
        // filter must pass every quadruple for which one direction per cone positively
        // spans R^3 (the relaxation is necessary), and the bitset enumeration must return
        // exactly the quadruples `passes` accepts.
        let mut state = 7u64;
        let mut next = |range: i64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) as i64).rem_euclid(2 * range + 1) - range
        };
        let (mut spanning, mut rejected) = (0, 0);
        for trial in 0..6 {
            let faces = 9 + trial;
            let vectors: Vec<Vec<Vec3>> = (0..faces)
                .map(|_| {
                    let axis = v(next(5), next(5), next(5));
                    (0..1 + (next(1) + 1) as usize)
                        .map(|_| {
                            axis.scale(&Q::from_int(3))
                                .add(&v(next(2), next(2), next(2)))
                        })
                        .collect()
                })
                .collect();
            let directions = Directions::from_vectors(&vectors).possible_signs();
            let quadruples: Vec<[usize; 4]> = crate::plan::quadruples(faces).collect();
            for q in &quadruples {
                let some_choice = vectors[q[0]].iter().any(|a| {
                    vectors[q[1]].iter().any(|b| {
                        vectors[q[2]].iter().any(|c| {
                            vectors[q[3]]
                                .iter()
                                .any(|d| crate::grasp::p3::positively_span([a, b, c, d]).is_ok())
                        })
                    })
                });
                if some_choice {
                    spanning += 1;
                    assert!(directions.passes(*q), "trial {trial}: {q:?}");
                } else if !directions.passes(*q) {
                    rejected += 1;
                }
            }
            let expected: Vec<[usize; 4]> = quadruples
                .iter()
                .copied()
                .filter(|&q| directions.passes(q))
                .collect();
            assert_eq!(all_candidates(&directions), expected, "trial {trial}");
            assert_eq!(all_candidates(&directions.clone().big_only()), expected);
            let wide = directions.computed_in(Arithmetic::Wide);
            assert_eq!(all_candidates(&wide), expected);
        }
        assert!(
            spanning > 20 && rejected > 20,
            "{spanning} spanning, {rejected} rejected"
        );
    }

    #[test]
    fn samples_are_sorted_distinct_and_deterministic() {
        let a = sample_quadruples(9, 50);
        assert_eq!(a, sample_quadruples(9, 50));
        assert!(a
            .iter()
            .all(|q| q.windows(2).all(|w| w[0] < w[1]) && q[3] < 9));
        assert!(sample_quadruples(3, 5).is_empty());
    }
}
