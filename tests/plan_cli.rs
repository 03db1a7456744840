//! `certify-grasp plan`, `merge` and `render` as a user runs them, on corpus objects: proofs
//! that `check` accepts, byte-identical results across thread counts, shards merged into
//! the bytes of one run, resuming, and empty answers that say why.

mod cli_support;

use cli_support::{edit_records, plan_dir, record_rows};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
}

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "certify-grasp-plan-cli-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str], cwd: &Path) -> Output {
    let output = bin().args(args).current_dir(cwd).output().unwrap();
    assert!(
        output.status.code().is_some(),
        "killed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Copies the corpus object into `dir` so that plans run there name it `object.off`.
fn object_in(dir: &Path, name: &str) {
    std::fs::copy(corpus(name), dir.join("object.off")).unwrap();
}

#[test]
fn threads_shards_merge_and_resume_give_the_same_bytes() {
    let dir = scratch("shards");
    object_in(&dir, "cube.off");
    // Centred pyramids only: the cube's 15 quadruples all fail P3 quickly (its tilted
    // regions are planned and proved in `plan_boxes`).
    let plan = |extra: &[&str]| {
        let mut a = vec!["plan", "object.off", "--quiet", "--tilt", "never"];
        a.extend_from_slice(extra);
        run(&a, &dir)
    };
    let whole = plan(&["--threads", "1", "--out", "whole"]);
    assert_eq!(
        whole.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&whole.stderr)
    );
    let two = plan(&["--threads", "2", "--out", "two"]);
    assert_eq!(stdout(&two), stdout(&whole));
    assert_eq!(plan_dir(&dir.join("two")), plan_dir(&dir.join("whole")));
    let whole_dir = plan_dir(&dir.join("whole"));
    assert_eq!(
        whole_dir.files.keys().collect::<Vec<_>>(),
        ["manifest.json", "result.json"]
    );
    assert_eq!(
        whole_dir.records.iter().map(|r| r.0).collect::<Vec<_>>(),
        (0..15).collect::<Vec<i64>>(),
        "one record per quadruple"
    );
    for shard in ["0/3", "1/3", "2/3"] {
        let out = format!("shard{}", &shard[..1]);
        let r = plan(&["--shard", shard, "--out", &out]);
        assert_eq!(r.status.code(), Some(0));
        assert!(stdout(&r).contains("partial: 5 of 15"), "{}", stdout(&r));
    }
    let merged = run(
        &["merge", "shard0", "shard1", "shard2", "--out", "merged"],
        &dir,
    );
    assert_eq!(
        merged.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    assert_eq!(stdout(&merged), stdout(&whole));
    assert_eq!(plan_dir(&dir.join("merged")), whole_dir);
    // Each shard's database holds its own records only.
    assert_eq!(
        record_rows(&dir.join("shard1"))
            .iter()
            .map(|r| r.0)
            .collect::<Vec<_>>(),
        [1, 4, 7, 10, 13]
    );
    // Shards of a different run are refused, naming the field.
    let other = plan(&["--mu", "1/4", "--shard", "0/3", "--out", "other"]);
    assert_eq!(other.status.code(), Some(0));
    let refused = run(&["merge", "shard0", "other", "--out", "bad"], &dir);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("'mu'"));
    // An interrupted run: records lost, a half-written temporary file left behind.
    edit_records(
        &dir.join("whole"),
        "DELETE FROM records WHERE quadruple IN (0, 5, 14)",
    );
    std::fs::remove_file(dir.join("whole/result.json")).unwrap();
    let temp = dir.join("whole/.result.json.tmp-1");
    std::fs::write(&temp, "{\"ind").unwrap();
    let again = plan(&["--out", "whole", "--resume", "--timings"]);
    assert_eq!(again.status.code(), Some(0));
    let err = String::from_utf8_lossy(&again.stderr);
    assert!(err.contains("3 quadruples computed, 12 resumed"), "{err}");
    assert!(!temp.exists(), "the stale temporary file is removed");
    assert_eq!(plan_dir(&dir.join("whole")), plan_dir(&dir.join("two")));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_cube_with_centred_pyramids_has_no_region_and_says_why() {
    let dir = scratch("cube");
    object_in(&dir, "cube.off");
    let out = run(
        &["plan", "object.off", "--quiet", "--pyramids", "full"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(text.contains("no region"), "{text}");
    assert!(text.contains("fail P3 for 15 of 15 quadruples"), "{text}");
    // What would change it: the box's forces balance once tilted (the default pyramids).
    assert!(text.contains("can already balance at mu = 1/2"), "{text}");
    assert!(text.contains("--pyramids best, the default"), "{text}");
    // The older spelling of the same option.
    let old = run(&["plan", "object.off", "--quiet", "--tilt", "never"], &dir);
    assert_eq!(stdout(&old), text);
    let json = run(
        &[
            "plan",
            "object.off",
            "--quiet",
            "--json",
            "--pyramids",
            "full",
        ],
        &dir,
    );
    let value: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(value["summary"]["p3_fails"], 15);
    assert_eq!(value["regions"].as_array().unwrap().len(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn tetrahedron_at_half_uses_the_largest_pyramids_that_pass_and_full_ones_say_how_far() {
    let dir = scratch("half");
    object_in(&dir, "tetrahedron.off");
    // The default: the centred pyramids of the largest mu' <= 1/2 that passes P3 (the
    // threshold is about 0.3661), all five of the paper's regions.
    let out = run(
        &["plan", "object.off", "--mu", "1/2", "--quiet", "--json"],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0));
    let value: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let regions = value["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 5, "{value}");
    for region in regions {
        assert_eq!(region["pyramids"], "shrunk");
        let mu: certify_grasp::num::Q = region["mu_used"].as_str().unwrap().parse().unwrap();
        assert!(
            mu > "0.365".parse().unwrap() && mu < "0.3662".parse().unwrap(),
            "{mu}"
        );
    }
    // The paper's full pyramids of mu = 1/2 fail P3, and the answer says at which mu' the
    // quadruple would pass.
    let out = run(
        &[
            "plan",
            "object.off",
            "--mu",
            "1/2",
            "--quiet",
            "--pyramids",
            "full",
        ],
        &dir,
    );
    assert_eq!(out.status.code(), Some(0));
    let text = stdout(&out);
    assert!(text.contains("fail P3 for 1 of 1 quadruples"), "{text}");
    assert!(
        text.contains("would pass with the centred pyramids of mu'"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_are_errors() {
    let dir = scratch("bad");
    object_in(&dir, "tetrahedron.off");
    for (args, says) in [
        (
            vec!["plan", "object.off", "--mu", "-1/2"],
            "--mu must be positive",
        ),
        (
            vec!["plan", "object.off", "--cone", "2"],
            "--cone 2: plan accepts pyramids of 3 to 8 sides",
        ),
        (
            vec!["plan", "object.off", "--cone", "100000"],
            "--cone 100000: plan accepts pyramids of 3 to 8 sides",
        ),
        (
            vec!["plan", "object.off", "--cone", "12"],
            "--cone 12: plan accepts pyramids of 3 to 8 sides",
        ),
        (
            vec!["plan", "object.off", "--cone", "64"],
            "m = 16 over 150 s and 8 GB",
        ),
        (
            vec!["plan", "object.off", "--threads", "100000"],
            "--threads 100000: give 1 to 256 worker threads",
        ),
        (
            vec!["plan", "object.off", "--threads", "0"],
            "--threads 0: give 1 to 256",
        ),
        (vec!["plan", "object.off", "--wu", "-1"], "non-negative"),
    ] {
        let out = run(&args, &dir);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(says), "{args:?}: {stderr}");
    }
    for args in [
        vec!["plan", "object.off", "--mu", "0"],
        vec!["plan", "object.off", "--mu", "x"],
        vec!["plan", "object.off", "--shard", "2/2"],
        vec!["plan", "object.off", "--resume"],
        vec!["plan", "missing.off"],
        vec!["merge", "nowhere"],
        vec!["render", "nowhere", "--svg", "x.svg"],
    ] {
        let out = run(&args, &dir);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stdout(&out));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--min-side L` keeps a region whose shortest side is exactly `L` (the comparison is
/// `>=`) and drops it when `L` is above that side by the least amount, in a full run and in
/// the best-first search of `--top`.
#[test]
fn min_side_keeps_a_region_whose_side_is_exactly_the_limit() {
    use certify_grasp::num::Q;
    let dir = scratch("min-side-edge");
    object_in(&dir, "tetrahedron.off");
    let base = [
        "plan",
        "object.off",
        "--mu",
        "1/4",
        "--pyramids",
        "full",
        "--json",
        "--quiet",
    ];
    let regions = |extra: &[&str]| -> (Vec<Q>, u64) {
        let args: Vec<&str> = base.iter().chain(extra).copied().collect();
        let out = run(&args, &dir);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let result: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
        let sides = result["regions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| Q::parse(r["u"].as_str().unwrap()).unwrap())
            .collect();
        (
            sides,
            result["dropped_below_min_side"].as_u64().unwrap_or(0),
        )
    };
    let (all, _) = regions(&[]);
    assert_eq!(all.len(), 5, "the paper's five regions");
    let smallest = all.iter().min().unwrap().clone();
    let tiny = Q::from_bigints(1.into(), num_bigint::BigInt::from(10).pow(80)).unwrap();
    let above = (&smallest + &tiny).to_string();
    let exact = smallest.to_string();
    for top in [&[][..], &["--top", "5"][..]] {
        let at: Vec<&str> = ["--min-side", exact.as_str()]
            .iter()
            .chain(top)
            .copied()
            .collect();
        let (kept, dropped) = regions(&at);
        assert_eq!(
            (kept.len(), dropped),
            (5, 0),
            "--min-side equal to a side {top:?}"
        );
        let over: Vec<&str> = ["--min-side", above.as_str()]
            .iter()
            .chain(top)
            .copied()
            .collect();
        let (kept, _) = regions(&over);
        assert_eq!(
            kept.len(),
            4,
            "--min-side just above the smallest side {top:?}"
        );
        assert!(kept.iter().all(|u| u > &smallest));
    }
}

#[test]
fn a_full_run_beyond_a_million_quadruples_is_refused_up_front() {
    // A 528-triangle fruit with shrunk pyramids: about 6e8 candidates, which a full run
    // would plan for years and hold in memory (it reached 24 GB before planning one). The
    // refusal comes while counting, and names --top and --shard; a shard that is still too
    // large is refused the same way.
    let dir = scratch("full-run-limit");
    let object = cli_support::repo("corpus/real/robosuite-lemon.stl");
    let object = object.to_str().unwrap();
    for extra in [&[][..], &["--shard", "3/10"][..]] {
        let mut args = vec![
            "plan",
            object,
            "--mu",
            "1/4",
            "--pyramids",
            "shrunk",
            "--quiet",
        ];
        args.extend_from_slice(extra);
        let out = cli_support::run_within(&args, &dir, 60);
        assert_eq!(out.code, 2, "{args:?}: {}", out.stderr);
        for says in [
            "would plan more than 1000000 candidate quadruples",
            "--top K",
            "--shard i/n",
        ] {
            assert!(out.stderr.contains(says), "{args:?}: {}", out.stderr);
        }
    }
    // --top with --float plans every quadruple: told so, and refused before --out is made
    // (a refused run leaves no manifest to block another).
    let args = [
        "plan",
        object,
        "--mu",
        "1/4",
        "--pyramids",
        "shrunk",
        "--top",
        "3",
        "--float",
        "--out",
        "refused",
    ];
    let out = cli_support::run_within(&args, &dir, 60);
    assert_eq!(out.code, 2, "{}", out.stderr);
    assert!(
        out.stderr
            .contains("--top 3 with --float or --shard plans every quadruple"),
        "{}",
        out.stderr
    );
    assert!(!dir.join("refused").exists());
}
