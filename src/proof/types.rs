//! The proof file's data types. Numbers are exact rationals written as strings ("-3/7"), so
//! a file round-trips without loss; field order is fixed by declaration order, so the bytes
//! written for a proof are deterministic. See `docs/PROOF_FORMAT.md`.

use crate::num::Q;
use num_bigint::BigInt;
use num_traits::Zero;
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
/// The pyramid sizes a proof may use (P3 costs 4 m^3 determinants).
pub const M_RANGE: std::ops::RangeInclusive<usize> = 3..=64;
/// The vertex certificates of a region: one per vertex of the 8-D box.
pub const VERTICES: usize = 256;
/// The most points and source polygon numbers the face list of a region proof may hold in
/// all (corners, normal, origin, u, v and pyramid edges: every point of a face record,
/// and every entry of its `source_polygons`): about 350 MB once parsed and verified.
pub const MAX_FACE_ITEMS: usize = 1 << 18;
/// The most primitive wrenches (directions over all contacts) and multipliers a
/// grasp-verdict proof may hold.
pub const MAX_WRENCHES: usize = 1 << 16;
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
        // The string is read in place (no copy), and its length is checked before parsing.
        struct RatVisitor;
        impl de::Visitor<'_> for RatVisitor {
            type Value = Rat;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an exact rational as a string, n or n/d")
            }
            fn visit_str<E: de::Error>(self, text: &str) -> Result<Rat, E> {
                parse_rational(text).map(Rat).map_err(E::custom)
            }
        }
        deserializer.deserialize_str(RatVisitor)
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
    // Well-formed decimal integers: short ones (at most 18 digits fit an i64) directly.
    let int = |s: &str| -> Result<BigInt, String> {
        match s.len() <= 18 {
            true => s
                .parse::<i64>()
                .map(BigInt::from)
                .map_err(|e| e.to_string()),
            false => s.parse::<BigInt>().map_err(|e| e.to_string()),
        }
    };
    match text.split_once('/') {
        None => Ok(Q::from_bigint(int(text)?)),
        Some((n, d)) => {
            let (n, d) = (int(n)?, int(d)?);
            if d.is_zero() {
                return Err(format!("'{text}' has a zero denominator"));
            }
            Q::from_bigints(n, d).ok_or_else(|| format!("'{text}' has a zero denominator"))
        }
    }
}

/// The two Ferrari-Canny metrics.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Metric {
    /// The hull of the union of the contact wrenches (force magnitudes summing to at most 1).
    #[serde(rename = "l1")]
    L1,
    /// The Minkowski sum of the contacts' hulls with the origin (each force at most 1).
    #[serde(rename = "linf")]
    LInfinity,
}

impl Metric {
    /// The name used on the command line and in files: `l1`, `linf`.
    pub fn name(self) -> &'static str {
        match self {
            Metric::L1 => "l1",
            Metric::LInfinity => "linf",
        }
    }

    /// The metric of a name as [`Metric::name`] writes it.
    pub fn from_name(name: &str) -> Option<Metric> {
        [Metric::L1, Metric::LInfinity]
            .into_iter()
            .find(|m| m.name() == name)
    }
}

impl fmt::Display for Metric {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A point or direction in R^3.
pub type Point = [Rat; 3];

/// A JSON list of at most `max` items, refused as soon as an item beyond the `max`-th
/// appears: that item is skipped unread (`IgnoredAny` builds nothing), so a hostile list
/// costs at most `max` items of memory, never the whole list before its length is known.
pub struct Bounded<T> {
    pub max: usize,
    pub what: &'static str,
    pub items: std::marker::PhantomData<T>,
}

impl<T> Bounded<T> {
    pub fn new(max: usize, what: &'static str) -> Bounded<T> {
        Bounded {
            max,
            what,
            items: std::marker::PhantomData,
        }
    }
}

impl<'de, T: Deserialize<'de>> de::Visitor<'de> for Bounded<T> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "a list of at most {} {}", self.max, self.what)
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        // The size hint is not trusted for allocation beyond a small start.
        let mut items = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(self.max).min(256));
        loop {
            if items.len() == self.max {
                if seq.next_element::<de::IgnoredAny>()?.is_some() {
                    return Err(de::Error::custom(format!(
                        "more than {} {} (the limit)",
                        self.max, self.what
                    )));
                }
                return Ok(items);
            }
            match seq.next_element()? {
                Some(item) => items.push(item),
                None => return Ok(items),
            }
        }
    }
}

impl<'de, T: Deserialize<'de>> de::DeserializeSeed<'de> for Bounded<T> {
    type Value = Vec<T>;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Vec<T>, D::Error> {
        d.deserialize_seq(self)
    }
}

/// A JSON list whose items' total `cost` is at most `budget`, refused at the first item
/// that goes over it (each item's own lists are bounded, so at most one item beyond the
/// budget is ever built).
pub struct Budgeted<T> {
    pub budget: usize,
    pub what: &'static str,
    pub cost: fn(&T) -> usize,
}

impl<'de, T: Deserialize<'de>> de::Visitor<'de> for Budgeted<T> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "a list of {} within {} items", self.what, self.budget)
    }

    fn visit_seq<A: de::SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        let mut items = Vec::new();
        let mut total = 0usize;
        while let Some(item) = seq.next_element::<T>()? {
            total = total.saturating_add((self.cost)(&item));
            if total > self.budget {
                return Err(de::Error::custom(format!(
                    "the {} hold more than {} items in all (the limit)",
                    self.what, self.budget
                )));
            }
            items.push(item);
        }
        Ok(items)
    }
}

impl<'de, T: Deserialize<'de>> de::DeserializeSeed<'de> for Budgeted<T> {
    type Value = Vec<T>;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Vec<T>, D::Error> {
        d.deserialize_seq(self)
    }
}

/// What a face record counts against [`MAX_FACE_ITEMS`]: its points and source polygons.
pub fn face_items(face: &FaceRecord) -> usize {
    face.corners.len() + face.pyramid.len() + 4 + face.source_polygons.len()
}

fn at_most<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    d: D,
    max: usize,
    what: &'static str,
) -> Result<Vec<T>, D::Error> {
    d.deserialize_seq(Bounded::new(max, what))
}

fn face_corners<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Point>, D::Error> {
    at_most(d, MAX_FACE_ITEMS, "corners")
}

fn face_sources<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<usize>, D::Error> {
    at_most(d, MAX_FACE_ITEMS, "source polygons")
}

fn pyramid_edges<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Point>, D::Error> {
    at_most(d, *M_RANGE.end(), "pyramid edges")
}

fn vertex_certificates<'de, D: Deserializer<'de>>(
    d: D,
) -> Result<Vec<VertexCertificate>, D::Error> {
    at_most(d, VERTICES, "vertex certificates")
}

fn vertex_directions<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Option<Point>>, D::Error> {
    at_most(d, 4, "directions")
}

fn contact_list<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<ContactRecord>, D::Error> {
    d.deserialize_seq(Budgeted {
        budget: MAX_WRENCHES,
        what: "contacts and their directions",
        cost: |c: &ContactRecord| c.directions.len() + 1,
    })
}

fn contact_directions<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Point>, D::Error> {
    at_most(d, MAX_WRENCHES, "directions")
}

fn wrench_indices<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<usize>, D::Error> {
    at_most(d, MAX_WRENCHES, "basis indices")
}

fn multiplier_list<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Rat>, D::Error> {
    at_most(d, MAX_WRENCHES, "multipliers")
}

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
    #[serde(deserialize_with = "face_corners")]
    pub corners: Vec<Point>,
    /// Inward normal (not normalised).
    pub normal: Point,
    /// Parametrisation `x = origin + a u + b v`.
    pub origin: Point,
    pub u: Point,
    pub v: Point,
    /// Indices of the input mesh's polygons (file order, from 0) that make up the face.
    #[serde(deserialize_with = "face_sources")]
    pub source_polygons: Vec<usize>,
    /// The friction pyramid's edges, in cyclic order around the normal.
    #[serde(deserialize_with = "pyramid_edges")]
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
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "vertex_directions"
    )]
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
    #[serde(deserialize_with = "vertex_certificates")]
    pub vertices: Vec<VertexCertificate>,
    /// A proved lower bound on the Ferrari-Canny epsilon over the box (`plan --quality`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality: Option<QualityBoundRecord>,
}

/// The most lexicographic bases a region's quality record may list (read), and in all the
/// quality records of one file (checked).
pub const MAX_QUALITY_BASES: usize = 20_000;
/// The most work the quality records of one file may ask for: bases times hull points,
/// summed over the records (the hull check solves every basis and tests it against every
/// point). With [`MAX_QUALITY_BITS`], about 10 s of checking on one core.
pub const MAX_QUALITY_WORK: usize = 2_000_000;
/// The most bits of a numerator or denominator of a number in a quality record (about 29
/// decimal digits), checked before any arithmetic.
pub const MAX_QUALITY_BITS: u64 = 96;
/// The most bits of a numerator or denominator of a box corner's coordinate (about 154
/// decimal digits) in a region with a quality record: every corner meets every facet.
pub const MAX_QUALITY_CORNER_BITS: u64 = 512;

/// A lower bound on the Ferrari-Canny epsilon of every grasp of a region's box, with its
/// evidence: the hull certificate of the contacts `contacts` with the unit `forces`, whose
/// facets with their points moved to the box's corners give the bound
/// (`check::hull::facet_bound_squared`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QualityBoundRecord {
    pub metric: Metric,
    /// Torques are taken about `centre`, over `torque_scale`.
    pub centre: Point,
    pub torque_scale: Rat,
    /// The contact points whose hull the bases describe (any points: they fix the facets;
    /// the plan writes its representative grasp).
    pub contacts: [Point; 4],
    /// Per contact its unit forces, each in the Coulomb cone of the proof's mu.
    pub forces: [UnitForces; 4],
    /// The polar's lexicographically feasible bases (`check::hull`).
    #[serde(deserialize_with = "quality_bases")]
    pub bases: Vec<[u32; 6]>,
    /// The bound: `lower_bound^2` is at most the facet bound's square.
    pub lower_bound: Rat,
}

/// One contact's unit forces (at most the largest m).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct UnitForces(#[serde(deserialize_with = "pyramid_edges")] pub Vec<Point>);

fn quality_bases<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<[u32; 6]>, D::Error> {
    at_most(d, MAX_QUALITY_BASES, "quality bases")
}

/// A file of region proofs for one object, one mu and one pyramid size m. (Read by
/// `proof::reader`, which streams the regions; the fields as written here.)
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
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

/// The first vertex certificate of `r` (at position `region` of its file) whose forces do
/// not fit `version`: version 2 records them at every vertex, version 3 at none (its
/// checker derives them).
pub fn misplaced_forces_in(
    version: u64,
    region: usize,
    r: &RegionRecord,
) -> Option<MisplacedForces> {
    let with_forces = version == VERSION_WITH_FORCES;
    let vertex = r
        .vertices
        .iter()
        .position(|v| v.forces.is_some() != with_forces)?;
    let detail = if with_forces {
        format!(
            "version {VERSION_WITH_FORCES} records the forces at every vertex; they are missing"
        )
    } else {
        format!(
            "version {version} records no forces (the checker derives them from the focus \
             point); remove them or declare version {VERSION_WITH_FORCES}"
        )
    };
    Some(MisplacedForces {
        region,
        vertex,
        detail,
    })
}

impl RegionsProof {
    /// The first vertex certificate whose forces do not fit the version
    /// ([`misplaced_forces_in`]).
    pub fn misplaced_forces(&self) -> Option<MisplacedForces> {
        self.regions
            .iter()
            .enumerate()
            .find_map(|(region, r)| misplaced_forces_in(self.version, region, r))
    }

    /// Everything but the regions.
    pub fn header(&self) -> RegionsHeader {
        RegionsHeader {
            format: self.format.clone(),
            version: self.version,
            kind: self.kind.clone(),
            object: self.object.clone(),
            mu: self.mu.clone(),
            m: self.m,
            faces: self.faces.clone(),
        }
    }
}

/// A region proof without its regions (what the checker holds while it streams them).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionsHeader {
    pub format: String,
    pub version: u64,
    pub kind: String,
    pub object: ObjectRef,
    pub mu: Rat,
    pub m: usize,
    pub faces: Vec<FaceRecord>,
}

impl RegionsHeader {
    /// The proof with these regions.
    pub fn with_regions(self, regions: Vec<RegionRecord>) -> RegionsProof {
        RegionsProof {
            format: self.format,
            version: self.version,
            kind: self.kind,
            object: self.object,
            mu: self.mu,
            m: self.m,
            faces: self.faces,
            regions,
        }
    }
}

/// One contact of a single grasp: a point and its primitive force directions.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactRecord {
    pub point: Point,
    #[serde(deserialize_with = "contact_directions")]
    pub directions: Vec<Point>,
}

/// The certificate of a single-grasp verdict (fields used depend on the verdict).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VerdictCertificate {
    /// force-closure: six primitive wrench indices whose 6x6 determinant is non-zero.
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "wrench_indices"
    )]
    pub basis: Vec<usize>,
    /// force-closure: strictly positive; marginal: non-negative, not all zero; one per
    /// primitive wrench (contacts in order, directions in order), combining them to 0.
    #[serde(
        default,
        skip_serializing_if = "Vec::is_empty",
        deserialize_with = "multiplier_list"
    )]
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
    #[serde(deserialize_with = "contact_list")]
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

    /// A list that claims `usize::MAX` items and yields as many as asked for, counting
    /// how many were built (`deserialize_str`, a number) and how many skipped
    /// (`deserialize_ignored_any`).
    struct Endless {
        built: usize,
        skipped: usize,
    }

    struct Item<'a>(&'a mut Endless);

    impl<'de> de::Deserializer<'de> for Item<'_> {
        type Error = de::value::Error;
        fn deserialize_any<V: de::Visitor<'de>>(self, v: V) -> Result<V::Value, Self::Error> {
            self.0.built += 1;
            v.visit_str("1/2")
        }
        fn deserialize_ignored_any<V: de::Visitor<'de>>(
            self,
            v: V,
        ) -> Result<V::Value, Self::Error> {
            self.0.skipped += 1;
            v.visit_unit()
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map struct
            enum identifier
        }
    }

    impl<'de> de::SeqAccess<'de> for Endless {
        type Error = de::value::Error;
        fn next_element_seed<T: de::DeserializeSeed<'de>>(
            &mut self,
            seed: T,
        ) -> Result<Option<T::Value>, Self::Error> {
            seed.deserialize(Item(self)).map(Some)
        }
        fn size_hint(&self) -> Option<usize> {
            Some(usize::MAX)
        }
    }

    #[test]
    fn a_list_beyond_its_limit_is_refused_before_the_next_item_is_built() {
        use de::Visitor;
        let mut endless = Endless {
            built: 0,
            skipped: 0,
        };
        let bounded: Bounded<Rat> = Bounded::new(256, "numbers");
        let err = bounded.visit_seq(&mut endless).unwrap_err();
        assert_eq!(err.to_string(), "more than 256 numbers (the limit)");
        // Exactly the limit built (the claimed size reserved nothing: usize::MAX items
        // would abort), the one beyond it skipped unread.
        assert_eq!((endless.built, endless.skipped), (256, 1));
        // The budgeted list stops at the first item over its budget.
        let mut endless = Endless {
            built: 0,
            skipped: 0,
        };
        let budget = Budgeted {
            budget: 1000,
            what: "numbers",
            cost: |_: &Rat| 10,
        };
        let err = budget.visit_seq(&mut endless).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the numbers hold more than 1000 items in all (the limit)"
        );
        assert_eq!(endless.built, 101);
    }
}
