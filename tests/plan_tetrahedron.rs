//! The paper's tetrahedron (section 4.2, figure 11): with P3 holding, planning finds five
//! concurrent grasps, one with the focus point in all four internal cones and four with it in
//! exactly one external cone. Every region's proof must pass the independent checker.

use std::path::Path;
use std::process::Command;

fn binary() -> Command {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
}

fn plan(out: &Path, extra: &[&str]) -> serde_json::Value {
    let status = binary()
        .args(["plan", "corpus/objects/tetrahedron.off", "--quiet", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .expect("the binary runs");
    assert_eq!(
        status.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let result = std::fs::read(out.join("result.json")).expect("result.json is written");
    serde_json::from_slice(&result).expect("result.json is JSON")
}

fn region_sign_patterns(result: &serde_json::Value) -> Vec<String> {
    let text = result.to_string();
    let mut patterns: Vec<String> = ["++++", "-+++", "+-++", "++-+", "+++-"]
        .iter()
        .filter(|p| text.contains(&format!("\"{p}\"")))
        .map(|p| p.to_string())
        .collect();
    patterns.sort();
    patterns
}

fn assert_every_proof_verifies(out: &Path) {
    let mut proofs: Vec<_> = std::fs::read_dir(out.join("regions"))
        .expect("regions are written")
        .map(|entry| entry.expect("readable").path())
        .collect();
    proofs.sort();
    assert_eq!(proofs.len(), 5, "five region proofs: {proofs:?}");
    for proof in proofs {
        let output = binary()
            .arg("check")
            .arg(&proof)
            .output()
            .expect("check runs");
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert_eq!(
            output.status.code(),
            Some(0),
            "{}: {stdout}",
            proof.display()
        );
        assert!(stdout.starts_with("VERIFIED"), "{stdout}");
    }
}

#[test]
fn tetrahedron_at_mu_one_quarter_has_the_papers_five_grasps() {
    let out = std::env::temp_dir().join(format!("cg-tetra-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let result = plan(&out, &["--mu", "1/4"]);
    let mut expected: Vec<String> = ["++++", "-+++", "+-++", "++-+", "+++-"]
        .iter()
        .map(|p| p.to_string())
        .collect();
    expected.sort();
    assert_eq!(region_sign_patterns(&result), expected);
    assert_every_proof_verifies(&out);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn tetrahedron_at_mu_one_half_fails_p3_and_says_what_would_pass() {
    let output = binary()
        .args([
            "plan",
            "corpus/objects/tetrahedron.off",
            "--quiet",
            "--mu",
            "1/2",
        ])
        .output()
        .expect("the binary runs");
    assert_eq!(
        output.status.code(),
        Some(0),
        "an empty result is an answer"
    );
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("fail P3 at mu = 1/2"), "{text}");
    assert!(text.contains("--shrink-cone"), "{text}");
}
