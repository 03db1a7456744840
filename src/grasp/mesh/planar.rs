//! Exact 2-D predicates for polygons lying in a plane of R^3, by projection along the
//! plane's dominant normal axis (orientation preserved).

use crate::linalg::Vec3;
use crate::num::{Sign, Q};

/// Projection of a plane with normal `n` onto two coordinate axes, chosen so that
/// counter-clockwise about `n` in 3-D is counter-clockwise in 2-D.
#[derive(Clone, Copy, Debug)]
pub struct Projection {
    first: usize,
    second: usize,
}

impl Projection {
    /// The projection for a plane with non-zero normal `n`.
    pub fn along(n: &Vec3) -> Projection {
        let mut drop = 0;
        for k in 1..3 {
            if n.0[k].abs() > n.0[drop].abs() {
                drop = k;
            }
        }
        let (i, j) = ((drop + 1) % 3, (drop + 2) % 3);
        if n.0[drop].is_negative() {
            Projection {
                first: j,
                second: i,
            }
        } else {
            Projection {
                first: i,
                second: j,
            }
        }
    }

    /// The 2-D image of `p`.
    pub fn apply(&self, p: &Vec3) -> [Q; 2] {
        [p.0[self.first].clone(), p.0[self.second].clone()]
    }
}

/// The orientation of the triangle `a b c`: positive when counter-clockwise.
pub fn orient(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> Sign {
    let d = (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0]);
    d.sign()
}

/// Whether `p`, known collinear with `a b`, lies on the closed segment `a b`.
fn on_segment(a: &[Q; 2], b: &[Q; 2], p: &[Q; 2]) -> bool {
    (0..2).all(|k| {
        let (lo, hi) = if a[k] <= b[k] {
            (&a[k], &b[k])
        } else {
            (&b[k], &a[k])
        };
        lo <= &p[k] && &p[k] <= hi
    })
}

/// Whether the closed segments `a b` and `c d` meet.
pub fn segments_meet(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2], d: &[Q; 2]) -> bool {
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    if o1.times(o2) == Sign::Negative && o3.times(o4) == Sign::Negative {
        return true;
    }
    (o1 == Sign::Zero && on_segment(a, b, c))
        || (o2 == Sign::Zero && on_segment(a, b, d))
        || (o3 == Sign::Zero && on_segment(c, d, a))
        || (o4 == Sign::Zero && on_segment(c, d, b))
}

/// Whether `p` lies in the closed counter-clockwise triangle `a b c`.
pub fn in_closed_triangle(p: &[Q; 2], a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> bool {
    orient(a, b, p) != Sign::Negative
        && orient(b, c, p) != Sign::Negative
        && orient(c, a, p) != Sign::Negative
}

/// Whether the closed polygon (2-D points in order) bounds a convex region of positive area,
/// counter-clockwise: every corner turns left or goes straight on (never right, never back),
/// some corner turns, and the edge directions go round exactly once. Linear in the points.
///
/// The last condition is counted exactly: each edge direction lies in the upper half-turn
/// `[0, pi)` (y > 0, or y = 0 and x > 0) or in the lower one; a turn, being less than a
/// half-turn, passes the direction `0` exactly when it goes from a lower to an upper
/// direction, so the number of such corners is the number of revolutions. A closed polygon
/// whose direction turns one way by one revolution in all is convex and simple.
pub fn is_convex(points: &[[Q; 2]]) -> bool {
    let n = points.len();
    if n < 3 {
        return false;
    }
    let edge = |k: usize| {
        let (a, b) = (&points[k], &points[(k + 1) % n]);
        [&b[0] - &a[0], &b[1] - &a[1]]
    };
    let upper = |e: &[Q; 2]| e[1].is_positive() || (e[1].is_zero() && e[0].is_positive());
    let mut some_turn = false;
    let mut revolutions = 0;
    let mut previous = edge(n - 1);
    for k in 0..n {
        let current = edge(k);
        let cross = &previous[0] * &current[1] - &previous[1] * &current[0];
        match cross.sign() {
            Sign::Negative => return false,
            Sign::Positive => some_turn = true,
            Sign::Zero => {
                let forward = &previous[0] * &current[0] + &previous[1] * &current[1];
                if !forward.is_positive() {
                    return false;
                }
            }
        }
        if !upper(&previous) && upper(&current) {
            revolutions += 1;
        }
        previous = current;
    }
    some_turn && revolutions == 1
}

/// Whether the closed polygon (2-D points in order) is simple: no two non-adjacent edges
/// meet and no two adjacent edges fold back onto each other. Linear for a convex polygon
/// ([`is_convex`], either orientation), quadratic otherwise.
pub fn is_simple(points: &[[Q; 2]]) -> bool {
    let n = points.len();
    if n < 3 {
        return false;
    }
    if is_convex(points) {
        return true;
    }
    let reversed: Vec<[Q; 2]> = points.iter().rev().cloned().collect();
    if is_convex(&reversed) {
        return true;
    }
    for i in 0..n {
        let (a, b) = (&points[i], &points[(i + 1) % n]);
        // Adjacent edge (b, c): they share b; they must not overlap beyond it.
        let c = &points[(i + 2) % n];
        if orient(a, b, c) == Sign::Zero && (on_segment(a, b, c) || on_segment(b, c, a)) {
            return false;
        }
        for j in (i + 2)..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (c, d) = (&points[j], &points[(j + 1) % n]);
            if segments_meet(a, b, c, d) {
                return false;
            }
        }
    }
    true
}

/// Ear-clipping triangulation of a simple counter-clockwise polygon; `None` if no ear is
/// found (the polygon is not simple).
pub fn triangulate(
    vertices: &[Vec3],
    polygon: &[usize],
    proj: &Projection,
) -> Option<Vec<[usize; 3]>> {
    let mut rest: Vec<usize> = polygon.to_vec();
    let mut triangles = Vec::with_capacity(polygon.len().saturating_sub(2));
    let point = |i: usize| proj.apply(&vertices[i]);
    while rest.len() > 3 {
        let n = rest.len();
        let ear = (0..n).find(|&i| {
            let (p, c, q) = (rest[(i + n - 1) % n], rest[i], rest[(i + 1) % n]);
            let (pp, cc, qq) = (point(p), point(c), point(q));
            orient(&pp, &cc, &qq) == Sign::Positive
                && rest
                    .iter()
                    .filter(|&&w| w != p && w != c && w != q)
                    .all(|&w| !in_closed_triangle(&point(w), &pp, &cc, &qq))
        })?;
        let n = rest.len();
        triangles.push([rest[(ear + n - 1) % n], rest[ear], rest[(ear + 1) % n]]);
        rest.remove(ear);
    }
    let [a, b, c] = [rest[0], rest[1], rest[2]];
    if orient(&point(a), &point(b), &point(c)) != Sign::Positive {
        return None;
    }
    triangles.push([a, b, c]);
    Some(triangles)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> [Q; 2] {
        [Q::from_int(x), Q::from_int(y)]
    }

    #[test]
    fn simple_and_self_crossing_polygons() {
        assert!(is_simple(&[p(0, 0), p(2, 0), p(2, 2), p(0, 2)]));
        assert!(is_simple(&[p(0, 0), p(1, 0), p(2, 0), p(2, 2), p(0, 2)]));
        assert!(!is_simple(&[p(0, 0), p(2, 2), p(2, 0), p(0, 2)]));
        assert!(!is_simple(&[p(0, 0), p(2, 0), p(1, 0), p(1, 1)]));
        // L shape is simple.
        assert!(is_simple(&[
            p(0, 0),
            p(2, 0),
            p(2, 1),
            p(1, 1),
            p(1, 2),
            p(0, 2)
        ]));
    }

    /// Convex as the old test had it: every point on the inner side of, or on, every edge,
    /// some point strictly inside, no edge of length zero; and simple.
    fn convex_by_all_pairs(points: &[[Q; 2]]) -> bool {
        let n = points.len();
        let mut some_turn = false;
        for i in 0..n {
            let (a, b) = (&points[i], &points[(i + 1) % n]);
            if a == b {
                return false;
            }
            for w in points {
                match orient(a, b, w) {
                    Sign::Negative => return false,
                    Sign::Positive => some_turn = true,
                    Sign::Zero => {}
                }
            }
        }
        some_turn && is_simple_by_all_pairs(points)
    }

    /// Simple by all pairs of edges (the quadratic test `is_simple` falls back to).
    fn is_simple_by_all_pairs(points: &[[Q; 2]]) -> bool {
        let n = points.len();
        (0..n).all(|i| {
            let (a, b) = (&points[i], &points[(i + 1) % n]);
            let c = &points[(i + 2) % n];
            !(orient(a, b, c) == Sign::Zero && (on_segment(a, b, c) || on_segment(b, c, a)))
                && ((i + 2)..n).all(|j| {
                    (i == 0 && j == n - 1) || !segments_meet(a, b, &points[j], &points[(j + 1) % n])
                })
        })
    }

    #[test]
    fn convexity_in_linear_time_agrees_with_all_pairs() {
        let square = [p(0, 0), p(2, 0), p(2, 2), p(0, 2)];
        assert!(is_convex(&square));
        // Straight-on corners are allowed, turning back is not.
        assert!(is_convex(&[p(0, 0), p(1, 0), p(2, 0), p(2, 2), p(0, 2)]));
        assert!(!is_convex(&[p(0, 0), p(2, 0), p(1, 0), p(1, 1)]));
        // Clockwise, reflex, collinear, repeated.
        assert!(!is_convex(&[p(0, 0), p(0, 2), p(2, 2), p(2, 0)]));
        assert!(!is_convex(&[p(0, 0), p(2, 0), p(1, 1), p(2, 2), p(0, 2)]));
        assert!(!is_convex(&[p(0, 0), p(1, 0), p(2, 0)]));
        assert!(!is_convex(&[p(0, 0), p(1, 0), p(1, 0), p(1, 1)]));
        // A pentagram turns left at every corner but goes round twice.
        let star = [p(0, 10), p(-6, -8), p(10, 3), p(-10, 3), p(6, -8)];
        assert!(!is_convex(&star));
        // The decagon's points in the order 0, 3, 6, 9, 2, ... go round three times.
        let deca = [
            p(10, 0),
            p(8, 6),
            p(3, 10),
            p(-3, 10),
            p(-8, 6),
            p(-10, 0),
            p(-8, -6),
            p(-3, -10),
            p(3, -10),
            p(8, -6),
        ];
        let thrice: Vec<[Q; 2]> = (0..10).map(|k| deca[(3 * k) % 10].clone()).collect();
        assert!(!is_convex(&thrice));
        assert!(is_convex(&deca));
        // Every cyclic order of up to 6 of a few lattice points: the tests agree.
        let pool = [
            p(0, 0),
            p(3, 0),
            p(4, 2),
            p(2, 4),
            p(0, 3),
            p(2, 1),
            p(1, 0),
        ];
        let mut count = 0;
        for mask in 1u32..(1 << pool.len()) {
            let chosen: Vec<[Q; 2]> = (0..pool.len())
                .filter(|i| mask & (1 << i) != 0)
                .map(|i| pool[i].clone())
                .collect();
            if chosen.len() < 3 || chosen.len() > 6 {
                continue;
            }
            for_each_cycle(&chosen, &mut |cycle| {
                count += 1;
                assert_eq!(is_convex(cycle), convex_by_all_pairs(cycle), "{cycle:?}");
                assert_eq!(is_simple(cycle), is_simple_by_all_pairs(cycle), "{cycle:?}");
            });
        }
        assert!(count > 1000, "{count}");
    }

    /// Calls `f` on every cyclic order of `points` that starts with the first point.
    fn for_each_cycle(points: &[[Q; 2]], f: &mut dyn FnMut(&[[Q; 2]])) {
        fn go(prefix: &mut Vec<[Q; 2]>, rest: &mut Vec<[Q; 2]>, f: &mut dyn FnMut(&[[Q; 2]])) {
            if rest.is_empty() {
                f(prefix);
                return;
            }
            for i in 0..rest.len() {
                let next = rest.remove(i);
                prefix.push(next.clone());
                go(prefix, rest, f);
                prefix.pop();
                rest.insert(i, next);
            }
        }
        let mut prefix = vec![points[0].clone()];
        let mut rest = points[1..].to_vec();
        go(&mut prefix, &mut rest, f);
    }

    #[test]
    fn projection_keeps_orientation() {
        let down = Vec3::from_ints(0, 0, -1);
        let proj = Projection::along(&down);
        // Clockwise seen from +z is counter-clockwise about -z.
        let a = proj.apply(&Vec3::from_ints(0, 0, 0));
        let b = proj.apply(&Vec3::from_ints(0, 1, 0));
        let c = proj.apply(&Vec3::from_ints(1, 0, 0));
        assert_eq!(orient(&a, &b, &c), Sign::Positive);
    }
}
