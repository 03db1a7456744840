//! Boxes, prisms and frusta: their face normals never positively span R^3, so pyramids
//! centred on the normals never satisfy P3; tilted sub-pyramids (`--tilt`, on by default for
//! such objects) give them regions. Every region's proof must pass the independent checker,
//! and the best region's shortest side must be at least 1% of the smallest face's width.

mod cli_support;

use certify_grasp::check::check_file;
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use cli_support::*;
use proptest::prelude::*;
use serde_json::Value;
use std::path::Path;

/// `plan OBJECT --mu MU --out DIR` (and `extra`), its result.json.
fn plan(object: &Path, mu: &str, out: &Path, extra: &[&str]) -> Value {
    let mut args = vec![
        "plan",
        object.to_str().unwrap(),
        "--mu",
        mu,
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = run(&args);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    serde_json::from_slice(&std::fs::read(out.join("result.json")).unwrap()).unwrap()
}

/// Every written proof of the result passes the checker; returns how many.
fn proofs_verify(out: &Path, result: &Value) -> usize {
    let regions = result["regions"].as_array().unwrap();
    for region in regions {
        let proof = out.join(region["proof"].as_str().expect("a proof per region"));
        let report = check_file(&proof, None)
            .unwrap_or_else(|failure| panic!("{}: {failure}", proof.display()));
        assert!(
            report.claims[0].contains("equilibrium"),
            "{:?}",
            report.claims
        );
    }
    regions.len()
}

/// The smallest width of a face of the object: for each convex face the least, over its
/// edges, of the largest distance of a corner from the edge's line (a convex polygon's
/// width is attained along one of its edges). In floats: a test's yardstick only.
fn smallest_face_width(object: &Object) -> f64 {
    let f = |q: &Q| q.to_f64();
    let mut smallest = f64::INFINITY;
    for face in &object.faces {
        let c: Vec<[f64; 3]> = face.corners.iter().map(|p| p.0.each_ref().map(f)).collect();
        let n = c.len();
        let mut width = f64::INFINITY;
        for k in 0..n {
            let (p, q) = (c[k], c[(k + 1) % n]);
            let e = [q[0] - p[0], q[1] - p[1], q[2] - p[2]];
            let len = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
            let far = c
                .iter()
                .map(|x| {
                    let d = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
                    let cross = [
                        d[1] * e[2] - d[2] * e[1],
                        d[2] * e[0] - d[0] * e[2],
                        d[0] * e[1] - d[1] * e[0],
                    ];
                    (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt() / len
                })
                .fold(0.0, f64::max);
            width = width.min(far);
        }
        smallest = smallest.min(width);
    }
    smallest
}

fn best_shortest_side(result: &Value) -> f64 {
    result["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| Q::parse(r["u"].as_str().unwrap()).unwrap().to_f64())
        .fold(0.0, f64::max)
}

#[test]
fn the_cube_is_held_on_four_side_faces_with_tilted_pyramids() {
    // The grasp: on the faces +x, -x, +y, -y of the unit cube, forces (-1, 0, t),
    // (1, 0, t), (0, -1, -t), (0, 1, -t) with 0 < t < mu sum to zero and positively span
    // R^3. The cube's faces x = 0, x = 1, y = 0, y = 1 are found by their normals.
    let dir = scratch("plan_boxes", "cube");
    let cube = repo("corpus/objects/cube.off");
    let object = load_object(&cube).unwrap();
    let by_normal = |n: [i64; 3]| {
        object
            .faces
            .iter()
            .position(|f| f.normal.0.each_ref().map(|q| q.clone()) == n.map(Q::from_int))
            .unwrap()
    };
    let mut sides = [
        by_normal([1, 0, 0]),
        by_normal([-1, 0, 0]),
        by_normal([0, 1, 0]),
        by_normal([0, -1, 0]),
    ];
    sides.sort_unstable();
    let result = plan(&cube, "1/2", &dir, &[]);
    assert!(result["summary"]["p3_holds"] == 0 && result["summary"]["p3_tilted"] == 15);
    let regions = result["regions"].as_array().unwrap();
    let side_region = regions
        .iter()
        .find(|r| r["faces"] == serde_json::json!(sides))
        .expect("a region on the four side faces");
    assert!(side_region["tilt"]["axes"].as_array().unwrap().len() == 4);
    // Proved, in force closure (the cube is convex and its rectangles stay off the edges).
    let proof = dir.join(side_region["proof"].as_str().unwrap());
    let report = check_file(&proof, None).unwrap();
    assert!(
        report.claims[0].contains("force closure"),
        "{:?}",
        report.claims
    );
    assert!(proofs_verify(&dir, &result) > 0);
    assert!(best_shortest_side(&result) >= 0.01 * smallest_face_width(&object));
    // The picture says that the pyramids are tilted and draws their axes.
    let rank = side_region["rank"].as_u64().unwrap().to_string();
    let svg = dir.join("side.svg");
    let o = run(&[
        "render",
        dir.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--region",
        &rank,
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let svg = std::fs::read_to_string(&svg).unwrap();
    assert!(svg.contains("tilted sub-pyramids"), "{svg}");
    // The four axes take two caption lines, so that they fit the picture's width.
    let lines: Vec<&str> = svg.lines().collect();
    let at = lines
        .iter()
        .position(|l| l.contains(">axes F"))
        .unwrap_or_else(|| panic!("no tilt axes in\n{svg}"));
    let caption = format!("{} {}", lines[at], lines.get(at + 1).unwrap_or(&""));
    for line in &lines[at..(at + 2).min(lines.len())] {
        assert!(
            line.len() < 150,
            "a caption line too long for the width: {line}"
        );
    }
    for face in sides {
        assert!(caption.contains(&format!("F{face} (")), "{caption}");
    }
    assert_eq!(svg.matches("stroke-dasharray=\"1 3\"").count(), 4, "{svg}");
    // With centred pyramids only there is no region, and the answer says why.
    let never = run(&[
        "plan",
        cube.to_str().unwrap(),
        "--mu",
        "1/2",
        "--quiet",
        "--pyramids",
        "full",
    ]);
    let answer = stdout(&never);
    assert!(
        answer.contains("fail P3 for 15 of 15 quadruples"),
        "{answer}"
    );
    assert!(
        answer.contains("tilted sub-pyramids (--pyramids best"),
        "{answer}"
    );
}

#[test]
fn prisms_and_frusta_get_proved_regions() {
    for name in ["prism.off", "l-prism.off", "frustum.off", "thin-plate.off"] {
        let dir = scratch("plan_boxes", name);
        let path = repo("corpus/objects").join(name);
        let result = plan(&path, "1/2", &dir, &["--top", "3"]);
        let count = proofs_verify(&dir, &result);
        assert!(count > 0, "{name}: no region");
        let object = load_object(&path).unwrap();
        let (best, width) = (best_shortest_side(&result), smallest_face_width(&object));
        assert!(
            best >= 0.01 * width,
            "{name}: best side {best}, face width {width}"
        );
    }
}

#[test]
fn faces_on_one_side_cannot_balance_and_the_answer_says_so() {
    // A square pyramid: its four slanted faces have inward normals 45 degrees below the
    // horizontal, so at mu = 1/10 (cones of 5.7 degrees, 8 for the circumscribed ones) every
    // force in their cones points down and none sum to zero: the LP proves that no
    // pyramids inside the cones, tilted or not, satisfy P3 for that quadruple.
    let dir = scratch("plan_boxes", "pyramid");
    let path = dir.join("pyramid.off");
    std::fs::write(
        &path,
        "OFF\n5 5 0\n-1 -1 0\n1 -1 0\n1 1 0\n-1 1 0\n0 0 1\n\
         4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n",
    )
    .unwrap();
    let o = run(&[
        "plan",
        path.to_str().unwrap(),
        "--mu",
        "1/10",
        "--quiet",
        "--json",
        "--pyramids",
        "tilted",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let result: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(
        result["summary"]["tilt_impossible"].as_u64().unwrap() >= 1,
        "{result}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3))]

    /// Boxes of random rational sides and random mu: every region planned (the best three)
    /// has a proof the checker accepts.
    #[test]
    fn random_boxes_get_proved_regions(
        sides in prop::array::uniform3((1i64..=6, 1i64..=3)),
        mu in prop::sample::select(vec!["1/3", "1/2", "2/3", "1"]),
    ) {
        let [a, b, c] = sides.map(|(n, d)| Q::new(n, d).unwrap());
        let name = format!("box-{a}-{b}-{c}-{mu}").replace('/', "_");
        let dir = scratch("plan_boxes", &name);
        let path = dir.join("box.off");
        let v = |x: &Q, y: &Q, z: &Q| format!("{x} {y} {z}\n");
        let z = Q::zero();
        let mut text = String::from("OFF\n8 6 0\n");
        for x in [&z, &a] {
            for y in [&z, &b] {
                for w in [&z, &c] {
                    text += &v(x, y, w);
                }
            }
        }
        // Vertex 4x + 2y + z; outward counter-clockwise quads.
        text += "4 0 1 3 2\n4 4 6 7 5\n4 0 4 5 1\n4 2 3 7 6\n4 0 2 6 4\n4 1 5 7 3\n";
        std::fs::write(&path, text).unwrap();
        let out = dir.join("out");
        let result = plan(&path, mu, &out, &["--top", "3"]);
        prop_assert!(proofs_verify(&out, &result) > 0, "{name}: no region");
    }
}
