//! The cost of coordinate digits (scale issue, item 1): one object, the 20-face geodesic
//! sphere of `corpus/scale`, written five ways, and planned at mu = 1/4 with the full
//! pyramids (`plan --pyramids full`, no proofs written): as shipped (integers, radius
//! 10,000); turned by the Cayley rotation of (1, 2, 3) (exact, denominators 15); and the
//! turned sphere at radius 1 rounded to 6 and to 9 decimals and to the nearest `float32`
//! (dyadic rationals, as a binary STL gives them). The turned copies have the same P3
//! quadruples as the original unless rounding moves one across the threshold, which the
//! table would show.
//!
//! Printed per copy: the longest coordinate (digits of numerator and denominator), the P3
//! quadruples and regions, CPU seconds (user + system, both cores), CPU seconds per P3
//! quadruple, and the ratio to the integer copy. Run with `cargo bench --bench digits`; it
//! exits with status 1 if a plan fails or a copy's P3 count differs from the original's.

use certify_grasp::num::Q;
use num_bigint::BigInt;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

#[path = "common/cpu.rs"]
mod cpu;
use cpu::children_cpu;

type Vertex = [Q; 3];

/// The vertices and faces of an OFF file with one comment line after the header.
fn read_off(path: &Path) -> (Vec<Vertex>, Vec<String>) {
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .collect();
    let counts: Vec<usize> = lines[1]
        .split_whitespace()
        .map(|c| c.parse().unwrap())
        .collect();
    let vertices = lines[2..2 + counts[0]]
        .iter()
        .map(|l| {
            let c: Vec<Q> = l.split_whitespace().map(|x| Q::parse(x).unwrap()).collect();
            [c[0].clone(), c[1].clone(), c[2].clone()]
        })
        .collect();
    let faces = lines[2 + counts[0]..2 + counts[0] + counts[1]]
        .iter()
        .map(|l| l.to_string())
        .collect();
    (vertices, faces)
}

fn write_off(path: &Path, vertices: &[Vertex], faces: &[String]) {
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), faces.len());
    for v in vertices {
        text += &format!("{} {} {}\n", v[0], v[1], v[2]);
    }
    for f in faces {
        text += f;
        text += "\n";
    }
    std::fs::write(path, text).unwrap();
}

/// The rotation matrix of the Cayley transform of (a, b, c): exact, rational.
fn cayley(a: i64, b: i64, c: i64) -> [[Q; 3]; 3] {
    let n = Q::from_int(1 + a * a + b * b + c * c);
    let e = |x: i64| Q::from_int(x) / &n;
    [
        [
            e(1 + a * a - b * b - c * c),
            e(2 * (a * b - c)),
            e(2 * (a * c + b)),
        ],
        [
            e(2 * (a * b + c)),
            e(1 - a * a + b * b - c * c),
            e(2 * (b * c - a)),
        ],
        [
            e(2 * (a * c - b)),
            e(2 * (b * c + a)),
            e(1 - a * a - b * b + c * c),
        ],
    ]
}

fn turned(v: &Vertex, r: &[[Q; 3]; 3]) -> Vertex {
    std::array::from_fn(|i| &(&(&r[i][0] * &v[0]) + &(&r[i][1] * &v[1])) + &(&r[i][2] * &v[2]))
}

/// `x` rounded to `places` decimals (halves up).
fn decimals(x: &Q, places: u32) -> Q {
    let scale = Q::from_bigint(BigInt::from(10).pow(places));
    let half = Q::new(1, 2).unwrap();
    Q::from_bigint((&(x * &scale) + &half).floor()) / &scale
}

/// `x` rounded to the nearest `float32`, exactly.
fn float32(x: &Q) -> Q {
    Q::from_f64_exact(f64::from(x.to_f64() as f32)).unwrap()
}

/// The digits of the longest numerator and denominator among the coordinates.
fn longest(vertices: &[Vertex]) -> (usize, usize) {
    let digits = |n: &BigInt| n.magnitude().to_string().len();
    let coords = || vertices.iter().flatten();
    (
        coords().map(|c| digits(c.numer())).max().unwrap_or(0),
        coords().map(|c| digits(c.denom())).max().unwrap_or(0),
    )
}

struct Run {
    cpu: f64,
    wall: f64,
    p3: u64,
    regions: u64,
}

fn plan(object: &Path) -> Option<Run> {
    let before = children_cpu();
    let start = Instant::now();
    let output = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .arg("plan")
        .arg(object)
        .args(["--mu", "1/4", "--pyramids", "full", "--quiet", "--json"])
        .output()
        .ok()?;
    let wall = start.elapsed().as_secs_f64();
    let cpu = children_cpu().saturating_sub(before).as_secs_f64();
    if !output.status.success() {
        eprintln!(
            "{}: {}",
            object.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        return None;
    }
    let result: serde_json::Value = serde_json::from_slice(&output.stdout).ok()?;
    Some(Run {
        cpu,
        wall,
        p3: result["summary"]["p3_holds"].as_u64()?,
        regions: result["summary"]["regions"].as_u64()?,
    })
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scratch = root.join("target/digits-bench");
    std::fs::create_dir_all(&scratch).unwrap();
    let (vertices, faces) = read_off(&root.join("corpus/scale/icosphere-20.off"));
    let rotation = cayley(1, 2, 3);
    let unit = Q::new(1, 10_000).unwrap();
    let turned: Vec<Vertex> = vertices.iter().map(|v| turned(v, &rotation)).collect();
    let small: Vec<Vertex> = turned
        .iter()
        .map(|v| v.clone().map(|c| &c * &unit))
        .collect();
    let rounded = |f: &dyn Fn(&Q) -> Q| -> Vec<Vertex> {
        small.iter().map(|v| v.clone().map(|c| f(&c))).collect()
    };
    let copies: Vec<(&str, Vec<Vertex>)> = vec![
        ("integers", vertices.clone()),
        ("turned, denominators 15", turned.clone()),
        ("turned, 6 decimals", rounded(&|c| decimals(c, 6))),
        ("turned, 9 decimals", rounded(&|c| decimals(c, 9))),
        ("turned, float32", rounded(&float32)),
    ];
    println!(
        "{:<26} {:>12} {:>4} {:>7} {:>8} {:>8} {:>10} {:>9}",
        "copy", "digits n/d", "P3", "regions", "cpu s", "wall s", "cpu s/P3", "x integer"
    );
    let mut failed = false;
    let mut base: Option<(f64, u64)> = None;
    for (k, (name, copy)) in copies.iter().enumerate() {
        let path = scratch.join(format!("copy-{k}.off"));
        write_off(&path, copy, &faces);
        let Some(run) = plan(&path) else {
            failed = true;
            continue;
        };
        let per = run.cpu / run.p3.max(1) as f64;
        let (base_per, base_p3) = *base.get_or_insert((per, run.p3));
        if run.p3 != base_p3 {
            eprintln!(
                "{name}: {} P3 quadruples, the original has {base_p3}",
                run.p3
            );
            failed = true;
        }
        let (n, d) = longest(copy);
        println!(
            "{:<26} {:>12} {:>4} {:>7} {:>8.2} {:>8.2} {:>10.3} {:>9.2}",
            name,
            format!("{n}/{d}"),
            run.p3,
            run.regions,
            run.cpu,
            run.wall,
            per,
            per / base_per
        );
    }
    println!("plan --mu 1/4 --pyramids full of corpus/scale/icosphere-20.off (20 faces, 4845 quadruples), no proofs written");
    if failed {
        eprintln!("FAILED: a plan failed or a copy's P3 count differs");
        std::process::exit(1);
    }
}
