//! A plan directory's records are hostile input to `merge` and `plan --resume`: a record
//! edited so that it ranks higher, drops regions or carries unbalanced forces, a database
//! of another object or of another mu, is refused with an error that names what does not
//! match and where (exit 2), through both commands. The records of an untouched directory
//! are still merged and resumed. The octahedron at mu = 1/4 with centred pyramids: 70
//! quadruples, two of which pass P3 with five regions each.

#![cfg(unix)]

mod cli_support;

use certify_grasp::num::Q;
use cli_support::{repo, run_within, scratch};
use serde_json::Value;
use std::path::Path;

const LIMIT: u64 = 600;

fn copy_plan(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).unwrap();
    for name in ["manifest.json", "result.json", "records.sqlite"] {
        std::fs::copy(from.join(name), to.join(name)).unwrap();
    }
}

/// The records of a plan directory, parsed.
fn records(dir: &Path) -> Vec<(i64, Value)> {
    cli_support::record_rows(dir)
        .into_iter()
        .map(|(q, text)| (q, serde_json::from_str(&text).unwrap()))
        .collect()
}

/// Replaces the record of quadruple `q`.
fn store(dir: &Path, q: i64, record: &Value) {
    let conn = rusqlite::Connection::open(dir.join("records.sqlite")).unwrap();
    let changed = conn
        .execute(
            "UPDATE records SET record = ?1 WHERE quadruple = ?2",
            rusqlite::params![record.to_string(), q],
        )
        .unwrap();
    assert_eq!(changed, 1);
}

fn q(v: &Value) -> Q {
    Q::parse(v.as_str().unwrap()).unwrap()
}

/// Every region of the records: (quadruple, pattern position, optimum).
fn regions(dir: &Path) -> Vec<(i64, usize, Q)> {
    let mut found = Vec::new();
    for (quadruple, record) in records(dir) {
        for (k, pattern) in record["patterns"].as_array().unwrap().iter().enumerate() {
            if pattern["outcome"] == "region" {
                found.push((quadruple, k, q(&pattern["optimum"])));
            }
        }
    }
    found
}

/// Edits pattern `k` of quadruple `quadruple`.
fn edit_pattern(dir: &Path, quadruple: i64, k: usize, edit: impl Fn(&mut Value)) {
    let (_, mut record) = records(dir)
        .into_iter()
        .find(|(q, _)| *q == quadruple)
        .unwrap();
    edit(&mut record["patterns"][k]);
    store(dir, quadruple, &record);
}

/// What happened when a tampered directory was merged or resumed, if it was not refused as
/// expected.
fn refused(dir: &Path, args: &[&str], says: &[&str]) -> Option<String> {
    let out = run_within(args, dir, LIMIT);
    let err = &out.stderr;
    if out.code == 2 && says.iter().all(|s| err.contains(s)) {
        return None;
    }
    Some(format!(
        "{args:?}: exit {}, expected 2 with {says:?}\nstderr: {err}\nstdout: {}",
        out.code,
        out.stdout.lines().take(12).collect::<Vec<_>>().join("\n")
    ))
}

#[test]
fn tampered_records_are_refused_by_merge_and_resume() {
    let dir = scratch("tampered", "octahedron");
    std::fs::copy(
        repo("corpus/objects/octahedron.off"),
        dir.join("object.off"),
    )
    .unwrap();
    std::fs::copy(
        repo("corpus/objects/tetrahedron.off"),
        dir.join("tetra.off"),
    )
    .unwrap();
    let plan = |object: &str, out: &str| {
        let args = [
            "plan",
            object,
            "--mu",
            "1/4",
            "--pyramids",
            "full",
            "--out",
            out,
            "--quiet",
        ];
        let o = run_within(&args, &dir, LIMIT);
        assert_eq!(o.code, 0, "{}", o.stderr);
    };
    plan("object.off", "good");
    plan("tetra.off", "tetra");
    let good = dir.join("good");
    let all = regions(&good);
    assert_eq!(all.len(), 10, "the octahedron at mu = 1/4 has 10 regions");
    let best = all.iter().max_by(|a, b| a.2.cmp(&b.2)).unwrap().clone();
    let worst = all.iter().min_by(|a, b| a.2.cmp(&b.2)).unwrap().clone();
    let planned: Vec<i64> = {
        let mut p: Vec<i64> = all.iter().map(|r| r.0).collect();
        p.dedup();
        p
    };
    assert_eq!(planned.len(), 2);

    // Each tampering: its name, how it is made, and what the error must say (besides the
    // database's name, for the record cases).
    type Tamper<'a> = (&'a str, Box<dyn Fn(&Path) + 'a>, Vec<String>);
    let cases: Vec<Tamper> = vec![
        (
            // The worst region's value raised to 100: it would rank first.
            "optimum",
            Box::new(|d: &Path| {
                edit_pattern(d, worst.0, worst.1, |p| p["optimum"] = "100".into());
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", worst.0),
                "optimum 100".into(),
            ],
        ),
        (
            // The best box shrunk to sides of 1e-9, its u and value kept.
            "sliver",
            Box::new(|d: &Path| {
                edit_pattern(d, best.0, best.1, |p| {
                    let lower = p["lower"].clone();
                    let upper: Vec<Value> = lower
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|l| {
                            let end = q(l) + Q::parse("1e-9").unwrap();
                            Value::String(end.to_string())
                        })
                        .collect();
                    p["upper"] = Value::Array(upper);
                });
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", best.0),
                "shortest side".into(),
            ],
        ),
        (
            // A planned quadruple marked as failing P3: its five regions would vanish.
            "p3-fails",
            Box::new(|d: &Path| {
                let record = serde_json::json!({
                    "index": planned[1],
                    "faces": records(d).into_iter().find(|r| r.0 == planned[1]).unwrap().1["faces"],
                    "p3": "fails",
                    "largest_mu": null,
                    "reason": "P3 fails",
                    "patterns": [],
                });
                store(d, planned[1], &record);
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", planned[1]),
                "P3".into(),
            ],
        ),
        (
            // One force of the best region's representative grasp changed.
            "forces",
            Box::new(|d: &Path| {
                edit_pattern(d, best.0, best.1, |p| {
                    let f = q(&p["forces"][0][0]) + Q::one();
                    p["forces"][0][0] = f.to_string().into();
                });
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", best.0),
                "force".into(),
            ],
        ),
        (
            // A region's outcome replaced by an empty P_s, or by a box without positive
            // sides: the region would vanish.
            "empty-polytope",
            Box::new(|d: &Path| {
                edit_pattern(d, best.0, best.1, |p| {
                    *p = serde_json::json!({"signs": p["signs"].clone(), "outcome": "empty-polytope"});
                });
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", best.0),
                "the record says P_s is empty".into(),
            ],
        ),
        (
            "empty-box",
            Box::new(|d: &Path| {
                edit_pattern(d, best.0, best.1, |p| {
                    *p = serde_json::json!({
                        "signs": p["signs"].clone(),
                        "outcome": "empty-box",
                        "facets": p["facets"].clone(),
                        "vertex_rows": p["vertex_rows"].clone(),
                    });
                });
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", best.0),
                "planned again it has a region".into(),
            ],
        ),
        (
            // The best box grown by half about its centre, with its u, v and value made
            // those of the grown box (the forces at the centre stay valid): only the proof
            // writer can tell, and it is an error for an exact run.
            "grown",
            Box::new(|d: &Path| {
                let object =
                    certify_grasp::grasp::faces::load_object(&d.join("../object.off")).unwrap();
                let faces: Vec<usize> = records(d).into_iter().find(|r| r.0 == best.0).unwrap().1
                    ["faces"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|f| f.as_u64().unwrap() as usize)
                    .collect();
                edit_pattern(d, best.0, best.1, |p| {
                    let ends = |key: &str| -> Vec<Q> {
                        p[key].as_array().unwrap().iter().map(q).collect()
                    };
                    let (lower, upper) = (ends("lower"), ends("upper"));
                    let half = Q::new(1, 4).unwrap();
                    let grown = certify_grasp::regions::box_lp::GraspBox {
                        lower: std::array::from_fn(|k| {
                            &lower[k] - &(&(&upper[k] - &lower[k]) * &half)
                        }),
                        upper: std::array::from_fn(|k| {
                            &upper[k] + &(&(&upper[k] - &lower[k]) * &half)
                        }),
                    };
                    let four = std::array::from_fn(|i| &object.faces[faces[i]]);
                    let weights = certify_grasp::regions::box_lp::Weights {
                        wu: Q::new(1, 2).unwrap(),
                        wv: Q::new(1, 2).unwrap(),
                    };
                    let m = certify_grasp::regions::reported::measure(
                        grown.clone(),
                        four,
                        &object.centre_of_mass,
                        &weights,
                    );
                    let text =
                        |v: &[Q]| Value::Array(v.iter().map(|x| x.to_string().into()).collect());
                    p["lower"] = text(&grown.lower);
                    p["upper"] = text(&grown.upper);
                    p["u"] = m.u.to_string().into();
                    p["v"] = m.v.to_string().into();
                    p["optimum"] = m.value.to_string().into();
                    p["lp_optimum"] = m.value.to_string().into();
                });
            }),
            vec![
                "records.sqlite".into(),
                format!("quadruple {}", best.0),
                "the region's box is not certified".into(),
            ],
        ),
        (
            // The tetrahedron's database in the octahedron's directory.
            "foreign-database",
            Box::new(|d: &Path| {
                std::fs::copy(
                    d.parent().unwrap().join("tetra/records.sqlite"),
                    d.join("records.sqlite"),
                )
                .unwrap();
            }),
            vec!["records.sqlite".into(), "object_sha256".into()],
        ),
    ];
    let mut failures = Vec::new();
    for (name, tamper, says) in &cases {
        let says: Vec<&str> = says.iter().map(String::as_str).collect();
        for resume in [false, true] {
            let case = format!("{name}-{resume}");
            let merged = format!("merged-{case}");
            copy_plan(&good, &dir.join(&case));
            tamper(&dir.join(&case));
            let args: Vec<&str> = if resume {
                vec![
                    "plan",
                    "object.off",
                    "--mu",
                    "1/4",
                    "--pyramids",
                    "full",
                    "--out",
                    &case,
                    "--resume",
                    "--quiet",
                ]
            } else {
                vec!["merge", &case, "--out", &merged]
            };
            failures.extend(refused(&dir, &args, &says));
        }
    }
    // The records of mu = 1/4 taken for mu = 1/5: by merge under a manifest that says 1/5,
    // by resume after the manifest was deleted.
    copy_plan(&good, &dir.join("mu-merge"));
    let manifest = dir.join("mu-merge/manifest.json");
    let text = std::fs::read_to_string(&manifest).unwrap();
    std::fs::write(&manifest, text.replace("\"1/4\"", "\"1/5\"")).unwrap();
    failures.extend(refused(
        &dir,
        &["merge", "mu-merge", "--out", "merged-mu"],
        &["records.sqlite", "mu"],
    ));
    copy_plan(&good, &dir.join("mu-resume"));
    std::fs::remove_file(dir.join("mu-resume/manifest.json")).unwrap();
    failures.extend(refused(
        &dir,
        &[
            "plan",
            "object.off",
            "--mu",
            "1/5",
            "--pyramids",
            "full",
            "--out",
            "mu-resume",
            "--resume",
            "--quiet",
        ],
        &["records.sqlite", "mu"],
    ));
    assert!(
        failures.is_empty(),
        "{} tampered directories were not refused:\n{}",
        failures.len(),
        failures.join("\n\n")
    );

    // The untouched directory merges into the same result, and resumes with nothing to do.
    let out = run_within(&["merge", "good", "--out", "merged"], &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert_eq!(
        std::fs::read(dir.join("merged/result.json")).unwrap(),
        std::fs::read(good.join("result.json")).unwrap()
    );
    let args = [
        "plan",
        "object.off",
        "--mu",
        "1/4",
        "--pyramids",
        "full",
        "--out",
        "good",
        "--resume",
        "--quiet",
        "--timings",
    ];
    let out = run_within(&args, &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stderr.contains("0 quadruples computed, 70 resumed"),
        "{}",
        out.stderr
    );
}
