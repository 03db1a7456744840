//! The check of a hull certificate, by its own arithmetic (it shares no code with the walk
//! of `super::polar` or the rows of `super::rows`): the listed bases are exactly the
//! lexicographically feasible bases of the polar, so the largest `|y|^2` over their
//! vertices is the largest over the polar, and `1 / |y|^2` is the hull's epsilon^2.
//!
//! Why the checks suffice. Perturb the polar's right-hand sides to `1 + eps^r` (row r).
//! A lexicographically feasible basis B (six independent rows, every other row's perturbed
//! slack lexicographically positive) is a vertex of the perturbed polytope, which is
//! simple: no seventh row is tight, since its slack has the term `eps^r`. Dropping row
//! `B_k` leaves a line through that vertex; the polytope meets it in an edge. If a second
//! listed (and so feasible) basis contains `B - B_k`, its vertex is on that line, in the
//! polytope, and not the first vertex, so it is the edge's other end: the edge is bounded
//! and its end is listed. A set closed under all six edges at every member is a union of
//! components of the graph of a polytope whose vertices have only bounded edges, so the
//! polytope is bounded, and its graph is connected (Balinski): the list holds every
//! perturbed vertex. As eps goes to 0 their points tend to the listed unperturbed points,
//! which lie in the polar; the maximum of the convex `|y|^2` over the perturbed polytope
//! (which contains the polar) is at a perturbed vertex, so the maximum over the polar is
//! the maximum over the listed points.

use crate::num::Q;
use crate::proof::types::Metric;
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::collections::{HashMap, HashSet};

/// What a valid certificate shows: the largest `|y|^2` over the polar's vertices, the
/// basis attaining it (first such in the list), and the number of distinct vertices
/// (facets of the hull).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HullFacts {
    pub largest_norm_squared: Q,
    pub attained_by: usize,
    pub facets: usize,
    /// Every vertex of the polar (a hull facet `{w : y . w <= 1}`), once.
    pub vertices: Vec<PolarVertex>,
}

/// A vertex y of the polar and the points p on its facet (`p . y = 1`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PolarVertex {
    pub y: Vec<Q>,
    pub tight: Vec<usize>,
}

/// The most hull points accepted (L1: wrenches; L-infinity: `prod (m_i + 1) - 1`
/// Minkowski points), checked before any is made: 4 contacts of 8 edges make 6,560.
pub const POINT_LIMIT: usize = 20_000;

/// The hull's points as the certificate defines them: for L1 every base wrench; for
/// L-infinity every sum of at most one wrench per contact (contact i offering `counts[i]`
/// wrenches), not the empty sum, in mixed-radix order with the first contact most
/// significant and "none" before its wrenches. Refused past [`POINT_LIMIT`].
pub fn hull_points(metric: Metric, counts: &[usize]) -> Result<Vec<Vec<u32>>, String> {
    let total: usize = counts.iter().sum();
    let count = match metric {
        Metric::L1 => Some(total),
        Metric::LInfinity => counts
            .iter()
            .try_fold(1usize, |acc, &c| acc.checked_mul(c.checked_add(1)?))
            .map(|p| p - 1),
    };
    match count {
        Some(n) if n <= POINT_LIMIT => {}
        _ => {
            return Err(format!(
                "the {metric} hull would have {} points; at most {POINT_LIMIT} are accepted \
                 (L-infinity has prod (m_i + 1) - 1 points: fewer contacts or sides)",
                count.map_or_else(|| "more than 2^64".to_string(), |n| n.to_string())
            ))
        }
    }
    Ok(match metric {
        Metric::L1 => (0..total as u32).map(|i| vec![i]).collect(),
        Metric::LInfinity => {
            let mut points: Vec<Vec<u32>> = vec![Vec::new()];
            let mut offset = 0u32;
            for &count in counts {
                let mut next = Vec::with_capacity(points.len() * (count + 1));
                for p in &points {
                    next.push(p.clone());
                    for e in 0..count as u32 {
                        let mut q = p.clone();
                        q.push(offset + e);
                        next.push(q);
                    }
                }
                points = next;
                offset += count as u32;
            }
            points.retain(|p| !p.is_empty());
            points
        }
    })
}

/// Checks that `bases` are exactly the lexicographically feasible bases of the polar of
/// the points (sums of `wrenches` as listed in `points`) and returns what they show.
pub fn verify_hull(
    wrenches: &[[Q; 6]],
    points: &[Vec<u32>],
    bases: &[[u32; 6]],
) -> Result<HullFacts, String> {
    if bases.is_empty() {
        return Err("the certificate lists no basis".into());
    }
    if let Some(&bad) = points
        .iter()
        .flatten()
        .find(|&&w| w as usize >= wrenches.len())
    {
        return Err(format!(
            "point refers to wrench {bad} of {}",
            wrenches.len()
        ));
    }
    let rows = IntegerRows::of(wrenches, points);
    let mut listed = HashSet::with_capacity(bases.len());
    for (i, b) in bases.iter().enumerate() {
        if b.windows(2).any(|w| w[0] >= w[1]) || b[5] as usize >= points.len() {
            return Err(format!(
                "basis {i} {b:?}: indices must increase and be below {}",
                points.len()
            ));
        }
        if !listed.insert(*b) {
            return Err(format!("basis {i} {b:?} is listed twice"));
        }
    }
    // The closure under edges is combinatorial: checked before any arithmetic, so a list that
    // is not closed costs nothing to refuse.
    check_closed(bases)?;
    let mut vertices: HashMap<[BigInt; 7], Vec<usize>> = HashMap::new();
    let mut solved = Vec::with_capacity(bases.len());
    for (i, b) in bases.iter().enumerate() {
        let s = Solved::of(&rows, b).ok_or_else(|| format!("basis {i} {b:?} is singular"))?;
        vertices.entry(s.vertex_key()).or_default().push(i);
        solved.push(s);
    }
    let mut largest: Option<(Q, usize)> = None;
    let mut listed_vertices = Vec::with_capacity(vertices.len());
    let mut keyed: Vec<&Vec<usize>> = vertices.values().collect();
    keyed.sort_unstable_by_key(|members| members[0]);
    for members in keyed {
        let first = &solved[members[0]];
        let tight = first.tight_rows(&rows).map_err(|r| {
            format!(
                "basis {} {:?}: its vertex violates point {r}",
                members[0], bases[members[0]]
            )
        })?;
        for &i in members {
            solved[i]
                .check_lexicographic(&rows, &bases[i], &tight)
                .map_err(|r| {
                    format!(
                        "basis {i} {:?}: point {r}'s perturbed slack is lexicographically \
                         negative",
                        bases[i]
                    )
                })?;
        }
        let y = first.vertex();
        let norm: Q = y.iter().map(|x| x * x).sum();
        listed_vertices.push(PolarVertex { y, tight });
        let at = *members.iter().min().unwrap_or(&0);
        let better = match &largest {
            None => true,
            Some((n, a)) => norm > *n || (norm == *n && at < *a),
        };
        if better {
            largest = Some((norm, at));
        }
    }
    let (largest_norm_squared, attained_by) =
        largest.ok_or_else(|| "the certificate lists no basis".to_string())?;
    Ok(HullFacts {
        largest_norm_squared,
        attained_by,
        facets: vertices.len(),
        vertices: listed_vertices,
    })
}

/// The square of the facet bound on epsilon over a region (the claim and its proof are in
/// `quality::region`): over the polar's vertices y and the points p on y's facet, the least
/// `t^2 / |y|^2` with `t = sum over p's wrenches w of min over c of y . corners[w][c]`
/// (`corners[w]`: wrench w with its contact at each corner of its parallelogram); `None`
/// when some t is not positive (no bound is shown).
pub fn facet_bound_squared(
    vertices: &[PolarVertex],
    points: &[Vec<u32>],
    corners: &[Vec<[Q; 6]>],
) -> Option<Q> {
    // In integers: each wrench's corners over their common denominator, each vertex over
    // its own, so the products are integer dot products and only the sums are fractions.
    let common = |qs: &mut dyn Iterator<Item = &Q>| {
        qs.fold(BigInt::one(), |acc, q| crate::num::lcm(&acc, q.denom()))
    };
    let integer = |w: &[Q; 6], den: &BigInt| -> [BigInt; 6] {
        std::array::from_fn(|c| w[c].numer() * (den / w[c].denom()))
    };
    let scaled: Vec<(Vec<[BigInt; 6]>, BigInt)> = corners
        .iter()
        .map(|ws| {
            let den = common(&mut ws.iter().flatten());
            (ws.iter().map(|w| integer(w, &den)).collect(), den)
        })
        .collect();
    let mut least: Option<Q> = None;
    for vertex in vertices {
        let y: [Q; 6] = std::array::from_fn(|c| vertex.y.get(c).cloned().unwrap_or_else(Q::zero));
        let d = common(&mut y.iter());
        let y_int = integer(&y, &d);
        let lowest: Vec<Option<BigInt>> = scaled
            .iter()
            .map(|(ws, _)| {
                ws.iter()
                    .map(|w| w.iter().zip(&y_int).map(|(a, b)| a * b).sum::<BigInt>())
                    .min()
            })
            .collect();
        let norm_squared: Q = y.iter().map(|x| x * x).sum();
        for &p in &vertex.tight {
            let mut t = Q::zero();
            for &w in &points[p] {
                let (Some(Some(low)), Some((_, den))) =
                    (lowest.get(w as usize), scaled.get(w as usize))
                else {
                    return None;
                };
                t += Q::from_bigints(low.clone(), den * &d)?;
            }
            if !t.is_positive() {
                return None;
            }
            let ratio = &t * &t / &norm_squared;
            if least.as_ref().is_none_or(|l| &ratio < l) {
                least = Some(ratio);
            }
        }
    }
    least
}

/// Every five rows of a listed basis lie in a second listed basis.
fn check_closed(bases: &[[u32; 6]]) -> Result<(), String> {
    let mut count: HashMap<[u32; 5], u32> = HashMap::with_capacity(bases.len() * 6);
    for b in bases {
        for k in 0..6 {
            *count.entry(without(b, k)).or_default() += 1;
        }
    }
    for (i, b) in bases.iter().enumerate() {
        for k in 0..6 {
            if count[&without(b, k)] < 2 {
                return Err(format!(
                    "basis {i} {b:?}: no other listed basis contains its rows without {} \
                     (the list is not closed under pivots, so it may miss facets)",
                    b[k]
                ));
            }
        }
    }
    Ok(())
}

fn without(b: &[u32; 6], k: usize) -> [u32; 5] {
    let mut out = [0u32; 5];
    let mut j = 0;
    for (i, &x) in b.iter().enumerate() {
        if i != k {
            out[j] = x;
            j += 1;
        }
    }
    out
}

/// The points in integers: point r is `a_r / b_r` with b_r the least common denominator
/// of its coordinates; products are summed from its wrenches' (each wrench w times its own
/// denominator l_w, so `a_r = sum (b_r / l_w) (l_w w)`).
struct IntegerRows<'a> {
    wrenches: Vec<[BigInt; 6]>,
    denominators: Vec<BigInt>,
    points: &'a [Vec<u32>],
    rhs: Vec<BigInt>,
}

impl<'a> IntegerRows<'a> {
    fn of(wrenches: &[[Q; 6]], points: &'a [Vec<u32>]) -> IntegerRows<'a> {
        let denominators: Vec<BigInt> = wrenches
            .iter()
            .map(|w| {
                w.iter()
                    .fold(BigInt::one(), |acc, q| crate::num::lcm(&acc, q.denom()))
            })
            .collect();
        let integer = wrenches
            .iter()
            .zip(&denominators)
            .map(|(w, l)| std::array::from_fn(|c| w[c].numer() * (l / w[c].denom())))
            .collect();
        let rhs = points
            .iter()
            .map(|p| {
                p.iter().fold(BigInt::one(), |acc, &w| {
                    crate::num::lcm(&acc, &denominators[w as usize])
                })
            })
            .collect();
        IntegerRows {
            wrenches: integer,
            denominators,
            points,
            rhs,
        }
    }

    fn point(&self, r: usize) -> [BigInt; 6] {
        let mut sum: [BigInt; 6] = Default::default();
        for &w in &self.points[r] {
            let k = &self.rhs[r] / &self.denominators[w as usize];
            for (s, x) in sum.iter_mut().zip(&self.wrenches[w as usize]) {
                *s += x * &k;
            }
        }
        sum
    }

    /// `a_r . v` for every point r.
    fn dots(&self, v: &[BigInt; 6]) -> Vec<BigInt> {
        let per_wrench: Vec<BigInt> = self
            .wrenches
            .iter()
            .map(|w| w.iter().zip(v).map(|(a, b)| a * b).sum())
            .collect();
        self.points
            .iter()
            .zip(&self.rhs)
            .map(|(p, b)| {
                p.iter()
                    .map(|&w| &per_wrench[w as usize] * (b / &self.denominators[w as usize]))
                    .sum()
            })
            .collect()
    }
}

/// A basis solved: `a_B inverse = d I` with `d > 0`, and `y_scaled = inverse b_B`, so
/// that the vertex is `y_scaled / d`.
struct Solved {
    inverse: [[BigInt; 6]; 6],
    d: BigInt,
    y_scaled: [BigInt; 6],
}

impl Solved {
    fn of(rows: &IntegerRows, basis: &[u32; 6]) -> Option<Solved> {
        let a: Vec<[BigInt; 6]> = basis.iter().map(|&r| rows.point(r as usize)).collect();
        let (inverse, d) = scaled_inverse(&a)?;
        let y_scaled = std::array::from_fn(|c| {
            (0..6)
                .map(|k| &inverse[c][k] * &rows.rhs[basis[k] as usize])
                .sum()
        });
        Some(Solved {
            inverse,
            d,
            y_scaled,
        })
    }

    /// The vertex as a key: `(y_scaled, d)` divided by the gcd of its entries (`d > 0`), the
    /// same for every basis of the vertex.
    fn vertex_key(&self) -> [BigInt; 7] {
        let g = self
            .y_scaled
            .iter()
            .fold(self.d.clone(), |acc, y| crate::num::gcd(&acc, y));
        std::array::from_fn(|c| {
            if c < 6 {
                &self.y_scaled[c] / &g
            } else {
                &self.d / &g
            }
        })
    }

    /// The vertex `y_scaled / d`, exactly.
    fn vertex(&self) -> Vec<Q> {
        let d = Q::from_bigint(self.d.clone());
        self.y_scaled
            .iter()
            .map(|y| Q::from_bigint(y.clone()) / &d)
            .collect()
    }

    /// The points on which the vertex lies (slack zero); `Err(r)` if point r is violated.
    fn tight_rows(&self, rows: &IntegerRows) -> Result<Vec<usize>, usize> {
        let mut tight = Vec::new();
        for (r, dot) in rows.dots(&self.y_scaled).iter().enumerate() {
            match dot.cmp(&(&rows.rhs[r] * &self.d)) {
                std::cmp::Ordering::Less => {}
                std::cmp::Ordering::Equal => tight.push(r),
                std::cmp::Ordering::Greater => return Err(r),
            }
        }
        Ok(tight)
    }

    /// Every tight point outside the basis has a lexicographically positive perturbed
    /// slack: over the indices of the basis and the point, in increasing order, the first
    /// non-zero coefficient is positive (`b_r d` for the point's own `eps^r`,
    /// `-(a_r inverse)_k b_(B_k)` for basis row k; only their signs matter, and b, d > 0).
    /// `Err(r)` names a point where it is not.
    fn check_lexicographic(
        &self,
        rows: &IntegerRows,
        basis: &[u32; 6],
        tight: &[usize],
    ) -> Result<(), usize> {
        for &r in tight {
            if basis.contains(&(r as u32)) {
                continue;
            }
            let a = rows.point(r);
            let lambda: [BigInt; 6] = std::array::from_fn(|k| {
                (0..6).map(|c| &a[c] * &self.inverse[c][k]).sum::<BigInt>()
            });
            let first_basis_row = basis.iter().position(|&b| b as usize > r).unwrap_or(6);
            let before = (0..first_basis_row).find(|&k| !lambda[k].is_zero());
            if let Some(k) = before {
                if lambda[k].is_positive() {
                    return Err(r);
                }
            }
        }
        Ok(())
    }
}

/// `(inverse, d)` with `a inverse = d I` and `d = |det a| > 0` (fraction-free
/// Gauss-Jordan on `[a | I]`), or `None` if `a` is singular.
fn scaled_inverse(a: &[[BigInt; 6]]) -> Option<([[BigInt; 6]; 6], BigInt)> {
    let mut m: Vec<Vec<BigInt>> = a
        .iter()
        .enumerate()
        .map(|(i, row)| {
            let mut v = row.to_vec();
            v.extend((0..6).map(|j| BigInt::from((i == j) as u8)));
            v
        })
        .collect();
    let mut previous = BigInt::one();
    for k in 0..6 {
        let p = (k..6).find(|&i| !m[i][k].is_zero())?;
        m.swap(p, k);
        let pivot_row = m[k].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i == k {
                continue;
            }
            let factor = row[k].clone();
            for j in 0..12 {
                row[j] = (&pivot_row[k] * &row[j] - &factor * &pivot_row[j]) / &previous;
            }
        }
        previous = pivot_row[k].clone();
    }
    // Now m = [det I | det a^-1] up to the sign of det (the last pivot is det a).
    let negative = previous.is_negative();
    let inverse = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let v = m[i][6 + j].clone();
            if negative {
                -v
            } else {
                v
            }
        })
    });
    Some((inverse, previous.abs()))
}
