//! Running the `certify-grasp` binary from integration tests, as a user would.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Whether `program` is on PATH.
pub fn has_program(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The binary built for these tests.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
}

/// Runs the binary with `args`.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("run the binary")
}

/// The exit code (-1 when killed by a signal).
pub fn code(o: &Output) -> i32 {
    o.status.code().unwrap_or(-1)
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A path inside the repository.
pub fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// A fresh, empty scratch directory under the target directory: `{prefix}_{name}`.
pub fn scratch(prefix: &str, name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{prefix}_{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// What a run within a time limit gave: exit code, standard output and error.
pub struct Bounded {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs the binary with `args` in `dir`, killing it after `seconds` (then the test fails:
/// a run that hangs or reads an endless stream is the bug being tested). Output goes
/// through files, so that a full pipe cannot stall the child.
pub fn run_within(args: &[&str], dir: &Path, seconds: u64) -> Bounded {
    let out = dir.join(".stdout");
    let err = dir.join(".stderr");
    let mut child = bin()
        .args(args)
        .current_dir(dir)
        .stdin(std::process::Stdio::null())
        .stdout(std::fs::File::create(&out).unwrap())
        .stderr(std::fs::File::create(&err).unwrap())
        .spawn()
        .expect("run the binary");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(seconds);
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if std::time::Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{args:?} did not finish within {seconds} s");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    Bounded {
        code: status.code().unwrap_or(-1),
        stdout: std::fs::read_to_string(&out).unwrap_or_default(),
        stderr: std::fs::read_to_string(&err).unwrap_or_default(),
    }
}

/// Makes a FIFO (named pipe) at `path` (Unix only).
#[cfg(unix)]
pub fn mkfifo(path: &Path) {
    let _ = std::fs::remove_file(path);
    let name = std::ffi::CString::new(path.to_string_lossy().as_bytes()).unwrap();
    // SAFETY: `name` is a valid NUL-terminated path.
    assert_eq!(
        unsafe { libc::mkfifo(name.as_ptr(), 0o600) },
        0,
        "mkfifo {path:?}"
    );
}

/// A plan directory as runs are compared: every file but the records database, by path
/// relative to the directory, and the database's rows (quadruple, record) in order. (The
/// database file's bytes depend on the order in which records were written; its rows do
/// not.)
#[derive(Debug, PartialEq, Eq)]
pub struct PlanDir {
    pub files: std::collections::BTreeMap<String, Vec<u8>>,
    pub records: Vec<(i64, String)>,
}

/// Reads a plan directory for comparison.
pub fn plan_dir(dir: &Path) -> PlanDir {
    let mut files = std::collections::BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            let rel = path
                .strip_prefix(dir)
                .unwrap()
                .to_string_lossy()
                .into_owned();
            if path.is_dir() {
                stack.push(path);
            } else if !rel.starts_with("records.sqlite") {
                files.insert(rel, std::fs::read(&path).unwrap());
            }
        }
    }
    PlanDir {
        files,
        records: record_rows(dir),
    }
}

/// The rows of a plan directory's records database, by quadruple.
pub fn record_rows(dir: &Path) -> Vec<(i64, String)> {
    let conn = rusqlite::Connection::open_with_flags(
        dir.join("records.sqlite"),
        rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY,
    )
    .unwrap();
    let mut statement = conn
        .prepare("SELECT quadruple, record FROM records ORDER BY quadruple")
        .unwrap();
    let rows = statement
        .query_map([], |row| Ok((row.get(0)?, row.get(1)?)))
        .unwrap()
        .map(|r| r.unwrap())
        .collect();
    rows
}

/// Runs SQL on a plan directory's records database (to tamper with it, or to lose records
/// as an interrupted run would).
pub fn edit_records(dir: &Path, sql: &str) {
    let conn = rusqlite::Connection::open(dir.join("records.sqlite")).unwrap();
    conn.execute_batch(sql).unwrap();
}
