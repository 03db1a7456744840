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
        "--mu".into(),
        "1/4".into(),
        "--quiet".into(),
        "--json".into(),
    ];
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
    for (object, k) in [
        ("tetrahedron.off", 3),
        ("octahedron.off", 4),
        ("chamfered-cube.off", 3),
        ("irregular.off", 2),
    ] {
        let full = plan_json(object, &[]);
        let top = plan_json(object, &["--top", &k.to_string()]);
        let full_regions = full["regions"].as_array().unwrap();
        let top_regions = top["regions"].as_array().unwrap();
        assert!(full_regions.len() >= k, "{object}: {}", full_regions.len());
        assert_eq!(top_regions.as_slice(), &full_regions[..k], "{object}");
        let best_first = &top["best_first"];
        assert_eq!(best_first["top"], k, "{object}");
        let searched = best_first["searched"].as_u64().unwrap();
        let skipped = best_first["skipped_by_bound"].as_u64().unwrap();
        assert_eq!(
            searched + skipped,
            full["manifest"]["quadruples"].as_u64().unwrap(),
            "{object}"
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
