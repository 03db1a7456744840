//! Shared by the proof and checker tests: the golden tetrahedron region, built by the
//! certificate builder from the corpus object, the geometry code's faces and its inscribed
//! pyramids.

#![allow(dead_code)]

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::grasp::Face;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::proof::types::{MeshFormat, QualityBoundRecord};
use certify_grasp::proof::writer::{region_proof, BuildError, RegionInput};
use certify_grasp::proof::RegionsProof;
use std::path::PathBuf;

pub fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

pub fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

pub const GOLDEN: &str = "proofs/tetrahedron-small-box.proof.json";
/// The same region in format version 2 (forces recorded), as the version-2 builder wrote
/// it; kept to show that version 2 is still read and verified.
pub const GOLDEN_V2: &str = "proofs/tetrahedron-small-box-v2.proof.json";
pub const OBJECT: &str = "corpus/objects/tetrahedron.off";
/// The object path as recorded in the golden proof (relative to `proofs/`).
pub const OBJECT_RECORDED: &str = "../corpus/objects/tetrahedron.off";

/// The (a, b) coordinates of the face's centroid (u and v are orthogonal).
fn centroid_ab(face: &Face) -> (Q, Q) {
    let n = Q::from_int(face.corners.len() as i64);
    let g = face
        .corners
        .iter()
        .fold(Vec3::zero(), |s, c| s.add(c))
        .scale(&n.recip().unwrap());
    let d = g.sub(&face.origin);
    assert!(face.u.dot(&face.v).is_zero());
    (
        d.dot(&face.u) / face.u.norm_squared(),
        d.dot(&face.v) / face.v.norm_squared(),
    )
}

/// A region on the tetrahedron: faces 0..3, signs ++++, mu = 1/4, m = 4, and in every
/// face the rectangle of half-sides (`half_a`, `half_b`) around the centroid.
pub fn tetrahedron_region(half_a: &Q, half_b: &Q) -> Result<RegionsProof, BuildError> {
    tetrahedron_region_with(half_a, half_b, None)
}

/// [`tetrahedron_region`] with a quality record offered to the builder.
pub fn tetrahedron_region_with(
    half_a: &Q,
    half_b: &Q,
    quality: Option<QualityBoundRecord>,
) -> Result<RegionsProof, BuildError> {
    let object = load_object(&repo(OBJECT)).unwrap();
    let bytes = std::fs::read(repo(OBJECT)).unwrap();
    let mu = q(1, 4);
    let pyramids: Vec<Pyramid> = object
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, 4).unwrap())
        .collect();
    let bounds = |i: usize| {
        let (a, b) = centroid_ab(&object.faces[i]);
        [&a - half_a, &a + half_a, &b - half_b, &b + half_b]
    };
    let input = RegionInput {
        object: &object,
        object_path: OBJECT_RECORDED,
        object_format: MeshFormat::Off,
        object_bytes: &bytes,
        mu: &mu,
        number: 1,
        faces: [0, 1, 2, 3],
        signs: [1, 1, 1, 1],
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds: [bounds(0), bounds(1), bounds(2), bounds(3)],
        quality,
    };
    region_proof(&input)
}

/// The golden box's half-sides in (a, b).
pub fn golden_half() -> (Q, Q) {
    (q(1, 40), q(1, 35))
}

/// The golden region.
pub fn golden() -> RegionsProof {
    let (a, b) = golden_half();
    tetrahedron_region(&a, &b).unwrap()
}
