//! `certify-grasp oracle`: decides exactly the grasps a float tool made claims about
//! (claims file format in docs/FORMATS.md), prints each exact verdict beside the claim and a
//! confusion table (claimed x exact).
//!
//! Exit codes: 0 every claim agrees with the exact verdict, 1 some claim disagrees,
//! 2 bad input. With `--regions`, the claims are about boxes (`oracle_regions`); with
//! `--quality`, about Ferrari-Canny epsilons (exit 1 if a claim is off by more than the
//! tolerance or has the wrong sign).

use super::{CliResult, Outcome};
use crate::formats::claims::read_claims_file;
use crate::formats::quality_claims::read_quality_claims_file;
use crate::grasp::verdict::Verdict;
use crate::num::Q;
use crate::oracle::grasps::{confusion, disagreements, judge, report_json, Judged};
use crate::oracle::quality;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct OracleArgs {
    /// Claims file about single grasps (JSON, see docs/FORMATS.md).
    pub input: Option<PathBuf>,
    /// Claims file about regions (boxes) instead: each is decided at its 256 vertices.
    #[arg(long, value_name = "CLAIMS", conflicts_with = "input")]
    pub regions: Option<PathBuf>,
    /// With --regions: write the region proof of every box that is a concurrent-grasp
    /// region to DIR/region-NNNN.proof.json.
    #[arg(long, value_name = "DIR", requires = "regions")]
    pub proofs: Option<PathBuf>,
    /// Claims file about Ferrari-Canny epsilons instead (docs/FORMATS.md): each grasp's
    /// exact epsilon beside the claimed one, with the errors.
    #[arg(long, value_name = "CLAIMS", conflicts_with_all = ["input", "regions"])]
    pub quality: Option<PathBuf>,
    /// With --quality: the relative error up to which a claimed epsilon agrees (exact).
    #[arg(long, value_name = "T", default_value = "1e-6", requires = "quality", value_parser = parse_tolerance)]
    pub tolerance: Q,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

fn parse_tolerance(text: &str) -> Result<Q, String> {
    let t = Q::parse(text).map_err(|e| e.to_string())?;
    if t.is_negative() {
        return Err(format!("the tolerance is {t}; it must be >= 0"));
    }
    Ok(t)
}

/// `oracle --quality`: every claimed epsilon against the exact one.
fn run_quality(input: &Path, tolerance: &Q, as_json: bool) -> CliResult {
    let claims = read_quality_claims_file(input)?;
    let judged = quality::judge(&claims, tolerance).map_err(|e| e.in_file(input))?;
    let wrong = quality::wrong(&judged);
    if as_json {
        let report = quality::report_json(&judged, tolerance);
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&report)?)
        );
    } else {
        for j in &judged {
            let relative = j
                .relative_error()
                .map_or_else(|| "-".to_string(), |r| format!("{r:.2e}"));
            println!(
                "grasp {}: {} claimed {}, exact {:.12} (epsilon^2 {}), error {:.2e}, relative {relative}: {}",
                crate::io::printable(&j.name),
                j.metric,
                j.claimed.to_short(),
                j.exact_epsilon(),
                j.exact.epsilon_squared.to_short(),
                j.absolute_error(),
                j.status.name()
            );
        }
        println!();
        println!(
            "{} claims, {} agree within {}, {wrong} do not ({} positive without force closure, \
             {} zero or less with force closure)",
            judged.len(),
            judged.len() - wrong,
            tolerance.to_short(),
            judged
                .iter()
                .filter(|j| j.status == quality::Status::PositiveWithoutClosure)
                .count(),
            judged
                .iter()
                .filter(|j| j.status == quality::Status::ZeroWithClosure)
                .count(),
        );
    }
    Ok(if wrong == 0 {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

pub fn run(args: OracleArgs) -> CliResult {
    if let Some(path) = &args.quality {
        return run_quality(path, &args.tolerance, args.json);
    }
    if let Some(regions) = &args.regions {
        return super::oracle_regions::run(regions, args.json, args.proofs.as_deref());
    }
    let Some(input) = &args.input else {
        return Err("give a claims file (see docs/FORMATS.md)".into());
    };
    let claims = read_claims_file(input)?;
    let judged = judge(&claims).map_err(|e| e.in_file(input))?;
    let disagreements = disagreements(&judged);
    if args.json {
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&report_json(&judged))?)
        );
    } else {
        print_text(&judged, disagreements);
    }
    Ok(if disagreements == 0 {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

fn print_text(judged: &[Judged], disagreements: usize) {
    for j in judged {
        let mark = if j.agrees() { "agree" } else { "DISAGREE" };
        let quality = j
            .quality
            .map_or_else(String::new, |q| format!(" (quality {q:e})"));
        let cones = j
            .cones
            .map_or_else(String::new, |c| format!(" (Coulomb cones: {c})"));
        let refuted = if j.refuted_for_cones() {
            ", refuted for the cones too"
        } else {
            ""
        };
        println!(
            "grasp {}: claimed {}{quality}, exact {}{cones}: {mark}{refuted}",
            crate::io::printable(&j.name),
            j.claimed,
            j.exact
        );
    }
    println!();
    println!("claimed \\ exact   force-closure  marginal  none");
    for (row, v) in confusion(judged).iter().zip(Verdict::ALL) {
        println!(
            "{:<16}  {:>13}  {:>8}  {:>4}",
            v.name(),
            row[0],
            row[1],
            row[2]
        );
    }
    println!();
    println!(
        "{} grasps, {} agree, {disagreements} disagree ({} refuted for the Coulomb cones)",
        judged.len(),
        judged.len() - disagreements,
        judged.iter().filter(|j| j.refuted_for_cones()).count()
    );
}
