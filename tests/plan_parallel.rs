//! Shards on a scheduler: the GNU parallel recipe (`examples/shards-parallel.sh`, four
//! shards, then `merge`) and the Slurm job-array script (`examples/shards-slurm.sh`, its
//! tasks run with the environment Slurm gives them) give the plan directory and the table
//! of one run, byte for byte. The object is the 5-face prism (5 quadruples, every one a
//! candidate, so each of up to 5 shards has work), small enough for three runs in each test;
//! `tests/readme_blocks.rs` runs the README's recipes on the octahedron as written.

#![cfg(unix)]

mod cli_support;

use cli_support::{has_program, plan_dir, repo, scratch};
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_certify-grasp");
const OPTIONS: [&str; 2] = ["--mu", "1/4"];

fn one_run(dir: &Path) -> Output {
    let out = Command::new(BIN)
        .args(["plan", "object.off", "--quiet", "--out", "whole"])
        .args(OPTIONS)
        .current_dir(dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    out
}

fn setup(name: &str) -> std::path::PathBuf {
    let dir = scratch("shards", name);
    std::fs::copy(repo("corpus/objects/prism.off"), dir.join("object.off")).unwrap();
    dir
}

#[test]
fn four_shards_run_by_gnu_parallel_and_merged_equal_one_run() {
    if !has_program("parallel") {
        println!(
            "NOTICE: GNU parallel is not installed (benches/peers/install.sh installs it): \
             the parallel recipe was not tested"
        );
        return;
    }
    let dir = setup("parallel");
    let whole = one_run(&dir);
    let recipe = Command::new(repo("examples/shards-parallel.sh"))
        .args(["object.off", "4", "merged"])
        .args(OPTIONS)
        .env("CERTIFY_GRASP", BIN)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(
        recipe.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&recipe.stderr)
    );
    assert_eq!(recipe.stdout, whole.stdout);
    assert_eq!(plan_dir(&dir.join("merged")), plan_dir(&dir.join("whole")));
    for i in 0..4 {
        assert!(dir
            .join(format!("merged.shard-{i}/records.sqlite"))
            .exists());
    }
    // Run again: every shard resumes with nothing left to do, and the merge is the same.
    let again = Command::new(repo("examples/shards-parallel.sh"))
        .args(["object.off", "4", "merged"])
        .args(OPTIONS)
        .env("CERTIFY_GRASP", BIN)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(again.status.code(), Some(0));
    assert_eq!(plan_dir(&dir.join("merged")), plan_dir(&dir.join("whole")));
}

#[test]
fn the_slurm_array_script_shards_and_merges() {
    if !has_program("bash") {
        println!("NOTICE: bash is not installed: the Slurm script was not tested");
        return;
    }
    let dir = setup("slurm");
    let whole = one_run(&dir);
    let script = repo("examples/shards-slurm.sh");
    // An array --array=1-3 (Slurm numbers tasks as given; the script counts from the first).
    for task in 1..=3 {
        let out = Command::new("bash")
            .arg(&script)
            .args(["plan", "object.off", "slurm", "--quiet"])
            .args(OPTIONS)
            .env("CERTIFY_GRASP", BIN)
            .env("SLURM_ARRAY_TASK_ID", task.to_string())
            .env("SLURM_ARRAY_TASK_MIN", "1")
            .env("SLURM_ARRAY_TASK_COUNT", "3")
            .env("SLURM_CPUS_PER_TASK", "1")
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let shard = format!("shard {}/3", task - 1);
        assert!(
            String::from_utf8_lossy(&out.stdout).contains("partial"),
            "{shard}"
        );
    }
    let merged = Command::new("bash")
        .arg(&script)
        .args(["merge", "3", "slurm"])
        .env("CERTIFY_GRASP", BIN)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(merged.status.code(), Some(0));
    assert_eq!(merged.stdout, whole.stdout);
    assert_eq!(plan_dir(&dir.join("slurm")), plan_dir(&dir.join("whole")));
    // Outside a job array the script says what it needs.
    let bare = Command::new("bash")
        .arg(&script)
        .args(["plan", "object.off", "slurm"])
        .env_remove("SLURM_ARRAY_TASK_ID")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_ne!(bare.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&bare.stderr).contains("job array"));
    // An array with a step (--array=0-6:2) would number the shards wrongly: refused.
    let stepped = Command::new("bash")
        .arg(&script)
        .args(["plan", "object.off", "slurm-step"])
        .env("CERTIFY_GRASP", BIN)
        .env("SLURM_ARRAY_TASK_ID", "2")
        .env("SLURM_ARRAY_TASK_COUNT", "4")
        .env("SLURM_ARRAY_TASK_STEP", "2")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(stepped.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&stepped.stderr).contains("without a step"));
}
