//! `certify-grasp oracle --regions CLAIMS.json`: decides exactly, at all 256 box vertices,
//! the regions a (float) planner claims (format in docs/FORMATS.md), and prints per region
//! VERIFIED, REFUTED (with a counterexample vertex) or UNDECIDED, and what was checked.
//!
//! Exit codes: 0 every claim holds, 1 some claim is refuted or undecided, 2 bad input.

use super::{CliResult, Outcome};
use crate::formats::region_claims::{read_region_claims_file, RegionClaimsFile};
use crate::grasp::coulomb::ConeVerdict;
use crate::oracle::regions::{
    count, equilibrium_line, force_closure_line, judge_all, report_json, vertices_checked, Judged,
    Status,
};
use crate::plan::output::relative_to;
use crate::proof::writer::write_proof;
use crate::proof::Proof;
use crate::regions::claim::box_vertex;
use std::path::Path;

/// Runs `oracle --regions`; with `proofs`, writes the region proof of every box that is a
/// concurrent-grasp region to `proofs/region-NNNN.proof.json` (NNNN from 0001, in file order).
pub fn run(path: &Path, as_json: bool, proofs: Option<&Path>) -> CliResult {
    let mut file = read_region_claims_file(path)?;
    if let Some(dir) = proofs {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("{}: cannot create: {e}", crate::io::shown(dir)))?;
        file.object_path = relative_to(&file.object_file, dir);
    }
    let judged = judge_all(&file).map_err(|e| e.in_file(path))?;
    if let Some(dir) = proofs {
        let written = write_proofs(dir, &judged)?;
        eprintln!("wrote {written} region proofs to {}", crate::io::shown(dir));
    }
    if as_json {
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&report_json(&file, &judged))?)
        );
    } else {
        for j in &judged {
            print_judged(&file, j);
        }
        println!(
            "{} regions: {} verified, {} refuted, {} undecided",
            judged.len(),
            count(&judged, Status::Verified),
            count(&judged, Status::Refuted),
            count(&judged, Status::Undecided)
        );
    }
    Ok(if judged.iter().all(|j| j.status == Status::Verified) {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

/// Writes the proofs of the concurrent regions; returns how many.
fn write_proofs(dir: &Path, judged: &[Judged]) -> Result<usize, String> {
    let mut written = 0;
    for (i, j) in judged.iter().enumerate() {
        if let Some(proof) = &j.proof {
            let path = dir.join(format!("region-{:04}.proof.json", i + 1));
            write_proof(&path, &Proof::Regions(Box::new(proof.clone())))
                .map_err(|e| format!("{}: cannot write: {e}", crate::io::shown(&path)))?;
            written += 1;
        }
    }
    Ok(written)
}

fn describe_cones(c: ConeVerdict) -> &'static str {
    match c {
        ConeVerdict::ForceClosure => {
            "force closure: the refutation holds for the inscribed pyramids only"
        }
        ConeVerdict::NotForceClosure => {
            "not force closure either (h . w >= 0 on every cone force): refuted for the cones too"
        }
        ConeVerdict::None => {
            "no equilibrium either (h . w > 0 on every cone force): refuted for the cones too"
        }
        ConeVerdict::Undecided => {
            "undecided (the certificate holds for the pyramids only; the cones are larger)"
        }
    }
}

fn print_judged(file: &RegionClaimsFile, j: &Judged) {
    println!(
        "region {}: claimed {}: {}",
        crate::io::printable(&j.label),
        j.kind.name(),
        j.status.name()
    );
    if let Some(c) = &j.counterexample {
        println!(
            "  counterexample: vertex {}: {}",
            c.vertex,
            crate::io::printable(&c.reason)
        );
        let v = box_vertex(&file.object, &j.claim, c.vertex);
        for i in 0..4 {
            println!(
                "    contact {i}: face {}, (a, b) = ({}, {}), point {}",
                j.claim.faces[i], v.ab[i].0, v.ab[i].1, v.points[i]
            );
        }
        if let Some(cones) = j.cones {
            println!("    Coulomb cones: {}", describe_cones(cones));
        }
    }
    for off in &j.off_plane {
        println!("  wrong claim: {}", off.reason());
    }
    if !j.off_plane.is_empty() {
        // What the vertices of the projections would give is no conclusion about the claim.
        println!("  checked: the rectangles' corners against their faces' planes");
        return;
    }
    if let Some(why) = &j.undecided {
        println!("  undecided: {}", crate::io::printable(why));
    }
    println!("  checked: {}", vertices_checked(&j.decision));
    println!("  equilibrium: {}", equilibrium_line(&j.decision));
    println!("  force closure: {}", force_closure_line(j));
}
