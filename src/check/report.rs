//! What the checker reports for a verified proof: the whole claim, so that a reader of
//! `VERIFIED` knows what was verified without opening the file: the object (path, format,
//! SHA-256, centre of mass), mu and m, and per region its number, claim, faces, signs and
//! each contact rectangle in face coordinates and in object coordinates (its four corners,
//! computed from the verified face frames); for a single grasp, its contacts and directions.

use super::region::Contact;
use super::vector::{self as vec};
use crate::num::Q;
use crate::proof::types::{GraspVerdictProof, ObjectRef, QualityBoundRecord, Rat, RegionRecord};

/// A verified claim.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Report {
    /// The claim sentences: `region N: ...` per region, or the grasp's claim.
    pub claims: Vec<String>,
    /// The whole claim, line by line, as `check` prints it after `VERIFIED`.
    pub lines: Vec<String>,
}

fn object_lines(object: &ObjectRef) -> Vec<String> {
    vec![
        format!(
            "object: {} ({}, SHA-256 {})",
            object.path, object.format, object.sha256
        ),
        format!(
            "centre of mass: {}",
            vec::show(&vec::of(&object.centre_of_mass))
        ),
    ]
}

/// The lines of one verified region: its claim sentence first.
pub fn region(region: &RegionRecord, contacts: &[Contact; 4]) -> Vec<String> {
    let signs: String = region
        .signs
        .iter()
        .map(|&s| if s > 0 { '+' } else { '-' })
        .collect();
    let faces: Vec<String> = region.faces.iter().map(ToString::to_string).collect();
    let mut lines = vec![
        format!("region {}: {}", region.number, region.claim),
        format!("  faces {}, signs {signs}", faces.join(" ")),
    ];
    for (i, (r, c)) in region.rects.iter().zip(contacts).enumerate() {
        let (a, b) = (&r.a, &r.b);
        lines.push(format!(
            "  contact {i}: face {}, a in [{}, {}], b in [{}, {}]",
            region.faces[i], a[0], a[1], b[0], b[1]
        ));
        let corners: Vec<String> = [(0, 0), (1, 0), (1, 1), (0, 1)]
            .iter()
            .map(|&(p, q)| vec::show(&c.face.point(&a[p].0, &b[q].0)))
            .collect();
        lines.push(format!("    corners {}", corners.join(" ")));
    }
    lines
}

/// The line of a verified quality bound; `at_centre_of_mass` says whether torques are
/// taken about the object's (verified) centre of mass.
pub fn quality(record: &QualityBoundRecord, bound: &Q, at_centre_of_mass: bool) -> String {
    let counts: Vec<String> = record
        .forces
        .iter()
        .map(|f| f.0.len().to_string())
        .collect();
    format!(
        "  quality ({}): epsilon >= {bound} (about {}) for every grasp of the box pushing with \
         the record's unit forces ({} per contact, in the cones of mu), torques about {} ({}) \
         over {}",
        record.metric,
        bound.to_decimal(6),
        counts.join(", "),
        vec::show(&vec::of(&record.centre)),
        if at_centre_of_mass {
            "the centre of mass"
        } else {
            "not the centre of mass"
        },
        record.torque_scale
    )
}

/// The report of a verified region proof (object, mu and m) from its regions' lines.
pub fn regions(object: &ObjectRef, mu: &Rat, m: usize, regions: Vec<Vec<String>>) -> Report {
    let mut lines = object_lines(object);
    lines.push(format!("mu = {mu}, m = {m}"));
    let mut claims = Vec::new();
    for region in regions {
        claims.extend(region.first().cloned());
        lines.extend(region);
    }
    Report { claims, lines }
}

/// The report of a verified single-grasp verdict.
pub fn grasp(proof: &GraspVerdictProof, claim: String) -> Report {
    let mut lines = proof.object.as_ref().map(object_lines).unwrap_or_default();
    lines.push(claim.clone());
    for (i, c) in proof.contacts.iter().enumerate() {
        let directions: Vec<String> = c
            .directions
            .iter()
            .map(|d| vec::show(&vec::of(d)))
            .collect();
        lines.push(format!(
            "  contact {i}: point {}, directions {}",
            vec::show(&vec::of(&c.point)),
            directions.join(" ")
        ));
    }
    Report {
        claims: vec![claim],
        lines,
    }
}
