//! Known force-closure verdicts and P3 answers, each with its expected value derived by hand
//! in the comments, and every certificate re-verified.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid_about;
use certify_grasp::grasp::p3::{largest_p3_mu, p3_of_faces, p3_quadruples, P3Reason, P3Result};
use certify_grasp::grasp::verdict::{
    decide, decide_grasp, verify_certificate, Certificate, Verdict, VerdictError,
};
use certify_grasp::grasp::wrench::{Contact, Grasp, Wrench};
use certify_grasp::grasp::Object;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use std::path::Path;

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

fn v(x: i64, y: i64, z: i64) -> Vec3 {
    Vec3::from_ints(x, y, z)
}

fn vq(x: Q, y: Q, z: Q) -> Vec3 {
    Vec3::new(x, y, z)
}

/// Whether f is strictly inside the Coulomb cone of mu about n (the test's own check).
fn inside_cone(f: &Vec3, n: &Vec3, mu: &Q) -> bool {
    let fn_ = f.dot(n);
    fn_.is_positive() && f.norm_squared() * n.norm_squared() - &fn_ * &fn_ < mu * mu * &fn_ * &fn_
}

/// A four-sided pyramid built here, independently of the friction module: N +- r1 t1,
/// N +- r2 t2 with t1 = N x e_k, t2 = N x t1 and r_k = floor(64 mu |N| / |t_k|) / 64
/// minus 1/64, checked strictly inside the cone.
fn test_pyramid(n: &Vec3, mu: &Q) -> Vec<Vec3> {
    let k = (0..3).min_by_key(|&i| n.0[i].abs()).unwrap();
    let mut e = Vec3::zero();
    e.0[k] = Q::one();
    let t1 = n.cross(&e);
    let t2 = n.cross(&t1);
    let radius = |t: &Vec3| {
        // Largest j/64 with (j/64)^2 |t|^2 < mu^2 |N|^2, found by counting up.
        let bound = mu * mu * n.norm_squared();
        let mut j = 0;
        while q(j + 1, 64) * q(j + 1, 64) * t.norm_squared() < bound {
            j += 1;
        }
        q(j.max(1), 64)
    };
    let (r1, r2) = (radius(&t1), radius(&t2));
    let edges = vec![
        n.add(&t1.scale(&r1)),
        n.add(&t2.scale(&r2)),
        n.sub(&t1.scale(&r1)),
        n.sub(&t2.scale(&r2)),
    ];
    for e in &edges {
        assert!(
            inside_cone(e, n, mu),
            "test pyramid edge {e} outside the cone"
        );
    }
    edges
}

fn contact(point: Vec3, normal: Vec3, mu: &Q) -> Contact {
    let edges = test_pyramid(&normal, mu);
    Contact::new(point, edges)
}

/// Regular tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1): the face opposite vertex w
/// has centre -w/3 (the mean of the other three, since the four sum to 0) and inward
/// normal w.
fn tetrahedron_vertices() -> [Vec3; 4] {
    [v(1, 1, 1), v(1, -1, -1), v(-1, 1, -1), v(-1, -1, 1)]
}

fn tetrahedron_grasp(mu: &Q) -> Grasp {
    let contacts = tetrahedron_vertices()
        .iter()
        .map(|w| contact(w.scale(&q(-1, 3)), w.clone(), mu))
        .collect();
    Grasp::new(contacts)
}

fn decided(grasp: &Grasp) -> Certificate {
    let c = decide_grasp(grasp).expect("decide");
    assert_eq!(verify_certificate(&grasp.primitive_wrenches(), &c), Ok(()));
    c
}

/// Each normal w is the mean of its pyramid's edges (N +- r t cancel), so the forces
/// f_i = w_i are strictly positive combinations of the edges; they sum to 0 and their lines
/// all pass through the origin (centre -w/3 plus multiples of w), so the moments vanish:
/// non-marginal equilibrium with four non-collinear contacts, hence force closure
/// (Proposition 1).
#[test]
fn tetrahedron_face_centres_with_mu_half_are_force_closure() {
    let c = decided(&tetrahedron_grasp(&q(1, 2)));
    assert_eq!(c.verdict(), Verdict::ForceClosure);
}

/// The same grasp through the friction module's pyramids (m = 4 and m = 7).
#[test]
fn tetrahedron_face_centres_with_friction_module_pyramids() {
    for m in [3, 4, 7] {
        let contacts = tetrahedron_vertices()
            .iter()
            .map(|w| {
                let p = inscribed_pyramid_about(w, &w.cross(&v(1, 0, 0)), &q(1, 2), m).unwrap();
                Contact::new(w.scale(&q(-1, 3)), p.edges)
            })
            .collect();
        let c = decided(&Grasp::new(contacts));
        assert_eq!(c.verdict(), Verdict::ForceClosure, "m = {m}");
    }
}

/// Two antipodal contacts on the unit cube, on the line y = z = 1/2 along x. Every force
/// at either point has zero moment about that line, i.e. h . w = 0 for the line's dual
/// h = (0, 1/2, -1/2, 1, 0, 0) (checked below), so the rank is at most 5: not force
/// closure. The opposite normal forces (1,0,0) and (-1,0,0) are an equilibrium.
#[test]
fn antipodal_contacts_on_a_cube_are_marginal() {
    let mu = q(1, 2);
    let half = q(1, 2);
    let g = Grasp::new(vec![
        contact(vq(Q::zero(), half.clone(), half.clone()), v(1, 0, 0), &mu),
        contact(vq(Q::one(), half.clone(), half.clone()), v(-1, 0, 0), &mu),
    ]);
    let line_dual = [q(0, 1), q(1, 2), q(-1, 2), q(1, 1), q(0, 1), q(0, 1)];
    assert!(g
        .primitive_wrenches()
        .iter()
        .all(|w| w.dot(&line_dual).is_zero()));
    assert_eq!(decided(&g).verdict(), Verdict::Marginal);
}

/// Three contacts on the bottom face z = 0 of the cube (normal (0,0,1)): every force has
/// f_z > 0, so h = (0,0,1,0,0,0) is positive on all wrenches: no equilibrium.
#[test]
fn three_contacts_on_one_face_are_none() {
    let mu = q(1, 2);
    let g = Grasp::new(vec![
        contact(vq(q(1, 4), q(1, 4), Q::zero()), v(0, 0, 1), &mu),
        contact(vq(q(3, 4), q(1, 4), Q::zero()), v(0, 0, 1), &mu),
        contact(vq(q(1, 2), q(3, 4), Q::zero()), v(0, 0, 1), &mu),
    ]);
    assert_eq!(decided(&g).verdict(), Verdict::None);
}

fn unit(i: usize, s: i64) -> Wrench {
    let mut c: [Q; 6] = Default::default();
    c[i] = Q::from_int(s);
    Wrench(c)
}

/// Degenerate wrench systems, decided by hand:
/// - no wrenches: nothing to combine, so no equilibrium;
/// - a single zero wrench: 1 * 0 = 0 is an equilibrium, rank 0: marginal;
/// - +-e_1 .. +-e_5: a subspace of dimension 5 (all in the hyperplane x_6 = 0): marginal;
/// - e_1 .. e_6 and -(e_1 + .. + e_5): rank 6, the only zero combinations leave e_6 out
///   (its coefficient must be 0 in the 6th coordinate), so no strictly positive one:
///   marginal, and h = e_6 supports;
/// - e_1 .. e_6 and -(e_1 + .. + e_6): the simplex, force closure.
#[test]
fn degenerate_wrench_systems() {
    assert_eq!(decide(&[]).unwrap().verdict(), Verdict::None);
    assert_eq!(
        decide(&[Wrench(Default::default())]).unwrap().verdict(),
        Verdict::Marginal
    );
    let five: Vec<Wrench> = (0..5).flat_map(|i| [unit(i, 1), unit(i, -1)]).collect();
    assert_eq!(decide(&five).unwrap().verdict(), Verdict::Marginal);
    let mut almost: Vec<Wrench> = (0..6).map(|i| unit(i, 1)).collect();
    let mut minus = [
        -Q::one(),
        -Q::one(),
        -Q::one(),
        -Q::one(),
        -Q::one(),
        Q::zero(),
    ];
    almost.push(Wrench(minus.clone()));
    let c = decide(&almost).unwrap();
    assert_eq!(c.verdict(), Verdict::Marginal);
    assert_eq!(verify_certificate(&almost, &c), Ok(()));
    minus[5] = -Q::one();
    let mut simplex: Vec<Wrench> = (0..6).map(|i| unit(i, 1)).collect();
    simplex.push(Wrench(minus));
    let c = decide(&simplex).unwrap();
    assert_eq!(c.verdict(), Verdict::ForceClosure);
    assert_eq!(verify_certificate(&simplex, &c), Ok(()));
}

#[test]
fn tampered_certificates_are_rejected() {
    let g = tetrahedron_grasp(&q(1, 2));
    let w = g.primitive_wrenches();
    let c = decided(&g);
    let Certificate::ForceClosure { basis, multipliers } = c.clone() else {
        panic!("expected force closure, got {c:?}");
    };
    // One multiplier raised by 1: the combination becomes w_5, which is not zero.
    let mut changed = multipliers.clone();
    changed[5] += Q::one();
    let bad = Certificate::ForceClosure {
        basis,
        multipliers: changed,
    };
    assert!(matches!(
        verify_certificate(&w, &bad),
        Err(VerdictError::CombinationNotZero { .. })
    ));
    // A repeated basis index: determinant 0.
    let mut repeated = basis;
    repeated[1] = repeated[0];
    let bad = Certificate::ForceClosure {
        basis: repeated,
        multipliers: multipliers.clone(),
    };
    assert!(matches!(
        verify_certificate(&w, &bad),
        Err(VerdictError::SingularBasis { .. })
    ));
    // One multiplier dropped.
    let bad = Certificate::ForceClosure {
        basis,
        multipliers: multipliers[1..].to_vec(),
    };
    assert!(matches!(
        verify_certificate(&w, &bad),
        Err(VerdictError::WrongLength { .. })
    ));
    // Claiming "none" with the force direction of one contact: some wrench is negative on it.
    let bad = Certificate::None {
        separating: [q(1, 1), q(1, 1), q(1, 1), q(0, 1), q(0, 1), q(0, 1)],
    };
    assert!(matches!(
        verify_certificate(&w, &bad),
        Err(VerdictError::SeparatorViolated { .. })
    ));
    // A tampered JSON certificate is rejected the same way: multiplier 0 doubled.
    let mut value: serde_json::Value = serde_json::from_str(&c.to_json()).unwrap();
    let doubled = Q::parse(value["multipliers"][0].as_str().unwrap()).unwrap() * Q::from_int(2);
    value["multipliers"][0] = serde_json::Value::String(doubled.to_string());
    let parsed = Certificate::from_json(&value.to_string()).unwrap();
    assert!(verify_certificate(&w, &parsed).is_err());
}

fn corpus_object(name: &str) -> Object {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(name);
    load_object(&path).unwrap()
}

/// Whether some direction among the candidates has, in every pyramid, an edge e with
/// h . e >= 0: then those four edges lie in a closed half-space and cannot positively span
/// R^3, so P3 fails (a witness independent of the cofactor code).
fn half_space_witness(pyramids: &[Vec<Vec3>], candidates: &[Vec3]) -> bool {
    candidates.iter().any(|h| {
        !h.is_zero()
            && pyramids
                .iter()
                .all(|p| p.iter().any(|e| !h.dot(e).is_negative()))
    })
}

/// The tetrahedron's normals w_i have w_i . w_j = -1 for i != j, |w|^2 = 3, so the angle
/// between two normals is arccos(-1/3) = 90 + 19.47 degrees. P3 for the true cones fails
/// iff some h has angle(h, w_i) <= 90 + theta for all i; the best h is a normal itself
/// (max angle 109.47 = 90 + 19.47 degrees), so P3 holds iff theta < 19.47 degrees,
/// tan(theta) = mu < tan(19.47) = (1/3) / sqrt(8/9) = 1/(2 sqrt 2) = 0.3535...
/// At mu = 1/4 < 0.3535 the cones pass, and the inscribed pyramids lie inside them.
#[test]
fn tetrahedron_p3_passes_at_a_quarter_and_fails_at_a_half() {
    let t = corpus_object("tetrahedron.off");
    assert_eq!(t.faces.len(), 4);
    assert!(p3_of_faces(&t, [0, 1, 2, 3], &q(1, 4), 4).unwrap().holds());
    let half = p3_of_faces(&t, [0, 1, 2, 3], &q(1, 2), 4).unwrap();
    assert!(!half.holds(), "{half:?}");
    // Independent witness of the failure at 1/2: h among the normals and their pair sums.
    let pyramids: Vec<Vec<Vec3>> = t
        .faces
        .iter()
        .map(|f| {
            certify_grasp::grasp::friction::inscribed_pyramid(f, &q(1, 2), 4)
                .unwrap()
                .edges
        })
        .collect();
    let mut candidates = Vec::new();
    for a in &t.faces {
        candidates.push(a.normal.clone());
        candidates.push(a.normal.neg());
        for b in &t.faces {
            candidates.push(a.normal.add(&b.normal));
        }
    }
    assert!(half_space_witness(&pyramids, &candidates));
    assert_eq!(p3_quadruples(&t, &q(1, 4), 4).unwrap(), vec![[0, 1, 2, 3]]);
    assert!(p3_quadruples(&t, &q(1, 2), 4).unwrap().is_empty());
}

/// The bisection result mu' holds P3 and some mu'' <= mu' + precision fails. Since P3 holds
/// for every mu < 1/(2 sqrt 2) (see above), mu' + precision >= 1/(2 sqrt 2), i.e.
/// 8 (mu' + precision)^2 >= 1; and mu' < 1/2 since P3 fails at 1/2.
#[test]
fn largest_p3_mu_of_the_tetrahedron_is_near_the_cone_bound() {
    let t = corpus_object("tetrahedron.off");
    let precision = q(1, 1000);
    let mu = largest_p3_mu(&t, [0, 1, 2, 3], &q(1, 2), 4, &precision)
        .unwrap()
        .expect("some mu' works");
    assert!(mu < q(1, 2));
    let up = &mu + &precision;
    assert!(Q::from_int(8) * &up * &up >= Q::one(), "mu' = {mu}");
    assert!(p3_of_faces(&t, [0, 1, 2, 3], &mu, 4).unwrap().holds());
    // At mu = 1/4 P3 already holds: the answer is mu itself.
    assert_eq!(
        largest_p3_mu(&t, [0, 1, 2, 3], &q(1, 4), 4, &precision).unwrap(),
        Some(q(1, 4))
    );
}

/// Cube normals are +-e_x, +-e_y, +-e_z; any four of them lie in a closed half-space (see
/// the unit test in p3.rs), so no quadruple, and the failure names the normals.
#[test]
fn a_cube_has_no_p3_quadruple() {
    let cube = corpus_object("cube.off");
    assert_eq!(cube.faces.len(), 6);
    assert!(p3_quadruples(&cube, &q(1, 2), 4).unwrap().is_empty());
    assert!(largest_p3_mu(&cube, [0, 1, 2, 3], &q(1, 2), 4, &q(1, 100))
        .unwrap()
        .is_none());
    match p3_of_faces(&cube, [0, 1, 2, 5], &q(1, 10), 4).unwrap() {
        P3Result::Fails(f) => {
            assert_eq!(f.reason, P3Reason::NormalsDoNotSpan);
            assert!(f.to_string().contains("normals do not positively span"));
        }
        other => panic!("expected failure, got {other:?}"),
    }
}
