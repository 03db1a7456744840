//! What one exact verdict costs a library caller who has float64 arrays: the Rust side of
//! `python/bench/bench_verdict.py`, which runs this on the same grasps and prints the ratio.
//! Per grasp: each f64 read exactly (`Q::from_f64_exact`), the contacts built with their
//! inscribed pyramids (`formats::contacts::build_grasp`), the verdict with its certificate,
//! the cone-level verdict and the rank: what `certify_grasp.verdict` does.
//!
//! CPU time, best of 5 rounds. `cargo bench --bench verdict_call -- GRASPS.json` (a list of grasps, each
//! `{"points": [[x, y, z], ...], "normals": [...], "mu": 0.5, "m": 4}` with JSON floats).

use certify_grasp::formats::contacts::{build_grasp, ContactSpec, Friction};
use certify_grasp::grasp::coulomb::cone_verdict;
use certify_grasp::grasp::verdict::{decide_grasp, rank_profile};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use serde::Deserialize;

#[derive(Deserialize)]
struct FloatGrasp {
    points: Vec<[f64; 3]>,
    normals: Vec<[f64; 3]>,
    mu: f64,
    m: usize,
}

fn exact(v: &[f64; 3]) -> Vec3 {
    let q = |x: f64| Q::from_f64_exact(x).expect("finite");
    Vec3::new(q(v[0]), q(v[1]), q(v[2]))
}

/// The verdict's name, so that the work cannot be optimised away.
fn verdict(g: &FloatGrasp) -> &'static str {
    let specs: Vec<ContactSpec> = g
        .points
        .iter()
        .zip(&g.normals)
        .map(|(p, n)| ContactSpec::Normal {
            point: exact(p),
            normal: exact(n),
        })
        .collect();
    let friction = Friction {
        mu: Q::from_f64_exact(g.mu),
        cone: g.m,
    };
    let parsed = build_grasp(&specs, &friction, None).expect("grasp");
    let certificate = decide_grasp(&parsed.grasp).expect("verdict");
    let cones = parsed.cones.as_ref().map(|c| cone_verdict(&certificate, c));
    let rank = rank_profile(&parsed.grasp.primitive_wrenches()).rank();
    std::hint::black_box((cones, rank));
    certificate.verdict().name()
}

/// CPU seconds of this process (the machine may be shared: wall time would count others).
fn cpu_seconds() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec, which `t` is.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

fn main() {
    let Some(path) = std::env::args().skip(1).find(|a| !a.starts_with("--")) else {
        eprintln!("usage: cargo bench --bench verdict_call -- GRASPS.json");
        std::process::exit(2);
    };
    let text = std::fs::read_to_string(&path).expect("read the grasps");
    let grasps: Vec<FloatGrasp> = serde_json::from_str(&text).expect("grasps JSON");
    let rounds = 5;
    let mut best = f64::INFINITY;
    let mut names = Vec::new();
    for _ in 0..rounds {
        let start = cpu_seconds();
        names = grasps.iter().map(verdict).collect();
        best = best.min(cpu_seconds() - start);
    }
    let count = |v: &str| names.iter().filter(|n| **n == v).count();
    println!(
        "rust: {} grasps, best of {rounds}: {:.1} us CPU per grasp (force-closure {}, marginal {}, none {})",
        grasps.len(),
        best / grasps.len() as f64 * 1e6,
        count("force-closure"),
        count("marginal"),
        count("none")
    );
}
