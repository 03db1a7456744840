//! `certify-grasp fc`: the exact force-closure verdict of a grasp given as a contact file
//! (format in docs/FORMATS.md), with its certificate.
//!
//! Exit codes: 0 force closure, 1 marginal or none (or, with `--verify`, a rejected
//! certificate), 2 bad input.

use super::{CliResult, Outcome};
use crate::formats::contacts::{read_contact_file, ParsedGrasp};
use crate::formats::read_text;
use crate::grasp::coulomb::{cone_verdict, ConeVerdict};
use crate::grasp::verdict::{self, Certificate, Verdict};
use crate::grasp::wrench::Grasp;
use crate::num::Q;
use clap::Args;
use serde_json::json;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct FcArgs {
    /// Contact file (JSON, see docs/FORMATS.md).
    pub input: PathBuf,
    /// Write the certificate (JSON, rationals as "p/q" strings) to this file.
    #[arg(long, value_name = "FILE")]
    pub certificate: Option<PathBuf>,
    /// Check this certificate against the grasp instead of computing one (exit 0 if it is
    /// valid, 1 if it is rejected).
    #[arg(long, value_name = "FILE", conflicts_with = "certificate")]
    pub verify: Option<PathBuf>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: FcArgs) -> CliResult {
    let ParsedGrasp { grasp, cones } = read_contact_file(&args.input)?;
    if let Some(path) = &args.verify {
        return verify(&grasp, path, args.json);
    }
    let certificate = verdict::decide_grasp(&grasp)?;
    if let Some(path) = &args.certificate {
        std::fs::write(path, certificate.to_json() + "\n")
            .map_err(|e| format!("{}: cannot write: {e}", crate::io::shown(path)))?;
    }
    let rank = verdict::rank_profile(&grasp.primitive_wrenches()).rank();
    let on_cones = cones.as_ref().map(|c| cone_verdict(&certificate, c));
    if args.json {
        let out = json!({
            "verdict": certificate.verdict().name(),
            "cones": on_cones.map(ConeVerdict::name),
            "contacts": grasp.contacts.len(),
            "wrenches": grasp.wrench_count(),
            "rank": rank,
            "certificate": serde_json::to_value(&certificate)?,
        });
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&out)?)
        );
    } else {
        println!("verdict: {}", certificate.verdict());
        println!(
            "{} contacts, {} primitive wrenches, rank {rank}",
            grasp.contacts.len(),
            grasp.wrench_count()
        );
        println!("{}", describe(&certificate));
        if let Some(v) = on_cones {
            println!("{}", describe_cones(v));
        }
    }
    Ok(match certificate.verdict() {
        Verdict::ForceClosure => Outcome::Success,
        Verdict::Marginal | Verdict::None => Outcome::Refuted,
    })
}

fn verify(grasp: &Grasp, path: &Path, as_json: bool) -> CliResult {
    let text = read_text(path)?;
    let certificate =
        Certificate::from_json(&text).map_err(|e| format!("{}: {e}", crate::io::shown(path)))?;
    let result = verdict::verify_grasp_certificate(grasp, &certificate);
    if as_json {
        let out = json!({
            "verdict": certificate.verdict().name(),
            "accepted": result.is_ok(),
            "reason": result.as_ref().err().map(|e| e.to_string()),
        });
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&out)?)
        );
    }
    match result {
        Ok(()) => {
            if !as_json {
                println!("certificate accepted: {}", certificate.verdict());
            }
            Ok(Outcome::Success)
        }
        Err(e) => {
            if !as_json {
                println!(
                    "certificate rejected: {}",
                    crate::io::printable(&e.to_string())
                );
            }
            Ok(Outcome::Refuted)
        }
    }
}

/// A one-paragraph human description of a certificate.
fn describe(certificate: &Certificate) -> String {
    let list = |v: &[Q]| v.iter().map(Q::to_string).collect::<Vec<_>>().join(", ");
    match certificate {
        Certificate::ForceClosure { basis, multipliers } => format!(
            "certificate: wrenches {basis:?} are independent; positive multipliers ({}) \
             combine all wrenches to zero",
            list(multipliers)
        ),
        Certificate::Marginal {
            equilibrium,
            separating,
        } => format!(
            "certificate: non-negative multipliers ({}) combine the wrenches to zero; \
             h = ({}) has h . w >= 0 for every wrench, so -h cannot be resisted",
            list(equilibrium),
            list(separating)
        ),
        Certificate::None { separating } => format!(
            "certificate: h = ({}) has h . w > 0 for every wrench, so no equilibrium exists",
            list(separating)
        ),
    }
}

/// What the verdict means for the true Coulomb cones (all contacts have one).
fn describe_cones(v: ConeVerdict) -> &'static str {
    match v {
        ConeVerdict::ForceClosure => {
            "Coulomb cones: force-closure too (the pyramids lie inside the cones)"
        }
        ConeVerdict::NotForceClosure => {
            "Coulomb cones: not force-closure either (h . w >= 0 on every cone force)"
        }
        ConeVerdict::None => "Coulomb cones: no equilibrium either (h . w > 0 on every cone force)",
        ConeVerdict::Undecided => {
            "Coulomb cones: undecided (the certificate holds for the inscribed pyramids only; \
             the cones are larger)"
        }
    }
}
