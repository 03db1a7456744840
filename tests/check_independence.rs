//! The checker is the trusted kernel: `src/check/` may name only `crate::num`, the proof
//! types and reader, and `crate::io` (bounded reading of regular files), and those may name
//! only `crate::num`. A path to anything else (the planner, the LP, the geometry code, the
//! proof writer) fails this test.

use std::path::{Path, PathBuf};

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

/// Every `crate::...` or `certify_grasp::...` path in `source` that does not start with
/// one of `allowed`, with its line number. Grouped imports (`crate::{..}`) count as
/// violations so that every path is spelled out.
fn violations(source: &str, allowed: &[&str]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (k, line) in source.lines().enumerate() {
        // Comments may mention any module.
        let line = line.split("//").next().unwrap_or("");
        for root in ["crate::", "certify_grasp::"] {
            let mut rest = line;
            while let Some(at) = rest.find(root) {
                let tail = &rest[at + root.len()..];
                let path: String = tail
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                    .collect();
                if root == "certify_grasp::" || !allowed.iter().any(|a| path.starts_with(a)) {
                    out.push((k + 1, format!("{root}{path}")));
                }
                rest = tail;
            }
        }
    }
    out
}

fn assert_only(files: &[PathBuf], allowed: &[&str]) {
    let mut bad = Vec::new();
    for file in files {
        let source = std::fs::read_to_string(file).unwrap();
        for (line, path) in violations(&source, allowed) {
            bad.push(format!("{}:{line}: {path}", file.display()));
        }
    }
    assert!(bad.is_empty(), "forbidden paths:\n{}", bad.join("\n"));
}

#[test]
fn checker_uses_only_numbers_and_proof_types() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src/check"), &mut files);
    assert!(files.len() >= 2, "no checker sources found");
    assert_only(
        &files,
        &["num::", "num;", "proof::types::", "proof::reader::", "io::"],
    );
}

#[test]
fn proof_types_and_reader_use_only_numbers() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = [
        root.join("src/proof/types.rs"),
        root.join("src/proof/reader.rs"),
        root.join("src/io.rs"),
    ];
    assert_only(&files, &["num::"]);
}

#[test]
fn the_scan_catches_forbidden_paths() {
    let allowed = ["num::", "proof::types::"];
    assert!(violations("use crate::num::Q;", &allowed).is_empty());
    assert_eq!(violations("use crate::lp::solve;", &allowed).len(), 1);
    assert_eq!(
        violations("let x = crate::grasp::Object::new();", &allowed).len(),
        1
    );
    assert_eq!(violations("use crate::{num::Q, lp};", &allowed).len(), 1);
    assert_eq!(violations("use crate::proof::writer;", &allowed).len(), 1);
    assert_eq!(violations("use certify_grasp::num::Q;", &allowed).len(), 1);
    assert!(violations("//! unlike `crate::linalg`", &allowed).is_empty());
}
