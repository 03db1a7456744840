//! The `faces` and `polytope` subcommands run as a user would: good objects print their
//! faces, broken meshes and bad arguments are rejected with exit code 2 and a message that
//! names the problem and where it is.

use std::path::PathBuf;
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn broken_meshes_are_rejected_with_position() {
    let cases: &[(&str, &[&str])] = &[
        ("open-mesh.off", &["open mesh", "face 1 (line 13)"]),
        (
            "inconsistent-winding.off",
            &["inconsistent winding", "face 2 (line 10)"],
        ),
        (
            "non-planar-quad.off",
            &["non-planar", "face 5 (line 17)", "(1, 1, 2)"],
        ),
        ("truncated.stl", &["truncated binary STL", "triangle 11"]),
        ("truncated-ascii.stl", &["end of file", "line 5"]),
        ("malformed.off", &["malformed", "line 8"]),
        (
            "index-out-of-range.off",
            &["out of range", "face 3 (line 15)"],
        ),
        ("bad-index.obj", &["out of range", "face 2 (line 8)"]),
        ("degenerate.off", &["degenerate", "face 6 (line 19)"]),
        ("non-manifold.off", &["non-manifold", "4 faces"]),
        ("inverted-component.off", &["2 connected components"]),
        ("two-solids.off", &["2 connected components"]),
        (
            "trailing-faces.off",
            &["line 11", "content after the 4 declared faces"],
        ),
        (
            "unknown-statement.obj",
            &["line 9", "unknown OBJ statement 'l'"],
        ),
        (
            "bad-reference.obj",
            &["line 6", "'2/x/' is not a vertex reference"],
        ),
        (
            "no-outer-loop.stl",
            &["line 3", "'vertex' where 'outer loop' was expected"],
        ),
        (
            "extra-bytes.stl",
            &["10 bytes after its last triangle", "announces 4 triangles"],
        ),
        ("empty.stl", &["the file is empty"]),
        (
            "trailing.ply",
            &["line 18", "content after the last element"],
        ),
        ("bad-type.ply", &["line 4", "unknown PLY type 'real'"]),
        (
            "index-out-of-range.ply",
            &["face 2 (line 16)", "vertex index 4 out of range"],
        ),
        (
            "truncated.ply",
            &["byte 265", "face 3: the file ends inside a value"],
        ),
        ("nan.ply", &["byte 181", "vertex 1: x is NaN or infinite"]),
        (
            "huge-count.ply",
            &["900000 instances", "only 100 bytes are left"],
        ),
    ];
    let listed = std::fs::read_dir(root().join("corpus/broken"))
        .unwrap()
        .filter(|e| {
            let name = e.as_ref().unwrap().file_name();
            name.to_string_lossy() != "README.md" && !name.to_string_lossy().ends_with(".py")
        })
        .count();
    assert_eq!(listed, cases.len(), "every broken file has a case");
    for (file, needles) in cases {
        let path = format!("corpus/broken/{file}");
        for sub in [
            &["faces", path.as_str()][..],
            &["faces", "--json", path.as_str()],
        ] {
            let out = run(sub);
            let err = text(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{file}: {err}");
            assert!(!err.contains("panicked"), "{file}: {err}");
            assert!(err.contains(file), "{file}: message lacks the file: {err}");
            for needle in *needles {
                assert!(
                    err.contains(needle),
                    "{file}: expected '{needle}' in: {err}"
                );
            }
            assert!(out.stdout.is_empty(), "{file}");
        }
    }
}

#[test]
fn faces_lists_exact_faces() {
    let out = run(&["faces", "corpus/objects/decimal-box.obj"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(s.contains("faces: 6"), "{s}");
    assert!(s.contains("convex: yes"), "{s}");
    assert!(s.contains("centre of mass: (1/20, 1/10, 3/20)"), "{s}");
    assert!(s.contains("1/10"), "{s}");
    let out = run(&["faces", "--json", "corpus/objects/l-prism.off"]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["convex"], false);
    assert_eq!(json["face_count"], 10);
    assert_eq!(json["centre_of_mass"][0], "5/6");
    assert_eq!(json["faces"].as_array().unwrap().len(), 10);
    let caps = json["faces"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|f| f["source_polygons"] == serde_json::json!([0]))
        .count();
    assert_eq!(caps, 2, "the top L cap splits into two convex pieces");
}

#[test]
fn polytope_writes_a_cdd_file() {
    let dir = std::env::temp_dir().join(format!("geometry-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let ine = dir.join("p.ine");
    let out = run(&[
        "polytope",
        "corpus/objects/tetrahedron.off",
        "--faces",
        "0,1,2,3",
        "--signs",
        "-+-+",
        "--mu",
        "1/2",
        "--cone",
        "4",
        "-o",
        ine.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let s = std::fs::read_to_string(&ine).unwrap();
    let lines: Vec<&str> = s.lines().filter(|l| !l.starts_with('*')).collect();
    assert_eq!(lines[0], "H-representation");
    assert_eq!(lines[1], "begin");
    let size: Vec<&str> = lines[2].split_whitespace().collect();
    assert_eq!(&size[..2], &["28", "12"]);
    assert!(
        size[2] == "rational" || size[2] == "integer",
        "{}",
        lines[2]
    );
    assert_eq!(lines.len(), 3 + 28 + 1);
    assert_eq!(*lines.last().unwrap(), "end");
    for row in &lines[3..31] {
        assert_eq!(row.split_whitespace().count(), 12, "{row}");
    }
    // m = 5 on a cube face quadruple: 4 * 5 + 4 * 4 rows.
    let out = run(&[
        "polytope",
        "corpus/objects/cube.off",
        "--faces",
        "0,1,2,3",
        "--cone",
        "5",
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(
        s.contains("\n36 12 rational\n") || s.contains("\n36 12 integer\n"),
        "{s}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn polytope_argument_errors_exit_2() {
    let base = ["polytope", "corpus/objects/tetrahedron.off"];
    let cases: &[(&[&str], &str)] = &[
        (&["--faces", "0,1,2,4"], "out of range"),
        (&["--faces", "0,1,2,2"], "given twice"),
        (&["--faces", "0,1,2"], "four comma-separated"),
        (&["--faces", "0,1,2,3", "--signs", "++-"], "sign pattern"),
        (&["--faces", "0,1,2,3", "--mu", "0"], "must be positive"),
        (&["--faces", "0,1,2,3", "--mu", "-1/2"], "must be positive"),
        (&["--faces", "0,1,2,3", "--mu", "abc"], "--mu"),
        (&["--faces", "0,1,2,3", "--cone", "2"], "3 to 64 sides"),
        (
            &["--faces", "0,1,2,3", "--cone", "65"],
            "--cone 65: a pyramid has 3 to 64",
        ),
        (&["--faces", "0,1,2,3", "--cone", "100000"], "3 to 64 sides"),
    ];
    for (extra, needle) in cases {
        let args: Vec<&str> = base.iter().chain(extra.iter()).copied().collect();
        let out = run(&args);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(needle),
            "{args:?}: expected '{needle}' in {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    }
}
