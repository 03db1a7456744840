//! Items 2 and 3: each friction pyramid lies strictly inside the Coulomb cone and is the cone
//! its facet normals describe; the four pyramids satisfy P3.

use super::failure::{ensure, Failure, Item};
use super::vector::{self as vec, V};
use crate::num::Q;

/// A verified pyramid: its edges and recomputed inward facet normals, both scaled to
/// primitive integer vectors (positive multiples: the same cone, faster predicates).
pub struct Pyramid {
    pub edges: Vec<V>,
    pub facets: Vec<V>,
}

impl Pyramid {
    /// Whether the direction `w` lies in the closed pyramid.
    pub fn contains(&self, w: &V) -> bool {
        self.facets.iter().all(|n| !vec::dot(w, n).is_negative())
    }
}

/// Whether `e` is strictly inside the Coulomb cone of `mu` around the normal `n`:
/// e . n > 0 and |e_t|^2 < mu^2 |e_n|^2, i.e. |e|^2 |n|^2 - (e.n)^2 < mu^2 (e.n)^2.
pub fn strictly_in_cone(e: &V, n: &V, mu: &Q) -> bool {
    let en = vec::dot(e, n);
    let tangential = vec::dot(e, e) * vec::dot(n, n) - &en * &en;
    en.is_positive() && tangential < mu * mu * &en * &en
}

/// Verifies a face's pyramid: m edges, each strictly inside the cone of `mu` at `normal`, in
/// convex cyclic order (every other edge strictly on the inner side of each facet).
pub fn check(edges: &[V], normal: &V, mu: &Q, m: usize, face: usize) -> Result<Pyramid, Failure> {
    let item = Item::Pyramid { face };
    ensure(edges.len() == m && m >= 3, &item, || {
        format!("{} edges, but m is {m} (at least 3)", edges.len())
    })?;
    for (j, e) in edges.iter().enumerate() {
        ensure(!vec::is_zero(e), &item, || {
            format!("edge {j} is the zero vector")
        })?;
        ensure(strictly_in_cone(e, normal, mu), &item, || {
            format!(
                "edge {j} {} is not strictly inside the friction cone of mu = {mu}",
                vec::show(e)
            )
        })?;
    }
    // Facets are oriented towards the pyramid's own interior (the sum of its edges), not
    // towards the normal: a tilted sub-pyramid need not contain the normal. The convex
    // order check below makes the sum an interior direction.
    let interior = edges.iter().fold(vec::zero(), |acc, e| vec::add(&acc, e));
    let mut facets = Vec::new();
    for j in 0..m {
        let n = vec::cross(&edges[j], &edges[(j + 1) % m]);
        let side = vec::dot(&n, &interior);
        ensure(!side.is_zero(), &item, || {
            format!("facet {j} is degenerate")
        })?;
        let n = if side.is_negative() {
            vec::scale(&n, &-Q::one())
        } else {
            n
        };
        for (k, e) in edges.iter().enumerate() {
            if k != j && k != (j + 1) % m {
                ensure(vec::dot(e, &n).is_positive(), &item, || {
                    format!("edges are not in convex cyclic order (facet {j}, edge {k})")
                })?;
            }
        }
        facets.push(vec::primitive(&n));
    }
    Ok(Pyramid {
        edges: edges.iter().map(vec::primitive).collect(),
        facets,
    })
}

/// The cofactors `(-1)^i det(u_j, j != i)` of four vectors: `sum_i l_i u_i = 0` always (the
/// Laplace expansion along a repeated row of the 4x4 matrix with rows `(u_i)_k` and
/// `(u_i)`), and when `u` has rank 3 every dependency is a multiple of `l`.
pub fn cofactors(u: [&V; 4]) -> [Q; 4] {
    [
        vec::det(u[1], u[2], u[3]),
        -vec::det(u[0], u[2], u[3]),
        vec::det(u[0], u[1], u[3]),
        -vec::det(u[0], u[1], u[2]),
    ]
}

/// Whether four vectors positively span R^3: the cofactors are all non-zero and of one
/// sign (then `l` or `-l` is a strictly positive dependency, and the rank is 3).
pub fn positively_span(u: [&V; 4]) -> bool {
    let l = cofactors(u);
    l.iter().all(Q::is_positive) || l.iter().all(Q::is_negative)
}

/// P3: every choice of one edge from each pyramid positively spans R^3 (m^4 checks).
pub fn check_p3(pyramids: [&Pyramid; 4], region: usize) -> Result<(), Failure> {
    let [p0, p1, p2, p3] = pyramids;
    for (i, a) in p0.edges.iter().enumerate() {
        for (j, b) in p1.edges.iter().enumerate() {
            for (k, c) in p2.edges.iter().enumerate() {
                for (l, d) in p3.edges.iter().enumerate() {
                    ensure(
                        positively_span([a, b, c, d]),
                        &Item::Region { region },
                        || {
                            format!("P3 fails: pyramid edges ({i}, {j}, {k}, {l}) do not positively span R^3")
                        },
                    )?;
                }
            }
        }
    }
    Ok(())
}
