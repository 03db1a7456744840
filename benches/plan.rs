//! Whole plans as a user runs them: `certify-grasp plan OBJECT --out DIR` (every proof
//! written and self-checked), exact and `--float` side by side, wall and CPU time, regions,
//! proof bytes. Goals of the metric-regions issue: the tetrahedron (mu = 1/4) under 1 s wall,
//! the perturbed icosahedron at mu = 1/8 (146 P3 quadruples) under 60 s wall on 2 cores.
//!
//! Run with `cargo bench --bench plan` (`-- --quick` runs the tetrahedron only). The bench
//! exits with status 1 when a goal is missed or a plan fails.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

#[path = "common/cpu.rs"]
mod cpu;
use cpu::children_cpu;

/// One plan run: wall and CPU time, regions, and the bytes of the proofs written.
struct Run {
    wall: Duration,
    cpu: Duration,
    regions: usize,
    proof_bytes: u64,
}

fn plan(object: &Path, mu: &str, float: bool, out: &Path) -> Option<Run> {
    let _ = std::fs::remove_dir_all(out);
    let mut command = Command::new(env!("CARGO_BIN_EXE_certify-grasp"));
    command
        .arg("plan")
        .arg(object)
        .args(["--mu", mu, "--cone", "4", "--quiet", "--out"])
        .arg(out);
    if float {
        command.arg("--float");
    }
    let cpu_before = children_cpu();
    let start = Instant::now();
    let output = command.output().ok()?;
    let wall = start.elapsed();
    let cpu = children_cpu().saturating_sub(cpu_before);
    if !output.status.success() {
        eprintln!(
            "{}: {}",
            object.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        return None;
    }
    let result: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("result.json")).ok()?).ok()?;
    let regions = result["regions"].as_array().map(Vec::len).unwrap_or(0);
    let proof_bytes = std::fs::read_dir(out.join("regions"))
        .map(|dir| {
            dir.filter_map(|e| e.ok()?.metadata().ok())
                .map(|m| m.len())
                .sum()
        })
        .unwrap_or(0);
    Some(Run {
        wall,
        cpu,
        regions,
        proof_bytes,
    })
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scratch = root.join("target/plan-bench");
    let mut cases = vec![("tetrahedron.off", "1/4", Some(1.0))];
    if !quick {
        cases.extend([
            ("octahedron.off", "1/4", None),
            ("chamfered-cube.off", "1/4", None),
            ("irregular.off", "1/4", None),
            ("irregular.off", "1/5", None),
            ("perturbed-icosahedron.off", "1/4", None),
            ("perturbed-icosahedron.off", "1/8", Some(60.0)),
        ]);
    }
    println!(
        "{:<26} {:>4} {:>7} {:>9} {:>9} {:>9} {:>9} {:>11} {:>8}  goal",
        "object", "mu", "regions", "exact s", "cpu s", "float s", "ex/float", "proofs MB", "KB/reg"
    );
    let mut failed = false;
    for (file, mu, goal) in cases {
        let object = root.join("corpus/objects").join(file);
        let exact = plan(&object, mu, false, &scratch.join("exact"));
        let float = plan(&object, mu, true, &scratch.join("float"));
        let Some(exact) = exact else {
            failed = true;
            continue;
        };
        let float_wall = float.as_ref().map(|f| f.wall.as_secs_f64());
        let goal_text = match goal {
            Some(limit) if exact.wall.as_secs_f64() < limit => format!("< {limit} s: met"),
            Some(limit) => {
                failed = true;
                format!("< {limit} s: MISSED")
            }
            None => "-".to_string(),
        };
        println!(
            "{:<26} {:>4} {:>7} {:>9.2} {:>9.2} {:>9} {:>9} {:>11.2} {:>8.0}  {}",
            file,
            mu,
            exact.regions,
            exact.wall.as_secs_f64(),
            exact.cpu.as_secs_f64(),
            float_wall
                .map(|f| format!("{f:.2}"))
                .unwrap_or_else(|| "-".into()),
            float_wall
                .map(|f| format!("{:.2}", exact.wall.as_secs_f64() / f))
                .unwrap_or_else(|| "-".into()),
            exact.proof_bytes as f64 / 1e6,
            exact.proof_bytes as f64 / 1e3 / exact.regions.max(1) as f64,
            goal_text
        );
    }
    println!("exact = plan --out (every proof written and self-checked), wall clock; cpu = user + system of the exact run; float = plan --float --out");
    if failed {
        eprintln!("FAILED: a plan failed or missed its goal");
        std::process::exit(1);
    }
}
