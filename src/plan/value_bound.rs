//! An upper bound of a quadruple's region value `w_u u - w_v v` from its four faces alone,
//! for the best-first search (`best_first`).
//!
//! The claim. Let a region of faces `(f_1, .., f_4)` have shortest side `u` and centring
//! distance `v` (both as the planner reports them). Then for the grid step `h` below and the
//! `j` with `u` in `[j h, (j + 1) h]`,
//! `w_u u - w_v v <= w_u min((j + 1) h, U) - w_v V_j`, where `U = min_i umax(f_i)` and
//! `V_j` is the L-infinity distance of `4 c` (c the centre of mass) from the sum of the
//! boxes `B_i(j)` below, divided by 4 and by `sqrt(3)` (rounded: times 577/1000); so the
//! value is at most the largest of these over `j`.
//!
//! Proof. (1) Every side of the region's rectangle on face `f` is at least `u` in object
//! lengths: the planner's `u` is measured with axis lengths at or below the true ones. So the
//! rectangle contains the square of side `u` with the same centre `c_f`, whose sides are
//! along the face axes `u_f, v_f` (orthogonal). In face coordinates `(a, b)` that square is
//! `c_f + [-u / (2 |u_f|), u / (2 |u_f|)] x [-u / (2 |v_f|), ..]`, and it lies in the face
//! (the rectangle's corners satisfy the face's edge rows, as every point of Q_s does).
//! (2) So `c_f` lies in the eroded face `E_f(u) = {c : c + S(u) in f}`, which for an edge
//! row `ca a + cb b <= rhs` is `ca a + cb b <= rhs - u w` with
//! `w = |ca| / (2 |u_f|) + |cb| / (2 |v_f|)`. We use `L >= |u_f|` (`|u_f|^2 / sqrt_below`)
//! in place of `|u_f|`, which makes `w` smaller and the set larger, so still containing.
//! `E_f(u)` shrinks as `u` grows. (3) `umax(f)` is the optimum of the LP
//! `max s : ca a + cb b + s w <= rhs` (the largest `s` with `E_f(s)` non-empty, with the
//! enlarged sets), so `u <= umax(f)` for each face and `u <= U`; `B_f(j)` is the bounding
//! box, in object coordinates, of the vertices of `E_f(j h)`, which contains `E_f(u)` for
//! `u >= j h`. (4) The planner's `v` is `max_d |(x_c - c) . d|` over the centring directions
//! (`regions::box_lp::centring_directions`), which include one face's normal and axes:
//! three orthogonal vectors of length at least 1, so `v >= |x_c - c| / sqrt(3) >=
//! |x_c - c|_inf / sqrt(3)`, with `x_c` the mean of the four centres; each coordinate of
//! `sum c_f` lies in the sum of the boxes' ranges, so `4 v >= 4 V_j`. With `w_u, w_v >= 0`
//! the claim follows. Where `E_f(j h)` is empty no
//! region of the face has `u >= j h`, so the grid stops there.
//!
//! Arithmetic. The boxes, `c` and `U` are rounded outward to integers in units of `1 / D`
//! (`D` a power of two that puts the object's coordinates near `2^40`) and the weights to
//! `WU / W >= w_u`, `WV / W <= w_v`, so the bound is a multiple of `1 / (4 D W)` computed
//! in `i128` and never below the exact one (rounding only loosens it).

use crate::grasp::{Face, Object};
use crate::lp::{maximize_inequalities_from, LpOutcome};
use crate::num::{sqrt_below, Q};
use crate::polytope::Inequality;
use num_bigint::BigInt;
use num_traits::ToPrimitive;

/// A rational below `1 / sqrt(3)`, as numerator and denominator.
const SQRT3_INVERSE_BELOW: (i128, i128) = (577, 1000);

/// Grid points in `[0, max umax]`: a bound is at most `w_u max umax / GRID` above the value
/// the boxes allow.
const GRID: i128 = 64;

/// Faces with more edges than this get the face's own bounding box at every grid point (the
/// eroded polygon's vertices are found among all pairs of edge lines).
const MAX_EDGES: usize = 12;

/// Relative precision of the square roots of the axis lengths.
const ROOT_PRECISION: u64 = 1 << 30;

/// Object coordinates are scaled by `D = 2^k` to about this many bits.
const COORDINATE_BITS: i64 = 40;

/// The denominator of the rounded weights when they are not small integers' ratios.
const WEIGHT_SCALE: i64 = 1 << 20;

/// A closed integer interval `[lo, hi]` per object axis.
type IntBox = [(i128, i128); 3];

/// One face's part of the bound.
#[derive(Clone, Debug)]
struct FaceEnvelope {
    /// `umax` in units of `1 / D`, rounded up.
    umax: i128,
    /// `B_f(j)` for `j = 0, 1, ..` while `E_f(j h)` is non-empty.
    boxes: Vec<IntBox>,
}

/// The bounds of one object's quadruples under fixed weights.
#[derive(Clone, Debug)]
pub struct ValueBounds {
    faces: Vec<FaceEnvelope>,
    /// The grid step `h` in units of `1 / D`.
    step: i128,
    /// `4 c` in units, rounded down and up.
    centre4: IntBox,
    wu: i128,
    wv: i128,
    /// `4 D W`: a bound `b` in units is the value `b / scale`.
    scale: Q,
}

impl ValueBounds {
    /// The bounds of `object`'s quadruples for the weights `w_u, w_v >= 0`.
    pub fn new(object: &Object, wu: &Q, wv: &Q) -> ValueBounds {
        let unit = coordinate_unit(object);
        let umax: Vec<Option<Q>> = object.faces.iter().map(largest_square).collect();
        let top = umax.iter().flatten().max().cloned().unwrap_or_else(Q::zero);
        let step = ceil(&(&(&top * &unit) / &Q::from_int(GRID as i64))).max(1);
        let step_q = &Q::from_bigint(BigInt::from(step)) / &unit;
        let faces = object
            .faces
            .iter()
            .zip(&umax)
            .map(|(face, umax)| envelope(face, umax.as_ref(), &step_q, &unit))
            .collect();
        let centre4 = std::array::from_fn(|k| {
            let x = &(&object.centre_of_mass.0[k] * &Q::from_int(4)) * &unit;
            (floor(&x), ceil(&x))
        });
        let (wu_int, wv_int, w) = integer_weights(wu, wv);
        let scale = &(&Q::from_int(4) * &unit) * &w;
        ValueBounds {
            faces,
            step,
            centre4,
            wu: wu_int,
            wv: wv_int,
            scale,
        }
    }

    /// The bound of every quadruple containing `face` as its face of smallest `umax`:
    /// `w_u umax(face)`, in units.
    pub fn face_cap(&self, face: usize) -> i128 {
        4 * self.wu * self.faces[face].umax
    }

    /// An upper bound of the value of every region of `quadruple`, in units (module
    /// comment).
    pub fn quadruple_bound(&self, quadruple: &[usize; 4]) -> i128 {
        let envelopes = quadruple.map(|f| &self.faces[f]);
        let umax = envelopes.iter().map(|e| e.umax).min().unwrap_or(0);
        let last = envelopes
            .iter()
            .map(|e| e.boxes.len())
            .min()
            .unwrap_or(0)
            .min((umax / self.step + 1) as usize);
        let mut best = i128::MIN;
        for j in (0..last).rev() {
            let top = ((j as i128 + 1) * self.step).min(umax);
            let gain = 4 * self.wu * top;
            if gain <= best {
                break; // lower j gain less and lose at least 0
            }
            let mut distance = 0;
            for k in 0..3 {
                let (lo, hi) = envelopes.iter().fold((0, 0), |(lo, hi), e| {
                    (lo + e.boxes[j][k].0, hi + e.boxes[j][k].1)
                });
                let (c_lo, c_hi) = self.centre4[k];
                distance = distance.max(lo - c_hi).max(c_lo - hi);
            }
            // The planner's v is at least the Euclidean offset over sqrt(3), which is at
            // least the L-infinity one over sqrt(3) (step (4)); 577/1000 < 1/sqrt(3).
            let centring = distance * SQRT3_INVERSE_BELOW.0 / SQRT3_INVERSE_BELOW.1;
            best = best.max(gain - self.wv * centring);
        }
        best
    }

    /// A bound in units as a value.
    pub fn value(&self, units: i128) -> Q {
        &Q::from_bigint(BigInt::from(units)) / &self.scale
    }

    /// The smallest bound in units that is not below `value` (`b < threshold(x)` exactly
    /// when `b / scale < x`), saturated to the `i128` range.
    pub fn threshold(&self, value: &Q) -> i128 {
        let x = value * &self.scale;
        let c = -(-&x).floor();
        c.to_i128().unwrap_or(if x.is_negative() {
            i128::MIN
        } else {
            i128::MAX
        })
    }
}

/// `D = 2^k` with the largest object coordinate (and the centre of mass) near
/// `2^COORDINATE_BITS` after scaling.
fn coordinate_unit(object: &Object) -> Q {
    let mut bits: i64 = 0;
    let coordinates = object
        .faces
        .iter()
        .flat_map(|f| f.corners.iter())
        .chain(std::iter::once(&object.centre_of_mass))
        .flat_map(|p| p.0.iter());
    for x in coordinates {
        if !x.is_zero() {
            let b = x.numer().bits() as i64 - x.denom().bits() as i64 + 1;
            bits = bits.max(b);
        }
    }
    let k = COORDINATE_BITS - bits;
    let power = Q::from_bigint(BigInt::from(1) << k.unsigned_abs());
    if k >= 0 {
        power
    } else {
        Q::one() / power
    }
}

/// `(WU, WV, S)` with `WU / S >= w_u` and `WV / S <= w_v` (both as ratios of the bound's
/// unit, see `ValueBounds::scale`): exact small integers when the weights' numerators and
/// denominators are below 2^20; otherwise the weights divided by the larger one, rounded
/// to multiples of 2^-20 (up for `w_u`, down for `w_v`), and `S = 2^20 / max(w_u, w_v)`.
fn integer_weights(wu: &Q, wv: &Q) -> (i128, i128, Q) {
    let small = |q: &Q| q.numer().bits() <= 20 && q.denom().bits() <= 20;
    if small(wu) && small(wv) {
        let (nu, du) = (q_i128(wu.numer()), q_i128(wu.denom()));
        let (nv, dv) = (q_i128(wv.numer()), q_i128(wv.denom()));
        return (nu * dv, nv * du, Q::from_bigint(BigInt::from(du * dv)));
    }
    let largest = if wu > wv { wu.clone() } else { wv.clone() };
    let w = Q::from_int(WEIGHT_SCALE);
    let up = ceil(&(&(wu * &w) / &largest)).max(0);
    let down = floor(&(&(wv * &w) / &largest)).max(0);
    (up, down, &w / &largest)
}

fn q_i128(n: &BigInt) -> i128 {
    n.to_i128().unwrap_or(0)
}

fn floor(x: &Q) -> i128 {
    x.floor().to_i128().unwrap_or(if x.is_negative() {
        i128::MIN / 8
    } else {
        i128::MAX / 8
    })
}

fn ceil(x: &Q) -> i128 {
    -floor(&-x)
}

/// `w` of each edge row per unit of `s`: `|ca| / (2 L_u) + |cb| / (2 L_v)` with `L >= |axis|`.
fn erosion_rates(face: &Face) -> Vec<Q> {
    let above = |axis: &crate::linalg::Vec3| {
        let squared = axis.norm_squared();
        let below = sqrt_below(&squared, ROOT_PRECISION);
        &squared / &below
    };
    let (lu, lv) = (above(&face.u), above(&face.v));
    let two = Q::from_int(2);
    let (hu, hv) = (&two * &lu, &two * &lv);
    face.edges
        .iter()
        .map(|e| &(&e.ca.abs() / &hu) + &(&e.cb.abs() / &hv))
        .collect()
}

/// `umax(face)` (module comment, (3)); `None` when the LP has no optimum (a degenerate face).
fn largest_square(face: &Face) -> Option<Q> {
    let rates = erosion_rates(face);
    let mut rows: Vec<Inequality> = face
        .edges
        .iter()
        .zip(&rates)
        .map(|(e, w)| Inequality {
            coeffs: vec![e.ca.clone(), e.cb.clone(), w.clone()],
            rhs: e.rhs.clone(),
        })
        .collect();
    rows.push(Inequality {
        coeffs: vec![Q::zero(), Q::zero(), -Q::one()],
        rhs: Q::zero(),
    });
    let objective = vec![Q::zero(), Q::zero(), Q::one()];
    match maximize_inequalities_from(&objective, &rows, &[]) {
        LpOutcome::Optimal(solution) => Some(solution.value),
        _ => None,
    }
}

/// `umax` in units and the boxes `B_f(j)` of one face.
fn envelope(face: &Face, umax: Option<&Q>, step: &Q, unit: &Q) -> FaceEnvelope {
    let corners_box = world_box(&face.corners, unit);
    let Some(umax) = umax else {
        return FaceEnvelope {
            umax: 0,
            boxes: vec![corners_box],
        };
    };
    let rates = erosion_rates(face);
    let mut boxes = vec![corners_box];
    let mut u = step.clone();
    while &u <= umax {
        let b = if face.edges.len() > MAX_EDGES {
            corners_box
        } else {
            let vertices = eroded_vertices(face, &rates, &u);
            if vertices.is_empty() {
                break;
            }
            world_box(&vertices, unit)
        };
        boxes.push(b);
        u = &u + step;
    }
    FaceEnvelope {
        umax: ceil(&(umax * unit)),
        boxes,
    }
}

/// The vertices (object coordinates) of `E_f(u)`: the intersections of two edge lines that
/// satisfy every row; empty when `E_f(u)` is.
fn eroded_vertices(face: &Face, rates: &[Q], u: &Q) -> Vec<crate::linalg::Vec3> {
    let rhs: Vec<Q> = face
        .edges
        .iter()
        .zip(rates)
        .map(|(e, w)| &e.rhs - &(w * u))
        .collect();
    let edges = &face.edges;
    let mut out = Vec::new();
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            let det = &(&edges[i].ca * &edges[j].cb) - &(&edges[i].cb * &edges[j].ca);
            if det.is_zero() {
                continue;
            }
            let a = &(&(&rhs[i] * &edges[j].cb) - &(&edges[i].cb * &rhs[j])) / &det;
            let b = &(&(&edges[i].ca * &rhs[j]) - &(&rhs[i] * &edges[j].ca)) / &det;
            let inside = edges
                .iter()
                .zip(&rhs)
                .all(|(e, r)| &(&(&e.ca * &a) + &(&e.cb * &b)) <= r);
            if inside {
                out.push(face.point(&a, &b));
            }
        }
    }
    out
}

/// The bounding box of `points`, scaled by `unit` and rounded outward.
fn world_box(points: &[crate::linalg::Vec3], unit: &Q) -> IntBox {
    std::array::from_fn(|k| {
        let lo = points.iter().map(|p| &p.0[k]).min();
        let hi = points.iter().map(|p| &p.0[k]).max();
        match (lo, hi) {
            (Some(lo), Some(hi)) => (floor(&(lo * unit)), ceil(&(hi * unit))),
            _ => (0, 0),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Object {
        crate::grasp::faces::load_object(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/corpus/objects/cube.off"
        )))
        .unwrap()
    }

    /// The face of the unit cube whose inward normal is `normal`.
    fn face(cube: &Object, normal: [i64; 3]) -> usize {
        let n = crate::linalg::Vec3(normal.map(Q::from_int));
        cube.faces.iter().position(|f| f.normal == n).unwrap()
    }

    fn q(s: &str) -> Q {
        s.parse().unwrap()
    }

    #[test]
    fn a_unit_square_holds_a_unit_square() {
        let cube = cube();
        let bounds = ValueBounds::new(&cube, &q("1/2"), &q("1/2"));
        for f in 0..6 {
            let cap = bounds.value(bounds.face_cap(f));
            assert!(cap >= q("1/2"), "{cap}");
            assert!(cap <= q("1/2") * q("1000001/1000000"), "{cap}");
        }
    }

    #[test]
    fn opposite_pairs_of_faces_centre_exactly() {
        // Faces z = 0, z = 1, x = 0, x = 1: unit squares centred on the faces have the mean
        // (1/2, 1/2, 1/2), the centre of mass, so the bound is w_u * 1 (plus rounding).
        let cube = cube();
        let bounds = ValueBounds::new(&cube, &q("1/2"), &q("1/2"));
        let mut faces = [[0, 0, 1], [0, 0, -1], [1, 0, 0], [-1, 0, 0]].map(|n| face(&cube, n));
        faces.sort_unstable();
        let bound = bounds.value(bounds.quadruple_bound(&faces));
        assert!(
            bound >= q("1/2") && bound <= q("1/2") * q("1000001/1000000"),
            "{bound}"
        );
    }

    #[test]
    fn a_lopsided_quadruple_is_bounded_by_its_centring() {
        // Faces z = 0, y = 0, x = 0, z = 1 (inward normals +z, +y, +x, -z). A square of side
        // u on a face has its centre in [u/2, 1 - u/2] along the face's two axes, so the mean
        // x of the four centres is at most 3 (1 - u/2) / 4 (face x = 0 contributes 0), the
        // same for y, while z can be 1/2: the offset's largest coordinate is at least
        // max(0, 3u/8 - 1/4), and the bound takes v >= 577/1000 of it (step (4)). The value
        // u/2 - v/2 is then largest at u = 1: 1/2 - 577/16000 = 7423/16000. The grid adds at
        // most w_u / 64 = 1/128.
        let cube = cube();
        let bounds = ValueBounds::new(&cube, &q("1/2"), &q("1/2"));
        let mut faces = [[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, -1]].map(|n| face(&cube, n));
        faces.sort_unstable();
        let bound = bounds.value(bounds.quadruple_bound(&faces));
        assert!(bound >= q("7423/16000"), "{bound}");
        assert!(
            bound <= &q("7423/16000") + &q("1/128") + q("1/1000000"),
            "{bound}"
        );
        // With w_v = 4 the centring weighs more: u/2 - 4 (577/1000) max(0, 3u/8 - 1/4) is
        // largest at u = 2/3 (value 1/3), where the grid point 42/64 lies within 1/64 below.
        let heavy = ValueBounds::new(&cube, &q("1/2"), &q("4"));
        let bound = heavy.value(heavy.quadruple_bound(&faces));
        assert!(bound >= q("1/3"), "{bound}");
        assert!(bound <= &q("1/3") + &q("1/128") + q("1/1000000"), "{bound}");
    }

    #[test]
    fn thresholds_and_values_agree() {
        let cube = cube();
        let bounds = ValueBounds::new(&cube, &q("1/3"), &q("2/7"));
        for x in ["7/16", "-3/5", "0", "123456789/1000"] {
            let x = q(x);
            let t = bounds.threshold(&x);
            // t is the least unit count whose value is not below x.
            assert!(bounds.value(t) >= x);
            assert!(bounds.value(t - 1) < x);
        }
    }

    #[test]
    fn large_weights_are_rounded_the_safe_way() {
        // Weights too large for exact small integers: the bound may only grow.
        let cube = cube();
        let faces = {
            let mut f = [[0, 0, 1], [0, 1, 0], [1, 0, 0], [0, 0, -1]].map(|n| face(&cube, n));
            f.sort_unstable();
            f
        };
        let big = q("1000000000000000000000000000");
        let scaled = ValueBounds::new(&cube, &(&big / &q("2")), &(&big / &q("2")));
        let s = scaled.value(scaled.quadruple_bound(&faces));
        // The lopsided quadruple above: the largest value is 7423/16000 times the scale.
        assert!(s <= &(&q("7423/16000") + &q("1/100")) * &big, "{s}");
        assert!(s >= &q("7423/16000") * &big, "{s}");
    }
}
