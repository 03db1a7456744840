//! Force closure over a box whose rectangles reach the edges of their faces: the checker's
//! first certificate of item 6 (a contact triangle that never degenerates) accepts it,
//! where the second (rectangles apart from the other faces) cannot apply.

mod proof_support;

use certify_grasp::check::check_file;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::num::Q;
use certify_grasp::proof::types::MeshFormat;
use certify_grasp::proof::types::CLAIM_FORCE_CLOSURE;
use certify_grasp::proof::writer::{region_proof, write_proof, RegionInput};
use certify_grasp::proof::{read_proof, Proof};
use proof_support::{repo, OBJECT};

#[test]
fn a_box_touching_face_edges_keeps_the_force_closure_claim() {
    // Start from the plan's region 2 of the tetrahedron (signs +-++, contacts near the
    // corners), whose rectangles 0 and 3 end at b+ = -1/65783, and move those ends onto
    // the face edge b = 0 (the LP's own optimal box ends there).
    let golden = repo("proofs/tetrahedron-plan-region-2.proof.json");
    let Proof::Regions(proof) = read_proof(&std::fs::read(&golden).unwrap()).unwrap() else {
        unreachable!("a regions proof")
    };
    let region = &proof.regions[0];
    let mut bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
        let r = &region.rects[i];
        [&r.a[0], &r.a[1], &r.b[0], &r.b[1]].map(|x| x.0.clone())
    });
    for i in [0, 3] {
        assert_eq!(bounds[i][3], Q::new(-1, 65783).unwrap());
        bounds[i][3] = Q::zero();
    }
    let object = load_object(&repo(OBJECT)).unwrap();
    let bytes = std::fs::read(repo(OBJECT)).unwrap();
    // Every edge of a face of the tetrahedron is shared with another face of the
    // quadruple: edge b <= 0 of face 0 (and of face 3) is one of them.
    for i in [0, 3] {
        let face = &object.faces[region.faces[i]];
        assert!(face
            .edges
            .iter()
            .any(|e| e.ca.is_zero() && e.cb == Q::one() && e.rhs.is_zero()));
    }
    let mu = Q::new(1, 4).unwrap();
    let pyramids: Vec<Pyramid> = region
        .faces
        .iter()
        .map(|&f| inscribed_pyramid(&object.faces[f], &mu, 4).unwrap())
        .collect();
    let input = RegionInput {
        object: &object,
        object_path: "../../../corpus/objects/tetrahedron.off",
        object_format: MeshFormat::Off,
        object_bytes: &bytes,
        mu: &mu,
        number: 1,
        faces: region.faces,
        signs: region.signs,
        pyramids: std::array::from_fn(|i| &pyramids[i]),
        bounds,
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
}
