//! A float Ferrari-Canny epsilon, the kind of computation the exact `quality` module is an
//! oracle for: the L1 hull of wrenches in `f64`, by brute force over every six points (a
//! hyperplane through them that has every point within `1e-9` below it is a facet). It is
//! exponential in the number of points and meant for the small grasps of tests and benches.

/// The wrench-space dimension.
const DIM: usize = 6;

/// Slack allowed when testing that every point lies below a hyperplane.
const SIDE_TOLERANCE: f64 = 1e-9;

/// Pivots below this are taken as singular.
const PIVOT_TOLERANCE: f64 = 1e-12;

/// The float epsilon of the hull of `points` (the origin assumed inside): the smallest
/// `1 / |a|` over hyperplanes `a . w = 1` through six points with every point within the
/// tolerance below. Infinity if none is found.
pub fn epsilon_l1_brute_force(points: &[[f64; DIM]]) -> f64 {
    let n = points.len();
    if n < DIM {
        return f64::INFINITY;
    }
    let mut best = f64::INFINITY;
    let mut subset: Vec<usize> = (0..DIM).collect();
    loop {
        if let Some(a) = hyperplane_through(points, &subset) {
            let below = points
                .iter()
                .all(|p| p.iter().zip(&a).map(|(x, y)| x * y).sum::<f64>() <= 1.0 + SIDE_TOLERANCE);
            if below {
                let norm = a.iter().map(|x| x * x).sum::<f64>().sqrt();
                best = best.min(1.0 / norm);
            }
        }
        if !next_subset(&mut subset, n) {
            return best;
        }
    }
}

/// `a` with `a . p_j = 1` for the six points of `subset`, by Gauss-Jordan with partial
/// pivoting; `None` if they are (nearly) dependent.
fn hyperplane_through(points: &[[f64; DIM]], subset: &[usize]) -> Option<[f64; DIM]> {
    let mut m: Vec<[f64; DIM + 1]> = subset
        .iter()
        .map(|&j| {
            let mut row = [1.0; DIM + 1];
            row[..DIM].copy_from_slice(&points[j]);
            row
        })
        .collect();
    for c in 0..DIM {
        let pivot = (c..DIM).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))?;
        if m[pivot][c].abs() < PIVOT_TOLERANCE {
            return None;
        }
        m.swap(c, pivot);
        let pivot_row = m[c];
        for (r, row) in m.iter_mut().enumerate() {
            if r != c {
                let f = row[c] / pivot_row[c];
                for (x, p) in row.iter_mut().zip(&pivot_row).skip(c) {
                    *x -= f * p;
                }
            }
        }
    }
    Some(std::array::from_fn(|c| m[c][DIM] / m[c][c]))
}

/// The next `k`-subset of `0..n` in lexicographic order; `false` after the last.
fn next_subset(subset: &mut [usize], n: usize) -> bool {
    let k = subset.len();
    let mut i = k;
    while i > 0 {
        i -= 1;
        if subset[i] < n - k + i {
            subset[i] += 1;
            for j in i + 1..k {
                subset[j] = subset[j - 1] + 1;
            }
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cross_polytope_is_at_one_over_root_six() {
        let mut points = Vec::new();
        for i in 0..DIM {
            for s in [1.0, -1.0] {
                let mut p = [0.0; DIM];
                p[i] = s;
                points.push(p);
            }
        }
        let e = epsilon_l1_brute_force(&points);
        assert!((e - 1.0 / 6f64.sqrt()).abs() < 1e-12);
    }
}
