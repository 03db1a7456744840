//! Exact force-closure verdicts (with certificate and its re-check) against the float test,
//! side by side on the same grasps: `cargo bench --bench verdicts`.

use certify_grasp::float::force_closure::{float_grasp_verdict, FloatContact, DEFAULT_TOLERANCE};
use certify_grasp::grasp::friction::inscribed_pyramid_about;
use certify_grasp::grasp::verdict::decide_grasp;
use certify_grasp::grasp::wrench::{Contact, Grasp};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use std::time::{Duration, Instant};

/// Contacts at the given points with inward normals, inscribed pyramids of mu and m sides.
fn grasp(contacts: &[(Vec3, Vec3)], mu: &Q, m: usize) -> Grasp {
    Grasp::new(
        contacts
            .iter()
            .map(|(p, n)| {
                let k = (0..3).min_by_key(|&i| n.0[i].abs()).unwrap_or(0);
                let mut e = Vec3::zero();
                e.0[k] = Q::one();
                let pyramid = inscribed_pyramid_about(n, &n.cross(&e), mu, m).expect("pyramid");
                Contact::new(p.clone(), pyramid.edges)
            })
            .collect(),
    )
}

/// The same primitive edges in f64 (the float test then sees the exact pyramid's edges).
fn float_contacts(g: &Grasp) -> Vec<FloatContact> {
    let f = |v: &Vec3| [v.x().to_f64(), v.y().to_f64(), v.z().to_f64()];
    g.contacts
        .iter()
        .map(|c| FloatContact {
            point: f(&c.point),
            edges: c.edges.iter().map(f).collect(),
        })
        .collect()
}

fn time<F: FnMut()>(mut f: F) -> Duration {
    // Repeat until at least 200 ms have passed; report the mean.
    let start = Instant::now();
    let mut runs = 0u32;
    while start.elapsed() < Duration::from_millis(200) || runs < 3 {
        f();
        runs += 1;
    }
    start.elapsed() / runs
}

fn main() {
    let q = |n: i64, d: i64| Q::new(n, d).expect("non-zero denominator");
    let v = |x: i64, y: i64, z: i64| Vec3::from_ints(x, y, z);
    let third = q(-1, 3);
    let tetra: Vec<(Vec3, Vec3)> = [v(1, 1, 1), v(1, -1, -1), v(-1, 1, -1), v(-1, -1, 1)]
        .into_iter()
        .map(|w| (w.scale(&third), w))
        .collect();
    let half = q(1, 2);
    let antipodal = vec![
        (Vec3::new(Q::zero(), half.clone(), half.clone()), v(1, 0, 0)),
        (Vec3::new(Q::one(), half.clone(), half.clone()), v(-1, 0, 0)),
    ];
    let one_face = vec![
        (Vec3::new(q(1, 4), q(1, 4), Q::zero()), v(0, 0, 1)),
        (Vec3::new(q(3, 4), q(1, 4), Q::zero()), v(0, 0, 1)),
        (Vec3::new(q(1, 2), q(3, 4), Q::zero()), v(0, 0, 1)),
    ];
    let cases: Vec<(&str, Grasp)> = vec![
        ("tetrahedron, m = 4", grasp(&tetra, &half, 4)),
        ("tetrahedron, m = 8", grasp(&tetra, &half, 8)),
        ("tetrahedron, m = 16", grasp(&tetra, &half, 16)),
        ("cube antipodal, m = 8", grasp(&antipodal, &half, 8)),
        ("cube one face, m = 8", grasp(&one_face, &half, 8)),
    ];
    println!(
        "{:<24} {:>8} {:>14} {:>14} {:>14} {:>8}",
        "grasp", "wrenches", "verdict", "exact", "float", "ratio"
    );
    for (name, g) in cases {
        let verdict = decide_grasp(&g).expect("verdict").verdict();
        let exact = time(|| {
            decide_grasp(&g).expect("verdict");
        });
        let fc = float_contacts(&g);
        let float = time(|| {
            float_grasp_verdict(&fc, DEFAULT_TOLERANCE).expect("float");
        });
        println!(
            "{:<24} {:>8} {:>14} {:>12.1?} {:>12.1?} {:>8.1}",
            name,
            g.wrench_count(),
            verdict.name(),
            exact,
            float,
            exact.as_secs_f64() / float.as_secs_f64()
        );
    }
}
