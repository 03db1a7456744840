//! The exact oracle over claimed Ferrari-Canny epsilons: each grasp's exact epsilon^2 (the
//! forces as the claim's contacts give them: rational unit vectors inside the cones for
//! normal and face contacts, the tool's own edges read exactly for edge contacts), the
//! claim's errors for display, and a status decided exactly: a positive claim on a grasp
//! that is not force closure, a claim of zero (or less) on one that is, or a claim off by
//! more than the relative tolerance.

use crate::formats::quality_claims::QualityClaim;
use crate::formats::FormatError;
use crate::num::Q;
use crate::quality::{self, Metric, Quality};
use serde_json::{json, Value};

/// How a claim compares with the exact epsilon.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Within the relative tolerance (or zero-or-less on a grasp that is not force closure).
    Agrees,
    /// Off by more than the tolerance, with the right sign.
    Off,
    /// A positive epsilon claimed for a grasp that is not force closure.
    PositiveWithoutClosure,
    /// Zero or less claimed for a force-closure grasp.
    ZeroWithClosure,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Agrees => "agrees",
            Status::Off => "off",
            Status::PositiveWithoutClosure => "positive-without-force-closure",
            Status::ZeroWithClosure => "zero-with-force-closure",
        }
    }
}

/// One claim judged.
#[derive(Clone, Debug)]
pub struct QualityJudged {
    pub name: String,
    pub metric: Metric,
    pub claimed: Q,
    pub exact: Quality,
    pub status: Status,
}

impl QualityJudged {
    /// The exact epsilon as a float (display).
    pub fn exact_epsilon(&self) -> f64 {
        self.exact.approximate_epsilon()
    }

    /// |claimed - exact| as a float (display).
    pub fn absolute_error(&self) -> f64 {
        (self.claimed.to_f64() - self.exact_epsilon()).abs()
    }

    /// The absolute error over the exact epsilon (display; none when that is 0).
    pub fn relative_error(&self) -> Option<f64> {
        let e = self.exact_epsilon();
        (e > 0.0).then(|| self.absolute_error() / e)
    }
}

/// The status of `claimed` against `epsilon_squared`, exactly: for a positive claim c and
/// epsilon e > 0, `|c - e| <= tolerance e` iff `(c / (1 + t))^2 <= e^2 <= (c / (1 - t))^2`.
pub fn status(claimed: &Q, epsilon_squared: &Q, tolerance: &Q) -> Status {
    let positive = claimed.is_positive();
    match (epsilon_squared.is_positive(), positive) {
        (false, true) => Status::PositiveWithoutClosure,
        (false, false) => Status::Agrees,
        (true, false) => Status::ZeroWithClosure,
        (true, true) => {
            let above = claimed / &(Q::one() + tolerance);
            let below_factor = Q::one() - tolerance;
            let low_enough = &(&above * &above) <= epsilon_squared;
            let high_enough = !below_factor.is_positive() || {
                let below = claimed / &below_factor;
                epsilon_squared <= &(&below * &below)
            };
            if low_enough && high_enough {
                Status::Agrees
            } else {
                Status::Off
            }
        }
    }
}

/// Judges every claim (errors placed at `grasps[i]`).
pub fn judge(claims: &[QualityClaim], tolerance: &Q) -> Result<Vec<QualityJudged>, FormatError> {
    claims
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let place = format!("grasps[{i}]");
            let contacts = quality::force_contacts(&c.grasp.grasp, &c.grasp.each_cone)
                .map_err(|e| FormatError::at(&place, e.to_string()))?;
            let exact = quality::epsilon(&contacts, &c.frame, c.metric)
                .map_err(|e| FormatError::at(&place, e.to_string()))?;
            let status = status(&c.claimed, &exact.epsilon_squared, tolerance);
            Ok(QualityJudged {
                name: c.label.clone(),
                metric: c.metric,
                claimed: c.claimed.clone(),
                exact,
                status,
            })
        })
        .collect()
}

/// The claims that do not agree.
pub fn wrong(judged: &[QualityJudged]) -> usize {
    judged.iter().filter(|j| j.status != Status::Agrees).count()
}

/// The report as JSON: per grasp the claim, the exact epsilon^2 (exact) and epsilon (float),
/// the errors and the status; and the count of claims that do not agree.
pub fn report_json(judged: &[QualityJudged], tolerance: &Q) -> Value {
    let grasps: Vec<Value> = judged
        .iter()
        .map(|j| {
            json!({
                "name": j.name,
                "metric": j.metric.name(),
                "claimed": j.claimed.to_string(),
                "exact_epsilon_squared": j.exact.epsilon_squared.to_string(),
                "exact_epsilon": j.exact_epsilon(),
                "absolute_error": j.absolute_error(),
                "relative_error": j.relative_error(),
                "force_closure": j.exact.epsilon_squared.is_positive(),
                "status": j.status.name(),
            })
        })
        .collect();
    json!({
        "tolerance": tolerance.to_string(),
        "grasps": grasps,
        "wrong": wrong(judged),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::from_int(n) / Q::from_int(d)
    }

    #[test]
    fn status_is_decided_exactly_at_the_tolerance() {
        let t = q(1, 100);
        // epsilon = 1: claims 0.99 and 1.01 are within 1 %, 0.98 and 1.02 are not.
        let e2 = Q::one();
        assert_eq!(status(&q(99, 100), &e2, &t), Status::Agrees);
        assert_eq!(status(&q(101, 100), &e2, &t), Status::Agrees);
        assert_eq!(status(&q(98, 100), &e2, &t), Status::Off);
        assert_eq!(status(&q(102, 100), &e2, &t), Status::Off);
        assert_eq!(status(&Q::zero(), &e2, &t), Status::ZeroWithClosure);
        assert_eq!(
            status(&q(1, 1_000_000_000), &Q::zero(), &t),
            Status::PositiveWithoutClosure
        );
        assert_eq!(status(&q(-1, 10), &Q::zero(), &t), Status::Agrees);
    }
}
