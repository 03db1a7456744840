//! `oracle --regions` with rectangles in object coordinates, as a foreign tool writes them:
//! faces named by the mesh's polygon index or by a point, corners in space. The rectangles
//! are made here from the (a, b) boxes of `corpus/claims/regions/` through the library's
//! own face frames (never from frame values written down), so the tests hold whatever the
//! frames are: the object form of a box must be decided as the box is, a rectangle turned
//! inside a verified box is verified without being a box, one turned around a refuted box
//! is refuted.

mod cli_support;

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::{Face, Object};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use cli_support::*;
use serde_json::{json, Value};
use std::path::PathBuf;

fn tetrahedron() -> (PathBuf, Object) {
    let path = repo("corpus/objects/tetrahedron.off");
    let object = load_object(&path).unwrap();
    (path, object)
}

fn q(v: &Value) -> Q {
    Q::parse(v.as_str().unwrap()).unwrap()
}

fn text(p: &Vec3) -> Value {
    json!(p.0.iter().map(Q::to_string).collect::<Vec<_>>())
}

/// The first region of a corpus region claims file.
fn corpus_region(name: &str) -> Value {
    let file = repo("corpus/claims/regions").join(name);
    let value: Value = serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
    value["regions"][0].clone()
}

/// Per contact: its face and its box's four corners (a, b) in `BoxClaim` order.
fn corners_ab(region: &Value, object: &Object) -> Vec<(usize, [(Q, Q); 4])> {
    (0..4)
        .map(|i| {
            let face = region["faces"][i].as_u64().unwrap() as usize;
            let b = &region["box"][i];
            let (a0, a1, b0, b1) = (q(&b["a"][0]), q(&b["a"][1]), q(&b["b"][0]), q(&b["b"][1]));
            assert!(face < object.faces.len());
            (
                face,
                [
                    (a0.clone(), b0.clone()),
                    (a1.clone(), b0),
                    (a0, b1.clone()),
                    (a1, b1),
                ],
            )
        })
        .collect()
}

fn point(face: &Face, ab: &(Q, Q)) -> Vec3 {
    face.point(&ab.0, &ab.1)
}

/// A claims file with one region of `rectangles`.
fn write_claims(dir: &std::path::Path, name: &str, claim: &str, rectangles: Vec<Value>) -> String {
    let (object, _) = tetrahedron();
    let file = dir.join(name);
    let body = json!({
        "tool": "a foreign planner",
        "object": object.to_str().unwrap(),
        "mu": "1/4",
        "m": 4,
        "regions": [{"name": name, "claim": claim, "signs": "++++", "rectangles": rectangles}],
    });
    std::fs::write(&file, serde_json::to_string_pretty(&body).unwrap()).unwrap();
    file.to_str().unwrap().to_string()
}

fn oracle_json(file: &str) -> (i32, Value) {
    let o = run(&["oracle", "--regions", file, "--json"]);
    let value: Value = serde_json::from_str(&stdout(&o))
        .unwrap_or_else(|_| panic!("no JSON: {}{}", stdout(&o), stderr(&o)));
    (code(&o), value["regions"][0].clone())
}

/// The fields of a report that do not depend on how the region was written.
fn outcome(r: &Value) -> Value {
    json!([
        r["status"],
        r["verdicts"],
        r["equilibrium_whole_box"],
        r["equilibrium_signs"],
        r["force_closure_whole_box"],
        r["proof_claim"],
        r["counterexample"]["vertex"],
        r["counterexample"]["reason"],
    ])
}

#[test]
fn a_box_in_object_coordinates_is_decided_as_the_box_is() {
    let dir = scratch("oracle_regions_object", "same");
    let (_, object) = tetrahedron();
    for name in ["true.json", "too-large.json"] {
        let region = corpus_region(name);
        let (_, expected) =
            oracle_json(&repo("corpus/claims/regions").join(name).to_string_lossy());
        let corners = corners_ab(&region, &object);
        // Corner and edges, face by the mesh's polygon index.
        let by_polygon: Vec<Value> = corners
            .iter()
            .map(|(f, c)| {
                let face = &object.faces[*f];
                let c0 = point(face, &c[0]);
                json!({
                    "polygon": face.source_polygons[0],
                    "corner": text(&c0),
                    "edges": [text(&point(face, &c[1]).sub(&c0)), text(&point(face, &c[2]).sub(&c0))],
                })
            })
            .collect();
        // Four corners, face by a point of it (its first vertex).
        let by_point: Vec<Value> = corners
            .iter()
            .map(|(f, c)| {
                let face = &object.faces[*f];
                json!({
                    "face_point": text(&face.corners[0]),
                    "corners": c.iter().map(|ab| text(&point(face, ab))).collect::<Vec<_>>(),
                })
            })
            .collect();
        let claim = region["claim"].as_str().unwrap();
        for (form, rectangles) in [("polygon", by_polygon), ("point", by_point)] {
            let file = write_claims(&dir, &format!("{form}-{name}"), claim, rectangles);
            let (_, got) = oracle_json(&file);
            assert_eq!(outcome(&got), outcome(&expected), "{form} {name}: {got}");
            assert_eq!(got["off_plane"], json!([]));
        }
    }
}

/// Per contact, the diamond with corners at the box's side midpoints (scale 1) or twice
/// as far from the centre (scale 2, a square turned by 45 degrees around the box).
fn diamond(corners: &[(Q, Q); 4], scale: i64) -> [(Q, Q); 4] {
    let two = Q::from_int(2);
    let half = |x: &Q, y: &Q| &(x + y) / &two;
    let (ca, cb) = (
        half(&corners[0].0, &corners[1].0),
        half(&corners[0].1, &corners[2].1),
    );
    let s = Q::from_int(scale);
    let ha = &(&(&corners[1].0 - &corners[0].0) / &two) * &s;
    let hb = &(&(&corners[2].1 - &corners[0].1) / &two) * &s;
    [
        (&ca - &ha, cb.clone()),
        (ca.clone(), &cb - &hb),
        (ca.clone(), &cb + &hb),
        (&ca + &ha, cb),
    ]
}

fn diamond_rectangles(object: &Object, name: &str, scale: i64) -> Vec<Value> {
    corners_ab(&corpus_region(name), object)
        .iter()
        .map(|(f, c)| {
            let face = &object.faces[*f];
            json!({
                "polygon": face.source_polygons[0],
                "corners": diamond(c, scale).iter().map(|ab| text(&point(face, ab))).collect::<Vec<_>>(),
            })
        })
        .collect()
}

#[test]
fn a_turned_rectangle_inside_a_verified_box_is_verified_but_is_no_box() {
    let dir = scratch("oracle_regions_object", "inside");
    let (_, object) = tetrahedron();
    let file = write_claims(
        &dir,
        "inside.json",
        "equilibrium",
        diamond_rectangles(&object, "true.json", 1),
    );
    let (code, got) = oracle_json(&file);
    assert_eq!(code, 0, "{got}");
    assert_eq!(got["status"], "VERIFIED");
    assert_eq!(got["equilibrium_whole_box"], true);
    // A region proof holds boxes in the faces' (a, b) frames only.
    assert_eq!(got["proof_claim"], Value::Null);
    assert_eq!(got["force_closure_whole_box"], false);
    assert!(
        got["force_closure"]
            .as_str()
            .unwrap()
            .contains("not boxes in the faces' (a, b) coordinates"),
        "{got}"
    );
}

#[test]
fn a_turned_rectangle_around_a_refuted_box_is_refuted() {
    // The square turned by 45 degrees with twice the half-diagonal contains the grown box,
    // which has a vertex without equilibrium: by convexity of P_s no pattern can have a
    // focus point at all of the turned square's corners.
    let dir = scratch("oracle_regions_object", "around");
    let (_, object) = tetrahedron();
    let file = write_claims(
        &dir,
        "around.json",
        "equilibrium",
        diamond_rectangles(&object, "too-large.json", 2),
    );
    let (code, got) = oracle_json(&file);
    assert_eq!(code, 1, "{got}");
    assert_eq!(got["status"], "REFUTED");
}

#[test]
fn rectangles_off_their_face_plane_are_refuted_with_the_distance() {
    // A rectangle that is not on its face's plane holds no contact of the object: the claim
    // is wrong (exit 1, REFUTED, the distance), however good its projection is (here the
    // projection is the verified box of true.json, whose claim alone exits 0).
    let dir = scratch("oracle_regions_object", "off-plane");
    let (_, object) = tetrahedron();
    let region = corpus_region("true.json");
    let (code, boxed) = oracle_json(&repo("corpus/claims/regions/true.json").to_string_lossy());
    assert_eq!(code, 0, "{boxed}");
    assert_eq!(boxed["status"], "VERIFIED");
    assert_eq!(boxed["off_plane"], json!([]));
    // Contact 2 lifted along its face's normal by 1/1000 of it, or 10^50 times it; the
    // claim is stated both ways (force closure, equilibrium).
    let thousandth = Q::new(1, 1000).unwrap();
    let huge = Q::parse("100000000000000000000000000000000000000000000000000").unwrap();
    for (name, scale, kind) in [
        ("lifted", &thousandth, "force-closure"),
        ("far", &huge, "equilibrium"),
    ] {
        let lifted_face = region["faces"][2].as_u64().unwrap() as usize;
        let rectangles: Vec<Value> = corners_ab(&region, &object)
            .iter()
            .enumerate()
            .map(|(i, (f, c))| {
                let face = &object.faces[*f];
                let lift = if i == 2 {
                    face.normal.scale(scale)
                } else {
                    Vec3::zero()
                };
                json!({
                    "polygon": face.source_polygons[0],
                    "corners": c.iter().map(|ab| text(&point(face, ab).add(&lift))).collect::<Vec<_>>(),
                })
            })
            .collect();
        let file = write_claims(&dir, &format!("{name}.json"), kind, rectangles);
        let (code, got) = oracle_json(&file);
        assert_eq!(code, 1, "{name}: {got}");
        assert_eq!(got["status"], "REFUTED", "{name}: {got}");
        assert_eq!(got["proof_claim"], Value::Null, "{name}: {got}");
        let off = got["off_plane"].as_array().unwrap();
        assert_eq!(off.len(), 1, "{name}: {got}");
        assert_eq!(off[0]["contact"], 2);
        assert_eq!(off[0]["face"], lifted_face);
        // The distance is |scale n|; its square exactly.
        let n = &object.faces[lifted_face].normal;
        let expected = &(scale * scale) * &n.norm_squared();
        assert_eq!(q(&off[0]["distance_squared"]), expected, "{name}: {got}");
        let distance = certify_grasp::num::sqrt_below(&expected, 10_000_000).to_decimal(6);
        assert_eq!(off[0]["distance"], distance.as_str());
        // About |n| / 1000 or |n| 10^50: the digits of 0.001 |n| and 10^50 |n|.
        let leading = certify_grasp::num::sqrt_below(&n.norm_squared(), 10_000_000)
            .to_decimal(4)
            .replace('.', "");
        assert!(
            distance
                .replace('.', "")
                .trim_start_matches('0')
                .starts_with(leading.trim_start_matches('0')),
            "{name}: {distance} for |n| = {leading}"
        );
        let o = run(&["oracle", "--regions", &file]);
        assert_eq!(o.status.code(), Some(1));
        let text = stdout(&o);
        assert!(
            text.contains(": REFUTED")
                && text.contains(&format!(
                    "wrong claim: contact 2: corner {} ",
                    off[0]["corner"]
                ))
                && text.contains(&format!("is not on the plane of face {lifted_face}"))
                && text.contains(&format!("at distance {distance}")),
            "{name}: {text}"
        );
        assert!(!text.contains("whole box"), "{name}: {text}");
        // No proof is written for it.
        let proofs = dir.join(format!("proofs-{name}"));
        let o = run(&[
            "oracle",
            "--regions",
            &file,
            "--proofs",
            &proofs.to_string_lossy(),
        ]);
        assert_eq!(o.status.code(), Some(1));
        assert_eq!(std::fs::read_dir(&proofs).unwrap().count(), 0);
    }
}

#[test]
fn malformed_rectangles_exit_2_naming_the_rectangle() {
    let dir = scratch("oracle_regions_object", "malformed");
    let (_, object) = tetrahedron();
    let good = diamond_rectangles(&object, "true.json", 1);
    let with = |i: usize, edit: &dyn Fn(&mut serde_json::Map<String, Value>)| {
        let mut r = good.clone();
        edit(r[i].as_object_mut().unwrap());
        r
    };
    let cases: Vec<(&str, Vec<Value>, &str)> = vec![
        (
            "no-polygon",
            with(1, &|r| {
                r.insert("polygon".into(), json!(99));
            }),
            "rectangles[1]: no face of the object has polygon 99",
        ),
        (
            "two-names",
            with(0, &|r| {
                r.insert("face".into(), json!(0));
            }),
            "rectangles[0]: name the face by exactly one",
        ),
        (
            "no-corners",
            with(3, &|r| {
                r.remove("corners");
            }),
            "rectangles[3]: give \"corner\" and \"edges\"",
        ),
        (
            "off-every-face",
            with(2, &|r| {
                r.remove("polygon");
                r.insert("face_point".into(), json!([5, 5, 5]));
            }),
            "rectangles[2]: no face of the object has the point (5, 5, 5)",
        ),
        (
            "our-face-range",
            with(2, &|r| {
                r.remove("polygon");
                r.insert("face".into(), json!(4));
            }),
            "rectangles[2].face: face 4 does not exist",
        ),
        (
            "three-corners",
            with(0, &|r| {
                r["corners"].as_array_mut().unwrap().pop();
            }),
            "rectangles[0].corners: invalid length 3",
        ),
    ];
    for (name, rectangles, expected) in cases {
        let file = write_claims(&dir, &format!("{name}.json"), "equilibrium", rectangles);
        let o = run(&["oracle", "--regions", &file]);
        assert_eq!(code(&o), 2, "{name}: {}{}", stdout(&o), stderr(&o));
        assert!(stderr(&o).contains(expected), "{name}: {}", stderr(&o));
    }
    // Both forms at once, or neither.
    let file = write_claims(&dir, "both.json", "equilibrium", good);
    let text = std::fs::read_to_string(&file).unwrap().replacen(
        "\"rectangles\"",
        "\"faces\": [0, 1, 2, 3], \"rectangles\"",
        1,
    );
    std::fs::write(&file, text).unwrap();
    let o = run(&["oracle", "--regions", &file]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("give either \"faces\" and \"box\""),
        "{}",
        stderr(&o)
    );
}
