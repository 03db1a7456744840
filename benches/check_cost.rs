//! What checking costs on large valid proofs and on hostile files (docs/PROOF_FORMAT.md,
//! "Limits" and "Cost of checking"). Every case is generated here at run time (none is
//! committed), then `certify-grasp check` (or `oracle --regions`, `faces`) runs on it in a
//! child process of its own, and the table gives the child's CPU time (user + system), its
//! peak resident memory and its exit code.
//!
//! `cargo bench --bench check_cost` (all cases), `cargo bench --bench check_cost -- NAME..`
//! (the cases whose name contains one of the words), `-- --keep DIR` (write the files to
//! DIR and keep them).

use certify_grasp::check::sha256_hex;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{inscribed_pyramid, Pyramid};
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use certify_grasp::proof::types::{point, FaceRecord, MeshFormat, Rat, RegionsProof};
use certify_grasp::proof::writer::{region_proof, to_bytes, RegionInput};
use certify_grasp::proof::{read_proof, Proof};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The golden tetrahedron region (m = 4, faces 0..3, signs ++++).
fn golden() -> RegionsProof {
    let bytes = std::fs::read(root().join("proofs/tetrahedron-small-box.proof.json"))
        .expect("golden proof");
    match read_proof(&bytes) {
        Ok(Proof::Regions(p)) => *p,
        _ => panic!("the golden proof does not parse"),
    }
}

fn write_proof(dir: &Path, name: &str, proof: &RegionsProof) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, to_bytes(&Proof::Regions(Box::new(proof.clone())))).expect("write");
    path
}

/// The golden box at `m` edges per pyramid, built by the proof writer (which runs the
/// checker on it), for the tetrahedron copied into `dir`.
fn tetrahedron_proof(dir: &Path, m: usize) -> RegionsProof {
    let object_path = dir.join("tetrahedron.off");
    let bytes = std::fs::read(root().join("corpus/objects/tetrahedron.off")).expect("object");
    std::fs::write(&object_path, &bytes).expect("copy");
    let object = load_object(&object_path).expect("tetrahedron");
    let mu = Q::new(1, 4).expect("1/4");
    let pyramids: Vec<Pyramid> = object
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, m).expect("pyramid"))
        .collect();
    let g = golden();
    let r = &g.regions[0];
    let bounds = |i: usize| {
        let b = &r.rects[i];
        [0, 1]
            .map(|k| b.a[k].0.clone())
            .into_iter()
            .chain([0, 1].map(|k| b.b[k].0.clone()))
    };
    let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
        let v: Vec<Q> = bounds(i).collect();
        [v[0].clone(), v[1].clone(), v[2].clone(), v[3].clone()]
    });
    let input = RegionInput {
        object: &object,
        object_path: "tetrahedron.off",
        object_format: MeshFormat::Off,
        object_bytes: &bytes,
        mu: &mu,
        number: 1,
        faces: [0, 1, 2, 3],
        signs: [1, 1, 1, 1],
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds,
        quality: None,
    };
    region_proof(&input).expect("the golden box at m edges")
}

/// Every pyramid edge e made K e + P + (3j + i + 1) with K = 10^(digits - 1) + 7 and
/// P = 10^(digits - 13): coordinates of `digits` digits with no common factor, the edges
/// moved by one part in 10^12 (still inside the cones, in convex order, P3 still holding).
fn big_edges(proof: &mut RegionsProof, digits: u32) {
    let k = Q::from_int(10).pow(digits - 1) + Q::from_int(7);
    let p = Q::from_int(10).pow(digits - 13);
    for face in &mut proof.faces {
        for (j, edge) in face.pyramid.iter_mut().enumerate() {
            for (i, c) in edge.iter_mut().enumerate() {
                c.0 = &c.0 * &k + &p + Q::from_int((3 * j + i + 1) as i64);
            }
        }
    }
}

/// `count` copies of the golden region, numbered 1..=count.
fn many_regions(count: usize) -> RegionsProof {
    let mut proof = golden();
    let region = proof.regions[0].clone();
    proof.regions = (1..=count)
        .map(|n| {
            let mut r = region.clone();
            r.number = n;
            r
        })
        .collect();
    proof
}

/// Compact JSON of a proof (no indentation: the most certificates per byte).
fn write_compact(dir: &Path, name: &str, proof: &RegionsProof) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, serde_json::to_vec(proof).expect("json")).expect("write");
    path
}

/// One region of the golden proof whose vertex list is `count` copies of vertex 0, written
/// compactly (the version-2/3 envelope and everything else unchanged).
fn many_certificates(dir: &Path, name: &str, count: usize) -> PathBuf {
    let proof = golden();
    let cert = serde_json::to_string(&proof.regions[0].vertices[0]).expect("json");
    let mut empty = proof.clone();
    empty.regions[0].vertices.clear();
    let text = serde_json::to_string(&empty).expect("json");
    let (head, tail) = text.split_once("\"vertices\":[]").expect("vertices");
    let mut out = String::with_capacity(head.len() + count * (cert.len() + 1) + tail.len() + 16);
    out.push_str(head);
    out.push_str("\"vertices\":[");
    for k in 0..count {
        if k > 0 {
            out.push(',');
        }
        out.push_str(&cert);
    }
    out.push(']');
    out.push_str(tail);
    let path = dir.join(name);
    std::fs::write(&path, out).expect("write");
    path
}

/// The golden proof made to name `object` (hash and format updated, centre of mass as
/// given): the checker reads and checks the object before anything else.
fn proof_naming(
    object: &Path,
    centre: [Q; 3],
    faces: Vec<FaceRecord>,
    format: MeshFormat,
) -> RegionsProof {
    let mut proof = golden();
    let bytes = std::fs::read(object).expect("object");
    proof.object.path = object
        .file_name()
        .and_then(|n| n.to_str())
        .expect("name")
        .to_string();
    proof.object.sha256 = sha256_hex(&bytes);
    proof.object.format = format;
    proof.object.centre_of_mass = point(centre);
    proof.faces = faces;
    proof
}

/// The perturbed icosahedron of the corpus with every coordinate c made c + 1/(10^(digits
/// - 1) + 2 k + 1), k the coordinate's position: distinct `digits`-digit denominators.
fn denominators_object(dir: &Path, digits: u32, subdivide: usize) -> PathBuf {
    let (vertices, triangles) = icosphere(subdivide);
    let base = Q::from_int(10).pow(digits - 1);
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), triangles.len());
    let mut k = 0i64;
    for v in &vertices {
        let coords: Vec<String> = v
            .iter()
            .map(|c| {
                k += 1;
                let d = &base + Q::from_int(2 * k + 1);
                let x = c + &d.recip().expect("non-zero");
                x.to_string()
            })
            .collect();
        let _ = writeln!(text, "{}", coords.join(" "));
    }
    for t in &triangles {
        let _ = writeln!(text, "3 {} {} {}", t[0], t[1], t[2]);
    }
    let path = dir.join(format!("denominators-{digits}-{}.off", vertices.len()));
    std::fs::write(&path, text).expect("write");
    path
}

/// An icosahedron with rational vertices near the unit sphere (the golden-ratio one with
/// phi = 8/5), each triangle split into four `subdivide` times (midpoints, not projected:
/// the solid stays the convex icosahedron, its faces split into coplanar triangles).
fn icosphere(subdivide: usize) -> (Vec<[Q; 3]>, Vec<[usize; 3]>) {
    let phi = Q::new(8, 5).expect("phi");
    let one = Q::one();
    let z = Q::zero();
    let mut v: Vec<[Q; 3]> = Vec::new();
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        let (a, b) = (Q::from_int(a), Q::from_int(b) * &phi);
        v.push([a.clone(), b.clone(), z.clone()]);
    }
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        let (a, b) = (Q::from_int(a), Q::from_int(b) * &phi);
        v.push([z.clone(), a.clone(), b.clone()]);
    }
    for (a, b) in [(-1, 1), (1, 1), (-1, -1), (1, -1)] {
        let (a, b) = (Q::from_int(a) * &phi, Q::from_int(b));
        v.push([b.clone(), z.clone(), a.clone()]);
    }
    let _ = one;
    let mut t: Vec<[usize; 3]> = vec![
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
    let half = Q::new(1, 2).expect("1/2");
    for _ in 0..subdivide {
        let mut mid = std::collections::BTreeMap::new();
        let mut next = Vec::new();
        let mut midpoint = |a: usize, b: usize, v: &mut Vec<[Q; 3]>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let p: [Q; 3] = std::array::from_fn(|k| (&v[a][k] + &v[b][k]) * &half);
                v.push(p);
                v.len() - 1
            })
        };
        for [a, b, c] in t {
            let ab = midpoint(a, b, &mut v);
            let bc = midpoint(b, c, &mut v);
            let ca = midpoint(c, a, &mut v);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        t = next;
    }
    (v, t)
}

/// A prism over the convex `n`-gon with corners (k, k^2), k = 0..n (a parabola's arc
/// closed by its chord), between z = 0 and z = 1: two n-gon faces and n side quads.
fn prism(dir: &Path, n: usize) -> PathBuf {
    let mut text = format!("OFF\n{} {} 0\n", 2 * n, n + 2);
    for z in [0, 1] {
        for k in 0..n {
            let _ = writeln!(text, "{k} {} {z}", k * k);
        }
    }
    // Bottom (z = 0) seen from below: clockwise in (x, y); top counter-clockwise.
    let bottom: Vec<String> = (0..n).rev().map(|k| k.to_string()).collect();
    let top: Vec<String> = (0..n).map(|k| (n + k).to_string()).collect();
    let _ = writeln!(text, "{n} {}", bottom.join(" "));
    let _ = writeln!(text, "{n} {}", top.join(" "));
    for k in 0..n {
        let j = (k + 1) % n;
        let _ = writeln!(text, "4 {k} {j} {} {}", n + j, n + k);
    }
    let path = dir.join(format!("prism-{n}.off"));
    std::fs::write(&path, text).expect("write");
    path
}

/// A prism over the n-gon (k, k^2), k = 0..n, with a notch: the point just inside the
/// middle of the closing chord is a corner too, so the polygon is not convex and the
/// planner splits it into convex pieces (each face record then lists the whole polygon as
/// its source, and the checker tests the piece against the polygon's edges).
fn notched_prism(dir: &Path, n: usize) -> PathBuf {
    let n = n - n % 2;
    let mid = (n - 1) as i64;
    // The chord from (n - 1, (n - 1)^2) to (0, 0) is y = (n - 1) x; its middle moved in.
    let notch = (mid, mid * mid - 1, 2);
    let mut text = format!("OFF\n{} {} 0\n", 2 * (n + 1), n + 3);
    for z in [0, 1] {
        for k in 0..n {
            let _ = writeln!(text, "{k} {} {z}", k * k);
        }
        let _ = writeln!(text, "{}/{} {}/{} {z}", notch.0, notch.2, notch.1, notch.2);
    }
    let m = n + 1;
    let bottom: Vec<String> = (0..m).rev().map(|k| k.to_string()).collect();
    let top: Vec<String> = (0..m).map(|k| (m + k).to_string()).collect();
    let _ = writeln!(text, "{m} {}", bottom.join(" "));
    let _ = writeln!(text, "{m} {}", top.join(" "));
    for k in 0..m {
        let j = (k + 1) % m;
        let _ = writeln!(text, "4 {k} {j} {} {}", m + j, m + k);
    }
    let path = dir.join(format!("notched-prism-{n}.off"));
    std::fs::write(&path, text).expect("write");
    path
}

/// A proof about the notched prism listing its two largest convex pieces.
fn notched_prism_proof(dir: &Path, n: usize) -> PathBuf {
    let object_path = notched_prism(dir, n);
    let object = load_object(&object_path).expect("notched prism");
    let mu = Q::new(1, 4).expect("1/4");
    let mut order: Vec<usize> = (0..object.faces.len()).collect();
    order.sort_by_key(|&f| std::cmp::Reverse(object.faces[f].corners.len()));
    let faces: Vec<FaceRecord> = order[..2]
        .iter()
        .map(|&f| {
            face_record(
                &object,
                f,
                &inscribed_pyramid(&object.faces[f], &mu, 4).expect("pyramid"),
            )
        })
        .collect();
    let mut proof = proof_naming(
        &object_path,
        object.centre_of_mass.0.clone(),
        faces,
        MeshFormat::Off,
    );
    proof.regions[0].faces = [n + 10, n + 11, n + 12, n + 13];
    write_proof(dir, &format!("notched-prism-{n}.proof.json"), &proof)
}

fn face_record(object: &Object, index: usize, pyramid: &Pyramid) -> FaceRecord {
    let face = &object.faces[index];
    FaceRecord {
        index,
        corners: face.corners.iter().map(|c| point(c.0.clone())).collect(),
        normal: point(face.normal.0.clone()),
        origin: point(face.origin.0.clone()),
        u: point(face.u.0.clone()),
        v: point(face.v.0.clone()),
        source_polygons: face.source_polygons.clone(),
        pyramid: pyramid.edges.iter().map(|e| point(e.0.clone())).collect(),
    }
}

/// A proof about the prism whose face list holds its two n-gon faces (verified) and whose
/// golden region names faces that are not listed: the checker verifies both faces, then
/// rejects the region.
fn prism_proof(dir: &Path, n: usize) -> PathBuf {
    let object_path = prism(dir, n);
    let object = load_object(&object_path).expect("prism");
    let mu = Q::new(1, 4).expect("1/4");
    let faces: Vec<FaceRecord> = (0..object.faces.len())
        .filter(|&f| object.faces[f].corners.len() == n)
        .map(|f| {
            face_record(
                &object,
                f,
                &inscribed_pyramid(&object.faces[f], &mu, 4).expect("pyramid"),
            )
        })
        .collect();
    assert_eq!(faces.len(), 2);
    let mut proof = proof_naming(
        &object_path,
        object.centre_of_mass.0.clone(),
        faces,
        MeshFormat::Off,
    );
    proof.regions[0].faces = [n + 10, n + 11, n + 12, n + 13];
    write_proof(dir, &format!("prism-{n}.proof.json"), &proof)
}

struct Run {
    cpu: f64,
    rss_mb: f64,
    code: i32,
    last_line: String,
}

/// Runs the binary with `args` under `/usr/bin/time` (a small process of its own, so the
/// peak RSS is the child's, not inherited from this one's memory at the spawn); its CPU time
/// (user + system), peak RSS and exit code, and the line saying how it ended.
fn run(args: &[&str]) -> Run {
    let tmp = std::env::temp_dir();
    let out_path = tmp.join(format!("check-cost-{}.out", std::process::id()));
    let time_path = tmp.join(format!("check-cost-{}.time", std::process::id()));
    let out = std::fs::File::create(&out_path).expect("output file");
    let err = out.try_clone().expect("output file");
    let status = Command::new("/usr/bin/time")
        .arg("-f")
        .arg("%U %S %M %x")
        .arg("-o")
        .arg(&time_path)
        .arg(env!("CARGO_BIN_EXE_certify-grasp"))
        .args(args)
        .stdout(out)
        .stderr(err)
        .status()
        .expect("/usr/bin/time");
    let text = std::fs::read_to_string(&out_path).unwrap_or_default();
    let times = std::fs::read_to_string(&time_path).unwrap_or_default();
    let _ = std::fs::remove_file(&out_path);
    let _ = std::fs::remove_file(&time_path);
    // The last line of the -o file holds the format (a signal adds a line before it).
    let fields: Vec<f64> = times
        .lines()
        .last()
        .unwrap_or("")
        .split_whitespace()
        .filter_map(|f| f.parse().ok())
        .collect();
    let field = |k: usize| fields.get(k).copied().unwrap_or(f64::NAN);
    let outcome = text
        .lines()
        .position(|l| l.starts_with("REJECTED") || l.starts_with("VERIFIED"))
        .map(|k| text.lines().skip(k).take(2).collect::<Vec<_>>().join(" "))
        .or_else(|| {
            text.lines()
                .find(|l| {
                    l.contains("VERIFIED") || l.contains("error") || l.contains("not a proof")
                })
                .map(str::to_string)
        })
        .unwrap_or_else(|| text.lines().last().unwrap_or("").to_string());
    Run {
        cpu: field(0) + field(1),
        rss_mb: field(2) / 1024.0,
        code: if status.code().is_some() {
            field(3) as i32
        } else {
            -1
        },
        last_line: outcome.chars().take(110).collect(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut keep = None;
    let mut words = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--keep" {
            keep = it.next().map(PathBuf::from);
        } else {
            words.push(a.clone());
        }
    }
    let dir = keep
        .clone()
        .unwrap_or_else(|| std::env::temp_dir().join(format!("check-cost-{}", std::process::id())));
    std::fs::create_dir_all(&dir).expect("scratch directory");
    let wanted = |name: &str| words.is_empty() || words.iter().any(|w| name.contains(w.as_str()));
    type Case = (&'static str, Box<dyn Fn(&Path) -> Vec<String>>);
    let s = |p: PathBuf| p.to_string_lossy().into_owned();
    let cases: Vec<Case> = vec![
        (
            "m64-one-region",
            Box::new(move |d: &Path| {
                vec![
                    "check".into(),
                    s(write_proof(d, "m64.proof.json", &tetrahedron_proof(d, 64))),
                ]
            }),
        ),
        (
            "m64-one-edge-changed",
            Box::new(move |d: &Path| {
                let mut p = tetrahedron_proof(d, 64);
                // Edge 5 of face 2 pulled out of the pyramid's convex position (still in
                // the cone): rejected at the pyramid check.
                let e = &mut p.faces[2].pyramid[5];
                e[0] = Rat(&e[0].0 * &Q::new(101, 100).expect("q"));
                vec![
                    "check".into(),
                    s(write_proof(d, "m64-changed.proof.json", &p)),
                ]
            }),
        ),
        (
            "m16-3000-digit-edges",
            Box::new(move |d: &Path| {
                let mut p = tetrahedron_proof(d, 16);
                big_edges(&mut p, 3000);
                vec!["check".into(), s(write_proof(d, "m16-big.proof.json", &p))]
            }),
        ),
        (
            "m64-3000-digit-edges",
            Box::new(move |d: &Path| {
                let mut p = tetrahedron_proof(d, 64);
                big_edges(&mut p, 3000);
                vec!["check".into(), s(write_proof(d, "m64-big.proof.json", &p))]
            }),
        ),
        (
            "3000-regions",
            Box::new(move |d: &Path| {
                tetrahedron_proof(d, 4);
                let mut p = many_regions(3000);
                p.object.path = "tetrahedron.off".into();
                vec![
                    "check".into(),
                    s(write_proof(d, "regions-3000.proof.json", &p)),
                ]
            }),
        ),
        (
            "64MiB-10000-regions-compact",
            Box::new(move |d: &Path| {
                tetrahedron_proof(d, 4);
                let mut p = many_regions(10_000);
                p.object.path = "tetrahedron.off".into();
                vec![
                    "check".into(),
                    s(write_compact(d, "regions-10000.proof.json", &p)),
                ]
            }),
        ),
        (
            "64MiB-2.8M-certificates-one-region",
            Box::new(move |d: &Path| {
                tetrahedron_proof(d, 4);
                let p = many_certificates(d, "certificates-2.8M.proof.json", 2_790_000);
                vec!["check".into(), s(p)]
            }),
        ),
        (
            "2000-digit-denominators-42-vertices-check",
            Box::new(move |d: &Path| {
                let o = denominators_object(d, 2000, 1);
                let p = proof_naming(
                    &o,
                    [Q::zero(), Q::zero(), Q::zero()],
                    golden().faces,
                    MeshFormat::Off,
                );
                vec![
                    "check".into(),
                    s(write_proof(d, "denominators.proof.json", &p)),
                ]
            }),
        ),
        (
            "2000-digit-denominators-42-vertices-faces",
            Box::new(move |d: &Path| vec!["faces".into(), s(denominators_object(d, 2000, 1))]),
        ),
        (
            "2000-gon-face",
            Box::new(move |d: &Path| vec!["check".into(), s(prism_proof(d, 2000))]),
        ),
        (
            "5000-gon-face",
            Box::new(move |d: &Path| vec!["check".into(), s(prism_proof(d, 5000))]),
        ),
        (
            "5000-gon-nonconvex-pieces",
            Box::new(move |d: &Path| vec!["check".into(), s(notched_prism_proof(d, 5000))]),
        ),
        (
            "oracle-regions-m64",
            Box::new(move |d: &Path| {
                tetrahedron_proof(d, 4);
                let claims =
                    std::fs::read_to_string(root().join("corpus/claims/regions/true.json"))
                        .expect("claims")
                        .replace("../../objects/tetrahedron.off", "tetrahedron.off")
                        .replace("\"m\": 4", "\"m\": 64");
                let path = d.join("claims-m64.json");
                std::fs::write(&path, claims).expect("write");
                vec![
                    "oracle".into(),
                    "--regions".into(),
                    s(path),
                    "--proofs".into(),
                    s(d.join("oracle-proofs")),
                ]
            }),
        ),
    ];
    println!("check_cost: child CPU (user + system) and peak RSS per case");
    println!(
        "{:<44} {:>9} {:>9} {:>5}  outcome",
        "case", "CPU s", "RSS MB", "exit"
    );
    for (name, make) in &cases {
        if !wanted(name) {
            continue;
        }
        let args = make(&dir);
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let r = run(&argv);
        println!(
            "{name:<44} {:>9.2} {:>9.1} {:>5}  {}",
            r.cpu, r.rss_mb, r.code, r.last_line
        );
    }
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
}
