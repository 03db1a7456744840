//! The embeddedness test on meshes of about 10,000 triangles and more: the planner's
//! (`grasp::mesh::embedded::check`, the sweep, in `i128` while coordinates stay below 2^40)
//! and the checker's own (`check::mesh::Mesh::embedded`, rationals), each timed alone, and
//! the quadratic all-pairs reference on the smallest mesh for the ratio. Meshes:
//!
//! - a bumpy box: an N x N grid of random integer heights over a flat N x N floor (every
//!   floor triangle coplanar with its neighbours: the in-plane predicates), with walls;
//!   and the same scaled by 10^20 / 3 (the planner's `BigInt` path);
//! - an icosphere: the icosahedron subdivided and pushed onto the sphere of radius 10^6,
//!   rounded to integers (no two triangles coplanar);
//! - a convex prism over 10,000 points (i, i^2): two caps of 10,000 corners, cut into
//!   balanced fans;
//! - the regular tetrahedron with every edge cut into k segments: four faces of 3k corners,
//!   3(k - 1) of them straight, whose triangles meet their neighbours' along shared pieces
//!   (the exact intersections and the shared pieces decide those);
//! - a prism over a star of 1,000 corners (its caps ear-clipped).
//!
//! Run with `cargo bench --bench embedded`.

use certify_grasp::check::mesh::parse;
use certify_grasp::grasp::mesh::embedded::{check, check_all_pairs};
use certify_grasp::linalg::Vec3;
use certify_grasp::proof::types::MeshFormat;
use std::collections::BTreeMap;
use std::time::Instant;

type Mesh = (Vec<Vec3>, Vec<Vec<usize>>);

/// The closed bumpy box over an `n` x `n` grid, heights from a fixed linear congruential
/// sequence in 10..20.
fn bumpy_box(n: usize) -> Mesh {
    let mut seed: u64 = 1997;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        10 + (seed >> 33) as i64 % 10
    };
    let side = n + 1;
    let mut vertices = Vec::new();
    for level in 0..2 {
        for i in 0..side {
            for j in 0..side {
                let z = if level == 0 { 0 } else { next() };
                vertices.push(Vec3::from_ints(i as i64, j as i64, z));
            }
        }
    }
    let at = |level: usize, i: usize, j: usize| level * side * side + i * side + j;
    let mut polygons = Vec::new();
    for i in 0..n {
        for j in 0..n {
            // Floor seen from below (outward -z), top from above.
            let (a, b, c, d) = (
                at(0, i, j),
                at(0, i + 1, j),
                at(0, i + 1, j + 1),
                at(0, i, j + 1),
            );
            polygons.push(vec![a, c, b]);
            polygons.push(vec![a, d, c]);
            let (a, b, c, d) = (
                at(1, i, j),
                at(1, i + 1, j),
                at(1, i + 1, j + 1),
                at(1, i, j + 1),
            );
            polygons.push(vec![a, b, c]);
            polygons.push(vec![a, c, d]);
        }
    }
    // The rim of the grid, counter-clockwise from above, and a wall quad (two triangles)
    // under each of its edges.
    let mut rim = Vec::new();
    rim.extend((0..n).map(|i| (i, 0)));
    rim.extend((0..n).map(|j| (n, j)));
    rim.extend((0..n).map(|i| (n - i, n)));
    rim.extend((0..n).map(|j| (0, n - j)));
    for k in 0..rim.len() {
        let (p, q) = (rim[k], rim[(k + 1) % rim.len()]);
        let (a, b) = (at(0, p.0, p.1), at(0, q.0, q.1));
        let (c, d) = (at(1, q.0, q.1), at(1, p.0, p.1));
        polygons.push(vec![a, b, c]);
        polygons.push(vec![a, c, d]);
    }
    (vertices, polygons)
}

/// The icosahedron subdivided `levels` times, on the sphere of radius 10^6, rounded.
fn icosphere(levels: usize) -> Mesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut points: Vec<[f64; 3]> = vec![
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let mut faces: Vec<[usize; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..levels {
        let mut middle: BTreeMap<(usize, usize), usize> = BTreeMap::new();
        let mut split = |a: usize, b: usize, points: &mut Vec<[f64; 3]>| {
            *middle.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (points[a], points[b]);
                points.push([0, 1, 2].map(|k| (p[k] + q[k]) / 2.0));
                points.len() - 1
            })
        };
        let mut next = Vec::new();
        for [a, b, c] in faces {
            let (ab, bc, ca) = (
                split(a, b, &mut points),
                split(b, c, &mut points),
                split(c, a, &mut points),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    let vertices = points
        .iter()
        .map(|p| {
            let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            let [x, y, z] = p.map(|c| (c / r * 1e6).round() as i64);
            Vec3::from_ints(x, y, z)
        })
        .collect();
    (vertices, faces.iter().map(|f| f.to_vec()).collect())
}

/// The prism of height 1 over the convex polygon of the points (i, i^2).
fn prism(n: i64) -> Mesh {
    let base: Vec<(i64, i64)> = (0..n).map(|i| (i, i * i)).collect();
    let n = base.len();
    let mut vertices: Vec<Vec3> = base
        .iter()
        .map(|&(x, y)| Vec3::from_ints(x, y, 0))
        .collect();
    vertices.extend(base.iter().map(|&(x, y)| Vec3::from_ints(x, y, 1)));
    let mut polygons = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        polygons.push(vec![i, j, n + j, n + i]);
    }
    (vertices, polygons)
}

/// The tetrahedron (0,0,0), (k,0,0), (0,k,0), (0,0,k) with each edge cut into k segments.
fn cut_tetrahedron(k: i64) -> Mesh {
    let corners = [[0, 0, 0], [k, 0, 0], [0, k, 0], [0, 0, k]];
    let mut vertices: Vec<Vec3> = Vec::new();
    let mut index = BTreeMap::new();
    let mut point = |a: usize, b: usize, t: i64| {
        let p: [i64; 3] =
            std::array::from_fn(|c| (corners[a][c] * (k - t) + corners[b][c] * t) / k);
        *index.entry(p).or_insert_with(|| {
            vertices.push(Vec3::from_ints(p[0], p[1], p[2]));
            vertices.len() - 1
        })
    };
    let mut polygons = Vec::new();
    for [a, b, c] in [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]] {
        let mut cycle = Vec::new();
        for (x, y) in [(a, b), (b, c), (c, a)] {
            for t in 0..k {
                cycle.push(point(x, y, t));
            }
        }
        polygons.push(cycle);
    }
    (vertices, polygons)
}

/// A prism of height 1 over the star of `n` corners, radii 100,000 and 90,000 alternately.
fn star_prism(n: usize) -> Mesh {
    let star: Vec<(i64, i64)> = (0..n)
        .map(|i| {
            let r = if i % 2 == 0 { 100_000.0 } else { 90_000.0 };
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            ((r * a.cos()).round() as i64, (r * a.sin()).round() as i64)
        })
        .collect();
    let mut vertices: Vec<Vec3> = star
        .iter()
        .map(|&(x, y)| Vec3::from_ints(x, y, 0))
        .collect();
    vertices.extend(star.iter().map(|&(x, y)| Vec3::from_ints(x, y, 1)));
    let mut polygons = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        polygons.push(vec![i, j, n + j, n + i]);
    }
    (vertices, polygons)
}

fn off_text((vertices, polygons): &Mesh) -> String {
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), polygons.len());
    for v in vertices {
        text.push_str(&format!("{} {} {}\n", v.0[0], v.0[1], v.0[2]));
    }
    for p in polygons {
        let ids: Vec<String> = p.iter().map(ToString::to_string).collect();
        text.push_str(&format!("{} {}\n", p.len(), ids.join(" ")));
    }
    text
}

fn row(name: &str, mesh: &Mesh, all_pairs: bool) {
    let triangles: usize = mesh.1.iter().map(|p| p.len() - 2).sum();
    let start = Instant::now();
    check(&mesh.0, &mesh.1).expect("embedded");
    let planner = start.elapsed().as_secs_f64();
    let text = off_text(mesh);
    let read = parse(MeshFormat::Off, text.as_bytes()).expect("reads");
    let start = Instant::now();
    read.check_polygons().expect("proper polygons");
    read.embedded().expect("embedded");
    let checker = start.elapsed().as_secs_f64();
    let reference = if all_pairs {
        let start = Instant::now();
        check_all_pairs(&mesh.0, &mesh.1).expect("embedded");
        format!("{:>12.3}", start.elapsed().as_secs_f64())
    } else {
        format!("{:>12}", "-")
    };
    println!("{name:<28} {triangles:>9} {planner:>9.3} {checker:>9.3} {reference}");
}

fn main() {
    println!(
        "{:<28} {:>9} {:>9} {:>9} {:>12}",
        "mesh", "triangles", "planner", "checker", "all pairs"
    );
    row("bumpy box, N = 12", &bumpy_box(12), true);
    row("bumpy box, N = 50", &bumpy_box(50), false);
    let (vertices, polygons) = bumpy_box(50);
    let k = certify_grasp::num::Q::from_bigint(num_bigint::BigInt::from(10).pow(20))
        / certify_grasp::num::Q::from_int(3);
    let huge = (vertices.iter().map(|v| v.scale(&k)).collect(), polygons);
    row("the same times 10^20 / 3", &huge, false);
    row("icosphere, 4 subdivisions", &icosphere(4), false);
    row("icosphere, 5 subdivisions", &icosphere(5), false);
    row("convex prism, n = 10000", &prism(10_000), false);
    row("cut tetrahedron, k = 1000", &cut_tetrahedron(1_000), false);
    row(
        "cut tetrahedron, k = 33333",
        &cut_tetrahedron(33_333),
        false,
    );
    row("star prism, n = 1000", &star_prism(1_000), false);
    println!(
        "(seconds; triangles: corners - 2 per polygon, straight corners' degenerate ones \
         included; planner: i128 sweep, BigInt for the scaled box; checker: its own test)"
    );
}
