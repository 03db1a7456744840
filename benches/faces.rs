//! `faces` on objects with one large polygon: a prism over a convex n-gon (the points
//! (i, i^2)), the regular tetrahedron with every edge cut into k segments (faces of 3k
//! collinear-cornered vertices), and a prism over a non-convex star of n corners. Each row
//! times building the object from its polygons (the whole of `faces` but reading and
//! printing) and checks the face count. Convex polygons are linear work; the star is
//! triangulated and merged, which stays quadratic. Run with `cargo bench --bench faces`.

use certify_grasp::grasp::faces::object_from_polygons;
use certify_grasp::linalg::Vec3;
use std::time::Instant;

/// A prism of height 1 over the polygon `base` (counter-clockwise about +z).
fn prism(base: &[(i64, i64)]) -> (Vec<Vec3>, Vec<Vec<usize>>) {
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
fn cut_tetrahedron(k: i64) -> (Vec<Vec3>, Vec<Vec<usize>>) {
    let corners = [[0, 0, 0], [k, 0, 0], [0, k, 0], [0, 0, k]];
    let mut vertices: Vec<Vec3> = Vec::new();
    let mut index = std::collections::BTreeMap::new();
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

/// Builds the object and prints its row; `faces` is the expected face count (`None`: at
/// least one piece per cap of a prism, since a star's split is the greedy merge's).
fn row(name: &str, (vertices, polygons): (Vec<Vec3>, Vec<Vec<usize>>), faces: Option<usize>) {
    let largest = polygons.iter().map(Vec::len).max().unwrap_or(0);
    let sides = polygons.len() - 2;
    let start = Instant::now();
    let object = object_from_polygons(vertices, polygons).expect("a valid object");
    let seconds = start.elapsed().as_secs_f64();
    let found = object.faces.len();
    match faces {
        Some(expected) => assert_eq!(found, expected, "{name}"),
        None => assert!(found > sides + 2, "{name}: {found} faces"),
    }
    println!("{name:<28} {largest:>9} {found:>8} {seconds:>9.3}");
}

fn main() {
    println!(
        "{:<28} {:>9} {:>8} {:>9}",
        "object", "polygon", "faces", "seconds"
    );
    for n in [1_000, 10_000, 100_000] {
        let base: Vec<(i64, i64)> = (0..n).map(|i| (i, i * i)).collect();
        row(
            &format!("convex prism, n = {n}"),
            prism(&base),
            Some(n as usize + 2),
        );
    }
    for k in [1_000, 33_333] {
        row(
            &format!("cut tetrahedron, k = {k}"),
            cut_tetrahedron(k),
            Some(4),
        );
    }
    for n in [200, 1_000] {
        let star: Vec<(i64, i64)> = (0..n)
            .map(|i| {
                let r = if i % 2 == 0 { 100_000.0 } else { 90_000.0 };
                let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                ((r * a.cos()).round() as i64, (r * a.sin()).round() as i64)
            })
            .collect();
        row(&format!("star prism, n = {n}"), prism(&star), None);
    }
}
