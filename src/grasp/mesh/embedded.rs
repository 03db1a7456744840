//! Embeddedness, decided exactly: no two polygons of a mesh meet except along the edges and
//! at the vertices they share.
//!
//! Without it a closed, consistently wound, connected surface of positive volume need not
//! bound a solid on the side its normals point away from: a thin plate turned inside out
//! and joined to the body by a tube through one of its faces uses every edge once in each
//! direction, is one component, has positive total volume, and its outward normals are
//! taken as inward. With it (and the other checks of [`super::topology`]) the surface
//! separates space into an inside and an outside, and the normals point out.
//!
//! Each polygon is cut into triangles: a convex one into a balanced fan (the triangles
//! `(i, m, j)` of the chains `i..j` halved recursively, so that the long thin triangles of
//! a plain fan do not all overlap every box around the polygon), another by ear clipping.
//! Two polygons P and Q may meet in their common vertices and along their common edges
//! (the allowed set), so every two triangles T1 of P and T2 of Q whose exact bounding boxes
//! meet must meet inside it. The boxes are found by a sweep along the axis of largest
//! extent, the pairs decided in two steps:
//!
//! - orientation predicates on integer coordinates (the mesh scaled by the common
//!   denominator; in `i128` while coordinates stay below 2^40, so that no product
//!   overflows, in `BigInt` otherwise) decide whether T1 and T2 meet exactly in the hull of
//!   the corners they share (nothing, a vertex, an edge): [`meets_only_at_shared_corners`];
//! - where they do not, or share an edge that is not an edge of both polygons, their
//!   intersection is constructed exactly (a point, a segment or a convex polygon of their
//!   common plane) and compared with the allowed set. This happens at every intersection,
//!   and where polygons have straight corners (a vertex of P inside an edge of one of P's
//!   triangles, touching Q there).
//!
//! Of several intersecting polygon pairs the one first met in file order is reported (the
//! smallest later polygon, then the smallest earlier one), whatever the order of the sweep.

use super::planar::{self, Projection};
use super::topology::newell_normal;
use crate::linalg::Vec3;
use crate::num::{Sign, Q};
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// Where two polygons meet although they may not.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Contact {
    /// At a point that is not a vertex they share and not on an edge they share.
    Point(Vec3),
    /// Along a segment that edges they share do not cover.
    Segment(Vec3, Vec3),
    /// They overlap in their common plane; the point lies inside both.
    Overlap(Vec3),
}

impl fmt::Display for Contact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Contact::Point(x) => write!(f, "intersect at {x}, a point they do not share"),
            Contact::Segment(x, y) => write!(
                f,
                "intersect along the segment {x}-{y}, which is not an edge they share"
            ),
            Contact::Overlap(x) => write!(f, "overlap in their common plane, around {x}"),
        }
    }
}

/// Two polygons (indices, `first < second`) that meet where they may not.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Intersection {
    pub first: usize,
    pub second: usize,
    pub contact: Contact,
}

/// Decides whether the polygons meet only in shared vertices and along shared edges, with
/// the sweep. The polygons must be as [`super::topology`] leaves them: at least three
/// distinct vertices, planar, of non-zero area, simple, vertices welded (equal coordinates
/// are one index). Closedness is not needed: any set of such polygons is decided.
pub fn check(vertices: &[Vec3], polygons: &[Vec<usize>]) -> Result<(), Box<Intersection>> {
    run(vertices, polygons, false)
}

/// The same decision over all pairs of triangles, without boxes or sweep: the quadratic
/// reference the tests compare [`check`] with.
pub fn check_all_pairs(
    vertices: &[Vec3],
    polygons: &[Vec<usize>],
) -> Result<(), Box<Intersection>> {
    run(vertices, polygons, true)
}

fn run(
    vertices: &[Vec3],
    polygons: &[Vec<usize>],
    all_pairs: bool,
) -> Result<(), Box<Intersection>> {
    let soup = Soup::new(vertices, polygons);
    let ints = integer_coordinates(vertices);
    let bound = BigInt::one() << 40;
    let small: Option<Vec<[i128; 3]>> = ints
        .iter()
        .map(|p| {
            let fits = p.iter().all(|x| x.abs() < bound);
            let [x, y, z] = p;
            fits.then(|| [x, y, z].map(|c| c.to_i128().unwrap_or(0)))
        })
        .collect();
    match small {
        Some(points) => soup.search(&points, all_pairs),
        None => soup.search(&ints, all_pairs),
    }
}

/// The coordinates times their least common denominator: the same mesh scaled by a
/// positive integer, so every orientation has the same sign.
fn integer_coordinates(vertices: &[Vec3]) -> Vec<[BigInt; 3]> {
    let lcm = vertices
        .iter()
        .flat_map(|v| v.0.iter())
        .fold(BigInt::one(), |acc, q| crate::num::lcm(&acc, q.denom()));
    vertices
        .iter()
        .map(|v| {
            let [x, y, z] = &v.0;
            [x, y, z].map(|q| q.numer() * (&lcm / q.denom()))
        })
        .collect()
}

/// The integers the predicates run on: `i128` for coordinates below 2^40 (a 3x3
/// determinant of differences stays below 2^126), `BigInt` otherwise.
trait Ring: Clone + Ord {
    fn zero() -> Self;
    fn minus(&self, other: &Self) -> Self;
    fn plus(&self, other: &Self) -> Self;
    fn times(&self, other: &Self) -> Self;
    fn sign(&self) -> Sign;
}

impl Ring for i128 {
    fn zero() -> i128 {
        0
    }
    fn minus(&self, other: &i128) -> i128 {
        self - other
    }
    fn plus(&self, other: &i128) -> i128 {
        self + other
    }
    fn times(&self, other: &i128) -> i128 {
        self * other
    }
    fn sign(&self) -> Sign {
        Sign::from_ordering(self.cmp(&0))
    }
}

impl Ring for BigInt {
    fn zero() -> BigInt {
        Zero::zero()
    }
    fn minus(&self, other: &BigInt) -> BigInt {
        self - other
    }
    fn plus(&self, other: &BigInt) -> BigInt {
        self + other
    }
    fn times(&self, other: &BigInt) -> BigInt {
        self * other
    }
    fn sign(&self) -> Sign {
        Sign::from_ordering(self.cmp(&Zero::zero()))
    }
}

type P<T> = [T; 3];

fn diff<T: Ring>(a: &P<T>, b: &P<T>) -> P<T> {
    [a[0].minus(&b[0]), a[1].minus(&b[1]), a[2].minus(&b[2])]
}

/// Component `k` of `u x v`.
fn cross_component<T: Ring>(u: &P<T>, v: &P<T>, k: usize) -> T {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    u[i].times(&v[j]).minus(&u[j].times(&v[i]))
}

fn cross<T: Ring>(u: &P<T>, v: &P<T>) -> P<T> {
    [0, 1, 2].map(|k| cross_component(u, v, k))
}

/// The exact predicates on the integer points of a mesh, by vertex index.
struct Geometry<'a, T> {
    points: &'a [P<T>],
}

impl<T: Ring> Geometry<'_, T> {
    /// The sign of det(b - a, c - a, d - a): which side of the plane `a b c` `d` is on.
    fn orient(&self, a: usize, b: usize, c: usize, d: usize) -> Sign {
        let p = self.points;
        let n = cross(&diff(&p[b], &p[a]), &diff(&p[c], &p[a]));
        let w = diff(&p[d], &p[a]);
        n[0].times(&w[0])
            .plus(&n[1].times(&w[1]))
            .plus(&n[2].times(&w[2]))
            .sign()
    }

    /// An axis along which the plane of the (non-degenerate) triangle projects one to one.
    fn axis(&self, t: [usize; 3]) -> usize {
        let p = self.points;
        let n = cross(&diff(&p[t[1]], &p[t[0]]), &diff(&p[t[2]], &p[t[0]]));
        (0..3).find(|&k| n[k].sign() != Sign::Zero).unwrap_or(2)
    }

    /// Twice the signed area of `a b w` projected along axis `k`; affine in `w`.
    fn side(&self, k: usize, a: usize, b: usize, w: usize) -> T {
        let p = self.points;
        cross_component(&diff(&p[b], &p[a]), &diff(&p[w], &p[a]), k)
    }

    /// Whether `x`, collinear with `a b` in the projection along `k`, lies on the closed
    /// segment `a b`.
    fn between(&self, k: usize, a: usize, b: usize, x: usize) -> bool {
        let p = self.points;
        (0..3).filter(|&i| i != k).all(|i| {
            let (lo, hi) = if p[a][i] <= p[b][i] {
                (&p[a][i], &p[b][i])
            } else {
                (&p[b][i], &p[a][i])
            };
            lo <= &p[x][i] && &p[x][i] <= hi
        })
    }

    /// Whether the closed segments `p q` and `r t` of one plane meet (projected along `k`).
    fn segments_meet(&self, k: usize, p: usize, q: usize, r: usize, t: usize) -> bool {
        let o1 = self.side(k, p, q, r).sign();
        let o2 = self.side(k, p, q, t).sign();
        let o3 = self.side(k, r, t, p).sign();
        let o4 = self.side(k, r, t, q).sign();
        (o1.times(o2) == Sign::Negative && o3.times(o4) == Sign::Negative)
            || (o1 == Sign::Zero && self.between(k, p, q, r))
            || (o2 == Sign::Zero && self.between(k, p, q, t))
            || (o3 == Sign::Zero && self.between(k, r, t, p))
            || (o4 == Sign::Zero && self.between(k, r, t, q))
    }

    /// Whether the closed segment `p q` meets the closed triangle `t`, all in one plane.
    fn segment_meets_triangle_in_plane(&self, k: usize, p: usize, q: usize, t: [usize; 3]) -> bool {
        let [a, b, c] = t;
        let turn = self.side(k, a, b, c).sign();
        let inside = |x: usize| {
            [(a, b), (b, c), (c, a)]
                .iter()
                .all(|&(u, v)| self.side(k, u, v, x).sign().times(turn) != Sign::Negative)
        };
        inside(p)
            || inside(q)
            || [(a, b), (b, c), (c, a)]
                .iter()
                .any(|&(u, v)| self.segments_meet(k, p, q, u, v))
    }

    /// Whether the closed segment `p q` meets the closed triangle `t`.
    fn segment_meets_triangle(&self, p: usize, q: usize, t: [usize; 3]) -> bool {
        let [a, b, c] = t;
        let (op, oq) = (self.orient(a, b, c, p), self.orient(a, b, c, q));
        if op.times(oq) == Sign::Positive {
            return false;
        }
        if op == Sign::Zero && oq == Sign::Zero {
            return self.segment_meets_triangle_in_plane(self.axis(t), p, q, t);
        }
        // The segment crosses the plane once; the line through it passes through the
        // closed triangle iff it turns the same way (or not at all) about every edge.
        let turns = [
            self.orient(p, q, a, b),
            self.orient(p, q, b, c),
            self.orient(p, q, c, a),
        ];
        !(turns.contains(&Sign::Positive) && turns.contains(&Sign::Negative))
    }

    /// Whether two triangles of one plane are disjoint: some edge direction of either
    /// separates their projections strictly (the separating axis theorem in the plane).
    fn disjoint_in_plane(&self, k: usize, t1: [usize; 3], t2: [usize; 3]) -> bool {
        [(t1, t2), (t2, t1)].iter().any(|&(x, y)| {
            (0..3).any(|e| {
                let (a, b, c) = (x[e], x[(e + 1) % 3], x[(e + 2) % 3]);
                let far = self.side(k, a, b, c);
                let (lo, hi) = if far.sign() == Sign::Positive {
                    (T::zero(), far)
                } else {
                    (far, T::zero())
                };
                let values = y.map(|w| self.side(k, a, b, w));
                values.iter().all(|v| *v > hi) || values.iter().all(|v| *v < lo)
            })
        })
    }
}

/// Whether the non-degenerate triangles `t1` and `t2` (vertex indices) meet exactly in the
/// convex hull of the corners they share: nowhere, at the one shared corner, or along the
/// shared edge. `false` means they meet elsewhere too (or share all three corners).
///
/// - If the corners of one that are not shared lie strictly on one side of the other's
///   plane, the one meets that plane only in the shared corners' hull, which lies in both.
/// - Otherwise, with no shared corner: disjoint iff no edge of either meets the other (the
///   ends of the intersection lie on edges), or in a common plane iff an edge direction
///   separates them.
/// - With one shared corner v, `t1 = v a b`, `t2 = v c d`: they meet only at v iff `a b`
///   misses `t2` and `c d` misses `t1` (a point x != v of both: follow the ray from v
///   through x to where it leaves both; that point lies on `a b` in `t2`, on `c d` in `t1`,
///   or is a corner `a`, `b`, `c` or `d` inside the other triangle).
/// - With a shared edge and the planes different, the first case applies; in one plane they
///   meet only along it iff the third corners lie on opposite sides.
fn meets_only_at_shared_corners<T: Ring>(g: &Geometry<T>, t1: [usize; 3], t2: [usize; 3]) -> bool {
    let shared: Vec<usize> = t1.iter().copied().filter(|v| t2.contains(v)).collect();
    if shared.len() == 3 {
        return false;
    }
    let rest = |t: [usize; 3]| -> Vec<usize> {
        t.iter().copied().filter(|v| !shared.contains(v)).collect()
    };
    let (rest1, rest2) = (rest(t1), rest(t2));
    let sides = |plane: [usize; 3], points: &[usize]| -> Vec<Sign> {
        points
            .iter()
            .map(|&w| g.orient(plane[0], plane[1], plane[2], w))
            .collect()
    };
    let strictly_one_side =
        |signs: &[Sign]| signs[0] != Sign::Zero && signs.iter().all(|s| *s == signs[0]);
    let (of2, of1) = (sides(t1, &rest2), sides(t2, &rest1));
    if strictly_one_side(&of2) || strictly_one_side(&of1) {
        return true;
    }
    let coplanar = of2.iter().all(|s| *s == Sign::Zero);
    match shared.len() {
        0 if coplanar => g.disjoint_in_plane(g.axis(t1), t1, t2),
        0 => (0..3).all(|e| {
            !g.segment_meets_triangle(t1[e], t1[(e + 1) % 3], t2)
                && !g.segment_meets_triangle(t2[e], t2[(e + 1) % 3], t1)
        }),
        1 => {
            !g.segment_meets_triangle(rest1[0], rest1[1], t2)
                && !g.segment_meets_triangle(rest2[0], rest2[1], t1)
        }
        _ => {
            let k = g.axis(t1);
            let (a, b) = (shared[0], shared[1]);
            coplanar
                && g.side(k, a, b, rest1[0])
                    .sign()
                    .times(g.side(k, a, b, rest2[0]).sign())
                    == Sign::Negative
        }
    }
}

/// Where two triangles meet, constructed exactly.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Meet {
    Empty,
    Point(Vec3),
    Segment(Vec3, Vec3),
    /// A convex polygon of positive area in their common plane; a point inside it.
    Area(Vec3),
}

fn normal(t: [&Vec3; 3]) -> Vec3 {
    t[1].sub(t[0]).cross(&t[2].sub(t[0]))
}

/// The point of segment `a b` where the affine function with values `fa`, `fb` (of
/// opposite signs) at its ends vanishes.
fn crossing(a: &Vec3, b: &Vec3, fa: &Q, fb: &Q) -> Vec3 {
    a.add(&b.sub(a).scale(&(fa / &(fa - fb))))
}

/// The intersection of two non-degenerate triangles.
fn meet(t1: [&Vec3; 3], t2: [&Vec3; 3]) -> Meet {
    let (n1, n2) = (normal(t1), normal(t2));
    let heights2 = t2.map(|x| n1.dot(&x.sub(t1[0])));
    if heights2.iter().all(Q::is_zero) {
        return meet_in_plane(t1, t2, &n1);
    }
    let heights1 = t1.map(|x| n2.dot(&x.sub(t2[0])));
    let (s1, s2) = (section(t1, &heights1), section(t2, &heights2));
    if s1.is_empty() || s2.is_empty() {
        return Meet::Empty;
    }
    // Both sections lie on the line where the planes cross, and along a line the
    // lexicographic order of points is the order along it (one way or the other).
    let (lo1, hi1) = (&s1[0], &s1[s1.len() - 1]);
    let (lo2, hi2) = (&s2[0], &s2[s2.len() - 1]);
    let (lo, hi) = (lo1.max(lo2), hi1.min(hi2));
    match lo.cmp(hi) {
        std::cmp::Ordering::Greater => Meet::Empty,
        std::cmp::Ordering::Equal => Meet::Point(lo.clone()),
        std::cmp::Ordering::Less => Meet::Segment(lo.clone(), hi.clone()),
    }
}

/// The points where a triangle meets a plane, given the triangle's corners' heights above
/// it (not all zero): none, one, or the two ends of a segment, sorted.
fn section(t: [&Vec3; 3], heights: &[Q; 3]) -> Vec<Vec3> {
    let mut points: Vec<Vec3> = Vec::new();
    for i in 0..3 {
        let j = (i + 1) % 3;
        if heights[i].is_zero() {
            points.push(t[i].clone());
        } else if heights[i].sign().times(heights[j].sign()) == Sign::Negative {
            points.push(crossing(t[i], t[j], &heights[i], &heights[j]));
        }
    }
    points.sort();
    points.dedup();
    points
}

/// The intersection of two triangles of one plane (normal `n`): `t1` clipped by the three
/// closed half-planes of `t2` (Sutherland-Hodgman, exact).
fn meet_in_plane(t1: [&Vec3; 3], t2: [&Vec3; 3], n: &Vec3) -> Meet {
    let turn = n.dot(&normal(t2)).sign();
    let mut polygon: Vec<Vec3> = t1.iter().map(|&p| p.clone()).collect();
    for e in 0..3 {
        let (a, b) = (t2[e], t2[(e + 1) % 3]);
        let inner = |x: &Vec3| {
            let v = n.dot(&b.sub(a).cross(&x.sub(a)));
            if turn == Sign::Negative {
                -v
            } else {
                v
            }
        };
        let values: Vec<Q> = polygon.iter().map(inner).collect();
        let mut clipped = Vec::new();
        for i in 0..polygon.len() {
            let j = (i + 1) % polygon.len();
            if !values[i].is_negative() {
                clipped.push(polygon[i].clone());
            }
            if values[i].sign().times(values[j].sign()) == Sign::Negative {
                clipped.push(crossing(&polygon[i], &polygon[j], &values[i], &values[j]));
            }
        }
        polygon = clipped;
        if polygon.is_empty() {
            return Meet::Empty;
        }
    }
    polygon.sort();
    polygon.dedup();
    let first = polygon[0].clone();
    let Some(second) = polygon.get(1).cloned() else {
        return Meet::Point(first);
    };
    let d = second.sub(&first);
    if polygon.iter().all(|x| d.cross(&x.sub(&first)).is_zero()) {
        // Sorted, collinear points are in order along their line.
        let last = polygon[polygon.len() - 1].clone();
        return Meet::Segment(first, last);
    }
    let count = Q::from_int(polygon.len() as i64);
    let sum = polygon.iter().fold(Vec3::zero(), |acc, x| acc.add(x));
    Meet::Area(sum.scale(&(Q::one() / count)))
}

/// Whether `x` lies on the closed segment `a b`.
fn on_segment(x: &Vec3, a: &Vec3, b: &Vec3) -> bool {
    let (d, w) = (b.sub(a), x.sub(a));
    d.cross(&w).is_zero() && !w.dot(&d).is_negative() && w.dot(&d) <= d.dot(&d)
}

/// The vertices and edges two polygons share: where they may meet. Consecutive collinear
/// shared edges are one piece (a side cut by straight corners is one), each piece with its
/// ends in lexicographic order.
struct Allowed {
    vertices: BTreeSet<Vec3>,
    pieces: Vec<(Vec3, Vec3)>,
}

impl Allowed {
    /// Whether a triangles' intersection lies in the shared vertices and edges.
    fn covers(&self, meet: &Meet) -> bool {
        match meet {
            Meet::Empty => true,
            Meet::Point(x) => {
                self.vertices.contains(x) || self.pieces.iter().any(|(a, b)| on_segment(x, a, b))
            }
            Meet::Segment(x, y) => self.covers_segment(x, y),
            Meet::Area(_) => false,
        }
    }

    /// Whether the shared edges on the line `x y` (`x < y`) cover the segment `x y`:
    /// along the line the lexicographic order of points is their order.
    fn covers_segment(&self, x: &Vec3, y: &Vec3) -> bool {
        let d = y.sub(x);
        let on_line = |p: &Vec3| d.cross(&p.sub(x)).is_zero();
        let mut pieces: Vec<(&Vec3, &Vec3)> = self
            .pieces
            .iter()
            .filter(|(a, b)| on_line(a) && on_line(b))
            .map(|(a, b)| (a, b))
            .collect();
        pieces.sort();
        let mut reach = x;
        for (a, b) in pieces {
            if reach >= y {
                break;
            }
            if a > reach {
                return false;
            }
            reach = reach.max(b);
        }
        reach >= y
    }
}

/// The polygons cut into triangles, with what the pair decisions need.
struct Soup<'a> {
    vertices: &'a [Vec3],
    polygons: &'a [Vec<usize>],
    /// Triangles (vertex indices), polygon by polygon.
    triangles: Vec<[usize; 3]>,
    /// The polygon each triangle comes from.
    owner: Vec<usize>,
    /// `(low, high, polygon)` for every edge of every polygon.
    edges: BTreeSet<(usize, usize, usize)>,
    /// Each polygon's vertices, sorted.
    sorted: Vec<Vec<usize>>,
}

/// The key that orders intersections as first met in file order.
type Key = (usize, usize, usize, usize);

impl<'a> Soup<'a> {
    fn new(vertices: &'a [Vec3], polygons: &'a [Vec<usize>]) -> Soup<'a> {
        let mut soup = Soup {
            vertices,
            polygons,
            triangles: Vec::new(),
            owner: Vec::new(),
            edges: BTreeSet::new(),
            sorted: Vec::new(),
        };
        for (k, polygon) in polygons.iter().enumerate() {
            for t in triangles_of(vertices, polygon) {
                soup.triangles.push(t);
                soup.owner.push(k);
            }
            for w in 0..polygon.len() {
                let (a, b) = (polygon[w], polygon[(w + 1) % polygon.len()]);
                soup.edges.insert((a.min(b), a.max(b), k));
            }
            let mut sorted = polygon.clone();
            sorted.sort_unstable();
            soup.sorted.push(sorted);
        }
        soup
    }

    fn has_edge(&self, polygon: usize, a: usize, b: usize) -> bool {
        self.edges.contains(&(a.min(b), a.max(b), polygon))
    }

    /// The vertices and edges polygons `p` and `q` share, walking the smaller.
    fn allowed(&self, p: usize, q: usize) -> Allowed {
        let (small, large) = if self.polygons[p].len() <= self.polygons[q].len() {
            (p, q)
        } else {
            (q, p)
        };
        let poly = &self.polygons[small];
        let sorted = &self.sorted[large];
        let vertices = poly
            .iter()
            .filter(|v| sorted.binary_search(v).is_ok())
            .map(|&v| self.vertices[v].clone())
            .collect();
        let mut pieces: Vec<(usize, usize)> = Vec::new();
        for w in 0..poly.len() {
            let (a, b) = (poly[w], poly[(w + 1) % poly.len()]);
            if !self.has_edge(large, a, b) {
                continue;
            }
            match pieces.last_mut() {
                Some((start, end)) if *end == a && self.collinear(*start, a, b) => *end = b,
                _ => pieces.push((a, b)),
            }
        }
        let pieces = pieces
            .into_iter()
            .map(|(a, b)| {
                let (a, b) = (self.vertices[a].clone(), self.vertices[b].clone());
                if a <= b {
                    (a, b)
                } else {
                    (b, a)
                }
            })
            .collect();
        Allowed { vertices, pieces }
    }

    fn collinear(&self, a: usize, b: usize, c: usize) -> bool {
        let p = self.vertices;
        p[b].sub(&p[a]).cross(&p[c].sub(&p[a])).is_zero()
    }

    /// Runs the pair decisions over the swept (or all) pairs; the intersection first met
    /// in file order, if any.
    fn search<T: Ring>(&self, points: &[P<T>], all_pairs: bool) -> Result<(), Box<Intersection>> {
        let g = Geometry { points };
        let mut allowed: BTreeMap<(usize, usize), Allowed> = BTreeMap::new();
        let mut found: Option<(Key, Intersection)> = None;
        let mut visit = |i: usize, j: usize| {
            let (p, q) = (self.owner[i], self.owner[j]);
            if p == q {
                return;
            }
            let (i, j, p, q) = if p < q { (i, j, p, q) } else { (j, i, q, p) };
            let key = (q, p, i, j);
            if found.as_ref().is_some_and(|(best, _)| *best < key) {
                return;
            }
            let (t1, t2) = (self.triangles[i], self.triangles[j]);
            if meets_only_at_shared_corners(&g, t1, t2) {
                let shared: Vec<usize> = t1.iter().copied().filter(|v| t2.contains(v)).collect();
                if shared.len() < 2
                    || (self.has_edge(p, shared[0], shared[1])
                        && self.has_edge(q, shared[0], shared[1]))
                {
                    return;
                }
            }
            let corners = |t: [usize; 3]| t.map(|v| &self.vertices[v]);
            let meet = meet(corners(t1), corners(t2));
            let allowed = allowed.entry((p, q)).or_insert_with(|| self.allowed(p, q));
            if allowed.covers(&meet) {
                return;
            }
            let contact = match meet {
                Meet::Point(x) => Contact::Point(x),
                Meet::Segment(x, y) => Contact::Segment(x, y),
                Meet::Area(x) => Contact::Overlap(x),
                Meet::Empty => return,
            };
            found = Some((
                key,
                Intersection {
                    first: p,
                    second: q,
                    contact,
                },
            ));
        };
        let n = self.triangles.len();
        if all_pairs {
            for i in 0..n {
                for j in (i + 1)..n {
                    visit(i, j);
                }
            }
        } else {
            sweep(points, &self.triangles, &mut visit);
        }
        match found {
            Some((_, intersection)) => Err(Box::new(intersection)),
            None => Ok(()),
        }
    }
}

/// Calls `visit` on every two triangles whose closed bounding boxes meet, sweeping along
/// the axis of largest extent.
fn sweep<T: Ring>(points: &[P<T>], triangles: &[[usize; 3]], visit: &mut dyn FnMut(usize, usize)) {
    let boxes: Vec<[(T, T); 3]> = triangles
        .iter()
        .map(|t| {
            [0, 1, 2].map(|k| {
                let c = t.map(|v| &points[v][k]);
                let lo = c.iter().min().map(|x| (*x).clone());
                let hi = c.iter().max().map(|x| (*x).clone());
                (lo.unwrap_or_else(T::zero), hi.unwrap_or_else(T::zero))
            })
        })
        .collect();
    let extent = |k: usize| -> Option<T> {
        let lo = boxes.iter().map(|b| &b[k].0).min()?;
        let hi = boxes.iter().map(|b| &b[k].1).max()?;
        Some(hi.minus(lo))
    };
    let axis = (0..3).max_by_key(|&k| extent(k)).unwrap_or(0);
    let mut order: Vec<usize> = (0..triangles.len()).collect();
    order.sort_by(|&a, &b| boxes[a][axis].0.cmp(&boxes[b][axis].0).then(a.cmp(&b)));
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let start = &boxes[i][axis].0;
        active.retain(|&j| boxes[j][axis].1 >= *start);
        for &j in &active {
            let overlap = (0..3)
                .filter(|&k| k != axis)
                .all(|k| boxes[i][k].0 <= boxes[j][k].1 && boxes[j][k].0 <= boxes[i][k].1);
            if overlap {
                visit(i, j);
            }
        }
        active.push(i);
    }
}

/// A polygon's triangles (vertex indices, wound like it), none of zero area: a balanced fan
/// if it is convex, ear clipping otherwise (a fan if ear clipping fails, which a simple
/// polygon never does: the fan covers the polygon and more, so it can only find more).
fn triangles_of(vertices: &[Vec3], polygon: &[usize]) -> Vec<[usize; 3]> {
    let proj = Projection::along(&newell_normal(vertices, polygon));
    let points: Vec<[Q; 2]> = polygon.iter().map(|&i| proj.apply(&vertices[i])).collect();
    let proper = |t: &[usize; 3]| {
        let [a, b, c] = t.map(|i| proj.apply(&vertices[i]));
        planar::orient(&a, &b, &c) != Sign::Zero
    };
    if planar::is_convex(&points) {
        let mut out = Vec::with_capacity(polygon.len());
        let mut chains = vec![(0, polygon.len() - 1)];
        while let Some((lo, hi)) = chains.pop() {
            if hi - lo < 2 {
                continue;
            }
            let mid = (lo + hi) / 2;
            out.push([polygon[lo], polygon[mid], polygon[hi]]);
            chains.push((mid, hi));
            chains.push((lo, mid));
        }
        out.retain(proper);
        return out;
    }
    planar::triangulate(vertices, polygon, &proj).unwrap_or_else(|| {
        (1..polygon.len() - 1)
            .map(|w| [polygon[0], polygon[w], polygon[w + 1]])
            .filter(proper)
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn v(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::from_ints(x, y, z)
    }

    /// Two triangles given by points; equal points become one vertex.
    fn pair(a: [Vec3; 3], b: [Vec3; 3]) -> (Vec<Vec3>, Vec<Vec<usize>>) {
        let mut vertices: Vec<Vec3> = Vec::new();
        let mut polygons = Vec::new();
        for t in [a, b] {
            let mut polygon = Vec::new();
            for p in t {
                let at = vertices.iter().position(|q| *q == p).unwrap_or_else(|| {
                    vertices.push(p);
                    vertices.len() - 1
                });
                polygon.push(at);
            }
            polygons.push(polygon);
        }
        (vertices, polygons)
    }

    /// The verdict of both searches, which must agree.
    #[allow(clippy::result_large_err)]
    fn verdict(a: [Vec3; 3], b: [Vec3; 3]) -> Result<(), Contact> {
        let (vertices, polygons) = pair(a, b);
        let swept = check(&vertices, &polygons);
        assert_eq!(swept, check_all_pairs(&vertices, &polygons));
        swept.map_err(|e| e.contact)
    }

    /// The triangle (0,0,0), (4,0,0), (0,4,0) in the plane z = 0.
    fn base() -> [Vec3; 3] {
        [v(0, 0, 0), v(4, 0, 0), v(0, 4, 0)]
    }

    #[test]
    fn triangles_meeting_in_a_shared_vertex_or_edge_are_embedded() {
        // A shared vertex, the other one tilted up, or lying flat beside the first.
        assert_eq!(
            verdict(base(), [v(0, 0, 0), v(-1, 0, 3), v(0, -1, 3)]),
            Ok(())
        );
        assert_eq!(
            verdict(base(), [v(0, 0, 0), v(0, -4, 0), v(-4, 0, 0)]),
            Ok(())
        );
        // A shared edge: folded up, and flat on the other side of the edge.
        assert_eq!(
            verdict(base(), [v(4, 0, 0), v(0, 0, 0), v(1, 1, 5)]),
            Ok(())
        );
        assert_eq!(
            verdict(base(), [v(4, 0, 0), v(0, 0, 0), v(2, -3, 0)]),
            Ok(())
        );
        // Apart: above, and beside in the same plane.
        assert_eq!(
            verdict(base(), [v(0, 0, 1), v(4, 0, 1), v(0, 4, 1)]),
            Ok(())
        );
        assert_eq!(
            verdict(base(), [v(3, 3, 0), v(5, 5, 0), v(3, 5, 0)]),
            Ok(())
        );
    }

    #[test]
    fn intersections_are_found_and_described() {
        let q = |n: i64, d: i64| Q::new(n, d).unwrap();
        // A shared edge, both on the same side of it in one plane: they overlap.
        let folded = verdict(base(), [v(4, 0, 0), v(0, 0, 0), v(1, 1, 0)]);
        assert!(matches!(folded, Err(Contact::Overlap(_))), "{folded:?}");
        // A shared vertex, and one wedge inside the other.
        let wedge = verdict(base(), [v(0, 0, 0), v(2, 1, 0), v(1, 2, 0)]);
        assert!(matches!(wedge, Err(Contact::Overlap(_))), "{wedge:?}");
        // A shared vertex, crossing along a segment from it (the second's edge (1,1,-1)-
        // (1,1,1) pierces the first at (1,1,0)).
        assert_eq!(
            verdict(base(), [v(0, 0, 0), v(1, 1, -1), v(1, 1, 1)]),
            Err(Contact::Segment(v(0, 0, 0), v(1, 1, 0)))
        );
        // Coplanar, no shared corner, overlapping (a star of David).
        let star = verdict(base(), [v(3, 3, 0), v(-1, 1, 0), v(1, -1, 0)]);
        assert!(matches!(star, Err(Contact::Overlap(_))), "{star:?}");
        // One triangle piercing the other: through an edge, and through the interior.
        assert_eq!(
            verdict(base(), [v(1, 1, -1), v(1, 1, 1), v(3, -3, 0)]),
            Err(Contact::Segment(
                v(1, 1, 0),
                Vec3::new(q(3, 2), q(0, 1), q(0, 1))
            ))
        );
        let pierced = verdict(base(), [v(1, 1, -1), v(1, 1, 1), v(7, 1, 0)]);
        assert_eq!(pierced, Err(Contact::Segment(v(1, 1, 0), v(3, 1, 0))));
        // A vertex of one on the other's interior, the rest above.
        assert_eq!(
            verdict(base(), [v(1, 1, 0), v(5, 5, 5), v(1, 5, 5)]),
            Err(Contact::Point(v(1, 1, 0)))
        );
        // A vertex of one on an edge of the other (the first's edge y = 0).
        assert_eq!(
            verdict(base(), [v(2, 0, 0), v(2, -3, 4), v(5, -3, 4)]),
            Err(Contact::Point(v(2, 0, 0)))
        );
        // Edges crossing at one point: (1,-1,-1)-(1,1,1) meets the edge y = 0 at (1, 0, 0);
        // the rest of the second triangle is off the first.
        assert_eq!(
            verdict(base(), [v(1, -1, -1), v(1, 1, 1), v(3, 0, 5)]),
            Err(Contact::Point(v(1, 0, 0)))
        );
        // A needle 2 10^6 long and 10^-9 wide along the line x + y = 4 + delta, in the
        // plane: apart, touching the hypotenuse along all of it, overlapping.
        let needle = |delta: Q| {
            let c = Q::from_int(4) + delta;
            let m = Q::from_int(1_000_000);
            [
                Vec3::new(-m.clone(), &c + &m, Q::zero()),
                Vec3::new(m.clone(), &c - &m, Q::zero()),
                Vec3::new(Q::zero(), &c + &q(1, 1_000_000_000), Q::zero()),
            ]
        };
        assert_eq!(verdict(base(), needle(q(1, 1_000_000_000_000))), Ok(()));
        assert_eq!(
            verdict(base(), needle(Q::zero())),
            Err(Contact::Segment(v(0, 4, 0), v(4, 0, 0)))
        );
        let inside = verdict(base(), needle(-q(1, 1_000_000_000_000)));
        assert!(matches!(inside, Err(Contact::Overlap(_))), "{inside:?}");
        // A tall vertical needle beside the hypotenuse, and one touching it.
        let apart = [v(5, 0, -1_000_000), v(5, 0, 1_000_000), v(4, 1, 0)];
        assert_eq!(verdict(base(), apart), Ok(()));
        let touching = [v(5, 0, -1_000_000), v(5, 0, 1_000_000), v(2, 2, 0)];
        assert_eq!(verdict(base(), touching), Err(Contact::Point(v(2, 2, 0))));
    }

    /// Every point times `k` (exact), for the `BigInt` path.
    fn scaled(t: [Vec3; 3], k: &Q) -> [Vec3; 3] {
        t.map(|p| p.scale(k))
    }

    #[test]
    fn huge_and_tiny_coordinates_take_the_bigint_path_with_the_same_answers() {
        let big = Q::from_bigint(BigInt::from(10).pow(30));
        let tiny = Q::one() / &big;
        let odd = Q::new(7, 3).unwrap() * &big;
        for k in [big, tiny, odd] {
            let t = |p: [Vec3; 3]| scaled(p, &k);
            assert_eq!(
                verdict(t(base()), t([v(0, 0, 0), v(-1, 0, 3), v(0, -1, 3)])),
                Ok(())
            );
            assert_eq!(
                verdict(t(base()), t([v(4, 0, 0), v(0, 0, 0), v(2, -3, 0)])),
                Ok(())
            );
            assert_eq!(
                verdict(t(base()), t([v(1, 1, -1), v(1, 1, 1), v(7, 1, 0)])),
                Err(Contact::Segment(v(1, 1, 0).scale(&k), v(3, 1, 0).scale(&k)))
            );
            let overlap = verdict(t(base()), t([v(4, 0, 0), v(0, 0, 0), v(1, 1, 0)]));
            assert!(matches!(overlap, Err(Contact::Overlap(_))), "{overlap:?}");
        }
        // Coordinates of 2^40 and more are not read as i128: the answers stay exact.
        let edge = Q::from_bigint(BigInt::one() << 40);
        let t = |p: [Vec3; 3]| scaled(p, &edge);
        assert_eq!(
            verdict(t(base()), t([v(1, 1, 0), v(5, 5, 5), v(1, 5, 5)])),
            Err(Contact::Point(v(1, 1, 0).scale(&edge)))
        );
    }

    /// The hull of the corners two different triangles share, as a `Meet` (`None` for the
    /// same triangle twice, which overlaps itself).
    fn hull_of_shared(vertices: &[Vec3], t1: [usize; 3], t2: [usize; 3]) -> Option<Meet> {
        let mut shared: Vec<Vec3> = t1
            .iter()
            .filter(|v| t2.contains(v))
            .map(|&v| vertices[v].clone())
            .collect();
        shared.sort();
        match &shared[..] {
            [] => Some(Meet::Empty),
            [x] => Some(Meet::Point(x.clone())),
            [x, y] => Some(Meet::Segment(x.clone(), y.clone())),
            _ => None,
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        /// The predicates say "only in the shared corners' hull" exactly when the exact
        /// construction of the intersection gives that hull, on triangles over the points
        /// of a 3 x 3 x 3 grid (shared corners, coplanar and collinear contacts at every
        /// turn), in i128 and in BigInt; scaled by 2^40 - 1, the largest coordinates the
        /// i128 path takes (the tests check for overflow).
        #[test]
        fn predicates_agree_with_the_constructed_intersection(
            corners in proptest::collection::vec((-1i64..2, -1i64..2, -1i64..2), 6),
            scale in prop_oneof![Just(1i64), Just(7), Just((1i64 << 40) - 1)],
        ) {
            let mut vertices: Vec<Vec3> = Vec::new();
            let ids: Vec<usize> = corners
                .iter()
                .map(|&(x, y, z)| {
                    let p = v(scale * x, scale * y, scale * z);
                    vertices.iter().position(|q| *q == p).unwrap_or_else(|| {
                        vertices.push(p);
                        vertices.len() - 1
                    })
                })
                .collect();
            let t1 = [ids[0], ids[1], ids[2]];
            let t2 = [ids[3], ids[4], ids[5]];
            let proper = |t: [usize; 3]| {
                let [a, b, c] = t.map(|i| &vertices[i]);
                !normal([a, b, c]).is_zero()
            };
            prop_assume!(proper(t1) && proper(t2));
            let ints = integer_coordinates(&vertices);
            let small: Vec<[i128; 3]> = ints
                .iter()
                .map(|p| [&p[0], &p[1], &p[2]].map(|x| x.to_i128().unwrap()))
                .collect();
            let fast = meets_only_at_shared_corners(&Geometry { points: &small }, t1, t2);
            let big = meets_only_at_shared_corners(&Geometry { points: &ints }, t1, t2);
            prop_assert_eq!(fast, big);
            let corners_of = |t: [usize; 3]| t.map(|i| &vertices[i]);
            let constructed = meet(corners_of(t1), corners_of(t2));
            // The same set either way round (an overlap's inner point may differ).
            let swapped = meet(corners_of(t2), corners_of(t1));
            match (&constructed, &swapped) {
                (Meet::Area(_), Meet::Area(_)) => {}
                _ => prop_assert_eq!(&constructed, &swapped),
            }
            // What was constructed lies in both triangles (an overlap's point inside both).
            let inside = |x: &Vec3, t: [usize; 3], strictly: bool| {
                let [a, b, c] = corners_of(t);
                let n = normal([a, b, c]);
                n.dot(&x.sub(a)).is_zero()
                    && [(a, b), (b, c), (c, a)].iter().all(|(p, q)| {
                        let s = q.sub(p).cross(&x.sub(p)).dot(&n);
                        s.is_positive() || (!strictly && s.is_zero())
                    })
            };
            let points = match &constructed {
                Meet::Empty => vec![],
                Meet::Point(x) => vec![(x, false)],
                Meet::Segment(x, y) => vec![(x, false), (y, false)],
                Meet::Area(x) => vec![(x, true)],
            };
            for (x, strictly) in points {
                prop_assert!(inside(x, t1, strictly) && inside(x, t2, strictly), "{:?}", constructed);
            }
            let hull = hull_of_shared(&vertices, t1, t2);
            prop_assert_eq!(fast, Some(&constructed) == hull.as_ref(), "{:?} {:?}: {:?}", t1, t2, constructed);
        }
    }
}
