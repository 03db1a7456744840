//! The `check` subcommand as a user runs it: VERIFIED / exit 0 and the whole claim for the
//! golden proofs, REJECTED / exit 1 naming the file for a proof whose claim fails, and
//! exit 2 with a message naming the file for anything that is not a proof this checker
//! reads (missing, truncated, not UTF-8, another version) or an object it cannot read.

use std::path::PathBuf;
use std::process::Command;

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Exit code, stdout, stderr.
fn check(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .arg("check")
        .args(args)
        .output()
        .unwrap();
    let text = |b: Vec<u8>| String::from_utf8(b).unwrap();
    (
        out.status.code().unwrap_or(-1),
        text(out.stdout),
        text(out.stderr),
    )
}

#[test]
fn verified_repeats_the_whole_claim() {
    let path = repo("proofs/tetrahedron-small-box.proof.json");
    let (code, out, _) = check(&[path.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "VERIFIED");
    let sha = certify_grasp::check::sha256_hex(
        &std::fs::read(repo("corpus/objects/tetrahedron.off")).unwrap(),
    );
    assert_eq!(
        lines[1],
        format!("object: ../corpus/objects/tetrahedron.off (off, SHA-256 {sha})")
    );
    assert_eq!(lines[2], "centre of mass: (0, 0, 0)");
    assert_eq!(lines[3], "mu = 1/4, m = 4");
    assert_eq!(
        lines[4],
        "region 1: every grasp in the box is in non-marginal equilibrium and in force closure"
    );
    assert_eq!(lines[5], "  faces 0 1 2 3, signs ++++");
    // docs/PROOF_FORMAT.md's worked example: face 0 has origin (1, -1, -1), u = (0, 2, 2),
    // v = (-2, -1, 1), and the rectangle a in [19/40, 21/40], b in [32/105, 38/105]; its
    // corner (a-, b-) is (41/105, -149/420, 107/420), computed there by hand, and (a+, b-)
    // is that plus (1/20) u = (0, 1/10, 1/10).
    assert_eq!(
        lines[6],
        "  contact 0: face 0, a in [19/40, 21/40], b in [32/105, 38/105]"
    );
    assert!(
        lines[7]
            .starts_with("    corners (41/105, -149/420, 107/420) (41/105, -107/420, 149/420) "),
        "{}",
        lines[7]
    );
    assert_eq!(lines.len(), 5 + 1 + 4 * 2, "{out}");
}

#[test]
fn region_numbers_are_those_of_the_file_names() {
    let path = repo("proofs/tetrahedron-plan-region-2.proof.json");
    let (code, out, _) = check(&[path.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("\nregion 2: every grasp"), "{out}");
}

#[test]
fn a_single_grasp_verdict_repeats_its_contacts() {
    let path = repo("proofs/grasp-cube-one-face.proof.json");
    let (code, out, _) = check(&[path.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("\nthe grasp is not in equilibrium\n"), "{out}");
    // The contact file's pyramid about the normal (0, 0, 1) at mu = 1/2, m = 4: edges on
    // the diagonals, each tangential component just below sqrt(mu^2 / 2) = 0.353553...
    assert!(
        out.contains("  contact 0: point (1/4, 1/4, 0), directions (-7071/20000, 7071/20000, 1) "),
        "{out}"
    );
}

#[test]
fn object_override_is_hash_checked() {
    let path = repo("proofs/tetrahedron-small-box.proof.json");
    let same = repo("corpus/objects/tetrahedron.off");
    let (code, _, _) = check(&[path.to_str().unwrap(), "--object", same.to_str().unwrap()]);
    assert_eq!(code, 0);
    let other = repo("corpus/objects/octahedron.off");
    let (code, out, _) = check(&[path.to_str().unwrap(), "--object", other.to_str().unwrap()]);
    assert_eq!(code, 1);
    let expected = format!("REJECTED\n{}: object: SHA-256", path.display());
    assert!(out.starts_with(&expected), "{out}");
}

#[test]
fn a_rejected_claim_exits_1_naming_the_file() {
    let path = repo("proofs/rejected/v2-forces-not-zero.json");
    let (code, out, err) = check(&[path.to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    let expected = format!(
        "REJECTED\n{}: region 1, vertex 7: force sum is",
        path.display()
    );
    assert!(out.starts_with(&expected), "{out}");
}

#[test]
fn a_file_that_is_not_a_proof_exits_2_naming_the_file() {
    for (name, message) in [
        ("truncated", "not a complete JSON document"),
        ("not-utf8", "not UTF-8 text"),
        ("version-1", "version 1 is no longer read"),
        ("unknown-version", "unknown version 4"),
        ("v3-with-forces", "version 3 records no forces"),
        (
            "huge-number",
            "a string of 10001 characters; the limit is 10000",
        ),
    ] {
        let path = repo(&format!("proofs/malformed/{name}.json"));
        let (code, out, err) = check(&[path.to_str().unwrap()]);
        assert_eq!(code, 2, "{name}: {out}{err}");
        assert!(out.is_empty(), "{name}: {out}");
        let expected = format!("{}: not a proof this checker reads: ", path.display());
        assert!(
            err.contains(&expected) && err.contains(message),
            "{name}: {err}"
        );
    }
}

#[test]
fn a_missing_file_is_an_error() {
    let (code, out, err) = check(&["/nonexistent/proof.json"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("/nonexistent/proof.json"), "{err}");
}
