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

/// Whether the closed polygon (2-D points in order) is simple: no two non-adjacent edges
/// meet and no two adjacent edges fold back onto each other.
pub fn is_simple(points: &[[Q; 2]]) -> bool {
    let n = points.len();
    if n < 3 {
        return false;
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
