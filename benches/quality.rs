//! The exact Ferrari-Canny epsilon (quality issue goals), measured in one run:
//! - the four face-centre contacts of the regular tetrahedron at mu = 1/2: L1 with m = 8
//!   and L-infinity with m = 4 ((m + 1)^4 - 1 = 624 Minkowski points): the time to compute
//!   (the walk and its own check), the time of the check alone, and their ratio;
//! - 1,000 random four-contact grasps on the faces of a cube (m = 4, mu = 1/2): the exact
//!   L1 epsilon against a float brute force over facets (`float::quality`), the largest
//!   relative difference where the float epsilon is above 1e-6, and whether epsilon is 0
//!   exactly where the unit forces are not force closure.
//!
//! - the regular tetrahedron's regions at mu = 1/4, 1/2 and 1 (`plan --quality l1`): each
//!   one's proved lower bound beside the smallest epsilon over 1,000 grasps sampled in the
//!   region and over its 256 corner grasps (screened by the float brute force, the five
//!   smallest computed exactly; a sample that is not force closure counts 0).
//!
//! Run with `cargo bench --bench quality`; it exits with status 1 if an exact and a float
//! epsilon differ by more than 1e-9 relative, epsilon is 0 on a force-closure grasp
//! (or positive on one that is not), or a region's bound is above a sampled epsilon.

use certify_grasp::float::quality::epsilon_l1_brute_force;
use certify_grasp::formats::contacts::{build_grasp, ContactSpec, Friction};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::verdict::{self, Verdict};
use certify_grasp::grasp::wrench::Wrench;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::quality::region::{region_forces, with_forces};
use certify_grasp::quality::{self, ForceContact, Metric, TorqueFrame};
use std::path::Path;
use std::process::Command;
use std::time::Instant;

fn unit_contacts(points: &[[i64; 3]], normals: &[[i64; 3]], m: usize) -> Vec<ForceContact> {
    let specs: Vec<ContactSpec> = points
        .iter()
        .zip(normals)
        .map(|(p, n)| ContactSpec::Normal {
            point: Vec3::from_ints(p[0], p[1], p[2]),
            normal: Vec3::from_ints(n[0], n[1], n[2]),
        })
        .collect();
    let friction = Friction {
        mu: Some(Q::from_int(1) / Q::from_int(2)),
        cone: m,
    };
    let parsed = build_grasp(&specs, &friction, None).expect("a grasp");
    quality::force_contacts(&parsed.grasp, &parsed.each_cone).expect("unit forces")
}

/// Seconds to compute and to check one epsilon.
fn time_one(label: &str, contacts: &[ForceContact], frame: &TorqueFrame, metric: Metric) {
    let start = Instant::now();
    let q = quality::epsilon(contacts, frame, metric).expect("epsilon");
    let compute = start.elapsed().as_secs_f64();
    let start = Instant::now();
    quality::verify_quality(contacts, frame, &q).expect("the certificate checks");
    let check = start.elapsed().as_secs_f64();
    println!(
        "{label:<34} {:>12.9} {:>7} {:>10.3} {:>10.3} {:>8.2}",
        q.approximate_epsilon(),
        q.facets,
        compute,
        check,
        check / compute
    );
}

/// A deterministic generator (64-bit LCG), so the bench sees the same grasps every run.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }
}

/// A contact on a face of the cube [-6, 6]^3, with the inward normal.
fn cube_contact(rng: &mut Lcg) -> ([i64; 3], [i64; 3]) {
    let face = rng.below(6) as usize;
    let (axis, sign) = (face / 2, if face.is_multiple_of(2) { 1 } else { -1 });
    let mut p = [0i64; 3];
    for c in p.iter_mut() {
        *c = rng.below(11) as i64 - 5;
    }
    p[axis] = 6 * sign;
    let mut n = [0, 0, 0];
    n[axis] = -sign;
    (p, n)
}

fn main() {
    let points = [[-1, -1, -1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]];
    let normals = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]];
    let frame = TorqueFrame::new(Vec3::zero(), Q::from_int(2)).unwrap();
    println!(
        "{:<34} {:>12} {:>7} {:>10} {:>10} {:>8}",
        "grasp", "epsilon", "facets", "compute s", "check s", "ratio"
    );
    time_one(
        "tetrahedron centres, L1, m = 8",
        &unit_contacts(&points, &normals, 8),
        &frame,
        Metric::L1,
    );
    time_one(
        "tetrahedron centres, L1, m = 4",
        &unit_contacts(&points, &normals, 4),
        &frame,
        Metric::L1,
    );
    time_one(
        "tetrahedron centres, Linf, m = 4",
        &unit_contacts(&points, &normals, 4),
        &frame,
        Metric::LInfinity,
    );

    let mut rng = Lcg(20261225);
    let frame = TorqueFrame::new(Vec3::zero(), Q::from_int(6)).unwrap();
    let (mut closure, mut worst, mut wrong) = (0, 0f64, 0);
    let (mut exact_time, mut float_time) = (0f64, 0f64);
    let grasps = 1000;
    for _ in 0..grasps {
        let (ps, ns): (Vec<_>, Vec<_>) = (0..4).map(|_| cube_contact(&mut rng)).unzip();
        let contacts = unit_contacts(&ps, &ns, 4);
        let start = Instant::now();
        let q = quality::epsilon(&contacts, &frame, Metric::L1).expect("epsilon");
        exact_time += start.elapsed().as_secs_f64();
        let wrenches = quality::wrenches(&contacts, &frame);
        let as_wrenches: Vec<Wrench> = wrenches.iter().cloned().map(Wrench).collect();
        let fc = verdict::decide(&as_wrenches).unwrap().verdict() == Verdict::ForceClosure;
        if fc != q.epsilon_squared.is_positive() {
            wrong += 1;
        }
        let floats: Vec<[f64; 6]> = wrenches
            .iter()
            .map(|w| std::array::from_fn(|c| w[c].to_f64()))
            .collect();
        let start = Instant::now();
        let float = epsilon_l1_brute_force(&floats);
        float_time += start.elapsed().as_secs_f64();
        if fc {
            closure += 1;
            if float > 1e-6 && float.is_finite() {
                worst = worst.max((q.approximate_epsilon() - float).abs() / float);
            }
        }
    }
    println!(
        "\n{grasps} random cube grasps (L1, m = 4): {closure} force closure; epsilon 0 \
         exactly where not: {}; largest relative difference to the float brute force: \
         {worst:.2e}; exact {exact_time:.2} s, float {float_time:.2} s",
        if wrong == 0 { "yes" } else { "NO" }
    );
    if wrong > 0 || worst > 1e-9 {
        eprintln!("FAILED: {wrong} zero/closure disagreements, largest difference {worst:.2e}");
        std::process::exit(1);
    }

    println!(
        "\n{:<6} {:>4} {:>12} {:>12} {:>12} {:>12} {:>8}",
        "mu", "rank", "epsilon_0", "bound", "sampled min", "corner min", "ratio"
    );
    let mut above = 0;
    for mu in ["1/4", "1/2", "1"] {
        above += region_bounds(mu, &mut rng);
    }
    if above > 0 {
        eprintln!("FAILED: {above} regions have a bound above a sampled epsilon");
        std::process::exit(1);
    }
}

/// The exact epsilon of a grasp of the region's unit forces at `points`, 0 when not force
/// closure.
fn exact_epsilon(points: &[Vec3], units: &[Vec<Vec3>], frame: &TorqueFrame) -> Q {
    quality::epsilon(&with_forces(points, units), frame, Metric::L1)
        .expect("epsilon")
        .epsilon_squared
}

/// The smallest epsilon^2 over the grasps: any not force closure gives 0; else the float
/// brute force screens them and the five smallest are computed exactly.
fn smallest_epsilon_squared(grasps: &[Vec<Vec3>], units: &[Vec<Vec3>], frame: &TorqueFrame) -> Q {
    let mut screened = Vec::with_capacity(grasps.len());
    for points in grasps {
        let wrenches = quality::wrenches(&with_forces(points, units), frame);
        let as_wrenches: Vec<Wrench> = wrenches.iter().cloned().map(Wrench).collect();
        if verdict::decide(&as_wrenches).unwrap().verdict() != Verdict::ForceClosure {
            return Q::zero();
        }
        let floats: Vec<[f64; 6]> = wrenches
            .iter()
            .map(|w| std::array::from_fn(|c| w[c].to_f64()))
            .collect();
        screened.push((epsilon_l1_brute_force(&floats), points));
    }
    screened.sort_by(|a, b| a.0.total_cmp(&b.0));
    screened
        .iter()
        .take(5)
        .map(|(_, points)| exact_epsilon(points, units, frame))
        .min()
        .unwrap_or_else(Q::zero)
}

/// Prints each region of the tetrahedron at `mu` with its bound and the smallest sampled
/// and corner epsilons; returns how many bounds are above a sampled epsilon.
fn region_bounds(mu: &str, rng: &mut Lcg) -> usize {
    let tetra = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/corpus/objects/tetrahedron.off"
    );
    let output = Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .args([
            "plan",
            tetra,
            "--mu",
            mu,
            "--quality",
            "l1",
            "--json",
            "--quiet",
        ])
        .output()
        .expect("plan runs");
    let plan: serde_json::Value = serde_json::from_slice(&output.stdout).expect("plan's JSON");
    let object = load_object(Path::new(tetra)).expect("the tetrahedron");
    let frame = TorqueFrame::reaching(object.centre_of_mass.clone(), &object.vertices).unwrap();
    let m = plan["manifest"]["cone"].as_u64().expect("the cone") as usize;
    let q = |v: &serde_json::Value| Q::parse(v.as_str().expect("a number")).expect("exact");
    let point = |v: &serde_json::Value| Vec3::new(q(&v[0]), q(&v[1]), q(&v[2]));
    let mut above = 0;
    for region in plan["regions"].as_array().expect("regions") {
        let faces: [usize; 4] =
            std::array::from_fn(|i| region["faces"][i].as_u64().expect("a face") as usize);
        let contacts: Vec<Vec3> = (0..4).map(|i| point(&region["contacts"][i])).collect();
        let rectangles: Vec<Vec<Vec3>> = (0..4)
            .map(|i| (0..4).map(|k| point(&region["rectangles"][i][k])).collect())
            .collect();
        let units = region_forces(&object, &faces, &contacts, &q(&plan["manifest"]["mu"]), m)
            .expect("unit forces");
        let at = |r: &[Vec3], a: Q, b: Q| {
            r[0].add(&r[1].sub(&r[0]).scale(&a))
                .add(&r[3].sub(&r[0]).scale(&b))
        };
        let in_1024ths = |k: u64| Q::from_int(k as i64) / Q::from_int(1024);
        let sampled: Vec<Vec<Vec3>> = (0..1000)
            .map(|_| {
                rectangles
                    .iter()
                    .map(|r| at(r, in_1024ths(rng.below(1025)), in_1024ths(rng.below(1025))))
                    .collect()
            })
            .collect();
        let corners: Vec<Vec<Vec3>> = (0..256)
            .map(|c: usize| {
                (0..4)
                    .map(|i| rectangles[i][(c >> (2 * i)) & 3].clone())
                    .collect()
            })
            .collect();
        let sampled_min = smallest_epsilon_squared(&sampled, &units, &frame);
        let corner_min = smallest_epsilon_squared(&corners, &units, &frame);
        let quality = &region["quality"];
        let bound = q(&quality["lower_bound"]);
        if &bound * &bound > sampled_min || &bound * &bound > corner_min {
            above += 1;
        }
        let root = |x: &Q| x.to_f64().sqrt();
        let sampled_min = root(&sampled_min);
        println!(
            "{mu:<6} {:>4} {:>12.6} {:>12.6} {:>12.6} {:>12.6} {:>8.3}",
            region["rank"],
            root(&q(&quality["representative_epsilon_squared"])),
            bound.to_f64(),
            sampled_min,
            root(&corner_min),
            bound.to_f64() / sampled_min
        );
    }
    above
}
