//! Every row of the README's exit-code table, run: each meaning the table lists for a code
//! is a command here that must exit with it. The table itself is read from the README, and
//! `check`'s codes from docs/PROOF_FORMAT.md, so that a code added to or dropped from a
//! document without a case here fails.

#![cfg(unix)]

mod cli_support;

use cli_support::{bin, mkfifo, repo, run_within, scratch};
use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::Stdio;

const LIMIT: u64 = 300;

/// The codes of the README's table "Exit codes", each row's first cell split at commas.
fn readme_codes() -> Vec<Vec<i32>> {
    let readme = std::fs::read_to_string(repo("README.md")).unwrap();
    let at = readme
        .find("### Exit codes")
        .expect("README: ### Exit codes");
    readme[at..]
        .lines()
        .skip_while(|l| !l.starts_with("| code"))
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|row| {
            row.split('|')
                .nth(1)
                .unwrap()
                .split(',')
                .map(|c| c.trim().parse().unwrap())
                .collect()
        })
        .collect()
}

/// The codes docs/PROOF_FORMAT.md lists for `check` (its list items starting with a code).
fn proof_format_codes() -> Vec<i32> {
    let text = std::fs::read_to_string(repo("docs/PROOF_FORMAT.md")).unwrap();
    let at = text
        .find("## Exit codes of `certify-grasp check`")
        .expect("PROOF_FORMAT.md: exit codes");
    text[at..]
        .lines()
        .skip(1)
        .take_while(|l| !l.starts_with("## "))
        .filter_map(|l| l.strip_prefix("- `"))
        .map(|l| l.split('`').next().unwrap().parse().unwrap())
        .collect()
}

/// Runs every case and collects those whose code differs.
fn expect(dir: &Path, code: i32, cases: &[Vec<String>]) -> Vec<String> {
    let mut wrong = Vec::new();
    for args in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = run_within(&args, dir, LIMIT);
        if out.code != code {
            wrong.push(format!(
                "{args:?}: exit {}, expected {code}\nstdout: {}\nstderr: {}",
                out.code,
                out.stdout.lines().take(6).collect::<Vec<_>>().join("\n"),
                out.stderr.lines().take(6).collect::<Vec<_>>().join("\n")
            ));
        }
    }
    wrong
}

fn words(line: &str) -> Vec<String> {
    line.split(' ').map(String::from).collect()
}

/// A proof of the repository with one top-level field replaced.
fn proof_with(dir: &Path, name: &str, field: &str, value: Value) -> String {
    let text = std::fs::read_to_string(repo("proofs/tetrahedron-small-box.proof.json")).unwrap();
    let mut proof: Value = serde_json::from_str(&text).unwrap();
    assert!(proof.get(field).is_some(), "{field}");
    proof[field] = value;
    // The object is named relative to the proof: keep it reachable from `dir`.
    let object = proof["object"]["path"].as_str().unwrap().to_string();
    let object = repo("proofs").join(object);
    proof["object"]["path"] = object.to_str().unwrap().into();
    let file = dir.join(name);
    std::fs::write(&file, serde_json::to_string_pretty(&proof).unwrap()).unwrap();
    file.to_str().unwrap().to_string()
}

/// A contact file of the corpus with one field replaced.
fn grasp_with(dir: &Path, name: &str, field: &str, value: Value) -> String {
    let text = std::fs::read_to_string(repo("corpus/grasps/tetrahedron-centres.json")).unwrap();
    let mut grasp: Value = serde_json::from_str(&text).unwrap();
    assert!(grasp.get(field).is_some(), "{field}");
    grasp[field] = value;
    let file = dir.join(name);
    std::fs::write(&file, grasp.to_string()).unwrap();
    file.to_str().unwrap().to_string()
}

/// The region claims of the corpus with one field replaced.
fn claims_with(dir: &Path, name: &str, field: &str, value: Value) -> String {
    let text = std::fs::read_to_string(repo("corpus/claims/regions/true.json")).unwrap();
    let mut claims: Value = serde_json::from_str(&text).unwrap();
    assert!(claims.get(field).is_some(), "{field}");
    claims[field] = value;
    claims["object"] = repo("corpus/objects/tetrahedron.off")
        .to_str()
        .unwrap()
        .into();
    let file = dir.join(name);
    std::fs::write(&file, claims.to_string()).unwrap();
    file.to_str().unwrap().to_string()
}

#[test]
fn the_documents_list_the_same_codes() {
    assert_eq!(
        readme_codes(),
        vec![vec![0], vec![1], vec![2], vec![130, 143]]
    );
    assert_eq!(proof_format_codes(), vec![0, 1, 2]);
}

#[test]
fn every_row_of_the_exit_code_table() {
    let dir = scratch("exit_codes", "table");
    let r = |p: &str| repo(p).to_str().unwrap().to_string();
    let tetra = r("corpus/objects/tetrahedron.off");
    let mut wrong = Vec::new();

    // 0: done, certified, verified, the oracle agrees.
    let ok = vec![
        vec!["faces".into(), tetra.clone()],
        words(&format!("plan {tetra} --mu 1/4 --quiet")),
        vec!["fc".into(), r("corpus/grasps/tetrahedron-centres.json")],
        vec!["check".into(), r("proofs/tetrahedron-small-box.proof.json")],
        vec![
            "check".into(),
            r("proofs/grasp-tetrahedron-centres.proof.json"),
        ],
        vec!["oracle".into(), r("corpus/claims/marginal.json")],
        vec![
            "oracle".into(),
            "--regions".into(),
            r("corpus/claims/regions/true.json"),
        ],
        vec!["--help".into()],
        vec!["--version".into()],
        vec!["plan".into(), "--help".into()],
    ];
    wrong.extend(expect(&dir, 0, &ok));

    // 1: refuted. fc marginal or none; check REJECTED (its object file included, and a
    // proof whose mu or m is out of range: a claim that fails, not an unreadable file);
    // oracle disagreements, regions refuted or undecided.
    let mut refuted = vec![
        vec!["fc".into(), r("corpus/grasps/cube-antipodal.json")],
        vec!["fc".into(), r("corpus/grasps/cube-one-face.json")],
        vec![
            "check".into(),
            proof_with(&dir, "mu-0.json", "mu", "0".into()),
        ],
        vec![
            "check".into(),
            proof_with(&dir, "mu-neg.json", "mu", "-1/4".into()),
        ],
        vec!["check".into(), proof_with(&dir, "m-2.json", "m", 2.into())],
        vec![
            "check".into(),
            proof_with(&dir, "m-65.json", "m", 65.into()),
        ],
        vec!["check".into(), r("proofs/rejected/wrong-object-hash.json")],
        vec!["check".into(), r("proofs/rejected/changed-mu.json")],
        vec!["oracle".into(), r("corpus/claims/large.json")],
        vec!["oracle".into(), r("corpus/claims/boundary.json")],
        vec![
            "oracle".into(),
            "--regions".into(),
            r("corpus/claims/regions/too-large.json"),
        ],
        vec![
            "oracle".into(),
            "--regions".into(),
            r("corpus/claims/regions/wrong-face.json"),
        ],
    ];
    // Every rejected proof of the repository.
    for entry in std::fs::read_dir(repo("proofs/rejected")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            refuted.push(vec!["check".into(), path.to_str().unwrap().into()]);
        }
    }
    wrong.extend(expect(&dir, 1, &refuted));

    // 2: bad input or error.
    let missing = dir.join("missing.json").to_str().unwrap().to_string();
    let fifo = dir.join("fifo.json");
    mkfifo(&fifo);
    let fifo = fifo.to_str().unwrap().to_string();
    let big = dir.join("big.json");
    std::fs::File::create(&big)
        .unwrap()
        .set_len((64 << 20) + 1)
        .unwrap();
    let big = big.to_str().unwrap().to_string();
    let big_mesh = dir.join("big.off");
    std::fs::File::create(&big_mesh)
        .unwrap()
        .set_len((32 << 20) + 1)
        .unwrap();
    let big_mesh = big_mesh.to_str().unwrap().to_string();
    let here = dir.to_str().unwrap().to_string();
    let mut bad = vec![
        // unreadable, malformed, not a regular file, over its size cap
        vec!["faces".into(), missing.clone()],
        vec!["check".into(), missing.clone()],
        vec!["fc".into(), missing.clone()],
        vec!["oracle".into(), missing.clone()],
        vec!["faces".into(), r("corpus/broken/malformed.off")],
        vec!["faces".into(), r("corpus/broken/open-mesh.off")],
        vec!["faces".into(), here.clone()],
        vec!["check".into(), here.clone()],
        vec!["check".into(), fifo.clone()],
        vec!["fc".into(), fifo.clone()],
        vec!["check".into(), big.clone()],
        vec!["fc".into(), big.clone()],
        vec!["faces".into(), big_mesh],
        vec!["merge".into(), here.clone()],
        // a bad argument
        vec!["plan".into(), tetra.clone(), "--no-such-option".into()],
        vec!["plan".into()],
        vec!["no-such-command".into()],
        words(&format!("plan {tetra} --mu x")),
        words(&format!("plan {tetra} --shard 3/2")),
        // mu <= 0 and m outside 3..64 (arguments, contact and claims files)
        words(&format!("plan {tetra} --mu 0")),
        words(&format!("plan {tetra} --mu -1/4")),
        words(&format!("plan {tetra} --cone 2")),
        words(&format!("plan {tetra} --cone 65")),
        words(&format!("polytope {tetra} --faces 0,1,2,3 --mu 0")),
        words(&format!(
            "polytope {tetra} --faces 0,1,2,3 --mu 1/4 --cone 65"
        )),
        vec![
            "fc".into(),
            grasp_with(&dir, "g-mu-0.json", "mu", "0".into()),
        ],
        vec![
            "fc".into(),
            grasp_with(&dir, "g-cone-65.json", "cone", 65.into()),
        ],
        vec![
            "fc".into(),
            grasp_with(&dir, "g-cone-2.json", "cone", 2.into()),
        ],
        vec![
            "oracle".into(),
            "--regions".into(),
            claims_with(&dir, "c-mu-0.json", "mu", "0".into()),
        ],
        vec![
            "oracle".into(),
            "--regions".into(),
            claims_with(&dir, "c-m-65.json", "m", 65.into()),
        ],
        // --threads outside 1..256
        words(&format!("plan {tetra} --threads 0")),
        words(&format!("plan {tetra} --threads 257")),
    ];
    // For check: every file of proofs/malformed (not UTF-8, truncated, another format or
    // version, a body that does not fit the format).
    for entry in std::fs::read_dir(repo("proofs/malformed")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "json") {
            bad.push(vec!["check".into(), path.to_str().unwrap().into()]);
        }
    }
    wrong.extend(expect(&dir, 2, &bad));
    assert!(
        wrong.is_empty(),
        "{} commands exit with another code than the table says:\n{}",
        wrong.len(),
        wrong.join("\n\n")
    );
}

/// Runs `plan` on the irregular object (4,845 quadruples, one thread) and sends `signal`
/// once a progress line shows some quadruples done; the exit code.
fn stopped_by(dir: &Path, out: &str, signal: i32) -> (Option<i32>, String) {
    let mut child = bin()
        .args([
            "plan",
            "object.off",
            "--mu",
            "1/4",
            "--threads",
            "1",
            "--pyramids",
            "full",
            "--out",
            out,
        ])
        .current_dir(dir)
        .env("CERTIFY_GRASP_PROGRESS_SECONDS", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stderr = String::new();
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    for line in lines.by_ref() {
        let line = line.unwrap();
        stderr.push_str(&line);
        stderr.push('\n');
        let done = line
            .strip_prefix("plan: ")
            .and_then(|rest| rest.split_once('/'))
            .and_then(|(done, _)| done.parse::<u64>().ok());
        if done.is_some_and(|d| d > 0) {
            // SAFETY: kill has no memory preconditions; the pid is our child's.
            assert_eq!(unsafe { libc::kill(child.id() as libc::pid_t, signal) }, 0);
            break;
        }
    }
    for line in lines {
        stderr.push_str(&line.unwrap());
        stderr.push('\n');
    }
    (child.wait().unwrap().code(), stderr)
}

#[test]
fn plan_stopped_by_sigint_or_sigterm_exits_130_or_143() {
    let dir = scratch("exit_codes", "signals");
    std::fs::copy(repo("corpus/objects/irregular.off"), dir.join("object.off")).unwrap();
    for (signal, code, name) in [
        (libc::SIGINT, 130, "SIGINT"),
        (libc::SIGTERM, 143, "SIGTERM"),
    ] {
        let (got, stderr) = stopped_by(&dir, name, signal);
        assert_eq!(got, Some(code), "{name}: {stderr}");
        assert!(stderr.contains(&format!("stopped by {name}")), "{stderr}");
        let result: Value =
            serde_json::from_slice(&std::fs::read(dir.join(name).join("result.json")).unwrap())
                .unwrap();
        assert_eq!(result["interrupted"], name);
    }
}
