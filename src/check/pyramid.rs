//! Items 2 and 3: each friction pyramid lies strictly inside the Coulomb cone and is the cone
//! its facet normals describe; the four pyramids satisfy P3.

use super::failure::{ensure, Failure, Item};
use super::vector::{self as vec, IV, V};
use crate::num::Q;
use num_bigint::Sign;
use num_traits::Signed;

/// A verified pyramid: its edges and recomputed inward facet normals, both scaled to
/// primitive integer vectors (positive multiples: the same cone, faster predicates).
pub struct Pyramid {
    pub edges: Vec<V>,
    pub facets: Vec<V>,
    /// `edges` as integer vectors (what P3 is decided on), and their leading bits.
    pub int_edges: Vec<IV>,
    pub shadows: Vec<vec::Shadow>,
    pub wides: Vec<vec::WideShadow>,
    /// `facets` as integer vectors (what the focus point is tested against), and their
    /// leading bits.
    pub int_facets: Vec<IV>,
    pub facet_shadows: Vec<vec::Shadow>,
}

impl Pyramid {
    /// Whether the direction `w` lies in the closed pyramid.
    pub fn contains(&self, w: &V) -> bool {
        let w = vec::primitive_int(w);
        self.int_facets
            .iter()
            .all(|n| !vec::idot(&w, n).is_negative())
    }

    /// A pyramid with these edges and inward facet normals (the checker's are primitive
    /// integer vectors; any positive multiples give the same predicates).
    pub fn new(edges: Vec<V>, facets: Vec<V>) -> Pyramid {
        let ints = |v: &[V]| -> Vec<IV> { v.iter().map(vec::primitive_int).collect() };
        let int_edges = ints(&edges);
        let int_facets = ints(&facets);
        Pyramid {
            shadows: int_edges.iter().map(vec::shadow).collect(),
            wides: int_edges.iter().map(vec::wide_shadow).collect(),
            int_edges,
            facet_shadows: int_facets.iter().map(vec::shadow).collect(),
            int_facets,
            edges,
            facets,
        }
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
    // Every sign below is unchanged by scaling each edge by a positive factor: the edges
    // are made primitive integer vectors first (and so is the interior sum's direction).
    // Facets are oriented towards the pyramid's own interior (the sum of its edges), not
    // towards the normal: a tilted sub-pyramid need not contain the normal. The convex
    // order check below makes the sum an interior direction.
    let ints: Vec<IV> = edges.iter().map(vec::primitive_int).collect();
    let shadows: Vec<vec::Shadow> = ints.iter().map(vec::shadow).collect();
    let wides: Vec<vec::WideShadow> = ints.iter().map(vec::wide_shadow).collect();
    let interior = ints.iter().fold(IV::default(), |acc, e| {
        [&acc[0] + &e[0], &acc[1] + &e[1], &acc[2] + &e[2]]
    });
    let mut facets = Vec::new();
    for j in 0..m {
        let next = (j + 1) % m;
        let n = vec::icross(&ints[j], &ints[next]);
        let side = vec::sign_of(&vec::idot(&n, &interior));
        ensure(side != 0, &item, || format!("facet {j} is degenerate"))?;
        for k in 0..m {
            if k != j && k != next {
                let at = |i: usize| vec::Filtered {
                    v: &ints[i],
                    low: &shadows[i],
                    wide: &wides[i],
                };
                ensure(
                    vec::det_sign(&at(k), &at(j), &at(next)) == side,
                    &item,
                    || format!("edges are not in convex cyclic order (facet {j}, edge {k})"),
                )?;
            }
        }
        let n = n.map(|x| {
            if side < 0 {
                Q::from_bigint(-x)
            } else {
                Q::from_bigint(x)
            }
        });
        facets.push(vec::primitive(&n));
    }
    Ok(Pyramid::new(
        ints.into_iter().map(|e| e.map(Q::from_bigint)).collect(),
        facets,
    ))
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

/// [`positively_span`] for integer vectors.
fn positively_span_int(u: [&IV; 4]) -> bool {
    let l = [
        vec::idet(u[1], u[2], u[3]),
        -vec::idet(u[0], u[2], u[3]),
        vec::idet(u[0], u[1], u[3]),
        -vec::idet(u[0], u[1], u[2]),
    ];
    l.iter().all(Signed::is_positive) || l.iter().all(Signed::is_negative)
}

/// Why `det(a, b, c)` is not one non-zero sign over all choices `a in A, b in B, c in C`.
enum TripleFailure {
    /// It is zero at this choice of indices.
    Zero([usize; 3]),
    /// It has opposite signs at these two choices.
    Mixed([usize; 3], [usize; 3]),
}

/// The sign of `det(a, b, c)` when it is the same non-zero sign for every choice of `a` in
/// `sa`, `b` in `sb`, `c` in `sc` (all non-empty). Integer arithmetic only, no gcd: per
/// pair (b, c) the cross product of their leading 40 bits, per triple the sign from those
/// when the error bound decides it ([`vec::shadow_det_sign`]), else from the leading 256
/// bits ([`vec::wide_det_sign`]), else the exact determinant (the wider and the exact cross
/// products computed once per pair, when first needed).
fn constant_det_sign(sa: &Pyramid, sb: &Pyramid, sc: &Pyramid) -> Result<Sign, TripleFailure> {
    let mut first: Option<(Sign, [usize; 3])> = None;
    for (j, b) in sb.int_edges.iter().enumerate() {
        for (k, c) in sc.int_edges.iter().enumerate() {
            let shadow_bc = vec::shadow_cross(&sb.shadows[j], &sc.shadows[k]);
            let mut wide_bc: Option<IV> = None;
            let mut exact_bc: Option<IV> = None;
            for (i, a) in sa.int_edges.iter().enumerate() {
                let low = vec::shadow_det_sign(
                    &sa.shadows[i],
                    &sb.shadows[j],
                    &sc.shadows[k],
                    &shadow_bc,
                );
                let wide = || {
                    let bc =
                        wide_bc.get_or_insert_with(|| vec::icross(&sb.wides[j].m, &sc.wides[k].m));
                    vec::wide_det_sign(&sa.wides[i], &sb.wides[j], &sc.wides[k], bc)
                };
                let sign = match low.or_else(wide) {
                    Some(1) => Sign::Plus,
                    Some(-1) => Sign::Minus,
                    // Undecided (the filters give only 1 or -1 when they decide).
                    _ => {
                        let bc = exact_bc.get_or_insert_with(|| vec::icross(b, c));
                        vec::idot(a, bc).sign()
                    }
                };
                match first {
                    _ if sign == Sign::NoSign => return Err(TripleFailure::Zero([i, j, k])),
                    None => first = Some((sign, [i, j, k])),
                    Some((s, at)) if s != sign => return Err(TripleFailure::Mixed(at, [i, j, k])),
                    Some(_) => {}
                }
            }
        }
    }
    // Empty sets cannot reach here (a verified pyramid has m >= 3 edges); if they did, no
    // sign was seen and nothing is certified.
    first.map(|(s, _)| s).ok_or(TripleFailure::Zero([0, 0, 0]))
}

/// The edge choice of the four pyramids with `at` for pyramid `skip`'s three partners (in
/// increasing order of pyramid) and edge 0 for pyramid `skip`.
fn choice(skip: usize, at: [usize; 3]) -> [usize; 4] {
    let mut c = [0; 4];
    let mut next = at.into_iter();
    for (p, slot) in c.iter_mut().enumerate() {
        if p != skip {
            *slot = next.next().unwrap_or(0);
        }
    }
    c
}

/// P3 for four pyramids, decided in `4 m^3` determinants instead of `4 m^4`; `Err` names an
/// edge choice `(i, j, k, l)` that does not positively span R^3.
///
/// Cofactor `l_p = (-1)^p det(e_q, q != p)` of a choice does not depend on the edge chosen
/// in pyramid `p`. If each of the four determinants keeps one non-zero sign `s_p` over the
/// `m^3` choices of its three pyramids' edges, and the signs `(-1)^p s_p` agree, every one
/// of the `m^4` choices has four non-zero cofactors of that sign: P3. Conversely, if every
/// choice passes, changing the edge of pyramid `p` keeps `l_p`, hence the choice's common
/// sign; so all choices have one common sign and each `l_p` is constant. The failing choice
/// reported: for a zero determinant, that choice; for a sign that differs between two
/// triples of `l_p`, the first failing choice on the path from one to the other changing one
/// pyramid's edge at a time (by the converse argument one of them fails); for two cofactors
/// of different constant signs, the choice `(0, 0, 0, 0)`.
pub fn p3(pyramids: [&Pyramid; 4]) -> Result<(), [usize; 4]> {
    let edges = pyramids.map(|p| p.int_edges.as_slice());
    let mut common: Option<Sign> = None;
    for p in 0..4 {
        let [a, b, c] = [0, 1, 2].map(|k| pyramids[if k < p { k } else { k + 1 }]);
        let sign = match constant_det_sign(a, b, c) {
            Ok(sign) => sign,
            Err(TripleFailure::Zero(at)) => return Err(choice(p, at)),
            Err(TripleFailure::Mixed(from, to)) => {
                let (from, to) = (choice(p, from), choice(p, to));
                let mut path = vec![from];
                let mut at = from;
                for q in 0..4 {
                    if at[q] != to[q] {
                        at[q] = to[q];
                        path.push(at);
                    }
                }
                let fails = |c: &&[usize; 4]| {
                    !positively_span_int(std::array::from_fn(|q| &edges[q][c[q]]))
                };
                return Err(*path.iter().find(fails).unwrap_or(&from));
            }
        };
        let lambda = if p % 2 == 0 { sign } else { -sign };
        if common.is_some_and(|s| s != lambda) {
            return Err([0; 4]);
        }
        common = Some(lambda);
    }
    Ok(())
}

/// P3 (item 4) as a checker failure naming the region and a failing edge choice.
pub fn check_p3(pyramids: [&Pyramid; 4], region: usize) -> Result<(), Failure> {
    p3_failure(p3(pyramids), region)
}

/// A decision of [`p3`] as a checker failure naming the region and the failing choice.
pub fn p3_failure(decision: Result<(), [usize; 4]>, region: usize) -> Result<(), Failure> {
    decision.map_err(|[i, j, k, l]| {
        Failure::at(
            Item::Region { region },
            format!("P3 fails: pyramid edges ({i}, {j}, {k}, {l}) do not positively span R^3"),
        )
    })
}

/// The `m^4` definition, for the tests: every choice of one edge per pyramid positively
/// spans R^3; the first failing choice in lexicographic order.
#[cfg(test)]
pub fn p3_by_all_choices(pyramids: [&Pyramid; 4]) -> Result<(), [usize; 4]> {
    let e = pyramids.map(|p| p.int_edges.as_slice());
    for i in 0..e[0].len() {
        for j in 0..e[1].len() {
            for k in 0..e[2].len() {
                for l in 0..e[3].len() {
                    if !positively_span_int([&e[0][i], &e[1][j], &e[2][k], &e[3][l]]) {
                        return Err([i, j, k, l]);
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear congruential sequence of small integers in [-r, r].
    struct Lcg(u64);

    impl Lcg {
        fn next(&mut self, r: i64) -> i64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((self.0 >> 33) % (2 * r as u64 + 1)) as i64 - r
        }
    }

    fn v(x: i64, y: i64, z: i64) -> V {
        [Q::from_int(x), Q::from_int(y), Q::from_int(z)]
    }

    /// A pyramid of `m` edges scattered about `axis` (spread `r`), facets unused.
    fn about(axis: [i64; 3], m: usize, r: i64, g: &mut Lcg) -> Pyramid {
        let edges = (0..m)
            .map(|_| {
                let [x, y, z] = axis.map(|a| a * 4 + g.next(r));
                v(x, y, z)
            })
            .collect();
        Pyramid::new(edges, Vec::new())
    }

    fn fails(p: [&Pyramid; 4], c: [usize; 4]) -> bool {
        !positively_span_int(std::array::from_fn(|q| &p[q].int_edges[c[q]]))
    }

    #[test]
    fn the_m3_decision_is_the_m4_definition_and_names_a_failing_choice() {
        // Pyramids about the regular tetrahedron's normals: narrow ones pass, wide ones fail
        // in every way (a zero cofactor, mixed signs inside one cofactor, or two cofactors
        // of different constant signs).
        let axes = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]];
        let mut g = Lcg(7);
        let (mut held, mut failed) = (0, 0);
        for trial in 0..400 {
            let r = 1 + (trial % 6) as i64;
            let m = 3 + trial % 3;
            let mut ps: Vec<Pyramid> = axes.iter().map(|&a| about(a, m, r, &mut g)).collect();
            if trial % 7 == 0 {
                // An edge of pyramid 2 pointing the way of pyramid 0's axis.
                ps[2] = Pyramid::new(vec![v(1, 1, 1), v(-1, 1, -1)], Vec::new());
            }
            let p = [&ps[0], &ps[1], &ps[2], &ps[3]];
            let fast = p3(p);
            let slow = p3_by_all_choices(p);
            assert_eq!(fast.is_ok(), slow.is_ok(), "trial {trial}");
            match fast {
                Ok(()) => held += 1,
                Err(c) => {
                    assert!(fails(p, c), "trial {trial}: reported {c:?} passes");
                    failed += 1;
                }
            }
        }
        assert!(held > 40 && failed > 40, "held {held}, failed {failed}");
    }

    #[test]
    fn each_kind_of_failure_is_found() {
        let t = |e: &[[i64; 3]]| {
            Pyramid::new(e.iter().map(|a| v(a[0], a[1], a[2])).collect(), Vec::new())
        };
        let a = t(&[[1, 1, 1]]);
        let b = t(&[[1, -1, -1]]);
        let c = t(&[[-1, 1, -1]]);
        let d = t(&[[-1, -1, 1]]);
        assert_eq!(p3([&a, &b, &c, &d]), Ok(()));
        // A zero cofactor: pyramid 3 gains an edge in the plane of the first two's.
        let d0 = t(&[[-1, -1, 1], [2, 0, 0]]);
        let e = p3([&a, &b, &c, &d0]).unwrap_err();
        assert!(fails([&a, &b, &c, &d0], e));
        // Mixed signs in cofactor 0: pyramid 3 gains an edge beyond pyramid 0's side.
        let d1 = t(&[[-1, -1, 1], [1, 1, 2]]);
        let e = p3([&a, &b, &c, &d1]).unwrap_err();
        assert!(fails([&a, &b, &c, &d1], e), "{e:?}");
        // Two constant cofactors of opposite signs: four directions in a half-space.
        let h = t(&[[1, 1, 1]]);
        let e = p3([&a, &b, &c, &h]).unwrap_err();
        assert!(fails([&a, &b, &c, &h], e));
    }
}
