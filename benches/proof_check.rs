//! Proof checking and building on the golden tetrahedron region (m = 4, 256 vertices):
//! reading, object and face checks, the whole check, and building the proof.
//!
//! `cargo bench --bench proof_check`

use certify_grasp::check::{check_file, check_object_and_faces, check_regions};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::num::Q;
use certify_grasp::proof::types::MeshFormat;
use certify_grasp::proof::writer::{region_proof, RegionInput};
use certify_grasp::proof::{read_proof, Proof};
use std::path::Path;
use std::time::{Duration, Instant};

/// The median of `runs` timings of `f`.
fn median(runs: usize, mut f: impl FnMut()) -> Duration {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed()
        })
        .collect();
    times.sort();
    times[runs / 2]
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let proof_path = root.join("proofs/tetrahedron-small-box.proof.json");
    let object_path = root.join("corpus/objects/tetrahedron.off");
    let bytes = std::fs::read(&proof_path).expect("golden proof");
    let object = std::fs::read(&object_path).expect("object");
    let Ok(Proof::Regions(proof)) = read_proof(&bytes) else {
        panic!("golden proof does not parse");
    };
    let runs = 11;
    let read = median(runs, || {
        read_proof(&bytes).expect("parse");
    });
    let faces = median(runs, || {
        check_object_and_faces(&proof, &object).expect("faces");
    });
    let check = median(runs, || {
        check_regions(&proof, &object).expect("check");
    });
    // Every pyramid edge e made K e + P + (3j + k + 1) (tests/check_big_numbers.rs): the
    // same claim with 4,000-digit coordinates that have no common factor.
    let mut big = (*proof).clone();
    let k = Q::from_int(10).pow(3999) + Q::from_int(7);
    let p = Q::from_int(10).pow(3987);
    for face in &mut big.faces {
        for (j, edge) in face.pyramid.iter_mut().enumerate() {
            for (i, c) in edge.iter_mut().enumerate() {
                c.0 = &c.0 * &k + &p + Q::from_int((3 * j + i + 1) as i64);
            }
        }
    }
    let big_check = median(3, || {
        check_regions(&big, &object).expect("check with 4,000-digit edges");
    });
    let file = median(runs, || {
        check_file(&proof_path, None).expect("file");
    });
    let solid = load_object(&object_path).expect("object");
    let mu = Q::new(1, 4).expect("mu");
    let pyramids: Vec<Pyramid> = solid
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, 4).expect("pyramid"))
        .collect();
    let r = &proof.regions[0];
    let bounds = |i: usize| {
        let b = &r.rects[i];
        [
            b.a[0].0.clone(),
            b.a[1].0.clone(),
            b.b[0].0.clone(),
            b.b[1].0.clone(),
        ]
    };
    let input = RegionInput {
        object: &solid,
        object_path: "../corpus/objects/tetrahedron.off",
        object_format: MeshFormat::Off,
        object_bytes: &object,
        mu: &mu,
        number: 1,
        faces: [0, 1, 2, 3],
        signs: [1, 1, 1, 1],
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds: [bounds(0), bounds(1), bounds(2), bounds(3)],
        quality: None,
    };
    let build = median(3, || {
        region_proof(&input).expect("build");
    });
    println!(
        "proof_check: golden tetrahedron region, m = 4, 256 vertices, {} bytes",
        bytes.len()
    );
    println!("{:<48} {:>12}", "step (median)", "time");
    for (name, t) in [
        ("read + parse the proof", read),
        ("object, faces, pyramids (items 1-2)", faces),
        ("whole check (items 1-6)", check),
        ("whole check, 4,000-digit pyramid edges", big_check),
        ("check_file (read object and proof, check)", file),
        ("build the proof (region_proof, incl. check)", build),
    ] {
        println!("{name:<48} {:>9.2} ms", t.as_secs_f64() * 1000.0);
    }
}
