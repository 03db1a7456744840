//! The adversarial proofs: each derived from a golden proof (the tetrahedron box in format
//! version 3, its version-2 twin `proofs/tetrahedron-small-box-v2.proof.json` with the
//! forces recorded, or a single-grasp verdict) by a mutation written here, with the checker's expected message (a
//! substring, predicted from the mutation) in `NAME.expected`. Proofs whose claim must be
//! rejected (exit 1) live in `proofs/rejected/`, files that are not proofs this checker
//! reads (exit 2) in `proofs/malformed/`, and the hostile object files some of them name in
//! `proofs/rejected/objects/`. Everything is regenerated and compared byte for byte
//! (CERTIFY_GRASP_REGENERATE=1 rewrites the files), and each proof must fail with its
//! expected message and kind.

mod proof_support;

use certify_grasp::check::{check_file, sha256_hex, CheckError};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid;
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use proof_support::*;
use serde_json::{json, Value};

/// How a case must fail: rejected (exit 1) or not a proof (exit 2).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Rejected,
    Malformed,
}

impl Kind {
    fn dir(self) -> &'static str {
        match self {
            Kind::Rejected => "proofs/rejected",
            Kind::Malformed => "proofs/malformed",
        }
    }
}

/// One adversarial file: name, kind, expected message, bytes.
struct Case {
    name: &'static str,
    kind: Kind,
    expected: String,
    bytes: Vec<u8>,
}

fn case(name: &'static str, kind: Kind, expected: &str, bytes: Vec<u8>) -> Case {
    Case {
        name,
        kind,
        expected: expected.to_string(),
        bytes,
    }
}

/// The tetrahedron of `corpus/objects/tetrahedron.off` and a copy half its size moved by
/// (10, 0, 0) and turned inside out (every polygon's winding reversed). Both pieces are
/// closed and consistently oriented and the total signed volume is 7/8 of the first's, so
/// one winding sign for the whole mesh calls the copy's outward normals "inward".
fn two_tetrahedra() -> String {
    let mut text = std::fs::read_to_string(repo(OBJECT))
        .unwrap()
        .replace("4 4 0", "8 8 0");
    let faces_at = text.find("3 1 0 3").unwrap();
    let copy = "21/2 1/2 1/2\n21/2 -1/2 -1/2\n19/2 1/2 -1/2\n19/2 -1/2 1/2\n";
    text.insert_str(faces_at, copy);
    text + "3 7 4 5\n3 5 4 6\n3 7 5 6\n3 6 4 7\n"
}

/// The tetrahedron's OFF file followed by the OBJ statements of a cube: as OFF (if content
/// after the faces were ignored) a tetrahedron, as OBJ (if unknown lines were skipped) a
/// cube.
fn polyglot() -> String {
    let mut text = std::fs::read_to_string(repo(OBJECT)).unwrap();
    for v in [
        "0 0 0", "1 0 0", "1 1 0", "0 1 0", "0 0 1", "1 0 1", "1 1 1", "0 1 1",
    ] {
        text.push_str(&format!("v {v}\n"));
    }
    for f in [
        "1 4 3 2", "5 6 7 8", "1 2 6 5", "2 3 7 6", "3 4 8 7", "4 1 5 8",
    ] {
        text.push_str(&format!("f {f}\n"));
    }
    text
}

/// The self-intersecting adversary of issue 22, written by hand (the comments in the file
/// say how it is built): closed, consistently wound, one component, positive volume, and a
/// plate turned inside out by the tube that joins it through its own near face.
const INSIDE_OUT_PLATE_TUBE: &str = r"OFF
# Adversarial (issue 22): a self-intersecting mesh that passes every other check.
# The regular tetrahedron (6,6,6), (6,-6,-6), (-6,6,-6), (-6,-6,6), and beyond its fourth
# face, -x + y + z = 6, a thin triangular plate parallel to it, wound inside out, joined to
# the tetrahedron by a tube of six triangles from a hole in that face. The tube passes through
# the plate's near face (vertices 10 11 12) and joins its far side from within, which is
# what turns the plate inside out: every edge is used once in each direction, the mesh is
# one component and its volume is positive, so the near face's outward normal (pointing
# into the plate, away from the tetrahedron) is taken as outward and its inward normal
# (1, -1, -1) points at the tetrahedron, like that of the face it covers.
13 22 0
6 6 6
6 -6 -6
-6 6 -6
-6 -6 6
# the hole in the fourth face: its corners shrunk by 1/4 towards the face's centre (-2, 2, 2)
-3 0 3
0 3 3
-3 3 0
# the plate's far side: the face's corners shrunk by 1/2, moved by 11/10 (-1, 1, 1)
-51/10 -9/10 51/10
9/10 51/10 51/10
-51/10 51/10 -9/10
# the plate's near side: the same moved by (-1, 1, 1)
-5 -1 5
1 5 5
-5 5 -1
# three faces of the tetrahedron, and the plate's near face
3 1 0 3
3 2 0 1
3 2 1 3
3 10 11 12
# the fourth face around the hole
3 3 0 5
3 3 5 4
3 0 2 6
3 0 6 5
3 2 3 4
3 2 4 6
# the tube, from the hole to the plate's far side (through the near face)
3 4 5 8
3 4 8 7
3 5 6 9
3 5 9 8
3 6 4 7
3 6 7 9
# the plate's rim
3 7 8 11
3 7 11 10
3 8 9 12
3 8 12 11
3 9 7 10
3 9 10 12
";

/// The same tetrahedron and plate (polygons 0 to 3 as in the tube file), joined by two
/// zero-area polygons that visit a vertex twice.
const INSIDE_OUT_PLATE_BRIDGES: &str = r"OFF
# Adversarial (issue 22): the tetrahedron and inside-out plate of
# inside-out-plate-tube.off (polygons 0 to 3 the same), the plate closed and whole, joined
# to the tetrahedron by two bridge polygons of zero area instead of a tube. The edge
# (-6,-6,6)-(6,6,6) of the tetrahedron and the edge (-5,-1,5)-(1,5,5) of the plate each get
# a straight corner (3,3,6), (-2,2,5); the bridges (polygons 12 and 13) visit the point
# (-1,7,4) twice, their vector areas cancel, and they take the place of the edges' second
# uses, so every edge is used once in each direction and the mesh is one component.
13 14 0
6 6 6
6 -6 -6
-6 6 -6
-6 -6 6
-51/10 -9/10 51/10
9/10 51/10 51/10
-51/10 51/10 -9/10
-5 -1 5
1 5 5
-5 5 -1
3 3 6
-1 7 4
-2 2 5
3 1 0 3
3 2 0 1
3 2 1 3
3 7 8 9
4 3 10 0 2
3 4 6 5
3 4 5 8
4 4 8 12 7
3 5 6 9
3 5 9 8
3 6 4 7
3 6 7 9
7 3 0 11 8 7 11 10
7 0 10 11 7 12 8 11
";

/// The proof `certify-grasp plan inside-out-plate-tube.off --mu 1/4 --top 1` wrote as
/// region 1 before meshes were checked to be embedded (commit a1fb101), its object path
/// made relative to its folder: recorded, since no planner writes it any more. Its claim,
/// force closure with contact 3 on the plate's near face, was VERIFIED.
const PLANNED_TUBE: &str = "proofs/rejected/objects/inside-out-plate-tube.planned.json";

/// The centre of mass as the fan tetrahedra from each polygon's first corner give it (the
/// formula of SPEC section 1, for any closed polygon list), from the planner's OFF parser.
fn centre_by_fans(text: &str) -> [String; 3] {
    use certify_grasp::grasp::mesh::{parse_mesh, Format};
    let mesh = parse_mesh(Format::Off, text.as_bytes()).unwrap();
    let (mut volume, mut moment) = (Q::zero(), Vec3::zero());
    for polygon in &mesh.polygons {
        let c: Vec<&Vec3> = polygon.iter().map(|&i| &mesh.vertices[i]).collect();
        for k in 1..c.len() - 1 {
            let d = Vec3::triple(c[0], c[k], c[k + 1]);
            moment = moment.add(&c[0].add(c[k]).add(c[k + 1]).scale(&d));
            volume += d;
        }
    }
    let g = moment.scale(&(Q::one() / (volume * Q::from_int(4))));
    g.0.map(|x| x.to_string())
}

/// The hostile object files (name, bytes), in `proofs/rejected/objects/`.
fn objects() -> Vec<(&'static str, Vec<u8>)> {
    vec![
        ("two-tetrahedra.off", two_tetrahedra().into_bytes()),
        ("polyglot.off", polyglot().into_bytes()),
        ("inside-out-plate-tube.off", INSIDE_OUT_PLATE_TUBE.into()),
        (
            "inside-out-plate-bridges.off",
            INSIDE_OUT_PLATE_BRIDGES.into(),
        ),
    ]
}

fn rat(v: &Value) -> Q {
    v.as_str().unwrap().parse().unwrap()
}

fn text(q: &Q) -> Value {
    Value::String(q.to_string())
}

/// A golden proof as JSON, its object path as seen from the adversarial files (one
/// directory deeper).
fn golden_value(golden: &str) -> Value {
    let mut base: Value = serde_json::from_slice(&std::fs::read(repo(golden)).unwrap()).unwrap();
    base["object"]["path"] = json!("../../corpus/objects/tetrahedron.off");
    base
}

/// Pyramids inscribed in the cones of `mu` (the geometry code's) for every face of `v`.
fn pyramids_of(v: &mut Value, mu: &str) {
    let object = load_object(&repo(OBJECT)).unwrap();
    let mu: Q = mu.parse().unwrap();
    for f in v["faces"].as_array_mut().unwrap() {
        let index = f["index"].as_u64().unwrap() as usize;
        let wide = inscribed_pyramid(&object.faces[index], &mu, 4).unwrap();
        let edges: Vec<Value> = wide
            .edges
            .iter()
            .map(|e| json!(e.0.iter().map(Q::to_string).collect::<Vec<_>>()))
            .collect();
        f["pyramid"] = Value::Array(edges);
    }
}

/// The four contacts of the golden region at box vertex 0 (every a_i-, b_i-), from the
/// geometry code's faces.
fn contacts_at_vertex_0(v: &Value) -> Vec<Vec3> {
    let object = load_object(&repo(OBJECT)).unwrap();
    let region = &v["regions"][0];
    (0..4)
        .map(|i| {
            let face = &object.faces[region["faces"][i].as_u64().unwrap() as usize];
            let r = &region["box"][i];
            face.point(&rat(&r["a"][0]), &rat(&r["b"][0]))
        })
        .collect()
}

fn point_value(p: &Vec3) -> Value {
    json!(p.0.iter().map(Q::to_string).collect::<Vec<_>>())
}

/// For the golden region with contact 0's focus point at x_0 (vertex 0): the direction
/// d = -(w_1 + w_2 + 10 w_3), w_j = x_0 - x_j, outside the Coulomb cone of 1/4 at face 0
/// (so outside its pyramid) while the cofactors of d, w_1, w_2, w_3 are non-zero and of one
/// sign (d is in the interior of -cone(w_1, w_2, w_3)). Both asserted here with the
/// geometry code's vectors, not the checker.
fn direction_outside_the_pyramid(v: &Value) -> Vec3 {
    let x = contacts_at_vertex_0(v);
    let w: Vec<Vec3> = (1..4).map(|j| x[0].sub(&x[j])).collect();
    let d = w[0]
        .add(&w[1])
        .add(&w[2].scale(&Q::from_int(10)))
        .scale(&Q::from_int(-1));
    let all = [&d, &w[0], &w[1], &w[2]];
    let l: Vec<Q> = (0..4)
        .map(|i| {
            let o: Vec<&Vec3> = (0..4).filter(|&j| j != i).map(|j| all[j]).collect();
            let t = Vec3::triple(o[0], o[1], o[2]);
            if i % 2 == 0 {
                t
            } else {
                -t
            }
        })
        .collect();
    assert!(
        l.iter().all(Q::is_positive) || l.iter().all(Q::is_negative),
        "cofactors {l:?}"
    );
    let object = load_object(&repo(OBJECT)).unwrap();
    let n = &object.faces[v["regions"][0]["faces"][0].as_u64().unwrap() as usize].normal;
    let along = d.dot(n);
    let tangential = &(&d.norm_squared() * &n.norm_squared()) - &(&along * &along);
    assert!(along.is_positive() && tangential > &(&along * &along) / &Q::from_int(16));
    d
}

fn cases() -> Vec<Case> {
    let base = golden_value(GOLDEN);
    let base_v2 = golden_value(GOLDEN_V2);
    assert_eq!(
        (base["version"].as_u64(), base_v2["version"].as_u64()),
        (Some(3), Some(2))
    );
    let mutate_from = |base: &Value, f: &dyn Fn(&mut Value)| {
        let mut v = base.clone();
        f(&mut v);
        certify_grasp::proof::layout::to_vec(&v).unwrap()
    };
    let mutate = |f: &dyn Fn(&mut Value)| mutate_from(&base, f);
    let mutate_v2 = |f: &dyn Fn(&mut Value)| mutate_from(&base_v2, f);
    let on_object = |name: &str, format: &str, centre: [&str; 3]| {
        let bytes = objects().into_iter().find(|(n, _)| *n == name).unwrap().1;
        mutate(&|v| {
            v["object"]["path"] = json!(format!("objects/{name}"));
            v["object"]["format"] = json!(format);
            v["object"]["sha256"] = json!(sha256_hex(&bytes));
            v["object"]["centre_of_mass"] = json!(centre);
        })
    };
    let (r, m) = (Kind::Rejected, Kind::Malformed);
    let mut out = Vec::new();

    // A corner moved off its face's plane (every normal has no zero coordinate).
    out.push(case(
        "changed-coordinate",
        r,
        "face 0: corner 1 is off the face's plane",
        mutate(&|v| {
            let c = &mut v["faces"][0]["corners"][1][0];
            *c = text(&(rat(c) + Q::new(1, 3).unwrap()));
        }),
    ));
    // mu halved: the inscribed pyramid for 1/4 sticks out of the cone of 1/8.
    out.push(case(
        "changed-mu",
        r,
        "face 0, pyramid: edge 0",
        mutate(&|v| v["mu"] = json!("1/8")),
    ));
    // Version 2: contacts 0 and 1 swap faces: the recorded forces no longer point at the
    // focus. (In version 3 the same swap is a true claim: every rectangle is the same in
    // its face's coordinates and the regular tetrahedron's faces are alike, so the swapped
    // contacts are the same four points.)
    out.push(case(
        "v2-swapped-faces",
        r,
        "region 1, vertex 0: force 0",
        mutate_v2(&|v| v["regions"][0]["faces"] = json!([1, 0, 2, 3])),
    ));
    // The focus point moved far outside the object, outside contact 0's cone.
    out.push(case(
        "focus-outside-cone",
        r,
        "region 1, vertex 5: focus point (5, 0, 0) is outside the signed cone of contact",
        mutate(&|v| v["regions"][0]["vertices"][5]["focus"] = json!(["5", "0", "0"])),
    ));
    // Version 2, force 0 doubled: still along its line, but the recorded forces no longer
    // cancel (a version-2 checker verifies them as recorded).
    out.push(case(
        "v2-forces-not-zero",
        r,
        "region 1, vertex 7: force sum is",
        mutate_v2(&|v| {
            let f = &mut v["regions"][0]["vertices"][7]["forces"][0];
            for k in 0..3 {
                let x = rat(&f[k]) * Q::from_int(2);
                f[k] = text(&x);
            }
        }),
    ));
    // Pyramid edge 0 of face 2 replaced by N + u: tangential part |u| = 2 sqrt 2, normal
    // part |N| = sqrt 3, far outside the cone of 1/4.
    out.push(case(
        "pyramid-edge-outside-cone",
        r,
        "face 2, pyramid: edge 0",
        mutate(&|v| {
            let face = v["faces"][2].clone();
            let e: Vec<Value> = (0..3)
                .map(|k| text(&(rat(&face["normal"][k]) + rat(&face["u"][k]))))
                .collect();
            v["faces"][2]["pyramid"][0] = Value::Array(e);
        }),
    ));
    // One hex digit of the object's hash changed.
    out.push(case(
        "wrong-object-hash",
        r,
        "object: SHA-256 of the object file is",
        mutate(&|v| {
            let h = v["object"]["sha256"].as_str().unwrap().to_string();
            let last = if h.ends_with('0') { "1" } else { "0" };
            v["object"]["sha256"] = json!(format!("{}{last}", &h[..h.len() - 1]));
        }),
    ));
    // a_0+ grown by 1/10 with the certificates unchanged: at vertex 1 (the first with
    // a_0+) the contact moves about 0.28 away, so the focus (0, 0, 0) leaves its cone.
    out.push(case(
        "box-larger-than-certified",
        r,
        "region 1, vertex 1: focus point (0, 0, 0) is outside the signed cone of contact 0",
        mutate(&|v| {
            let a = &mut v["regions"][0]["box"][0]["a"][1];
            *a = text(&(rat(a) + Q::new(1, 10).unwrap()));
        }),
    ));
    // Face 0's origin moved a tenth of its inward normal into the solid: every contact
    // x = origin + a u + b v moves with it, off the face (a checker that skipped the
    // parametrisation's checks accepted contacts inside the object).
    out.push(case(
        "origin-inside-the-solid",
        r,
        "face 0: origin is off the face's plane",
        mutate(&|v| {
            let face = v["faces"][0].clone();
            let moved: Vec<Value> = (0..3)
                .map(|k| {
                    text(&(rat(&face["origin"][k]) + rat(&face["normal"][k]) / Q::from_int(10)))
                })
                .collect();
            v["faces"][0]["origin"] = Value::Array(moved);
        }),
    ));
    // Rectangle 0 stretched to a = -1 on face 0 (the triangle a, b >= 0, a + b <= 1): at
    // box vertex 0 (every lower end) contact 0 is outside the face, which is found before
    // its cone is tested.
    out.push(case(
        "contact-outside-its-face",
        r,
        "region 1, vertex 0: contact 0 (41/105, -347/105, -283/105) is outside its face",
        mutate(&|v| v["regions"][0]["box"][0]["a"][0] = json!("-1")),
    ));
    // Face 0's source polygon replaced by polygon 1, a polygon of another face (its inward
    // normal is not face 0's).
    out.push(case(
        "source-polygon-of-another-face",
        r,
        "face 0: source polygon 1's inward normal is not a positive multiple of the normal",
        mutate(&|v| v["faces"][0]["source_polygons"] = json!([1])),
    ));
    // A claim sentence the checker does not know: neither equilibrium nor force closure is
    // verified, so the proof is rejected (not repeated in a VERIFIED report).
    out.push(case(
        "unknown-claim",
        r,
        "region 1: unknown claim 'every grasp in the box is stable'",
        mutate(&|v| v["regions"][0]["claim"] = json!("every grasp in the box is stable")),
    ));
    // The golden proof on the tetrahedron plus an inside-out copy: faces, pyramids and
    // certificates are unchanged (polygons 0 to 3 are the same), the centre of mass is the
    // one recomputed by hand: (0 - (V/8)(10, 0, 0)) / (V - V/8) = (-10/7, 0, 0). With one
    // winding sign for the whole mesh this was VERIFIED.
    out.push(case(
        "mixed-orientation-two-components",
        r,
        "object: the mesh has 2 connected components",
        on_object("two-tetrahedra.off", "off", ["-10/7", "0", "0"]),
    ));
    // The inside-out plate of issue 22, joined to the tetrahedron by a tube through the
    // plate's near face: the planner's own proof, force closure with contact 3 on that face,
    // whose inward normal (1, -1, -1) points at the tetrahedron (was VERIFIED). The tube's
    // wall 10 crosses the near face (polygon 3) at 10/11 of its way from the hole.
    let planned: Value =
        serde_json::from_slice(&std::fs::read(repo(PLANNED_TUBE)).unwrap()).unwrap();
    assert_eq!(
        planned["object"]["sha256"],
        json!(sha256_hex(INSIDE_OUT_PLATE_TUBE.as_bytes())),
        "{PLANNED_TUBE} names another object: re-plan it with a planner that does not check embeddedness"
    );
    out.push(case(
        "inside-out-plate-tube",
        r,
        "object: polygons 3 and 10 intersect along the segment (6/11, 51/11, 54/11)-(9/11, \
         54/11, 54/11), which is not an edge they share: the mesh is self-intersecting, so its \
         inside is not defined",
        mutate_from(&planned, &|v| {
            v["object"]["path"] = json!("objects/inside-out-plate-tube.off")
        }),
    ));
    // The same claim on the plate joined by zero-area bridge polygons with a repeated
    // vertex, which the planner's reader refuses ("appears twice"): the checker's accepted
    // them (was VERIFIED); the centre of mass is the fan formula's.
    out.push(case(
        "inside-out-plate-bridges",
        r,
        "object: polygon 12: vertex (-1, 7, 4) appears twice",
        mutate_from(&planned, &|v| {
            v["object"]["path"] = json!("objects/inside-out-plate-bridges.off");
            v["object"]["sha256"] = json!(sha256_hex(INSIDE_OUT_PLATE_BRIDGES.as_bytes()));
            v["object"]["centre_of_mass"] = json!(centre_by_fans(INSIDE_OUT_PLATE_BRIDGES));
        }),
    ));
    // The golden proof on the OFF/OBJ polyglot, read as OFF (was VERIFIED: the OFF reader
    // ignored the cube after the faces) and as OBJ (unknown lines were skipped).
    out.push(case(
        "polyglot-read-as-off",
        r,
        "object: line 12: content after the last of the 4 faces",
        on_object("polyglot.off", "off", ["0", "0", "0"]),
    ));
    out.push(case(
        "polyglot-read-as-obj",
        r,
        "object: line 1: unknown OBJ statement 'OFF'",
        on_object("polyglot.off", "obj", ["0", "0", "0"]),
    ));
    // The tetrahedron's OFF file declared as STL.
    out.push(case(
        "declared-format-is-not-the-file",
        r,
        "object: line 1: expected 'solid'",
        mutate(&|v| v["object"]["format"] = json!("stl")),
    ));
    // No region: the file claims nothing (it was VERIFIED, printing no claim).
    out.push(case(
        "empty-regions",
        r,
        "proof: claims no region (a proof must claim at least one)",
        mutate(&|v| v["regions"] = json!([])),
    ));
    out.push(case(
        "no-faces-no-regions",
        r,
        "proof: claims no region (a proof must claim at least one)",
        mutate(&|v| {
            v["regions"] = json!([]);
            v["faces"] = json!([]);
        }),
    ));
    // m = 256: P3 would be 256^4 checks; refused before any work.
    out.push(case(
        "m-256",
        r,
        "proof: m = 256 is outside 3 to 64",
        mutate(&|v| v["m"] = json!(256)),
    ));
    // The pyramids inscribed in the cones of mu = 1/2 (the geometry code's), with mu = 1/2:
    // every edge is inside its cone and every focus point still in the (wider) pyramids,
    // where the four directions positively span (the vertex certificates hold), but P3
    // fails for the tetrahedron at mu = 1/2 (README: it holds only up to about 0.370), so
    // positive multipliers are not guaranteed inside the box.
    out.push(case(
        "p3-fails",
        r,
        "region 1: P3 fails: pyramid edges (",
        mutate(&|v| {
            v["mu"] = json!("1/2");
            pyramids_of(v, "1/2");
        }),
    ));
    // Version 3's own certificate: the four directions' cofactors, non-zero and of one sign.
    // Given P3 and a focus point in every signed pyramid they always are (P3 fails for
    // these wide pyramids too, and is checked after the vertices), so the pyramids of
    // mu = 2 (edges about 55 degrees from the normal) are used to reach them. The contacts
    // at vertex 0 lie near the face centroids -v/3 (v the opposite corner), a tetrahedron
    // that reaches only about 0.19 along (1, 1, 1): a focus point (1/5, 1/5, 1/5) is in
    // every wide pyramid (at most about 35 degrees from each normal) but beyond the
    // contacts' face opposite contact 2 (face 2 is the one opposite the corner (1, 1, 1)),
    // so contact 2's barycentric coordinate, its cofactor, alone has the other sign.
    let focus_at_vertex_0 = |v: &mut Value, focus: Value| {
        v["mu"] = json!("2");
        pyramids_of(v, "2");
        v["regions"][0]["vertices"][0]["focus"] = focus;
    };
    out.push(case(
        "cofactors-mixed-sign",
        r,
        "region 1, vertex 0: the cofactors of the force directions have signs - - + -: the \
         directions do not positively span R^3",
        mutate(&|v| focus_at_vertex_0(v, json!(["1/5", "1/5", "1/5"]))),
    ));
    // The focus point at the centroid of contacts 1, 2, 3 (of vertex 0): the directions from
    // them lie in their plane, so cofactor 0 = det(w_1, w_2, w_3) is exactly 0. Each of these
    // directions points from a contact towards the centre of the contacts' triangle, about
    // 19.5 degrees from its face's normal (cos = sqrt(8/9) for a regular tetrahedron), inside
    // the pyramids of mu = 2.
    out.push(case(
        "zero-cofactor",
        r,
        "region 1, vertex 0: cofactor 0 of the force directions is 0 (the other three \
         directions are linearly dependent)",
        mutate(&|v| {
            let x = contacts_at_vertex_0(v);
            let centroid = x[1].add(&x[2]).add(&x[3]).scale(&Q::new(1, 3).unwrap());
            focus_at_vertex_0(v, point_value(&centroid));
        }),
    ));
    // The focus point at contact 0 (of vertex 0), where s_0 (x0 - x_0) = 0 satisfies every
    // facet inequality of its pyramid: the direction there must be recorded, non-zero and in
    // the pyramid. Faces 1..3 get the pyramids of mu = 2 (the directions from contacts 1..3
    // to contact 0 are about 35 degrees from their normals, inside them); face 0 keeps the
    // golden's pyramid of mu = 1/4 (about 14 degrees), which is inside the cone of mu = 2 too.
    let focus_at_contact_0 = |v: &mut Value, directions: Option<Value>| {
        v["mu"] = json!("2");
        let narrow = v["faces"][0]["pyramid"].clone();
        pyramids_of(v, "2");
        v["faces"][0]["pyramid"] = narrow;
        let x = contacts_at_vertex_0(v);
        let vertex = &mut v["regions"][0]["vertices"][0];
        vertex["focus"] = point_value(&x[0]);
        if let Some(d) = directions {
            vertex["directions"] = d;
        }
    };
    // No direction recorded: w_0 = 0 would zero the forces of contacts 1..3 (their
    // cofactors contain w_0) and every sum with them.
    out.push(case(
        "focus-at-contact-no-direction",
        r,
        "region 1, vertex 0: focus point equals contact 0 but no direction is recorded",
        mutate(&|v| focus_at_contact_0(v, None)),
    ));
    // The zero direction recorded: it satisfies every facet inequality of the pyramid.
    out.push(case(
        "focus-at-contact-zero-direction",
        r,
        "region 1, vertex 0: recorded direction 0 is not a non-zero direction of the pyramid",
        mutate(&|v| focus_at_contact_0(v, Some(json!([["0", "0", "0"], null, null, null])))),
    ));
    // A direction outside face 0's pyramid whose cofactors with the other three are of one
    // sign (`direction_outside_the_pyramid`): only the membership test rejects it.
    out.push(case(
        "focus-at-contact-direction-outside-pyramid",
        r,
        "region 1, vertex 0: recorded direction 0 is not a non-zero direction of the pyramid",
        mutate(&|v| {
            let d = direction_outside_the_pyramid(v);
            focus_at_contact_0(v, Some(json!([point_value(&d), null, null, null])));
        }),
    ));
    // The region's shape: a sign that is not +-1, an empty interval, a vertex missing.
    out.push(case(
        "sign-not-unit",
        r,
        "region 1: signs [2, 1, 1, 1] are not all +1 or -1",
        mutate(&|v| v["regions"][0]["signs"][0] = json!(2)),
    ));
    out.push(case(
        "empty-interval",
        r,
        "region 1: rectangle 2 has an empty interval",
        mutate(&|v| {
            let b = v["regions"][0]["box"][2]["b"].clone();
            v["regions"][0]["box"][2]["b"] = json!([b[1], b[0]]);
        }),
    ));
    out.push(case(
        "vertex-missing",
        r,
        "region 1: 255 vertex certificates, expected 256",
        mutate(&|v| {
            v["regions"][0]["vertices"].as_array_mut().unwrap().pop();
        }),
    ));
    out.push(case(
        "region-number-0",
        r,
        "proof: the region at position 0 of the list has number 0; regions are numbered from 1",
        mutate(&|v| v["regions"][0]["number"] = json!(0)),
    ));
    out.push(case(
        "region-number-twice",
        r,
        "proof: region number 1 is used twice",
        mutate(&|v| {
            let region = v["regions"][0].clone();
            v["regions"].as_array_mut().unwrap().push(region);
        }),
    ));

    // Files that are not proofs this checker reads.
    let mut truncated = certify_grasp::proof::layout::to_vec(&base).unwrap();
    truncated.truncate(truncated.len() / 2);
    out.push(case(
        "truncated",
        m,
        "not a complete JSON document",
        truncated,
    ));
    out.push(case(
        "unknown-version",
        m,
        "unknown version 4: this checker reads versions 2 and 3",
        mutate(&|v| v["version"] = json!(4)),
    ));
    // Forces in a version-3 file (the right ones, the version-2 twin's) and a version-2
    // file with a vertex whose forces are missing: each version has its own fields.
    out.push(case(
        "v3-with-forces",
        m,
        "malformed proof: regions[0].vertices[0]: version 3 records no forces (the checker \
         derives them from the focus point); remove them or declare version 2",
        mutate(&|v| {
            v["regions"][0]["vertices"][0]["forces"] =
                base_v2["regions"][0]["vertices"][0]["forces"].clone();
        }),
    ));
    out.push(case(
        "v2-without-forces",
        m,
        "malformed proof: regions[0].vertices[3]: version 2 records the forces at every \
         vertex; they are missing",
        mutate_v2(&|v| {
            v["regions"][0]["vertices"][3]
                .as_object_mut()
                .unwrap()
                .remove("forces");
        }),
    ));
    out.push(case(
        "version-1",
        m,
        "version 1 is no longer read (it does not record the object's mesh format)",
        mutate(&|v| {
            v["version"] = json!(1);
            v["object"].as_object_mut().unwrap().remove("format");
        }),
    ));
    out.push(case(
        "no-object-format",
        m,
        "malformed proof: missing field `format`",
        mutate(&|v| {
            v["object"].as_object_mut().unwrap().remove("format");
        }),
    ));
    out.push(case(
        "unknown-object-format",
        m,
        "malformed proof: unknown variant `3ds`, expected one of `off`, `obj`, `stl`, `ply`",
        mutate(&|v| v["object"]["format"] = json!("3ds")),
    ));
    let mut not_utf8 = mutate(&|_| {});
    let at = not_utf8.windows(4).position(|w| w == b"\"1/4").unwrap() + 1;
    not_utf8[at] = 0xff;
    out.push(case(
        "not-utf8",
        m,
        &format!("not UTF-8 text (byte {at} is not valid UTF-8)"),
        not_utf8,
    ));
    // A 10,001-digit number (parsing a 2 MB one took 10 s).
    out.push(case(
        "huge-number",
        m,
        "regions[0].box[0].a[1]: a string of 10001 characters; the limit is 10000",
        mutate(&|v| v["regions"][0]["box"][0]["a"][1] = json!("1".repeat(10_001))),
    ));
    out.extend(verdict_cases());
    out.extend(quality_cases());
    out
}

/// The quality bound of a region (`plan --quality l1` at mu = 1/2, region 2), tampered.
fn quality_cases() -> Vec<Case> {
    let base = golden_value("proofs/tetrahedron-quality-plan-region-2.proof.json");
    let mutate = |f: &dyn Fn(&mut Value)| {
        let mut v = base.clone();
        f(&mut v["regions"][0]["quality"]);
        certify_grasp::proof::layout::to_vec(&v).unwrap()
    };
    let r = Kind::Rejected;
    let bound = rat(&base["regions"][0]["quality"]["lower_bound"]);
    let doubled = text(&(&bound * &Q::from_int(2)));
    let scaled: Vec<Value> = base["regions"][0]["quality"]["forces"][0][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| json!(text(&(rat(x) * Q::new(3, 2).unwrap()))))
        .collect();
    vec![
        // Twice the proved bound: above what the facets show.
        case(
            "quality-bound-doubled",
            r,
            "region 2: quality: the lower bound",
            mutate(&|q| q["lower_bound"] = json!(doubled)),
        ),
        // A force 3/2 as long: the unit forces define the metric.
        case(
            "quality-force-not-unit",
            r,
            "region 2: quality: force 1 of contact 1 is not a unit vector",
            mutate(&|q| q["forces"][0][0] = json!(scaled)),
        ),
        // Contact 1 pushing with contact 2's forces, which are unit but along another face's
        // normal.
        case(
            "quality-forces-of-another-face",
            r,
            "region 2: quality: force 1 of contact 1",
            mutate(&|q| q["forces"][0] = q["forces"][1].clone()),
        ),
    ]
}

/// Mutations of the golden single-grasp verdict proofs (`proofs/grasp-NAME.proof.json`).
fn verdict_cases() -> Vec<Case> {
    let mutate = |name: &str, f: &dyn Fn(&mut Value)| {
        let bytes = std::fs::read(repo(&format!("proofs/grasp-{name}.proof.json"))).unwrap();
        let mut v: Value = serde_json::from_slice(&bytes).unwrap();
        if let Some(path) = v["object"]["path"].as_str() {
            let deeper = format!("../{path}");
            v["object"]["path"] = json!(deeper);
        }
        f(&mut v);
        certify_grasp::proof::layout::to_vec(&v).unwrap()
    };
    let r = Kind::Rejected;
    vec![
        // A force-closure certificate whose claim sentence says something else.
        case(
            "verdict-claim-mismatch",
            r,
            "claim 'the grasp is not in equilibrium' does not match verdict 'force-closure'",
            mutate("tetrahedron-centres", &|v| {
                v["claim"] = json!("the grasp is not in equilibrium")
            }),
        ),
        // One positive multiplier doubled: the combination moves by a non-zero wrench.
        case(
            "verdict-multiplier-doubled",
            r,
            "the positive combination of the wrenches is not 0",
            mutate("tetrahedron-centres", &|v| {
                let m = &mut v["certificate"]["multipliers"][0];
                *m = text(&(rat(m) * Q::from_int(2)));
            }),
        ),
        // The Gordan wrench negated. Wrench 0 is the edge (0, 4999/10000, 1) at
        // (1/4, 1/4, 0): force z 1, moment x 1/4, so h . w = -(1/80000 + 1/80000).
        case(
            "verdict-separator-negated",
            r,
            "separating wrench has h . w = -1/40000 at primitive wrench 0",
            mutate("cube-one-face", &|v| {
                for h in v["certificate"]["separator"].as_array_mut().unwrap() {
                    *h = text(&-rat(h));
                }
            }),
        ),
        // "Not in equilibrium" turned into "marginal" by a zero direction at contact 0 with
        // multiplier 1 on it and 0 elsewhere: the combination is 0 and the Gordan wrench
        // still has h . w >= 0 everywhere. This was VERIFIED.
        case(
            "verdict-zero-direction",
            r,
            "verdict: contact 0, direction 4 is the zero vector",
            mutate("cube-one-face", &|v| {
                v["verdict"] = json!("marginal");
                v["claim"] =
                    json!("the grasp is in equilibrium but not in force closure (marginal)");
                v["contacts"][0]["directions"]
                    .as_array_mut()
                    .unwrap()
                    .push(json!(["0", "0", "0"]));
                let mut multipliers = vec![json!("0"); 13];
                multipliers[4] = json!("1");
                v["certificate"]["multipliers"] = json!(multipliers);
            }),
        ),
        // A force-closure basis with a repeated wrench: its determinant is 0.
        case(
            "verdict-basis-dependent",
            r,
            "verdict: basis wrenches are dependent: rank below 6",
            mutate("tetrahedron-centres", &|v| {
                v["certificate"]["basis"][1] = json!(0)
            }),
        ),
        // Six distinct wrenches, four of them of contact 0: (d, p x d) is linear in d, so
        // one contact's wrenches span at most 3 dimensions and these six are dependent.
        case(
            "verdict-basis-one-contact",
            r,
            "verdict: basis wrenches are dependent: rank below 6",
            mutate("tetrahedron-centres", &|v| {
                v["certificate"]["basis"] = json!([0, 1, 2, 3, 4, 8])
            }),
        ),
        case(
            "verdict-basis-out-of-range",
            r,
            "verdict: basis is not six primitive wrench indices",
            mutate("tetrahedron-centres", &|v| {
                v["certificate"]["basis"][5] = json!(16)
            }),
        ),
        // A force-closure multiplier set to 0 (and so the combination no longer 0 either:
        // the positivity check comes first).
        case(
            "verdict-multiplier-zero",
            r,
            "verdict: a multiplier is not positive",
            mutate("tetrahedron-centres", &|v| {
                v["certificate"]["multipliers"][3] = json!("0")
            }),
        ),
        // The marginal grasp's separator (h . w = 0 at some wrenches) offered as a Gordan
        // certificate of "none": it must be strictly positive on every wrench.
        case(
            "verdict-marginal-as-none",
            r,
            "verdict: separating wrench has h . w = 0 at primitive wrench",
            mutate("cube-antipodal", &|v| {
                v["verdict"] = json!("none");
                v["claim"] = json!("the grasp is not in equilibrium");
                v["certificate"]
                    .as_object_mut()
                    .unwrap()
                    .remove("multipliers");
            }),
        ),
        case(
            "verdict-separator-zero",
            r,
            "verdict: separating wrench is 0",
            mutate("cube-antipodal", &|v| {
                v["certificate"]["separator"] = json!(["0", "0", "0", "0", "0", "0"])
            }),
        ),
        // Marginal multipliers all zero: no equilibrium combination.
        case(
            "verdict-marginal-multipliers-zero",
            r,
            "verdict: multipliers are not non-negative and non-zero",
            mutate("cube-antipodal", &|v| {
                let n = v["certificate"]["multipliers"].as_array().unwrap().len();
                v["certificate"]["multipliers"] = json!(vec!["0"; n]);
            }),
        ),
        // A grasp with no contact: "not in equilibrium" for nothing (was VERIFIED).
        case(
            "verdict-no-contact",
            r,
            "verdict: the grasp has no contact: it claims nothing",
            mutate("cube-one-face", &|v| v["contacts"] = json!([])),
        ),
    ]
}

/// The committed adversarial file `name` changed by `change` (its object path made
/// absolute), checked: how it fails.
fn changed(name: &str, change: &dyn Fn(&mut Value)) -> (Kind, String) {
    let path = repo(&format!("proofs/rejected/{name}.json"));
    let mut v: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    change(&mut v);
    v["object"]["path"] = json!(repo(OBJECT));
    let restored = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}.json"));
    std::fs::write(&restored, serde_json::to_vec(&v).unwrap()).unwrap();
    failure(&restored)
}

/// The cofactor cases fail because of their focus point, not their wide pyramids: with
/// vertex 0's focus point restored the same files pass every vertex and fail at P3.
#[test]
fn the_cofactor_cases_fail_at_their_focus_point() {
    for name in ["cofactors-mixed-sign", "zero-cofactor"] {
        let (kind, message) = changed(name, &|v| {
            v["regions"][0]["vertices"][0]["focus"] = json!(["0", "0", "0"]);
        });
        assert_eq!(kind, Kind::Rejected);
        assert!(message.contains("region 1: P3 fails"), "{name}: {message}");
    }
}

/// A focus point at a contact is a valid certificate with a direction of that contact's
/// pyramid (the writer records the sum of its edges): the focus-at-contact files with
/// that direction pass every vertex and fail only at P3 (their pyramids of mu = 2).
#[test]
fn a_focus_point_at_a_contact_with_a_pyramid_direction_passes_the_vertex() {
    for name in [
        "focus-at-contact-no-direction",
        "focus-at-contact-zero-direction",
        "focus-at-contact-direction-outside-pyramid",
    ] {
        let (kind, message) = changed(name, &|v| {
            let mut axis = [Q::zero(), Q::zero(), Q::zero()];
            for e in v["faces"][0]["pyramid"].as_array().unwrap() {
                for (k, c) in axis.iter_mut().enumerate() {
                    *c = &*c + &rat(&e[k]);
                }
            }
            let axis: Vec<Value> = axis.iter().map(text).collect();
            v["regions"][0]["vertices"][0]["directions"] = json!([axis, null, null, null]);
        });
        assert_eq!(kind, Kind::Rejected);
        assert!(message.contains("region 1: P3 fails"), "{name}: {message}");
    }
}

/// Writes (with CERTIFY_GRASP_REGENERATE) or compares a generated file.
fn golden_file(path: &std::path::Path, bytes: &[u8], regenerate: bool) {
    if regenerate {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
    assert!(
        std::fs::read(path).unwrap() == bytes,
        "{} is stale",
        path.display()
    );
}

/// Checks a file and returns its failure's kind and message.
fn failure(path: &std::path::Path) -> (Kind, String) {
    match check_file(path, None) {
        Err(CheckError::Rejected(failure)) => (Kind::Rejected, failure.to_string()),
        Err(CheckError::NotAProof { error, .. }) => (Kind::Malformed, error.to_string()),
        other => panic!(
            "{}: neither rejected nor malformed: {other:?}",
            path.display()
        ),
    }
}

const CASES: usize = 56;

#[test]
fn adversarial_proofs_are_reproduced_and_fail_with_their_message() {
    let regenerate = std::env::var_os("CERTIFY_GRASP_REGENERATE").is_some();
    for (name, bytes) in objects() {
        golden_file(
            &repo(&format!("proofs/rejected/objects/{name}")),
            &bytes,
            regenerate,
        );
    }
    let cases = cases();
    assert_eq!(cases.len(), CASES);
    for c in cases {
        let dir = repo(c.kind.dir());
        let path = dir.join(format!("{}.json", c.name));
        golden_file(&path, &c.bytes, regenerate);
        golden_file(
            &dir.join(format!("{}.expected", c.name)),
            format!("{}\n", c.expected).as_bytes(),
            regenerate,
        );
        let (kind, message) = failure(&path);
        assert_eq!(kind, c.kind, "{}: {message}", c.name);
        assert!(
            message.contains(&c.expected),
            "{}: got '{message}', expected '{}'",
            c.name,
            c.expected
        );
    }
}

#[test]
fn every_committed_adversarial_proof_has_an_expected_message_and_fails() {
    if std::env::var_os("CERTIFY_GRASP_REGENERATE").is_some() {
        return; // the other test is rewriting the files
    }
    let mut count = 0;
    for kind in [Kind::Rejected, Kind::Malformed] {
        for entry in std::fs::read_dir(repo(kind.dir())).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "json") {
                let expected = std::fs::read_to_string(path.with_extension("expected")).unwrap();
                let (found, message) = failure(&path);
                assert_eq!(found, kind, "{}: {message}", path.display());
                assert!(
                    message.contains(expected.trim_end()),
                    "{}: {message}",
                    path.display()
                );
                count += 1;
            }
        }
    }
    assert_eq!(count, CASES);
}
