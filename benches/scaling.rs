//! The scaling table of the large-meshes issue: per object its faces, quadruples, the
//! candidates after the exact filter (= P3 quadruples), planned P3 quadruples, regions,
//! wall time and peak memory, as `certify-grasp plan` runs (release build, 2 cores). Full
//! runs where they are short enough, `--top 10` (best-first) elsewhere; where both run, the
//! top 10 must be the first ten of the full run.
//!
//! Goals: a full plan of `corpus/scale/icosphere-80.off` at mu = 1/4 under 300 s; `--top 10`
//! on `hull-100.off` and on `bumpy-sphere.off` under 300 s and 2 GB each. The bench exits
//! with status 1 when a goal is missed, a run fails, or `--top` disagrees with a full run.
//! `cargo bench --bench scaling` (`-- --quick`: the 20-face objects only). Peak memory is
//! read from `/usr/bin/time -v` (0 when it is not installed).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

struct Run {
    wall: Duration,
    peak_kb: u64,
    json: serde_json::Value,
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs `plan OBJECT --mu 1/4 --json --quiet EXTRA`, killed after `limit`.
fn plan(object: &Path, extra: &[&str], limit: Duration) -> Option<Run> {
    let binary = env!("CARGO_BIN_EXE_certify-grasp");
    let timed = Path::new("/usr/bin/time").exists();
    let mut command = if timed {
        let mut c = Command::new("/usr/bin/time");
        c.arg("-v").arg(binary);
        c
    } else {
        Command::new(binary)
    };
    // Output goes to files, not pipes: a full run's JSON is megabytes, and a pipe nobody
    // reads until the run ends would block it.
    let dir = std::env::temp_dir().join(format!("certify-grasp-scaling-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok()?;
    let (out_path, err_path) = (dir.join("stdout.json"), dir.join("stderr.txt"));
    command
        .arg("plan")
        .arg(object)
        .args(["--mu", "1/4", "--json", "--quiet"])
        .args(extra)
        .stdout(std::fs::File::create(&out_path).ok()?)
        .stderr(std::fs::File::create(&err_path).ok()?);
    let started = Instant::now();
    let mut child = command.spawn().ok()?;
    loop {
        if child.try_wait().ok()?.is_some() {
            break;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            let _ = std::fs::remove_dir_all(&dir);
            return None;
        }
        std::thread::sleep(Duration::from_millis(200));
    }
    let wall = started.elapsed();
    let status = child.wait().ok()?;
    let stdout = std::fs::read(&out_path).ok()?;
    let stderr = std::fs::read(&err_path).ok()?;
    let _ = std::fs::remove_dir_all(&dir);
    if !status.success() {
        eprintln!("{}: {}", object.display(), String::from_utf8_lossy(&stderr));
        return None;
    }
    let peak_kb = String::from_utf8_lossy(&stderr)
        .lines()
        .find_map(|l| {
            l.trim()
                .strip_prefix("Maximum resident set size (kbytes): ")
        })
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(0);
    let json = serde_json::from_slice(&stdout).ok()?;
    Some(Run {
        wall,
        peak_kb,
        json,
    })
}

fn count(run: &Run, path: &[&str]) -> u64 {
    let mut v = &run.json;
    for p in path {
        v = &v[*p];
    }
    v.as_u64().unwrap_or(0)
}

fn row(name: &str, mode: &str, run: &Run) {
    let s = |k: &str| count(run, &["summary", k]);
    // Candidates: the quadruples not rejected by the filter (a full run's P3 quadruples);
    // for best-first runs, those of the searched levels (planned or skipped by their bound).
    let candidates = match run.json.get("best_first") {
        Some(b) => b["candidates"].as_u64().unwrap_or(0),
        None => count(run, &["manifest", "quadruples"]) - s("p3_filtered") - s("p3_fails"),
    };
    println!(
        "| {name} | {mode} | {} | {} | {} | {} | {} | {} | {:.1} | {:.0} |",
        count(run, &["manifest", "faces"]),
        count(run, &["manifest", "quadruples"]),
        candidates,
        s("p3_holds") + s("p3_shrunk") + s("p3_tilted"),
        s("regions"),
        run.json
            .get("best_first")
            .map_or(0, |b| b["skipped_by_bound"].as_u64().unwrap_or(0)),
        run.wall.as_secs_f64(),
        run.peak_kb as f64 / 1024.0
    );
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let limit = Duration::from_secs(300);
    let mut ok = true;
    println!(
        "| object | run | faces | quadruples | candidates | P3 planned | regions | skipped by bound | s wall | MB peak |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut objects: Vec<(&str, bool, bool)> = vec![
        // (file, full run, --top 10)
        ("corpus/objects/tetrahedron.off", true, true),
        ("corpus/objects/octahedron.off", true, true),
        ("corpus/objects/irregular.off", true, true),
        ("corpus/objects/chamfered-cube.off", true, true),
        ("corpus/scale/icosphere-20.off", true, true),
        ("corpus/scale/hull-20.off", true, true),
    ];
    if !quick {
        objects.extend([
            ("corpus/scale/icosphere-80.off", true, true),
            ("corpus/scale/hull-80.off", false, true),
            ("corpus/scale/hull-100.off", false, true),
            ("corpus/scale/icosphere-320.off", false, true),
            ("corpus/scale/hull-320.off", false, true),
            ("corpus/scale/bumpy-sphere.off", false, true),
        ]);
    }
    for (file, full, top) in objects {
        let path = root().join(file);
        let name = file.rsplit('/').next().unwrap_or(file);
        let full_run = if full {
            let r = plan(&path, &[], limit);
            match &r {
                Some(run) => row(name, "full", run),
                None => println!("| {name} | full | not finished in {} s |", limit.as_secs()),
            }
            r
        } else {
            None
        };
        let goal_full = name == "icosphere-80.off";
        if goal_full && full_run.is_none() {
            ok = false;
        }
        if top {
            let r = plan(&path, &["--top", "10"], limit);
            match &r {
                Some(run) => {
                    row(name, "--top 10", run);
                    if run.peak_kb > 2 * 1024 * 1024 {
                        println!("goal missed: {name} --top 10 above 2 GB");
                        ok = false;
                    }
                    if let Some(full) = &full_run {
                        let all = full.json["regions"].as_array().cloned().unwrap_or_default();
                        let first: Vec<_> = all.into_iter().take(10).collect();
                        let got = run.json["regions"].as_array().cloned().unwrap_or_default();
                        if got != first {
                            println!(
                                "DISAGREE: {name}: --top 10 is not the first ten of the full run"
                            );
                            ok = false;
                        }
                    }
                }
                None => {
                    println!(
                        "| {name} | --top 10 | not finished in {} s |",
                        limit.as_secs()
                    );
                    if name == "hull-100.off" || name == "bumpy-sphere.off" {
                        ok = false;
                    }
                }
            }
        }
    }
    if !ok {
        println!("some goal was missed or a run failed");
        std::process::exit(1);
    }
}
