//! The checker's own embeddedness test: no two polygons of the object meet except at the
//! vertices and along the edges they share. A closed, consistently oriented, connected
//! surface that crosses itself has no defined inside (a plate turned inside out and joined
//! to the body by a tube through its face passes every other check, and its outward
//! normals would be taken as inward).
//!
//! The polygons are cut into triangles ([`super::polygon::triangles`]); two triangles of
//! different polygons whose exact bounding boxes meet (a sweep along the axis of largest
//! extent) may meet only in
//! the vertices and edges their polygons share. When one meets the other's plane only in
//! some of its corners (the others strictly on one side), a corner outside the other, a
//! corner of both, or an edge of both that is an edge of both polygons is allowed at once
//! ([`plainly_apart`]), and so are two triangles of one plane on opposite sides of such an
//! edge. Otherwise their intersection is constructed exactly (its extreme
//! points: one, two, or a convex polygon of their common plane) and compared with the
//! shared vertices and edges. Coordinates are first multiplied by their common
//! denominator, so the arithmetic is on integers.

use super::super::vector::{self, V};
use super::{polygon, Mesh};
use crate::num::{Sign, Q};
use std::collections::{BTreeMap, BTreeSet};

/// A triangle of the scaled mesh: corner indices, polygon, plane (`normal . x = offset`)
/// and bounding box.
struct Triangle {
    corners: [usize; 3],
    polygon: usize,
    normal: V,
    offset: Q,
    lo: V,
    hi: V,
}

/// The edges of every polygon, `(low, high, polygon)`, and the polygons of every vertex,
/// `(vertex, polygon)`.
struct Incidence {
    edges: BTreeSet<(usize, usize, usize)>,
    vertices: BTreeSet<(usize, usize)>,
}

impl Incidence {
    fn has_edge(&self, polygon: usize, a: usize, b: usize) -> bool {
        self.edges.contains(&(a.min(b), a.max(b), polygon))
    }
}

impl Mesh {
    /// Every two polygons meet only in the vertices and along the edges they share; else
    /// the two first met in file order, where they meet, and why that matters. The
    /// polygons must have passed [`Mesh::check_polygons`].
    pub fn embedded(&self) -> Result<(), String> {
        let lcm = self
            .vertices
            .iter()
            .flatten()
            .fold(num_bigint::BigInt::from(1), |acc, q| {
                crate::num::lcm(&acc, q.denom())
            });
        let scale = Q::from_bigint(lcm);
        let points: Vec<V> = self
            .vertices
            .iter()
            .map(|p| vector::scale(p, &scale))
            .collect();
        let triangles = cut(&self.polygons, &points);
        let mut incidence = Incidence {
            edges: BTreeSet::new(),
            vertices: BTreeSet::new(),
        };
        for (k, ids) in self.polygons.iter().enumerate() {
            for w in 0..ids.len() {
                let (a, b) = (ids[w], ids[(w + 1) % ids.len()]);
                incidence.edges.insert((a.min(b), a.max(b), k));
                incidence.vertices.insert((a, k));
            }
        }
        let mut cache: BTreeMap<(usize, usize), Shared> = BTreeMap::new();
        // The failure first met in file order: (later polygon, earlier, their triangles).
        let mut failure: Option<((usize, usize, usize, usize), String)> = None;
        sweep(&triangles, &mut |i, j| {
            let (s, t) = (&triangles[i], &triangles[j]);
            let (s, t, i, j) = if s.polygon < t.polygon {
                (s, t, i, j)
            } else {
                (t, s, j, i)
            };
            let key = (t.polygon, s.polygon, i, j);
            if failure.as_ref().is_some_and(|(best, _)| *best < key) {
                return;
            }
            let common = s.corners.iter().filter(|v| t.corners.contains(v)).count();
            if common < 3
                && (plainly_apart(s, t, &points, &incidence)
                    || plainly_apart(t, s, &points, &incidence))
            {
                return;
            }
            let meet = intersection(s, t, &points);
            let shared = cache.entry((s.polygon, t.polygon)).or_insert_with(|| {
                let (p, q) = (&self.polygons[s.polygon], &self.polygons[t.polygon]);
                if p.len() <= q.len() {
                    Shared::of(p, t.polygon, &points, &incidence)
                } else {
                    Shared::of(q, s.polygon, &points, &incidence)
                }
            });
            if !shared.covers(&meet) {
                let message = format!(
                    "polygons {} and {} {}: the mesh is self-intersecting, so its inside is \
                     not defined",
                    s.polygon,
                    t.polygon,
                    describe(&meet, &scale)
                );
                failure = Some((key, message));
            }
        });
        match failure {
            Some((_, message)) => Err(message),
            None => Ok(()),
        }
    }
}

/// The polygons' triangles ([`polygon::triangles`]), in polygon order.
fn cut(polygons: &[Vec<usize>], points: &[V]) -> Vec<Triangle> {
    let mut triangles = Vec::new();
    for (k, ids) in polygons.iter().enumerate() {
        let corners: Vec<&V> = ids.iter().map(|&i| &points[i]).collect();
        let project = polygon::projector(&super::area_vector(&corners));
        let flat: Vec<[Q; 2]> = corners.iter().map(|c| project(c)).collect();
        for t in polygon::triangles(&flat) {
            let c = t.map(|i| ids[i]);
            let [a, b, d] = c.map(|i| &points[i]);
            let normal = vector::cross(&vector::sub(b, a), &vector::sub(d, a));
            let offset = vector::dot(&normal, a);
            let bound = |pick: fn(&Q, &Q) -> bool| {
                [0, 1, 2].map(|i| {
                    let mut x = &a[i];
                    for y in [&b[i], &d[i]] {
                        if pick(y, x) {
                            x = y;
                        }
                    }
                    x.clone()
                })
            };
            triangles.push(Triangle {
                corners: c,
                polygon: k,
                normal,
                offset,
                lo: bound(|y, x| y < x),
                hi: bound(|y, x| y > x),
            });
        }
    }
    triangles
}

/// Calls `visit` on every two triangles of different polygons whose closed bounding boxes
/// meet: sorted by the low end of their range along the axis of largest extent, each
/// against those still open.
fn sweep(triangles: &[Triangle], visit: &mut dyn FnMut(usize, usize)) {
    let extent = |k: usize| {
        let lo = triangles.iter().map(|t| &t.lo[k]).min();
        let hi = triangles.iter().map(|t| &t.hi[k]).max();
        lo.zip(hi).map(|(lo, hi)| hi - lo)
    };
    let axis = (0..3).max_by_key(|&k| extent(k)).unwrap_or(0);
    let mut order: Vec<usize> = (0..triangles.len()).collect();
    order.sort_by(|&i, &j| {
        let (a, b) = (&triangles[i].lo[axis], &triangles[j].lo[axis]);
        a.cmp(b).then(i.cmp(&j))
    });
    let mut active: Vec<usize> = Vec::new();
    for &i in &order {
        let s = &triangles[i];
        active.retain(|&j| triangles[j].hi[axis] >= s.lo[axis]);
        for &j in &active {
            let t = &triangles[j];
            let boxes_meet = (0..3).all(|k| s.lo[k] <= t.hi[k] && t.lo[k] <= s.hi[k]);
            if boxes_meet && s.polygon != t.polygon {
                visit(i, j);
            }
        }
        active.push(i);
    }
}

/// Where two triangles meet (as from [`intersection`], in coordinates times `scale`).
fn describe(meet: &[V], scale: &Q) -> String {
    let show = |p: &V| vector::show(&vector::scale(p, &(Q::one() / scale)));
    match meet {
        [x] => format!("intersect at {}, a point they do not share", show(x)),
        [x, y] => format!(
            "intersect along the segment {}-{}, which is not an edge they share",
            show(x),
            show(y)
        ),
        _ => {
            let n = Q::from_int(meet.len() as i64);
            let sum = meet
                .iter()
                .fold(vector::zero(), |acc, x| vector::add(&acc, x));
            let inside = vector::scale(&sum, &(Q::one() / n));
            format!("overlap in their common plane, around {}", show(&inside))
        }
    }
}

/// Whether `b` meets `a`'s plane only in some of its corners (its other corners strictly
/// on one side), and there meets `a` only where allowed: nowhere (a corner outside `a`), in
/// a corner of both, or along an edge of both that is an edge of both polygons. `false`
/// when that is not settled so (then the intersection is constructed).
fn plainly_apart(a: &Triangle, b: &Triangle, points: &[V], incidence: &Incidence) -> bool {
    let height = |v: usize| (vector::dot(&a.normal, &points[v]) - &a.offset).sign();
    let signs = b.corners.map(height);
    let mut off = signs.iter().filter(|s| **s != Sign::Zero);
    let Some(first) = off.next() else {
        return in_one_plane_across_an_edge(a, b, points, incidence);
    };
    if !off.all(|s| s == first) {
        return false;
    }
    let on: Vec<usize> = (0..3)
        .filter(|&i| signs[i] == Sign::Zero)
        .map(|i| b.corners[i])
        .collect();
    let inside = |x: &V| {
        (0..3).all(|e| {
            let (p, q) = (&points[a.corners[e]], &points[a.corners[(e + 1) % 3]]);
            let turn = vector::cross(&vector::sub(q, p), &vector::sub(x, p));
            !vector::dot(&turn, &a.normal).is_negative()
        })
    };
    match on[..] {
        [] => true,
        [z] => a.corners.contains(&z) || !inside(&points[z]),
        [y, z] => {
            a.corners.contains(&y)
                && a.corners.contains(&z)
                && incidence.has_edge(a.polygon, y, z)
                && incidence.has_edge(b.polygon, y, z)
        }
        _ => false,
    }
}

/// For triangles of one plane: whether they share an edge of both polygons and lie on
/// opposite sides of it (then they meet along it only).
fn in_one_plane_across_an_edge(
    a: &Triangle,
    b: &Triangle,
    points: &[V],
    incidence: &Incidence,
) -> bool {
    let shared: Vec<usize> = a
        .corners
        .iter()
        .copied()
        .filter(|v| b.corners.contains(v))
        .collect();
    let [y, z] = shared[..] else {
        return false;
    };
    let third = |t: &Triangle| t.corners.iter().copied().find(|v| !shared.contains(v));
    let (Some(ca), Some(cb)) = (third(a), third(b)) else {
        return false;
    };
    let side = |x: usize| {
        let turn = vector::cross(
            &vector::sub(&points[z], &points[y]),
            &vector::sub(&points[x], &points[y]),
        );
        vector::dot(&turn, &a.normal).sign()
    };
    side(ca).times(side(cb)) == Sign::Negative
        && incidence.has_edge(a.polygon, y, z)
        && incidence.has_edge(b.polygon, y, z)
}

/// The point of `a b` where an affine function with values `fa`, `fb` of opposite signs at
/// its ends vanishes.
fn crossing(a: &V, b: &V, fa: &Q, fb: &Q) -> V {
    vector::add(a, &vector::scale(&vector::sub(b, a), &(fa / &(fa - fb))))
}

/// The distinct points of `points` reduced to the extremes when they are collinear: one
/// point, the two ends of a segment, or (three or more) the corners of a convex polygon.
fn extremes(mut points: Vec<V>) -> Vec<V> {
    points.sort();
    points.dedup();
    if points.len() <= 2 {
        return points;
    }
    let d = vector::sub(&points[1], &points[0]);
    let collinear = points
        .iter()
        .all(|x| vector::is_zero(&vector::cross(&d, &vector::sub(x, &points[0]))));
    if !collinear {
        return points;
    }
    // Sorted lexicographically, collinear points are in order along their line.
    let last = points.len() - 1;
    vec![points[0].clone(), points[last].clone()]
}

/// The intersection of two triangles, exactly: empty, one point, the two ends of a
/// segment, or the corners of a convex polygon of their common plane.
fn intersection(s: &Triangle, t: &Triangle, points: &[V]) -> Vec<V> {
    let corners = |x: &Triangle| x.corners.map(|v| points[v].clone());
    let (cs, ct) = (corners(s), corners(t));
    let height = |x: &Triangle, p: &V| vector::dot(&x.normal, p) - &x.offset;
    let ht = ct.clone().map(|p| height(s, &p));
    if ht.iter().all(Q::is_zero) {
        // One plane: s clipped by the closed half-planes of t's edges.
        let turn = vector::dot(&s.normal, &t.normal).sign();
        let mut polygon: Vec<V> = cs.to_vec();
        for e in 0..3 {
            let (a, b) = (&ct[e], &ct[(e + 1) % 3]);
            let inner = |x: &V| {
                let v = vector::dot(
                    &s.normal,
                    &vector::cross(&vector::sub(b, a), &vector::sub(x, a)),
                );
                if turn == Sign::Negative {
                    -v
                } else {
                    v
                }
            };
            let values: Vec<Q> = polygon.iter().map(inner).collect();
            let mut next = Vec::new();
            for i in 0..polygon.len() {
                let j = (i + 1) % polygon.len();
                if !values[i].is_negative() {
                    next.push(polygon[i].clone());
                }
                if values[i].sign().times(values[j].sign()) == Sign::Negative {
                    next.push(crossing(&polygon[i], &polygon[j], &values[i], &values[j]));
                }
            }
            polygon = next;
        }
        return extremes(polygon);
    }
    // Different planes: each triangle meets the other's plane in a segment of their common
    // line (or a point, or nothing); the intersection is the overlap of the two.
    let hs = cs.clone().map(|p| height(t, &p));
    let section = |c: &[V; 3], h: &[Q; 3]| {
        let mut out = Vec::new();
        for i in 0..3 {
            let j = (i + 1) % 3;
            if h[i].is_zero() {
                out.push(c[i].clone());
            } else if h[i].sign().times(h[j].sign()) == Sign::Negative {
                out.push(crossing(&c[i], &c[j], &h[i], &h[j]));
            }
        }
        extremes(out)
    };
    let (a, b) = (section(&cs, &hs), section(&ct, &ht));
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    // Lexicographic order is the order along the common line (in one direction).
    let lo = if a[0] >= b[0] { &a[0] } else { &b[0] };
    let (ha, hb) = (&a[a.len() - 1], &b[b.len() - 1]);
    let hi = if ha <= hb { ha } else { hb };
    if lo > hi {
        return Vec::new();
    }
    extremes(vec![lo.clone(), hi.clone()])
}

/// Where two polygons may meet: their common vertices, and their common edges with
/// consecutive collinear ones joined (a side cut by straight corners is one piece), each
/// piece's ends in lexicographic order.
struct Shared {
    vertices: BTreeSet<V>,
    pieces: Vec<(V, V)>,
}

impl Shared {
    /// What the polygon `small` (vertex indices) shares with polygon `other`.
    fn of(small: &[usize], other: usize, points: &[V], incidence: &Incidence) -> Shared {
        let vertices = small
            .iter()
            .filter(|&&v| incidence.vertices.contains(&(v, other)))
            .map(|&v| points[v].clone())
            .collect();
        let mut runs: Vec<(usize, usize)> = Vec::new();
        for w in 0..small.len() {
            let (a, b) = (small[w], small[(w + 1) % small.len()]);
            if !incidence.has_edge(other, a, b) {
                continue;
            }
            match runs.last_mut() {
                Some((start, end))
                    if *end == a && on_line(&points[b], &points[*start], &points[a]) =>
                {
                    *end = b
                }
                _ => runs.push((a, b)),
            }
        }
        let pieces = runs
            .into_iter()
            .map(|(a, b)| {
                let (a, b) = (points[a].clone(), points[b].clone());
                if a <= b {
                    (a, b)
                } else {
                    (b, a)
                }
            })
            .collect();
        Shared { vertices, pieces }
    }

    /// Whether the intersection (as from [`intersection`]) lies in the shared vertices and
    /// pieces. Along a line the lexicographic order of points is their order on it.
    fn covers(&self, meet: &[V]) -> bool {
        match meet {
            [] => true,
            [x] => {
                self.vertices.contains(x)
                    || self
                        .pieces
                        .iter()
                        .any(|(a, b)| on_line(x, a, b) && a <= x && x <= b)
            }
            [x, y] => {
                let mut pieces: Vec<&(V, V)> = self
                    .pieces
                    .iter()
                    .filter(|(a, b)| on_line(a, x, y) && on_line(b, x, y))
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
            _ => false,
        }
    }
}

/// Whether `x` lies on the line through `a` and `b` (distinct).
fn on_line(x: &V, a: &V, b: &V) -> bool {
    vector::is_zero(&vector::cross(&vector::sub(b, a), &vector::sub(x, a)))
}

impl Mesh {
    /// Every polygon has distinct vertices, non-zero area, lies in a plane and is simple
    /// (the planner's reader refuses the same polygons).
    pub fn check_polygons(&self) -> Result<(), String> {
        for (k, ids) in self.polygons.iter().enumerate() {
            polygon::check(k, ids, &self.corners(k))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::check::mesh::parse;
    use crate::proof::types::MeshFormat;

    /// The embeddedness verdict on an OFF soup of polygons (not closed: the test does not
    /// need it).
    fn verdict(vertices: &str, polygons: &[&[usize]]) -> Result<(), String> {
        let count = vertices.lines().filter(|l| !l.trim().is_empty()).count();
        let mut text = format!("OFF\n{count} {} 0\n{vertices}\n", polygons.len());
        for p in polygons {
            let ids: Vec<String> = p.iter().map(ToString::to_string).collect();
            text.push_str(&format!("{} {}\n", p.len(), ids.join(" ")));
        }
        let mesh = parse(MeshFormat::Off, text.as_bytes())?;
        mesh.check_polygons()?;
        mesh.embedded()
    }

    /// The triangle (0,0,0) (4,0,0) (0,4,0) is vertex 0 1 2; more points follow.
    const BASE: &str = "0 0 0\n4 0 0\n0 4 0";

    #[test]
    fn shared_vertices_and_edges_are_allowed() {
        let points = format!("{BASE}\n-1 0 3\n0 -1 3\n1 1 5\n2 -3 0\n0 -4 0\n-4 0 0");
        // A vertex, tilted; a vertex, flat beside; an edge, folded; an edge, flat.
        for other in [[0, 3, 4], [0, 7, 8], [1, 0, 5], [1, 0, 6]] {
            assert_eq!(verdict(&points, &[&[0, 1, 2], &other]), Ok(()), "{other:?}");
        }
        // The regular tetrahedron.
        let tetra = "1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1";
        let faces: [&[usize]; 4] = [&[0, 1, 2], &[0, 3, 1], &[0, 2, 3], &[1, 3, 2]];
        assert_eq!(verdict(tetra, &faces), Ok(()));
    }

    #[test]
    fn contacts_elsewhere_are_refused_with_the_polygons_and_the_place() {
        let fails = |points: &str, other: &[usize], needle: &str| {
            let e = verdict(points, &[&[0, 1, 2], other]).unwrap_err();
            assert!(e.starts_with("polygons 0 and 1 "), "{e}");
            assert!(e.contains(needle), "{e}");
            assert!(
                e.ends_with("the mesh is self-intersecting, so its inside is not defined"),
                "{e}"
            );
        };
        // Folded onto the same side of the shared edge.
        fails(
            &format!("{BASE}\n1 1 0"),
            &[1, 0, 3],
            "overlap in their common plane",
        );
        // A shared vertex and one wedge inside the other.
        fails(
            &format!("{BASE}\n2 1 0\n1 2 0"),
            &[0, 3, 4],
            "overlap in their common plane",
        );
        // A shared vertex, crossing along a segment from it.
        fails(
            &format!("{BASE}\n1 1 -1\n1 1 1"),
            &[0, 3, 4],
            "intersect along the segment (0, 0, 0)-(1, 1, 0)",
        );
        // Piercing the interior.
        fails(
            &format!("{BASE}\n1 1 -1\n1 1 1\n7 1 0"),
            &[3, 4, 5],
            "intersect along the segment (1, 1, 0)-(3, 1, 0)",
        );
        // A vertex on the interior, and one on an edge.
        fails(
            &format!("{BASE}\n1 1 0\n5 5 5\n1 5 5"),
            &[3, 4, 5],
            "intersect at (1, 1, 0)",
        );
        fails(
            &format!("{BASE}\n2 0 0\n2 -3 4\n5 -3 4"),
            &[3, 4, 5],
            "intersect at (2, 0, 0)",
        );
        // Coplanar, no shared vertex (a star of David).
        fails(
            &format!("{BASE}\n3 3 0\n-1 1 0\n1 -1 0"),
            &[3, 4, 5],
            "overlap",
        );
        // The same triangle twice.
        fails(BASE, &[0, 2, 1], "overlap in their common plane");
    }

    #[test]
    fn straight_corners_are_allowed_where_the_pieces_are_shared() {
        // The square (0,0) (2,0) (2,2) (0,2) with a straight corner (1,0), above the
        // triangles (0,0) (1,0) (1,-1) and (1,0) (2,0) (1,-1) folded down: the square's fan
        // triangle (0,0) (1,0) ... contains the edge pieces whole or through (1,0).
        let points = "0 0 0\n1 0 0\n2 0 0\n2 2 0\n0 2 0\n1 -1 -1";
        let square: &[usize] = &[0, 1, 2, 3, 4];
        assert_eq!(verdict(points, &[square, &[1, 0, 5], &[2, 1, 5]]), Ok(()));
        // Without the straight corner the square's edge passes through the other
        // polygons' vertex (1, 0, 0): a T-junction, refused.
        let e = verdict(points, &[&[0, 2, 3, 4], &[1, 0, 5]]).unwrap_err();
        assert!(
            e.starts_with("polygons 0 and 1 intersect along the segment (0, 0, 0)-(1, 0, 0)"),
            "{e}"
        );
    }

    #[test]
    fn huge_and_tiny_coordinates_are_exact() {
        for k in [
            "1000000000000000000000000000000",
            "1/1000000000000000000000000000000",
        ] {
            let k: crate::num::Q = k.parse().unwrap();
            let scale = |text: &str| -> String {
                let line = |l: &str| -> String {
                    let c: Vec<String> = l
                        .split(' ')
                        .map(|c| (c.parse::<crate::num::Q>().unwrap() * &k).to_string())
                        .collect();
                    c.join(" ")
                };
                text.lines().map(line).collect::<Vec<_>>().join("\n")
            };
            let apart = scale(&format!("{BASE}\n0 0 1\n4 0 1\n0 4 1"));
            assert_eq!(verdict(&apart, &[&[0, 1, 2], &[3, 4, 5]]), Ok(()));
            let touching = scale(&format!("{BASE}\n1 1 0\n5 5 5\n1 5 5"));
            let e = verdict(&touching, &[&[0, 1, 2], &[3, 4, 5]]).unwrap_err();
            assert!(e.contains("intersect at ("), "{e}");
        }
    }
}
