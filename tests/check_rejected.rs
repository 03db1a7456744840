//! The adversarial proofs in `proofs/rejected/`: one per mutation class, each derived from
//! a golden proof (the tetrahedron box, or a single-grasp verdict) by a mutation written here, with the checker's expected message (a
//! substring, predicted from the mutation) in `NAME.expected`. The files are regenerated and
//! compared byte for byte (CERTIFY_GRASP_REGENERATE=1 rewrites them), and each must be
//! rejected with its expected message.

mod proof_support;

use certify_grasp::check::{check_file, CheckError};
use certify_grasp::num::Q;
use proof_support::*;
use serde_json::{json, Value};

fn rat(v: &Value) -> Q {
    v.as_str().unwrap().parse().unwrap()
}

fn text(q: &Q) -> Value {
    Value::String(q.to_string())
}

/// (name, expected message, mutated file bytes).
fn cases() -> Vec<(&'static str, String, Vec<u8>)> {
    let golden_bytes = std::fs::read(repo(GOLDEN)).unwrap();
    let golden: Value = serde_json::from_slice(&golden_bytes).unwrap();
    let mut base = golden.clone();
    // The rejected files live one directory deeper.
    base["object"]["path"] = json!("../../corpus/objects/tetrahedron.off");
    let mutate = |f: &dyn Fn(&mut Value)| {
        let mut v = base.clone();
        f(&mut v);
        certify_grasp::proof::layout::to_vec(&v).unwrap()
    };
    let mut out = Vec::new();

    // A corner moved off its face's plane (every normal has no zero coordinate).
    out.push((
        "changed-coordinate",
        "face 0: corner 1 is off the face's plane".to_string(),
        mutate(&|v| {
            let c = &mut v["faces"][0]["corners"][1][0];
            *c = text(&(rat(c) + Q::new(1, 3).unwrap()));
        }),
    ));
    // mu halved: the inscribed pyramid for 1/4 sticks out of the cone of 1/8.
    out.push((
        "changed-mu",
        "face 0, pyramid: edge 0".to_string(),
        mutate(&|v| v["mu"] = json!("1/8")),
    ));
    // Contacts 0 and 1 swap faces: the recorded forces no longer point at the focus.
    out.push((
        "swapped-faces",
        "region 0, vertex 0: force 0".to_string(),
        mutate(&|v| v["regions"][0]["faces"] = json!([1, 0, 2, 3])),
    ));
    // The focus point moved far outside the object, outside contact 0's cone.
    out.push((
        "focus-outside-cone",
        "region 0, vertex 5: focus point (5, 0, 0) is outside the signed cone of contact"
            .to_string(),
        mutate(&|v| v["regions"][0]["vertices"][5]["focus"] = json!(["5", "0", "0"])),
    ));
    // Force 0 doubled: still along its line, but the forces no longer cancel.
    out.push((
        "forces-not-zero",
        "region 0, vertex 7: force sum is".to_string(),
        mutate(&|v| {
            let f = &mut v["regions"][0]["vertices"][7]["forces"][0];
            for k in 0..3 {
                let x = rat(&f[k]) * Q::from_int(2);
                f[k] = text(&x);
            }
        }),
    ));
    // Pyramid edge 0 of face 2 replaced by N + u: tangential part |u| = 2 sqrt 2, normal
    // part |N| = sqrt 3, far outside the cone of 1/4.
    out.push((
        "pyramid-edge-outside-cone",
        "face 2, pyramid: edge 0".to_string(),
        mutate(&|v| {
            let face = v["faces"][2].clone();
            let e: Vec<Value> = (0..3)
                .map(|k| text(&(rat(&face["normal"][k]) + rat(&face["u"][k]))))
                .collect();
            v["faces"][2]["pyramid"][0] = Value::Array(e);
        }),
    ));
    // One hex digit of the object's hash changed.
    out.push((
        "wrong-object-hash",
        "object: SHA-256 of the object file is".to_string(),
        mutate(&|v| {
            let h = v["object"]["sha256"].as_str().unwrap().to_string();
            let last = if h.ends_with('0') { "1" } else { "0" };
            v["object"]["sha256"] = json!(format!("{}{last}", &h[..h.len() - 1]));
        }),
    ));
    // a_0+ grown by 1/10 with the certificates unchanged: at vertex 1 (the first with
    // a_0+) the contact moves about 0.28 away, so the focus (0, 0, 0) leaves its cone.
    out.push((
        "box-larger-than-certified",
        "region 0, vertex 1: focus point (0, 0, 0) is outside the signed cone of contact 0"
            .to_string(),
        mutate(&|v| {
            let a = &mut v["regions"][0]["box"][0]["a"][1];
            *a = text(&(rat(a) + Q::new(1, 10).unwrap()));
        }),
    ));
    // The golden file cut in half.
    let mut truncated = certify_grasp::proof::layout::to_vec(&base).unwrap();
    truncated.truncate(truncated.len() / 2);
    out.push((
        "truncated",
        "not a complete JSON document".to_string(),
        truncated,
    ));
    out.push((
        "unknown-version",
        "unknown version 2".to_string(),
        mutate(&|v| v["version"] = json!(2)),
    ));
    out.extend(verdict_cases());
    out
}

/// Mutations of the golden single-grasp verdict proofs (`proofs/grasp-NAME.proof.json`).
fn verdict_cases() -> Vec<(&'static str, String, Vec<u8>)> {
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
    vec![
        // A force-closure certificate whose claim sentence says something else.
        (
            "verdict-claim-mismatch",
            "claim 'the grasp is not in equilibrium' does not match verdict 'force-closure'"
                .to_string(),
            mutate("tetrahedron-centres", &|v| {
                v["claim"] = json!("the grasp is not in equilibrium")
            }),
        ),
        // One positive multiplier doubled: the combination moves by a non-zero wrench.
        (
            "verdict-multiplier-doubled",
            "the positive combination of the wrenches is not 0".to_string(),
            mutate("tetrahedron-centres", &|v| {
                let m = &mut v["certificate"]["multipliers"][0];
                *m = text(&(rat(m) * Q::from_int(2)));
            }),
        ),
        // The Gordan wrench negated. Wrench 0 is the edge (0, 4999/10000, 1) at
        // (1/4, 1/4, 0): force z 1, moment x 1/4, so h . w = -(1/80000 + 1/80000).
        (
            "verdict-separator-negated",
            "separating wrench has h . w = -1/40000 at primitive wrench 0".to_string(),
            mutate("cube-one-face", &|v| {
                for h in v["certificate"]["separator"].as_array_mut().unwrap() {
                    *h = text(&-rat(h));
                }
            }),
        ),
    ]
}

#[test]
fn adversarial_proofs_are_reproduced_and_rejected_with_their_message() {
    let dir = repo("proofs/rejected");
    let regenerate = std::env::var_os("CERTIFY_GRASP_REGENERATE").is_some();
    let cases = cases();
    assert_eq!(cases.len(), 13);
    for (name, expected, bytes) in cases {
        let path = dir.join(format!("{name}.json"));
        let expected_path = dir.join(format!("{name}.expected"));
        if regenerate {
            std::fs::write(&path, &bytes).unwrap();
            std::fs::write(&expected_path, format!("{expected}\n")).unwrap();
        }
        assert!(
            std::fs::read(&path).unwrap() == bytes,
            "{name}.json is stale"
        );
        let recorded = std::fs::read_to_string(&expected_path).unwrap();
        assert_eq!(recorded.trim_end(), expected, "{name}.expected is stale");
        match check_file(&path, None) {
            Err(CheckError::Rejected(failure)) => {
                let message = failure.to_string();
                assert!(
                    message.contains(&expected),
                    "{name}: got '{message}', expected '{expected}'"
                );
            }
            other => panic!("{name}: not rejected: {other:?}"),
        }
    }
}

#[test]
fn every_committed_adversarial_proof_has_an_expected_message_and_is_rejected() {
    if std::env::var_os("CERTIFY_GRASP_REGENERATE").is_some() {
        return; // the other test is rewriting the files
    }
    let mut count = 0;
    for entry in std::fs::read_dir(repo("proofs/rejected")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            let expected = std::fs::read_to_string(path.with_extension("expected")).unwrap();
            match check_file(&path, None) {
                Err(CheckError::Rejected(failure)) => {
                    assert!(
                        failure.to_string().contains(expected.trim_end()),
                        "{}: {failure}",
                        path.display()
                    );
                }
                other => panic!("{}: not rejected: {other:?}", path.display()),
            }
            count += 1;
        }
    }
    assert_eq!(count, 13);
}
