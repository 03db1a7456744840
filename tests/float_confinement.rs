//! Floats live in `src/float/` (the float implementations). Elsewhere in the library and in
//! the Python bindings a float may only be a hint, display, timing, or the exact conversion
//! of a number that arrives as a float: every other file must be free of `f64` and `f32`
//! (outside comments; `Duration::as_secs_f64` is timing). The allowed files are listed
//! with their reason, and the list may not keep a file that no longer needs it.

use std::fs;
use std::path::{Path, PathBuf};

/// The files outside `src/float/` that may name a float type, and why.
const ALLOWED: &[(&str, &str)] = &[
    (
        "src/num/rational.rs",
        "Q::from_f64_exact (exact) and Q::to_f64 (for hints and display)",
    ),
    (
        "src/grasp/mesh/ply.rs",
        "binary PLY floats converted exactly",
    ),
    (
        "src/grasp/mesh/stl.rs",
        "binary STL floats converted exactly",
    ),
    (
        "src/check/mesh/ply.rs",
        "the checker's PLY reader: floats converted exactly; a float in an error message",
    ),
    (
        "src/check/mesh/stl.rs",
        "the checker's STL reader: floats converted exactly",
    ),
    (
        "src/grasp/friction.rs",
        "hint: the rational circle point of a pyramid edge (then checked exactly)",
    ),
    (
        "src/quality/unit_edges.rs",
        "hint: the stereographic point of a rational unit force (then checked exactly)",
    ),
    (
        "src/quality/mod.rs",
        "display: epsilon as a float beside the exact epsilon^2",
    ),
    (
        "src/quality/record.rs",
        "display: the float epsilon written beside the exact epsilon^2 (not read)",
    ),
    (
        "src/regions/solve.rs",
        "hint: the float LP's starting basis of the region LP (answer and certificate exact)",
    ),
    (
        "src/formats/claims.rs",
        "a float tool's quality value, passed through to the report (display)",
    ),
    (
        "src/formats/exact.rs",
        "JSON numbers arriving as floats, converted exactly",
    ),
    (
        "src/proof/reader.rs",
        "display: a JSON float where the envelope expects a string, shown in the error",
    ),
    (
        "src/proof/types.rs",
        "a test's serde Deserializer names f32/f64 in its forwarding list (no float made)",
    ),
    (
        "src/oracle/grasps.rs",
        "a float tool's quality value in the report (display)",
    ),
    (
        "src/oracle/quality.rs",
        "display: a claimed epsilon's errors against the exact one",
    ),
    ("src/cli/render.rs", "display: the SVG drawing"),
    (
        "src/polytope/projection/mod.rs",
        "timing: seconds in the projection statistics",
    ),
    (
        "src/polytope/projection/contour.rs",
        "timing: seconds in the contour statistics",
    ),
    (
        "python/src/lib.rs",
        "numpy floats converted exactly; JSON floats handed to Python",
    ),
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The lines of `text` that name a float type outside comments (timing excepted).
fn float_lines(text: &str) -> Vec<String> {
    text.lines()
        .filter_map(|line| {
            let code = line.split("//").next().unwrap_or("");
            let code = code.replace("as_secs_f64", "");
            (code.contains("f64") || code.contains("f32")).then(|| line.trim().to_string())
        })
        .collect()
}

#[test]
fn floats_stay_in_the_float_folder_or_in_an_allowed_file() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    rust_files(&root.join("python/src"), &mut files);
    files.sort();
    let mut offending = Vec::new();
    let mut used = Vec::new();
    for path in &files {
        let relative = path
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if relative.starts_with("src/float/") {
            continue;
        }
        let lines = float_lines(&fs::read_to_string(path).unwrap());
        if lines.is_empty() {
            continue;
        }
        if ALLOWED.iter().any(|(file, _)| *file == relative) {
            used.push(relative);
        } else {
            offending.push(format!("{relative}: {}", lines[0]));
        }
    }
    assert!(
        offending.is_empty(),
        "f64/f32 outside src/float/ and the allowed files (move the code to src/float/, or \
         allow the file with its reason if it is a hint, display, timing or an exact \
         conversion):\n{}",
        offending.join("\n")
    );
    let stale: Vec<&str> = ALLOWED
        .iter()
        .map(|(file, _)| *file)
        .filter(|file| !used.iter().any(|u| u == file))
        .collect();
    assert!(
        stale.is_empty(),
        "allowed files without a float (remove them from the list): {stale:?}"
    );
}

#[test]
fn the_scan_sees_floats_and_skips_comments_and_timing() {
    assert_eq!(float_lines("let x: f64 = 1.0;").len(), 1);
    assert_eq!(float_lines("let y = q.to_f64() < 0.5;").len(), 1);
    assert_eq!(float_lines("let z = b as f32;").len(), 1);
    assert!(float_lines("// an f64 in a comment").is_empty());
    assert!(float_lines("/// doc: f64").is_empty());
    assert!(float_lines("let s = t.elapsed().as_secs_f64();").is_empty());
    assert!(float_lines("let q = Q::one();").is_empty());
}
