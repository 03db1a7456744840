//! `repair` on a 10,000-triangle mesh (real-meshes issue: under 5 s and 1 GB, the
//! self-intersection test included): a latitude-longitude sphere of 5,002 vertices with
//! 6-decimal coordinates, as an OBJ exporter writes it (thin triangles at the poles), plus
//! the same mesh with a zero-area triangle after every 100th one, so that repair has work
//! to do. Wall time and peak memory
//! (the child's maximum resident set) of `certify-grasp repair IN -o OUT.off`, whose output
//! is read back by the planner's reader, embeddedness test included.
//!
//! Run with `cargo bench --bench repair`; it exits with status 1 when a repair fails or
//! misses the goal.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

const RINGS: usize = 51;
const SEGMENTS: usize = 100;

/// The sphere's OBJ text; with `slivers`, after every 100th triangle a zero-area triangle
/// on one of its edges, whose third corner is a second `v` line with the coordinates of
/// that edge's end (welding makes them one vertex, and the triangle is dropped).
fn sphere_obj(slivers: bool) -> String {
    let mut vertices: Vec<[f64; 3]> = vec![[0.0, 0.0, 1.0]];
    for i in 1..RINGS {
        let theta = std::f64::consts::PI * i as f64 / RINGS as f64;
        for j in 0..SEGMENTS {
            let phi = 2.0 * std::f64::consts::PI * j as f64 / SEGMENTS as f64;
            vertices.push([
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            ]);
        }
    }
    vertices.push([0.0, 0.0, -1.0]);
    let id = |i: usize, j: usize| 1 + (i - 1) * SEGMENTS + j % SEGMENTS;
    let last = vertices.len() - 1;
    let mut triangles = Vec::new();
    for j in 0..SEGMENTS {
        triangles.push([0, id(1, j), id(1, j + 1)]);
    }
    for i in 1..RINGS - 1 {
        for j in 0..SEGMENTS {
            let (a, b, c, d) = (id(i, j), id(i, j + 1), id(i + 1, j), id(i + 1, j + 1));
            triangles.push([a, c, d]);
            triangles.push([a, d, b]);
        }
    }
    for j in 0..SEGMENTS {
        triangles.push([last, id(RINGS - 1, j + 1), id(RINGS - 1, j)]);
    }
    // 6 decimals, as the exporters of the real-mesh corpus write them.
    let mut text = String::new();
    for v in &vertices {
        text += &format!("v {:.6} {:.6} {:.6}\n", v[0], v[1], v[2]);
    }
    let mut extra = vertices.len();
    for (k, t) in triangles.iter().enumerate() {
        text += &format!("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
        if slivers && k % 100 == 50 {
            // A zero-area triangle on the edge (t0, t1): its third corner repeats t1's
            // coordinates as a new `v` line, which welding makes equal to t1.
            let v = vertices[t[1]];
            text += &format!("v {:.6} {:.6} {:.6}\n", v[0], v[1], v[2]);
            extra += 1;
            text += &format!("f {} {} {}\n", t[1] + 1, t[0] + 1, extra);
        }
    }
    text
}

/// Wall seconds and peak resident KB of one repair, or why it failed.
fn repair(input: &Path, output: &Path) -> Result<(f64, u64), String> {
    let start = Instant::now();
    let out = Command::new("/usr/bin/time")
        .args(["-f", "%M"])
        .arg(env!("CARGO_BIN_EXE_certify-grasp"))
        .arg("repair")
        .arg(input)
        .arg("-o")
        .arg(output)
        .output()
        .map_err(|e| format!("cannot run /usr/bin/time: {e}"))?;
    let wall = start.elapsed().as_secs_f64();
    let stderr = String::from_utf8_lossy(&out.stderr);
    if !out.status.success() {
        return Err(stderr.to_string());
    }
    let peak = stderr
        .lines()
        .last()
        .and_then(|l| l.trim().parse().ok())
        .unwrap_or(0);
    Ok((wall, peak))
}

fn main() {
    let scratch = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/repair-bench");
    std::fs::create_dir_all(&scratch).unwrap();
    println!(
        "{:<36} {:>9} {:>8} {:>8}  goal",
        "mesh", "triangles", "wall s", "peak MB"
    );
    let mut failed = false;
    for (name, slivers) in [
        ("sphere, 6 decimals", false),
        ("sphere with 100 slivers", true),
    ] {
        let input = scratch.join(format!("{}.obj", name.replace([' ', ','], "-")));
        let text = sphere_obj(slivers);
        let triangles = text.lines().filter(|l| l.starts_with("f ")).count();
        std::fs::write(&input, text).unwrap();
        match repair(&input, &scratch.join("out.off")) {
            Ok((wall, peak)) => {
                let met = wall < 5.0 && peak < 1_000_000;
                failed |= !met;
                println!(
                    "{:<36} {:>9} {:>8.2} {:>8.1}  < 5 s, < 1 GB: {}",
                    name,
                    triangles,
                    wall,
                    peak as f64 / 1000.0,
                    if met { "met" } else { "MISSED" }
                );
            }
            Err(e) => {
                failed = true;
                eprintln!("{name}: repair failed: {e}");
            }
        }
    }
    if failed {
        eprintln!("FAILED: a repair failed or missed its goal");
        std::process::exit(1);
    }
}
