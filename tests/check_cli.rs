//! The `check` subcommand as a user runs it: VERIFIED / exit 0 for the golden proof,
//! REJECTED / exit 1 for adversarial ones (truncated and unknown-version files included),
//! exit 2 for a file that cannot be read.

use std::path::PathBuf;
use std::process::Command;

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn check(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .arg("check")
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8(out.stdout).unwrap();
    (out.status.code().unwrap_or(-1), stdout)
}

#[test]
fn golden_proof_is_verified_with_its_claim() {
    let path = repo("proofs/tetrahedron-small-box.proof.json");
    let (code, out) = check(&[path.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert!(out.starts_with("VERIFIED\n"));
    assert!(out.contains(
        "region 0: every grasp in the box is in non-marginal equilibrium and in force closure"
    ));
}

#[test]
fn object_override_is_hash_checked() {
    let path = repo("proofs/tetrahedron-small-box.proof.json");
    let same = repo("corpus/objects/tetrahedron.off");
    let (code, _) = check(&[path.to_str().unwrap(), "--object", same.to_str().unwrap()]);
    assert_eq!(code, 0);
    let other = repo("corpus/objects/octahedron.off");
    let (code, out) = check(&[path.to_str().unwrap(), "--object", other.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(out.starts_with("REJECTED\nobject: SHA-256"), "{out}");
}

#[test]
fn truncated_and_unknown_version_files_are_rejected_not_errors() {
    for name in ["truncated", "unknown-version", "forces-not-zero"] {
        let path = repo(&format!("proofs/rejected/{name}.json"));
        let (code, out) = check(&[path.to_str().unwrap()]);
        assert_eq!(code, 1, "{name}: {out}");
        assert!(out.starts_with("REJECTED\n"), "{name}: {out}");
    }
}

#[test]
fn a_missing_file_is_an_error() {
    let (code, out) = check(&["/nonexistent/proof.json"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
}
