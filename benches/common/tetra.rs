//! The concurrent-grasp polytopes of the regular tetrahedron (SPEC sections 1, 2 and 4),
//! built directly from the geometry so that benchmarks and tests share them.

use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::polytope::{HPolytope, Inequality};

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap_or_else(Q::zero)
}

/// A rational point `(c, s)` of the unit circle near angle `2 pi j / m`: the Pythagorean
/// parametrisation of `t = tan(pi j / m)` rounded to tenths (exact for m = 4).
pub fn circle_point(j: usize, m: usize) -> (Q, Q) {
    let angle = std::f64::consts::PI * (j as f64) / (m as f64);
    // tan is infinite at a half turn: the point (-1, 0).
    if 2 * j == m {
        return (Q::from_int(-1), Q::zero());
    }
    let t = q((angle.tan() * 10.0).round() as i64, 10);
    let t2 = &t * &t;
    let den = Q::one() + &t2;
    let c = (Q::one() - t2) / den.clone();
    let s = (Q::from_int(2) * t) / den;
    (c, s)
}

/// The face data: origin p, axes u, v, inward normal N.
pub struct TriangleFace {
    pub p: Vec3,
    pub u: Vec3,
    pub v: Vec3,
    pub n: Vec3,
}

/// The four faces of the tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1); face i is
/// opposite vertex i and its inward normal is vertex i.
pub fn tetrahedron_faces() -> Vec<TriangleFace> {
    let v = [
        Vec3::from_ints(1, 1, 1),
        Vec3::from_ints(1, -1, -1),
        Vec3::from_ints(-1, 1, -1),
        Vec3::from_ints(-1, -1, 1),
    ];
    (0..4)
        .map(|i| {
            let others: Vec<&Vec3> = (0..4).filter(|&j| j != i).map(|j| &v[j]).collect();
            let p = others[0].clone();
            TriangleFace {
                u: others[1].sub(&p),
                v: others[2].sub(&p),
                p,
                n: v[i].clone(),
            }
        })
        .collect()
}

/// The inscribed m-sided pyramid's facet normals at a face: edges
/// `e_j = N + r1 c_j t1 + r2 s_j t2` with `t1 = u`, `t2 = N x t1`, `r_k |t_k| < mu |N|`
/// for mu = 1/4, and normals `n_j = e_j x e_(j+1)` oriented so that `n_j . N > 0`.
pub fn pyramid_normals(face: &TriangleFace, m: usize) -> Vec<Vec3> {
    let t1 = face.u.clone();
    let t2 = face.n.cross(&t1);
    // |N|^2 = 3, |t1|^2 = 8, |t2|^2 = 24; (mu |N|)^2 = 3/16.
    // r1 = 3/20: r1^2 |t1|^2 = 0.18 < 0.1875; r2 = 1/12: r2^2 |t2|^2 = 1/6 < 0.1875.
    let (r1, r2) = (q(3, 20), q(1, 12));
    debug_assert!(&r1 * &r1 * t1.norm_squared() < q(3, 16));
    debug_assert!(&r2 * &r2 * t2.norm_squared() < q(3, 16));
    let edges: Vec<Vec3> = (0..m)
        .map(|j| {
            let (c, s) = circle_point(j, m);
            face.n
                .add(&t1.scale(&(&r1 * &c)))
                .add(&t2.scale(&(&r2 * &s)))
        })
        .collect();
    (0..m)
        .map(|j| {
            let normal = edges[j].cross(&edges[(j + 1) % m]);
            if normal.dot(&face.n).is_negative() {
                normal.neg()
            } else {
                normal
            }
        })
        .collect()
}

/// P_s for s = ++++ in R^11, variables (a1, b1, .., a4, b4, x0, y0, z0): the 4m pyramid rows
/// `(x0 - x_i(a_i, b_i)) . n_ij >= 0` (written `-n.x0 + (n.u) a + (n.v) b <= -n.p`) and the
/// 12 triangle rows `a >= 0, b >= 0, a + b <= 1`, face by face.
pub fn grasp_polytope(m: usize) -> HPolytope {
    let faces = tetrahedron_faces();
    let mut rows = Vec::new();
    for (i, face) in faces.iter().enumerate() {
        for n in pyramid_normals(face, m) {
            let mut coeffs = vec![Q::zero(); 11];
            coeffs[2 * i] = n.dot(&face.u);
            coeffs[2 * i + 1] = n.dot(&face.v);
            for k in 0..3 {
                coeffs[8 + k] = -n.0[k].clone();
            }
            rows.push(Inequality::new(coeffs, -n.dot(&face.p)));
        }
    }
    for i in 0..4 {
        for (ca, cb, rhs) in [(-1, 0, 0), (0, -1, 0), (1, 1, 1)] {
            let mut coeffs = vec![Q::zero(); 11];
            coeffs[2 * i] = Q::from_int(ca);
            coeffs[2 * i + 1] = Q::from_int(cb);
            rows.push(Inequality::new(coeffs, Q::from_int(rhs)));
        }
    }
    HPolytope::from_inequalities(11, rows)
}
