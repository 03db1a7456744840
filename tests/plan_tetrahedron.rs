//! The paper's tetrahedron: at mu = 1/2 P3 fails, and the answer says why and what would pass.
//! (Planning mu = 1/4, which finds the paper's five grasps in 2 s in release, takes minutes in
//! the test profile, so it is not run here yet; see README, Measurements.)

use std::process::Command;

fn binary() -> Command {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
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
