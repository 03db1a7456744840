//! `certify-grasp fc --quality` and `oracle --quality` as a user runs them: the exact
//! epsilon of the corpus grasps, a certificate written, verified and rejected once
//! tampered, and claimed epsilons judged exactly (a claim nudged by 1% is off, a positive
//! claim on a grasp without force closure is caught).

mod cli_support;

use certify_grasp::num::Q;
use cli_support::*;
use serde_json::Value;

fn grasp(name: &str) -> String {
    repo("corpus/grasps")
        .join(name)
        .to_str()
        .unwrap()
        .to_string()
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("quality-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn fc_quality_prints_epsilon_and_its_certificate_verifies_until_tampered() {
    let o = run(&["fc", &grasp("tetrahedron-centres.json"), "--quality", "l1"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("epsilon = "), "{}", stdout(&o));
    // The JSON's epsilon against a float brute force over the wrenches built from the
    // forces, centre and torque scale the JSON reports.
    let o = run(&[
        "fc",
        &grasp("tetrahedron-centres.json"),
        "--quality",
        "l1",
        "--json",
    ]);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let q = &v["quality"];
    let num = |x: &Value| Q::parse(x.as_str().unwrap()).unwrap().to_f64();
    let centre: Vec<f64> = q["centre"].as_array().unwrap().iter().map(num).collect();
    let rho = num(&q["torque_scale"]);
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(grasp("tetrahedron-centres.json")).unwrap())
            .unwrap();
    let mut wrenches = Vec::new();
    for (contact, forces) in file["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .zip(q["forces"].as_array().unwrap())
    {
        let x: Vec<f64> = contact["point"]
            .as_array()
            .unwrap()
            .iter()
            .map(num)
            .collect();
        let r = [x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]];
        for f in forces.as_array().unwrap() {
            let f: Vec<f64> = f.as_array().unwrap().iter().map(num).collect();
            let m = [
                r[1] * f[2] - r[2] * f[1],
                r[2] * f[0] - r[0] * f[2],
                r[0] * f[1] - r[1] * f[0],
            ];
            wrenches.push([f[0], f[1], f[2], m[0] / rho, m[1] / rho, m[2] / rho]);
        }
    }
    let float = certify_grasp::float::quality::epsilon_l1_brute_force(&wrenches);
    let exact = q["epsilon"].as_f64().unwrap();
    assert!((exact - float).abs() <= 1e-9 * float, "{exact} vs {float}");
    let cert = scratch("tetra.quality.json");
    let cert_s = cert.to_str().unwrap();
    let o = run(&[
        "fc",
        &grasp("tetrahedron-centres.json"),
        "--quality",
        "l1",
        "--certificate",
        cert_s,
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let verify = || {
        run(&[
            "fc",
            &grasp("tetrahedron-centres.json"),
            "--quality",
            "l1",
            "--verify",
            cert_s,
        ])
    };
    let o = verify();
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("accepted"));
    // Tampered: one basis dropped, then epsilon^2 changed.
    let text = std::fs::read_to_string(&cert).unwrap();
    let mut record: Value = serde_json::from_str(&text).unwrap();
    let bases = record["certificate"]["bases"].as_array_mut().unwrap();
    bases.pop();
    std::fs::write(&cert, record.to_string()).unwrap();
    let o = verify();
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    assert!(stdout(&o).contains("rejected"), "{}", stdout(&o));
    let mut record: Value = serde_json::from_str(&text).unwrap();
    record["epsilon_squared"] = Value::String("1/10".into());
    std::fs::write(&cert, record.to_string()).unwrap();
    let o = verify();
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    assert!(stdout(&o).contains("not 1/10"), "{}", stdout(&o));
    // A force pushed outside the cone.
    let mut record: Value = serde_json::from_str(&text).unwrap();
    record["forces"][0][0] = serde_json::json!(["1", "0", "0"]);
    std::fs::write(&cert, record.to_string()).unwrap();
    let o = verify();
    assert_eq!(code(&o), 1, "{}", stdout(&o));
    assert!(
        stdout(&o).contains("are not the rational unit forces"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn fc_quality_is_zero_exactly_without_force_closure() {
    let o = run(&[
        "fc",
        &grasp("cube-antipodal.json"),
        "--quality",
        "linf",
        "--json",
    ]);
    assert_eq!(code(&o), 1);
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["quality"]["epsilon_squared"], "0");
    assert_eq!(v["quality"]["certificate"]["kind"], "zero");
}

#[test]
fn oracle_quality_judges_claimed_epsilons_exactly() {
    let claims = repo("corpus/claims/quality/graspit.json");
    let o = run(&["oracle", "--quality", claims.to_str().unwrap(), "--json"]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["wrong"], 0);
    assert_eq!(v["grasps"][2]["force_closure"], false);
    // Nudge the first claim by 1 % and claim a positive epsilon for the third.
    let mut record: Value =
        serde_json::from_str(&std::fs::read_to_string(&claims).unwrap()).unwrap();
    let first: f64 = record["grasps"][0]["epsilon"]
        .as_str()
        .unwrap()
        .parse()
        .unwrap();
    record["grasps"][0]["epsilon"] = Value::String(format!("{}", first * 1.01));
    record["grasps"][2]["epsilon"] = Value::String("1e-12".into());
    let tampered = scratch("claims.json");
    std::fs::write(&tampered, record.to_string()).unwrap();
    // The contacts carry explicit edges, so the file needs no base directory.
    let o = run(&["oracle", "--quality", tampered.to_str().unwrap(), "--json"]);
    assert_eq!(code(&o), 1, "{}{}", stdout(&o), stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["grasps"][0]["status"], "off");
    assert_eq!(v["grasps"][1]["status"], "agrees");
    assert_eq!(v["grasps"][2]["status"], "positive-without-force-closure");
    assert_eq!(v["wrong"], 2);
}

#[test]
fn plan_quality_writes_each_regions_epsilon_and_bound() {
    let tetra = repo("corpus/objects/tetrahedron.off");
    let tetra = tetra.to_str().unwrap();
    // At mu = 1/2 (the default) most of the five regions have a positive bound; at
    // mu = 1/4 the maximal regions reach grasps of epsilon about 0 (README, "Quality").
    let o = run(&[
        "plan",
        tetra,
        "--quality",
        "l1",
        "--rank",
        "quality",
        "--json",
        "--quiet",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let regions = v["regions"].as_array().unwrap();
    assert_eq!(regions.len(), 5);
    let mut previous: Option<Q> = None;
    for r in regions {
        let q = &r["quality"];
        assert_eq!(q["metric"], "l1");
        assert!(q["error"].is_null(), "{q}");
        let e: f64 = q["representative_epsilon"]
            .as_str()
            .unwrap()
            .parse()
            .unwrap();
        assert!(e > 0.0, "{q}");
        // The bound is at most the representative's epsilon and at least that epsilon minus
        // the reach (up to the roots' precision, 1/10^6 relative), and ranked first to last.
        let bound = Q::parse(q["lower_bound"].as_str().unwrap()).unwrap();
        let e2 = Q::parse(q["representative_epsilon_squared"].as_str().unwrap()).unwrap();
        let reach = Q::parse(q["reach"].as_str().unwrap()).unwrap();
        assert!(&bound * &bound <= e2, "{q}");
        assert!(!bound.is_negative());
        let sum = &bound + &reach;
        let slack = Q::one() + Q::from_int(1) / Q::from_int(100_000);
        assert!(&sum * &sum * slack >= e2, "{q}");
        assert!(previous.as_ref().is_none_or(|p| p >= &bound), "{q}");
        previous = Some(bound);
    }
    let first = &regions[0]["quality"]["lower_bound"];
    let first = Q::parse(first.as_str().unwrap()).unwrap();
    assert!(first.is_positive(), "no region has a positive bound");
    // The table shows each region's quality.
    let o = run(&["plan", tetra, "--quality", "l1", "--rank", "quality"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let table = stdout(&o);
    let lines: Vec<&str> = table
        .lines()
        .filter(|l| l.contains("quality (l1): epsilon"))
        .collect();
    assert_eq!(lines.len(), 5, "{}", stdout(&o));
    assert!(lines[0].contains("at least"), "{}", lines[0]);
    let o = run(&["plan", tetra, "--mu", "1/4", "--rank", "quality"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("give --quality"), "{}", stderr(&o));
    let o = run(&[
        "plan",
        tetra,
        "--mu",
        "1/4",
        "--quality",
        "l1",
        "--rank",
        "quality",
        "--top",
        "2",
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("best-first"), "{}", stderr(&o));
}

/// The proof of a region whose quality bound is positive, from a plan at the default mu.
fn proof_with_quality(dir: &std::path::Path) -> (std::path::PathBuf, Value, Q) {
    let tetra = repo("corpus/objects/tetrahedron.off");
    let _ = std::fs::remove_dir_all(dir);
    let o = run(&[
        "plan",
        tetra.to_str().unwrap(),
        "--quality",
        "l1",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let result: Value =
        serde_json::from_slice(&std::fs::read(dir.join("result.json")).unwrap()).unwrap();
    let region = result["regions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| Q::parse(r["quality"]["lower_bound"].as_str().unwrap()).unwrap() > Q::zero())
        .expect("a region with a positive bound");
    let path = dir.join(region["proof"].as_str().unwrap());
    let proof: Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let bound = Q::parse(region["quality"]["lower_bound"].as_str().unwrap()).unwrap();
    (path, proof, bound)
}

#[test]
fn a_regions_quality_bound_is_in_its_proof_and_check_verifies_it_until_tampered() {
    let dir = scratch("plan-quality");
    let (path, proof, bound) = proof_with_quality(&dir);
    let quality = &proof["regions"][0]["quality"];
    assert_eq!(quality["lower_bound"].as_str().unwrap(), bound.to_string());
    let o = run(&["check", path.to_str().unwrap()]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains(&format!("quality (l1): epsilon >= {bound}")),
        "{}",
        stdout(&o)
    );
    let tampered = path.with_file_name("tampered.json");
    let rejects = |change: &dyn Fn(&mut Value), why: &str| {
        let mut p = proof.clone();
        change(&mut p["regions"][0]["quality"]);
        std::fs::write(&tampered, serde_json::to_vec(&p).unwrap()).unwrap();
        let o = run(&["check", tampered.to_str().unwrap()]);
        assert_eq!(code(&o), 1, "{why}: {}", stdout(&o));
        assert!(
            stdout(&o).contains(why) || stderr(&o).contains(why),
            "{why}: {} {}",
            stdout(&o),
            stderr(&o)
        );
    };
    let doubled = (&bound * &Q::from_int(2)).to_string();
    rejects(
        &|q| q["lower_bound"] = Value::from(doubled.clone()),
        "above the facet bound",
    );
    rejects(&|q| q["lower_bound"] = Value::from("-1/2"), "not positive");
    rejects(&|q| q["lower_bound"] = Value::from("0"), "not positive");
    let f = quality["forces"][0][0].clone();
    let scaled: Vec<Value> = f
        .as_array()
        .unwrap()
        .iter()
        .map(|x| Value::from((Q::parse(x.as_str().unwrap()).unwrap() * Q::from_int(2)).to_string()))
        .collect();
    rejects(
        &|q| q["forces"][0][0] = Value::from(scaled.clone()),
        "not a unit vector",
    );
    let negated: Vec<Value> = f
        .as_array()
        .unwrap()
        .iter()
        .map(|x| Value::from((-Q::parse(x.as_str().unwrap()).unwrap()).to_string()))
        .collect();
    rejects(
        &|q| q["forces"][0][0] = Value::from(negated.clone()),
        "does not point into",
    );
    rejects(
        &|q| {
            q["bases"].as_array_mut().unwrap().pop();
        },
        "quality",
    );
    let long = format!("1/{}", "7".repeat(200));
    rejects(&|q| q["torque_scale"] = Value::from(long.clone()), "bits");
    rejects(&|q| q["torque_scale"] = Value::from("0"), "not positive");
    let _ = std::fs::remove_dir_all(&dir);
}
