//! The CLI's full plan through the candidate filter (`plan` without `--top` on an object of
//! 41 faces or more, whose C(n, 4) quadruples reach `candidates::FILTER_FROM_QUADRUPLES`):
//! `corpus/scale/capped-tetrahedron.off` has 44 faces, 135,751 quadruples, of which 31
//! pass P3 at mu = 1/4 with the centred pyramids. The run must plan exactly the filter's
//! candidates (a record each, under its own index), say it skipped the others, be complete,
//! and give proofs the checker verifies; the quadruples it skipped must fail P3 when
//! decided one by one (on a deterministic sample), and its regions must be those of the
//! candidates planned one by one by the library.

#![cfg(unix)]

mod cli_support;

use certify_grasp::grasp::faces::load_object;
use certify_grasp::num::Q;
use certify_grasp::plan::candidates::{
    all_candidates, Directions, FilterKind, FILTER_FROM_QUADRUPLES,
};
use certify_grasp::plan::pyramids::{choose, Choice, PyramidMode};
use certify_grasp::plan::quadruples::{quadruple_count, quadruple_index, quadruples};
use cli_support::{record_rows, repo, run_within, scratch};
use serde_json::Value;
use std::collections::BTreeSet;

const OBJECT: &str = "corpus/scale/capped-tetrahedron.off";

#[test]
fn the_cli_full_plan_runs_through_the_candidate_filter() {
    let object = load_object(&repo(OBJECT)).unwrap();
    let n = object.faces.len();
    assert!(n >= 42, "{n} faces");
    let total = quadruple_count(n).unwrap();
    assert!(
        total >= FILTER_FROM_QUADRUPLES,
        "{total} quadruples: the filter is not used"
    );
    let mu = Q::new(1, 4).unwrap();
    let directions = Directions::new(&object, &mu, 4, FilterKind::Pyramids).unwrap();
    let candidates: BTreeSet<u64> = all_candidates(&directions)
        .iter()
        .map(|q| quadruple_index(q, n).unwrap() as u64)
        .collect();
    assert_eq!(candidates.len(), 31);

    let dir = scratch("plan_filtered_cli", "capped");
    std::fs::copy(repo(OBJECT), dir.join("object.off")).unwrap();
    let out = run_within(
        &[
            "plan",
            "object.off",
            "--mu",
            "1/4",
            "--pyramids",
            "full",
            "--out",
            "plan",
            "--quiet",
        ],
        &dir,
        900,
    );
    assert_eq!(out.code, 0, "{}", out.stderr);
    let filtered = total as u64 - 31;
    assert!(
        out.stdout.contains(&format!(
            "candidate filter: {filtered} quadruples fail P3 exactly"
        )),
        "{}",
        out.stdout
    );
    assert!(
        out.stdout.contains("P3: 31 hold, 0 shrunk, 0 tilted"),
        "{}",
        out.stdout
    );

    // A record for each candidate, under its own index, and no other.
    let plan = dir.join("plan");
    let rows = record_rows(&plan);
    let recorded: BTreeSet<u64> = rows.iter().map(|(q, _)| *q as u64).collect();
    assert_eq!(recorded, candidates);
    for (q, text) in &rows {
        let record: Value = serde_json::from_str(text).unwrap();
        let faces: Vec<usize> = record["faces"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_u64().unwrap() as usize)
            .collect();
        let faces: [usize; 4] = faces.try_into().unwrap();
        assert_eq!(quadruple_index(&faces, n).unwrap() as i64, *q);
        assert_eq!(record["p3"], "holds", "{text}");
    }

    let result: Value =
        serde_json::from_slice(&std::fs::read(plan.join("result.json")).unwrap()).unwrap();
    assert_eq!(result["complete"], true);
    assert_eq!(result["manifest"]["quadruples"], total as u64);
    let regions = result["regions"].as_array().unwrap();
    assert!(!regions.is_empty());
    assert_eq!(result["summary"]["regions"], regions.len());
    assert!(regions
        .iter()
        .all(|r| candidates.contains(&r["quadruple"].as_u64().unwrap())));

    // The best region's proof, and the last's, verify.
    for region in [&regions[0], regions.last().unwrap()] {
        let proof = format!(
            "plan/regions/region-{:04}.json",
            region["rank"].as_u64().unwrap()
        );
        let o = run_within(&["check", &proof], &dir, 300);
        assert_eq!(o.code, 0, "{proof}: {}{}", o.stdout, o.stderr);
        assert!(o.stdout.starts_with("VERIFIED\n"), "{}", o.stdout);
    }

    // The merge of the directory gives the same result (the filter's count recomputed).
    let o = run_within(&["merge", "plan", "--out", "merged"], &dir, 900);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert_eq!(
        std::fs::read(dir.join("merged/result.json")).unwrap(),
        std::fs::read(plan.join("result.json")).unwrap()
    );

    // Skipped quadruples fail P3 decided one at a time (every 37th of the enumeration).
    let mut checked = 0;
    for (k, faces) in quadruples(n).enumerate() {
        let index = quadruple_index(&faces, n).unwrap() as u64;
        if candidates.contains(&index) || k % 37 != 0 {
            continue;
        }
        checked += 1;
        let choice = choose(&object, &faces, PyramidMode::Full, &mu, 4).unwrap();
        assert!(
            matches!(choice, Choice::Fails(_)),
            "quadruple {index} {faces:?} passes P3 but was filtered out"
        );
    }
    assert!(checked > 3000, "{checked}");
}
