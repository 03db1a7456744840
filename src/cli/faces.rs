//! `certify-grasp faces OBJECT [--json]`: the object's convex faces with their inward
//! normals and parametrisations, its convexity and centre of mass, all exact.

use super::{CliResult, Outcome};
use crate::grasp::faces::load_object;
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use clap::Args;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct FacesArgs {
    /// The object (.off, .obj, .ply or .stl).
    pub input: PathBuf,
    /// Print JSON instead of text (rationals as "p/q" strings).
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: FacesArgs) -> CliResult {
    let object = load_object(&args.input)?;
    let out = if args.json {
        let s = serde_json::to_string_pretty(&object_json(&args.input, &object))?;
        format!("{}\n", crate::io::printable_json(&s))
    } else {
        object_text(&args.input, &object)
    };
    print!("{out}");
    Ok(Outcome::Success)
}

fn vec_json(v: &Vec3) -> Value {
    json!([v.0[0].to_string(), v.0[1].to_string(), v.0[2].to_string()])
}

fn face_json(index: usize, face: &Face) -> Value {
    json!({
        "index": index,
        "corners": face.corners.iter().map(vec_json).collect::<Vec<_>>(),
        "normal": vec_json(&face.normal),
        "origin": vec_json(&face.origin),
        "u": vec_json(&face.u),
        "v": vec_json(&face.v),
        "edge_count": face.edges.len(),
        "edges": face.edges.iter().map(|e| json!({
            "ca": e.ca.to_string(),
            "cb": e.cb.to_string(),
            "rhs": e.rhs.to_string(),
        })).collect::<Vec<_>>(),
        "source_polygons": face.source_polygons,
    })
}

/// The object as JSON: every number an exact `p/q` string.
pub fn object_json(path: &std::path::Path, object: &Object) -> Value {
    json!({
        "object": path.display().to_string(),
        "vertex_count": object.vertices.len(),
        "face_count": object.faces.len(),
        "convex": object.is_convex,
        "centre_of_mass": vec_json(&object.centre_of_mass),
        "faces": object
            .faces
            .iter()
            .enumerate()
            .map(|(i, f)| face_json(i, f))
            .collect::<Vec<_>>(),
    })
}

/// The object as readable text.
pub fn object_text(path: &std::path::Path, object: &Object) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "object: {}", crate::io::shown(path));
    let _ = writeln!(s, "vertices: {}", object.vertices.len());
    let _ = writeln!(s, "faces: {}", object.faces.len());
    let _ = writeln!(s, "convex: {}", if object.is_convex { "yes" } else { "no" });
    let _ = writeln!(s, "centre of mass: {}", short_point(&object.centre_of_mass));
    for (i, face) in object.faces.iter().enumerate() {
        let corners: Vec<String> = face.corners.iter().map(ToString::to_string).collect();
        let sources: Vec<String> = face
            .source_polygons
            .iter()
            .map(ToString::to_string)
            .collect();
        let _ = writeln!(s, "face {i}:");
        let _ = writeln!(s, "  corners: {}", corners.join(" "));
        let _ = writeln!(s, "  inward normal: {}", face.normal);
        let _ = writeln!(
            s,
            "  parametrisation: x = {} + a {} + b {}",
            face.origin, face.u, face.v
        );
        let _ = writeln!(s, "  edges: {}", face.edges.len());
        for e in &face.edges {
            let _ = writeln!(s, "    {} a + {} b <= {}", e.ca, e.cb, e.rhs);
        }
        let _ = writeln!(s, "  source polygons: {}", sources.join(" "));
    }
    s
}

/// A point as a person reads it: each coordinate exact when short, else 6 significant
/// digits ([`crate::num::Q::to_short`]), then a note that `--json` has the exact value.
fn short_point(p: &crate::linalg::Vec3) -> String {
    let shown: Vec<String> = p.0.iter().map(|c| c.to_short()).collect();
    let rounded = p.0.iter().zip(&shown).any(|(c, s)| c.to_string() != *s);
    format!(
        "({}){}",
        shown.join(", "),
        if rounded {
            " (rounded; exact in --json)"
        } else {
            ""
        }
    )
}
