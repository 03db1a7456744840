//! What planning one face quadruple produced, as stored in a plan directory and merged
//! across shards. Numbers are exact rationals written as strings (`"3/4"`).

use crate::num::Q;
use crate::regions::box_lp::GraspBox;
use serde::{Deserialize, Serialize};

/// Serde for `Q` as its exact `p/q` string.
pub mod q_text {
    use crate::num::Q;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes `p/q`.
    pub fn serialize<S: Serializer>(value: &Q, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&value.to_string())
    }

    /// Reads any exact number `Q::parse` accepts.
    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Q, D::Error> {
        let text = String::deserialize(deserializer)?;
        Q::parse(&text).map_err(serde::de::Error::custom)
    }
}

/// Serde for `Vec<Q>` as a list of `p/q` strings.
pub mod q_list {
    use crate::num::Q;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes a list of `p/q` strings.
    pub fn serialize<S: Serializer>(values: &[Q], serializer: S) -> Result<S::Ok, S::Error> {
        let texts: Vec<String> = values.iter().map(|q| q.to_string()).collect();
        texts.serialize(serializer)
    }

    /// Reads a list of exact numbers.
    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<Q>, D::Error> {
        let texts = Vec::<String>::deserialize(deserializer)?;
        texts
            .iter()
            .map(|t| Q::parse(t).map_err(serde::de::Error::custom))
            .collect()
    }
}

/// Serde for `Option<Q>`.
pub mod q_option {
    use crate::num::Q;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes `null` or a `p/q` string.
    pub fn serialize<S: Serializer>(value: &Option<Q>, serializer: S) -> Result<S::Ok, S::Error> {
        value.as_ref().map(|q| q.to_string()).serialize(serializer)
    }

    /// Reads `null` or an exact number.
    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<Q>, D::Error> {
        let text = Option::<String>::deserialize(deserializer)?;
        text.map(|t| Q::parse(&t).map_err(serde::de::Error::custom))
            .transpose()
    }
}

/// A sign pattern: `signs[i]` is +1 when the focus point is in contact i's internal cone,
/// -1 for the external cone.
pub type Signs = [i8; 4];

/// The 16 sign patterns in a fixed order: pattern p has `-1` at contact i when bit i of p
/// is set, so `++++` comes first and `----` last.
pub fn sign_patterns() -> Vec<Signs> {
    (0..16u8)
        .map(|p| std::array::from_fn(|i| if p & (1 << i) == 0 { 1 } else { -1 }))
        .collect()
}

/// The pattern written as `+-++`.
pub fn signs_text(signs: &Signs) -> String {
    signs
        .iter()
        .map(|&s| if s > 0 { '+' } else { '-' })
        .collect()
}

/// The P3 status of a quadruple at the requested friction coefficient.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "p3", rename_all = "kebab-case")]
pub enum P3Record {
    /// P3 holds at the requested mu.
    Holds,
    /// P3 fails at mu and the quadruple was planned with the smaller `mu_used`
    /// (`--shrink-cone`).
    Shrunk {
        #[serde(with = "q_text")]
        mu_used: Q,
    },
    /// Tilted sub-pyramids of the cones of mu satisfy P3 (`plan::pyramids`).
    Tilted(TiltRecord),
    /// Both were planned: the centred pyramids of scale `mu_used` (at most mu) and tilted
    /// sub-pyramids; each sign pattern says which one its region used.
    Both {
        #[serde(with = "q_text")]
        mu_used: Q,
        tilt: TiltRecord,
    },
    /// P3 fails; `largest_mu` is the largest mu' at which it holds (none when the face
    /// normals do not positively span R^3, so no mu' > 0 works).
    Fails {
        #[serde(with = "q_option")]
        largest_mu: Option<Q>,
        /// Why P3 fails at the requested mu.
        reason: String,
        /// What the search for tilted sub-pyramids found (absent when it did not run).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tilt: Option<TiltFailure>,
    },
}

/// Tilted sub-pyramids (`grasp::tilt`): their axes, one per face in quadruple order, and
/// their common scale; the pyramids are `grasp::friction::tilted_pyramid` of these.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TiltRecord {
    pub axes: Vec<Point>,
    #[serde(with = "q_text")]
    pub scale: Q,
}

/// Why no tilted sub-pyramids were found for a quadruple.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TiltFailure {
    /// No directions inside pyramids circumscribed about the cones sum to 0: no pyramids
    /// inside the Coulomb cones, tilted or not, satisfy P3 (proved by an LP).
    Impossible,
    /// No directions inside the inscribed pyramids sum to 0 (the true cones are slightly
    /// larger: undecided).
    NotInInscribed,
    /// Such directions exist, but the sub-pyramids tried around them fail P3.
    NotFound,
}

/// What one sign pattern of a quadruple gave.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "kebab-case")]
pub enum PatternOutcome {
    /// P_s has no point (exact LP infeasibility).
    EmptyPolytope,
    /// The optimal box has `u = 0`: a degenerate box, not a region.
    EmptyBox { facets: usize, vertex_rows: usize },
    /// A region with a positive shortest side.
    Region(Box<RegionRecord>),
}

/// One sign pattern's result.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PatternRecord {
    pub signs: Signs,
    /// Under [`P3Record::Both`]: the outcome is that of the tilted sub-pyramids (else of the
    /// centred ones). Absent (false) otherwise.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub tilted: bool,
    #[serde(flatten)]
    pub outcome: PatternOutcome,
}

/// A maximal independent contact region: the optimal box of the region LP.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RegionRecord {
    /// Facets of the projected polytope Q_s (Table 3, "silhouette size").
    pub facets: usize,
    /// Distinct box-vertex rows of the region LP (Table 3, "final convex size").
    pub vertex_rows: usize,
    /// Box lower ends `(a1-, b1-, ..., a4-, b4-)`.
    #[serde(with = "q_list")]
    pub lower: Vec<Q>,
    /// Box upper ends `(a1+, b1+, ..., a4+, b4+)`.
    #[serde(with = "q_list")]
    pub upper: Vec<Q>,
    /// The shortest side.
    #[serde(with = "q_text")]
    pub u: Q,
    /// The L-infinity distance of the contact centroid from the centre of mass.
    #[serde(with = "q_text")]
    pub v: Q,
    /// The exact value `w_u u - w_v v` of this box (ranking uses it).
    #[serde(with = "q_text")]
    pub optimum: Q,
    /// The region LP's exact optimum. The box above is the LP's optimal box shrunk to
    /// simple ends (`GraspBox::simplified` with 1/4096: each side loses at most 1/1024 of
    /// its length), so `optimum` is at most slightly below this.
    #[serde(with = "q_text")]
    pub lp_optimum: Q,
    /// A focus point of the representative grasp (the box centre): the four lines of
    /// force meet there.
    pub focus: Point,
    /// Forces of the representative grasp in equilibrium, `f_i = alpha_i s_i (x0 - x_i)`.
    pub forces: Vec<Point>,
}

/// An exact point or vector written as three `p/q` strings.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Point(#[serde(with = "q_list")] pub Vec<Q>);

impl Point {
    /// The point of an exact 3-vector.
    pub fn of(v: &crate::linalg::Vec3) -> Point {
        Point(v.0.to_vec())
    }
}

impl RegionRecord {
    /// The box, if the record has eight ends on each side.
    pub fn grasp_box(&self) -> Option<GraspBox> {
        if self.lower.len() != 8 || self.upper.len() != 8 {
            return None;
        }
        Some(GraspBox {
            lower: std::array::from_fn(|k| self.lower[k].clone()),
            upper: std::array::from_fn(|k| self.upper[k].clone()),
        })
    }
}

/// Everything planning one face quadruple produced.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct QuadrupleRecord {
    /// Position of the quadruple in the lexicographic order of 4-subsets of faces.
    pub index: u64,
    /// Face indices, increasing.
    pub faces: [usize; 4],
    #[serde(flatten)]
    pub p3: P3Record,
    /// The 16 patterns in [`sign_patterns`] order (empty when P3 fails).
    pub patterns: Vec<PatternRecord>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sixteen_distinct_patterns_all_plus_first() {
        let patterns = sign_patterns();
        assert_eq!(patterns.len(), 16);
        assert_eq!(patterns[0], [1, 1, 1, 1]);
        assert_eq!(patterns[15], [-1, -1, -1, -1]);
        assert_eq!(patterns[2], [1, -1, 1, 1]);
        let mut sorted = patterns.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 16);
        assert_eq!(signs_text(&patterns[5]), "-+-+");
    }

    #[test]
    fn records_round_trip_through_json() {
        let record = QuadrupleRecord {
            index: 7,
            faces: [0, 1, 2, 5],
            p3: P3Record::Both {
                mu_used: Q::new(3, 8).unwrap(),
                tilt: TiltRecord {
                    axes: vec![Point(vec![Q::one(); 3]); 4],
                    scale: Q::new(1, 2).unwrap(),
                },
            },
            patterns: vec![
                PatternRecord {
                    signs: [1, 1, -1, 1],
                    tilted: false,
                    outcome: PatternOutcome::EmptyPolytope,
                },
                PatternRecord {
                    signs: [1, 1, 1, 1],
                    tilted: true,
                    outcome: PatternOutcome::Region(Box::new(RegionRecord {
                        facets: 3,
                        vertex_rows: 9,
                        lower: vec![Q::new(-1, 3).unwrap(); 8],
                        upper: vec![Q::one(); 8],
                        u: Q::new(4, 3).unwrap(),
                        v: Q::zero(),
                        optimum: Q::new(2, 3).unwrap(),
                        lp_optimum: Q::new(5, 7).unwrap(),
                        focus: Point(vec![Q::zero(); 3]),
                        forces: vec![Point(vec![Q::one(); 3]); 4],
                    })),
                },
            ],
        };
        let text = serde_json::to_string(&record).unwrap();
        assert!(text.contains("\"mu_used\":\"3/8\""), "{text}");
        assert!(text.contains("\"p3\":\"both\""), "{text}");
        assert_eq!(text.matches("\"tilted\":true").count(), 1, "{text}");
        assert!(text.contains("\"outcome\":\"empty-polytope\""), "{text}");
        let back: QuadrupleRecord = serde_json::from_str(&text).unwrap();
        assert_eq!(back, record);
    }

    #[test]
    fn a_bad_number_is_a_json_error() {
        let text = r#"{"index":0,"faces":[0,1,2,3],"p3":"shrunk","mu_used":"1/0","patterns":[]}"#;
        assert!(serde_json::from_str::<QuadrupleRecord>(text).is_err());
    }
}
