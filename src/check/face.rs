//! Item 1 for one face: the claimed face is the union of the listed mesh polygons, or a
//! convex piece of that union (a non-convex planar face is split into convex pieces), a
//! convex polygon with the claimed corners, with an inward normal and a valid
//! parametrisation.

use super::failure::{ensure, Failure, Item};
use super::mesh::{self, Mesh};
use super::vector::{self as vec, V};
use crate::num::Q;
use crate::proof::types::FaceRecord;
use std::collections::BTreeSet;

/// A face whose record the checker has verified.
pub struct Face {
    pub corners: Vec<V>,
    pub normal: V,
    pub origin: V,
    pub u: V,
    pub v: V,
    /// Whether the face is the whole union of its source polygons (not a convex piece of a
    /// larger, non-convex planar region).
    pub whole: bool,
}

impl Face {
    /// The point `origin + a u + b v`.
    pub fn point(&self, a: &Q, b: &Q) -> V {
        vec::add(
            &self.origin,
            &vec::add(&vec::scale(&self.u, a), &vec::scale(&self.v, b)),
        )
    }

    /// Whether `x` (a point of the face's plane) lies in the closed face, in `O(log n)`
    /// turns for the verified (strictly convex, counter-clockwise) corners c_0..c_(n-1).
    /// From c_0 the rays to c_1, ..., c_(n-1) turn one way through less than a half-turn,
    /// and the closed face is the union of the fan triangles (c_0, c_k, c_(k+1)). If `x` is
    /// in the closed wedge between the rays to c_1 and c_(n-1), "x on the inner side of or
    /// on the ray to c_k" holds for k = 1 up to some K and fails after it (x = c_0 is on
    /// every ray: K = n - 2); inside that wedge's slice between c_K and c_(K+1) the face is
    /// the triangle (c_0, c_K, c_(K+1)), so `x` is in the face iff it is on the inner side of
    /// (or on) the edge c_K c_(K+1).
    pub fn contains(&self, x: &V) -> bool {
        self.locate(x, false)
    }

    /// Whether `x` (a point of the face's plane) lies in the open face (strictly on the
    /// inner side of every edge), by the same fan search as [`Face::contains`]: in the open
    /// wedge at c_0, with K the largest index whose ray c_0 c_K has `x` on its inner side
    /// or on it, `x` is strictly inside iff it is strictly on the inner side of edge
    /// c_K c_(K+1) (on the diagonal c_0 c_K, the points strictly before c_K are interior).
    pub fn contains_strictly(&self, x: &V) -> bool {
        self.locate(x, true)
    }

    fn locate(&self, x: &V, strict: bool) -> bool {
        let (c, n) = (&self.corners, self.corners.len());
        let side = |p: &V, q: &V| turn(p, q, x, &self.normal);
        if n < 3 {
            // Not a verified face (those have at least three corners): every edge.
            return (0..n).all(|k| {
                let t = side(&c[k], &c[(k + 1) % n]);
                t < 0 || (!strict && t == 0)
            });
        }
        let inner = |p: &V, q: &V| {
            let t = side(p, q);
            t < 0 || (!strict && t == 0)
        };
        // In the wedge: on the inner side of edge c_0 c_1 and of edge c_(n-1) c_0.
        if !inner(&c[0], &c[1]) || !inner(&c[n - 1], &c[0]) {
            return false;
        }
        // The largest K in [1, n - 2] with x on the inner side of (or on) the ray c_0 c_K.
        let (mut lo, mut hi) = (1, n - 2);
        while lo < hi {
            let mid = lo + (hi - lo).div_ceil(2);
            if side(&c[0], &c[mid]) <= 0 {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        inner(&c[lo], &c[lo + 1])
    }

    /// [`Face::contains`] by every edge, the definition (for the tests).
    #[cfg(test)]
    pub fn contains_by_every_edge(&self, x: &V) -> bool {
        let n = self.corners.len();
        (0..n).all(|k| {
            turn(
                &self.corners[k],
                &self.corners[(k + 1) % n],
                x,
                &self.normal,
            ) <= 0
        })
    }

    /// The sign of the height of `x` above the face's plane, towards the inside.
    pub fn height(&self, x: &V) -> Q {
        vec::dot(&vec::sub(x, &self.origin), &self.normal)
    }
}

/// The sign of `((q - p) x (x - p)) . n` as -1, 0 or 1: negative when `x` is to the
/// inner side of the edge p->q of a face wound counter-clockwise from outside.
fn turn(p: &V, q: &V, x: &V, n: &V) -> i32 {
    vec::dot(&vec::cross(&vec::sub(q, p), &vec::sub(x, p)), n)
        .sign()
        .as_i32()
}

/// Verifies a face record against the mesh; `sigma` is the mesh's orientation sign.
pub fn check(record: &FaceRecord, mesh: &Mesh, sigma: &Q) -> Result<Face, Failure> {
    let item = Item::Face {
        index: record.index,
    };
    let mut face = Face {
        corners: record.corners.iter().map(vec::of).collect(),
        normal: vec::of(&record.normal),
        origin: vec::of(&record.origin),
        u: vec::of(&record.u),
        v: vec::of(&record.v),
        whole: false,
    };
    check_corners(&face, &item)?;
    check_parametrisation(&face, &item)?;
    face.whole = check_sources(record, &face, mesh, sigma, &item)?;
    Ok(face)
}

/// At least three coplanar corners forming a strictly convex polygon, counter-clockwise
/// seen from outside (against the inward normal). Linear in the corners: every corner turns
/// strictly left, and the edge directions go round exactly once. An edge direction is
/// "upper" when it lies in the half-turn from edge 0's direction (included) to its opposite
/// (excluded), counter-clockwise seen from outside; each turn is less than a half-turn, so
/// the directions pass edge 0's direction once per revolution, at a corner where a lower
/// direction is followed by an upper one.
fn check_corners(face: &Face, item: &Item) -> Result<(), Failure> {
    let c = &face.corners;
    let n = c.len();
    ensure(n >= 3, item, || format!("{n} corners, need at least 3"))?;
    ensure(!vec::is_zero(&face.normal), item, || {
        "normal is the zero vector".into()
    })?;
    for (k, corner) in c.iter().enumerate() {
        ensure(
            vec::dot(&vec::sub(corner, &c[0]), &face.normal).is_zero(),
            item,
            || format!("corner {k} is off the face's plane"),
        )?;
    }
    let not_convex = |k: usize| {
        move || {
            format!(
                "corners are not strictly convex and counter-clockwise from outside (corner {k})"
            )
        }
    };
    for k in 0..n {
        let turn = turn(&c[k], &c[(k + 1) % n], &c[(k + 2) % n], &face.normal);
        ensure(turn < 0, item, not_convex((k + 1) % n))?;
    }
    let edge = |k: usize| vec::sub(&c[(k + 1) % n], &c[k]);
    let first = edge(0);
    let upper = |e: &V| {
        // Seen from outside: against the inward normal.
        let side = -vec::dot(&vec::cross(&first, e), &face.normal);
        side.is_positive() || (side.is_zero() && vec::dot(&first, e).is_positive())
    };
    let revolutions = (0..n)
        .filter(|&k| !upper(&edge(k)) && upper(&edge((k + 1) % n)))
        .count();
    ensure(revolutions == 1, item, || {
        format!("corners are not strictly convex: they go round {revolutions} times")
    })
}

/// The origin lies in the plane; u and v lie in it and are independent.
fn check_parametrisation(face: &Face, item: &Item) -> Result<(), Failure> {
    let n = &face.normal;
    ensure(!vec::is_zero(&face.u), item, || {
        "u is the zero vector".into()
    })?;
    ensure(!vec::is_zero(&face.v), item, || {
        "v is the zero vector".into()
    })?;
    ensure(face.height(&face.corners[0]).is_zero(), item, || {
        "origin is off the face's plane".into()
    })?;
    ensure(vec::dot(&face.u, n).is_zero(), item, || {
        "u is not in the face's plane".into()
    })?;
    ensure(vec::dot(&face.v, n).is_zero(), item, || {
        "v is not in the face's plane".into()
    })?;
    ensure(!vec::is_zero(&vec::cross(&face.u, &face.v)), item, || {
        "u and v are dependent".into()
    })
}

/// The listed polygons are mesh polygons in the face's plane, wound like it (so the normal
/// is inward), and the corners are vertices of them; then either they lie inside the corner
/// polygon with total area equal to its own, so their union is the face (`Ok(true)`), or
/// the face is a convex piece of their union (`Ok(false)`, see [`is_piece_of_union`]).
fn check_sources(
    record: &FaceRecord,
    face: &Face,
    mesh: &Mesh,
    sigma: &Q,
    item: &Item,
) -> Result<bool, Failure> {
    let mut sorted = record.source_polygons.clone();
    sorted.sort_unstable();
    sorted.dedup();
    ensure(
        !sorted.is_empty() && sorted.len() == record.source_polygons.len(),
        item,
        || "source polygons are empty or repeated".into(),
    )?;
    let mut area = Q::zero();
    let mut inside = true;
    for &p in &sorted {
        ensure(p < mesh.polygons.len(), item, || {
            format!(
                "source polygon {p} does not exist (the mesh has {})",
                mesh.polygons.len()
            )
        })?;
        let inward = vec::scale(&mesh.area_vector(p), &-sigma);
        ensure(
            vec::is_zero(&vec::cross(&inward, &face.normal))
                && vec::dot(&inward, &face.normal).is_positive(),
            item,
            || {
                format!(
                    "source polygon {p}'s inward normal is not a positive multiple of the normal"
                )
            },
        )?;
        for x in mesh.corners(p) {
            ensure(face.height(x).is_zero(), item, || {
                format!("source polygon {p} is not in the face's plane")
            })?;
            inside &= face.contains(x);
        }
        area += vec::dot(&inward, &face.normal);
    }
    // Every corner is a vertex of a source polygon: one ordered set of their vertices.
    let vertices: BTreeSet<&V> = sorted
        .iter()
        .flat_map(|&p| mesh.polygons[p].iter().map(|&i| &mesh.vertices[i]))
        .collect();
    for (k, corner) in face.corners.iter().enumerate() {
        ensure(vertices.contains(corner), item, || {
            format!("corner {k} is not a vertex of a source polygon")
        })?;
    }
    let corners: Vec<&V> = face.corners.iter().collect();
    let hull = -vec::dot(&mesh::area_vector(&corners), &face.normal);
    if inside {
        ensure(area == hull, item, || {
            "the source polygons' area differs from the corners' polygon's".into()
        })?;
        return Ok(true);
    }
    let polygons: Vec<Vec<&V>> = sorted.iter().map(|&p| mesh.corners(p)).collect();
    ensure(is_piece_of_union(face, &polygons), item, || {
        "a source polygon has a vertex outside the corners' polygon, and the face is not a \
         convex piece of the source polygons' union (an edge of the union crosses it, or it \
         lies outside)"
            .into()
    })?;
    Ok(false)
}

/// Whether the convex face lies inside the union U of `polygons` (coplanar, wound like the
/// face, interior-disjoint, as the mesh's are). The edges of U's boundary are among the
/// polygon edges not shared, reversed, by another listed polygon. If none of them meets the
/// open face, the open face (connected) lies wholly inside U or wholly outside; its
/// centroid decides which. So the face is inside U iff no boundary edge meets its interior
/// and its centroid lies in one of the (closed) polygons. A partly shared edge counts as
/// boundary: that can only refuse a true piece, never accept a false one.
pub fn is_piece_of_union(face: &Face, polygons: &[Vec<&V>]) -> bool {
    let mut edges: BTreeSet<(&V, &V)> = BTreeSet::new();
    for polygon in polygons {
        let n = polygon.len();
        for k in 0..n {
            edges.insert((polygon[k], polygon[(k + 1) % n]));
        }
    }
    let chains = Chains::new(face);
    let boundary = edges.iter().filter(|(p, q)| !edges.contains(&(*q, *p)));
    for (p, q) in boundary {
        if chains.segment_meets_open_face(p, q) {
            return false;
        }
    }
    let n = Q::from_int(face.corners.len() as i64);
    let sum = face
        .corners
        .iter()
        .fold(vec::zero(), |acc, c| vec::add(&acc, c));
    let centroid = vec::scale(&sum, &(Q::one() / n));
    polygons
        .iter()
        .any(|polygon| in_closed_polygon(&centroid, polygon, &face.normal))
}

/// A verified face prepared for segment tests in `O(log n)`: its edge vectors
/// e_k = c_(k+1) - c_k turn one way through exactly one revolution (strict convexity), so
/// their angles from e_0 increase with k and each lies within less than a half-turn of the
/// next.
struct Chains<'a> {
    face: &'a Face,
    edges: Vec<V>,
}

impl<'a> Chains<'a> {
    fn new(face: &'a Face) -> Chains<'a> {
        let (c, n) = (&face.corners, face.corners.len());
        let edges = (0..n).map(|k| vec::sub(&c[(k + 1) % n], &c[k])).collect();
        Chains { face, edges }
    }

    /// `(a x b) . (-normal)`: positive when b is counter-clockwise from a (seen from
    /// outside, the corners' sense), zero when parallel.
    fn ccw(&self, a: &V, b: &V) -> Q {
        -vec::dot(&vec::cross(a, b), &self.face.normal)
    }

    /// Whether the angle of `v` from e_0 lies in [0, pi) (the "upper" half of
    /// `check_corners`).
    fn upper(&self, v: &V) -> bool {
        let first = &self.edges[0];
        let side = self.ccw(first, v);
        side.is_positive() || (side.is_zero() && vec::dot(first, v).is_positive())
    }

    /// Whether the angle of `a` from e_0, in [0, 2 pi), is below that of `b` (non-zero).
    fn angle_less(&self, a: &V, b: &V) -> bool {
        match (self.upper(a), self.upper(b)) {
            (true, false) => true,
            (false, true) => false,
            // In one half-turn the angles differ by less than pi.
            _ => self.ccw(a, b).is_positive(),
        }
    }

    /// The first edge index k (0..n, wrapping n to 0) whose angle is at least that of `d`.
    fn first_edge_from(&self, d: &V) -> usize {
        let (mut lo, mut hi) = (0, self.edges.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            if self.angle_less(&self.edges[mid], d) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        lo % self.edges.len()
    }

    /// Whether the closed segment `[p, q]` of the face's plane meets the open face, in
    /// `O(log n)`. With d = q - p and h(x) = turn(p, q, x) (affine; zero on the line pq),
    /// h changes by (d x e_k) . normal along edge k, whose sign is that of the sine of the
    /// angle from d to e_k: h is largest at the corner where the edge angles pass the
    /// angle of d, smallest where they pass that of -d ([`Chains::first_edge_from`]), and
    /// monotone on the two chains between. The line meets the open face iff h takes both
    /// signs at corners; then it crosses the boundary once on each chain (found by
    /// bisection), at parameters t_a < t_b along p + t d, and the open face meets the line
    /// in the open chord (t_a, t_b), which meets [0, 1] iff t_a < 1 and t_b > 0. A point
    /// segment (p = q) is a point test.
    fn segment_meets_open_face(&self, p: &V, q: &V) -> bool {
        let d = vec::sub(q, p);
        if vec::is_zero(&d) {
            return self.face.contains_strictly(p);
        }
        let (c, n) = (&self.face.corners, self.face.corners.len());
        let h = |k: usize| turn_value(p, q, &c[k % n], &self.face.normal);
        let top = self.first_edge_from(&d);
        let bottom = self.first_edge_from(&vec::scale(&d, &-Q::one()));
        let (h_top, h_bottom) = (h(top), h(bottom));
        if !(h_top.is_positive() && h_bottom.is_negative()) {
            return false;
        }
        // Rising chain bottom -> top and falling chain top -> bottom (indices mod n).
        let t_rise = self.crossing(p, &d, bottom, (top + n - bottom) % n, true);
        let t_fall = self.crossing(p, &d, top, (bottom + n - top) % n, false);
        let (t_a, t_b) = if t_rise <= t_fall {
            (t_rise, t_fall)
        } else {
            (t_fall, t_rise)
        };
        t_a < Q::one() && t_b.is_positive()
    }

    /// The parameter t of the point p + t d where the line crosses the chain of `len` edges
    /// from corner `start` (h below 0 at its start and above at its end when `rising`, the
    /// reverse otherwise; monotone in between).
    fn crossing(&self, p: &V, d: &V, start: usize, len: usize, rising: bool) -> Q {
        let (c, n) = (&self.face.corners, self.face.corners.len());
        let q = vec::add(p, d);
        let h = |pos: usize| turn_value(p, &q, &c[(start + pos) % n], &self.face.normal);
        // Still on the starting side of the line (h <= 0 rising, h >= 0 falling).
        let before = |value: &Q| {
            if rising {
                !value.is_positive()
            } else {
                !value.is_negative()
            }
        };
        // The last position in [0, len - 1] still before the line (position 0 is).
        let (mut lo, mut hi) = (0, len.saturating_sub(1));
        while lo < hi {
            let mid = lo + (hi - lo).div_ceil(2);
            if before(&h(mid)) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        let (a, b) = (&c[(start + lo) % n], &c[(start + lo + 1) % n]);
        let (ha, hb) = (h(lo), h(lo + 1));
        // y = a + s (b - a) with h(y) = 0: s = ha / (ha - hb), ha and hb of opposite
        // signs or ha zero, so the denominator is non-zero.
        let s = (&ha - &hb).recip().map_or_else(Q::zero, |r| &ha * &r);
        let y = vec::add(a, &vec::scale(&vec::sub(b, a), &s));
        let dd = vec::dot(d, d).recip().unwrap_or_default();
        vec::dot(&vec::sub(&y, p), d) * dd
    }
}

/// `((q - p) x (x - p)) . n`: negative when `x` is to the inner side of the edge p->q of a
/// face wound counter-clockwise from outside; affine in `x`.
fn turn_value(p: &V, q: &V, x: &V, n: &V) -> Q {
    vec::dot(&vec::cross(&vec::sub(q, p), &vec::sub(x, p)), n)
}

/// Whether the segment `[p, q]` (in the face's plane) meets the open face: some `t` in
/// `[0, 1]` with `p + t (q - p)` strictly inside every edge. Each edge's value is affine in
/// `t`, `A + t B < 0`; the feasible `t` form an interval whose ends are kept with their
/// openness. `O(n)`: the definition [`Chains::segment_meets_open_face`] is tested against.
#[cfg(test)]
fn segment_meets_open_face_by_every_edge(face: &Face, p: &V, q: &V) -> bool {
    let c = &face.corners;
    let m = c.len();
    let (mut lo, mut lo_open) = (Q::zero(), false);
    let (mut hi, mut hi_open) = (Q::one(), false);
    for k in 0..m {
        let (e0, e1) = (&c[k], &c[(k + 1) % m]);
        let a = turn_value(e0, e1, p, &face.normal);
        let b = &turn_value(e0, e1, q, &face.normal) - &a;
        if b.is_zero() {
            if !a.is_negative() {
                return false;
            }
            continue;
        }
        // A + t B < 0  <=>  t < -A/B (B > 0)  or  t > -A/B (B < 0).
        let bound = -(&a / &b);
        if b.is_positive() {
            if bound < hi || (bound == hi && !hi_open) {
                hi = bound;
                hi_open = true;
            }
        } else if bound > lo || (bound == lo && !lo_open) {
            lo = bound;
            lo_open = true;
        }
    }
    lo < hi || (lo == hi && !lo_open && !hi_open)
}

/// Whether `x` (in the plane of `polygon`, with normal `n`) lies in the closed simple
/// polygon: on an edge, or inside by the crossing number of a ray in the plane.
fn in_closed_polygon(x: &V, polygon: &[&V], n: &V) -> bool {
    // Coordinates in the plane: drop the coordinate of the normal's largest component.
    let drop = (0..3).max_by_key(|&k| n[k].abs()).unwrap_or(2);
    let keep: Vec<usize> = (0..3).filter(|&k| k != drop).collect();
    let at = |p: &V| (p[keep[0]].clone(), p[keep[1]].clone());
    let (x0, y0) = at(x);
    let m = polygon.len();
    let mut inside = false;
    for k in 0..m {
        let (ax, ay) = at(polygon[k]);
        let (bx, by) = at(polygon[(k + 1) % m]);
        let cross = &(&(&bx - &ax) * &(&y0 - &ay)) - &(&(&by - &ay) * &(&x0 - &ax));
        let within = |lo: &Q, v: &Q, hi: &Q| (lo <= v && v <= hi) || (hi <= v && v <= lo);
        if cross.is_zero() && within(&ax, &x0, &bx) && within(&ay, &y0, &by) {
            return true;
        }
        // Half-open rule: the edge counts when it straddles the line y = y0 from below.
        if (ay > y0) != (by > y0) {
            let t = &(&y0 - &ay) / &(&by - &ay);
            let cx = &ax + &(&t * &(&bx - &ax));
            if cx > x0 {
                inside = !inside;
            }
        }
    }
    inside
}

/// For force closure: the face is maximal, i.e. the whole union of its source polygons and
/// every mesh polygon in its plane is listed.
pub fn check_maximal(record: &FaceRecord, face: &Face, mesh: &Mesh) -> Result<(), Failure> {
    let item = Item::Face {
        index: record.index,
    };
    ensure(face.whole, &item, || {
        "the face is a convex piece of a non-convex planar region: it is not maximal".into()
    })?;
    let mut listed = record.source_polygons.clone();
    listed.sort_unstable();
    for p in 0..mesh.polygons.len() {
        let coplanar = mesh.polygons[p]
            .iter()
            .all(|&i| face.height(&mesh.vertices[i]).is_zero());
        ensure(!coplanar || listed.binary_search(&p).is_ok(), &item, || {
            format!("mesh polygon {p} lies in the face's plane but is not listed: the face is not maximal")
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn face(points: &[[i64; 2]]) -> Face {
        let v = |x: i64, y: i64| [Q::from_int(x), Q::from_int(y), Q::zero()];
        Face {
            corners: points.iter().map(|p| v(p[0], p[1])).collect(),
            // Counter-clockwise about +z seen from outside: the inward normal is -z.
            normal: [Q::zero(), Q::zero(), Q::from_int(-1)],
            origin: v(0, 0),
            u: v(1, 0),
            v: v(0, 1),
            whole: true,
        }
    }

    #[test]
    fn convex_pieces_of_an_l_shaped_region_are_recognised() {
        // The L = [0,2]x[0,1] u [0,1]x[0,2] as one polygon, counter-clockwise about +z.
        let point = |x: i64, y: i64| [Q::from_int(x), Q::from_int(y), Q::zero()];
        let l: Vec<V> = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
            .iter()
            .map(|p| point(p[0], p[1]))
            .collect();
        let polygon: Vec<&V> = l.iter().collect();
        let union = std::slice::from_ref(&polygon);
        // A piece: the rectangle [0,2]x[0,1], and the square [0,1]x[0,2].
        assert!(is_piece_of_union(
            &face(&[[0, 0], [2, 0], [2, 1], [0, 1]]),
            union
        ));
        assert!(is_piece_of_union(
            &face(&[[0, 0], [1, 0], [1, 2], [0, 2]]),
            union
        ));
        // Not pieces: the convex hull of the L (the notch edges cross it), the triangle in
        // the notch (corners on the L, interior outside: its centroid decides), a rectangle
        // reaching into the notch.
        assert!(!is_piece_of_union(
            &face(&[[0, 0], [2, 0], [2, 1], [1, 2], [0, 2]]),
            union
        ));
        assert!(!is_piece_of_union(&face(&[[1, 1], [2, 1], [1, 2]]), union));
        assert!(!is_piece_of_union(
            &face(&[[0, 0], [2, 0], [2, 2], [0, 2]]),
            union
        ));
        // The same L as two interior-disjoint polygons sharing the edge (1,0)-(1,1): the
        // shared edge is no boundary, so the rectangle across it is a piece.
        let a: Vec<V> = [[0, 0], [1, 0], [1, 1], [1, 2], [0, 2]]
            .iter()
            .map(|p| point(p[0], p[1]))
            .collect();
        let b: Vec<V> = [[1, 0], [2, 0], [2, 1], [1, 1]]
            .iter()
            .map(|p| point(p[0], p[1]))
            .collect();
        let two = [a.iter().collect::<Vec<&V>>(), b.iter().collect::<Vec<&V>>()];
        assert!(is_piece_of_union(
            &face(&[[0, 0], [2, 0], [2, 1], [0, 1]]),
            &two
        ));
        assert!(!is_piece_of_union(&face(&[[1, 1], [2, 1], [1, 2]]), &two));
    }

    /// The quadratic test `check_corners` had: every corner other than an edge's ends
    /// strictly on the inner side of the edge.
    fn strictly_convex_by_all_pairs(f: &Face) -> bool {
        let (c, n) = (&f.corners, f.corners.len());
        (0..n).all(|k| {
            c.iter().enumerate().all(|(l, x)| {
                l == k || l == (k + 1) % n || turn(&c[k], &c[(k + 1) % n], x, &f.normal) < 0
            })
        })
    }

    #[test]
    fn corners_are_checked_in_linear_time_as_by_all_pairs() {
        let item = Item::Face { index: 0 };
        assert!(check_corners(&face(&[[0, 0], [2, 0], [2, 2], [0, 2]]), &item).is_ok());
        assert!(check_corners(&face(&[[0, 0], [0, 2], [2, 2], [2, 0]]), &item).is_err());
        assert!(check_corners(&face(&[[0, 0], [1, 0], [2, 0], [2, 2]]), &item).is_err());
        let star = face(&[[0, 10], [-6, -8], [10, 3], [-10, 3], [6, -8]]);
        let e = check_corners(&star, &item).unwrap_err().to_string();
        assert!(e.contains("go round 2 times"), "{e}");
        // Every order of five of these points (all 4-, 5-cycles): the tests agree.
        let pool = [[0, 0], [3, 0], [4, 2], [2, 4], [0, 3], [2, 1]];
        let mut checked = 0;
        for a in 0..6 {
            for b in 0..6 {
                for c in 0..6 {
                    for d in 0..6 {
                        for e in 0..7 {
                            let mut idx = vec![a, b, c, d];
                            if e < 6 {
                                idx.push(e);
                            }
                            let mut sorted = idx.clone();
                            sorted.sort_unstable();
                            sorted.dedup();
                            if sorted.len() != idx.len() {
                                continue;
                            }
                            let f = face(&idx.iter().map(|&i| pool[i]).collect::<Vec<_>>());
                            let linear = check_corners(&f, &item).is_ok();
                            assert_eq!(linear, strictly_convex_by_all_pairs(&f), "{idx:?}");
                            checked += usize::from(linear);
                        }
                    }
                }
            }
        }
        assert!(checked > 20, "{checked}");
    }

    /// A strictly convex polygon of `n` corners in the plane z = 0 (counter-clockwise about
    /// +z, the inward normal -z): points of the parabola y = x^2 at increasing x, closed by
    /// the chord, moved by `shift`.
    fn parabola(n: i64, shift: i64) -> Face {
        let pts: Vec<[i64; 2]> = (0..n).map(|k| [k + shift, k * k - 3 * shift]).collect();
        face(&pts)
    }

    /// A linear congruential sequence of rationals with denominators 1 to 4.
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self, lo: i64, hi: i64) -> Q {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let d = ((self.0 >> 20) % 4) as i64 + 1;
            let span = ((hi - lo) * d) as u64 + 1;
            Q::new(lo * d + ((self.0 >> 33) % span) as i64, d).unwrap_or_default()
        }

        /// A point of the box around the parabola polygon of `n` corners.
        fn point(&mut self, n: i64) -> V {
            [self.next(-2, n + 2), self.next(-5, n * n), Q::zero()]
        }
    }

    #[test]
    fn point_location_by_bisection_is_point_location_by_every_edge() {
        let item = Item::Face { index: 0 };
        let mut g = Lcg(3);
        for n in [3, 4, 5, 8, 13] {
            for shift in [0, 2] {
                let f = parabola(n, shift);
                assert!(check_corners(&f, &item).is_ok());
                let mut probes: Vec<V> = (0..300).map(|_| g.point(n)).collect();
                // Corners, edge midpoints and points just off them.
                for k in 0..n as usize {
                    let (c, d) = (&f.corners[k], &f.corners[(k + 1) % n as usize]);
                    let mid = vec::scale(&vec::add(c, d), &Q::new(1, 2).unwrap());
                    probes.push(c.clone());
                    probes.push(mid.clone());
                    probes.push(vec::add(
                        &mid,
                        &[Q::new(1, 1000).unwrap(), Q::zero(), Q::zero()],
                    ));
                    probes.push(vec::sub(
                        &mid,
                        &[Q::zero(), Q::new(1, 1000).unwrap(), Q::zero()],
                    ));
                }
                let (mut inside, mut strictly) = (0, 0);
                for x in &probes {
                    let closed = f.contains_by_every_edge(x);
                    assert_eq!(f.contains(x), closed, "n {n}, {x:?}");
                    let open = (0..n as usize).all(|k| {
                        turn(
                            &f.corners[k],
                            &f.corners[(k + 1) % n as usize],
                            x,
                            &f.normal,
                        ) < 0
                    });
                    assert_eq!(f.contains_strictly(x), open, "n {n}, {x:?}");
                    inside += usize::from(closed);
                    strictly += usize::from(open);
                }
                assert!(
                    inside > strictly && strictly > 0,
                    "n {n}: {inside} {strictly}"
                );
            }
        }
    }

    #[test]
    fn segments_meet_the_open_face_by_bisection_as_by_every_edge() {
        let mut g = Lcg(11);
        let mut met = 0;
        let mut total = 0;
        for n in [3, 4, 6, 9, 16] {
            let f = parabola(n, 1);
            let chains = Chains::new(&f);
            let corners = f.corners.clone();
            let mut segments: Vec<(V, V)> = (0..400).map(|_| (g.point(n), g.point(n))).collect();
            // Through corners, along edges, along diagonals, from a corner outward, points.
            for (k, c) in corners.iter().enumerate() {
                let d = &corners[(k + 1) % corners.len()];
                let e = &corners[(k + 2) % corners.len()];
                segments.push((c.clone(), d.clone()));
                segments.push((d.clone(), c.clone()));
                segments.push((c.clone(), e.clone()));
                let out = vec::sub(&vec::scale(c, &Q::from_int(2)), d);
                segments.push((c.clone(), out.clone()));
                segments.push((out, vec::sub(&vec::scale(d, &Q::from_int(2)), c)));
                segments.push((c.clone(), c.clone()));
                let mid = vec::scale(&vec::add(c, e), &Q::new(1, 2).unwrap());
                segments.push((mid.clone(), mid));
            }
            for (p, q) in &segments {
                let expected = segment_meets_open_face_by_every_edge(&f, p, q);
                assert_eq!(
                    chains.segment_meets_open_face(p, q),
                    expected,
                    "n {n}: {p:?} {q:?}"
                );
                met += usize::from(expected);
                total += 1;
            }
        }
        assert!(met > total / 10 && met < total * 9 / 10, "{met} of {total}");
    }
}
