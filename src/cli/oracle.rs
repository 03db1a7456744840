//! `certify-grasp oracle`: decides exactly the grasps a float tool made claims about
//! (claims file format in docs/FORMATS.md), prints each exact verdict beside the claim and a
//! confusion table (claimed x exact).
//!
//! Exit codes: 0 every claim agrees with the exact verdict, 1 some claim disagrees,
//! 2 bad input. With `--regions`, the claims are about boxes (`oracle_regions`).

use super::fc::{grasp_from_value, parse_json, read_text, ContactFileError};
use super::{CliResult, Outcome};
use crate::grasp::coulomb::{cone_verdict, ConeVerdict};
use crate::grasp::verdict::{self, Verdict};
use clap::Args;
use serde_json::{json, Map, Value};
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
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

/// One grasp's claim and the exact verdict.
struct Judged {
    name: String,
    claimed: Verdict,
    quality: Option<f64>,
    exact: Verdict,
    /// What the certificate shows for the true Coulomb cones (normal and face contacts).
    cones: Option<ConeVerdict>,
}

impl Judged {
    /// Whether the cone-level conclusion contradicts the claim: then the claim is wrong
    /// whatever pyramid the float tool used.
    fn refuted_for_cones(&self) -> bool {
        match (self.claimed, self.cones) {
            (_, None | Some(ConeVerdict::Undecided)) => false,
            (Verdict::ForceClosure, Some(c)) => c != ConeVerdict::ForceClosure,
            (Verdict::Marginal, Some(c)) => {
                c == ConeVerdict::ForceClosure || c == ConeVerdict::None
            }
            (Verdict::None, Some(c)) => c == ConeVerdict::ForceClosure,
        }
    }
}

pub fn run(args: OracleArgs) -> CliResult {
    if let Some(regions) = &args.regions {
        return super::oracle_regions::run(regions, args.json, args.proofs.as_deref());
    }
    let Some(input) = &args.input else {
        return Err("give a claims file (see docs/FORMATS.md)".into());
    };
    let judged = judge_claims_file(input)?;
    let disagreements = judged.iter().filter(|j| j.claimed != j.exact).count();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&as_json(&judged))?);
    } else {
        print_text(&judged, disagreements);
    }
    Ok(if disagreements == 0 {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

/// Reads a claims file and decides every grasp in it exactly.
fn judge_claims_file(path: &Path) -> Result<Vec<Judged>, Box<dyn std::error::Error>> {
    let text = read_text(path)?;
    let value = parse_json(path, &text)?;
    let base = path.parent().unwrap_or(Path::new(""));
    let in_file = |e: ContactFileError| e.in_file(path);
    let top = value
        .as_object()
        .ok_or_else(|| in_file(fail("expected a JSON object at the top level")))?;
    let grasps = top
        .get("grasps")
        .and_then(Value::as_array)
        .ok_or_else(|| in_file(fail("expected a list \"grasps\"")))?;
    let mut judged = Vec::with_capacity(grasps.len());
    for (i, g) in grasps.iter().enumerate() {
        let name = g
            .get("name")
            .and_then(Value::as_str)
            .map_or_else(|| i.to_string(), |n| format!("{i} ({n})"));
        let one = judge_one(top, g, base).map_err(|e| in_file(e.in_grasp(name.clone())))?;
        let (claimed, quality, exact, cones) = one;
        judged.push(Judged {
            name,
            claimed,
            quality,
            exact,
            cones,
        });
    }
    Ok(judged)
}

fn fail(message: &str) -> ContactFileError {
    ContactFileError {
        file: None,
        grasp: None,
        contact: None,
        message: message.to_string(),
    }
}

/// The claim, the claimed quality, and the exact verdict of one grasp; the grasp inherits
/// `mu`, `cone` and `object` from the top level unless it sets them.
fn judge_one(
    top: &Map<String, Value>,
    grasp: &Value,
    base: &Path,
) -> Result<(Verdict, Option<f64>, Verdict, Option<ConeVerdict>), ContactFileError> {
    let g = grasp
        .as_object()
        .ok_or_else(|| fail("expected a JSON object"))?;
    let claim = g
        .get("claim")
        .and_then(Value::as_str)
        .ok_or_else(|| fail("missing \"claim\" (force-closure, marginal or none)"))?;
    let claimed = Verdict::from_name(claim).ok_or_else(|| {
        fail(&format!(
            "claim \"{claim}\" is not one of force-closure, marginal, none"
        ))
    })?;
    let quality = match g.get("quality") {
        None | Some(Value::Null) => None,
        Some(q) => Some(
            q.as_f64()
                .ok_or_else(|| fail("quality: expected a number"))?,
        ),
    };
    let mut merged = Map::new();
    for key in ["mu", "cone", "object"] {
        if let Some(v) = g.get(key).or_else(|| top.get(key)) {
            merged.insert(key.to_string(), v.clone());
        }
    }
    merged.insert(
        "contacts".to_string(),
        g.get("contacts").cloned().unwrap_or(Value::Null),
    );
    let contact_file = Value::Object(merged);
    let parsed = grasp_from_value(&contact_file, base)?;
    let certificate = verdict::decide_grasp(&parsed.grasp)
        .map_err(|e| fail(&format!("exact verdict failed: {e}")))?;
    let cones = parsed.cones.map(|c| cone_verdict(&certificate, &c));
    Ok((claimed, quality, certificate.verdict(), cones))
}

/// counts[claimed][exact], in [`Verdict::ALL`] order.
fn confusion(judged: &[Judged]) -> [[usize; 3]; 3] {
    let position = |v: Verdict| Verdict::ALL.iter().position(|&w| w == v).unwrap_or(0);
    let mut counts = [[0; 3]; 3];
    for j in judged {
        counts[position(j.claimed)][position(j.exact)] += 1;
    }
    counts
}

fn print_text(judged: &[Judged], disagreements: usize) {
    for j in judged {
        let mark = if j.claimed == j.exact {
            "agree"
        } else {
            "DISAGREE"
        };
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
            j.name, j.claimed, j.exact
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

fn as_json(judged: &[Judged]) -> Value {
    let grasps: Vec<Value> = judged
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "claimed": j.claimed.name(),
                "quality": j.quality,
                "exact": j.exact.name(),
                "cones": j.cones.map(ConeVerdict::name),
                "agree": j.claimed == j.exact,
                "refuted_for_cones": j.refuted_for_cones(),
            })
        })
        .collect();
    let table: Map<String, Value> = confusion(judged)
        .iter()
        .zip(Verdict::ALL)
        .map(|(row, claimed)| {
            let cells: Map<String, Value> = Verdict::ALL
                .iter()
                .zip(row)
                .map(|(exact, n)| (exact.name().to_string(), json!(n)))
                .collect();
            (claimed.name().to_string(), Value::Object(cells))
        })
        .collect();
    json!({
        "grasps": grasps,
        "confusion": table,
        "disagreements": judged.iter().filter(|j| j.claimed != j.exact).count(),
        "refuted_for_cones": judged.iter().filter(|j| j.refuted_for_cones()).count(),
    })
}
