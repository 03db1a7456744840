//! `certify-grasp fc` and `certify-grasp oracle` run as a user would, on corpus files and on
//! files written here; bad input must give exit code 2 with a clear message, never a panic.

mod cli_support;

use certify_grasp::grasp::faces::load_object;
use cli_support::*;
use std::path::{Path, PathBuf};

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/grasps")
        .join(name)
}

fn object_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("corpus/objects")
        .join(name)
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn path_str(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn fc_verdicts_and_exit_codes_on_the_corpus() {
    // Face centres of the regular tetrahedron, mu 1/2: force closure (see verdict_known.rs).
    let o = run(&["fc", path_str(&corpus("tetrahedron-centres.json"))]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("verdict: force-closure"));
    // Antipodal pair: marginal, exit 1.
    let o = run(&["fc", path_str(&corpus("cube-antipodal.json"))]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert!(stdout(&o).contains("verdict: marginal"));
    // The line's dual h annihilates every cone force too (moment about the line is 0).
    assert!(stdout(&o).contains("Coulomb cones: not force-closure either"));
    // Three contacts on one face: none, exit 1.
    let o = run(&["fc", path_str(&corpus("cube-one-face.json"))]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert!(stdout(&o).contains("verdict: none"));
    assert!(stdout(&o).contains("Coulomb cones: no equilibrium either"));
}

#[test]
fn fc_json_output_and_certificate_round_trip() {
    let dir = scratch("verdict_cli", "certificate");
    let cert = dir.join("cert.json");
    let grasp = corpus("tetrahedron-centres.json");
    let o = run(&[
        "fc",
        path_str(&grasp),
        "--json",
        "--certificate",
        path_str(&cert),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let out: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(out["verdict"], "force-closure");
    assert_eq!(out["wrenches"], 16);
    assert_eq!(out["rank"], 6);
    assert_eq!(out["cones"], "force-closure");
    // The written certificate verifies against the grasp.
    let o = run(&["fc", path_str(&grasp), "--verify", path_str(&cert)]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("certificate accepted"));
    // Tampered: the first multiplier zeroed (force closure needs all > 0).
    let text = std::fs::read_to_string(&cert).unwrap();
    let mut value: serde_json::Value = serde_json::from_str(&text).unwrap();
    value["multipliers"][0] = serde_json::json!("0");
    let bad = write(&dir, "bad.json", &value.to_string());
    let o = run(&["fc", path_str(&grasp), "--verify", path_str(&bad)]);
    assert_eq!(code(&o), 1, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("certificate rejected: multiplier 0 is 0"));
    // The same certificate against another grasp is rejected too.
    let o = run(&[
        "fc",
        path_str(&corpus("cube-antipodal.json")),
        "--verify",
        path_str(&cert),
    ]);
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    // Not a certificate at all: an error.
    let junk = write(&dir, "junk.json", "{\"verdict\": \"maybe\"}");
    let o = run(&["fc", path_str(&grasp), "--verify", path_str(&junk)]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("not a certificate"));
}

/// Face contacts at the centroids of the tetrahedron's faces (a, b computed from the face
/// parametrisation x = origin + a u + b v): the same grasp as the face-centre file, so
/// force closure.
#[test]
fn fc_face_contacts_through_the_object() {
    let dir = scratch("verdict_cli", "faces");
    let object = load_object(&object_file("tetrahedron.off")).unwrap();
    let mut contacts = Vec::new();
    for (i, f) in object.faces.iter().enumerate() {
        let three = certify_grasp::num::Q::from_int(3);
        let centroid = f.corners[0]
            .add(&f.corners[1])
            .add(&f.corners[2])
            .scale(&three.recip().unwrap());
        let d = centroid.sub(&f.origin);
        let a = d.dot(&f.u) / f.u.norm_squared();
        let b = d.dot(&f.v) / f.v.norm_squared();
        assert_eq!(f.point(&a, &b), centroid);
        contacts.push(format!("{{\"face\": {i}, \"a\": \"{a}\", \"b\": \"{b}\"}}"));
    }
    let object_path = object_file("tetrahedron.off");
    let text = format!(
        "{{\"mu\": \"1/2\", \"cone\": 5, \"object\": {:?}, \"contacts\": [{}]}}",
        path_str(&object_path),
        contacts.join(", ")
    );
    let file = write(&dir, "faces.json", &text);
    let o = run(&["fc", path_str(&file)]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("4 contacts, 20 primitive wrenches"));
}

#[test]
fn fc_bad_input_is_an_error_with_a_clear_message() {
    let dir = scratch("verdict_cli", "bad");
    let obj = path_str(&object_file("tetrahedron.off")).to_string();
    let p = "\"point\": [\"0\", \"0\", \"0\"]";
    let cases: Vec<(&str, String, &str)> = vec![
        ("mu-zero", format!("{{\"mu\": \"0\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "must be > 0"),
        ("mu-negative", format!("{{\"mu\": \"-1/2\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "must be > 0"),
        ("mu-float", format!("{{\"mu\": 0.5, \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "JSON float"),
        ("mu-text", format!("{{\"mu\": \"half\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "not a number"),
        ("cone-two", format!("{{\"mu\": \"1\", \"cone\": 2, \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "between 3 and 64"),
        ("cone-text", format!("{{\"mu\": \"1\", \"cone\": \"four\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "expected an integer"),
        ("malformed", "{\"mu\": \"1/2\", \"contacts\": [".to_string(), "malformed JSON"),
        ("not-object", "[1, 2]".to_string(), "JSON object"),
        ("no-contacts", "{\"mu\": \"1\"}".to_string(), "missing field `contacts`"),
        ("empty-contacts", "{\"mu\": \"1\", \"contacts\": []}".to_string(), "empty"),
        ("no-mu", format!("{{\"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "needs \"mu\""),
        ("zero-normal", format!("{{\"mu\": \"1\", \"contacts\": [{{{p}, \"normal\": [0, 0, 0]}}]}}"), "contacts[0].normal: the zero vector"),
        ("short-point", "{\"mu\": \"1\", \"contacts\": [{\"point\": [\"0\"], \"normal\": [1, 0, 0]}]}".to_string(), "contacts[0].point: invalid length 1"),
        ("both", format!("{{\"mu\": \"1\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0], \"edges\": [[1, 0, 0]]}}]}}"), "exactly one"),
        ("zero-edge", format!("{{\"contacts\": [{{{p}, \"edges\": [[0, 0, 0]]}}]}}"), "zero vector"),
        ("unknown-field", format!("{{\"mu\": \"1\", \"contacts\": [{{{p}, \"normal\": [1, 0, 0], \"force\": 1}}]}}"), "contacts[0].force: unknown field `force`"),
        // Accepted before the contact file was a typed record (issue 12, item 15).
        ("top-level-unknown", format!("{{\"mu\": \"1\", \"colour\": 1, \"contacts\": [{{{p}, \"normal\": [1, 0, 0]}}]}}"), "unknown field `colour`"),
        ("face-no-object", "{\"mu\": \"1\", \"contacts\": [{\"face\": 0, \"a\": \"0\", \"b\": \"0\"}]}".to_string(), "needs \"object\""),
        ("face-out-of-range", format!("{{\"mu\": \"1\", \"object\": {obj:?}, \"contacts\": [{{\"face\": 9, \"a\": \"0\", \"b\": \"0\"}}]}}"), "face 9 does not exist"),
        ("face-outside", format!("{{\"mu\": \"1\", \"object\": {obj:?}, \"contacts\": [{{\"face\": 0, \"a\": \"100\", \"b\": \"100\"}}]}}"), "outside face 0"),
        ("object-missing", "{\"mu\": \"1\", \"object\": \"nowhere.off\", \"contacts\": [{\"face\": 0, \"a\": \"0\", \"b\": \"0\"}]}".to_string(), "nowhere.off"),
    ];
    for (name, text, message) in cases {
        let file = write(&dir, &format!("{name}.json"), &text);
        let o = run(&["fc", path_str(&file)]);
        assert_eq!(code(&o), 2, "{name}: {}{}", stdout(&o), stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(message), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
    let o = run(&["fc", path_str(&dir.join("does-not-exist.json"))]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("cannot read"));
}

const CLAIMS: &str = r#"{
  "tool": "hand-written",
  "mu": "1/2",
  "grasps": [
    {"name": "tetrahedron", "claim": "force-closure", "quality": 0.06,
     "contacts": [
       {"point": ["-1/3", "-1/3", "-1/3"], "normal": ["1", "1", "1"]},
       {"point": ["-1/3", "1/3", "1/3"], "normal": ["1", "-1", "-1"]},
       {"point": ["1/3", "-1/3", "1/3"], "normal": ["-1", "1", "-1"]},
       {"point": ["1/3", "1/3", "-1/3"], "normal": ["-1", "-1", "1"]}]},
    {"name": "antipodal", "claim": "CLAIM",
     "contacts": [
       {"point": ["0", "1/2", "1/2"], "normal": ["1", "0", "0"]},
       {"point": ["1", "1/2", "1/2"], "normal": ["-1", "0", "0"]}]},
    {"name": "one face", "claim": "none", "mu": "1/10",
     "contacts": [
       {"point": ["0", "0", "0"], "normal": ["0", "0", "1"]},
       {"point": ["1", "0", "0"], "normal": ["0", "0", "1"]},
       {"point": ["0", "1", "0"], "edges": [["0", "0", "1"], ["1", "0", "1"], ["0", "1", "1"]]}]}
  ]
}"#;

#[test]
fn oracle_agreement_disagreement_and_the_confusion_table() {
    let dir = scratch("verdict_cli", "oracle");
    // All claims right (antipodal pair: marginal): exit 0.
    let good = write(&dir, "good.json", &CLAIMS.replace("CLAIM", "marginal"));
    let o = run(&["oracle", path_str(&good)]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("3 grasps, 3 agree, 0 disagree"));
    // The antipodal pair claimed force closure: one disagreement, exit 1.
    let bad = write(&dir, "bad.json", &CLAIMS.replace("CLAIM", "force-closure"));
    let o = run(&["oracle", path_str(&bad), "--json"]);
    assert_eq!(code(&o), 1, "{}{}", stdout(&o), stderr(&o));
    let out: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(out["disagreements"], 1);
    assert_eq!(out["confusion"]["force-closure"]["force-closure"], 1);
    assert_eq!(out["confusion"]["force-closure"]["marginal"], 1);
    assert_eq!(out["confusion"]["none"]["none"], 1);
    assert_eq!(out["grasps"][1]["exact"], "marginal");
    assert_eq!(out["grasps"][1]["agree"], false);
    // Two contacts never give force closure, whatever the cones: refuted outright.
    assert_eq!(out["grasps"][1]["cones"], "not-force-closure");
    assert_eq!(out["refuted_for_cones"], 1);
    // The third grasp has an explicit-edges contact: no cone-level verdict.
    assert!(out["grasps"][2]["cones"].is_null());
    // Text output marks the disagreement.
    let o = run(&["oracle", path_str(&bad)]);
    assert!(stdout(&o).contains(
        "claimed force-closure, exact marginal (Coulomb cones: not-force-closure): DISAGREE, refuted"
    ));
}

#[test]
fn oracle_bad_input_is_an_error() {
    let dir = scratch("verdict_cli", "oracle_bad");
    let cases = [
        (
            "unknown-claim",
            CLAIMS.replace("CLAIM", "stable"),
            "grasps[1].claim: claim \"stable\"",
        ),
        (
            "bad-mu",
            CLAIMS
                .replace("CLAIM", "none")
                .replace("\"1/10\"", "\"-1\""),
            "grasps[2].mu: mu is -1",
        ),
        (
            "no-grasps",
            "{\"mu\": \"1\"}".to_string(),
            "missing field `grasps`",
        ),
        ("malformed", "{".to_string(), "malformed JSON"),
    ];
    for (name, text, message) in cases {
        let file = write(&dir, &format!("{name}.json"), &text);
        let o = run(&["oracle", path_str(&file)]);
        assert_eq!(code(&o), 2, "{name}: {}", stdout(&o));
        assert!(stderr(&o).contains(message), "{name}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    let o = run(&["oracle"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("claims file"));
}

/// The committed claims files parse and the oracle decides every grasp (exit 0 or 1, not 2).
#[test]
fn oracle_runs_on_the_committed_claims_files() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/claims");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    assert!(files.len() >= 4);
    for f in files {
        let o = run(&["oracle", path_str(&f), "--json"]);
        assert!(matches!(code(&o), 0 | 1), "{}: {}", f.display(), stderr(&o));
        let out: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert!(out["grasps"].as_array().is_some_and(|g| !g.is_empty()));
    }
}
