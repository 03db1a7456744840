//! Every `sh` command block of the README and docs/PYTHON.md (none there today) runs as written, from a directory laid out as a
//! fresh clone (the corpus, examples and proofs of this checkout; outputs written beside
//! them), each block as one bash script with `set -euo pipefail`.
//!
//! What is not literally as written, and why:
//! - `cargo run --release --` and `target/release/certify-grasp` (also after `$PWD/`) run the binary of this
//!   test build (the same code; the test profile is optimised), so CI does not build the
//!   crate a second time;
//! - `cargo test` (the command running this test) and `pip install` (CI's Python stage
//!   builds and installs the package, and `python/tests/test_readme.py` runs the README's
//!   Python example) are not run;
//! - `sbatch` is a stand-in that runs a job array's tasks one after another with the
//!   environment Slurm gives them (`SLURM_ARRAY_TASK_ID`, `_MIN`, `_COUNT`) and prints a
//!   job id for `--parsable`.
//!
//! A block that calls GNU parallel is skipped with a notice where it is not installed
//! (`benches/peers/install.sh` installs it; CI runs that first).

#![cfg(unix)]

mod cli_support;

use cli_support::{has_program, repo, scratch};
use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_certify-grasp");

/// The bodies of the README's blocks fenced as `sh`. Another shell fence (`bash`, `shell`,
/// `console`, indented) is an error: it would not be run.
fn sh_blocks(markdown: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        let fence = line.trim_start();
        for other in ["```bash", "```shell", "```console", "```zsh"] {
            assert!(
                !fence.starts_with(other),
                "a {other} block would not be run: fence it as ```sh"
            );
        }
        assert!(
            !(fence == "```sh" && fence.len() != line.trim_end().len()),
            "an indented ```sh block would not be run"
        );
        match (&mut current, line.trim_end()) {
            (None, "```sh") => current = Some(String::new()),
            (Some(_), "```") => blocks.extend(current.take()),
            (Some(body), _) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, _) => {}
        }
    }
    blocks
}

/// A block as the script run here (module comment): the binary substituted, the commands
/// not run here commented out.
fn script(block: &str) -> String {
    let mut out = String::from("set -euo pipefail\n");
    for line in block.lines() {
        let command = line.trim_start();
        if command == "cargo test" || command.starts_with("pip install") {
            out.push_str("# not run here: ");
        }
        let line = line
            .replace("cargo run --release --", "\"$CERTIFY_GRASP_BIN\"")
            .replace(
                "$PWD/target/release/certify-grasp",
                "\"$CERTIFY_GRASP_BIN\"",
            )
            .replace("target/release/certify-grasp", "\"$CERTIFY_GRASP_BIN\"");
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// A stand-in `sbatch`: `--array=A-B` runs the script once per task, in order; any other
/// submission runs it once. Other options are ignored; an array it cannot run as Slurm
/// would (steps, lists, `%` limits) is refused.
const FAKE_SBATCH: &str = r#"#!/usr/bin/env bash
set -euo pipefail
array=""
while [[ $# -gt 0 && $1 == --* ]]; do
  case "$1" in --array=*) array=${1#--array=} ;; esac
  shift
done
if [[ -n $array && ! $array =~ ^[0-9]+-[0-9]+$ ]]; then
  echo "sbatch stand-in: --array=$array is not A-B" >&2
  exit 1
fi
script=$1
shift
if [[ -n $array ]]; then
  min=${array%-*}
  max=${array#*-}
  for ((task = min; task <= max; task++)); do
    SLURM_ARRAY_TASK_ID=$task SLURM_ARRAY_TASK_MIN=$min \
      SLURM_ARRAY_TASK_COUNT=$((max - min + 1)) bash "$script" "$@" >/dev/null
  done
else
  bash "$script" "$@" >/dev/null
fi
echo 4242
"#;

/// A directory with the clone's inputs linked in and a `bin/` holding the stand-ins.
fn fresh_clone(name: &str) -> std::path::PathBuf {
    let dir = scratch("readme", name);
    for part in ["corpus", "examples", "proofs"] {
        std::os::unix::fs::symlink(repo(part), dir.join(part)).unwrap();
    }
    let bin = dir.join("bin");
    std::fs::create_dir(&bin).unwrap();
    let sbatch = bin.join("sbatch");
    std::fs::write(&sbatch, FAKE_SBATCH).unwrap();
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).unwrap();
    dir
}

fn run_block(dir: &Path, index: usize, block: &str) {
    let path = format!(
        "{}:{}",
        dir.join("bin").display(),
        std::env::var("PATH").unwrap()
    );
    let out = Command::new("bash")
        .args(["-c", &script(block)])
        .env("PATH", path)
        .env("CERTIFY_GRASP_BIN", BIN)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "sh block {index} failed ({:?}):\n{block}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn every_sh_block_of_the_readme_and_python_docs_runs_as_written() {
    let mut blocks = Vec::new();
    for doc in ["README.md", "docs/PYTHON.md"] {
        blocks.extend(sh_blocks(&std::fs::read_to_string(repo(doc)).unwrap()));
    }
    // The README's: set-up, proof check, pip, the two shard recipes, Slurm, examples.
    assert_eq!(blocks.len(), 6, "found {} sh blocks", blocks.len());
    let dir = fresh_clone("blocks");
    let parallel = has_program("parallel");
    for (index, block) in blocks.iter().enumerate() {
        if block.contains("parallel") && !parallel {
            println!("NOTICE: GNU parallel is not installed: sh block {index} not run");
            continue;
        }
        run_block(&dir, index, block);
    }
    // What the blocks say they make.
    for made in [
        "plan-out/result.json",
        "plan-out/regions/region-0001.json",
        "Q.ine",
    ] {
        assert!(dir.join(made).exists(), "{made}");
    }
    // The three shard recipes give the result of one run, so the same result.
    let result = |name: &str| std::fs::read(dir.join(name).join("result.json")).unwrap();
    let slurm = result("octa-slurm");
    if parallel {
        assert_eq!(result("octa-parallel"), slurm);
        assert_eq!(result("octa-hand"), slurm);
    }
}

#[test]
fn the_runner_sees_a_failing_command() {
    // The runner itself can fail: a block with a command that fails stops its script.
    let dir = fresh_clone("failing");
    let out = Command::new("bash")
        .args(["-c", &script("true\nfalse\ntouch after\n")])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(!dir.join("after").exists());
    let blocks = sh_blocks("text\n```sh\na\nb\n```\n```python\nc\n```\n```sh\nd\n```\n");
    assert_eq!(blocks, ["a\nb\n", "d\n"]);
    assert!(std::panic::catch_unwind(|| sh_blocks("```bash\nx\n```\n")).is_err());
    assert!(std::panic::catch_unwind(|| sh_blocks("  ```sh\nx\n  ```\n")).is_err());
    // The sbatch stand-in refuses an array it would run differently from Slurm.
    let steps = Command::new(dir.join("bin/sbatch"))
        .args(["--array=0-6:2", "script.sh"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(!steps.status.success());
}
