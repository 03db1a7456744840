//! What a new user sees after a command that worked or was refused: one line saying what
//! was written and the next command (`polytope -o`, `project -o`, `redund -o`,
//! `render --svg`, `plan --out`, `merge --out`), and errors that say what to do (`--out` on
//! a file, `merge` into one of its inputs, `check` of a proof whose object moved). The next
//! commands printed are run as printed. Also: `render --view` takes negative numbers, and
//! `faces` shows a long centre of mass in decimals, exact in `--json`.

mod cli_support;

use certify_grasp::num::Q;
use cli_support::*;
use std::path::Path;
use std::process::Output;

fn run_in(args: &[&str], dir: &Path) -> Output {
    bin().args(args).current_dir(dir).output().unwrap()
}

/// Copies the corpus tetrahedron into `dir` as `tetrahedron.off`.
fn tetrahedron_in(dir: &Path) {
    std::fs::copy(
        repo("corpus/objects/tetrahedron.off"),
        dir.join("tetrahedron.off"),
    )
    .unwrap();
}

/// The command a message names after `prefix` (up to the end of its line), as words.
fn command_after(message: &str, prefix: &str) -> Vec<String> {
    let at = message
        .find(prefix)
        .unwrap_or_else(|| panic!("no '{prefix}' in: {message}"));
    message[at + prefix.len()..]
        .lines()
        .next()
        .unwrap()
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

/// Runs a printed `certify-grasp ...` command (without its program name) in `dir`.
fn run_printed(words: &[String], dir: &Path) -> Output {
    let args: Vec<&str> = words.iter().map(String::as_str).collect();
    run_in(&args, dir)
}

#[test]
fn polytope_project_and_redund_say_what_they_wrote_and_what_comes_next() {
    let dir = scratch("newcomer", "polytope");
    tetrahedron_in(&dir);
    let o = run_in(
        &[
            "polytope",
            "tetrahedron.off",
            "--faces",
            "0,1,2,3",
            "--mu",
            "1/4",
            "-o",
            "p.ine",
        ],
        &dir,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).is_empty(), "the polytope went to the file");
    let said = stderr(&o);
    assert!(said.starts_with("wrote P_s in R^11 ("), "{said}");
    assert!(said.contains("to p.ine"), "{said}");
    // The next command, run as printed, projects it.
    let next = command_after(&said, "certify-grasp ");
    assert_eq!(next[..2], ["project", "p.ine"]);
    let mut words = next.clone();
    words.extend(["-o".to_string(), "g.ine".to_string()]);
    let o = run_printed(&words, &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let said = stderr(&o);
    assert!(
        said.starts_with("wrote the projection onto 8 variables ("),
        "{said}"
    );
    assert!(said.contains("to g.ine"), "{said}");
    let written = std::fs::read_to_string(dir.join("g.ine")).unwrap();
    assert!(written.contains("begin"), "{written}");
    let o = run_in(&["redund", "g.ine", "-o", "r.ine"], &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let said = stderr(&o);
    assert!(
        said.starts_with("wrote the minimal H-representation ("),
        "{said}"
    );
    // Without -o the data goes to stdout and nothing else is said.
    let o = run_in(&["redund", "g.ine"], &dir);
    assert_eq!(code(&o), 0);
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
    assert!(stdout(&o).contains("begin"));
}

#[test]
fn plan_and_merge_name_their_proofs_and_the_check_that_verifies_one() {
    let dir = scratch("newcomer", "plan");
    tetrahedron_in(&dir);
    let o = run_in(
        &[
            "plan",
            "tetrahedron.off",
            "--mu",
            "1/4",
            "--quiet",
            "--out",
            "plan-out",
        ],
        &dir,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let said = stderr(&o);
    assert!(
        said.contains("wrote 5 region proofs to plan-out/regions"),
        "{said}"
    );
    let next = command_after(&said, "check the best: certify-grasp ");
    assert_eq!(next, ["check", "plan-out/regions/region-0001.json"]);
    let o = run_printed(&next, &dir);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).starts_with("VERIFIED"), "{}", stdout(&o));
    // merge --out says the same of its directory.
    let o = run_in(&["merge", "plan-out", "--out", "merged"], &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let next = command_after(&stderr(&o), "check the best: certify-grasp ");
    assert_eq!(next, ["check", "merged/regions/region-0001.json"]);
    assert_eq!(code(&run_printed(&next, &dir)), 0);
    // Merging into one of the inputs is refused, under any spelling of its path, and the
    // input is left as it was.
    let before = std::fs::read(dir.join("plan-out/result.json")).unwrap();
    for out in ["plan-out", "./plan-out", "plan-out/"] {
        let o = run_in(&["merge", "plan-out", "merged", "--out", out], &dir);
        assert_eq!(code(&o), 2, "{out}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("is in the input directory plan-out"),
            "{out}: {}",
            stderr(&o)
        );
    }
    assert_eq!(
        std::fs::read(dir.join("plan-out/result.json")).unwrap(),
        before
    );
}

#[test]
fn out_naming_a_file_says_a_directory_is_needed() {
    let dir = scratch("newcomer", "out-file");
    tetrahedron_in(&dir);
    std::fs::write(dir.join("taken"), "a file").unwrap();
    for out in ["taken", "/dev/null"] {
        let o = run_in(&["plan", "tetrahedron.off", "--quiet", "--out", out], &dir);
        assert_eq!(code(&o), 2, "{out}: {}", stderr(&o));
        let said = stderr(&o);
        assert!(
            said.contains(&format!("{out}: exists and is not a directory")),
            "{said}"
        );
        assert!(!said.contains("os error"), "{said}");
    }
    assert_eq!(std::fs::read(dir.join("taken")).unwrap(), b"a file");
}

#[test]
fn check_of_a_proof_whose_object_moved_suggests_object() {
    let dir = scratch("newcomer", "moved");
    tetrahedron_in(&dir);
    let o = run_in(
        &[
            "plan",
            "tetrahedron.off",
            "--mu",
            "1/4",
            "--top",
            "1",
            "--quiet",
            "--out",
            "p",
        ],
        &dir,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    std::fs::rename(dir.join("tetrahedron.off"), dir.join("moved.off")).unwrap();
    let proof = "p/regions/region-0001.json";
    let o = run_in(&["check", proof], &dir);
    assert_eq!(code(&o), 2, "{}{}", stdout(&o), stderr(&o));
    let said = stderr(&o);
    assert!(said.contains("cannot read"), "{said}");
    assert!(said.contains("--object"), "{said}");
    assert!(said.contains("'../../tetrahedron.off'"), "{said}");
    let o = run_in(&["check", proof, "--object", "moved.off"], &dir);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
}

#[test]
fn render_says_what_it_drew_and_takes_negative_view_numbers() {
    let dir = scratch("newcomer", "render");
    tetrahedron_in(&dir);
    let o = run_in(
        &[
            "plan",
            "tetrahedron.off",
            "--mu",
            "1/4",
            "--quiet",
            "--out",
            "p",
        ],
        &dir,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    for view in [None, Some("-1,0,0"), Some("-1,-2,-3")] {
        let mut args = vec!["render", "p", "--svg", "r.svg"];
        if let Some(v) = view {
            args.extend(["--view", v]);
        }
        let o = run_in(&args, &dir);
        assert_eq!(code(&o), 0, "{view:?}: {}", stderr(&o));
        assert!(
            stderr(&o).starts_with("wrote region 1 of 5 (faces "),
            "{}",
            stderr(&o)
        );
        assert!(stderr(&o).contains("to r.svg"), "{}", stderr(&o));
        let svg = std::fs::read_to_string(dir.join("r.svg")).unwrap();
        assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{svg}");
    }
}

#[test]
fn faces_shows_a_long_centre_of_mass_in_decimals_and_exact_in_json() {
    let object = repo("corpus/objects/irregular.off");
    let path = object.to_str().unwrap();
    let text = stdout(&run(&["faces", path]));
    let line = text
        .lines()
        .find(|l| l.starts_with("centre of mass: "))
        .unwrap();
    let json: serde_json::Value = serde_json::from_str(&stdout(&run(&["faces", "--json", path])))
        .expect("faces --json is JSON");
    let exact: Vec<Q> = json["centre_of_mass"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| Q::parse(c.as_str().unwrap()).unwrap())
        .collect();
    // The object is one whose centre has long fractions (else this test tests nothing).
    assert!(exact.iter().any(|c| c.to_string().len() > 10), "{exact:?}");
    assert!(line.ends_with(" (rounded; exact in --json)"), "{line}");
    let inside = &line["centre of mass: (".len()..line.find(')').unwrap()];
    let shown: Vec<&str> = inside.split(", ").collect();
    assert_eq!(shown.len(), 3, "{line}");
    for (s, c) in shown.iter().zip(&exact) {
        assert!(s.len() <= 12, "{s} is not short");
        // Six significant digits: within a relative 10^-5 of the exact value.
        let error = (Q::parse(s).unwrap() - c.clone()).abs();
        assert!(
            error * Q::from_int(100_000) <= c.abs(),
            "{s} is not {c} rounded"
        );
    }
}

#[test]
fn a_friction_coefficient_of_thousands_of_digits_is_refused_at_once() {
    let dir = scratch("newcomer", "mu-digits");
    let object = repo("corpus/objects/tetrahedron.off");
    let object = object.to_str().unwrap();
    for mu in [
        "1e10000",
        "1e-10000",
        "1/12345678901234567890123456789012345678901",
    ] {
        for args in [
            vec!["plan", object, "--quiet", "--mu", mu],
            vec!["polytope", object, "--faces", "0,1,2,3", "--mu", mu],
        ] {
            let o = run_within(&args, &dir, 20);
            assert_eq!(o.code, 2, "{mu}: {}", o.stderr);
            assert!(o.stderr.contains("--mu: mu = "), "{}", o.stderr);
            assert!(o.stderr.contains("at most 40 each"), "{}", o.stderr);
            assert!(o.stderr.len() < 400, "the message is short: {}", o.stderr);
        }
    }
    // Forty digits are accepted, as is a double read exactly.
    let forty = format!("1/{}", "3".repeat(40));
    let o = run_within(
        &["polytope", object, "--faces", "0,1,2,3", "--mu", &forty],
        &dir,
        20,
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
}

#[test]
fn projections_onto_few_variables_end_or_are_refused_with_the_method_to_use() {
    let dir = scratch("newcomer", "project-bounds");
    let object = repo("corpus/objects/tetrahedron.off");
    let o = run_within(
        &[
            "polytope",
            object.to_str().unwrap(),
            "--faces",
            "0,1,2,3",
            "--mu",
            "1/4",
            "-o",
            "p.ine",
        ],
        &dir,
        20,
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    // Every column: the 0-D answer (P_s has a point), by every method, at once.
    for method in ["tuple", "fm", "contour"] {
        let o = run_within(
            &[
                "project",
                "p.ine",
                "--eliminate",
                "1,2,3,4,5,6,7,8,9,10,11",
                "--method",
                method,
            ],
            &dir,
            20,
        );
        assert_eq!(o.code, 0, "{method}: {}", o.stderr);
        assert!(
            o.stdout.contains("begin\n0 1 rational\nend")
                || o.stdout.contains("begin\n0 1 integer\nend"),
            "{method}: {}",
            o.stdout
        );
    }
    // Eight columns by tuples: 11.7 million tuples, refused before starting, naming fm,
    // which answers.
    let o = run_within(
        &["project", "p.ine", "--eliminate", "1,2,3,4,5,6,7,8"],
        &dir,
        20,
    );
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(
        o.stderr.contains("the tuple method would examine"),
        "{}",
        o.stderr
    );
    assert!(o.stderr.contains("--method fm"), "{}", o.stderr);
    let o = run_within(
        &[
            "project",
            "p.ine",
            "--eliminate",
            "1,2,3,4,5,6,7,8",
            "--method",
            "fm",
        ],
        &dir,
        20,
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stdout.contains("begin"), "{}", o.stdout);
    // Onto the grasp space by Fourier-Motzkin, alone or in a plan: the second step has
    // hundreds of candidate rows and the third thousands (35 s of LPs per sign pattern), so
    // both are refused at once, naming the tuple method.
    let object = object.to_str().unwrap();
    for args in [
        &[
            "project",
            "p.ine",
            "--eliminate",
            "9,10,11",
            "--method",
            "fm",
        ][..],
        &["plan", object, "--mu", "1/4", "--method", "fm"][..],
    ] {
        assert_fourier_motzkin_refused(&run_within(args, &dir, 20));
    }
}

/// A refusal of a Fourier-Motzkin step: exit 2, and a message that names the step, a
/// candidate count above the stated limit, and the tuple method.
fn assert_fourier_motzkin_refused(o: &Bounded) {
    assert_eq!(o.code, 2, "{}", o.stderr);
    let count: usize = o
        .stderr
        .split("would give ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no candidate count: {}", o.stderr));
    assert!(count > 600, "{}", o.stderr);
    assert!(
        o.stderr.contains("Fourier-Motzkin step 2")
            && o.stderr.contains("at most 600 are taken")
            && o.stderr.contains("--method tuple"),
        "{}",
        o.stderr
    );
}

/// The corpus tetrahedron with every coordinate times `scale` (written out exactly).
fn scaled_tetrahedron(dir: &Path, name: &str, scale: &str) -> String {
    let text = std::fs::read_to_string(repo("corpus/objects/tetrahedron.off")).unwrap();
    let factor = Q::parse(scale).unwrap();
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if (3..7).contains(&i) {
                l.split_whitespace()
                    .map(|c| (Q::parse(c).unwrap() * factor.clone()).to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            } else {
                l.to_string()
            }
        })
        .collect();
    std::fs::write(dir.join(name), lines.join("\n") + "\n").unwrap();
    name.to_string()
}

#[test]
fn coordinates_of_thousands_of_digits_are_refused_at_once_and_a_hundred_plan() {
    let dir = scratch("newcomer", "coordinate-digits");
    for scale in ["1e10000", "1e-10000", "1e101"] {
        let file = scaled_tetrahedron(&dir, &format!("t{scale}.off"), scale);
        for command in ["plan", "faces"] {
            let o = run_within(
                &[command, &file, "--quiet"][..if command == "plan" { 3 } else { 2 }],
                &dir,
                20,
            );
            assert_eq!(o.code, 2, "{scale} {command}: {}", o.stderr);
            assert!(o.stderr.contains(&file), "{}", o.stderr);
            assert!(
                o.stderr.contains("vertex 0: a coordinate has")
                    && o.stderr.contains("at most 100 are accepted"),
                "{}",
                o.stderr
            );
            assert!(o.stderr.len() < 600, "the message is short: {}", o.stderr);
        }
    }
    // 10^60 (61 digits) is planned, and its best region is the unscaled one's, scaled: the
    // table prints its grasp in scientific notation, not in 60 zeros.
    let file = scaled_tetrahedron(&dir, "t1e60.off", "1e60");
    let o = run_within(&["plan", &file, "--mu", "1/4", "--top", "1"], &dir, 60);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let grasp = o
        .stdout
        .lines()
        .find(|l| l.contains("grasp: x1 = ("))
        .unwrap();
    assert!(grasp.contains("e59") || grasp.contains("e60"), "{grasp}");
    assert!(!grasp.contains("000000000000"), "{grasp}");
}

#[test]
fn top_k_progress_lines_come_every_interval_however_long_a_batch_takes() {
    use std::io::{BufRead, BufReader};
    use std::process::Stdio;
    // The perturbed icosahedron's first batch of best pyramids takes several seconds.
    let mut child = bin()
        .args([
            "plan",
            "corpus/objects/perturbed-icosahedron.off",
            "--top",
            "5",
        ])
        .current_dir(repo("."))
        .env("CERTIFY_GRASP_PROGRESS_SECONDS", "1")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let stderr = child.stderr.take().unwrap();
    let started = std::time::Instant::now();
    let mut seconds: Vec<u64> = Vec::new();
    for line in BufReader::new(stderr).lines() {
        let line = line.unwrap();
        if let Some(rest) = line.strip_prefix("plan --top 5: ") {
            assert!(rest.contains(" quadruples planned, "), "{line}");
            let at = rest.rfind('(').unwrap();
            seconds.push(rest[at + 1..].trim_end_matches(" s)").parse().unwrap());
        }
        if seconds.len() >= 5 || started.elapsed().as_secs() > 60 {
            break;
        }
    }
    let _ = child.kill();
    let _ = child.wait();
    assert!(seconds.len() >= 5, "progress lines: {seconds:?}");
    for pair in seconds.windows(2) {
        assert!(
            pair[1] <= pair[0] + 3,
            "a gap between progress lines: {seconds:?}"
        );
    }
}

/// The up-front estimate says what it counts in each pyramid mode (P3 at mu only for the
/// centred pyramids of mu), that its time is a full run's, and, with `--top`, that the
/// search usually stops far sooner.
#[test]
fn the_estimate_says_what_it_counts_in_every_pyramid_mode() {
    let dir = scratch("newcomer", "estimate");
    tetrahedron_in(&dir);
    for (mode, mu, counted) in [
        (
            "best",
            "1/2",
            "are candidates (directions inside the cones of mu = 1/2",
        ),
        (
            "tilted",
            "1/2",
            "are candidates (directions inside the cones of mu = 1/2",
        ),
        ("shrunk", "1/2", "can pass P3 at some mu' <= 1/2"),
        ("full", "1/4", "pass P3 at mu = 1/4"),
    ] {
        let out = run_in(
            &[
                "plan",
                "tetrahedron.off",
                "--top",
                "1",
                "--pyramids",
                mode,
                "--mu",
                mu,
            ],
            &dir,
        );
        assert_eq!(code(&out), 0, "{mode}: {}", stderr(&out));
        let err = stderr(&out);
        let estimate = err
            .lines()
            .find(|l| l.starts_with("plan: 4 faces, 1 quadruples; about "))
            .unwrap_or_else(|| panic!("{mode}: no estimate line in {err}"));
        assert!(estimate.contains(counted), "{mode}: {estimate}");
        assert!(
            estimate.contains("a full run would take about"),
            "{estimate}"
        );
        if mode != "full" {
            assert!(!estimate.contains("pass P3 at mu ="), "{mode}: {estimate}");
        }
        assert!(err.contains("usually far sooner than a full run"), "{err}");
    }
}
