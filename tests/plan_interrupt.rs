//! `plan` stopped by SIGINT or SIGTERM as a user stops it: the records in flight are
//! finished and kept, `result.json` says the run is incomplete and which signal stopped it,
//! the exit code is the shell's for the signal, the printed `--resume` command goes on,
//! and the finished directory equals that of an uninterrupted run.

#![cfg(unix)]

mod cli_support;

use cli_support::{bin, plan_dir, record_rows, repo, scratch};
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

/// The plan the tests interrupt: 4,845 quadruples on one thread, several seconds.
const PLAN: [&str; 8] = [
    "plan",
    "object.off",
    "--mu",
    "1/4",
    "--threads",
    "1",
    "--pyramids",
    "full",
];

/// Runs `command` (stderr a pipe, so progress comes as lines, one a second), sends `signal`
/// once a progress line shows some quadruples done, and returns the exit code and stderr.
fn interrupt(mut command: Command, signal: i32) -> (Option<i32>, String) {
    // A grace far above any quadruple's time, so that the clean stop (not the end at the
    // grace, tested below) is what a slow machine exercises here.
    let mut child = command
        .env("CERTIFY_GRASP_PROGRESS_SECONDS", "1")
        .env("CERTIFY_GRASP_STOP_GRACE_SECONDS", "600")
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
        // "plan: 12/4845 quadruples ...": some done, most to do.
        let done = line
            .strip_prefix("plan: ")
            .and_then(|rest| rest.split_once('/'))
            .and_then(|(done, _)| done.parse::<u64>().ok());
        if done.is_some_and(|d| d > 0) {
            // SAFETY: kill has no memory preconditions; the pid is our child's.
            let sent = unsafe { libc::kill(child.id() as libc::pid_t, signal) };
            assert_eq!(sent, 0);
            break;
        }
    }
    for line in lines {
        stderr.push_str(&line.unwrap());
        stderr.push('\n');
    }
    let status = child.wait().unwrap();
    (status.code(), stderr)
}

fn result(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("result.json")).unwrap()).unwrap()
}

/// The command the interrupted run printed to go on with.
fn resume_command(stderr: &str) -> String {
    let at = stderr.find("go on with:\n  ").expect(stderr) + "go on with:\n  ".len();
    stderr[at..].lines().next().unwrap().to_string()
}

#[test]
fn a_signal_stops_the_run_cleanly_and_resume_finishes_it() {
    let dir = scratch("interrupt", "irregular");
    std::fs::copy(repo("corpus/objects/irregular.off"), dir.join("object.off")).unwrap();
    let whole = bin()
        .args(PLAN)
        .args(["--quiet"])
        .arg("--out=whole")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(whole.status.code(), Some(0));

    let mut first = bin();
    first.args(PLAN).args(["--out", "run"]).current_dir(&dir);
    let (code, stderr) = interrupt(first, libc::SIGINT);
    assert_eq!(code, Some(130), "{stderr}");
    let run = dir.join("run");
    let partial = result(&run);
    assert_eq!(partial["interrupted"], "SIGINT", "{stderr}");
    assert_eq!(partial["complete"], false);
    let done = partial["summary"]["quadruples"].as_u64().unwrap();
    assert!(done > 0 && done < 4845, "{done} done");
    // Every quadruple counted has its record, in flight ones included.
    assert_eq!(record_rows(&run).len() as u64, done);
    assert!(!run.join("regions").exists(), "no proofs for a partial run");
    assert!(stderr.contains("stopped by SIGINT"), "{stderr}");

    // The printed command, run by a shell, stopped again by SIGTERM.
    let command = resume_command(&stderr);
    assert!(command.ends_with("--resume"), "{command}");
    let mut second = Command::new("sh");
    second
        .args(["-c", &format!("exec {command}")])
        .current_dir(&dir);
    let (code, stderr) = interrupt(second, libc::SIGTERM);
    let resumed = result(&run);
    if code == Some(143) {
        assert_eq!(resumed["interrupted"], "SIGTERM", "{stderr}");
        assert!(resumed["summary"]["quadruples"].as_u64().unwrap() >= done);
        let again = Command::new("sh")
            .args(["-c", &format!("exec {}", resume_command(&stderr))])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(again.status.code(), Some(0));
    } else {
        // The rest was quicker than the first progress line: finished normally.
        assert_eq!(code, Some(0), "{stderr}");
    }
    let finished = result(&run);
    assert_eq!(finished["complete"], true);
    assert!(finished.get("interrupted").is_none());
    // Byte for byte the uninterrupted run, but for the directory's name in nothing.
    assert_eq!(plan_dir(&run), plan_dir(&dir.join("whole")));
}

/// The regular tetrahedron with every coordinate times 10^90 (91-digit integers, under
/// the reader's 100-digit limit).
fn many_digit_tetrahedron(path: &Path) {
    let big = format!("1{}", "0".repeat(90));
    let vertex = |signs: [&str; 3]| signs.map(|s| format!("{s}{big}")).join(" ");
    let text = format!(
        "OFF\n4 4 0\n{}\n{}\n{}\n{}\n3 1 0 3\n3 2 0 1\n3 2 1 3\n3 3 0 2\n",
        vertex(["", "", ""]),
        vertex(["", "-", "-"]),
        vertex(["-", "", "-"]),
        vertex(["-", "-", ""]),
    );
    std::fs::write(path, text).unwrap();
}

/// A quadruple that does not finish within the grace (the tetrahedron with 91-digit
/// coordinates and m = 8 pyramids takes about 36 s) does not hold up a stop: the process
/// ends within the grace of 2 s (plus a margin for a loaded machine) with the signal's exit
/// code, the records database kept, and the `--resume` command printed.
#[test]
fn a_signal_stops_the_run_within_the_grace_even_inside_a_quadruple() {
    let dir = scratch("interrupt", "grace");
    many_digit_tetrahedron(&dir.join("object.off"));
    let mut child = bin()
        .args([
            "plan",
            "object.off",
            "--mu",
            "1/4",
            "--cone",
            "8",
            "--threads",
            "1",
        ])
        .args(["--quiet", "--out=out"])
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The records database exists once planning has begun; then the one quadruple is in
    // flight.
    let records = dir.join("out").join("records.sqlite");
    let started = std::time::Instant::now();
    while !records.exists() && started.elapsed() < std::time::Duration::from_secs(60) {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    assert!(records.exists(), "the run began planning");
    std::thread::sleep(std::time::Duration::from_millis(500));
    // SAFETY: kill has no memory preconditions; the pid is our child's.
    assert_eq!(
        unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) },
        0
    );
    let sent = std::time::Instant::now();
    let status = child.wait().unwrap();
    let waited = sent.elapsed();
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
    assert_eq!(status.code(), Some(143), "{stderr}");
    assert!(
        waited < std::time::Duration::from_secs(6),
        "took {waited:?}"
    );
    assert!(
        waited >= std::time::Duration::from_secs(2),
        "the grace was given: {waited:?}"
    );
    assert!(
        stderr.contains("did not come to a clean stop within 2 s"),
        "{stderr}"
    );
    assert!(resume_command(&stderr).ends_with("--resume"), "{stderr}");
    assert!(records.exists());
}
