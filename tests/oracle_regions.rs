//! `certify-grasp oracle --regions` on the corpus claims (corpus/claims/regions/): the
//! plan's box is verified, a box grown by 10% is refuted at a vertex that the single-grasp
//! `fc` path confirms independently, a wrong face is refuted, and malformed files exit 2.

mod cli_support;

use certify_grasp::num::Q;
use cli_support::*;
use serde_json::Value;

fn claims(name: &str) -> String {
    repo("corpus/claims/regions")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

fn oracle_json(file: &str) -> (i32, Value) {
    let o = run(&["oracle", "--regions", file, "--json"]);
    let value = serde_json::from_str(&stdout(&o)).expect("JSON output");
    (code(&o), value)
}

#[test]
fn the_plan_box_is_verified_at_every_vertex_and_over_the_whole_box() {
    let o = run(&["oracle", "--regions", &claims("true.json")]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("claimed force-closure: VERIFIED"), "{out}");
    assert!(out.contains("every vertex (256 of 256)"), "{out}");
    assert!(
        out.contains("force-closure at 256, marginal at 0, none at 0"),
        "{out}"
    );
    assert!(out.contains("the whole box is in non-marginal equilibrium (signs ++++"));
    // The same box is certified by the independent checker: the golden proof of plan
    // region 1 holds exactly these rectangles.
    let proof: Value = serde_json::from_str(
        &std::fs::read_to_string(repo("proofs/tetrahedron-plan-region-1.proof.json")).unwrap(),
    )
    .unwrap();
    let claim: Value =
        serde_json::from_str(&std::fs::read_to_string(claims("true.json")).unwrap()).unwrap();
    assert_eq!(proof["regions"][0]["box"], claim["regions"][0]["box"]);
    assert_eq!(proof["regions"][0]["faces"], claim["regions"][0]["faces"]);
    let check = run(&[
        "check",
        repo("proofs/tetrahedron-plan-region-1.proof.json")
            .to_str()
            .unwrap(),
    ]);
    assert_eq!(code(&check), 0, "{}", stdout(&check));
}

#[test]
fn proofs_are_written_for_concurrent_boxes_only_and_pass_the_checker() {
    let dir = scratch("oracle_regions", "proofs");
    let out = dir.join("out");
    let o = run(&[
        "oracle",
        "--regions",
        &claims("true.json"),
        "--proofs",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    let proof = out.join("region-0001.proof.json");
    let check = run(&["check", proof.to_str().unwrap()]);
    assert_eq!(code(&check), 0, "{}", stdout(&check));
    assert!(stdout(&check).contains("and in force closure"));
    // The grown box is no concurrent region: nothing is written.
    let out = dir.join("none");
    let o = run(&[
        "oracle",
        "--regions",
        &claims("too-large.json"),
        "--proofs",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 1);
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 0);
}

/// The (a, b) of contact i at box vertex k, computed here from the claims file's decimals.
fn vertex_ab(rect: &Value, k: usize, i: usize) -> (Q, Q) {
    let end = |key: &str, bit: usize| Q::parse(rect[key][bit].as_str().unwrap()).unwrap();
    (
        end("a", (k >> (2 * i)) & 1),
        end("b", (k >> (2 * i + 1)) & 1),
    )
}

#[test]
fn the_grown_box_is_refuted_at_a_vertex_that_fc_confirms() {
    let file = claims("too-large.json");
    let (code, out) = oracle_json(&file);
    assert_eq!(code, 1, "{out}");
    let region = &out["regions"][0];
    assert_eq!(region["status"], "REFUTED");
    let ce = &region["counterexample"];
    let k = ce["vertex"].as_u64().unwrap() as usize;
    assert!(k < 256);
    assert!(ce["reason"]
        .as_str()
        .unwrap()
        .starts_with("not force closure"));
    // What the certificate shows for the true cones is reported (one of the four names).
    let cones = ce["cones"].as_str().unwrap();
    assert!(
        ["force-closure", "not-force-closure", "none", "undecided"].contains(&cones),
        "{cones}"
    );
    // Not every vertex fails: the box is only slightly too large.
    assert!(region["verdicts"]["force-closure"].as_u64().unwrap() > 0);

    // Recompute the vertex's (a, b) from the file and compare with the report.
    let text = std::fs::read_to_string(&file).unwrap();
    let claim: Value = serde_json::from_str(&text).unwrap();
    let rects = &claim["regions"][0]["box"];
    let dir = scratch("oracle_regions", "confirm");
    let mut contacts = Vec::new();
    for i in 0..4 {
        let (a, b) = vertex_ab(&rects[i], k, i);
        let reported = &ce["contacts"][i];
        assert_eq!(reported["a"].as_str().unwrap(), a.to_string());
        assert_eq!(reported["b"].as_str().unwrap(), b.to_string());
        let face = claim["regions"][0]["faces"][i].as_u64().unwrap();
        contacts.push(format!(r#"{{"face": {face}, "a": "{a}", "b": "{b}"}}"#));
    }
    // The single-grasp path: a contact file of face contacts, decided by `fc`.
    let object = repo("corpus/objects/tetrahedron.off");
    let grasp = format!(
        r#"{{"mu": "1/4", "cone": 4, "object": "{}", "contacts": [{}]}}"#,
        object.display(),
        contacts.join(", ")
    );
    let grasp_file = dir.join("vertex.json");
    std::fs::write(&grasp_file, grasp).unwrap();
    let fc = run(&["fc", grasp_file.to_str().unwrap(), "--json"]);
    assert_eq!(fc.status.code(), Some(1), "{}{}", stdout(&fc), stderr(&fc));
    let verdict: Value = serde_json::from_str(&stdout(&fc)).unwrap();
    assert_ne!(verdict["verdict"], "force-closure");
    let reason = ce["reason"].as_str().unwrap();
    assert!(
        reason.contains(verdict["verdict"].as_str().unwrap()),
        "{reason}"
    );

    // The vertex lies outside the verified box of true.json (at least one of its
    // coordinates is beyond that box's ends), as it must.
    let true_claim: Value =
        serde_json::from_str(&std::fs::read_to_string(claims("true.json")).unwrap()).unwrap();
    let true_rects = &true_claim["regions"][0]["box"];
    let outside = (0..4).any(|i| {
        let (a, b) = vertex_ab(&rects[i], k, i);
        let inside = |key: &str, x: &Q| {
            let lo = Q::parse(true_rects[i][key][0].as_str().unwrap()).unwrap();
            let hi = Q::parse(true_rects[i][key][1].as_str().unwrap()).unwrap();
            &lo <= x && x <= &hi
        };
        !(inside("a", &a) && inside("b", &b))
    });
    assert!(outside);
}

#[test]
fn a_wrong_face_is_refuted() {
    let o = run(&["oracle", "--regions", &claims("wrong-face.json")]);
    assert_eq!(code(&o), 1, "{}{}", stdout(&o), stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("REFUTED"), "{out}");
    assert!(out.contains("counterexample: vertex 0"), "{out}");
    // Three inward normals of the tetrahedron (one of them twice) lie in a half-space, so
    // no friction can balance them: P3 fails already for the normals.
    assert!(out.contains("do not positively span"), "{out}");
}

#[test]
fn an_equilibrium_claim_is_decided_by_focus_points() {
    // The plan box claimed as an equilibrium region, without a sign pattern: the oracle
    // finds ++++ at every vertex.
    let dir = scratch("oracle_regions", "equilibrium");
    let text = std::fs::read_to_string(claims("true.json"))
        .unwrap()
        .replace("\"force-closure\"", "\"equilibrium\"")
        .replace("\"signs\": [1, 1, 1, 1]", "\"signs\": null")
        .replace(
            "../../objects/",
            &format!("{}/", repo("corpus/objects").display()),
        );
    let file = dir.join("eq.json");
    std::fs::write(&file, text).unwrap();
    let (code, out) = oracle_json(file.to_str().unwrap());
    assert_eq!(code, 0, "{out}");
    assert_eq!(
        out["regions"][0]["equilibrium_signs"],
        serde_json::json!([1, 1, 1, 1])
    );
    // With the external pattern ---- no focus point exists (N_i . x0 <= N_i . x_i = -1 for
    // all four faces would sum to 0 <= -4): refuted at vertex 0.
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace("\"signs\": null", "\"signs\": \"----\"");
    std::fs::write(&file, text).unwrap();
    let (code, out) = oracle_json(file.to_str().unwrap());
    assert_eq!(code, 1, "{out}");
    let ce = &out["regions"][0]["counterexample"];
    assert_eq!(ce["vertex"], 0);
    assert_eq!(ce["reason"], "no focus point for signs ----");
}

#[test]
fn malformed_claims_exit_2_naming_the_file_and_field() {
    let dir = scratch("oracle_regions", "malformed");
    let object = repo("corpus/objects/tetrahedron.off");
    let good = std::fs::read_to_string(claims("too-large.json"))
        .unwrap()
        .replace("../../objects/tetrahedron.off", object.to_str().unwrap());
    let cases: Vec<(&str, String, &str)> = vec![
        ("not-json", "{\"regions\": [".to_string(), "malformed JSON"),
        (
            "face-range",
            good.replacen("[0, 1, 2, 3]", "[0, 1, 7, 3]", 1),
            "faces[2]: face 7 does not exist",
        ),
        (
            "unordered",
            good.replacen(
                "\"a\": [\"0.4603473\", \"0.5396558\"]",
                "\"a\": [\"0.5396558\", \"0.4603473\"]",
                1,
            ),
            "box[0].a: the lower end exceeds the upper end",
        ),
        (
            "json-float",
            good.replacen("\"0.4603473\"", "0.4603473", 1),
            "box[0].a[0]",
        ),
        (
            "bad-number",
            good.replacen("\"0.4603473\"", "\"0.46x\"", 1),
            "box[0].a[0]",
        ),
        (
            "bad-claim",
            good.replacen("\"force-closure\"", "\"stable\"", 1),
            "claim: unknown variant `stable`",
        ),
        (
            "bad-sign",
            good.replacen("[1, 1, 1, 1]", "[1, 0, 1, 1]", 1),
            "signs[1]",
        ),
        (
            "unknown-field",
            good.replacen("\"claim\"", "\"colour\": \"red\", \"claim\"", 1),
            "unknown field `colour`",
        ),
        (
            "no-mu",
            good.replacen("\"mu\": \"1/4\",", "", 1),
            "missing field `mu`",
        ),
        (
            "zero-mu",
            good.replacen("\"mu\": \"1/4\"", "\"mu\": \"0\"", 1),
            "mu is 0",
        ),
        (
            "three-rects",
            good.replacen(
                "{\n          \"a\": [\"0.4603473\", \"0.5396558\"],\n          \"b\": [\"0.2875356\", \"0.3791131\"]\n        },",
                "",
                1,
            ),
            "box: invalid length 3",
        ),
        (
            "no-object",
            good.replace(object.to_str().unwrap(), "missing.off"),
            "missing.off: cannot read",
        ),
    ];
    for (name, text, expected) in cases {
        assert_ne!(text, good, "case {name} did not change the file");
        let file = dir.join(format!("{name}.json"));
        std::fs::write(&file, &text).unwrap();
        let o = run(&["oracle", "--regions", file.to_str().unwrap()]);
        assert_eq!(code(&o), 2, "case {name}: {}{}", stdout(&o), stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(file.to_str().unwrap()), "case {name}: {err}");
        assert!(err.contains(expected), "case {name}: {err}");
        assert!(!err.contains("panicked"), "case {name}: {err}");
    }
    let o = run(&[
        "oracle",
        "--regions",
        dir.join("absent.json").to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("cannot read"));
}
