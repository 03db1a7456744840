//! The float hint changes nothing but speed: the exact answer with and without a starting
//! basis (from minilp, or deliberately wrong) is the same, and every certificate verifies.

use certify_grasp::float::lp as float;
use certify_grasp::linalg::Matrix;
use certify_grasp::lp::{self, LpOutcome};
use certify_grasp::num::Q;
use proptest::prelude::*;

type Rows = Vec<(Vec<Q>, Q)>;

fn q(n: i64) -> Q {
    Q::from_int(n)
}

/// Rows `a . x <= a . x0 + s` (s >= 0) around an interior point `x0` away from the origin,
/// plus some rows that may cut it off, so both feasible and infeasible problems occur.
fn problem() -> impl Strategy<Value = (Vec<Q>, Rows)> {
    (2usize..=5, 4usize..=16).prop_flat_map(|(n, m)| {
        let row = (
            proptest::collection::vec(-4i64..=4, n),
            0i64..=6,
            proptest::bool::weighted(0.1),
        );
        (
            proptest::collection::vec(-9i64..=9, n),
            proptest::collection::vec(-5i64..=5, n),
            proptest::collection::vec(row, m),
        )
            .prop_map(|(c, x0, rows)| {
                let rows = rows
                    .into_iter()
                    .map(|(a, s, cut)| {
                        let ax0: i64 = a.iter().zip(&x0).map(|(x, y)| x * y).sum();
                        let rhs = if cut { ax0 - 3 - s } else { ax0 + s };
                        (a.into_iter().map(q).collect(), q(rhs))
                    })
                    .collect();
                (c.into_iter().map(q).collect(), rows)
            })
    })
}

/// Whether the optimal duals prove the optimum unique: the rows with positive multipliers
/// have rank `n` (every optimum makes them tight, and they pin down one point).
fn unique_by_duals(rows: &Rows, duals: &[Q], n: usize) -> bool {
    let support: Vec<Vec<Q>> = rows
        .iter()
        .zip(duals)
        .filter(|(_, y)| y.is_positive())
        .map(|(r, _)| r.0.clone())
        .collect();
    !support.is_empty() && Matrix::from_rows(support).is_ok_and(|m| m.rank() == n)
}

fn assert_same(c: &[Q], rows: &Rows, plain: &LpOutcome, hinted: &LpOutcome) {
    lp::verify_inequalities(c, rows, plain).unwrap();
    lp::verify_inequalities(c, rows, hinted).unwrap();
    match (plain, hinted) {
        (LpOutcome::Optimal(a), LpOutcome::Optimal(b)) => {
            assert_eq!(a.value, b.value);
            if unique_by_duals(rows, &a.duals, c.len()) {
                assert_eq!(a.x, b.x);
            }
        }
        (LpOutcome::Infeasible(_), LpOutcome::Infeasible(_))
        | (LpOutcome::Unbounded(_), LpOutcome::Unbounded(_)) => {}
        _ => panic!("outcomes differ: {plain:?} vs {hinted:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn float_hint_gives_the_same_answer((c, rows) in problem()) {
        let plain = lp::maximize_inequalities(&c, &rows);
        let hinted = float::maximize_inequalities_hinted(&c, &rows);
        assert_same(&c, &rows, &plain, &hinted);
    }

    #[test]
    fn wrong_hints_give_the_same_answer(
        (c, rows) in problem(),
        hint in proptest::collection::vec(0usize..40, 0..8),
    ) {
        let plain = lp::maximize_inequalities(&c, &rows);
        let hinted = lp::maximize_inequalities_from(&c, &rows, &hint);
        assert_same(&c, &rows, &plain, &hinted);
    }
}

#[test]
fn general_problem_with_hint_matches() {
    // max 3x + 2y s.t. x + y <= 4, x + 3y <= 7, x <= 3 (bound), x, y >= 0: optimum at
    // (3, 1) with value 11, only x + y <= 4 and x <= 3 tight, so the duals (2 and 1) are
    // unique too and the whole outcome must be identical.
    let mut problem = lp::LinearProgram::new(2);
    problem.objective = vec![q(3), q(2)];
    for (a, b) in [([1, 1], 4), ([1, 3], 7)] {
        problem.constraints.push(lp::Constraint {
            coeffs: a.iter().map(|&v| q(v)).collect(),
            relation: lp::Relation::LessEq,
            rhs: q(b),
        });
    }
    problem.lower = vec![Some(q(0)), Some(q(0))];
    problem.upper = vec![Some(q(3)), None];
    let hint = float::basis_hint(&problem).unwrap();
    let with_hint = float::solve_with_hint(&problem, &hint);
    let without = lp::solve(&problem);
    lp::verify(&problem, &with_hint).unwrap();
    lp::verify(&problem, &without).unwrap();
    assert_eq!(with_hint, without);
    match without {
        LpOutcome::Optimal(s) => {
            assert_eq!(s.x, vec![q(3), q(1)]);
            assert_eq!(s.value, q(11));
        }
        other => panic!("expected optimal, got {other:?}"),
    }
    let fl = float::solve_float(&problem).unwrap();
    assert_eq!(fl.status, float::FloatStatus::Optimal);
    assert!((fl.value - 11.0).abs() < 1e-6);
}
