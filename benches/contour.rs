//! Contour tracking on the concurrent-grasp polytopes of the regular tetrahedron, m = 3..8.

use certify_grasp::num::Q;
use certify_grasp::polytope::projection::contour::contour_project;
use certify_grasp::polytope::{HPolytope, Inequality};

type V3 = [Q; 3];

fn v(a: i64, b: i64, c: i64) -> V3 {
    [Q::from_int(a), Q::from_int(b), Q::from_int(c)]
}
fn sub(a: &V3, b: &V3) -> V3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}
fn add(a: &V3, b: &V3) -> V3 {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}
fn scale(a: &V3, s: &Q) -> V3 {
    [&a[0] * s, &a[1] * s, &a[2] * s]
}
fn dot(a: &V3, b: &V3) -> Q {
    &(&(&a[0] * &b[0]) + &(&a[1] * &b[1])) + &(&a[2] * &b[2])
}
fn cross(a: &V3, b: &V3) -> V3 {
    [
        &(&a[1] * &b[2]) - &(&a[2] * &b[1]),
        &(&a[2] * &b[0]) - &(&a[0] * &b[2]),
        &(&a[0] * &b[1]) - &(&a[1] * &b[0]),
    ]
}

/// Rational point of the unit circle near angle theta (stereographic, t ~ tan(theta/2)).
fn circle(theta: f64) -> (Q, Q) {
    let t = (theta / 2.0).tan();
    if t.abs() > 1e6 {
        return (Q::from_int(-1), Q::zero());
    }
    let t = Q::new((t * 64.0).round() as i64, 64).unwrap();
    let t2 = &t * &t;
    let den = &Q::one() + &t2;
    let c = &(&Q::one() - &t2) / &den;
    let s = &(&t * &Q::from_int(2)) / &den;
    (c, s)
}

/// The polytope P_s (signs all +) of faces 0..3 of the regular tetrahedron, mu = 1/4.
fn grasp_polytope(m: usize) -> HPolytope {
    let verts = [v(1, 1, 1), v(1, -1, -1), v(-1, 1, -1), v(-1, -1, 1)];
    let mut rows = Vec::new();
    for i in 0..4 {
        let corners: Vec<&V3> = (0..4).filter(|&j| j != i).map(|j| &verts[j]).collect();
        let p = corners[0].clone();
        let u = sub(corners[1], corners[0]);
        let w = sub(corners[2], corners[0]);
        let normal = verts[i].clone();
        let t1 = u.clone();
        let t2 = cross(&normal, &t1);
        let r1 = Q::new(3, 20).unwrap();
        let r2 = Q::new(2, 25).unwrap();
        let edges: Vec<V3> = (0..m)
            .map(|j| {
                let (c, s) = circle(2.0 * std::f64::consts::PI * j as f64 / m as f64);
                add(
                    &add(&normal, &scale(&t1, &(&r1 * &c))),
                    &scale(&t2, &(&r2 * &s)),
                )
            })
            .collect();
        for j in 0..m {
            let mut n = cross(&edges[j], &edges[(j + 1) % m]);
            if dot(&n, &normal).is_negative() {
                n = scale(&n, &Q::from_int(-1));
            }
            // (x0 - p - a u - b w) . n >= 0.
            let mut coeffs = vec![Q::zero(); 11];
            coeffs[2 * i] = dot(&u, &n);
            coeffs[2 * i + 1] = dot(&w, &n);
            for e in 0..3 {
                coeffs[8 + e] = -n[e].clone();
            }
            rows.push(Inequality {
                coeffs,
                rhs: -dot(&p, &n),
            });
        }
        let mut face = |a: i64, b: i64, rhs: i64| {
            let mut coeffs = vec![Q::zero(); 11];
            coeffs[2 * i] = Q::from_int(a);
            coeffs[2 * i + 1] = Q::from_int(b);
            rows.push(Inequality {
                coeffs,
                rhs: Q::from_int(rhs),
            });
        };
        face(-1, 0, 0);
        face(0, -1, 0);
        face(1, 1, 1);
    }
    HPolytope {
        dim: 11,
        inequalities: rows,
        equalities: Vec::new(),
    }
}

fn main() {
    println!(
        "{:>2} {:>5} {:>8} {:>8} {:>8} {:>7} {:>6} {:>9}",
        "m", "rows", "combos", "vertices", "edges", "output", "final", "seconds"
    );
    for m in 3..=8 {
        let p = grasp_polytope(m);
        match contour_project(&p, &[8, 9, 10]) {
            Ok(r) => {
                let s = r.stats;
                println!(
                    "{:>2} {:>5} {:>8} {:>8} {:>8} {:>7} {:>6} {:>9.3}",
                    m,
                    s.rows_in,
                    s.combinations_checked,
                    s.vertices_found,
                    s.edges_found,
                    s.output_size,
                    s.final_size,
                    s.seconds
                );
            }
            Err(e) => println!("{m}: {e}"),
        }
    }
}
