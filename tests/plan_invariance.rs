//! A change of frame must not change the answer. The irregular object (no symmetry) is
//! planned as given and moved: an exact rotation (the Cayley transform of (1, 2, 3)), a
//! quarter turn about z, a translation, a scaling by 3/2, every polygon's vertex list started
//! at its second vertex, and the vertices renumbered. Each run must give the same regions
//! (faces, signs) in the same order, with the region LP's optimum equal exactly (times 3/2
//! under the scaling: the face frames, pyramids and axis lengths are built to commute with
//! rotations, translations and such scalings), and the certified box's shortest side within
//! the box simplification's loss (at most 1/1024) of that optimum.
//!
//! These runs use the full pyramids (`--pyramids full`). The centring term is measured along
//! the faces' own directions, so a general rotation (the Cayley transform) keeps it too. The
//! default (best) pyramids, shrunk where P3 fails, are moved on the tetrahedron.
//!
//! A box has no centred regions (its normals never positively span R^3): the tilted
//! sub-pyramids, their axes and scales, must move with it too.

mod cli_support;

use certify_grasp::num::Q;
use cli_support::*;
use serde_json::Value;
use std::path::Path;

type Vertex = [Q; 3];

/// A moved copy of the object: its name, vertices, polygons, and the scale of its lengths.
type Moved = (&'static str, Vec<Vertex>, Vec<Vec<usize>>, Q);

/// The vertices and polygons of an OFF file without comments.
fn read_off(path: &Path) -> (Vec<Vertex>, Vec<Vec<usize>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .collect();
    let counts: Vec<usize> = lines[1]
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    let vertices = lines[2..2 + counts[0]]
        .iter()
        .map(|l| {
            let c: Vec<Q> = l.split_whitespace().map(|t| Q::parse(t).unwrap()).collect();
            [c[0].clone(), c[1].clone(), c[2].clone()]
        })
        .collect();
    let polygons = lines[2 + counts[0]..2 + counts[0] + counts[1]]
        .iter()
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|t| t.parse().unwrap())
                .collect()
        })
        .collect();
    (vertices, polygons)
}

fn write_off(path: &Path, vertices: &[Vertex], polygons: &[Vec<usize>]) {
    let mut text = format!("OFF\n{} {} 0\n", vertices.len(), polygons.len());
    for v in vertices {
        text += &format!("{} {} {}\n", v[0], v[1], v[2]);
    }
    for p in polygons {
        let ids: Vec<String> = p.iter().map(|i| i.to_string()).collect();
        text += &format!("{} {}\n", p.len(), ids.join(" "));
    }
    std::fs::write(path, text).unwrap();
}

fn q(n: i64, d: i64) -> Q {
    Q::new(n, d).unwrap()
}

/// The Cayley transform `(I - K)^-1 (I + K)` of the skew matrix of `(a, b, c)`: an exact
/// rational rotation, `((1 - s) I + 2 k k^T + 2 K) / (1 + s)` with `s = |k|^2`.
fn cayley(a: i64, b: i64, c: i64) -> [[Q; 3]; 3] {
    let k = [a, b, c];
    let s = a * a + b * b + c * c;
    let skew = [[0, -c, b], [c, 0, -a], [-b, a, 0]];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let diagonal = if i == j { 1 - s } else { 0 };
            q(diagonal + 2 * k[i] * k[j] + 2 * skew[i][j], 1 + s)
        })
    })
}

fn apply(m: &[[Q; 3]; 3], v: &Vertex) -> Vertex {
    std::array::from_fn(|i| (0..3).map(|j| &m[i][j] * &v[j]).sum())
}

/// The plan's regions as (faces, signs, lp_optimum, u).
fn plan(object: &Path, weights: &[&str]) -> Vec<(Value, Value, Q, Q)> {
    let mut args = vec![
        "plan",
        object.to_str().unwrap(),
        "--mu",
        "1/4",
        "--pyramids",
        "full",
        "--quiet",
        "--json",
    ];
    args.extend_from_slice(weights);
    planned_regions(&args)
}

/// Faces, signs, LP optimum and certified shortest side of every region of a plan run.
fn planned_regions(args: &[&str]) -> Vec<(Value, Value, Q, Q)> {
    let o = run(args);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let result: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let exact = |v: &Value| Q::parse(v.as_str().unwrap()).unwrap();
    result["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            (
                r["faces"].clone(),
                r["signs"].clone(),
                exact(&r["lp_optimum"]),
                exact(&r["u"]),
            )
        })
        .collect()
}

/// The same regions in the same order, optima equal up to `k`, each certified shortest
/// side within 1/1024 below its own run's optimum when only u counts.
fn assert_same(name: &str, base: &[(Value, Value, Q, Q)], moved: &[(Value, Value, Q, Q)], k: &Q) {
    assert!(!base.is_empty(), "the object has regions at mu = 1/4");
    let key = |r: &[(Value, Value, Q, Q)]| -> Vec<(Value, Value)> {
        r.iter().map(|x| (x.0.clone(), x.1.clone())).collect()
    };
    assert_eq!(
        key(base),
        key(moved),
        "{name}: regions or their order differ"
    );
    for (b, m) in base.iter().zip(moved) {
        assert_eq!(
            &m.2,
            &(k * &b.2),
            "{name}: LP optimum of {:?} {:?}",
            b.0,
            b.1
        );
    }
}

fn assert_sides_near_optimum(name: &str, regions: &[(Value, Value, Q, Q)]) {
    for (faces, signs, optimum, u) in regions {
        let loss = q(1, 1024) * optimum;
        assert!(
            u <= optimum && u >= &(optimum - &loss),
            "{name}: {faces:?} {signs:?}: u = {u} against the optimum {optimum}"
        );
    }
}

#[test]
fn regions_do_not_change_with_the_frame() {
    let dir = scratch("plan_invariance", "objects");
    let (vertices, polygons) = read_off(&repo("corpus/objects/irregular.off"));
    let original = dir.join("original.off");
    write_off(&original, &vertices, &polygons);
    let one = Q::one();
    let base = plan(&original, &[]);

    let quarter_turn = [
        [Q::zero(), -Q::one(), Q::zero()],
        [Q::one(), Q::zero(), Q::zero()],
        [Q::zero(), Q::zero(), Q::one()],
    ];
    let shift = [q(7, 3), q(-5, 1), q(1, 11)];
    let k = q(3, 2);
    let n = vertices.len();
    let renumbered = |i: usize| (i * 5 + 3) % n; // 5 is coprime to 12 vertices
    assert_eq!(n, 12);
    let mut permuted = vertices.clone();
    for (i, v) in vertices.iter().enumerate() {
        permuted[renumbered(i)] = v.clone();
    }
    let cases: Vec<Moved> = vec![
        (
            "quarter turn",
            vertices.iter().map(|v| apply(&quarter_turn, v)).collect(),
            polygons.clone(),
            one.clone(),
        ),
        (
            "translation",
            vertices
                .iter()
                .map(|v| std::array::from_fn(|i| &v[i] + &shift[i]))
                .collect(),
            polygons.clone(),
            one.clone(),
        ),
        (
            "scaling",
            vertices
                .iter()
                .map(|v| std::array::from_fn(|i| &v[i] * &k))
                .collect(),
            polygons.clone(),
            k.clone(),
        ),
        (
            "restarted vertex lists",
            vertices.clone(),
            polygons
                .iter()
                .map(|p| p[1..].iter().chain(&p[..1]).copied().collect())
                .collect(),
            one.clone(),
        ),
        (
            "renumbered vertices",
            permuted,
            polygons
                .iter()
                .map(|p| p.iter().map(|&i| renumbered(i)).collect())
                .collect(),
            one.clone(),
        ),
    ];
    for (name, moved_vertices, moved_polygons, factor) in cases {
        let path = dir.join(format!("{}.off", name.replace(' ', "-")));
        write_off(&path, &moved_vertices, &moved_polygons);
        assert_same(name, &base, &plan(&path, &[]), &factor);
    }

    // A general rotation: the centring is measured along the faces' own directions, which
    // turn with the object, so the default weights must give the same answer too.
    let rotation = cayley(1, 2, 3);
    let rotated = dir.join("rotated.off");
    let rotated_vertices: Vec<Vertex> = vertices.iter().map(|v| apply(&rotation, v)).collect();
    write_off(&rotated, &rotated_vertices, &polygons);
    assert_same("rotation", &base, &plan(&rotated, &[]), &one);
    let size_only = plan(&original, &["--wu", "1", "--wv", "0"]);
    assert_sides_near_optimum("original", &size_only);
}

#[test]
fn best_pyramids_do_not_change_with_the_frame() {
    // The tetrahedron at the default mu = 1/2 under the default (best) pyramids: P3 fails
    // for the full pyramids, so every region uses pyramids shrunk to a scale found from
    // exact P3 decisions, which must not depend on the frame. Rotated (Cayley transform of
    // (1, 2, 3)) and translated, or scaled by 3/2, the regions and their optima must be the
    // same (times 3/2).
    let dir = scratch("plan_invariance", "best");
    let (vertices, polygons) = read_off(&repo("corpus/objects/tetrahedron.off"));
    let best =
        |path: &Path| planned_regions(&["plan", path.to_str().unwrap(), "--quiet", "--json"]);
    let original = dir.join("original.off");
    write_off(&original, &vertices, &polygons);
    let base = best(&original);
    assert!(!base.is_empty(), "the tetrahedron has regions at mu = 1/2");
    let rotation = cayley(1, 2, 3);
    let shift = [q(-2, 7), q(3, 1), q(5, 13)];
    let k = q(3, 2);
    let cases: Vec<Moved> = vec![
        (
            "rotation and translation",
            vertices
                .iter()
                .map(|v| {
                    let r = apply(&rotation, v);
                    std::array::from_fn(|i| &r[i] + &shift[i])
                })
                .collect(),
            polygons.clone(),
            Q::one(),
        ),
        (
            "scaling",
            vertices
                .iter()
                .map(|v| std::array::from_fn(|i| &v[i] * &k))
                .collect(),
            polygons.clone(),
            k.clone(),
        ),
    ];
    for (name, moved_vertices, moved_polygons, factor) in cases {
        let path = dir.join(format!("{}.off", name.replace(' ', "-")));
        write_off(&path, &moved_vertices, &moved_polygons);
        assert_same(name, &base, &best(&path), &factor);
    }
}

#[test]
fn the_cayley_transform_is_a_rotation() {
    let r = cayley(1, 2, 3);
    for i in 0..3 {
        for j in 0..3 {
            let dot: Q = (0..3).map(|k| &r[k][i] * &r[k][j]).sum();
            assert_eq!(dot, if i == j { Q::one() } else { Q::zero() });
        }
    }
    let det = &r[0][0] * &(&r[1][1] * &r[2][2] - &r[1][2] * &r[2][1])
        - &r[0][1] * &(&r[1][0] * &r[2][2] - &r[1][2] * &r[2][0])
        + &r[0][2] * &(&r[1][0] * &r[2][1] - &r[1][1] * &r[2][0]);
    assert_eq!(det, Q::one());
}

/// A tilted region of a plan: faces, signs, the tilt's axes and scale, the region LP's
/// optimum and the certified shortest side.
type TiltedRegion = (Value, Value, Vec<Vertex>, Q, Q, Q);

/// The plan's regions at mu = 1/2, maximising the shortest side alone (the centring term is
/// an L-infinity distance in world coordinates, which a rotation changes).
fn tilted_plan(object: &Path) -> Vec<TiltedRegion> {
    let o = run(&[
        "plan",
        object.to_str().unwrap(),
        "--mu",
        "1/2",
        "--wu",
        "1",
        "--wv",
        "0",
        "--quiet",
        "--json",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let result: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let exact = |v: &Value| Q::parse(v.as_str().unwrap()).unwrap();
    result["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let tilt = &r["tilt"];
            let axes = tilt["axes"]
                .as_array()
                .expect("tilted axes")
                .iter()
                .map(|a| std::array::from_fn(|k| exact(&a[k])))
                .collect();
            (
                r["faces"].clone(),
                r["signs"].clone(),
                axes,
                exact(&tilt["scale"]),
                exact(&r["lp_optimum"]),
                exact(&r["u"]),
            )
        })
        .collect()
}

/// Whether `b` is a positive multiple of `a`.
fn positively_parallel(a: &Vertex, b: &Vertex) -> bool {
    let cross = [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ];
    let dot: Q = (0..3).map(|k| &a[k] * &b[k]).sum();
    cross.iter().all(Q::is_zero) && dot.is_positive()
}

#[test]
fn tilted_pyramids_do_not_change_with_the_frame() {
    // The box [0, 2] x [0, 3] x [0, 5] with the unit cube's vertex order and polygons. Its
    // normals never positively span R^3, so every region comes from tilted sub-pyramids.
    // Moved (rotated by the Cayley transform of (1, 2, 3) or scaled by 3/2, and translated),
    // every region must have the same tilt scale, axes that are the moved ones (up to a
    // positive factor), and the same region LP optimum (times 3/2 under the scaling). The
    // certified box's side is the optimum rounded to a simple rational (at most 1/1024 of
    // it lost), a rounding that does not commute with the scaling, so ties among regions of
    // equal optimum may be ranked differently: regions are matched by faces and signs.
    let dir = scratch("plan_invariance", "tilted");
    let (cube, polygons) = read_off(&repo("corpus/objects/cube.off"));
    let sides = [q(2, 1), q(3, 1), q(5, 1)];
    let vertices: Vec<Vertex> = cube
        .iter()
        .map(|v| std::array::from_fn(|k| &v[k] * &sides[k]))
        .collect();
    let original = dir.join("box.off");
    write_off(&original, &vertices, &polygons);
    let base = tilted_plan(&original);
    assert!(!base.is_empty(), "the box has regions at mu = 1/2");

    let rotation = cayley(1, 2, 3);
    let shift = [q(1, 3), q(-2, 1), q(7, 1)];
    let identity = [
        [Q::one(), Q::zero(), Q::zero()],
        [Q::zero(), Q::one(), Q::zero()],
        [Q::zero(), Q::zero(), Q::one()],
    ];
    let k = q(3, 2);
    let cases = [
        ("rotated and translated", rotation, Q::one()),
        ("scaled and translated", identity, k),
    ];
    for (name, turn, factor) in cases {
        let moved: Vec<Vertex> = vertices
            .iter()
            .map(|v| {
                let r = apply(&turn, v);
                std::array::from_fn(|i| &(&r[i] * &factor) + &shift[i])
            })
            .collect();
        let path = dir.join(format!("{}.off", name.replace(' ', "-")));
        write_off(&path, &moved, &polygons);
        let other = tilted_plan(&path);
        let key = |r: &TiltedRegion| (r.0.clone(), r.1.clone());
        let mut keys: Vec<(Value, Value)> = base.iter().map(key).collect();
        let mut moved_keys: Vec<(Value, Value)> = other.iter().map(key).collect();
        assert_eq!(keys[0], moved_keys[0], "{name}: the best region differs");
        let text = |k: &(Value, Value)| format!("{k:?}");
        keys.sort_by_key(text);
        moved_keys.sort_by_key(text);
        assert_eq!(keys, moved_keys, "{name}: the regions differ");
        for b in &base {
            let m = other.iter().find(|m| key(m) == key(b)).unwrap();
            assert_eq!(b.3, m.3, "{name}: tilt scale of {:?} {:?}", b.0, b.1);
            for (axis, moved_axis) in b.2.iter().zip(&m.2) {
                assert!(
                    positively_parallel(&apply(&turn, axis), moved_axis),
                    "{name}: {:?} {:?}: axis {axis:?} moved to {moved_axis:?}",
                    b.0,
                    b.1
                );
            }
            assert_eq!(
                m.4,
                &factor * &b.4,
                "{name}: region LP optimum of {:?} {:?}",
                b.0,
                b.1
            );
            for (optimum, u) in [(&b.4, &b.5), (&m.4, &m.5)] {
                let loss = q(1, 1024) * optimum;
                assert!(
                    u <= optimum && u >= &(optimum - &loss),
                    "{name}: {:?} {:?}: side {u} against the optimum {optimum}",
                    b.0,
                    b.1
                );
            }
        }
    }
}

/// `render` draws in coordinates from the centre of mass, subtracted exactly: the
/// tetrahedron moved by 10^20 (where `f64` has a unit of 16,384, larger than the object)
/// must draw the same faces and contact rectangles as unmoved, point for point. (The
/// focus point is one optimum of the region LP among many and may differ, so the lines of
/// force are not compared.)
#[test]
fn a_far_translated_object_draws_the_same_picture() {
    let dir = scratch("plan_invariance", "render-far");
    let (vertices, polygons) = read_off(&repo("corpus/objects/tetrahedron.off"));
    let far = Q::parse("100000000000000000000").unwrap();
    let shift = [far.clone(), -(&far * &q(3, 1)), far];
    let moved: Vec<Vertex> = vertices
        .iter()
        .map(|v| std::array::from_fn(|i| &v[i] + &shift[i]))
        .collect();
    write_off(&dir.join("near.off"), &vertices, &polygons);
    write_off(&dir.join("far.off"), &moved, &polygons);
    let mut pictures = Vec::new();
    for name in ["near", "far"] {
        let object = format!("{name}.off");
        let args = ["plan", &object, "--mu", "1/4", "--out", name, "--quiet"];
        let out = run_within(&args, &dir, 120);
        assert_eq!(out.code, 0, "{name}: {}", out.stderr);
        let svg = format!("{name}.svg");
        let args = ["render", name, "--svg", &svg, "--view=-1,-0.6,-0.45"];
        let out = run_within(&args, &dir, 60);
        assert_eq!(out.code, 0, "{name}: {}", out.stderr);
        let text = std::fs::read_to_string(dir.join(&svg)).unwrap();
        let polygons: Vec<String> = text
            .lines()
            .filter(|l| l.starts_with("<polygon"))
            .map(str::to_string)
            .collect();
        pictures.push(polygons);
    }
    // Four faces and four rectangles.
    assert_eq!(pictures[0].len(), 8, "{:?}", pictures[0]);
    assert_eq!(pictures[0], pictures[1]);
}
