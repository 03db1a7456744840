//! Contour tracking agrees exactly (canonical facets) with Fourier-Motzkin and tuple
//! elimination: on random and degenerate polytopes, and on the concurrent-grasp polytopes
//! of the regular tetrahedron; and tuple elimination gives the same with and without the
//! float proposals of its facet tests.

use certify_grasp::grasp::concurrent::{concurrent_grasp_polytope, parse_signs};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid;
use certify_grasp::num::Q;
use certify_grasp::polytope::projection::contour::ContourError;
use certify_grasp::polytope::projection::lifted_facets::set_float_hints;
use certify_grasp::polytope::projection::{project, Method, ProjectionError};
use certify_grasp::polytope::{HPolytope, Inequality};
use proptest::prelude::*;
use std::path::Path;

fn q(n: i64) -> Q {
    Q::from_int(n)
}

fn row(coeffs: &[i64], rhs: i64) -> Inequality {
    Inequality {
        coeffs: coeffs.iter().map(|&c| q(c)).collect(),
        rhs: q(rhs),
    }
}

fn grasp_polytope(m: usize, signs: &str) -> HPolytope {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/tetrahedron.off");
    let object = load_object(&path).unwrap();
    let mu = Q::new(1, 4).unwrap();
    let pyramids: Vec<_> = object
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, m).unwrap())
        .collect();
    let signs = parse_signs(signs).unwrap();
    concurrent_grasp_polytope(&object, &[0, 1, 2, 3], &signs, &pyramids).unwrap()
}

/// Checks that the three methods agree; a contour error is accepted only where it is
/// right (a lower-dimensional projection, which FM reports with equalities).
fn assert_agree(p: &HPolytope, eliminate: &[usize]) {
    let fm = project(p, eliminate, Method::FourierMotzkin).unwrap();
    let tuple = project(p, eliminate, Method::Tuple).unwrap();
    assert_eq!(fm.polytope, tuple.polytope, "FM and tuple disagree");
    assert_contour_gives(p, eliminate, &fm.polytope);
}

/// Checks contour tracking against a projection computed by another method.
fn assert_contour_gives(p: &HPolytope, eliminate: &[usize], expected: &HPolytope) {
    match project(p, eliminate, Method::Contour) {
        Ok(contour) => {
            assert_eq!(&contour.polytope, expected, "contour tracking disagrees");
            assert_eq!(contour.stats.final_facets, expected.inequalities.len());
        }
        Err(ProjectionError::Contour(ContourError::LowerDimensional { .. })) => {
            assert!(
                !expected.equalities.is_empty(),
                "contour says flat, the other does not"
            );
        }
        Err(e) => panic!("contour failed: {e}"),
    }
}

/// Tuple elimination with and without the float proposals of its facet tests.
fn assert_same_without_float_hints(p: &HPolytope, eliminate: &[usize]) {
    set_float_hints(false);
    let exact = project(p, eliminate, Method::Tuple);
    set_float_hints(true);
    let hinted = project(p, eliminate, Method::Tuple);
    match (exact, hinted) {
        (Ok(a), Ok(b)) => assert_eq!(a.polytope, b.polytope, "the float hints changed facets"),
        (a, b) => assert_eq!(
            a.is_err(),
            b.is_err(),
            "the float hints changed the outcome"
        ),
    }
}

#[test]
fn tetrahedron_grasp_polytopes_are_the_same_without_float_hints() {
    for (m, signs) in [(4, "++++"), (4, "+-+-"), (5, "+++-")] {
        assert_same_without_float_hints(&grasp_polytope(m, signs), &[8, 9, 10]);
    }
}

// Fourier-Motzkin takes about ten seconds on m = 3 and half a minute on m = 4, so the suite
// runs all three methods on m = 3 only and contour against tuple elimination on more
// patterns (tests/polytope_tuple_contour.rs goes to m = 5); the projection benchmark
// compares all of m = 3..8.

#[test]
fn tetrahedron_grasp_polytope_m3_all_three_methods() {
    assert_agree(&grasp_polytope(3, "++++"), &[8, 9, 10]);
}

#[test]
fn tetrahedron_grasp_polytopes_contour_against_tuple() {
    for (m, signs) in [(3, "+++-"), (3, "+-+-"), (4, "++++")] {
        let p = grasp_polytope(m, signs);
        let tuple = project(&p, &[8, 9, 10], Method::Tuple).unwrap();
        assert_contour_gives(&p, &[8, 9, 10], &tuple.polytope);
    }
}

#[test]
fn empty_input_gives_the_empty_polytope() {
    let p = HPolytope {
        dim: 3,
        inequalities: vec![row(&[1, 0, 0], -1), row(&[-1, 0, 0], 0)],
        equalities: Vec::new(),
    };
    assert_agree(&p, &[0]);
}

/// The box `-2 <= x_i <= 2`.
fn box_rows(d: usize) -> Vec<Inequality> {
    let mut rows = Vec::new();
    for i in 0..d {
        for s in [1, -1] {
            let mut c = vec![0; d];
            c[i] = s;
            rows.push(row(&c, 2));
        }
    }
    rows
}

/// Random and degenerate bounded polytopes: random rows, rows through a common vertex,
/// duplicated and scaled rows, parallel pairs, a cross-polytope layer, inside a box.
fn random_polytope() -> impl Strategy<Value = (HPolytope, Vec<usize>)> {
    (3usize..=5)
        .prop_flat_map(|d| {
            let rows = proptest::collection::vec(
                (proptest::collection::vec(-2i64..=2, d), 0i64..=3, 0u8..6),
                1..=6,
            );
            let apex = proptest::collection::vec(-1i64..=1, d);
            (Just(d), rows, apex, 1usize..d, any::<bool>())
        })
        .prop_map(|(d, rows, apex, k, cross)| {
            let mut out = box_rows(d);
            if cross {
                for mask in 0..1usize << d {
                    let c: Vec<i64> = (0..d)
                        .map(|i| if mask >> i & 1 == 1 { -1 } else { 1 })
                        .collect();
                    out.push(row(&c, 3));
                }
            }
            for (coeffs, rhs, kind) in rows {
                if coeffs.iter().all(|&c| c == 0) {
                    continue;
                }
                let at_apex: i64 = coeffs.iter().zip(&apex).map(|(a, b)| a * b).sum();
                match kind {
                    0 | 1 if at_apex >= 0 => out.push(row(&coeffs, at_apex)),
                    2 => {
                        out.push(row(&coeffs, rhs));
                        let scaled: Vec<i64> = coeffs.iter().map(|c| 2 * c).collect();
                        out.push(row(&scaled, 2 * rhs));
                    }
                    3 => {
                        out.push(row(&coeffs, rhs));
                        let negated: Vec<i64> = coeffs.iter().map(|c| -c).collect();
                        out.push(row(&negated, rhs));
                    }
                    _ => out.push(row(&coeffs, rhs)),
                }
            }
            (
                HPolytope {
                    dim: d,
                    inequalities: out,
                    equalities: Vec::new(),
                },
                (d - k..d).collect(),
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn contour_agrees_with_fm_and_tuple((p, eliminate) in random_polytope()) {
        assert_agree(&p, &eliminate);
    }

    /// The float proposals of tuple elimination's facet tests never change its answer
    /// (other tests of this binary may run meanwhile with them off: same answers).
    #[test]
    fn tuple_elimination_is_the_same_without_float_hints((p, eliminate) in random_polytope()) {
        assert_same_without_float_hints(&p, &eliminate);
    }
}
