//! The paper's tetrahedron (section 4.2, figure 11). At mu = 1/4 with m = 4, P3 holds and
//! planning finds five concurrent grasps: one with the focus point in all four internal
//! cones and four with it in exactly one external cone. Every region's proof must pass the
//! independent checker. At mu = 1/2, P3 fails and the answer says why and what would pass.

use certify_grasp::check::check_file;
use certify_grasp::num::Q;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

const TETRAHEDRON: &str = "corpus/objects/tetrahedron.off";

fn binary() -> Command {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
}

fn plan(out: &Path, extra: &[&str]) -> Value {
    let output = binary()
        .args(["plan", TETRAHEDRON, "--quiet", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .expect("the binary runs");
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let result = std::fs::read(out.join("result.json")).expect("result.json is written");
    serde_json::from_slice(&result).expect("result.json is JSON")
}

/// Whether `p` lies in the rectangle with corners `c[0..4]` (c1 - c0 and c3 - c0 its sides):
/// `p - c0 = s (c1 - c0) + t (c3 - c0)` with `s`, `t` in `[0, 1]`, exactly.
fn in_rectangle(p: &[Q; 3], c: &[[Q; 3]]) -> bool {
    let sub = |x: &[Q; 3], y: &[Q; 3]| -> [Q; 3] { std::array::from_fn(|k| &x[k] - &y[k]) };
    let dot = |x: &[Q; 3], y: &[Q; 3]| -> Q { (0..3).map(|k| &x[k] * &y[k]).sum() };
    let (d, e1, e2) = (sub(p, &c[0]), sub(&c[1], &c[0]), sub(&c[3], &c[0]));
    let s = dot(&d, &e1) / dot(&e1, &e1);
    let t = dot(&d, &e2) / dot(&e2, &e2);
    let back: [Q; 3] = std::array::from_fn(|k| &s * &e1[k] + &t * &e2[k]);
    let unit = |x: &Q| !x.is_negative() && x <= &Q::one();
    back == d && unit(&s) && unit(&t)
}

/// The sign pattern of a result region, as `+`/`-` text.
fn pattern(region: &Value) -> String {
    region["signs"]
        .as_array()
        .expect("signs")
        .iter()
        .map(|s| if s.as_i64() == Some(1) { '+' } else { '-' })
        .collect()
}

/// The face centroids of the tetrahedron, read from the OFF file itself (vertex lines 4..8,
/// face lines 8..12), as exact points.
fn face_centroids() -> Vec<[Q; 3]> {
    let text = std::fs::read_to_string(TETRAHEDRON).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .collect();
    let vertices: Vec<Vec<Q>> = lines[2..6]
        .iter()
        .map(|l| l.split_whitespace().map(|t| Q::parse(t).unwrap()).collect())
        .collect();
    let third = Q::new(1, 3).unwrap();
    lines[6..10]
        .iter()
        .map(|l| {
            let corners: Vec<usize> = l
                .split_whitespace()
                .skip(1)
                .map(|t| t.parse().unwrap())
                .collect();
            std::array::from_fn(|axis| {
                corners
                    .iter()
                    .map(|&c| vertices[c][axis].clone())
                    .fold(Q::zero(), |s, x| s + x)
                    * &third
            })
        })
        .collect()
}

fn exact_point(value: &Value) -> [Q; 3] {
    let coords = value.as_array().expect("a point");
    std::array::from_fn(|k| Q::parse(coords[k].as_str().expect("a rational")).unwrap())
}

/// The sorted sign patterns of the regions, checked to be the paper's five.
fn assert_papers_five_patterns(regions: &[Value]) {
    let mut found: Vec<String> = regions.iter().map(pattern).collect();
    found.sort();
    let mut expected: Vec<String> = ["++++", "-+++", "+-++", "++-+", "+++-"]
        .iter()
        .map(|p| p.to_string())
        .collect();
    expected.sort();
    assert_eq!(found, expected, "the paper's five grasps, no others");
}

/// Every region's proof passes the independent checker and claims equilibrium.
fn assert_every_proof_verifies(out: &Path, regions: &[Value]) {
    for region in regions {
        let proof = out.join(region["proof"].as_str().expect("a proof per region"));
        let claims = check_file(&proof, None)
            .unwrap_or_else(|failure| panic!("{}: {failure}", proof.display()))
            .claims;
        assert_eq!(claims.len(), 1);
        assert!(claims[0].contains("equilibrium"), "{claims:?}");
    }
}

#[test]
fn tetrahedron_at_mu_one_quarter_has_the_papers_five_grasps_and_every_proof_verifies() {
    let out = std::env::temp_dir().join(format!("cg-tetra-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let result = plan(&out, &["--mu", "1/4", "--cone", "4"]);
    let regions = result["regions"].as_array().expect("regions");
    assert_papers_five_patterns(regions);

    // The paper's all-internal grasp touches the four face centroids (figure 11): each of
    // the region's rectangles (in object coordinates) holds one of the centroids.
    let internal = regions
        .iter()
        .find(|r| pattern(r) == "++++")
        .expect("the ++++ region");
    let rectangles: Vec<Vec<[Q; 3]>> = internal["rectangles"]
        .as_array()
        .expect("rectangles")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("corners")
                .iter()
                .map(exact_point)
                .collect()
        })
        .collect();
    assert_eq!(rectangles.len(), 4);
    let centroids = face_centroids();
    for (i, rectangle) in rectangles.iter().enumerate() {
        let holding = centroids
            .iter()
            .filter(|c| in_rectangle(c, rectangle))
            .count();
        assert_eq!(holding, 1, "rectangle {i} holds {holding} face centroids");
    }
    assert_every_proof_verifies(&out, regions);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn tetrahedron_at_mu_one_half_with_shrink_cone_finds_the_five_grasps_for_mu_one_half() {
    let out = std::env::temp_dir().join(format!("cg-tetra-shrink-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let result = plan(&out, &["--mu", "1/2", "--shrink-cone"]);
    let regions = result["regions"].as_array().expect("regions");
    assert_papers_five_patterns(regions);
    let half = Q::new(1, 2).unwrap();
    for region in regions {
        let used = Q::parse(region["mu_used"].as_str().expect("mu_used")).unwrap();
        assert!(used.is_positive() && used < half, "mu' = {used}");
    }
    // The proofs are checked against the requested mu = 1/2 (their pyramids lie inside it).
    for region in regions {
        let path = out.join(region["proof"].as_str().expect("a proof"));
        let proof: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
        assert_eq!(proof["mu"], "1/2");
    }
    assert_every_proof_verifies(&out, regions);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn tetrahedron_at_mu_one_half_fails_p3_and_says_what_would_pass() {
    // The full pyramids of mu = 1/2 fail P3; the answer names the largest scale that passes
    // and the default pyramids that plan with it.
    let output = binary()
        .args([
            "plan",
            TETRAHEDRON,
            "--quiet",
            "--mu",
            "1/2",
            "--pyramids",
            "full",
        ])
        .output()
        .expect("the binary runs");
    assert_eq!(
        output.status.code(),
        Some(0),
        "an empty result is an answer"
    );
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("0 regions"), "{text}");
    assert!(text.contains("fail P3 for 1 of 1 quadruples"), "{text}");
    assert!(text.contains("mu' = 1499/4096"), "{text}");
    assert!(text.contains("--pyramids best (the default)"), "{text}");
}

/// The pipeline with contour tracking (the paper's method) and with tuple elimination (the
/// default) must rank the same regions with the same boxes and proofs: two independent
/// projections of every pattern, and two ways of telling a flat Q_s (contour tracking's
/// own span test never runs on the default path, which decides flatness before projecting).
#[test]
fn tetrahedron_plan_is_the_same_with_contour_tracking_and_tuple_elimination() {
    let base = std::env::temp_dir().join(format!("cg-tetra-methods-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&base);
    let tuple = plan(&base.join("tuple"), &["--mu", "1/4"]);
    let contour = plan(
        &base.join("contour"),
        &["--mu", "1/4", "--method", "contour"],
    );
    assert_eq!(tuple["regions"], contour["regions"]);
    assert_eq!(tuple["regions"].as_array().map(Vec::len), Some(5));
    for k in 1..=5 {
        let name = format!("regions/region-{k:04}.json");
        let a = std::fs::read(base.join("tuple").join(&name)).expect("proof written");
        let b = std::fs::read(base.join("contour").join(&name)).expect("proof written");
        assert!(a == b, "{name} differs between the methods");
    }
    let _ = std::fs::remove_dir_all(&base);
}
