//! `--top K` as a best-first search: quadruples taken in decreasing order of an upper bound
//! of their best objective, stopping once the K-th best certified value exceeds every bound
//! left, so the result is the first K of a full run.
//!
//! The bound. A region's value is `w_u u - w_v v` with `v >= 0` (an L-infinity distance) and
//! `u` at most every side of the four contact rectangles in object lengths (the LP's side
//! rows use axis lengths below the true ones, and the reported box is a sub-box of the LP's).
//! Each rectangle lies in its convex face (its corners satisfy the face's constraints), so it
//! holds a square of side `u`, hence a disk of radius `u / 2`, and `u / 2` is at most the
//! face's inradius `r`. A convex polygon is the union of the triangles from its incentre to
//! its edges, of heights at least `r`, so its area `A >= r P / 2` (`P` the perimeter). So
//! `u <= 2 r <= 4 A / P`, and the value is at most `w_u 4 A / P` (`w_u >= 0`) for each of the
//! four faces. The bound of a face is computed in exact arithmetic from above: `A` from
//! `sqrt(A^2)` rounded up (`x / sqrt_below(x) >= sqrt(x)`), `P` from the edge lengths rounded
//! down. It depends on the faces only, so it holds for centred, shrunk and tilted pyramids.
//!
//! The order. Faces are sorted by bound (largest first, then index); level `t` holds the
//! quadruples whose weakest face is the `t`-th, all bounded by `w_u bound(t)`. Levels are
//! planned in order (with the candidate filter when it is sound), and the search stops after
//! a level when the K-th best kept value is strictly above `w_u bound(t + 1)`: every
//! quadruple not planned has value at most that, so it ranks after the K-th (ties cannot
//! reorder, as the inequality is strict).

use super::candidates::{Directions, TripleTable};
use super::driver::{run_list, RunError, RunOutput, RunSettings};
use super::pipeline::{PlanError, QuadrupleOutput};
use super::quadruples::{quadruple_count, quadruple_index};
use super::record::PatternOutcome;
use crate::grasp::{Face, Object};
use crate::num::{sqrt_below, Q};
use crate::regions::ranking::Selection;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::time::Instant;

/// Relative precision of the square roots in the face bounds.
const BOUND_PRECISION: u64 = 1 << 20;

/// At least this many quadruples are planned between two checks of the stopping rule.
const BATCH: usize = 32;

/// What the best-first search did, for the result.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BestFirstSummary {
    pub top: usize,
    /// Quadruples in the levels searched (the filter's rejections included).
    pub searched: u64,
    /// Quadruples never visited because their bound is below the K-th best value.
    pub skipped_by_bound: u64,
    /// The bound of the first level not searched, in object lengths times w_u (none when
    /// every level was searched).
    #[serde(with = "super::record::q_option")]
    pub next_bound: Option<Q>,
}

/// An upper bound of the side `u` of any square in convex face `face`, in object lengths:
/// `4 A / P` from above (module comment); `None` for a degenerate face.
pub fn face_bound(face: &Face) -> Option<Q> {
    let n = face.corners.len();
    if n < 3 {
        return None;
    }
    let mut cross = crate::linalg::Vec3::zero();
    let mut perimeter = Q::zero();
    for i in 0..n {
        let (p, q) = (&face.corners[i], &face.corners[(i + 1) % n]);
        cross = cross.add(&p.cross(q));
        perimeter = &perimeter + &sqrt_below(&q.sub(p).norm_squared(), BOUND_PRECISION);
    }
    // 2 A = |sum p_i x p_(i+1)|, so A^2 = |cross|^2 / 4.
    let area_squared = &cross.norm_squared() / &Q::from_int(4);
    let root = sqrt_below(&area_squared, BOUND_PRECISION);
    if !root.is_positive() || !perimeter.is_positive() {
        return None;
    }
    let area_above = &area_squared / &root;
    Some(&(&Q::from_int(4) * &area_above) / &perimeter)
}

/// The K-th best value among the regions of `records` that `selection` keeps (its
/// `min_side`), if there are K.
fn kth_value(
    records: &BTreeMap<u64, super::record::QuadrupleRecord>,
    selection: &Selection,
    k: usize,
) -> Option<Q> {
    let mut values: Vec<&Q> = records
        .values()
        .flat_map(|r| r.patterns.iter())
        .filter_map(|p| match &p.outcome {
            PatternOutcome::Region(region)
                if selection
                    .min_side
                    .as_ref()
                    .is_none_or(|min| &region.u >= min) =>
            {
                Some(&region.optimum)
            }
            _ => None,
        })
        .collect();
    if k == 0 || values.len() < k {
        return None;
    }
    values.sort_unstable_by(|a, b| b.cmp(a));
    Some(values[k - 1].clone())
}

/// Plans the best `k` regions of `object` best first: levels of decreasing bound, each
/// through `filter` when given (the candidate filter, sound for the plan's options), until
/// the stopping rule of the module comment holds.
pub fn run_best_first<F>(
    object: &Object,
    wu: &Q,
    filter: Option<&Directions>,
    selection: &Selection,
    k: usize,
    settings: &RunSettings<'_>,
    plan_one: F,
) -> Result<(RunOutput, BestFirstSummary), RunError>
where
    F: Fn(u64, [usize; 4]) -> Result<QuadrupleOutput, PlanError> + Sync,
{
    let started = Instant::now();
    let n = object.faces.len();
    let bounds: Vec<Option<Q>> = object.faces.iter().map(face_bound).collect();
    let mut order: Vec<usize> = (0..n).collect();
    // Largest bound first; an unbounded face (None) before all.
    order.sort_by(|&x, &y| match (&bounds[x], &bounds[y]) {
        (None, None) => x.cmp(&y),
        (None, Some(_)) => std::cmp::Ordering::Less,
        (Some(_), None) => std::cmp::Ordering::Greater,
        (Some(a), Some(b)) => b.cmp(a).then(x.cmp(&y)),
    });
    let level_bound = |t: usize| bounds[order[t]].as_ref().map(|b| wu * b);
    let mut table = filter.map(TripleTable::new);
    let mut output = RunOutput {
        records: BTreeMap::new(),
        stats: BTreeMap::new(),
        resumed: 0,
        elapsed: Default::default(),
        interrupted: None,
    };
    let mut batch: Vec<(u64, [usize; 4])> = Vec::new();
    let mut searched: u64 = 0;
    let mut next_bound = None;
    for t in 0..n {
        let level: Vec<[usize; 4]> = match table.as_mut() {
            Some(table) => table.add(order[t]),
            None => level_quadruples(&order, t),
        };
        // C(t, 3): the quadruples whose weakest face is position t.
        let t3 = t as u64;
        searched += if t < 3 {
            0
        } else {
            t3 * (t3 - 1) * (t3 - 2) / 6
        };
        for q in level {
            let index = quadruple_index(&q, n).unwrap_or(0) as u64;
            batch.push((index, q));
        }
        // Plan the pending quadruples when there are enough of them, at the last level,
        // or where the bound drops (only there can the search stop).
        let drops = t + 1 < n && level_bound(t + 1) != level_bound(t);
        if batch.len() >= BATCH || t + 1 == n || (drops && !batch.is_empty()) {
            let todo = std::mem::take(&mut batch);
            let count = todo.len() as u64;
            let part = run_list(todo.into_iter(), count, settings, &plan_one)?;
            output.records.extend(part.records);
            output.stats.extend(part.stats);
            output.resumed += part.resumed;
            if part.interrupted.is_some() {
                output.interrupted = part.interrupted;
                break;
            }
        }
        if batch.is_empty() && t + 1 < n {
            if let (Some(kth), Some(bound)) =
                (kth_value(&output.records, selection, k), level_bound(t + 1))
            {
                if kth > bound {
                    next_bound = Some(bound);
                    break;
                }
            }
        }
    }
    let total = quadruple_count(n).unwrap_or(0) as u64;
    output.elapsed = started.elapsed();
    Ok((
        output,
        BestFirstSummary {
            top: k,
            searched,
            skipped_by_bound: total - searched,
            next_bound,
        },
    ))
}

/// The quadruples whose last position in `order` is `t`, as faces (increasing).
fn level_quadruples(order: &[usize], t: usize) -> Vec<[usize; 4]> {
    let mut out = Vec::new();
    for a in 0..t {
        for b in a + 1..t {
            for c in b + 1..t {
                let mut q = [order[a], order[b], order[c], order[t]];
                q.sort_unstable();
                out.push(q);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bound_of_a_unit_square_is_at_least_its_side() {
        // A unit square: 4 A / P = 4 / 4 = 1, and the largest square in it has side 1.
        let cube = crate::grasp::faces::load_object(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/corpus/objects/cube.off"
        )))
        .unwrap();
        for face in &cube.faces {
            let bound = face_bound(face).unwrap();
            let side_squared = face.corners[1].sub(&face.corners[0]).norm_squared();
            // bound >= side (compare squares) and within 1e-5 of it.
            assert!(&bound * &bound >= side_squared, "{bound}");
            assert!(&bound * &bound <= &side_squared * &Q::new(100_001, 100_000).unwrap());
        }
    }

    #[test]
    fn levels_cover_every_quadruple_once() {
        let order = vec![4, 0, 5, 2, 1, 3];
        let mut all: Vec<[usize; 4]> = (0..6).flat_map(|t| level_quadruples(&order, t)).collect();
        all.sort_unstable();
        assert_eq!(all, crate::plan::quadruples(6).collect::<Vec<_>>());
    }
}
