//! Claims about single grasps: each grasp's exact verdict beside the claimed one, whether
//! the cone-level conclusion refutes the claim whatever pyramid the tool used, and the
//! confusion table (claimed x exact).

use crate::formats::claims::GraspClaim;
use crate::formats::FormatError;
use crate::grasp::coulomb::{cone_verdict, ConeVerdict};
use crate::grasp::verdict::{self, Verdict};
use serde_json::{json, Map, Value};

/// One grasp's claim and the exact verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Judged {
    pub name: String,
    pub claimed: Verdict,
    pub quality: Option<f64>,
    pub exact: Verdict,
    /// What the certificate shows for the true Coulomb cones (normal and face contacts).
    pub cones: Option<ConeVerdict>,
}

impl Judged {
    /// Whether the claim equals the exact verdict for the contacts' primitive directions.
    pub fn agrees(&self) -> bool {
        self.claimed == self.exact
    }

    /// Whether the cone-level conclusion contradicts the claim: then the claim is wrong
    /// whatever pyramid the float tool used.
    pub fn refuted_for_cones(&self) -> bool {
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

/// Decides every claimed grasp exactly (an internal failure of the exact LP is placed at
/// `grasps[i]`).
pub fn judge(claims: &[GraspClaim]) -> Result<Vec<Judged>, FormatError> {
    claims
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let certificate = verdict::decide_grasp(&c.grasp.grasp).map_err(|e| {
                FormatError::at(format!("grasps[{i}]"), format!("exact verdict failed: {e}"))
            })?;
            Ok(Judged {
                name: c.label.clone(),
                claimed: c.claimed,
                quality: c.quality,
                exact: certificate.verdict(),
                cones: c
                    .grasp
                    .cones
                    .as_ref()
                    .map(|k| cone_verdict(&certificate, k)),
            })
        })
        .collect()
}

/// `counts[claimed][exact]`, in [`Verdict::ALL`] order.
pub fn confusion(judged: &[Judged]) -> [[usize; 3]; 3] {
    let position = |v: Verdict| Verdict::ALL.iter().position(|&w| w == v).unwrap_or(0);
    let mut counts = [[0; 3]; 3];
    for j in judged {
        counts[position(j.claimed)][position(j.exact)] += 1;
    }
    counts
}

/// How many claims disagree with the exact verdict.
pub fn disagreements(judged: &[Judged]) -> usize {
    judged.iter().filter(|j| !j.agrees()).count()
}

/// The report as `certify-grasp oracle --json` prints it.
pub fn report_json(judged: &[Judged]) -> Value {
    let grasps: Vec<Value> = judged
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "claimed": j.claimed.name(),
                "quality": j.quality,
                "exact": j.exact.name(),
                "cones": j.cones.map(ConeVerdict::name),
                "agree": j.agrees(),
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
        "disagreements": disagreements(judged),
        "refuted_for_cones": judged.iter().filter(|j| j.refuted_for_cones()).count(),
    })
}
