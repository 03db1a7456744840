//! `plan --top K` is a best-first search (`plan::best_first`): its regions must be the first
//! K of the full run, in the same order with the same boxes, on several corpus objects, and
//! the output must account for every quadruple (searched or skipped by the bound).

use std::path::Path;
use std::process::Command;

fn plan_json(object: &str, extra: &[&str]) -> serde_json::Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(object);
    let mut args = vec![
        "plan".to_string(),
        path.to_string_lossy().into_owned(),
        "--quiet".into(),
        "--json".into(),
    ];
    if !extra.contains(&"--mu") {
        args.extend(["--mu".to_string(), "1/4".to_string()]);
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    let output = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .args(&args)
        .output()
        .unwrap();
    assert_eq!(
        output.status.code(),
        Some(0),
        "{object}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

#[test]
fn top_k_is_the_first_k_of_the_full_run() {
    // The default (best) pyramids at mu = 1/4, 1/2 and 1 (full, shrunk), on the cube
    // (tilted); the full pyramids with the candidate filter and other weights (the centring
    // term of the bound weighs more or nothing); the shrunk pyramids forced.
    for (object, k, extra) in [
        ("tetrahedron.off", 3, &[][..]),
        ("tetrahedron.off", 3, &["--mu", "1/2"]),
        ("tetrahedron.off", 2, &["--mu", "1"]),
        ("cube.off", 9, &["--mu", "1/2"]),
        ("octahedron.off", 4, &["--pyramids", "full"]),
        ("chamfered-cube.off", 3, &["--pyramids", "full"]),
        ("irregular.off", 2, &["--pyramids", "full"]),
        (
            "perturbed-icosahedron.off",
            6,
            &["--pyramids", "full", "--wu", "1", "--wv", "3"],
        ),
        (
            "octahedron.off",
            5,
            &["--pyramids", "full", "--wu", "1", "--wv", "0"],
        ),
        ("tetrahedron.off", 4, &["--mu", "1", "--shrink-cone"]),
    ] {
        let full = plan_json(object, extra);
        let mut with_top = extra.to_vec();
        let k_text = k.to_string();
        with_top.extend(["--top", &k_text]);
        let top = plan_json(object, &with_top);
        let full_regions = full["regions"].as_array().unwrap();
        let top_regions = top["regions"].as_array().unwrap();
        assert!(full_regions.len() >= k, "{object}: {}", full_regions.len());
        assert_eq!(
            top_regions.as_slice(),
            &full_regions[..k],
            "{object} {extra:?}"
        );
        let best_first = &top["best_first"];
        assert_eq!(best_first["top"], k, "{object}");
        let count = |key: &str| best_first[key].as_u64().unwrap();
        assert_eq!(
            count("searched") + count("skipped_by_bound"),
            full["manifest"]["quadruples"].as_u64().unwrap(),
            "{object}"
        );
        assert_eq!(count("planned") + count("filtered"), count("searched"));
        assert!(count("candidates") >= count("planned"), "{object}");
        assert_eq!(
            count("planned"),
            top["summary"]["quadruples"].as_u64().unwrap(),
            "{object}: planned quadruples are the summary's"
        );
        // The full run has no best-first section.
        assert!(full.get("best_first").is_none(), "{object}");
    }
}

#[test]
fn top_zero_is_a_bad_argument() {
    // An empty answer is no plan: the run would print a reason for it that is not true.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/octahedron.off");
    let output = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .args(["plan", &path.to_string_lossy(), "--top", "0", "--quiet"])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("--top 0"), "{stderr}");
}

#[test]
fn float_top_plans_every_quadruple() {
    // The float planner's boxes meet the faces only to its tolerance, so the exact value
    // bound does not hold for them: --float --top ranks a full float run (on the full
    // pyramids: the float planner's tilted pyramids take minutes on this object).
    let full = plan_json(
        "perturbed-icosahedron.off",
        &["--float", "--pyramids", "full"],
    );
    let top = plan_json(
        "perturbed-icosahedron.off",
        &["--float", "--pyramids", "full", "--top", "3"],
    );
    assert!(top.get("best_first").is_none());
    let full_regions = full["regions"].as_array().unwrap();
    assert!(full_regions.len() >= 3);
    assert_eq!(
        top["regions"].as_array().unwrap().as_slice(),
        &full_regions[..3]
    );
    assert_eq!(top["summary"]["quadruples"], full["summary"]["quadruples"]);
}
