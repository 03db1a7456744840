//! Shared by the proof and checker tests: the golden tetrahedron region, built by the
//! certificate builder from a hand-made object and hand-made inscribed pyramids.

#![allow(dead_code)]

use certify_grasp::grasp::{EdgeConstraint, Face, Object};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::proof::writer::{region_proof, RegionInput};
use certify_grasp::proof::RegionsProof;
use std::path::PathBuf;

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

pub const GOLDEN: &str = "proofs/tetrahedron-small-box.proof.json";
pub const OBJECT: &str = "proofs/objects/tetrahedron.off";
/// The object path as recorded in the golden proof (relative to `proofs/`).
pub const OBJECT_RECORDED: &str = "objects/tetrahedron.off";

/// The regular tetrahedron, faces in the OFF file's order: corners as wound in the file,
/// origin the first corner, u and v the edges from it, inward normal -(u x v).
pub fn tetrahedron() -> Object {
    let p = [
        Vec3::from_ints(1, 1, 1),
        Vec3::from_ints(1, -1, -1),
        Vec3::from_ints(-1, 1, -1),
        Vec3::from_ints(-1, -1, 1),
    ];
    let polygons = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
    let faces = polygons
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let (a, b, c) = (&p[t[0]], &p[t[1]], &p[t[2]]);
            let u = b.sub(a);
            let v = c.sub(a);
            let edge = |ca: i64, cb: i64, rhs: i64| EdgeConstraint {
                ca: Q::from_int(ca),
                cb: Q::from_int(cb),
                rhs: Q::from_int(rhs),
            };
            Face {
                corners: vec![a.clone(), b.clone(), c.clone()],
                normal: u.cross(&v).neg(),
                origin: a.clone(),
                u,
                v,
                edges: vec![edge(-1, 0, 0), edge(0, -1, 0), edge(1, 1, 1)],
                source_polygons: vec![k],
            }
        })
        .collect();
    Object {
        vertices: p.to_vec(),
        faces,
        centre_of_mass: Vec3::zero(),
        is_convex: true,
    }
}

/// The largest k/1000 strictly below sqrt(x).
fn root_below(x: &Q) -> Q {
    let scaled = x * Q::from_int(1_000_000);
    let mut k = scaled.floor().sqrt();
    let kq = Q::from_bigint(k.clone());
    if &kq * &kq == scaled {
        k -= 1;
    }
    Q::from_bigint(k) / Q::from_int(1000)
}

/// The inscribed 4-sided pyramid of SPEC section 2: e_j = N + r1 c_j t1 + r2 s_j t2 with
/// t1 = u, t2 = N x u, (c_j, s_j) = (1,0), (0,1), (-1,0), (0,-1), and r_k the largest
/// multiple of 1/1000 strictly below mu |N| / |t_k|.
pub fn pyramid(face: &Face, mu: &Q) -> Vec<Vec3> {
    let n = &face.normal;
    let t1 = face.u.clone();
    let t2 = n.cross(&t1);
    let r = |t: &Vec3| root_below(&(mu * mu * n.norm_squared() / t.norm_squared()));
    let (r1, r2) = (r(&t1), r(&t2));
    vec![
        n.add(&t1.scale(&r1)),
        n.add(&t2.scale(&r2)),
        n.sub(&t1.scale(&r1)),
        n.sub(&t2.scale(&r2)),
    ]
}

/// The golden region: faces 0..3, signs ++++, mu = 1/4, m = 4, and in every face the
/// square of half-side `half` around the centroid (1/3, 1/3).
pub fn golden_with(half: &Q) -> Result<RegionsProof, certify_grasp::proof::writer::BuildError> {
    let object = tetrahedron();
    let bytes = std::fs::read(repo(OBJECT)).unwrap();
    let mu = q(1, 4);
    let pyramids: Vec<Vec<Vec3>> = object.faces.iter().map(|f| pyramid(f, &mu)).collect();
    let third = q(1, 3);
    let lo = &third - half;
    let hi = &third + half;
    let bounds = [lo.clone(), hi.clone(), lo, hi];
    let input = RegionInput {
        object: &object,
        object_path: OBJECT_RECORDED,
        object_bytes: &bytes,
        mu: &mu,
        faces: [0, 1, 2, 3],
        signs: [1, 1, 1, 1],
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds: [bounds.clone(), bounds.clone(), bounds.clone(), bounds],
    };
    region_proof(&input)
}

/// The half-side of the golden box.
pub fn golden_half() -> Q {
    q(1, 50)
}
