//! The checker's bounded costs (docs/PROOF_FORMAT.md, "Limits" and "Cost of checking"),
//! tested for what they must not change: P3 decided once per four pyramids is still decided
//! for each different four (a changed edge at m = 64, other pyramids on the same faces), a
//! list beyond its limit is refused by the reader (before it is held), the centre of mass
//! summed over one common denominator is the rational sum, and the streamed regions are the
//! file's. Timings are in `benches/check_cost.rs`, not here.

mod proof_support;

use certify_grasp::check::{check_file, check_proof, mesh};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::grasp::p3::{p3_holds, p3_sign};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::proof::reader::{for_each_region, read_proof_head, ProofHead};
use certify_grasp::proof::types::{point, FaceRecord, MeshFormat, RegionsProof};
use certify_grasp::proof::writer::{region_proof, to_bytes, RegionInput};
use certify_grasp::proof::{read_proof, Proof};
use proof_support::*;
use std::fmt::Write as _;

fn check(proof: &RegionsProof) -> Result<Vec<String>, String> {
    let object = std::fs::read(repo(OBJECT)).unwrap();
    check_proof(&Proof::Regions(Box::new(proof.clone())), Some(&object))
        .map(|r| r.claims)
        .map_err(|f| f.to_string())
}

/// The golden box on the tetrahedron with pyramids of `m` edges, face i's inscribed at
/// `mus[i]`, in a proof claiming `mu` (built by the proof writer, which checks it).
fn tetrahedron_proof(m: usize, mus: [&Q; 4], mu: &Q) -> RegionsProof {
    let object = load_object(&repo(OBJECT)).unwrap();
    let bytes = std::fs::read(repo(OBJECT)).unwrap();
    let pyramids: Vec<Pyramid> = (0..4)
        .map(|i| inscribed_pyramid(&object.faces[i], mus[i], m).unwrap())
        .collect();
    let g = golden();
    let r = &g.regions[0];
    let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
        let b = &r.rects[i];
        [
            b.a[0].0.clone(),
            b.a[1].0.clone(),
            b.b[0].0.clone(),
            b.b[1].0.clone(),
        ]
    });
    let input = RegionInput {
        object: &object,
        object_path: OBJECT_RECORDED,
        object_format: MeshFormat::Off,
        object_bytes: &bytes,
        mu,
        number: 1,
        faces: [0, 1, 2, 3],
        signs: [1, 1, 1, 1],
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds,
        quality: None,
    };
    region_proof(&input).unwrap()
}

/// The face records of `proof` again under labels `offset + index`, and its region again
/// on them, numbered 2: the same geometry, another set of face records.
fn with_relabelled_copy(proof: &RegionsProof, offset: usize) -> RegionsProof {
    let mut out = proof.clone();
    for f in &proof.faces {
        let mut copy = f.clone();
        copy.index += offset;
        out.faces.push(copy);
    }
    let mut region = proof.regions[0].clone();
    region.number = 2;
    region.faces = region.faces.map(|f| f + offset);
    out.regions.push(region);
    out
}

fn edges(record: &FaceRecord) -> Vec<Vec3> {
    record
        .pyramid
        .iter()
        .map(|p| Vec3::new(p[0].0.clone(), p[1].0.clone(), p[2].0.clone()))
        .collect()
}

/// P3 by the geometry code's own test (not the checker's).
fn p3_of(faces: &[FaceRecord]) -> bool {
    let e: Vec<Vec<Vec3>> = faces.iter().map(edges).collect();
    p3_sign([&e[0][..], &e[1][..], &e[2][..], &e[3][..]]).is_some()
}

/// Pyramids of 64 edges at the edge of P3: face 0's inscribed at mu0 = 371073/1048576 and
/// the other three at 181/512 satisfy P3; face 0's at 371074/1048576 (one part in 371,073
/// wider) do not (the bracket found by bisection on the geometry code's P3 test). Moving the one edge of face 0 that a failing edge choice uses from
/// the first radius to the second keeps the pyramid convex and the certificates valid
/// (the pyramid only grows), and breaks P3.
#[test]
fn one_edge_moved_at_m64_is_rejected_also_after_a_region_on_the_unmoved_pyramids() {
    let (lo, hi, rest, mu) = (q(371073, 1048576), q(371074, 1048576), q(181, 512), q(1, 2));
    let valid = tetrahedron_proof(64, [&lo, &rest, &rest, &rest], &mu);
    assert!(p3_of(&valid.faces));
    assert_eq!(check(&valid).map(|c| c.len()), Ok(1));
    // The failing choice of the wider face 0 (the geometry code's own P3 test).
    let object = load_object(&repo(OBJECT)).unwrap();
    let wide = inscribed_pyramid(&object.faces[0], &hi, 64).unwrap();
    let mut e: Vec<Vec<Vec3>> = valid.faces.iter().map(edges).collect();
    e[0] = wide.edges.clone();
    let failing = match p3_holds([&e[0][..], &e[1][..], &e[2][..], &e[3][..]]) {
        certify_grasp::grasp::p3::P3Result::Fails(f) => f.choice,
        other => panic!("P3 holds for the wider face 0: {other:?}"),
    };
    let moved_edge = failing[0];
    let mut moved = valid.clone();
    moved.faces[0].pyramid[moved_edge] = point(wide.edges[moved_edge].0.clone());
    assert!(!p3_of(&moved.faces));
    let err = check(&moved).unwrap_err();
    assert!(
        err.starts_with("region 1: P3 fails: pyramid edges ("),
        "{err}"
    );
    // Through the cache: a region on the unmoved pyramids first, then one on the same
    // faces with the moved edge (face records relabelled 4..7), and the other way round.
    let mut both = with_relabelled_copy(&valid, 4);
    both.faces[4].pyramid[moved_edge] = point(wide.edges[moved_edge].0.clone());
    let err = check(&both).unwrap_err();
    assert!(err.starts_with("region 2: P3 fails"), "{err}");
    both.regions.swap(0, 1);
    let err = check(&both).unwrap_err();
    assert!(err.starts_with("region 2: P3 fails"), "{err}");
    // Two regions on the same, valid pyramids share one decision and both pass.
    let twice = with_relabelled_copy(&valid, 4);
    assert_eq!(check(&twice).map(|c| c.len()), Ok(2));
}

/// Two regions on the same faces of the object with different pyramids (the golden
/// proof's, inside the cone of 1/4, and those of mu = 1/2, for which P3 fails), each
/// checked against its own.
#[test]
fn regions_on_the_same_faces_with_other_pyramids_get_their_own_p3() {
    let mut proof = golden();
    proof.mu = certify_grasp::proof::Rat(q(1, 2));
    let mut both = with_relabelled_copy(&proof, 4);
    let object = load_object(&repo(OBJECT)).unwrap();
    for i in 0..4 {
        let wide = inscribed_pyramid(&object.faces[i], &q(1, 2), 4).unwrap();
        both.faces[4 + i].pyramid = wide.edges.iter().map(|e| point(e.0.clone())).collect();
    }
    assert!(p3_of(&both.faces[..4]) && !p3_of(&both.faces[4..]));
    let err = check(&both).unwrap_err();
    assert!(err.starts_with("region 2: P3 fails"), "{err}");
    // The region on the wide pyramids alone, and first.
    let mut wide_first = both.clone();
    wide_first.regions.swap(0, 1);
    wide_first.regions[0].number = 1;
    wide_first.regions[1].number = 2;
    let err = check(&wide_first).unwrap_err();
    assert!(err.starts_with("region 1: P3 fails"), "{err}");
}

/// The golden proof's JSON with region 0's vertex list replaced by `list`.
fn golden_with_vertices(list: &str) -> Vec<u8> {
    let bytes = std::fs::read(repo(GOLDEN)).unwrap();
    let mut value: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    value["regions"][0]["vertices"] = serde_json::Value::String("@".into());
    let text = serde_json::to_string(&value).unwrap();
    text.replace("\"@\"", list).into_bytes()
}

#[test]
fn lists_beyond_their_limits_are_refused_by_the_reader() {
    let cert = r#"{"focus": ["0", "0", "0"]}"#;
    let list = |n: usize| format!("[{}]", vec![cert; n].join(","));
    // 256 read; 257 refused while reading (exit 2); 255 read, then a rejected claim.
    assert!(read_proof(&golden_with_vertices(&list(256))).is_ok());
    let err = read_proof(&golden_with_vertices(&list(257))).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("malformed proof: more than 256 vertex certificates (the limit)"),
        "{err}"
    );
    let short = read_proof(&golden_with_vertices(&list(255))).unwrap();
    let object = std::fs::read(repo(OBJECT)).unwrap();
    let failure = check_proof(&short, Some(&object)).unwrap_err();
    assert_eq!(
        failure.to_string(),
        "region 1: 255 vertex certificates, expected 256"
    );
    // A million certificates cost the reader one more than the limit.
    let err = read_proof(&golden_with_vertices(&list(1_000_000))).unwrap_err();
    assert!(err.to_string().contains("more than 256"), "{err}");
    // Directions: at most 4.
    let five = r#"[{"focus": ["0", "0", "0"], "directions": [null, null, null, null, null]}]"#;
    let err = read_proof(&golden_with_vertices(five)).unwrap_err();
    assert!(err.to_string().contains("more than 4 directions"), "{err}");
    // Pyramid edges: at most 64.
    let bytes = std::fs::read(repo(GOLDEN)).unwrap();
    let mut value: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
    let edge = value["faces"][0]["pyramid"][0].clone();
    value["faces"][0]["pyramid"] = serde_json::Value::Array(vec![edge.clone(); 65]);
    let err = read_proof(&serde_json::to_vec(&value).unwrap()).unwrap_err();
    assert!(
        err.to_string().contains("more than 64 pyramid edges"),
        "{err}"
    );
    // The face list: 262,144 points and source polygons in all, over several records.
    let corner = value["faces"][0]["corners"][0].clone();
    let face = value["faces"][0].clone();
    let mut big = face.clone();
    big["pyramid"] = serde_json::Value::Array(vec![edge.clone(); 4]);
    big["corners"] = serde_json::Value::Array(vec![corner; 100_000]);
    let faces: Vec<serde_json::Value> = (0..3)
        .map(|k| {
            let mut f = big.clone();
            f["index"] = serde_json::Value::from(k);
            f
        })
        .collect();
    value["faces"] = serde_json::Value::Array(faces);
    let err = read_proof(&serde_json::to_vec(&value).unwrap()).unwrap_err();
    assert!(
        err.to_string()
            .contains("hold more than 262144 items in all (the limit)"),
        "{err}"
    );
}

#[test]
fn the_checker_reads_the_regions_one_at_a_time_as_the_file_holds_them() {
    let golden = golden();
    let mut proof = golden.clone();
    for n in 2..=5 {
        let mut r = golden.regions[0].clone();
        r.number = n;
        proof.regions.push(r);
    }
    proof.regions.swap(1, 3);
    let bytes = to_bytes(&Proof::Regions(Box::new(proof.clone())));
    let Ok(ProofHead::Regions { header, numbers }) = read_proof_head(&bytes) else {
        panic!("not read");
    };
    assert_eq!(numbers, vec![1, 4, 3, 2, 5]);
    assert_eq!(header.faces, proof.faces);
    let mut seen = Vec::new();
    for_each_region(&bytes, |k, r| {
        assert_eq!(r, proof.regions[k]);
        seen.push(r.number);
        seen.len() < 3
    })
    .unwrap();
    assert_eq!(seen, vec![1, 4, 3]);
    // Through the file: all five verified, in the file's order.
    let dir = std::env::temp_dir().join(format!("check-cost-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("tetrahedron.off"),
        std::fs::read(repo(OBJECT)).unwrap(),
    )
    .unwrap();
    proof.object.path = "tetrahedron.off".into();
    let path = dir.join("five.proof.json");
    std::fs::write(&path, to_bytes(&Proof::Regions(Box::new(proof)))).unwrap();
    let report = check_file(&path, None).unwrap();
    let numbers: Vec<&str> = report
        .claims
        .iter()
        .map(|c| c.split(':').next().unwrap())
        .collect();
    assert_eq!(
        numbers,
        ["region 1", "region 4", "region 3", "region 2", "region 5"]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// An icosahedron (phi = 8/5) whose every coordinate c is made c + 1/(10^(digits - 1) + 2k
/// + 1): distinct denominators.
fn icosahedron_with_denominators(digits: u32) -> String {
    let phi = q(8, 5);
    let mut v: Vec<[Q; 3]> = Vec::new();
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        v.push([Q::from_int(a), Q::from_int(b) * &phi, Q::zero()]);
    }
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        v.push([Q::zero(), Q::from_int(a), Q::from_int(b) * &phi]);
    }
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        v.push([Q::from_int(b), Q::zero(), Q::from_int(a) * &phi]);
    }
    let t = [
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
    let base = Q::from_int(10).pow(digits - 1);
    let mut text = "OFF\n12 20 0\n".to_string();
    let mut k = 0;
    for p in &v {
        let coords: Vec<String> = p
            .iter()
            .map(|c| {
                k += 1;
                let d = &base + Q::from_int(2 * k + 1);
                (c + &d.recip().unwrap()).to_string()
            })
            .collect();
        let _ = writeln!(text, "{}", coords.join(" "));
    }
    for f in &t {
        let _ = writeln!(text, "3 {} {} {}", f[0], f[1], f[2]);
    }
    text
}

#[test]
fn the_centre_of_mass_over_one_common_denominator_is_the_rational_sum() {
    let text = icosahedron_with_denominators(60);
    let m = mesh::parse(MeshFormat::Off, text.as_bytes()).unwrap();
    // The rational sums, term by term.
    let mut volume = Q::zero();
    let mut moment = [Q::zero(), Q::zero(), Q::zero()];
    for polygon in &m.polygons {
        let c: Vec<&[Q; 3]> = polygon.iter().map(|&i| &m.vertices[i]).collect();
        for k in 1..c.len() - 1 {
            let (a, b, d) = (c[0], c[k], c[k + 1]);
            let det = &a[0] * &(&b[1] * &d[2] - &b[2] * &d[1])
                + &a[1] * &(&b[2] * &d[0] - &b[0] * &d[2])
                + &a[2] * &(&b[0] * &d[1] - &b[1] * &d[0]);
            for j in 0..3 {
                moment[j] += &det * &(&(&a[j] + &b[j]) + &d[j]);
            }
            volume += det;
        }
    }
    let centre: [Q; 3] = moment.map(|x| x / (&volume * &Q::from_int(4)));
    let mass = m.mass();
    assert_eq!(mass.centre().unwrap(), centre);
    assert!(mass.centre_is(&centre));
    let mut off = centre.clone();
    off[2] += q(1, 1_000_000);
    assert!(!mass.centre_is(&off));
    assert_eq!(mass.orientation().unwrap(), Q::one());
    // The planner's object loading agrees.
    let dir = std::env::temp_dir().join(format!("check-cost-mass-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ico.off");
    std::fs::write(&path, &text).unwrap();
    let object = load_object(&path).unwrap();
    assert_eq!(object.centre_of_mass.0, centre);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A prism over the convex n-gon (k, k^2), k = 0..n, between z = 0 and z = 1.
fn prism(n: usize) -> String {
    let mut text = format!("OFF\n{} {} 0\n", 2 * n, n + 2);
    for z in [0, 1] {
        for k in 0..n {
            let _ = writeln!(text, "{k} {} {z}", k * k);
        }
    }
    let bottom: Vec<String> = (0..n).rev().map(|k| k.to_string()).collect();
    let top: Vec<String> = (0..n).map(|k| (n + k).to_string()).collect();
    let _ = writeln!(text, "{n} {}", bottom.join(" "));
    let _ = writeln!(text, "{n} {}", top.join(" "));
    for k in 0..n {
        let j = (k + 1) % n;
        let _ = writeln!(text, "4 {k} {j} {} {}", n + j, n + k);
    }
    text
}

/// The faces of a prism over a 600-gon are verified (their corners located among the
/// source polygon's, its vertices in the face), and a moved corner is refused.
#[test]
fn large_polygon_faces_are_verified_and_a_moved_corner_refused() {
    let n = 600;
    let dir = std::env::temp_dir().join(format!("check-cost-prism-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("prism.off");
    std::fs::write(&path, prism(n)).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let object = load_object(&path).unwrap();
    let mu = q(1, 4);
    let records: Vec<FaceRecord> = (0..object.faces.len())
        .filter(|&f| object.faces[f].corners.len() == n)
        .map(|f| {
            let face = &object.faces[f];
            let pyramid = inscribed_pyramid(face, &mu, 4).unwrap();
            FaceRecord {
                index: f,
                corners: face.corners.iter().map(|c| point(c.0.clone())).collect(),
                normal: point(face.normal.0.clone()),
                origin: point(face.origin.0.clone()),
                u: point(face.u.0.clone()),
                v: point(face.v.0.clone()),
                source_polygons: face.source_polygons.clone(),
                pyramid: pyramid.edges.iter().map(|e| point(e.0.clone())).collect(),
            }
        })
        .collect();
    assert_eq!(records.len(), 2);
    let mut proof = golden();
    proof.object.path = path.to_string_lossy().into_owned();
    proof.object.sha256 = certify_grasp::check::sha256_hex(&bytes);
    proof.object.centre_of_mass = point(object.centre_of_mass.0.clone());
    proof.faces = records;
    proof.regions[0].faces = [n + 10, n + 11, n + 12, n + 13];
    let run = |p: &RegionsProof| {
        check_proof(&Proof::Regions(Box::new(p.clone())), Some(&bytes))
            .unwrap_err()
            .to_string()
    };
    let err = run(&proof);
    assert!(err.contains("is not in the proof's face list"), "{err}");
    // Corner 300 of the first face moved along its edge's direction, out of the polygon:
    // the corners are then not all vertices of the source polygon.
    let mut moved = proof.clone();
    let c = &mut moved.faces[0].corners[300];
    c[1] = certify_grasp::proof::Rat(&c[1].0 + Q::one());
    let err = run(&moved);
    assert!(
        err.starts_with(&format!("face {}", moved.faces[0].index)),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
