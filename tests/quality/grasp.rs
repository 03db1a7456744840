//! The exact epsilon of grasps (`quality::epsilon`) against what physics and a float
//! computation say: zero exactly when not force closure, equal to a float brute force over
//! facets where that is far from zero, L-infinity at least L1 (its set contains L1's), more
//! forces never less, and nothing changes when the grasp is translated or scaled with its
//! torque frame.

use certify_grasp::formats::contacts::{build_grasp, ContactSpec, Friction};
use certify_grasp::grasp::verdict::{self, Verdict};
use certify_grasp::grasp::wrench::Wrench;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::quality::{self, ForceContact, Metric, QualityCertificate, TorqueFrame};
use proptest::prelude::*;

fn q(n: i64, d: i64) -> Q {
    Q::from_int(n) / Q::from_int(d)
}

/// Unit-force contacts at `points` with inward `normals`, pyramids of `m` sides in the
/// cone of `mu`.
fn contacts(points: &[[i64; 3]], normals: &[[i64; 3]], mu: &Q, m: usize) -> Vec<ForceContact> {
    let specs: Vec<ContactSpec> = points
        .iter()
        .zip(normals)
        .map(|(p, n)| ContactSpec::Normal {
            point: Vec3::from_ints(p[0], p[1], p[2]),
            normal: Vec3::from_ints(n[0], n[1], n[2]),
        })
        .collect();
    let friction = Friction {
        mu: Some(mu.clone()),
        cone: m,
    };
    let parsed = build_grasp(&specs, &friction, None).expect("a grasp");
    quality::force_contacts(&parsed.grasp, &parsed.each_cone).expect("unit forces")
}

fn frame() -> TorqueFrame {
    TorqueFrame::new(Vec3::zero(), Q::from_int(3)).unwrap()
}

/// The float L1 epsilon (brute force over facets, `float::quality`).
fn float_epsilon_l1(points: &[[f64; 6]]) -> f64 {
    certify_grasp::float::quality::epsilon_l1_brute_force(points)
}

fn float_points(contacts: &[ForceContact], frame: &TorqueFrame) -> Vec<[f64; 6]> {
    quality::wrenches(contacts, frame)
        .iter()
        .map(|w| std::array::from_fn(|c| w[c].to_f64()))
        .collect()
}

/// Four contacts on the faces of the cube [-2, 2]^3 with inward normals.
fn cube_grasp() -> impl Strategy<Value = (Vec<[i64; 3]>, Vec<[i64; 3]>)> {
    let contact = (0usize..6, -1i64..=1, -1i64..=1).prop_map(|(face, s, t)| {
        let axis = face / 2;
        let sign = if face.is_multiple_of(2) { 1 } else { -1 };
        let mut p = [s, t, s - t];
        p[axis] = 2 * sign;
        let mut n = [0, 0, 0];
        n[axis] = -sign;
        (p, n)
    });
    prop::collection::vec(contact, 4).prop_map(|cs| cs.into_iter().unzip())
}

#[test]
fn the_tetrahedron_face_centres_have_the_float_epsilon() {
    let points = [[-1, -1, -1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]];
    let normals = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]];
    let cs = contacts(&points, &normals, &q(1, 2), 4);
    let e = quality::epsilon(&cs, &frame(), Metric::L1).unwrap();
    let float = float_epsilon_l1(&float_points(&cs, &frame()));
    assert!(e.epsilon_squared.is_positive());
    let exact = e.approximate_epsilon();
    assert!((exact - float).abs() <= 1e-9 * float, "{exact} vs {float}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Zero exactly when the unit wrenches are not force closure; otherwise the float
    /// brute force agrees to 1e-9 relative.
    #[test]
    fn l1_epsilon_is_zero_exactly_without_force_closure_and_agrees_with_floats(
        (points, normals) in cube_grasp(),
        mu in 1i64..=4,
        m in 3usize..=4,
    ) {
        let cs = contacts(&points, &normals, &q(mu, 4), m);
        let e = quality::epsilon(&cs, &frame(), Metric::L1).unwrap();
        let wrenches: Vec<Wrench> = quality::wrenches(&cs, &frame()).into_iter().map(Wrench).collect();
        let closure = verdict::decide(&wrenches).unwrap().verdict() == Verdict::ForceClosure;
        prop_assert_eq!(e.epsilon_squared.is_positive(), closure);
        prop_assert_eq!(matches!(e.certificate, QualityCertificate::Zero(_)), !closure);
        let float = float_epsilon_l1(&float_points(&cs, &frame()));
        if closure {
            let exact = e.approximate_epsilon();
            prop_assert!((exact - float).abs() <= 1e-9 * float.max(1e-300), "{} vs {}", exact, float);
        }
    }

    /// The L-infinity set contains the L1 set, so its epsilon is at least L1's; adding the
    /// normal force to a contact never lowers either; translating the grasp with its
    /// centre, or scaling it with its torque scale, changes nothing.
    #[test]
    fn epsilon_obeys_containment_monotonicity_and_invariance(
        (points, normals) in cube_grasp(),
        shift in prop::array::uniform3(-5i64..=5),
        k in 1i64..=3,
    ) {
        let cs: Vec<ForceContact> = contacts(&points[..3], &normals[..3], &q(1, 2), 3);
        let f = frame();
        let l1 = quality::epsilon(&cs, &f, Metric::L1).unwrap().epsilon_squared;
        let linf = quality::epsilon(&cs, &f, Metric::LInfinity).unwrap().epsilon_squared;
        prop_assert!(linf >= l1);
        let mut more = cs.clone();
        let n = &normals[0];
        let unit = Vec3::from_ints(n[0], n[1], n[2]);
        more[0].forces.push(unit);
        prop_assert!(quality::epsilon(&more, &f, Metric::L1).unwrap().epsilon_squared >= l1);
        let t = Vec3::from_ints(shift[0], shift[1], shift[2]);
        let k = Q::from_int(k) / Q::from_int(2);
        let moved: Vec<ForceContact> = cs
            .iter()
            .map(|c| ForceContact { point: c.point.add(&t).scale(&k), forces: c.forces.clone() })
            .collect();
        let moved_frame = TorqueFrame::new(t.scale(&k), &f.scale * &k).unwrap();
        prop_assert_eq!(quality::epsilon(&moved, &moved_frame, Metric::L1).unwrap().epsilon_squared, l1);
        prop_assert_eq!(
            quality::epsilon(&moved, &moved_frame, Metric::LInfinity).unwrap().epsilon_squared,
            linf
        );
    }
}
