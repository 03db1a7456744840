//! Laws of the checker on the golden proof:
//! - changing any one rational of the proof makes the checker reject it, unless the changed
//!   claim is still true, which is then confirmed independently of the checker (with the
//!   geometry code: the corpus object's own faces, its cone and pyramid predicates, its P3,
//!   and at every vertex forces from the null space of the directions (exact elimination,
//!   not the checker's cofactors), strictly inside the cones, with force and moment sums 0;
//!   a changed box in its faces and, for force closure, with a contact triangle that never
//!   degenerates: a slightly grown box can be as true as the golden one);
//! - a single vertex's certificate checks on its own.

mod proof_support;

use certify_grasp::check::{check_object_and_faces, check_one_vertex, check_proof};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::{pyramid_from_edges, strictly_inside_cone};
use certify_grasp::grasp::p3::p3_holds;
use certify_grasp::linalg::{Matrix, Vec3};
use certify_grasp::num::Q;
use certify_grasp::proof::types::{Point, Rat, RegionsProof};
use certify_grasp::proof::{read_proof, Proof};
use proof_support::*;
use proptest::prelude::*;
use serde_json::Value;
use std::sync::OnceLock;

fn v3(p: &Point) -> Vec3 {
    Vec3::new(p[0].0.clone(), p[1].0.clone(), p[2].0.clone())
}

struct Fixture {
    golden: RegionsProof,
    value: Value,
    object: Vec<u8>,
    /// JSON pointers of every rational in the golden proof.
    rationals: Vec<String>,
}

fn collect(value: &Value, pointer: &str, out: &mut Vec<String>) {
    match value {
        Value::Object(map) => {
            for (k, v) in map {
                if k != "sha256" && k != "path" && k != "claim" && k != "format" && k != "kind" {
                    collect(v, &format!("{pointer}/{k}"), out);
                }
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                collect(v, &format!("{pointer}/{i}"), out);
            }
        }
        Value::String(_) => out.push(pointer.to_string()),
        _ => {}
    }
}

fn fixture() -> &'static Fixture {
    static FIXTURE: OnceLock<Fixture> = OnceLock::new();
    FIXTURE.get_or_init(|| {
        let bytes = std::fs::read(repo(GOLDEN)).unwrap();
        let value: Value = serde_json::from_slice(&bytes).unwrap();
        let golden = match read_proof(&bytes).unwrap() {
            Proof::Regions(p) => *p,
            Proof::GraspVerdict(_) => unreachable!("the golden proof is a region proof"),
        };
        let mut rationals = Vec::new();
        collect(&value, "", &mut rationals);
        Fixture {
            golden,
            value,
            object: std::fs::read(repo(OBJECT)).unwrap(),
            rationals,
        }
    })
}

/// The box of `region` in its faces (every vertex inside every edge constraint of the
/// geometry code's face) and, for the force-closure claim, with three contacts that never
/// become collinear: for some triple, c . D > 0 at every vertex, D the normal of the
/// contact triangle and c its value at the box centre (D is multi-affine in the box
/// coordinates; written here with the geometry code's vectors, not the checker's).
fn box_in_faces_and_never_collinear(
    object: &certify_grasp::grasp::Object,
    region: &certify_grasp::proof::RegionRecord,
) -> bool {
    let faces: Vec<&certify_grasp::grasp::Face> =
        region.faces.iter().map(|&f| &object.faces[f]).collect();
    let at = |k: usize, i: usize| -> (Q, Q) {
        let r = &region.rects[i];
        (
            r.a[(k >> (2 * i)) & 1].0.clone(),
            r.b[(k >> (2 * i + 1)) & 1].0.clone(),
        )
    };
    for k in 0..256 {
        for (i, face) in faces.iter().enumerate() {
            let (a, b) = at(k, i);
            if face
                .edges
                .iter()
                .any(|e| &(&e.ca * &a) + &(&e.cb * &b) > e.rhs)
            {
                return false;
            }
        }
    }
    if region.claim != certify_grasp::proof::types::CLAIM_FORCE_CLOSURE {
        return true;
    }
    let half = Q::new(1, 2).unwrap();
    let centre: Vec<Vec3> = (0..4)
        .map(|i| {
            let r = &region.rects[i];
            let a = (&r.a[0].0 + &r.a[1].0) * &half;
            let b = (&r.b[0].0 + &r.b[1].0) * &half;
            faces[i].point(&a, &b)
        })
        .collect();
    let normal = |x: &[Vec3], [i, j, k]: [usize; 3]| x[j].sub(&x[i]).cross(&x[k].sub(&x[i]));
    [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
        .iter()
        .any(|&t| {
            let c = normal(&centre, t);
            !c.is_zero()
                && (0..256).all(|k| {
                    let x: Vec<Vec3> = (0..4)
                        .map(|i| {
                            let (a, b) = at(k, i);
                            faces[i].point(&a, &b)
                        })
                        .collect();
                    c.dot(&normal(&x, t)).is_positive()
                })
        })
}

/// Confirms the claims of `proof` without the checker. Only the golden's pyramids and mu
/// may differ (anything else changed and accepted counts as a false acceptance): the faces
/// must be the corpus object's faces as the geometry code builds them, the pyramids
/// strictly inside the cone of mu and convex, P3 must hold, and at every box vertex the
/// lines of force must meet at the focus point with the direction in the (signed) pyramid,
/// the forces strictly inside the friction cones, and force and moment sums zero.
fn confirmed(proof: &RegionsProof, golden: &RegionsProof) -> bool {
    let object = load_object(&repo(OBJECT)).unwrap();
    if proof.object != golden.object || proof.regions.len() != 1 || proof.m != golden.m {
        return false;
    }
    let (region, old) = (&proof.regions[0], &golden.regions[0]);
    if (region.faces, region.signs, &region.claim) != (old.faces, old.signs, &old.claim) {
        return false;
    }
    // A changed box (a grown one can still be true) must lie in its faces and keep three
    // contacts apart; the vertex loop below confirms equilibrium at its vertices.
    if region.rects != old.rects && !box_in_faces_and_never_collinear(&object, region) {
        return false;
    }
    let mu = &proof.mu.0;
    let mut pyramids = Vec::new();
    for (record, old) in proof.faces.iter().zip(&golden.faces) {
        let mut unchanged = record.clone();
        unchanged.pyramid = old.pyramid.clone();
        let Some(face) = object.faces.get(record.index) else {
            return false;
        };
        if unchanged != *old || v3(&record.normal) != face.normal || v3(&record.u) != face.u {
            return false;
        }
        let edges: Vec<Vec3> = record.pyramid.iter().map(v3).collect();
        if edges.len() != proof.m
            || !edges
                .iter()
                .all(|e| strictly_inside_cone(e, &face.normal, mu))
        {
            return false;
        }
        match pyramid_from_edges(&face.normal, edges) {
            Ok(p) => pyramids.push(p),
            Err(_) => return false,
        }
    }
    let edges: Vec<&[Vec3]> = region
        .faces
        .iter()
        .map(|&f| pyramids[f].edges.as_slice())
        .collect();
    if !p3_holds([edges[0], edges[1], edges[2], edges[3]]).holds() {
        return false;
    }
    for (k, cert) in region.vertices.iter().enumerate() {
        if cert.forces.is_some() {
            return false; // version 3 records none
        }
        let focus = v3(&cert.focus);
        let mut x = Vec::new();
        let mut w = Vec::new();
        for i in 0..4 {
            let face = &object.faces[region.faces[i]];
            let r = &region.rects[i];
            let a = &r.a[(k >> (2 * i)) & 1].0;
            let b = &r.b[(k >> (2 * i + 1)) & 1].0;
            x.push(face.point(a, b));
            let d = focus
                .sub(&x[i])
                .scale(&Q::from_int(i64::from(region.signs[i])));
            let recorded = cert.directions.get(i).and_then(Option::as_ref).map(v3);
            let d = match (d.is_zero(), recorded) {
                (false, None) => d,
                (true, Some(r)) if !r.is_zero() => r,
                _ => return false,
            };
            if !pyramids[region.faces[i]].contains(&d) {
                return false;
            }
            w.push(d);
        }
        // The multipliers: the null space of the 3 x 4 matrix of directions, one-dimensional
        // and strictly of one sign.
        let rows = (0..3)
            .map(|c| w.iter().map(|d| d.0[c].clone()).collect())
            .collect();
        let null = Matrix::from_rows(rows).unwrap().null_space();
        let [alpha] = null.as_slice() else {
            return false;
        };
        let sign = if alpha.iter().all(Q::is_positive) {
            Q::one()
        } else if alpha.iter().all(Q::is_negative) {
            -Q::one()
        } else {
            return false;
        };
        let mut force = Vec3::zero();
        let mut moment = Vec3::zero();
        for i in 0..4 {
            let f = w[i].scale(&(&alpha[i] * &sign));
            let face = &object.faces[region.faces[i]];
            if !strictly_inside_cone(&f, &face.normal, mu) {
                return false;
            }
            force = force.add(&f);
            moment = moment.add(&x[i].cross(&f));
        }
        if !force.is_zero() || !moment.is_zero() {
            return false;
        }
    }
    true
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn one_changed_number_is_rejected_or_still_true(
        pick in any::<prop::sample::Index>(),
        numer in prop_oneof![-3i64..=-1, 1i64..=3],
        denom in prop_oneof![Just(1i64), Just(2), Just(7), Just(1000), Just(1_000_000)],
    ) {
        let fx = fixture();
        let pointer = &fx.rationals[pick.index(fx.rationals.len())];
        let mut value = fx.value.clone();
        let slot = value.pointer_mut(pointer).unwrap();
        let old: Q = slot.as_str().unwrap().parse().unwrap();
        let new = &old + Q::new(numer, denom).unwrap();
        *slot = Value::String(new.to_string());
        let bytes = serde_json::to_vec(&value).unwrap();
        let proof = read_proof(&bytes).unwrap();
        let verdict = check_proof(&proof, Some(&fx.object));
        if verdict.is_ok() {
            let Proof::Regions(p) = proof else { unreachable!() };
            prop_assert!(confirmed(&p, &fx.golden), "accepted a false claim after changing {pointer} to {new}");
        }
    }
}

#[test]
fn the_confirmation_accepts_the_golden_and_a_larger_mu() {
    let fx = fixture();
    assert!(confirmed(&fx.golden, &fx.golden));
    let mut larger = fx.golden.clone();
    larger.mu.0 = q(1, 2);
    assert!(confirmed(&larger, &fx.golden));
    assert!(check_proof(&Proof::Regions(Box::new(larger)), Some(&fx.object)).is_ok());
    let mut smaller = fx.golden.clone();
    smaller.mu.0 = q(1, 8);
    assert!(!confirmed(&smaller, &fx.golden));
}

#[test]
fn a_single_vertex_certificate_checks_on_its_own() {
    let fx = fixture();
    let verified = check_object_and_faces(&fx.golden, &fx.object).unwrap();
    for k in [0, 1, 100, 255] {
        check_one_vertex(&fx.golden, &verified, 0, k).unwrap();
    }
    let mut broken = fx.golden.clone();
    broken.regions[0].vertices[100].focus = [5, 0, 0].map(|c| Rat(Q::from_int(c)));
    let err = check_one_vertex(&broken, &verified, 0, 100).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("region 1, vertex 100: focus point (5, 0, 0) is outside"),
        "{err}"
    );
    check_one_vertex(&broken, &verified, 0, 99).unwrap();
}
