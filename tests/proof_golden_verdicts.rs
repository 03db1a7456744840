//! Golden single-grasp verdict proofs (kind `grasp-verdict`), one per verdict: each is
//! rebuilt from a corpus contact file (`corpus/grasps/`) by the exact verdict and the proof
//! writer, compared byte for byte with `proofs/grasp-NAME.proof.json` (set
//! CERTIFY_GRASP_REGENERATE=1 to rewrite), and checked with the expected claim.
//!
//! The expected verdicts are known independently of the code:
//! - `tetrahedron-centres`: the four face centres of the regular tetrahedron with mu = 1/2;
//!   the normals meet at the centre and positively span R^3, so the normal forces are in
//!   non-marginal equilibrium, and the contacts are not collinear: force closure
//!   (Proposition 1).
//! - `cube-antipodal`: two opposite contacts on a cube; opposite normal forces balance, but
//!   no contact force has a moment about the line through the two contacts, so a torque
//!   about it is never resisted: marginal.
//! - `cube-one-face`: three contacts on the bottom face; every force has a positive z
//!   component (each pyramid edge is N + tangential, N = (0, 0, 1)), so h = (0, 0, 1, 0, 0,
//!   0) has h . w > 0 for every wrench: no equilibrium.

use certify_grasp::check::{check_file, sha256_hex};
use certify_grasp::formats::contacts::read_contact_file;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::verdict::decide_grasp;
use certify_grasp::proof::types::{
    point, ObjectRef, CLAIM_GRASP_FORCE_CLOSURE, CLAIM_GRASP_MARGINAL, CLAIM_GRASP_NONE,
};
use certify_grasp::proof::writer::{grasp_verdict_proof, object_format, to_bytes, write_proof};
use certify_grasp::proof::Proof;
use std::path::{Path, PathBuf};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Builds the verdict proof of `corpus/grasps/NAME.json`; the object, if the contact file
/// names one, is recorded relative to `proofs/`.
fn build(name: &str) -> Proof {
    let file = repo(&format!("corpus/grasps/{name}.json"));
    let value: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let base = file.parent().unwrap();
    let parsed = read_contact_file(&file).unwrap();
    let certificate = decide_grasp(&parsed.grasp).unwrap();
    let object = value["object"].as_str().map(|relative| {
        let path = base.join(relative);
        let object = load_object(&path).unwrap();
        let recorded = relative.strip_prefix("../").unwrap();
        ObjectRef {
            path: format!("../corpus/{recorded}"),
            format: object_format(&path).unwrap(),
            sha256: sha256_hex(&std::fs::read(&path).unwrap()),
            centre_of_mass: point(object.centre_of_mass.0.clone()),
        }
    });
    Proof::GraspVerdict(Box::new(grasp_verdict_proof(
        &parsed.grasp,
        &certificate,
        object,
    )))
}

fn assert_golden(name: &str, verdict: &str, claim: &str) {
    let proof = build(name);
    let Proof::GraspVerdict(p) = &proof else {
        unreachable!("build returns a grasp-verdict proof")
    };
    assert_eq!(p.verdict, verdict);
    let path = repo(&format!("proofs/grasp-{name}.proof.json"));
    if std::env::var_os("CERTIFY_GRASP_REGENERATE").is_some() {
        write_proof(&path, &proof).unwrap();
    }
    let committed = std::fs::read(&path).unwrap();
    assert!(
        committed == to_bytes(&proof),
        "{} differs from the writer's output",
        path.display()
    );
    assert_eq!(
        check_file(&path, None).unwrap().claims,
        vec![claim.to_string()]
    );
}

#[test]
fn force_closure_verdict_proof_is_golden() {
    assert_golden(
        "tetrahedron-centres",
        "force-closure",
        CLAIM_GRASP_FORCE_CLOSURE,
    );
}

#[test]
fn marginal_verdict_proof_is_golden() {
    assert_golden("cube-antipodal", "marginal", CLAIM_GRASP_MARGINAL);
}

#[test]
fn none_verdict_proof_is_golden() {
    assert_golden("cube-one-face", "none", CLAIM_GRASP_NONE);
}
