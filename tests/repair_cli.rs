//! `certify-grasp repair` as a user meets it: `plan` refuses a mesh with a zero-area
//! triangle and prints the repair command; that command, run as printed, writes an exact
//! OFF that plans and whose proofs verify, and a report bound to both files by their
//! hashes. On real meshes (corpus/real): no vertex moves, every dropped polygon has zero
//! area in the input, and repairing again changes nothing. What repair cannot fix (an open
//! mesh) is refused with the place, and nothing is written; a gap that is only a missing
//! sliver (a T-junction) is closed.

mod cli_support;

use certify_grasp::grasp::mesh::{parse_mesh, Format};
use certify_grasp::linalg::Vec3;
use cli_support::*;
use std::collections::BTreeSet;
use std::path::Path;
use std::process::Output;

fn run_in(args: &[&str], dir: &Path) -> Output {
    bin().args(args).current_dir(dir).output().unwrap()
}

/// The regular tetrahedron of the corpus with face 2 (vertices 2 1 3) split at the
/// midpoint (0, 0, -1) of its edge 1-2 on that side only, and the gap closed by a
/// zero-area triangle: the other face on edge 1-2 keeps it whole (a T-junction).
const SLIVERED: &str = "OFF
5 6 0
1 1 1
1 -1 -1
-1 1 -1
-1 -1 1
0 0 -1
3 1 0 3
3 2 0 1
3 2 4 3
3 4 1 3
3 3 0 2
3 1 4 2
";

#[test]
fn plan_names_the_repair_whose_output_plans_and_verifies() {
    let dir = scratch("repair", "slivered");
    std::fs::write(dir.join("slivered.off"), SLIVERED).unwrap();
    let o = run_in(&["plan", "slivered.off", "--mu", "1/4", "--quiet"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let said = stderr(&o);
    assert!(said.contains("degenerate face"), "{said}");
    let at = said.find("`certify-grasp ").expect("a repair command");
    let command: Vec<&str> = said[at + "`certify-grasp ".len()..]
        .split('`')
        .next()
        .unwrap()
        .split_whitespace()
        .collect();
    assert_eq!(
        command,
        ["repair", "slivered.off", "-o", "slivered.repaired.off"]
    );
    let o = run_in(&command, &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let report = stdout(&o);
    assert!(
        report.contains(
            "dropped zero-area polygons (collinear or repeated corners): 1 (face 5 (line 13))"
        ),
        "{report}"
    );
    assert!(
        report.contains(
            "split edges at vertices lying on them (T-junctions): 1 (face 1 (line 9) at 1 vertex)"
        ),
        "{report}"
    );
    // The report binds both files by their hashes.
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("slivered.repaired.repair.json")).unwrap())
            .unwrap();
    for (field, file) in [
        ("input_sha256", "slivered.off"),
        ("output_sha256", "slivered.repaired.off"),
    ] {
        let bytes = std::fs::read(dir.join(file)).unwrap();
        assert_eq!(
            json[field].as_str().unwrap(),
            certify_grasp::check::sha256_hex(&bytes),
            "{field}"
        );
    }
    assert_eq!(json["changes"]["zero_area"].as_array().unwrap().len(), 1);
    // The repaired tetrahedron has the corpus tetrahedron's four faces and five regions,
    // and its proofs verify.
    let o = run_in(
        &[
            "plan",
            "slivered.repaired.off",
            "--mu",
            "1/4",
            "--quiet",
            "--out",
            "p",
        ],
        &dir,
    );
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("4 faces"), "{}", stdout(&o));
    let o = run_in(&["check", "p/regions/region-0001.json"], &dir);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
}

#[test]
fn an_open_mesh_is_refused_with_its_edge_and_nothing_is_written() {
    let dir = scratch("repair", "open");
    // Face 4 (3 0 2) removed: its three edges are used once, and no vertex lies inside
    // them.
    let open = SLIVERED
        .replacen("5 6 0", "5 5 0", 1)
        .replacen("3 3 0 2\n", "", 1);
    std::fs::write(dir.join("open.off"), open).unwrap();
    let o = run_in(&["repair", "open.off", "-o", "out.off"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("after those, open mesh: edge ("),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("out.off").exists());
    assert!(!dir.join("out.repair.json").exists());
    // Without the sliver but with face 4, the only gap is the T-junction: closed.
    let gap = SLIVERED
        .replacen("5 6 0", "5 5 0", 1)
        .replacen("3 1 4 2\n", "", 1);
    std::fs::write(dir.join("gap.off"), gap).unwrap();
    let o = run_in(&["repair", "gap.off", "-o", "gap-fixed.off"], &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).contains("T-junctions): 1"), "{}", stdout(&o));
}

fn parsed(path: &Path) -> certify_grasp::grasp::mesh::RawMesh {
    let format = Format::of_path(path).unwrap();
    parse_mesh(format, &std::fs::read(path).unwrap()).unwrap()
}

/// The input polygon a report entry names ("face K (...)").
fn polygon_index(entry: &str) -> usize {
    entry["face ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn real_meshes_are_repaired_without_moving_a_vertex() {
    let dir = scratch("repair", "real");
    for name in ["robosuite-milk.stl", "robosuite-cereal.stl"] {
        let input = repo(&format!("corpus/real/{name}"));
        let output = dir.join(format!("{name}.off"));
        let o = run(&[
            "repair",
            input.to_str().unwrap(),
            "-o",
            output.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code(&o), 0, "{name}: {}", stderr(&o));
        let report: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        let changes = &report["changes"];
        let dropped = changes["zero_area"].as_array().unwrap();
        assert!(
            !dropped.is_empty(),
            "{name}: the mesh was refused for a zero-area triangle"
        );
        // Every dropped polygon has zero area in the input: its corners are collinear.
        let raw = parsed(&input);
        for entry in dropped {
            let k = polygon_index(entry.as_str().unwrap());
            let c: Vec<&Vec3> = raw.polygons[k].iter().map(|&i| &raw.vertices[i]).collect();
            let area = c[1].sub(c[0]).cross(&c[2].sub(c[0]));
            assert!(area.is_zero(), "{name}: {entry} has area");
        }
        // No vertex moved, and the output reads as plan reads it.
        let before: BTreeSet<Vec3> = raw.vertices.iter().cloned().collect();
        let after = parsed(&output);
        assert!(after.vertices.iter().all(|v| before.contains(v)), "{name}");
        let o = run(&["faces", output.to_str().unwrap()]);
        assert_eq!(code(&o), 0, "{name}: {}", stderr(&o));
        // Repairing the repaired mesh changes nothing.
        let again = dir.join(format!("{name}.again.off"));
        let o = run(&[
            "repair",
            output.to_str().unwrap(),
            "-o",
            again.to_str().unwrap(),
            "--json",
        ]);
        assert_eq!(code(&o), 0, "{name}: {}", stderr(&o));
        let second: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        for kind in [
            "zero_area",
            "repeated",
            "split_edges",
            "reversed",
            "zero_length_edges",
        ] {
            assert!(
                second["changes"][kind].as_array().unwrap().is_empty(),
                "{name}: {kind} again"
            );
        }
        assert_eq!(parsed(&again).polygons, after.polygons, "{name}");
    }
}

#[test]
fn output_must_be_a_new_off_file_and_is_written_whole_or_not_at_all() {
    let dir = scratch("repair", "outputs");
    std::fs::write(dir.join("s.off"), SLIVERED).unwrap();
    // Not .off: the suggested plan could not read it.
    let o = run_in(&["repair", "s.off", "-o", "s.stl"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("name a file ending in .off"),
        "{}",
        stderr(&o)
    );
    // The input itself.
    let o = run_in(&["repair", "s.off", "-o", "./s.off"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("is the input"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(dir.join("s.off")).unwrap(),
        SLIVERED
    );
    // The report cannot be written (a directory in its place): neither file is written.
    std::fs::create_dir(dir.join("d.repair.json")).unwrap();
    let o = run_in(&["repair", "s.off", "-o", "d.off"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(!dir.join("d.off").exists());
    assert!(!dir.join("d.off.tmp").exists());
}

#[test]
fn a_polygon_with_the_same_corners_in_another_order_is_not_a_repeat() {
    // A notched pentagonal prism, and a second polygon over the top's corners in another
    // order (0 3 1 2 4: simple, with area, covering the notch): not a repeat of the top.
    let dir = scratch("repair", "notch");
    let notch =
        "OFF\n10 8 0\n0 0 1\n2 0 1\n2 2 1\n1 1 1\n0 2 1\n0 0 0\n2 0 0\n2 2 0\n1 1 0\n0 2 0\n\
                 5 0 1 2 3 4\n5 9 8 7 6 5\n4 0 5 6 1\n4 1 6 7 2\n4 2 7 8 3\n4 3 8 9 4\n4 4 9 5 0\n\
                 5 0 3 1 2 4\n";
    std::fs::write(dir.join("notch.off"), notch).unwrap();
    let o = run_in(&["repair", "notch.off", "-o", "out.off", "--json"], &dir);
    assert_ne!(code(&o), 0, "{}", stdout(&o));
    assert!(!dir.join("out.off").exists());
    let o = run_in(&["plan", "notch.off"], &dir);
    assert!(
        !stderr(&o).contains("certify-grasp repair"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn errors_after_repair_name_the_input_polygons() {
    // Polygon 0 (line 8) has a repeated corner and is dropped; the mesh is then open at
    // polygon 1 (line 9), which faces calls face 1 too.
    let dir = scratch("repair", "numbering");
    let open = "OFF\n5 5 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n2 2 2\n3 0 0 4\n3 1 0 3\n3 2 0 1\n3 2 1 3\n3 1 0 2\n";
    std::fs::write(dir.join("open.off"), open).unwrap();
    let o = run_in(&["repair", "open.off", "-o", "out.off"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let said = stderr(&o);
    assert!(said.contains("numbered as in the input"), "{said}");
    assert!(
        said.contains("of face 1 (line 9) belongs to no other face"),
        "{said}"
    );
}

/// A prism over an n-gon (integer points near a circle) whose side walls are split at
/// the midpoints of the cap edges, which the caps do not have: n T-junctions on each cap.
fn split_wall_prism(n: usize) -> String {
    let ring: Vec<(i64, i64)> = (0..n)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
            (
                2 * (10000.0 * a.cos()).round() as i64,
                2 * (10000.0 * a.sin()).round() as i64,
            )
        })
        .collect();
    let mut v: Vec<(i64, i64, i64)> = ring.iter().map(|&(x, y)| (x, y, 10)).collect();
    v.extend(ring.iter().map(|&(x, y)| (x, y, 0)));
    let mut f: Vec<Vec<usize>> = vec![(0..n).collect(), (n..2 * n).rev().collect()];
    for i in 0..n {
        let j = (i + 1) % n;
        let m = ((ring[i].0 + ring[j].0) / 2, (ring[i].1 + ring[j].1) / 2);
        let (mt, mb) = (v.len(), v.len() + 1);
        v.push((m.0, m.1, 10));
        v.push((m.0, m.1, 0));
        f.push(vec![i, n + i, mb, mt]);
        f.push(vec![mt, mb, n + j, j]);
    }
    let mut text = format!("OFF\n{} {} 0\n", v.len(), f.len());
    for (x, y, z) in v {
        text.push_str(&format!("{x} {y} {z}\n"));
    }
    for p in f {
        let list: Vec<String> = p.iter().map(usize::to_string).collect();
        text.push_str(&format!("{} {}\n", p.len(), list.join(" ")));
    }
    text
}

#[test]
fn many_t_junctions_and_large_broken_meshes_take_little_time() {
    let dir = scratch("repair", "many");
    std::fs::write(dir.join("prism.off"), split_wall_prism(240)).unwrap();
    let o = run_within(&["repair", "prism.off", "-o", "fixed.off"], &dir, 20);
    assert_eq!(o.code, 0, "{}", o.stderr);
    // Every cap edge split once: 240 on each cap.
    assert!(o.stdout.contains("T-junctions): 480 ("), "{}", o.stdout);
    // 3,000 separate triangles: refused (3,000 components) after the repair attempt, fast,
    // and plan's hint costs no more.
    let mut soup = String::from("OFF\n9000 3000 0\n");
    for t in 0..3000 {
        let x = 10 * t;
        soup.push_str(&format!("{x} 0 0\n{} 0 0\n{x} 1 0\n", x + 1));
    }
    for t in 0..3000 {
        soup.push_str(&format!("3 {} {} {}\n", 3 * t, 3 * t + 1, 3 * t + 2));
    }
    std::fs::write(dir.join("soup.off"), soup).unwrap();
    let o = run_within(&["repair", "soup.off", "-o", "soup-fixed.off"], &dir, 20);
    assert_eq!(o.code, 2, "{}", o.stderr);
    let o = run_within(&["plan", "soup.off", "--quiet"], &dir, 20);
    assert_eq!(o.code, 2, "{}", o.stderr);
}

#[test]
fn hull_makes_one_solid_of_a_convex_decomposition() {
    // A V-HACD decomposition from a robotics package (several closed convex pieces, refused
    // as it is): --hull writes the exact convex hull of all its vertices, which plans, is
    // convex, contains every input vertex (checked here independently: no vertex beyond a
    // face's plane) and says what it did in its report.
    let dir = scratch("repair", "hull");
    let input = repo("corpus/real/pybullet-lego_vhacd.obj");
    let input = input.to_str().unwrap();
    let o = run_in(&["plan", input, "--quiet"], &dir);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    let o = run_in(&["repair", input, "-o", "hull.off", "--hull"], &dir);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let report: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("hull.repair.json")).unwrap()).unwrap();
    assert_eq!(report["hull"]["input_vertices"], 1107);
    // A closed triangulated sphere with V corners has 2 V - 4 triangles (Euler); the
    // written mesh's corners are the hull's vertices, so its count is derived, not copied.
    let written = parsed(&dir.join("hull.off"));
    let triangles = report["hull"]["hull_triangles"].as_u64().unwrap() as usize;
    assert_eq!(written.polygons.len(), triangles);
    assert_eq!(triangles, 2 * written.vertices.len() - 4);
    assert!(
        stdout(&o).contains(&format!(
            "convex hull of the input's 1107 vertices (its 1882 polygons set aside): {triangles} \
             triangles, repaired as follows"
        )),
        "{}",
        stdout(&o)
    );
    let object =
        certify_grasp::grasp::faces::load_object(&dir.join("hull.off")).expect("the hull plans");
    let vertices = parsed(Path::new(input)).vertices;
    for face in &object.faces {
        for v in &vertices {
            // The inward normal: every vertex on its inner side or on the face's plane.
            assert!(!v.sub(&face.origin).dot(&face.normal).is_negative());
        }
    }
    let o = run_in(&["faces", "hull.off"], &dir);
    assert!(stdout(&o).contains("convex: yes"), "{}", stdout(&o));
    // A flat mesh has no solid hull: refused, nothing written.
    std::fs::write(
        dir.join("flat.off"),
        "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
    )
    .unwrap();
    let o = run_in(
        &["repair", "flat.off", "-o", "flat-hull.off", "--hull"],
        &dir,
    );
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("lie in one plane"), "{}", stderr(&o));
    assert!(!dir.join("flat-hull.off").exists());
}
