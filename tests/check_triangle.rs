//! Force closure over a box whose rectangles reach the edges of their faces: the checker's
//! first certificate of item 6 (a contact triangle that never degenerates) accepts it,
//! where the second (rectangles apart from the other faces) cannot apply.

mod proof_support;

use certify_grasp::check::check_file;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{pattern_polytope, project_pattern, pyramids};
use certify_grasp::plan::record::sign_patterns;
use certify_grasp::polytope::projection::Method;
use certify_grasp::polytope::Inequality;
use certify_grasp::proof::types::MeshFormat;
use certify_grasp::proof::types::CLAIM_FORCE_CLOSURE;
use certify_grasp::proof::writer::{region_proof, write_proof, RegionInput};
use certify_grasp::proof::Proof;
use certify_grasp::regions::box_lp::{build_region_lp, lower_var, VertexRows, Weights, NUM_VARS};
use certify_grasp::regions::solve::{solve_region_lp, Hint};
use proof_support::{repo, OBJECT};

#[test]
fn a_box_touching_face_edges_keeps_the_force_closure_claim() {
    // On the tetrahedron (mu = 1/4, m = 4), for each pattern, the widest box whose first
    // rectangle starts on the edge b = 0 of its face (an edge shared with another face of
    // the quadruple: every edge of a tetrahedron is); the first pattern with such a box
    // of positive size is proved and checked.
    let object = load_object(&repo(OBJECT)).unwrap();
    let bytes = std::fs::read(repo(OBJECT)).unwrap();
    let faces = [0, 1, 2, 3];
    let face = &object.faces[0];
    assert!(face
        .edges
        .iter()
        .any(|e| e.ca.is_zero() && e.cb == -Q::one() && e.rhs.is_zero()));
    let mu = Q::new(1, 4).unwrap();
    let pyramids = pyramids(&object, &faces, &mu, 4).unwrap();
    let face_refs = faces.map(|f| &object.faces[f]);
    let widest = Weights {
        wu: Q::one(),
        wv: Q::zero(),
    };
    let mut proved = 0;
    for signs in sign_patterns() {
        let polytope = pattern_polytope(&object, &faces, &signs, &pyramids).unwrap();
        let Ok(projected) = project_pattern(&polytope, Method::Tuple) else {
            continue;
        };
        let Ok(mut lp) = build_region_lp(
            &projected,
            face_refs,
            &object.centre_of_mass,
            &widest,
            VertexRows::All,
        ) else {
            continue;
        };
        // b1- <= 0; with the face's own edge b >= 0 the rectangle starts on b = 0.
        let mut coeffs = vec![Q::zero(); NUM_VARS];
        coeffs[lower_var(1)] = Q::one();
        lp.core.push(lp.rows.len());
        lp.rows.push(Inequality {
            coeffs,
            rhs: Q::zero(),
        });
        let Ok(solution) = solve_region_lp(&lp, Hint::None) else {
            continue;
        };
        if !solution.u.is_positive() {
            continue;
        }
        let b = &solution.grasp_box;
        assert!(b.lower[1].is_zero());
        let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
            [
                &b.lower[2 * i],
                &b.upper[2 * i],
                &b.lower[2 * i + 1],
                &b.upper[2 * i + 1],
            ]
            .map(Q::clone)
        });
        let input = RegionInput {
            object: &object,
            object_path: "../../../corpus/objects/tetrahedron.off",
            object_format: MeshFormat::Off,
            object_bytes: &bytes,
            mu: &mu,
            number: 1,
            faces,
            signs,
            pyramids: std::array::from_fn(|i| &pyramids[i]),
            bounds,
            quality: None,
        };
        let built = region_proof(&input).unwrap();
        assert_eq!(built.regions[0].claim, CLAIM_FORCE_CLOSURE);
        // And the file passes the checker read back from disk.
        let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("check_triangle");
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("touching.proof.json");
        write_proof(&path, &Proof::Regions(Box::new(built))).unwrap();
        let claims = check_file(&path, Some(&repo(OBJECT))).unwrap().claims;
        assert_eq!(claims, vec![format!("region 1: {CLAIM_FORCE_CLOSURE}")]);
        proved += 1;
        break;
    }
    assert_eq!(proved, 1, "no pattern has a box on the edge b = 0");
}
