//! Claims files about single grasps (input of `certify-grasp oracle`, docs/FORMATS.md): the
//! verdict a float tool claims for each grasp, with the grasp's contacts as in a contact
//! file. `mu`, `cone` and `object` at the top level are defaults every grasp may override.

use super::contacts::{grasp_of_records, load_object, ContactRecord, Friction, ParsedGrasp};
use super::exact::{Count, Exact};
use super::{base_dir, from_text, read_text, FormatError};
use crate::grasp::verdict::Verdict;
use crate::grasp::Object;
use crate::num::Q;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

/// A claims file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct ClaimsFileRecord {
    #[serde(default)]
    pub tool: Option<String>,
    #[serde(default)]
    pub mu: Option<Exact>,
    #[serde(default)]
    pub cone: Option<Count>,
    #[serde(default)]
    pub object: Option<String>,
    pub grasps: Vec<GraspClaimRecord>,
}

json_object!(ClaimsFileRecord, "a JSON object with \"grasps\"");

/// One claimed grasp as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct GraspClaimRecord {
    #[serde(default)]
    pub name: Option<String>,
    #[serde(deserialize_with = "verdict_name")]
    pub claim: Verdict,
    #[serde(default)]
    pub quality: Option<Quality>,
    #[serde(default)]
    pub mu: Option<Exact>,
    #[serde(default)]
    pub cone: Option<Count>,
    #[serde(default)]
    pub object: Option<String>,
    pub contacts: Vec<ContactRecord>,
}

json_object!(GraspClaimRecord, "a grasp (a JSON object)");

/// The float quality a tool reported: shown, never used in a decision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quality(pub f64);

impl<'de> Deserialize<'de> for Quality {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Quality, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Quality;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number")
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Quality, E> {
                Ok(Quality(x))
            }
            fn visit_i64<E: de::Error>(self, n: i64) -> Result<Quality, E> {
                Ok(Quality(Q::from_int(n).to_f64()))
            }
            fn visit_u64<E: de::Error>(self, n: u64) -> Result<Quality, E> {
                Ok(Quality(Q::from_bigint(n.into()).to_f64()))
            }
            fn visit_str<E: de::Error>(self, text: &str) -> Result<Quality, E> {
                Q::parse(text)
                    .map(|q| Quality(q.to_f64()))
                    .map_err(E::custom)
            }
        }
        d.deserialize_any(V)
    }
}

fn verdict_name<'de, D: Deserializer<'de>>(d: D) -> Result<Verdict, D::Error> {
    let name = String::deserialize(d)?;
    Verdict::from_name(&name).ok_or_else(|| {
        de::Error::custom(format!(
            "claim \"{name}\" is not one of force-closure, marginal, none"
        ))
    })
}

/// A claimed grasp, parsed.
#[derive(Clone, Debug)]
pub struct GraspClaim {
    /// Its position, with the name when it has one: `3 (antipodal pair)`.
    pub label: String,
    pub claimed: Verdict,
    pub quality: Option<f64>,
    pub grasp: ParsedGrasp,
}

/// Reads a claims file.
pub fn read_claims_file(path: &Path) -> Result<Vec<GraspClaim>, FormatError> {
    let text = read_text(path)?;
    let record: ClaimsFileRecord = from_text(&text).map_err(|e| e.in_file(path))?;
    claims_of_record(&record, base_dir(path)).map_err(|e| e.in_file(path))
}

/// The claims of a claims file (relative object paths start from `base`).
pub fn claims_of_record(
    record: &ClaimsFileRecord,
    base: &Path,
) -> Result<Vec<GraspClaim>, FormatError> {
    // Objects by path: many grasps name the same one.
    let mut objects: BTreeMap<String, Object> = BTreeMap::new();
    let mut claims = Vec::with_capacity(record.grasps.len());
    for (i, g) in record.grasps.iter().enumerate() {
        let place = format!("grasps[{i}]");
        let claim = grasp_claim(record, g, base, &mut objects).map_err(|e| e.within(&place))?;
        let label = g
            .name
            .as_ref()
            .map_or_else(|| i.to_string(), |n| format!("{i} ({n})"));
        claims.push(GraspClaim { label, ..claim });
    }
    Ok(claims)
}

fn grasp_claim(
    top: &ClaimsFileRecord,
    g: &GraspClaimRecord,
    base: &Path,
    objects: &mut BTreeMap<String, Object>,
) -> Result<GraspClaim, FormatError> {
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
    Ok(GraspClaim {
        label: String::new(),
        claimed: g.claim,
        quality: g.quality.map(|q| q.0),
        grasp: grasp_of_records(&g.contacts, &friction, object)?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Vec<GraspClaim>, FormatError> {
        let record: ClaimsFileRecord = from_text(text)?;
        claims_of_record(&record, Path::new(""))
    }

    const GRASP: &str = "\"contacts\": [{\"point\": [0, 0, 0], \"normal\": [1, 0, 0]}]";

    #[test]
    fn grasps_inherit_and_override_the_defaults() {
        let claims = parse(&format!(
            "{{\"mu\": \"1/2\", \"grasps\": [{{\"claim\": \"none\", {GRASP}}}, \
             {{\"name\": \"n\", \"claim\": \"marginal\", \"mu\": \"1/10\", \"quality\": 0.5, {GRASP}}}]}}"
        ))
        .unwrap();
        assert_eq!(claims[0].label, "0");
        assert_eq!(claims[1].label, "1 (n)");
        let mu = |c: &GraspClaim| c.grasp.cones.as_ref().unwrap()[0].mu.clone();
        assert_eq!(mu(&claims[0]), Q::new(1, 2).unwrap());
        assert_eq!(mu(&claims[1]), Q::new(1, 10).unwrap());
        assert_eq!(claims[1].quality, Some(0.5));
    }

    #[test]
    fn unknown_fields_and_claims_are_rejected_with_their_place() {
        // Grasp records and the top level accepted unknown fields before the typed records.
        let e = parse(&format!(
            "{{\"grasps\": [{{\"claim\": \"none\", \"colour\": 1, {GRASP}}}]}}"
        ))
        .unwrap_err();
        assert_eq!(e.place, "grasps[0].colour");
        assert!(e.message.starts_with("unknown field `colour`"), "{e}");
        let e = parse("{\"grasps\": [], \"extra\": 1}").unwrap_err();
        assert!(e.message.starts_with("unknown field `extra`"), "{e}");
        let e = parse(&format!(
            "{{\"grasps\": [{{\"claim\": \"stable\", {GRASP}}}]}}"
        ))
        .unwrap_err();
        assert_eq!(e.place, "grasps[0].claim");
        assert!(e.message.contains("not one of"), "{e}");
        let e = parse(&format!(
            "{{\"grasps\": [{{\"claim\": \"none\", {GRASP}}}]}}"
        ))
        .unwrap_err();
        assert_eq!(e.place, "grasps[0].contacts[0]");
        assert!(e.message.contains("needs \"mu\""), "{e}");
    }
}
