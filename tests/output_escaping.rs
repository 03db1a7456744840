//! Names are printed escaped: every subcommand run with paths (and names in files) holding
//! a newline and an ESC prints no raw control character on stdout or stderr, so a path
//! cannot forge a line of a report (a `mu = 2` line before the real one in `check`'s
//! VERIFIED) or send an escape sequence to the terminal. JSON output is escaped by serde.

#![cfg(unix)]

mod cli_support;

use cli_support::{repo, run_within, scratch, Bounded};
use std::path::Path;

/// A directory name that tries to forge a line and to colour the terminal.
const EVIL: &str = "evil\nmu = 2\x1b[31m\u{202e}";

const LIMIT: u64 = 300;

/// The control and invisible characters the output holds, other than line breaks.
fn raw_controls(text: &str) -> Vec<char> {
    text.chars()
        .filter(|&c| c != '\n' && certify_grasp::io::non_printing(c))
        .collect()
}

/// Runs `args` in `dir` and checks both streams: no raw control character, no line forged
/// by the path, and (when `shows` is set) the escaped name where the path is printed.
fn clean(dir: &Path, args: &[&str], code: i32, shows: bool) -> Bounded {
    let out = run_within(args, dir, LIMIT);
    let what = format!("{args:?}: {}\n{}", out.stdout, out.stderr);
    assert_eq!(out.code, code, "{what}");
    for (name, text) in [("stdout", &out.stdout), ("stderr", &out.stderr)] {
        assert_eq!(raw_controls(text), Vec::<char>::new(), "{name} of {what}");
        assert!(
            !text.lines().any(|l| l.starts_with("mu = 2")),
            "{name} has a forged line: {what}"
        );
    }
    if shows {
        let both = format!("{}{}", out.stdout, out.stderr);
        assert!(
            both.contains("evil\\nmu = 2\\x1b[31m\\u{202e}"),
            "the escaped name: {what}"
        );
    }
    out
}

fn copy(from: &str, to: &Path) {
    std::fs::copy(repo(from), to).unwrap();
}

#[test]
fn every_subcommand_escapes_what_it_prints() {
    let dir = scratch("escaping", "all");
    let evil = dir.join(EVIL);
    std::fs::create_dir_all(&evil).unwrap();
    copy("corpus/objects/tetrahedron.off", &evil.join("object.off"));
    let object = format!("{EVIL}/object.off");
    let missing = format!("{EVIL}/missing.off");

    // faces: the object's path in the text, and in an error.
    clean(&dir, &["faces", &object], 0, true);
    clean(&dir, &["faces", &object, "--json"], 0, false);
    clean(&dir, &["faces", &missing], 2, true);

    // polytope, project, redund: a cdd file with the path in its comment, read back.
    let ine = format!("{EVIL}/P.ine");
    clean(
        &dir,
        &["polytope", &object, "--faces", "0,1,2,3", "--mu", "1/4"],
        0,
        false,
    );
    clean(
        &dir,
        &[
            "polytope", &object, "--faces", "0,1,2,3", "--mu", "1/4", "-o", &ine,
        ],
        0,
        false,
    );
    let written = std::fs::read_to_string(evil.join("P.ine")).unwrap();
    assert!(
        !written.lines().any(|l| l.starts_with("mu = 2")) && raw_controls(&written).is_empty(),
        "{written}"
    );
    clean(&dir, &["project", &ine, "--eliminate", "9,10,11"], 0, false);
    clean(&dir, &["redund", &ine], 0, false);
    clean(&dir, &["project", &missing, "--eliminate", "1"], 2, true);
    clean(&dir, &["redund", &missing], 2, true);

    // fc and oracle: files in the directory, names with control characters.
    std::fs::write(
        evil.join("grasp.json"),
        r#"{"mu": "1/2", "cone": 4, "contacts": [
            {"point": ["-1/3", "-1/3", "-1/3"], "normal": ["1", "1", "1"]},
            {"point": ["-1/3", "1/3", "1/3"], "normal": ["1", "-1", "-1"]},
            {"point": ["1/3", "-1/3", "1/3"], "normal": ["-1", "1", "-1"]},
            {"point": ["1/3", "1/3", "-1/3"], "normal": ["-1", "-1", "1"]}]}"#,
    )
    .unwrap();
    let grasp = format!("{EVIL}/grasp.json");
    clean(&dir, &["fc", &grasp], 0, false);
    clean(&dir, &["fc", &missing], 2, true);
    let certificate = format!("{EVIL}/certificate.json");
    clean(
        &dir,
        &["fc", &grasp, "--certificate", &certificate],
        0,
        false,
    );
    clean(&dir, &["fc", &grasp, "--verify", &certificate], 0, false);
    clean(&dir, &["fc", &grasp, "--verify", &missing], 2, true);
    std::fs::write(
        evil.join("claims.json"),
        r#"{"tool": "t\u001b[2J", "mu": "1/2", "cone": 4, "grasps": [
            {"name": "evil\nmu = 2\u001b[31m\u202e", "claim": "marginal", "contacts": [
            {"point": ["-1/3", "-1/3", "-1/3"], "normal": ["1", "1", "1"]},
            {"point": ["-1/3", "1/3", "1/3"], "normal": ["1", "-1", "-1"]},
            {"point": ["1/3", "-1/3", "1/3"], "normal": ["-1", "1", "-1"]},
            {"point": ["1/3", "1/3", "-1/3"], "normal": ["-1", "-1", "1"]}]}]}"#,
    )
    .unwrap();
    let claims = format!("{EVIL}/claims.json");
    clean(&dir, &["oracle", &claims], 1, true);
    clean(&dir, &["oracle", &claims, "--json"], 1, false);
    // A key with control characters, quoted by the JSON reader's error.
    std::fs::write(evil.join("bad.json"), "{\"\\u001b[31m\\nmu = 2\": 1}").unwrap();
    clean(&dir, &["oracle", &format!("{EVIL}/bad.json")], 2, true);
    clean(&dir, &["fc", &format!("{EVIL}/bad.json")], 2, true);

    // oracle --regions: a claims file naming the object, a region with a hostile name.
    let true_claims = std::fs::read_to_string(repo("corpus/claims/regions/true.json")).unwrap();
    let mut value: serde_json::Value = serde_json::from_str(&true_claims).unwrap();
    value["object"] = "object.off".into();
    value["regions"][0]["name"] = EVIL.into();
    std::fs::write(evil.join("regions.json"), value.to_string()).unwrap();
    let regions = format!("{EVIL}/regions.json");
    let proofs = format!("{EVIL}/proofs");
    clean(
        &dir,
        &["oracle", "--regions", &regions, "--proofs", &proofs],
        0,
        true,
    );
    clean(&dir, &["oracle", "--regions", &regions, "--json"], 0, false);
    clean(&dir, &["oracle", "--regions", &missing], 2, true);

    // plan, merge, render: the object path in the table, the plan directory in messages.
    let out = format!("{EVIL}/plan");
    let plan = clean(
        &dir,
        &["plan", &object, "--mu", "1/4", "--out", &out, "--quiet"],
        0,
        true,
    );
    assert!(plan.stdout.contains("plan of evil\\n"), "{}", plan.stdout);
    clean(&dir, &["plan", &object, "--mu", "1/4"], 0, true);
    clean(
        &dir,
        &["plan", &object, "--mu", "1/4", "--json", "--quiet"],
        0,
        false,
    );
    clean(&dir, &["plan", &missing], 2, true);
    clean(
        &dir,
        &["plan", &object, "--mu", "1/5", "--out", &out, "--quiet"],
        2,
        true,
    );
    clean(&dir, &["merge", &out], 0, true);
    clean(&dir, &["merge", &out, "--json"], 0, false);
    clean(&dir, &["merge", &missing], 2, true);
    let svg = format!("{EVIL}/x.svg");
    clean(&dir, &["render", &out, "--svg", &svg], 0, false);
    clean(
        &dir,
        &["render", &out, "--svg", &svg, "--region", "99"],
        2,
        true,
    );
    clean(&dir, &["render", &missing, "--svg", &svg], 2, true);

    // check: a proof whose object path holds the name (the plan's proofs name the object
    // relative to their directory, here through EVIL), VERIFIED and REJECTED.
    let other = dir.join("elsewhere");
    std::fs::create_dir_all(&other).unwrap();
    let elsewhere = clean(
        &dir,
        &[
            "plan",
            &object,
            "--mu",
            "1/4",
            "--out",
            "elsewhere/plan",
            "--quiet",
        ],
        0,
        true,
    );
    drop(elsewhere);
    let proof = "elsewhere/plan/regions/region-0001.json";
    let verified = clean(&dir, &["check", proof], 0, true);
    assert!(
        verified.stdout.starts_with("VERIFIED\n"),
        "{}",
        verified.stdout
    );
    let text = std::fs::read_to_string(dir.join(proof)).unwrap();
    let rejected = text.replacen("\"mu\": \"1/4\"", "\"mu\": \"1/8\"", 1);
    assert_ne!(rejected, text);
    std::fs::write(
        evil.join("rejected.json"),
        rejected.replace("../../../", "../"),
    )
    .unwrap();
    clean(&dir, &["check", &format!("{EVIL}/rejected.json")], 1, true);
    clean(&dir, &["check", &missing], 2, true);
    std::fs::write(evil.join("not-a-proof.json"), "{\"format\": 1}").unwrap();
    clean(
        &dir,
        &["check", &format!("{EVIL}/not-a-proof.json")],
        2,
        true,
    );

    // Arguments the command line refuses, quoted in clap's message.
    clean(&dir, &["plan", &object, "--cone", EVIL], 2, true);
    clean(&dir, &["faces", &object, EVIL], 2, true);
    clean(&dir, &["plan", &object, "--mu", EVIL], 2, true);
}
