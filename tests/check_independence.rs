//! The checker is the trusted kernel: `src/check/` may use only `crate::num`, the proof
//! types and reader (`src/proof/{types,reader}.rs`) and `crate::io` (bounded file reading),
//! and those only each other. This is enforced by compiling exactly these files as a crate
//! of their own, with only the external crates they may use (num-*, serde, serde_json,
//! sha2, and libc for `io`'s non-blocking open): a path to anything else, however spelt (`crate::lp`, `super::super::grasp`,
//! `::certify_grasp::regions`, `crate::proof::writer`, an LP crate), does not compile there.
//! Textual inclusion (`include!`, `#[path]`), which could bring other code in, is refused by
//! a scan.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The trusted sources: the checker, the proof types and reader, and `crate::io` if the
/// crate has it.
fn trusted_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    rust_files(&root().join("src/check"), &mut files);
    files.push(root().join("src/proof/types.rs"));
    files.push(root().join("src/proof/reader.rs"));
    if let Some(io) = io_module() {
        if io.ends_with("mod.rs") {
            rust_files(io.parent().unwrap(), &mut files);
        } else {
            files.push(io);
        }
    }
    files
}

fn io_module() -> Option<PathBuf> {
    ["src/io.rs", "src/io/mod.rs"]
        .into_iter()
        .map(|p| root().join(p))
        .find(|p| p.exists())
}

/// The isolated crate's `lib.rs`: the same module tree, each module read from its file.
fn isolated_lib() -> String {
    let at = |p: &str| format!("{:?}", root().join(p));
    let mut lib = format!(
        "#![allow(dead_code, unused_imports)]\n\
         #[path = {}] pub mod num;\n\
         pub mod proof {{\n    #[path = {}] pub mod types;\n    #[path = {}] pub mod reader;\n}}\n\
         #[path = {}] pub mod check;\n",
        at("src/num/mod.rs"),
        at("src/proof/types.rs"),
        at("src/proof/reader.rs"),
        at("src/check/mod.rs"),
    );
    if let Some(io) = io_module() {
        lib.push_str(&format!("#[path = {:?}] pub mod io;\n", io));
    }
    lib
}

const MANIFEST: &str = r#"[package]
name = "certify-grasp-checker-alone"
version = "0.0.0"
edition = "2021"

[lib]
path = "lib.rs"

[dependencies]
num-rational = { version = "0.4", features = ["num-bigint"] }
num-bigint = "0.4"
num-traits = "0.2"
num-integer = "0.1"
serde = { version = "1", features = ["derive"] }
serde_json = "1"
sha2 = "0.10"

# `io` opens files without blocking (a FIFO must not hang the checker).
[target.'cfg(unix)'.dependencies]
libc = "0.2"
"#;

#[test]
fn the_checker_compiles_alone_with_only_numbers_proof_types_and_io() {
    let dir = root().join("target/checker-alone");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("Cargo.toml"), MANIFEST).unwrap();
    std::fs::write(dir.join("lib.rs"), isolated_lib()).unwrap();
    // The same dependency versions as the crate's, so no download is needed.
    std::fs::copy(root().join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let out = Command::new(cargo)
        .args(["check", "--offline", "--lib", "--quiet", "--manifest-path"])
        .arg(dir.join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", dir.join("target"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the checker does not compile on its own (it uses something besides num, the proof \
         types and reader, and io):\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Lines of `source` that include other files textually.
fn inclusions(source: &str) -> Vec<(usize, String)> {
    source
        .lines()
        .enumerate()
        .filter(|(_, l)| {
            let code = l.split("//").next().unwrap_or("");
            [
                "include!",
                "include_str!",
                "include_bytes!",
                "#[path",
                "# [path",
            ]
            .iter()
            .any(|m| code.contains(m))
        })
        .map(|(k, l)| (k + 1, l.trim().to_string()))
        .collect()
}

#[test]
fn the_trusted_files_include_no_other_file() {
    let mut bad = Vec::new();
    let files = trusted_files();
    assert!(files.len() >= 10, "no checker sources found");
    for file in files {
        for (line, text) in inclusions(&std::fs::read_to_string(&file).unwrap()) {
            bad.push(format!("{}:{line}: {text}", file.display()));
        }
    }
    assert!(bad.is_empty(), "textual inclusions:\n{}", bad.join("\n"));
}

#[test]
fn the_scan_catches_inclusions() {
    assert_eq!(inclusions("include!(\"../lp/simplex.rs\");").len(), 1);
    assert_eq!(inclusions("#[path = \"../lp/mod.rs\"]\nmod lp;").len(), 1);
    assert!(inclusions("// include!(\"x\") in a comment").is_empty());
    assert!(inclusions("use crate::num::Q;").is_empty());
}
