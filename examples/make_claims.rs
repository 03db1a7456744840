//! Regenerates the claims files in `corpus/claims/`: boundary cases of force closure with the
//! verdict the float test (`float::force_closure`, tolerance 1e-9) claims for each.
//!
//! `cargo run --release --example make_claims [OUT_DIR]` (default `corpus/claims`). Every
//! number is written as a decimal string; the float test reads it with `str::parse::<f64>`,
//! the exact oracle reads it exactly. Normal contacts get the float tool's own pyramid
//! (edges on the Coulomb cone) in the float test and the exact inscribed pyramid in the
//! oracle: that difference is one of the things the oracle exposes.

use certify_grasp::float::force_closure::{
    float_grasp_verdict, float_pyramid, FloatContact, DEFAULT_TOLERANCE,
};
use serde_json::{json, Value};
use std::path::PathBuf;

/// A contact as written in the file: decimal strings.
enum Spec {
    Normal([String; 3], [String; 3]),
    Edges([String; 3], Vec<[String; 3]>),
}

struct Case {
    name: String,
    mu: String,
    cone: usize,
    contacts: Vec<Spec>,
}

fn s(x: f64) -> String {
    // Shortest representation that reads back to the same double.
    format!("{x:?}")
}

fn v(x: f64, y: f64, z: f64) -> [String; 3] {
    [s(x), s(y), s(z)]
}

fn f(text: &str) -> f64 {
    text.parse().unwrap_or(f64::NAN)
}

fn floats(p: &[String; 3]) -> [f64; 3] {
    [f(&p[0]), f(&p[1]), f(&p[2])]
}

fn normal(p: [String; 3], n: [String; 3]) -> Spec {
    Spec::Normal(p, n)
}

impl Case {
    fn new(name: &str, mu: &str, cone: usize, contacts: Vec<Spec>) -> Case {
        Case {
            name: name.to_string(),
            mu: mu.to_string(),
            cone,
            contacts,
        }
    }

    fn float_contacts(&self) -> Vec<FloatContact> {
        self.contacts
            .iter()
            .map(|c| match c {
                Spec::Normal(p, n) => FloatContact {
                    point: floats(p),
                    edges: float_pyramid(floats(n), f(&self.mu), self.cone),
                },
                Spec::Edges(p, edges) => FloatContact {
                    point: floats(p),
                    edges: edges.iter().map(floats).collect(),
                },
            })
            .collect()
    }

    fn to_json(&self) -> Value {
        let contacts: Vec<Value> = self
            .contacts
            .iter()
            .map(|c| match c {
                Spec::Normal(p, n) => json!({"point": p, "normal": n}),
                Spec::Edges(p, e) => json!({"point": p, "edges": e}),
            })
            .collect();
        let report = float_grasp_verdict(&self.float_contacts(), DEFAULT_TOLERANCE);
        let (claim, quality) = match report {
            Ok(r) => (r.verdict.name().to_string(), r.margin),
            Err(e) => {
                eprintln!("{}: float test failed: {e}; claiming none", self.name);
                ("none".to_string(), 0.0)
            }
        };
        json!({
            "name": self.name,
            "claim": claim,
            "quality": quality,
            "mu": self.mu,
            "cone": self.cone,
            "contacts": contacts,
        })
    }
}

/// The regular tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1), scaled by `scale` and
/// moved by `shift`: the face opposite vertex v has centre shift - scale v / 3 and inward
/// normal v.
fn tetrahedron(scale: f64, shift: f64) -> Vec<Spec> {
    let vs = [
        [1.0, 1.0, 1.0],
        [1.0, -1.0, -1.0],
        [-1.0, 1.0, -1.0],
        [-1.0, -1.0, 1.0],
    ];
    vs.iter()
        .map(|w| {
            let p = |i: usize| shift - scale * w[i] / 3.0;
            normal(v(p(0), p(1), p(2)), v(w[0], w[1], w[2]))
        })
        .collect()
}

/// Four contacts at (+-1, 0, 0), (0, +-1, 0) whose normals -p + tilt t (t = p turned by 90
/// degrees about z) lean the same way: for tilt = mu the radial direction -p, the only one
/// that can balance the moments about z, lies exactly on each Coulomb cone's boundary.
fn pinwheel(tilt: f64, shift: f64) -> Vec<Spec> {
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]]
        .iter()
        .map(|&[x, y]| {
            let n = [-x - tilt * y, -y + tilt * x];
            normal(v(x + shift, y + shift, shift), v(n[0], n[1], 0.0))
        })
        .collect()
}

fn pinwheel_edges(mu: f64, m: usize) -> Vec<Spec> {
    pinwheel(mu, 0.0)
        .into_iter()
        .map(|c| match c {
            Spec::Normal(p, n) => {
                let edges = float_pyramid(floats(&n), mu, m)
                    .iter()
                    .map(|e| v(e[0], e[1], e[2]))
                    .collect();
                Spec::Edges(p, edges)
            }
            other => other,
        })
        .collect()
}

fn antipodal(dy: f64, ny: f64) -> Vec<Spec> {
    vec![
        normal(v(0.0, 0.5, 0.5), v(1.0, ny, 0.0)),
        normal(v(1.0, 0.5 + dy, 0.5), v(-1.0, 0.0, 0.0)),
    ]
}

fn boundary() -> Vec<Case> {
    vec![
        Case::new(
            "pinwheel, force on the cone boundary",
            "0.5",
            4,
            pinwheel(0.5, 0.0),
        ),
        Case::new("pinwheel, boundary, 8-sided", "0.5", 8, pinwheel(0.5, 0.0)),
        Case::new("pinwheel, boundary, mu 0.1", "0.1", 4, pinwheel(0.1, 0.0)),
        Case::new(
            "pinwheel, tilt 1e-12 inside the cone",
            "0.5",
            4,
            pinwheel(0.5 - 1e-12, 0.0),
        ),
        Case::new(
            "pinwheel, tilt 1e-12 outside the cone",
            "0.5",
            4,
            pinwheel(0.5 + 1e-12, 0.0),
        ),
        Case::new(
            "pinwheel, the float tool's own boundary edges",
            "0.5",
            4,
            pinwheel_edges(0.5, 4),
        ),
        Case::new(
            "pinwheel, the float tool's own boundary edges, 6-sided",
            "0.5",
            6,
            pinwheel_edges(0.5, 6),
        ),
    ]
}

fn marginal() -> Vec<Case> {
    let mut doubled = antipodal(0.0, 0.0);
    doubled.extend(antipodal(0.0, 0.0));
    let coplanar = vec![
        normal(v(0.0, 0.5, 0.5), v(1.0, 0.0, 0.0)),
        normal(v(1.0, 0.5, 0.5), v(-1.0, 0.0, 0.0)),
        normal(v(0.5, 0.0, 0.5), v(0.0, 1.0, 0.0)),
        normal(v(0.5, 1.0, 0.5), v(0.0, -1.0, 0.0)),
    ];
    let vertical = vec![
        normal(v(0.25, 0.5, 1.0), v(0.0, 0.0, -1.0)),
        normal(v(0.75, 0.5, 1.0), v(0.0, 0.0, -1.0)),
        normal(v(0.25, 0.5, 0.0), v(0.0, 0.0, 1.0)),
        normal(v(0.75, 0.5, 0.0), v(0.0, 0.0, 1.0)),
    ];
    let one_face = vec![
        normal(v(0.25, 0.25, 0.0), v(0.0, 0.0, 1.0)),
        normal(v(0.75, 0.25, 0.0), v(0.0, 0.0, 1.0)),
        normal(v(0.5, 0.75, 0.0), v(0.0, 0.0, 1.0)),
    ];
    vec![
        Case::new(
            "cube, two antipodal contacts",
            "0.5",
            4,
            antipodal(0.0, 0.0),
        ),
        Case::new(
            "cube, antipodal contacts, mu 1e-12",
            "1e-12",
            4,
            antipodal(0.0, 0.0),
        ),
        Case::new("cube, antipodal pair twice", "0.5", 4, doubled),
        Case::new(
            "cube, four coplanar contacts at mid-height",
            "0.5",
            4,
            coplanar,
        ),
        Case::new(
            "cube, four coplanar contacts on top and bottom",
            "0.5",
            4,
            vertical,
        ),
        Case::new("cube, three contacts on one face", "0.5", 4, one_face),
    ]
}

fn degenerate() -> Vec<Case> {
    let mut third = antipodal(0.0, 0.0);
    third.push(normal(v(1.0, 0.5 + 1e-12, 0.5), v(-1.0, 0.0, 0.0)));
    let mut third_z = antipodal(0.0, 0.0);
    third_z.push(normal(v(1.0, 0.5, 0.5 + 1e-12), v(-1.0, 0.0, 0.0)));
    let mut tetra_twin = tetrahedron(1.0, 0.0);
    tetra_twin.push(normal(
        v(-1.0 / 3.0 + 1e-12, -1.0 / 3.0, -1.0 / 3.0),
        v(1.0, 1.0, 1.0),
    ));
    vec![
        Case::new(
            "cube, antipodal pair plus a contact 1e-12 away in y",
            "0.5",
            4,
            third,
        ),
        Case::new(
            "cube, antipodal pair plus a contact 1e-12 away in z",
            "0.5",
            4,
            third_z,
        ),
        Case::new(
            "cube, antipodal pair, second contact moved 1e-12",
            "0.5",
            4,
            antipodal(1e-12, 0.0),
        ),
        Case::new(
            "cube, antipodal pair, normal off by 1e-12",
            "0.5",
            4,
            antipodal(0.0, 1e-12),
        ),
        Case::new(
            "tetrahedron face centres plus a twin contact 1e-12 away",
            "0.5",
            4,
            tetra_twin,
        ),
        Case::new(
            "tetrahedron face centres, mu 1e-9",
            "1e-9",
            4,
            tetrahedron(1.0, 0.0),
        ),
    ]
}

fn large() -> Vec<Case> {
    vec![
        Case::new("tetrahedron face centres", "0.5", 4, tetrahedron(1.0, 0.0)),
        Case::new("tetrahedron scaled by 1e6", "0.5", 4, tetrahedron(1e6, 0.0)),
        Case::new(
            "tetrahedron moved by (1e6, 1e6, 1e6)",
            "0.5",
            4,
            tetrahedron(1.0, 1e6),
        ),
        Case::new(
            "tetrahedron moved by 1e6, mu 1e-3",
            "0.001",
            4,
            tetrahedron(1.0, 1e6),
        ),
        Case::new(
            "pinwheel on the cone boundary, moved by 1e6",
            "0.5",
            4,
            pinwheel(0.5, 1e6),
        ),
        Case::new(
            "cube antipodal pair, moved by 1e6",
            "0.5",
            4,
            antipodal(0.0, 0.0)
                .into_iter()
                .map(|c| match c {
                    Spec::Normal(p, n) => {
                        let q = floats(&p);
                        normal(v(q[0] + 1e6, q[1] + 1e6, q[2] + 1e6), n)
                    }
                    other => other,
                })
                .collect(),
        ),
    ]
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .map_or_else(|| PathBuf::from("corpus/claims"), PathBuf::from);
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!("{}: {e}", out.display());
        std::process::exit(2);
    }
    let files = [
        ("boundary", boundary()),
        ("marginal", marginal()),
        ("degenerate", degenerate()),
        ("large", large()),
    ];
    for (stem, cases) in files {
        let grasps: Vec<Value> = cases.iter().map(Case::to_json).collect();
        let doc = json!({
            "tool": format!("certify-grasp float_fc (good_lp + minilp), tolerance {DEFAULT_TOLERANCE:e}"),
            "grasps": grasps,
        });
        let path = out.join(format!("{stem}.json"));
        let text = serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n";
        if let Err(e) = std::fs::write(&path, text) {
            eprintln!("{}: {e}", path.display());
            std::process::exit(2);
        }
        for g in &grasps {
            println!("{stem}: {}: float claims {}", g["name"], g["claim"]);
        }
    }
}
