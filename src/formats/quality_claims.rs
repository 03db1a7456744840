//! Quality claims files (input of `certify-grasp oracle --quality`, docs/FORMATS.md): the
//! Ferrari-Canny epsilon a float tool claims for each grasp, with the grasp's contacts as
//! in a contact file. `metric`, `mu`, `cone`, `object`, `centre` and `torque_scale` at the
//! top level are defaults every grasp may override.

use super::contacts::{grasp_of_records, load_object, torque_frame, ContactRecord, Friction};
use super::exact::{Count, Exact};
use super::{base_dir, from_text, read_text, FormatError};
use crate::formats::contacts::ParsedGrasp;
use crate::grasp::Object;
use crate::quality::{Metric, TorqueFrame};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A quality claims file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct QualityClaimsFileRecord {
    #[serde(default)]
    pub tool: Option<String>,
    #[serde(default)]
    pub metric: Option<Metric>,
    #[serde(default)]
    pub mu: Option<Exact>,
    #[serde(default)]
    pub cone: Option<Count>,
    #[serde(default)]
    pub object: Option<String>,
    #[serde(default)]
    pub centre: Option<[Exact; 3]>,
    #[serde(default)]
    pub torque_scale: Option<Exact>,
    pub grasps: Vec<QualityClaimRecord>,
}

json_object!(QualityClaimsFileRecord, "a JSON object with \"grasps\"");

/// One claimed epsilon as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct QualityClaimRecord {
    #[serde(default)]
    pub name: Option<String>,
    /// The claimed epsilon (a number, read exactly).
    pub epsilon: Exact,
    #[serde(default)]
    pub metric: Option<Metric>,
    #[serde(default)]
    pub mu: Option<Exact>,
    #[serde(default)]
    pub cone: Option<Count>,
    #[serde(default)]
    pub object: Option<String>,
    #[serde(default)]
    pub centre: Option<[Exact; 3]>,
    #[serde(default)]
    pub torque_scale: Option<Exact>,
    pub contacts: Vec<ContactRecord>,
}

json_object!(QualityClaimRecord, "a grasp (a JSON object)");

/// A claimed epsilon, parsed.
#[derive(Clone, Debug)]
pub struct QualityClaim {
    /// Its position, with the name when it has one: `3 (antipodal pair)`.
    pub label: String,
    pub claimed: crate::num::Q,
    pub metric: Metric,
    pub grasp: ParsedGrasp,
    pub frame: TorqueFrame,
}

/// Reads a quality claims file.
pub fn read_quality_claims_file(path: &Path) -> Result<Vec<QualityClaim>, FormatError> {
    let text = read_text(path)?;
    let record: QualityClaimsFileRecord = from_text(&text).map_err(|e| e.in_file(path))?;
    quality_claims_of_record(&record, base_dir(path)).map_err(|e| e.in_file(path))
}

/// The claims of a quality claims file (relative object paths start from `base`).
pub fn quality_claims_of_record(
    record: &QualityClaimsFileRecord,
    base: &Path,
) -> Result<Vec<QualityClaim>, FormatError> {
    let mut objects: BTreeMap<String, Object> = BTreeMap::new();
    let mut claims = Vec::with_capacity(record.grasps.len());
    for (i, g) in record.grasps.iter().enumerate() {
        let claim = quality_claim(record, g, base, &mut objects)
            .map_err(|e| e.within(&format!("grasps[{i}]")))?;
        let label = g
            .name
            .as_ref()
            .map_or_else(|| i.to_string(), |n| format!("{i} ({n})"));
        claims.push(QualityClaim { label, ..claim });
    }
    Ok(claims)
}

fn quality_claim(
    top: &QualityClaimsFileRecord,
    g: &QualityClaimRecord,
    base: &Path,
    objects: &mut BTreeMap<String, Object>,
) -> Result<QualityClaim, FormatError> {
    let friction = Friction::new(g.mu.as_ref().or(top.mu.as_ref()), g.cone.or(top.cone))?;
    let object = match g.object.as_ref().or(top.object.as_ref()) {
        None => None,
        Some(path) => {
            if !objects.contains_key(path) {
                objects.insert(path.clone(), load_object(base, path)?);
            }
            objects.get(path)
        }
    };
    let grasp = grasp_of_records(&g.contacts, &friction, object)?;
    let frame = torque_frame(
        grasp.torque_frame.clone(),
        g.centre.as_ref().or(top.centre.as_ref()),
        g.torque_scale.as_ref().or(top.torque_scale.as_ref()),
    )?
    .ok_or_else(|| {
        FormatError::at(
            "torque_scale",
            crate::quality::QualityError::NoTorqueFrame.to_string(),
        )
    })?;
    let metric = g
        .metric
        .or(top.metric)
        .ok_or_else(|| FormatError::at("metric", "give the claim's metric: \"l1\" or \"linf\""))?;
    Ok(QualityClaim {
        label: String::new(),
        claimed: g.epsilon.0.clone(),
        metric,
        grasp,
        frame,
    })
}
