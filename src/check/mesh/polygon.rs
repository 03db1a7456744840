//! One polygon of the object file, as the checker needs it: distinct corners, non-zero area,
//! planar, simple (the planner's reader refuses the same), and its triangles.

use super::super::vector::{self, V};
use crate::num::Q;

/// A point of the polygon's plane in 2-D, by dropping the coordinate of the normal's
/// largest component; counter-clockwise about `n` stays counter-clockwise.
pub fn projector(n: &V) -> impl Fn(&V) -> [Q; 2] {
    let k = (0..3).max_by_key(|&k| n[k].abs()).unwrap_or(2);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let (i, j) = if n[k].is_negative() { (j, i) } else { (i, j) };
    move |p: &V| [p[i].clone(), p[j].clone()]
}

/// Twice the signed area of the 2-D triangle `a b c`: positive when counter-clockwise.
pub fn turn(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> Q {
    &(&b[0] - &a[0]) * &(&c[1] - &a[1]) - &(&b[1] - &a[1]) * &(&c[0] - &a[0])
}

/// Polygon `k` (`ids` its vertex indices, `corners` their points): refused if a vertex
/// appears twice, if its area is zero, if a corner is off the plane of the first corner
/// with its Newell normal, or if its boundary crosses itself. Returns the normal.
pub fn check(k: usize, ids: &[usize], corners: &[&V]) -> Result<V, String> {
    let mut sorted: Vec<(usize, &V)> = ids.iter().copied().zip(corners.iter().copied()).collect();
    sorted.sort_unstable_by_key(|&(id, _)| id);
    if let Some(pair) = sorted.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(format!(
            "polygon {k}: vertex {} appears twice",
            vector::show(pair[0].1)
        ));
    }
    let n = super::area_vector(corners);
    if vector::is_zero(&n) {
        return Err(format!("polygon {k} has zero area"));
    }
    if let Some(off) = corners
        .iter()
        .find(|c| !vector::dot(&vector::sub(c, corners[0]), &n).is_zero())
    {
        return Err(format!(
            "polygon {k} is not planar: vertex {} is off the plane of its first corner",
            vector::show(off)
        ));
    }
    let project = projector(&n);
    let points: Vec<[Q; 2]> = corners.iter().map(|c| project(c)).collect();
    if !is_simple(&points) {
        return Err(format!("polygon {k}: its boundary crosses itself"));
    }
    Ok(n)
}

/// Whether the 2-D polygon is convex and counter-clockwise: every corner turns left or
/// goes straight on, and the edge directions go round once (counted where a direction in
/// the lower half-turn is followed by one in the upper half-turn).
pub fn is_convex(points: &[[Q; 2]]) -> bool {
    let n = points.len();
    let edge = |k: usize| {
        let (a, b) = (&points[k % n], &points[(k + 1) % n]);
        [&b[0] - &a[0], &b[1] - &a[1]]
    };
    let upper = |e: &[Q; 2]| e[1].is_positive() || (e[1].is_zero() && e[0].is_positive());
    let mut revolutions = 0;
    for k in 0..n {
        let (e, f) = (edge(k + n - 1), edge(k));
        let cross = &e[0] * &f[1] - &e[1] * &f[0];
        if cross.is_negative()
            || (cross.is_zero() && !(&e[0] * &f[0] + &e[1] * &f[1]).is_positive())
        {
            return false;
        }
        if !upper(&e) && upper(&f) {
            revolutions += 1;
        }
    }
    revolutions == 1
}

/// Whether the closed 2-D segments `a b` and `c d` meet.
pub fn segments_meet(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2], d: &[Q; 2]) -> bool {
    let within = |p: &[Q; 2], q: &[Q; 2], x: &[Q; 2]| {
        (0..2).all(|i| (p[i] <= x[i] && x[i] <= q[i]) || (q[i] <= x[i] && x[i] <= p[i]))
    };
    let (o1, o2) = (turn(a, b, c).sign(), turn(a, b, d).sign());
    let (o3, o4) = (turn(c, d, a).sign(), turn(c, d, b).sign());
    let zero = crate::num::Sign::Zero;
    (o1 != zero && o2 != zero && o1 != o2 && o3 != zero && o4 != zero && o3 != o4)
        || (o1 == zero && within(a, b, c))
        || (o2 == zero && within(a, b, d))
        || (o3 == zero && within(c, d, a))
        || (o4 == zero && within(c, d, b))
}

/// Whether the 2-D polygon is simple: convex, or no two edges meet except adjacent ones at
/// their common corner.
pub fn is_simple(points: &[[Q; 2]]) -> bool {
    let n = points.len();
    if is_convex(points) {
        return true;
    }
    (0..n).all(|i| {
        let (a, b, c) = (&points[i], &points[(i + 1) % n], &points[(i + 2) % n]);
        // Adjacent edges a-b and b-c must not fold onto each other.
        let folds = turn(a, b, c).is_zero() && {
            let d = [&b[0] - &a[0], &b[1] - &a[1]];
            let e = [&c[0] - &b[0], &c[1] - &b[1]];
            !(&d[0] * &e[0] + &d[1] * &e[1]).is_positive()
        };
        !folds
            && ((i + 2)..n).all(|j| {
                (i == 0 && j == n - 1) || !segments_meet(a, b, &points[j], &points[(j + 1) % n])
            })
    })
}

/// Whether `x` lies in the closed counter-clockwise triangle `a b c`.
fn in_triangle(x: &[Q; 2], a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> bool {
    !turn(a, b, x).is_negative() && !turn(b, c, x).is_negative() && !turn(c, a, x).is_negative()
}

/// Triangles of a simple counter-clockwise 2-D polygon (indices into `points`), none of
/// zero area, covering it: a balanced fan when it is convex (the chains `lo..hi` halved,
/// so that no triangle is long and thin unless the polygon is), ear clipping otherwise. If
/// ear clipping finds no ear (it always does for a simple polygon) the plain fan, which
/// covers the polygon and more, is used.
pub fn triangles(points: &[[Q; 2]]) -> Vec<[usize; 3]> {
    let n = points.len();
    let proper = |t: &[usize; 3]| turn(&points[t[0]], &points[t[1]], &points[t[2]]).is_positive();
    let mut out = Vec::new();
    if is_convex(points) {
        let mut chains = vec![(0, n - 1)];
        while let Some((lo, hi)) = chains.pop() {
            if hi - lo >= 2 {
                let mid = (lo + hi) / 2;
                out.push([lo, mid, hi]);
                chains.push((lo, mid));
                chains.push((mid, hi));
            }
        }
    } else {
        let mut rest: Vec<usize> = (0..n).collect();
        while rest.len() > 3 {
            let m = rest.len();
            let ear = (0..m).find(|&i| {
                let t = [rest[(i + m - 1) % m], rest[i], rest[(i + 1) % m]];
                let [a, b, c] = t.map(|v| &points[v]);
                turn(a, b, c).is_positive()
                    && rest
                        .iter()
                        .all(|v| t.contains(v) || !in_triangle(&points[*v], a, b, c))
            });
            let Some(i) = ear else {
                let fan = (1..n - 1).map(|w| [0, w, w + 1]);
                return fan.filter(proper).collect();
            };
            out.push([rest[(i + m - 1) % m], rest[i], rest[(i + 1) % m]]);
            rest.remove(i);
        }
        out.push([rest[0], rest[1], rest[2]]);
    }
    out.retain(proper);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64) -> [Q; 2] {
        [Q::from_int(x), Q::from_int(y)]
    }

    fn v(x: i64, y: i64, z: i64) -> V {
        [Q::from_int(x), Q::from_int(y), Q::from_int(z)]
    }

    #[test]
    fn improper_polygons_are_refused_as_the_planner_refuses_them() {
        let check_points = |points: &[V], ids: &[usize]| {
            let corners: Vec<&V> = ids.iter().map(|&i| &points[i]).collect();
            check(7, ids, &corners)
        };
        let square = [v(0, 0, 0), v(2, 0, 0), v(2, 2, 0), v(0, 2, 0), v(1, 1, 1)];
        assert!(check_points(&square, &[0, 1, 2, 3]).is_ok());
        assert_eq!(
            check_points(&square, &[0, 1, 0, 2]).unwrap_err(),
            "polygon 7: vertex (0, 0, 0) appears twice"
        );
        let line = [v(0, 0, 0), v(1, 1, 1), v(2, 2, 2)];
        assert_eq!(
            check_points(&line, &[0, 1, 2]).unwrap_err(),
            "polygon 7 has zero area"
        );
        assert_eq!(
            check_points(&square, &[0, 1, 2, 4]).unwrap_err(),
            "polygon 7 is not planar: vertex (2, 0, 0) is off the plane of its first corner"
        );
        // A bowtie: its Newell normal is zero (the halves cancel); and a crossed pentagon.
        assert!(check_points(&square, &[0, 2, 1, 3]).is_err());
        let crossed = [v(0, 0, 0), v(4, 0, 0), v(4, 4, 0), v(2, -2, 0), v(0, 4, 0)];
        assert_eq!(
            check_points(&crossed, &[0, 1, 2, 3, 4]).unwrap_err(),
            "polygon 7: its boundary crosses itself"
        );
    }

    #[test]
    fn convex_polygons_become_balanced_fans_and_others_are_ear_clipped() {
        // A convex 9-gon with a straight corner: 7 triangles, the collinear one dropped.
        let mut convex = vec![p(0, 0), p(1, 0), p(2, 0)];
        convex.extend([p(4, 1), p(5, 3), p(4, 5), p(2, 6), p(0, 5), p(-1, 2)]);
        assert!(is_convex(&convex) && is_simple(&convex));
        let t = triangles(&convex);
        assert_eq!(t.len(), 6);
        assert_eq!(t[0], [0, 4, 8]);
        let area = |t: &[[usize; 3]], points: &[[Q; 2]]| -> Q {
            t.iter()
                .map(|&[a, b, c]| turn(&points[a], &points[b], &points[c]))
                .sum()
        };
        let whole = |points: &[[Q; 2]]| -> Q {
            (1..points.len() - 1)
                .map(|w| turn(&points[0], &points[w], &points[w + 1]))
                .sum()
        };
        assert_eq!(area(&t, &convex), whole(&convex));
        // The L, not convex: four triangles of the L's area.
        let l = [p(0, 0), p(2, 0), p(2, 1), p(1, 1), p(1, 2), p(0, 2)];
        assert!(!is_convex(&l) && is_simple(&l));
        let t = triangles(&l);
        assert_eq!(t.len(), 4);
        assert_eq!(area(&t, &l), whole(&l));
        assert!(t
            .iter()
            .all(|&[a, b, c]| turn(&l[a], &l[b], &l[c]).is_positive()));
    }
}
