//! Convex hulls of small integer point sets, exactly, for the property tests: every
//! triple spans a candidate plane, kept when all points lie on one side.

use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use std::cmp::Ordering;

/// The convex hull of integer points as polygons (vertex cycles wound counter-clockwise
/// seen from outside), by brute force: every triple spans a candidate plane, kept when all
/// points lie on one side; each face keeps only its extreme points.
pub fn hull(points: &[[i64; 3]]) -> Option<(Vec<Vec3>, Vec<Vec<usize>>)> {
    let p: Vec<Vec3> = points
        .iter()
        .map(|c| Vec3::from_ints(c[0], c[1], c[2]))
        .collect();
    let n = p.len();
    let mut planes: Vec<(Vec3, Q)> = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let normal = p[j].sub(&p[i]).cross(&p[k].sub(&p[i]));
                if normal.is_zero() {
                    continue;
                }
                let offset = normal.dot(&p[i]);
                let sides: Vec<Ordering> = p.iter().map(|x| normal.dot(x).cmp(&offset)).collect();
                let (outward, offset) = if sides.iter().all(|s| *s != Ordering::Greater) {
                    (normal, offset)
                } else if sides.iter().all(|s| *s != Ordering::Less) {
                    (normal.neg(), -offset)
                } else {
                    continue;
                };
                let same = planes.iter().any(|(m, d)| {
                    m.cross(&outward).is_zero() && m.dot(&outward).is_positive() && {
                        // Same plane: the offsets scale with the normals.
                        let ratio = m.dot(&outward) / m.dot(m);
                        (d * &ratio) == offset
                    }
                });
                if !same {
                    planes.push((outward, offset));
                }
            }
        }
    }
    if planes.len() < 4 {
        return None;
    }
    let mut used: Vec<usize> = Vec::new();
    let mut polygons = Vec::new();
    for (normal, offset) in &planes {
        let on: Vec<usize> = (0..n).filter(|&i| &normal.dot(&p[i]) == offset).collect();
        let face = extreme_cycle(&p, &on, normal);
        if face.len() < 3 {
            return None;
        }
        used.extend(&face);
        polygons.push(face);
    }
    used.sort();
    used.dedup();
    let position = |v: usize| used.iter().position(|&u| u == v).unwrap_or(0);
    let vertices = used.iter().map(|&i| p[i].clone()).collect();
    let polygons = polygons
        .into_iter()
        .map(|f| f.into_iter().map(position).collect())
        .collect();
    Some((vertices, polygons))
}

/// The extreme points among `on` (coplanar, outward normal `normal`) in counter-clockwise
/// order seen from outside: a gift-wrapping walk with exact orientation tests.
fn extreme_cycle(p: &[Vec3], on: &[usize], normal: &Vec3) -> Vec<usize> {
    // Orientation of (a, b, c) seen from outside: sign of ((b - a) x (c - a)) . normal.
    let orient = |a: usize, b: usize, c: usize| p[b].sub(&p[a]).cross(&p[c].sub(&p[a])).dot(normal);
    let Some(&start) = on.iter().min_by(|&&a, &&b| p[a].0.cmp(&p[b].0)) else {
        return Vec::new();
    };
    let mut cycle = vec![start];
    let mut current = start;
    loop {
        let mut next: Option<usize> = None;
        for &c in on {
            if c == current {
                continue;
            }
            next = match next {
                None => Some(c),
                Some(b) => {
                    let o = orient(current, b, c);
                    // Keep the candidate with every other point to its left; on ties keep
                    // the farther one, so collinear points are skipped.
                    let farther =
                        p[c].sub(&p[current]).norm_squared() > p[b].sub(&p[current]).norm_squared();
                    if o.is_negative() || (o.is_zero() && farther) {
                        Some(c)
                    } else {
                        Some(b)
                    }
                }
            };
        }
        let Some(n) = next else { break };
        if n == start || cycle.len() > on.len() {
            break;
        }
        cycle.push(n);
        current = n;
    }
    cycle
}

/// The polyhedron as an OFF file.
pub fn off_text(vertices: &[Vec3], polygons: &[Vec<usize>]) -> String {
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), polygons.len());
    for v in vertices {
        text.push_str(&format!("{} {} {}\n", v.0[0], v.0[1], v.0[2]));
    }
    for p in polygons {
        let ids: Vec<String> = p.iter().map(|i| i.to_string()).collect();
        text.push_str(&format!("{} {}\n", p.len(), ids.join(" ")));
    }
    text
}
