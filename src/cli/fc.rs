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
use crate::linalg::Vec3;
use crate::num::Q;
use crate::quality::record::QualityRecord;
use crate::quality::{
    self, ForceContact, Metric, Quality, QualityCertificate, QualityError, TorqueFrame,
};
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
    /// Also compute the exact Ferrari-Canny quality epsilon with unit forces inside the
    /// cones: `l1` (the hull of the union of the contact wrenches) or `linf` (the Minkowski
    /// sum of each contact's hull with the origin). `--certificate` then writes, and
    /// `--verify` reads, the quality certificate (docs/FORMATS.md).
    #[arg(long, value_name = "METRIC", value_parser = parse_metric)]
    pub quality: Option<Metric>,
}

fn parse_metric(text: &str) -> Result<Metric, String> {
    Metric::from_name(text).ok_or_else(|| format!("'{text}' is not a metric: use l1 or linf"))
}

pub fn run(args: FcArgs) -> CliResult {
    let parsed = read_contact_file(&args.input)?;
    if let Some(metric) = args.quality {
        return run_quality(&args, &parsed, metric);
    }
    let ParsedGrasp { grasp, cones, .. } = parsed;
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

/// `fc --quality`: the verdict and the exact epsilon, or the check of a quality
/// certificate.
fn run_quality(args: &FcArgs, parsed: &ParsedGrasp, metric: Metric) -> CliResult {
    let shown = crate::io::shown(&args.input);
    let frame = parsed
        .torque_frame
        .clone()
        .ok_or_else(|| format!("{shown}: {}", QualityError::NoTorqueFrame))?;
    if let Some(path) = &args.verify {
        return verify_quality_file(parsed, &frame, metric, path, args.json);
    }
    let contacts = quality::force_contacts(&parsed.grasp, &parsed.each_cone)
        .map_err(|e| format!("{shown}: {e}"))?;
    let computed =
        quality::epsilon(&contacts, &frame, metric).map_err(|e| format!("{shown}: {e}"))?;
    let record = QualityRecord::of(&computed, &contacts, &frame);
    if let Some(path) = &args.certificate {
        std::fs::write(path, serde_json::to_string_pretty(&record)? + "\n")
            .map_err(|e| format!("{}: cannot write: {e}", crate::io::shown(path)))?;
    }
    let force_closure = !computed.epsilon_squared.is_zero();
    if args.json {
        let closest = computed.closest.as_ref().map(|f| {
            json!({
                "normal": f.normal.iter().map(Q::to_string).collect::<Vec<_>>(),
                "supporting": f.supporting,
            })
        });
        let out = json!({
            "verdict": if force_closure { "force-closure" } else { "not force-closure" },
            "quality": {
                "metric": metric.name(),
                "epsilon_squared": computed.epsilon_squared.to_string(),
                "epsilon": computed.approximate_epsilon(),
                "centre": record.centre,
                "torque_scale": record.torque_scale,
                "forces": record.forces,
                "facets": computed.facets,
                "closest_facet": closest,
                "certificate": serde_json::to_value(&record.certificate)?,
            },
        });
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&out)?)
        );
    } else {
        print_quality(&computed, &frame, metric);
    }
    Ok(if force_closure {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

fn print_quality(computed: &Quality, frame: &TorqueFrame, metric: Metric) {
    let hull = match metric {
        Metric::L1 => "the hull of the union of the unit contact wrenches",
        Metric::LInfinity => "the Minkowski sum of each contact's hull with the origin",
    };
    let verdict = match &computed.certificate {
        QualityCertificate::Zero(c) => c.verdict().name(),
        QualityCertificate::Hull { .. } => Verdict::ForceClosure.name(),
    };
    println!("verdict of the unit forces: {verdict}");
    println!("quality ({metric}, {hull}):");
    match &computed.certificate {
        QualityCertificate::Zero(c) => println!(
            "  epsilon = 0 exactly: the grasp is not force closure ({})",
            describe(c)
        ),
        QualityCertificate::Hull { bases, .. } => {
            println!(
                "  epsilon = {:.9} (epsilon^2 = {})",
                computed.approximate_epsilon(),
                exact_or_digits(&computed.epsilon_squared)
            );
            println!(
                "  {} hull facets ({} lexicographic bases in the certificate)",
                computed.facets,
                bases.len()
            );
            if let Some(f) = &computed.closest {
                println!(
                    "  closest facet: y . w <= 1 with y = ({}), through hull points {:?}",
                    f.normal
                        .iter()
                        .map(Q::to_short)
                        .collect::<Vec<_>>()
                        .join(", "),
                    f.supporting
                );
            }
        }
    }
    println!(
        "  wrenches (f, (x - c) x f / rho), c = ({}), rho = {}",
        frame
            .centre
            .0
            .iter()
            .map(Q::to_short)
            .collect::<Vec<_>>()
            .join(", "),
        frame.scale.to_short()
    );
}

/// An exact rational as a person reads it: itself when short, else its decimal value and
/// the number of digits the exact value (in `--json`) has.
fn exact_or_digits(x: &Q) -> String {
    let exact = x.to_string();
    if exact.len() <= 24 {
        exact
    } else {
        format!(
            "{}, exactly a fraction of {} digits, in --json",
            x.to_decimal(12),
            x.digits()
        )
    }
}

/// Checks a quality certificate file against the grasp: its metric is `--quality`'s, its
/// frame is the contact file's, its forces are the ones the contact file defines (the
/// rational unit forces of each cone contact, the given edges of the others), and its
/// certificate shows its epsilon^2.
fn verify_quality_file(
    parsed: &ParsedGrasp,
    frame: &TorqueFrame,
    metric: Metric,
    path: &Path,
    as_json: bool,
) -> CliResult {
    let shown = crate::io::shown(path);
    let text = read_text(path)?;
    let record: QualityRecord = serde_json::from_str(&text).map_err(|e| format!("{shown}: {e}"))?;
    let (claimed_frame, forces, claimed) = record.parsed().map_err(|e| format!("{shown}: {e}"))?;
    let result = if claimed.metric != metric {
        Err(format!(
            "the certificate is for the {} metric, not {metric}",
            claimed.metric
        ))
    } else {
        check_forces(parsed, frame, &claimed_frame, &forces)
            .and_then(|contacts| quality::verify_quality(&contacts, frame, &claimed))
    };
    if as_json {
        let out = json!({
            "metric": claimed.metric.name(),
            "epsilon_squared": claimed.epsilon_squared.to_string(),
            "accepted": result.is_ok(),
            "reason": result.as_ref().err(),
        });
        println!(
            "{}",
            crate::io::printable_json(&serde_json::to_string_pretty(&out)?)
        );
    } else {
        match &result {
            Ok(e2) => println!(
                "quality certificate accepted: {} epsilon^2 = {}",
                claimed.metric,
                e2.to_short()
            ),
            Err(e) => println!("quality certificate rejected: {}", crate::io::printable(e)),
        }
    }
    Ok(if result.is_ok() {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

/// The contacts of the grasp with the record's forces, once those are shown admissible.
fn check_forces(
    parsed: &ParsedGrasp,
    frame: &TorqueFrame,
    claimed_frame: &TorqueFrame,
    forces: &[Vec<Vec3>],
) -> Result<Vec<ForceContact>, String> {
    if claimed_frame != frame {
        return Err("the certificate's torque centre or scale is not the contact file's".into());
    }
    let contacts = &parsed.grasp.contacts;
    if forces.len() != contacts.len() {
        return Err(format!(
            "the certificate has forces for {} contacts, the grasp has {}",
            forces.len(),
            contacts.len()
        ));
    }
    let defined =
        quality::force_contacts(&parsed.grasp, &parsed.each_cone).map_err(|e| e.to_string())?;
    for (i, (contact, fs)) in defined.iter().zip(forces).enumerate() {
        if fs != &contact.forces {
            let what = if parsed.each_cone.get(i).is_some_and(Option::is_some) {
                "the rational unit forces of its cone (a unit vector strictly inside the cone \
                 near each pyramid edge, as fc --quality chooses them)"
            } else {
                "its given edges"
            };
            return Err(format!("contact {i}: the forces are not {what}"));
        }
    }
    Ok(defined)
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
