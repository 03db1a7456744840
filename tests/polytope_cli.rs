//! The `project` and `redund` subcommands run as a user would, on corpus/polytopes/.

use std::path::Path;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_certify-grasp"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the binary runs")
}

fn corpus(name: &str) -> String {
    format!("corpus/polytopes/{name}")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn cube_projects_to_the_square() {
    for method in ["fm", "tuple"] {
        let o = run(&[
            "project",
            &corpus("cube.ine"),
            "--eliminate",
            "3",
            "--method",
            method,
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        // 0 <= x, y <= 1 in canonical order: -x <= 0, -y <= 0, y <= 1, x <= 1.
        assert_eq!(
            stdout(&o),
            "H-representation\nbegin\n4 3 integer\n 0 1 0\n 0 0 1\n 1 0 -1\n 1 -1 0\nend\n"
        );
    }
}

#[test]
fn degenerate_pyramid_loses_its_redundant_planes() {
    let o = run(&["redund", &corpus("pyramid_degenerate.ine")]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // The plane z <= 1 through the apex only and the doubled side are gone.
    assert_eq!(
        stdout(&o),
        "H-representation\nbegin\n5 4 integer\n 0 0 0 1\n 1 -1 0 -1\n 1 1 0 -1\n 1 0 -1 -1\n 1 0 1 -1\nend\n"
    );
    let o = run(&[
        "project",
        &corpus("pyramid_degenerate.ine"),
        "--eliminate",
        "3",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).starts_with("H-representation\nbegin\n4 3 integer\n"));
}

#[test]
fn equality_rows_and_empty_polytopes() {
    let o = run(&[
        "project",
        &corpus("segment_equality.ine"),
        "--eliminate",
        "1,2",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        "H-representation\nbegin\n2 2 integer\n 0 1\n 2 -1\nend\n"
    );
    let o = run(&["redund", &corpus("empty.ine")]);
    assert_eq!(o.status.code(), Some(0));
    assert!(stderr(&o).contains("empty"));
    assert_eq!(
        stdout(&o),
        "H-representation\nbegin\n1 3 integer\n -1 0 0\nend\n"
    );
}

#[test]
fn output_file_is_deterministic_and_reads_back() {
    let dir = std::env::temp_dir().join(format!("polytope-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let a = dir.join("a.ine");
    let b = dir.join("b.ine");
    for out in [&a, &b] {
        let o = run(&[
            "project",
            &corpus("tetrahedron_m4.ine"),
            "--eliminate",
            "9,10,11",
            "-o",
            out.to_str().unwrap(),
            "--stats",
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        assert!(
            stderr(&o).contains("rows in 28, tuples checked 1820"),
            "{}",
            stderr(&o)
        );
    }
    let text_a = std::fs::read_to_string(&a).unwrap();
    assert_eq!(text_a, std::fs::read_to_string(&b).unwrap());
    // The projection is already minimal: redund keeps every row.
    let o = run(&["redund", a.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(stdout(&o), text_a);
    let _ = std::fs::remove_dir_all(Path::new(&dir));
}

#[test]
fn malformed_files_exit_2_naming_the_line() {
    let cases = [
        ("broken_truncated.ine", "line 5: file ends early"),
        (
            "broken_row_length.ine",
            "line 5: row has 4 entries, expected 3",
        ),
        ("broken_number.ine", "line 5: bad number `1/0`"),
        (
            "broken_m_mismatch.ine",
            "line 7: size line declares m = 4 rows but 3",
        ),
        ("broken_d0.ine", "no variables"),
    ];
    for (file, message) in cases {
        for sub in [vec!["redund"], vec!["project", "--eliminate", "1"]] {
            let mut args = sub.clone();
            let path = corpus(file);
            args.insert(1, &path);
            let o = run(&args);
            assert_eq!(o.status.code(), Some(2), "{file}: {}", stderr(&o));
            assert!(stderr(&o).contains(message), "{file}: {}", stderr(&o));
            assert!(stderr(&o).contains(file), "{file}: {}", stderr(&o));
            assert!(!stderr(&o).contains("panicked"));
        }
    }
    let o = run(&["redund", "corpus/polytopes/does-not-exist.ine"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("cannot read"));
}

#[test]
fn bad_columns_exit_2_naming_the_argument() {
    let cases = [
        ("4", "column 4 does not exist"),
        ("0", "column 0 does not exist"),
        ("2,2", "column 2 is listed twice"),
        ("x", "`x` is not a column number"),
        ("", "is not a column number"),
    ];
    for (cols, message) in cases {
        let o = run(&["project", &corpus("cube.ine"), "--eliminate", cols]);
        assert_eq!(o.status.code(), Some(2), "{cols}");
        assert!(stderr(&o).contains("--eliminate"), "{}", stderr(&o));
        assert!(stderr(&o).contains(message), "{}", stderr(&o));
    }
    let o = run(&[
        "project",
        &corpus("cube.ine"),
        "--eliminate",
        "1",
        "--method",
        "qhull",
    ]);
    assert_eq!(o.status.code(), Some(2));
}
