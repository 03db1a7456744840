//! The quality certificate as a JSON file (`fc --quality --certificate`, read back by
//! `fc --quality --verify`): every rational a string `"p/q"`, the float epsilon for
//! display only.

use super::{ForceContact, Metric, Quality, QualityCertificate, TorqueFrame};
use crate::grasp::verdict::Certificate;
use crate::linalg::Vec3;
use crate::num::Q;
use serde::{Deserialize, Serialize};

/// A quality and what it was computed from, as written.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QualityRecord {
    pub metric: Metric,
    pub centre: [String; 3],
    pub torque_scale: String,
    /// Per contact, the forces used (unit vectors inside its cone, or its given edges).
    pub forces: Vec<Vec<[String; 3]>>,
    pub epsilon_squared: String,
    /// `sqrt(epsilon_squared)` as a float, for display; not read.
    pub epsilon: f64,
    pub certificate: RecordCertificate,
}

/// The certificate part of a record.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum RecordCertificate {
    /// Not force closure: the verdict's certificate over the quality wrenches.
    Zero { verdict: Box<Certificate> },
    /// The polar's lexicographically feasible bases (hull point indices).
    Hull {
        bases: Vec<[u32; 6]>,
        attained_by: usize,
    },
}

fn texts(v: &Vec3) -> [String; 3] {
    v.0.clone().map(|q| q.to_string())
}

fn parse(text: &str, place: &str) -> Result<Q, String> {
    Q::parse(text).map_err(|e| format!("{place}: {e}"))
}

fn parse_vec(t: &[String; 3], place: &str) -> Result<Vec3, String> {
    Ok(Vec3::new(
        parse(&t[0], place)?,
        parse(&t[1], place)?,
        parse(&t[2], place)?,
    ))
}

impl QualityRecord {
    /// The record of a quality computed for `contacts` in `frame`.
    pub fn of(quality: &Quality, contacts: &[ForceContact], frame: &TorqueFrame) -> QualityRecord {
        QualityRecord {
            metric: quality.metric,
            centre: texts(&frame.centre),
            torque_scale: frame.scale.to_string(),
            forces: contacts
                .iter()
                .map(|c| c.forces.iter().map(texts).collect())
                .collect(),
            epsilon_squared: quality.epsilon_squared.to_string(),
            epsilon: quality.approximate_epsilon(),
            certificate: match &quality.certificate {
                QualityCertificate::Zero(c) => RecordCertificate::Zero {
                    verdict: Box::new(c.as_ref().clone()),
                },
                QualityCertificate::Hull { bases, attained_by } => RecordCertificate::Hull {
                    bases: bases.clone(),
                    attained_by: *attained_by,
                },
            },
        }
    }

    /// The frame, the forces per contact and the claimed quality, exactly.
    pub fn parsed(&self) -> Result<(TorqueFrame, Vec<Vec<Vec3>>, Quality), String> {
        let centre = parse_vec(&self.centre, "centre")?;
        let scale = parse(&self.torque_scale, "torque_scale")?;
        let frame = TorqueFrame::new(centre, scale).map_err(|e| e.to_string())?;
        let forces = self
            .forces
            .iter()
            .enumerate()
            .map(|(i, fs)| {
                fs.iter()
                    .enumerate()
                    .map(|(j, f)| parse_vec(f, &format!("forces[{i}][{j}]")))
                    .collect()
            })
            .collect::<Result<Vec<Vec<Vec3>>, String>>()?;
        let quality = Quality {
            metric: self.metric,
            epsilon_squared: parse(&self.epsilon_squared, "epsilon_squared")?,
            facets: 0,
            closest: None,
            certificate: match &self.certificate {
                RecordCertificate::Zero { verdict } => QualityCertificate::Zero(verdict.clone()),
                RecordCertificate::Hull { bases, attained_by } => QualityCertificate::Hull {
                    bases: bases.clone(),
                    attained_by: *attained_by,
                },
            },
        };
        Ok((frame, forces, quality))
    }
}
