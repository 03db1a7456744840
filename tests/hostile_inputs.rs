//! Hostile inputs to the readers, run as a user would: special files (an endless device, a
//! FIFO that would block), oversized files, tampered plan directories, bad view vectors, a
//! cdd size line declaring 10^10 rows. Every run must end within a time limit with exit
//! code 2 and a message naming the file and the problem.

mod cli_support;

use cli_support::{edit_records, repo, run_within, scratch, Bounded};
use std::path::Path;

/// The time any of these runs may take (each takes well under a second when right).
const LIMIT: u64 = 60;

fn expect_error(out: &Bounded, args: &[&str], says: &[&str]) {
    assert_eq!(out.code, 2, "{args:?}: {}{}", out.stdout, out.stderr);
    assert!(!out.stderr.contains("panicked"), "{args:?}: {}", out.stderr);
    for s in says {
        assert!(
            out.stderr.contains(s),
            "{args:?}: expected '{s}' in {}",
            out.stderr
        );
    }
}

fn copy(from: &str, to: &Path) {
    std::fs::copy(repo(from), to).unwrap();
}

#[cfg(unix)]
#[test]
fn special_files_are_refused_without_reading_them() {
    let dir = scratch("hostile", "special");
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.off")).unwrap();
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.json")).unwrap();
    for name in ["fifo.off", "fifo.ply", "fifo.json", "fifo.ine"] {
        cli_support::mkfifo(&dir.join(name));
    }
    // Files that name the special ones.
    std::fs::write(
        dir.join("contact.json"),
        r#"{"mu": "1/2", "object": "zero.off", "contacts": [{"face": 0, "a": "0", "b": "0"}]}"#,
    )
    .unwrap();
    let claims = std::fs::read_to_string(repo("corpus/claims/regions/true.json"))
        .unwrap()
        .replace("../../objects/tetrahedron.off", "fifo.off");
    assert!(claims.contains("fifo.off"));
    std::fs::write(dir.join("claims.json"), claims).unwrap();
    copy(
        "corpus/objects/tetrahedron.off",
        &dir.join("tetrahedron.off"),
    );
    copy(
        "proofs/tetrahedron-plan-region-1.proof.json",
        &dir.join("proof.json"),
    );
    std::fs::create_dir_all(dir.join("plan/quadruples")).unwrap();
    cli_support::mkfifo(&dir.join("plan/manifest.json"));
    cli_support::mkfifo(&dir.join("plan/result.json"));
    let device = "a device, not a regular file";
    let fifo = "a FIFO (named pipe), not a regular file";
    let cases: &[(&[&str], &[&str])] = &[
        (&["faces", "zero.off"], &["zero.off", device]),
        (&["faces", "fifo.off"], &["fifo.off", fifo]),
        (&["faces", "fifo.ply"], &["fifo.ply", fifo]),
        (&["plan", "zero.off"], &["zero.off", device]),
        (&["plan", "fifo.off"], &["fifo.off", fifo]),
        (
            &["polytope", "fifo.off", "--faces", "0,1,2,3"],
            &["fifo.off", fifo],
        ),
        (&["check", "fifo.json"], &["fifo.json", fifo]),
        (&["check", "zero.json"], &["zero.json", device]),
        (
            &["check", "proof.json", "--object", "fifo.off"],
            &["fifo.off", fifo],
        ),
        (&["fc", "fifo.json"], &["fifo.json", fifo]),
        (&["fc", "contact.json"], &["zero.off", device]),
        (
            &["fc", "contact.json", "--verify", "fifo.json"],
            &["zero.off", device],
        ),
        (&["oracle", "fifo.json"], &["fifo.json", fifo]),
        (&["oracle", "--regions", "fifo.json"], &["fifo.json", fifo]),
        (&["oracle", "--regions", "claims.json"], &["fifo.off", fifo]),
        (
            &["project", "fifo.ine", "--eliminate", "1"],
            &["fifo.ine", fifo],
        ),
        (&["redund", "fifo.ine"], &["fifo.ine", fifo]),
        (&["merge", "plan"], &["manifest.json", fifo]),
        (
            &["render", "plan", "--svg", "x.svg"],
            &["result.json", fifo],
        ),
        (
            &["plan", "tetrahedron.off", "--out", "plan"],
            &["manifest.json", fifo],
        ),
    ];
    for (args, says) in cases {
        let out = run_within(args, &dir, LIMIT);
        expect_error(&out, args, says);
    }
}

#[test]
fn files_beyond_their_cap_are_refused_before_reading() {
    let dir = scratch("hostile", "large");
    // Sparse files one byte past the caps (docs/FORMATS.md), their blocks never written.
    let mesh = "33554433 bytes, more than the limit of 33554432 bytes (32 MiB)";
    let other = "67108865 bytes, more than the limit of 67108864 bytes (64 MiB)";
    for (name, size) in [
        ("big.off", 32 << 20),
        ("big.json", 64 << 20),
        ("big.ine", 64 << 20),
    ] {
        let file = std::fs::File::create(dir.join(name)).unwrap();
        file.set_len(size + 1).unwrap();
    }
    let cases: &[(&[&str], &str, &str)] = &[
        (&["faces", "big.off"], "big.off", mesh),
        (&["check", "big.json"], "big.json", other),
        (&["fc", "big.json"], "big.json", other),
        (
            &["project", "big.ine", "--eliminate", "1"],
            "big.ine",
            other,
        ),
    ];
    for (args, name, says) in cases {
        let out = run_within(args, &dir, LIMIT);
        expect_error(&out, args, &[name, says]);
    }
}

/// Copies a plan directory (manifest, records database, result).
fn copy_plan(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).unwrap();
    for name in ["manifest.json", "result.json", "records.sqlite"] {
        std::fs::copy(from.join(name), to.join(name)).unwrap();
    }
}

fn edit(path: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.contains(from), "{path:?} lacks {from:?}");
    std::fs::write(path, text.replacen(from, to, 1)).unwrap();
}

#[test]
fn merge_and_resume_check_plan_directories_alike() {
    let dir = scratch("hostile", "plan");
    copy("corpus/objects/tetrahedron.off", &dir.join("object.off"));
    let args = [
        "plan",
        "object.off",
        "--mu",
        "1/4",
        "--out",
        "good",
        "--quiet",
    ];
    let out = run_within(&args, &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    // Records changed in the database as a hostile writer could: each SQL edit, and what the
    // error says besides the database's name.
    let faces = |f: &str| {
        format!(
            "UPDATE records SET record = replace(record, '\"faces\":[0,1,2,3]', \
             '\"faces\":{f}') WHERE quadruple = 0"
        )
    };
    let record_cases: Vec<(String, &str)> = vec![
        (
            faces("[0,1,2,9]"),
            "quadruple 0: faces [0, 1, 2, 9] are not four increasing face indices below the \
             face count 4",
        ),
        (
            faces("[0,1,2,2]"),
            "quadruple 0: faces [0, 1, 2, 2] are not four increasing",
        ),
        // P3 holds and no patterns.
        (
            "UPDATE records SET record = json_set(record, '$.patterns', json('[]'))".to_string(),
            "quadruple 0: 0 sign patterns",
        ),
        (
            "UPDATE records SET record = substr(record, 1, 100)".to_string(),
            "quadruple 0: EOF while parsing",
        ),
        (
            "UPDATE records SET quadruple = 3".to_string(),
            "quadruple 3: holds the record of quadruple 0",
        ),
        (
            "PRAGMA application_id = 0".to_string(),
            "not a certify-grasp records database",
        ),
        (
            "ALTER TABLE records RENAME TO other".to_string(),
            "the table 'records' is missing",
        ),
    ];
    for (k, (sql, says)) in record_cases.iter().enumerate() {
        for resume in [false, true] {
            let name = format!("bad-{k}-{resume}");
            copy_plan(&dir.join("good"), &dir.join(&name));
            edit_records(&dir.join(&name), sql);
            let args: Vec<&str> = if resume {
                vec![
                    "plan",
                    "object.off",
                    "--mu",
                    "1/4",
                    "--out",
                    &name,
                    "--resume",
                    "--quiet",
                ]
            } else {
                vec!["merge", &name]
            };
            let out = run_within(&args, &dir, LIMIT);
            expect_error(&out, &args, &["records.sqlite", says]);
        }
    }
    // A database that is not one, a FIFO in its place (refused before SQLite opens it), and
    // none at all (merge needs the records).
    let fifo = "a FIFO (named pipe), not a regular file";
    let replaced: [(&str, &str); 3] = [
        ("text", "records database: file is not a database"),
        ("fifo", fifo),
        ("none", "No such file"),
    ];
    for (what, says) in replaced {
        for resume in [false, true] {
            if what == "none" && resume {
                continue; // resuming with no database is starting afresh
            }
            let name = format!("db-{what}-{resume}");
            copy_plan(&dir.join("good"), &dir.join(&name));
            let db = dir.join(&name).join("records.sqlite");
            std::fs::remove_file(&db).unwrap();
            match what {
                "text" => std::fs::write(&db, "not a database\n".repeat(200)).unwrap(),
                "fifo" => cli_support::mkfifo(&db),
                _ => {}
            }
            let args: Vec<&str> = if resume {
                vec![
                    "plan",
                    "object.off",
                    "--mu",
                    "1/4",
                    "--out",
                    &name,
                    "--resume",
                    "--quiet",
                ]
            } else {
                vec!["merge", &name]
            };
            let out = run_within(&args, &dir, LIMIT);
            expect_error(&out, &args, &["records.sqlite", says]);
        }
    }
    let manifest_cases: &[(&str, &str, &str)] = &[
        (
            "\"version\": 3",
            "\"version\": 4",
            "version 4 of the plan directory layout",
        ),
        (
            "\"version\": 3",
            "\"version\": 1",
            "version 1 of the plan directory layout; this program reads version 3",
        ),
        (
            "\"pyramids\": \"best\"",
            "\"pyramids\": \"auto\"",
            "unknown pyramid mode 'auto'",
        ),
        (
            "\"faces\": 4",
            "\"faces\": 1000000",
            "1 quadruples, but 1000000 faces",
        ),
        (
            "\"quadruples\": 1",
            "\"quadruples\": 1000000000000",
            "1000000000000 quadruples",
        ),
        (
            "\"cone\": 4",
            "\"cone\": 100000",
            "cone = 100000 is not from 3 to 8",
        ),
        // A directory planned with m = 16 (accepted before plan's limit): merge would plan
        // records again at m = 16 (gigabytes), so it is refused up front.
        (
            "\"cone\": 4",
            "\"cone\": 16",
            "cone = 16 is not from 3 to 8, the pyramid sides this version plans",
        ),
    ];
    for (k, (from, to, says)) in manifest_cases.iter().enumerate() {
        let name = format!("manifest-{k}");
        copy_plan(&dir.join("good"), &dir.join(&name));
        edit(&dir.join(&name).join("manifest.json"), from, to);
        let args = ["merge", name.as_str()];
        let out = run_within(&args, &dir, LIMIT);
        expect_error(&out, &args, &["manifest.json", says]);
    }
    // The untouched directory merges, and resumes without planning again.
    let out = run_within(&["merge", "good"], &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let args = [
        "plan",
        "object.off",
        "--mu",
        "1/4",
        "--out",
        "good",
        "--resume",
        "--quiet",
    ];
    let out = run_within(&args, &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
}

#[test]
fn render_refuses_what_it_cannot_draw() {
    let dir = scratch("hostile", "render");
    copy("corpus/objects/tetrahedron.off", &dir.join("object.off"));
    let args = [
        "plan",
        "object.off",
        "--mu",
        "1/4",
        "--out",
        "plan",
        "--quiet",
    ];
    let out = run_within(&args, &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    for (view, says) in [
        ("inf,1,1", "'inf' is not a number"),
        ("1e100000,0,0", "beyond the limit of 10000"),
        ("NaN,0,0", "'NaN' is not a number"),
        ("0,0,0", "is zero"),
        ("0,0", "is not x,y,z"),
    ] {
        let view = format!("--view={view}");
        let args = ["render", "plan", "--svg", "x.svg", &view];
        let out = run_within(&args, &dir, LIMIT);
        expect_error(&out, &args, &["--view", says]);
    }
    // Extreme but valid views draw without NaN.
    for view in ["1e300,0,0", "1e-300,-1e-300,1e-300", "-1,-0.6,-0.45"] {
        let view = format!("--view={view}");
        let args = ["render", "plan", "--svg", "x.svg", &view];
        let out = run_within(&args, &dir, LIMIT);
        assert_eq!(out.code, 0, "{view}: {}", out.stderr);
        let svg = std::fs::read_to_string(dir.join("x.svg")).unwrap();
        assert!(!svg.contains("NaN") && !svg.contains("inf"), "{view}");
    }
    // A result.json whose contact rounds to infinity.
    let result = dir.join("plan/result.json");
    let text = std::fs::read_to_string(&result).unwrap();
    let at = text
        .find("\"contacts\": [\n        [\n          \"")
        .unwrap();
    let start = at + "\"contacts\": [\n        [\n          \"".len();
    let end = start + text[start..].find('"').unwrap();
    std::fs::write(&result, format!("{}1e400{}", &text[..start], &text[end..])).unwrap();
    let args = ["render", "plan", "--svg", "x.svg"];
    let out = run_within(&args, &dir, LIMIT);
    expect_error(&out, &args, &["result.json", "beyond the drawable range"]);
}

#[test]
fn cdd_files_are_checked_against_what_is_there() {
    let dir = scratch("hostile", "ine");
    std::fs::write(
        dir.join("huge.ine"),
        "H-representation\nbegin\n10000000000 3 rational\n1 -1 0\n1 0 -1\nend\n",
    )
    .unwrap();
    std::fs::write(dir.join("empty.ine"), "").unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["project", "huge.ine", "--eliminate", "1"],
            &[
                "huge.ine",
                "line 6",
                "declares m = 10000000000 rows but 2 rows were given",
            ],
        ),
        (&["redund", "huge.ine"], &["huge.ine", "10000000000"]),
        (
            &["redund", "empty.ine"],
            &["empty.ine", "line 1:", "the file is empty"],
        ),
    ];
    for (args, says) in cases {
        let out = run_within(args, &dir, LIMIT);
        expect_error(&out, args, says);
    }
}

#[test]
fn mesh_messages_say_what_is_wrong() {
    let dir = scratch("hostile", "messages");
    let tetra = std::fs::read_to_string(repo("corpus/objects/tetrahedron.off")).unwrap();
    std::fs::write(
        dir.join("exponent.off"),
        tetra.replace("1 1 1", "1e10001 1 1"),
    )
    .unwrap();
    let stl = std::fs::read_to_string(repo("corpus/objects/cube-ascii.stl")).unwrap();
    std::fs::write(dir.join("upper.stl"), stl.to_ascii_uppercase()).unwrap();
    let out = run_within(&["faces", "exponent.off"], &dir, LIMIT);
    expect_error(
        &out,
        &["faces", "exponent.off"],
        &["exponent.off", "line 4", "beyond the limit of 10000"],
    );
    // An upper-case ASCII STL is read as ASCII (it was taken for a binary one).
    let out = run_within(&["faces", "upper.stl"], &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.contains("faces: 6"), "{}", out.stdout);
}

#[test]
fn ply_objects_are_read_by_faces_plan_and_polytope() {
    let dir = scratch("hostile", "ply");
    let faces = |name: &str| {
        let out = run_within(
            &["faces", "--json", &repo(name).to_string_lossy()],
            &dir,
            LIMIT,
        );
        assert_eq!(out.code, 0, "{name}: {}", out.stderr);
        let mut json: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
        json.as_object_mut().unwrap().remove("object");
        json
    };
    assert_eq!(
        faces("corpus/objects/irregular.ply"),
        faces("corpus/objects/irregular.off")
    );
    let polytope = |name: &str| {
        let path = repo(name).to_string_lossy().into_owned();
        let args = ["polytope", &path, "--faces", "0,1,2,3", "--mu", "1/4"];
        let out = run_within(&args, &dir, LIMIT);
        assert_eq!(out.code, 0, "{name}: {}", out.stderr);
        // The comment lines name the file; the rows must be equal.
        out.stdout
            .lines()
            .filter(|l| !l.starts_with('*'))
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    assert_eq!(
        polytope("corpus/objects/tetrahedron-binary.ply"),
        polytope("corpus/objects/tetrahedron.off")
    );
    let path = repo("corpus/objects/tetrahedron-binary.ply");
    let args = [
        "plan",
        path.to_str().unwrap(),
        "--mu",
        "1/4",
        "--json",
        "--quiet",
    ];
    let out = run_within(&args, &dir, LIMIT);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let json: serde_json::Value = serde_json::from_str(&out.stdout).unwrap();
    // The paper's five grasps of the regular tetrahedron (README, tests/plan_tetrahedron.rs).
    assert_eq!(json["regions"].as_array().unwrap().len(), 5);
}
