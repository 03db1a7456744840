//! The proof file's data types. Numbers are exact rationals written as strings ("-3/7"), so
//! a file round-trips without loss; field order is fixed by declaration order, so the bytes
//! written for a proof are deterministic. See `docs/PROOF_FORMAT.md`.

use crate::num::Q;
use serde::de::{self, Deserializer};
use serde::ser::Serializer;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The value of the envelope's `format` field.
pub const FORMAT: &str = "certify-grasp-proof";
/// The format version this build writes (3: a vertex certificate is its focus point, the
/// checker derives the forces).
pub const VERSION: u64 = 3;
/// The versions this build reads: 2 (forces recorded at every vertex, verified as recorded)
/// and 3. Version 1 is refused with its own message.
pub const VERSIONS_READ: [u64; 2] = [2, 3];
/// The version whose vertex certificates record the forces.
pub const VERSION_WITH_FORCES: u64 = 2;
/// The longest string a proof may hold (every number is a string): a longer one is refused
/// before it is parsed, so that a hostile file cannot make the reader build huge integers.
pub const MAX_STRING_CHARS: usize = 10_000;
/// The pyramid sizes a proof may use (P3 costs m^4 sign checks).
pub const M_RANGE: std::ops::RangeInclusive<usize> = 3..=64;
/// `kind` of a file of region proofs.
pub const KIND_REGIONS: &str = "regions";
/// `kind` of a file holding one single-grasp verdict.
pub const KIND_GRASP_VERDICT: &str = "grasp-verdict";

/// The claim of a region whose grasps are certified to be in non-marginal equilibrium.
pub const CLAIM_EQUILIBRIUM: &str = "every grasp in the box is in non-marginal equilibrium";
/// The claim of a region whose grasps are also certified to be in force closure.
pub const CLAIM_FORCE_CLOSURE: &str =
    "every grasp in the box is in non-marginal equilibrium and in force closure";

/// The claim of a `force-closure` single-grasp verdict.
pub const CLAIM_GRASP_FORCE_CLOSURE: &str = "the grasp is in force closure";
/// The claim of a `marginal` single-grasp verdict.
pub const CLAIM_GRASP_MARGINAL: &str =
    "the grasp is in equilibrium but not in force closure (marginal)";
/// The claim of a `none` single-grasp verdict.
pub const CLAIM_GRASP_NONE: &str = "the grasp is not in equilibrium";

/// An exact rational that is written to and read from JSON as a string: "3", "-3/7".
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Default)]
pub struct Rat(pub Q);

impl Rat {
    /// Wraps a rational.
    pub fn new(q: Q) -> Rat {
        Rat(q)
    }
}

impl From<Q> for Rat {
    fn from(q: Q) -> Rat {
        Rat(q)
    }
}

impl fmt::Debug for Rat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}

impl fmt::Display for Rat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}

impl Serialize for Rat {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.0.to_string())
    }
}

impl<'de> Deserialize<'de> for Rat {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Rat, D::Error> {
        let text = String::deserialize(deserializer)?;
        parse_rational(&text).map(Rat).map_err(de::Error::custom)
    }
}

/// Parses a proof number: an integer or `p/q` with decimal integers (no decimals, no
/// exponents, no spaces), so that reading a proof never builds a number the writer could
/// not have written.
pub fn parse_rational(text: &str) -> Result<Q, String> {
    if text.len() > MAX_STRING_CHARS {
        return Err(format!(
            "a number of {} characters: the limit is {MAX_STRING_CHARS}",
            text.len()
        ));
    }
    let integer = |s: &str| {
        let digits = s.strip_prefix('-').unwrap_or(s);
        !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit())
    };
    let well_formed = match text.split_once('/') {
        Some((n, d)) => integer(n) && !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit()),
        None => integer(text),
    };
    if !well_formed {
        return Err(format!(
            "'{text}' is not an exact rational (expected n or n/d)"
        ));
    }
    text.parse::<Q>().map_err(|e| e.to_string())
}

/// A point or direction in R^3.
pub type Point = [Rat; 3];

/// The mesh format an object file is read in, whatever its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MeshFormat {
    Off,
    Obj,
    /// ASCII or binary STL (binary iff the size is exactly 84 + 50 n for the header's n).
    Stl,
    /// ASCII, binary little-endian or binary big-endian PLY.
    Ply,
}

impl MeshFormat {
    /// The name written in proofs.
    pub fn name(self) -> &'static str {
        match self {
            MeshFormat::Off => "off",
            MeshFormat::Obj => "obj",
            MeshFormat::Stl => "stl",
            MeshFormat::Ply => "ply",
        }
    }
}

impl fmt::Display for MeshFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The object file a proof is about.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectRef {
    /// The path as given: relative to the proof file's directory, or absolute.
    pub path: String,
    /// The format the object is read in (the checker does not look at the file name).
    pub format: MeshFormat,
    /// SHA-256 of the file's bytes, lower-case hex.
    pub sha256: String,
    /// The solid's centre of mass (the checker recomputes it).
    pub centre_of_mass: Point,
}

/// One face of the object used by a region, with its friction pyramid.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaceRecord {
    /// The face's index among the object's faces (a label; regions refer to it).
    pub index: usize,
    /// Corners in order, counter-clockwise seen from outside the solid.
    pub corners: Vec<Point>,
    /// Inward normal (not normalised).
    pub normal: Point,
    /// Parametrisation `x = origin + a u + b v`.
    pub origin: Point,
    pub u: Point,
    pub v: Point,
    /// Indices of the input mesh's polygons (file order, from 0) that make up the face.
    pub source_polygons: Vec<usize>,
    /// The friction pyramid's edges, in cyclic order around the normal.
    pub pyramid: Vec<Point>,
}

/// `[lo, hi]`.
pub type Interval = [Rat; 2];

/// The rectangle `[a-, a+] x [b-, b+]` of one contact, in its face's (a, b) coordinates.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rect {
    pub a: Interval,
    pub b: Interval,
}

/// The equilibrium certificate at one vertex of a region's box.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VertexCertificate {
    /// The focus point x0 all four lines of force pass through.
    pub focus: Point,
    /// Version 2 only: the contact forces f_i = alpha_i w_i, alpha_i > 0. Version 3 records
    /// none: the checker derives them from the directions' cofactors.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub forces: Option<[Point; 4]>,
    /// Empty, or four entries: `Some(w_i)` exactly where x0 = x_i (a direction inside the
    /// pyramid), `None` elsewhere.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub directions: Vec<Option<Point>>,
}

/// One region: four faces, a sign pattern, a box, and a certificate per box vertex.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionRecord {
    /// The region's number, from 1 (its rank in a plan, its position in a claims file): the
    /// number in the file name `region-NNNN.json` and in every message about it.
    pub number: usize,
    /// [`CLAIM_EQUILIBRIUM`] or [`CLAIM_FORCE_CLOSURE`].
    pub claim: String,
    /// The `index` of each contact's face (entries of [`RegionsProof::faces`]).
    pub faces: [usize; 4],
    /// s_i = +1 (focus point in the internal cone) or -1 (external cone).
    pub signs: [i8; 4],
    /// The box, one rectangle per contact.
    #[serde(rename = "box")]
    pub rects: [Rect; 4],
    /// 256 certificates; vertex k takes a_i+ iff bit 2i of k is set, b_i+ iff bit 2i+1 is.
    pub vertices: Vec<VertexCertificate>,
}

/// A file of region proofs for one object, one mu and one pyramid size m.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionsProof {
    /// Always [`FORMAT`].
    pub format: String,
    /// [`VERSION`] as written; one of [`VERSIONS_READ`] as read.
    pub version: u64,
    /// Always [`KIND_REGIONS`].
    pub kind: String,
    pub object: ObjectRef,
    /// The Coulomb friction coefficient.
    pub mu: Rat,
    /// Edges per pyramid.
    pub m: usize,
    pub faces: Vec<FaceRecord>,
    pub regions: Vec<RegionRecord>,
}

/// A vertex certificate whose forces do not fit the proof's version: `region` and
/// `vertex` are positions in the lists, `detail` says what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MisplacedForces {
    pub region: usize,
    pub vertex: usize,
    pub detail: String,
}

impl RegionsProof {
    /// The first vertex certificate whose forces do not fit the version: version 2 records
    /// them at every vertex, version 3 at none (its checker derives them).
    pub fn misplaced_forces(&self) -> Option<MisplacedForces> {
        let with_forces = self.version == VERSION_WITH_FORCES;
        self.regions.iter().enumerate().find_map(|(region, r)| {
            let vertex = r
                .vertices
                .iter()
                .position(|v| v.forces.is_some() != with_forces)?;
            let detail = if with_forces {
                format!("version {VERSION_WITH_FORCES} records the forces at every vertex; they are missing")
            } else {
                format!(
                    "version {} records no forces (the checker derives them from the focus \
                     point); remove them or declare version {VERSION_WITH_FORCES}",
                    self.version
                )
            };
            Some(MisplacedForces {
                region,
                vertex,
                detail,
            })
        })
    }
}

/// One contact of a single grasp: a point and its primitive force directions.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRecord {
    pub point: Point,
    pub directions: Vec<Point>,
}

/// The certificate of a single-grasp verdict (fields used depend on the verdict).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VerdictCertificate {
    /// force-closure: six primitive wrench indices whose 6x6 determinant is non-zero.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub basis: Vec<usize>,
    /// force-closure: strictly positive; marginal: non-negative, not all zero; one per
    /// primitive wrench (contacts in order, directions in order), combining them to 0.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub multipliers: Vec<Rat>,
    /// marginal: h != 0 with h . w >= 0 for every primitive wrench; none: h . w > 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub separator: Option<[Rat; 6]>,
}

/// A single grasp's exact verdict with its certificate. The primitive wrenches are
/// (d, p x d) for each contact point p and direction d.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspVerdictProof {
    pub format: String,
    pub version: u64,
    /// Always [`KIND_GRASP_VERDICT`].
    pub kind: String,
    /// The object, when the grasp is on one (its hash is checked).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub object: Option<ObjectRef>,
    /// One of the three `CLAIM_GRASP_*` sentences, matching `verdict`.
    pub claim: String,
    /// "force-closure", "marginal" or "none".
    pub verdict: String,
    pub contacts: Vec<ContactRecord>,
    pub certificate: VerdictCertificate,
}

/// Any proof file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Proof {
    Regions(Box<RegionsProof>),
    GraspVerdict(Box<GraspVerdictProof>),
}

/// The claim sentence of a verdict name, if it is one of the three.
pub fn grasp_claim(verdict: &str) -> Option<&'static str> {
    match verdict {
        "force-closure" => Some(CLAIM_GRASP_FORCE_CLOSURE),
        "marginal" => Some(CLAIM_GRASP_MARGINAL),
        "none" => Some(CLAIM_GRASP_NONE),
        _ => None,
    }
}

/// Converts exact rationals to a proof point.
pub fn point(coords: [Q; 3]) -> Point {
    let [x, y, z] = coords;
    [Rat(x), Rat(y), Rat(z)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rationals_round_trip_as_strings() {
        let r = Rat(Q::new(-3, 7).unwrap());
        let json = serde_json::to_string(&r).unwrap();
        assert_eq!(json, "\"-3/7\"");
        let back: Rat = serde_json::from_str(&json).unwrap();
        assert_eq!(back, r);
    }

    #[test]
    fn only_plain_integers_and_fractions_are_numbers() {
        assert!(parse_rational("12").is_ok());
        assert!(parse_rational("-4/6").is_ok());
        assert!(parse_rational("0.5").is_err());
        assert!(parse_rational("1e5").is_err());
        assert!(parse_rational("1/0").is_err());
        assert!(parse_rational("1/-2").is_err());
        assert!(parse_rational(" 1").is_err());
        assert!(parse_rational("").is_err());
        let long = "7".repeat(MAX_STRING_CHARS);
        assert!(parse_rational(&long).is_ok());
        let err = parse_rational(&format!("{long}7")).unwrap_err();
        assert!(err.contains("the limit is 10000"), "{err}");
    }
}
