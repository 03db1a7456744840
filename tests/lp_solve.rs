//! The exact simplex against brute-force vertex enumeration, on hard cases (Klee-Minty,
//! heavy degeneracy), with every certificate checked and tampered certificates rejected.

use certify_grasp::linalg::Matrix;
use certify_grasp::lp::{
    self, CertificateError, Constraint, FarkasCertificate, LinearProgram, LpOutcome,
    OptimalSolution, Relation, Sense, UnboundedRay,
};
use certify_grasp::num::Q;
use proptest::prelude::*;

fn q(n: i64) -> Q {
    Q::from_int(n)
}

fn qs(v: &[i64]) -> Vec<Q> {
    v.iter().map(|&x| q(x)).collect()
}

fn solve_checked(lp: &LinearProgram) -> LpOutcome {
    let outcome = lp::solve(lp);
    if let Err(e) = lp::verify(lp, &outcome) {
        panic!("certificate rejected: {e}\nlp: {lp:?}\noutcome: {outcome:?}");
    }
    outcome
}

/// What brute force says about a problem.
#[derive(Debug, PartialEq, Eq)]
enum Truth {
    Infeasible,
    Unbounded,
    Optimal(Q),
}

/// All rows of `lp` as `(g, rhs)` meaning `g . x <= rhs` (equalities twice), written
/// independently of the solver's reduction, plus the box `|x_j| <= big`.
fn rows_with_box(lp: &LinearProgram, big: i64) -> Vec<(Vec<Q>, Q)> {
    let n = lp.num_vars;
    let mut rows = Vec::new();
    for c in &lp.constraints {
        let neg: Vec<Q> = c.coeffs.iter().map(|v| -v).collect();
        match c.relation {
            Relation::LessEq => rows.push((c.coeffs.clone(), c.rhs.clone())),
            Relation::GreaterEq => rows.push((neg, -&c.rhs)),
            Relation::Equal => {
                rows.push((c.coeffs.clone(), c.rhs.clone()));
                rows.push((neg, -&c.rhs));
            }
        }
    }
    for j in 0..n {
        let mut e = vec![q(0); n];
        e[j] = q(1);
        let minus_e: Vec<Q> = e.iter().map(|v| -v).collect();
        if let Some(l) = &lp.lower[j] {
            rows.push((minus_e.clone(), -l));
        }
        if let Some(u) = &lp.upper[j] {
            rows.push((e.clone(), u.clone()));
        }
        rows.push((e, q(big)));
        rows.push((minus_e, q(big)));
    }
    rows
}

fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    if k == 0 {
        return vec![vec![]];
    }
    if n < k {
        return vec![];
    }
    let mut out = subsets(n - 1, k);
    for mut s in subsets(n - 1, k - 1) {
        s.push(n - 1);
        out.push(s);
    }
    out
}

/// The best objective over the vertices of the problem cut by the box, or `None`.
fn best_vertex_value(lp: &LinearProgram, big: i64) -> Option<Q> {
    let n = lp.num_vars;
    let rows = rows_with_box(lp, big);
    let mut best: Option<Q> = None;
    for s in subsets(rows.len(), n) {
        let a = Matrix::from_rows(s.iter().map(|&i| rows[i].0.clone()).collect()).unwrap();
        if a.determinant().is_none_or(|d| d.is_zero()) {
            continue;
        }
        let b: Vec<Q> = s.iter().map(|&i| rows[i].1.clone()).collect();
        let Some(x) = a.solve(&b).unwrap() else {
            continue;
        };
        let feasible = rows
            .iter()
            .all(|(g, r)| &certify_grasp::linalg::dot(g, &x) <= r);
        if !feasible {
            continue;
        }
        let mut value = certify_grasp::linalg::dot(&lp.objective, &x);
        if lp.sense == Sense::Minimize {
            value = -value;
        }
        if best.as_ref().is_none_or(|b| &value > b) {
            best = Some(value);
        }
    }
    best
}

/// Brute force: vertices of the problem in two boxes; growth between them means unbounded.
/// (With coefficients of at most 3 and right-hand sides of at most 5 in 3 variables, every
/// vertex of the unboxed problem has coordinates below 300.)
fn brute_force(lp: &LinearProgram) -> Truth {
    let Some(small) = best_vertex_value(lp, 1000) else {
        return Truth::Infeasible;
    };
    let large = best_vertex_value(lp, 2000).unwrap_or_else(|| small.clone());
    if large > small {
        return Truth::Unbounded;
    }
    Truth::Optimal(if lp.sense == Sense::Minimize {
        -small
    } else {
        small
    })
}

fn truth_of(outcome: &LpOutcome) -> Truth {
    match outcome {
        LpOutcome::Optimal(s) => Truth::Optimal(s.value.clone()),
        LpOutcome::Infeasible(_) => Truth::Infeasible,
        LpOutcome::Unbounded(_) => Truth::Unbounded,
    }
}

fn relation() -> impl Strategy<Value = Relation> {
    prop_oneof![
        4 => Just(Relation::LessEq),
        2 => Just(Relation::GreaterEq),
        1 => Just(Relation::Equal),
    ]
}

fn tiny_lp() -> impl Strategy<Value = LinearProgram> {
    (1usize..=3, 0usize..=6).prop_flat_map(|(n, m)| {
        let constraint = (
            proptest::collection::vec(-3i64..=3, n),
            relation(),
            -5i64..=5,
        )
            .prop_map(|(a, relation, b)| Constraint {
                coeffs: qs(&a),
                relation,
                rhs: q(b),
            });
        let bound = proptest::option::weighted(0.4, -3i64..=3);
        (
            proptest::collection::vec(constraint, m),
            proptest::collection::vec(-3i64..=3, n),
            proptest::collection::vec(bound.clone(), n),
            proptest::collection::vec(bound, n),
            proptest::bool::ANY,
        )
            .prop_map(
                move |(constraints, c, lower, upper, maximize)| LinearProgram {
                    num_vars: n,
                    sense: if maximize {
                        Sense::Maximize
                    } else {
                        Sense::Minimize
                    },
                    objective: qs(&c),
                    constraints,
                    lower: lower.into_iter().map(|b| b.map(q)).collect(),
                    upper: upper.into_iter().map(|b| b.map(q)).collect(),
                },
            )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn optimum_matches_vertex_enumeration(lp in tiny_lp()) {
        let outcome = solve_checked(&lp);
        prop_assert_eq!(truth_of(&outcome), brute_force(&lp));
    }
}

/// Klee-Minty: max sum 2^(n-j) x_j s.t. 2 sum_{j<i} 2^(i-j) x_j + x_i <= 5^i, x >= 0.
/// The optimum is 5^n at (0, ..., 0, 5^n).
fn klee_minty(n: usize) -> LinearProgram {
    let mut lp = LinearProgram::new(n);
    lp.objective = (0..n).map(|j| q(1 << (n - 1 - j))).collect();
    for i in 0..n {
        let coeffs = (0..n)
            .map(|j| match j.cmp(&i) {
                std::cmp::Ordering::Less => q(2 << (i - j)),
                std::cmp::Ordering::Equal => q(1),
                std::cmp::Ordering::Greater => q(0),
            })
            .collect();
        lp.constraints.push(Constraint {
            coeffs,
            relation: Relation::LessEq,
            rhs: q(5i64.pow(i as u32 + 1)),
        });
        lp.lower[i] = Some(q(0));
    }
    lp
}

#[test]
fn klee_minty_cubes_are_solved() {
    for n in 3..=8 {
        let lp = klee_minty(n);
        match solve_checked(&lp) {
            LpOutcome::Optimal(s) => {
                let five_n = q(5i64.pow(n as u32));
                assert_eq!(s.value, five_n, "n = {n}");
                let mut expected = vec![q(0); n];
                expected[n - 1] = five_n;
                assert_eq!(s.x, expected);
            }
            other => panic!("n = {n}: expected optimal, got {other:?}"),
        }
    }
}

/// Rows `a . x <= a . v` for many `a` through the vertex `v = (1, 1, 1)`, with duplicates
/// and scaled copies; the objective is a positive combination of some of the `a`, so `v`
/// is optimal with value `c . v`.
#[test]
fn highly_degenerate_vertex_is_optimal() {
    let normals: Vec<[i64; 3]> = vec![
        [1, 0, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 1, 0],
        [1, 0, 1],
        [0, 1, 1],
        [1, 1, 1],
        [2, 1, 1],
        [1, 2, 1],
        [1, 1, 2],
        [3, 1, 0],
        [0, 3, 1],
        [1, 0, 3],
    ];
    let v = qs(&[1, 1, 1]);
    for (c_parts, scale_copies) in [
        (vec![0usize, 1, 2], false),
        (vec![6], true),
        (vec![10, 11, 12], true),
        (vec![3, 4], false),
    ] {
        let mut lp = LinearProgram::new(3);
        for (k, a) in normals.iter().enumerate() {
            let coeffs = qs(a);
            let rhs = certify_grasp::linalg::dot(&coeffs, &v);
            let copies = if scale_copies { 3 } else { 2 };
            for copy in 1..=copies {
                let f = q(copy * (1 + (k as i64 % 2)));
                lp.constraints.push(Constraint {
                    coeffs: coeffs.iter().map(|c| c * &f).collect(),
                    relation: Relation::LessEq,
                    rhs: &rhs * &f,
                });
            }
        }
        let mut c = vec![q(0); 3];
        for &p in &c_parts {
            for (cj, aj) in c.iter_mut().zip(&normals[p]) {
                *cj += q(*aj);
            }
        }
        lp.objective = c.clone();
        let expected = certify_grasp::linalg::dot(&c, &v);
        match solve_checked(&lp) {
            LpOutcome::Optimal(s) => assert_eq!(s.value, expected),
            other => panic!("expected optimal, got {other:?}"),
        }
    }
}

/// A degenerate problem of Beale's kind, on which Dantzig's rule without anti-cycling cycles:
/// min -3/4 x4 + 20 x5 - 1/2 x6 + 6 x7, optimum -5/4 at x = (3/4, 0, 0, 1, 0, 1, 0)
/// (raising x5 by d lets x4 rise by 24 d through row 2, changing the cost by +2 d).
#[test]
fn beale_cycling_example_terminates() {
    let frac = |n, d| Q::new(n, d).unwrap();
    let mut lp = LinearProgram::new(7);
    lp.sense = Sense::Minimize;
    lp.objective = vec![q(0), q(0), q(0), frac(-3, 4), q(20), frac(-1, 2), q(6)];
    let rows: [(Vec<Q>, Q); 3] = [
        (vec![q(1), q(0), q(0), frac(1, 4), q(-8), q(-1), q(9)], q(0)),
        (
            vec![q(0), q(1), q(0), frac(1, 2), q(-12), frac(-1, 2), q(3)],
            q(0),
        ),
        (vec![q(0), q(0), q(1), q(0), q(0), q(1), q(0)], q(1)),
    ];
    for (coeffs, rhs) in rows {
        lp.constraints.push(Constraint {
            coeffs,
            relation: Relation::Equal,
            rhs,
        });
    }
    lp.lower = vec![Some(q(0)); 7];
    match solve_checked(&lp) {
        LpOutcome::Optimal(s) => assert_eq!(s.value, frac(-5, 4)),
        other => panic!("expected optimal, got {other:?}"),
    }
}

fn square_lp() -> LinearProgram {
    // max x + 2y s.t. x + y <= 4, x <= 3, y <= 2 (bound), x, y >= 0: optimum 6 at (2, 2).
    let mut lp = LinearProgram::new(2);
    lp.objective = qs(&[1, 2]);
    lp.constraints.push(Constraint {
        coeffs: qs(&[1, 1]),
        relation: Relation::LessEq,
        rhs: q(4),
    });
    lp.constraints.push(Constraint {
        coeffs: qs(&[1, 0]),
        relation: Relation::LessEq,
        rhs: q(3),
    });
    lp.lower = vec![Some(q(0)), Some(q(0))];
    lp.upper = vec![None, Some(q(2))];
    lp
}

#[test]
fn hand_solved_problem_and_its_duals() {
    let lp = square_lp();
    let LpOutcome::Optimal(s) = solve_checked(&lp) else {
        panic!("expected optimal");
    };
    assert_eq!(s.x, qs(&[2, 2]));
    assert_eq!(s.value, q(6));
    // c = (1, 2) = 1 * (1, 1) + 1 * e_y(upper): layout [c0, c1, lo_x, lo_y, up_x, up_y].
    assert_eq!(s.duals, qs(&[1, 0, 0, 0, 0, 1]));
}

/// `verify` on an optimal certificate with these parts.
fn verify_optimal(
    lp: &LinearProgram,
    x: &[i64],
    value: i64,
    duals: &[i64],
) -> Result<(), CertificateError> {
    let s = OptimalSolution {
        x: qs(x),
        value: q(value),
        duals: qs(duals),
    };
    lp::verify(lp, &LpOutcome::Optimal(s))
}

/// The square LP with one more row, `coeffs (relation) rhs`, placed after the two others.
fn square_lp_with(coeffs: &[i64], relation: Relation, rhs: i64) -> LinearProgram {
    let mut lp = square_lp();
    lp.constraints.push(Constraint {
        coeffs: qs(coeffs),
        relation,
        rhs: q(rhs),
    });
    lp
}

fn sign_error(row: usize, value: i64) -> CertificateError {
    CertificateError::MultiplierSign {
        row,
        value: Box::new(q(value)),
    }
}

/// Each tamper below fails exactly one check of the certificate checker: every other check
/// passes (the combination is still c and the dual value still the optimum unless that is
/// the check tampered with), so each test names the error it must get.
#[test]
fn each_optimality_check_rejects_its_own_tamper() {
    let lp = square_lp();
    // Layout [x + y <= 4, x <= 3, x >= 0, y >= 0, x <= (absent), y <= 2].
    assert_eq!(verify_optimal(&lp, &[2, 2], 6, &[1, 0, 0, 0, 0, 1]), Ok(()));
    // Claimed value 7: c . x = 6 and the dual value 6 both differ from it.
    assert!(matches!(
        verify_optimal(&lp, &[2, 2], 7, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::Value { .. })
    ));
    // A feasible point of value 5 with the optimum's duals: only the primal value differs.
    assert_eq!(
        verify_optimal(&lp, &[1, 2], 6, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::Value {
            claimed: Box::new(q(6)),
            primal: Box::new(q(5)),
            dual: Box::new(q(6)),
        })
    );
    // Duals on x <= 3 and y <= 2 (1, 2): they combine to c = (1, 2) with signs right, but
    // their value is 3 + 4 = 7.
    assert_eq!(
        verify_optimal(&lp, &[2, 2], 6, &[0, 1, 0, 0, 0, 2]),
        Err(CertificateError::Value {
            claimed: Box::new(q(6)),
            primal: Box::new(q(6)),
            dual: Box::new(q(7)),
        })
    );
    // x + y <= 4 violated.
    assert_eq!(
        verify_optimal(&lp, &[3, 2], 8, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::Infeasible { row: 0 })
    );
    // The upper bound y <= 2 violated (a unit row).
    assert_eq!(
        verify_optimal(&lp, &[1, 3], 7, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::Infeasible { row: 5 })
    );
    // The lower bound y >= 0 violated.
    assert_eq!(
        verify_optimal(&lp, &[2, -1], 0, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::Infeasible { row: 3 })
    );
    // Multiplier 2 on x + y <= 4: the combination is (2, 3), not c.
    assert_eq!(
        verify_optimal(&lp, &[2, 2], 6, &[2, 0, 0, 0, 0, 1]),
        Err(CertificateError::Combination {
            var: 0,
            found: Box::new(q(2)),
            expected: Box::new(q(1)),
        })
    );
    // A multiplier on the absent upper bound of x: it enters no sum, so only the rule
    // "absent bounds carry 0" rejects it.
    assert_eq!(
        verify_optimal(&lp, &[2, 2], 6, &[1, 0, 0, 0, 5, 1]),
        Err(sign_error(4, 5))
    );
    // A `<=` row with a negative multiplier: x + y <= 4 listed twice, multipliers 2 and -1
    // still combine to (1, 1) with value 4.
    let twice = square_lp_with(&[1, 1], Relation::LessEq, 4);
    assert_eq!(
        verify_optimal(&twice, &[2, 2], 6, &[1, 0, 0, 0, 0, 0, 1]),
        Ok(())
    );
    assert_eq!(
        verify_optimal(&twice, &[2, 2], 6, &[2, 0, -1, 0, 0, 0, 1]),
        Err(sign_error(2, -1))
    );
    // A `>=` row with a positive multiplier: -x - y >= -4 beside x + y <= 4; multipliers 2
    // and 1 combine to (1, 1) with value 4. (Its valid multiplier is -1.)
    let negated = square_lp_with(&[-1, -1], Relation::GreaterEq, -4);
    assert_eq!(
        verify_optimal(&negated, &[2, 2], 6, &[0, 0, -1, 0, 0, 0, 1]),
        Ok(())
    );
    assert_eq!(
        verify_optimal(&negated, &[2, 2], 6, &[2, 0, 1, 0, 0, 0, 1]),
        Err(sign_error(2, 1))
    );
    // An equality row takes a multiplier of either sign: x + y = 4 with multiplier -1 and 2
    // on x + y <= 4 combine to (1, 1) with value 4.
    let equal = square_lp_with(&[1, 1], Relation::Equal, 4);
    assert_eq!(
        verify_optimal(&equal, &[2, 2], 6, &[2, 0, -1, 0, 0, 0, 1]),
        Ok(())
    );
    assert_eq!(
        verify_optimal(&equal, &[2, 2], 6, &[0, 0, 1, 0, 0, 0, 1]),
        Ok(())
    );
    assert_eq!(
        verify_optimal(&equal, &[1, 2], 5, &[0, 0, 1, 0, 0, 0, 1]),
        Err(CertificateError::Infeasible { row: 2 })
    );
    // Lengths.
    assert!(matches!(
        verify_optimal(&lp, &[2, 2], 6, &[1, 0, 0, 0, 0]),
        Err(CertificateError::WrongLength {
            found: 5,
            expected: 6,
            ..
        })
    ));
    assert!(matches!(
        verify_optimal(&lp, &[2], 6, &[1, 0, 0, 0, 0, 1]),
        Err(CertificateError::WrongLength {
            found: 1,
            expected: 2,
            ..
        })
    ));
    // The messages name the item.
    assert_eq!(
        sign_error(2, -1).to_string(),
        "multiplier -1 of row 2 has the wrong sign"
    );
    assert_eq!(
        CertificateError::Infeasible { row: 5 }.to_string(),
        "the point violates row 5"
    );
    // For a minimum the signs flip: min -x - 2y is the same problem, duals negated.
    let mut min = square_lp();
    min.sense = Sense::Minimize;
    min.objective = qs(&[-1, -2]);
    assert_eq!(
        verify_optimal(&min, &[2, 2], -6, &[-1, 0, 0, 0, 0, -1]),
        Ok(())
    );
    assert_eq!(
        verify_optimal(&min, &[2, 2], -6, &[1, 0, 0, 0, 0, 1]),
        Err(sign_error(0, -1))
    );
    assert!(matches!(
        verify_optimal(&min, &[2, 2], -5, &[-1, 0, 0, 0, 0, -1]),
        Err(CertificateError::Value { .. })
    ));
}

#[test]
fn each_infeasibility_and_unboundedness_check_rejects_its_own_tamper() {
    // Infeasible: x >= 5 with x + y <= 4, y >= 0: 1 * (x + y <= 4) - 1 * (x >= 5) - 1 *
    // (y >= 0) gives 0 <= -1.
    let mut inf = square_lp();
    inf.lower[0] = Some(q(5));
    let farkas = |m: &[i64]| {
        lp::verify(
            &inf,
            &LpOutcome::Infeasible(FarkasCertificate { multipliers: qs(m) }),
        )
    };
    assert_eq!(farkas(&[1, 0, -1, -1, 0, 0]), Ok(()));
    let LpOutcome::Infeasible(f) = solve_checked(&inf) else {
        panic!("expected infeasible");
    };
    assert_eq!(lp::verify(&inf, &LpOutcome::Infeasible(f)), Ok(()));
    // All multipliers negated: the first non-zero one has the wrong sign.
    assert_eq!(farkas(&[-1, 0, 1, 1, 0, 0]), Err(sign_error(0, -1)));
    // One dropped: the rows no longer cancel.
    assert!(matches!(
        farkas(&[1, 0, 0, -1, 0, 0]),
        Err(CertificateError::Combination { var: 0, .. })
    ));
    // All zero: they cancel, but 0 <= 0 is no contradiction.
    assert_eq!(
        farkas(&[0, 0, 0, 0, 0, 0]),
        Err(CertificateError::NotContradictory {
            rhs: Box::new(q(0))
        })
    );
    // x <= 3 and x >= 5 alone would do too: 1 * (x <= 3) - 1 * (x >= 5) gives 0 <= -2.
    assert_eq!(farkas(&[0, 1, -1, 0, 0, 0]), Ok(()));
    assert!(matches!(
        farkas(&[0, 1, -1, 0, 0]),
        Err(CertificateError::WrongLength { .. })
    ));

    // Unbounded: drop x + y <= 4 and the bound on y; layout [x <= 3, x >= 0, y >= 0,
    // x <= (absent), y <= (absent)].
    let mut unb = square_lp();
    unb.constraints.remove(0);
    unb.upper[1] = None;
    let ray = |x: &[i64], r: &[i64]| {
        lp::verify(
            &unb,
            &LpOutcome::Unbounded(UnboundedRay {
                x: qs(x),
                ray: qs(r),
            }),
        )
    };
    assert_eq!(ray(&[0, 0], &[0, 1]), Ok(()));
    assert_eq!(ray(&[3, 5], &[0, 2]), Ok(()));
    assert_eq!(
        ray(&[0, 0], &[1, 0]),
        Err(CertificateError::RayLeaves { row: 0 })
    );
    assert_eq!(
        ray(&[0, 0], &[0, -1]),
        Err(CertificateError::RayLeaves { row: 2 })
    );
    assert_eq!(
        ray(&[0, 0], &[0, 0]),
        Err(CertificateError::RayNotImproving {
            slope: Box::new(q(0))
        })
    );
    // The ray (-1, 1) stays in the cone only where x may decrease: x >= 0 stops it.
    assert_eq!(
        ray(&[0, 0], &[-1, 1]),
        Err(CertificateError::RayLeaves { row: 1 })
    );
    assert_eq!(
        ray(&[4, 0], &[0, 1]),
        Err(CertificateError::Infeasible { row: 0 })
    );
    assert!(matches!(
        ray(&[0, 0], &[0]),
        Err(CertificateError::WrongLength { .. })
    ));
    assert!(matches!(
        ray(&[0], &[0, 1]),
        Err(CertificateError::WrongLength { .. })
    ));
    // For a minimum the ray must decrease the objective: min -y along (0, 1), not (0, 0).
    let mut min = unb.clone();
    min.sense = Sense::Minimize;
    min.objective = qs(&[0, -1]);
    let min_ray = |r: &[i64]| {
        lp::verify(
            &min,
            &LpOutcome::Unbounded(UnboundedRay {
                x: qs(&[0, 0]),
                ray: qs(r),
            }),
        )
    };
    assert_eq!(min_ray(&[0, 1]), Ok(()));
    assert!(matches!(
        min_ray(&[1, 0]),
        Err(CertificateError::RayLeaves { .. })
    ));
    let mut flat = min.clone();
    flat.objective = qs(&[0, 1]);
    assert_eq!(
        lp::verify(
            &flat,
            &LpOutcome::Unbounded(UnboundedRay {
                x: qs(&[0, 0]),
                ray: qs(&[0, 1]),
            })
        ),
        Err(CertificateError::RayNotImproving {
            slope: Box::new(q(1))
        })
    );
}

#[test]
fn inequality_form_certificates_verify() {
    // The cross-polytope |x| + |y| + |z| <= 1 in 3 dims (8 rows), maximise 2x + y.
    let mut rows = Vec::new();
    for s in 0..8 {
        let a: Vec<i64> = (0..3)
            .map(|b| if s >> b & 1 == 1 { -1 } else { 1 })
            .collect();
        rows.push((qs(&a), q(1)));
    }
    let c = qs(&[2, 1, 0]);
    let outcome = lp::maximize_inequalities(&c, &rows);
    lp::verify_inequalities(&c, &rows, &outcome).unwrap();
    let LpOutcome::Optimal(s) = outcome else {
        panic!("expected optimal, got {outcome:?}");
    };
    assert_eq!(s.value, q(2));
    // The same checks apply in this form: a wrong value, a dual too few, a row too short.
    let mut bad = s.clone();
    bad.value = q(3);
    assert!(matches!(
        lp::verify_inequalities(&c, &rows, &LpOutcome::Optimal(bad)),
        Err(CertificateError::Value { .. })
    ));
    let mut bad = s.clone();
    bad.duals.pop();
    assert!(matches!(
        lp::verify_inequalities(&c, &rows, &LpOutcome::Optimal(bad)),
        Err(CertificateError::WrongLength {
            found: 7,
            expected: 8,
            ..
        })
    ));
    let mut short = rows.clone();
    short[3].0.pop();
    assert!(matches!(
        lp::verify_inequalities(&c, &short, &LpOutcome::Optimal(s)),
        Err(CertificateError::WrongLength {
            found: 2,
            expected: 3,
            ..
        })
    ));
    // Infeasible in this form: x <= -1 and -x <= 0; 1 * both gives 0 <= -1.
    let rows = vec![(qs(&[1]), q(-1)), (qs(&[-1]), q(0))];
    let farkas = |m: &[i64]| {
        lp::verify_inequalities(
            &qs(&[1]),
            &rows,
            &LpOutcome::Infeasible(FarkasCertificate { multipliers: qs(m) }),
        )
    };
    assert_eq!(farkas(&[1, 1]), Ok(()));
    assert_eq!(farkas(&[-1, -1]), Err(sign_error(0, -1)));
    assert!(matches!(
        farkas(&[1]),
        Err(CertificateError::WrongLength {
            found: 1,
            expected: 2,
            ..
        })
    ));
}
