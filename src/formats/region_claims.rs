//! Claims files about regions (input of `certify-grasp oracle --regions`, docs/FORMATS.md):
//! boxes or rectangles a planner claims are regions of force-closure or of concurrent
//! equilibrium grasps. A region gives each contact's rectangle in one of two forms:
//! - `faces` + `box`: our face numbers and boxes in our (a, b) face coordinates (what
//!   `plan` and proof files write);
//! - `rectangles`: rectangles in object coordinates (a corner and two edge vectors, or four
//!   corners), each on a face named by the input mesh's own polygon index, by a point on
//!   it, or by our face number. A foreign tool needs neither our face numbers nor our
//!   frames. Corners are converted to (a, b) exactly ([`Face::coordinates`]). A corner off
//!   the face's plane makes the claim wrong (a rectangle that is not on the face holds no
//!   contact of the object): the claim is refuted with the corner's distance from the
//!   plane ([`OffPlane`]), not decided for the corners' projections.
//!   The rectangle need not be aligned with our frame: the region decided is the convex
//!   hull of the four corners (`BoxClaim`), for any quadrilateral.

use super::exact::{vec3, Count, Exact};
use super::{base_dir, from_text, read_text, FormatError};
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use crate::num::Q;
use crate::regions::claim::BoxClaim;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// A region claims file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct RegionClaimsFileRecord {
    #[serde(default)]
    pub tool: Option<String>,
    pub object: String,
    pub mu: Exact,
    pub m: Count,
    pub regions: Vec<RegionClaimRecord>,
}

json_object!(
    RegionClaimsFileRecord,
    "a JSON object with \"object\", \"mu\", \"m\" and \"regions\""
);

/// One claimed region as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct RegionClaimRecord {
    #[serde(default)]
    pub name: Option<String>,
    pub claim: RegionClaimKind,
    #[serde(default)]
    pub signs: Signs,
    /// With `box`: our face numbers.
    #[serde(default)]
    pub faces: Option<[u64; 4]>,
    /// Four boxes in our (a, b) face coordinates.
    #[serde(default, rename = "box")]
    pub boxes: Option<[AbBox; 4]>,
    /// Four rectangles in object coordinates (instead of `faces` and `box`).
    #[serde(default)]
    pub rectangles: Option<[ObjectRectangle; 4]>,
}

json_object!(RegionClaimRecord, "a region (a JSON object)");

/// `{"a": [a-, a+], "b": [b-, b+]}`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct AbBox {
    pub a: [Exact; 2],
    pub b: [Exact; 2],
}

json_object!(AbBox, "a box {\"a\": [lo, hi], \"b\": [lo, hi]}");

/// A rectangle in object coordinates: its face (exactly one of `polygon`, `face_point`,
/// `face`) and its corners (`corner` and `edges`, or `corners`).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct ObjectRectangle {
    /// The index of a polygon of the input mesh (in file order, from 0).
    #[serde(default)]
    pub polygon: Option<u64>,
    /// A point of the face.
    #[serde(default)]
    pub face_point: Option<[Exact; 3]>,
    /// Our face number (as `certify-grasp faces` prints it).
    #[serde(default)]
    pub face: Option<u64>,
    /// A corner, with `edges`: the corners are c, c + e1, c + e2, c + e1 + e2.
    #[serde(default)]
    pub corner: Option<[Exact; 3]>,
    #[serde(default)]
    pub edges: Option<[[Exact; 3]; 2]>,
    /// Four corners; the region is their convex hull.
    #[serde(default)]
    pub corners: Option<[[Exact; 3]; 4]>,
}

json_object!(ObjectRectangle, "a rectangle (a JSON object)");

/// What a region claims.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RegionClaimKind {
    /// Every vertex grasp of the box is in force closure.
    ForceClosure,
    /// The box is a region of concurrent, non-marginal equilibrium grasps.
    Equilibrium,
}

impl RegionClaimKind {
    /// The name in claims files: `force-closure`, `equilibrium`.
    pub fn name(self) -> &'static str {
        match self {
            RegionClaimKind::ForceClosure => "force-closure",
            RegionClaimKind::Equilibrium => "equilibrium",
        }
    }
}

/// A sign pattern: `null` / absent, four of 1 / -1, or a string such as `"++-+"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Signs(pub Option<[i8; 4]>);

impl<'de> Deserialize<'de> for Signs {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Signs, D::Error> {
        d.deserialize_any(SignsVisitor)
    }
}

struct SignsVisitor;

impl<'de> Visitor<'de> for SignsVisitor {
    type Value = Signs;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("null, four of 1 / -1, or a pattern such as \"++-+\"")
    }

    fn visit_unit<E: de::Error>(self) -> Result<Signs, E> {
        Ok(Signs(None))
    }

    fn visit_str<E: de::Error>(self, text: &str) -> Result<Signs, E> {
        let signs: Vec<i8> = text
            .chars()
            .map(|c| match c {
                '+' => Some(1),
                '-' => Some(-1),
                _ => None,
            })
            .collect::<Option<_>>()
            .ok_or_else(|| E::invalid_value(de::Unexpected::Str(text), &self))?;
        let signs: [i8; 4] = signs
            .try_into()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(text), &self))?;
        Ok(Signs(Some(signs)))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Signs, A::Error> {
        let mut signs = [0; 4];
        for (i, s) in signs.iter_mut().enumerate() {
            *s = seq
                .next_element::<Sign>()?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?
                .0;
        }
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(5, &self));
        }
        Ok(Signs(Some(signs)))
    }
}

/// 1 or -1.
struct Sign(i8);

impl<'de> Deserialize<'de> for Sign {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Sign, D::Error> {
        match i64::deserialize(d)? {
            1 => Ok(Sign(1)),
            -1 => Ok(Sign(-1)),
            n => Err(de::Error::custom(format!("expected 1 or -1, found {n}"))),
        }
    }
}

/// A region claims file, parsed.
pub struct RegionClaimsFile {
    pub object: Object,
    /// The object path as the file gives it (proofs record it).
    pub object_path: String,
    /// The object file as opened.
    pub object_file: PathBuf,
    pub object_bytes: Vec<u8>,
    pub mu: Q,
    pub m: usize,
    pub regions: Vec<NamedClaim>,
}

/// One claimed region, parsed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NamedClaim {
    /// Its number from 1, with the name when it has one: `1 (best box)`.
    pub label: String,
    pub kind: RegionClaimKind,
    pub claim: BoxClaim,
    /// The contacts whose object-coordinate corners are off their face's plane (the
    /// farthest corner of each): a claim with any is wrong, whatever its projections are.
    pub off_plane: Vec<OffPlane>,
}

/// A rectangle's corner that is not on its face's plane.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OffPlane {
    pub contact: usize,
    /// The corner (0..4) farthest from the plane.
    pub corner: usize,
    pub face: usize,
    pub point: Vec3,
    /// Its distance from the face's plane, squared (exact: the distance itself is in
    /// general irrational).
    pub distance_squared: Q,
}

impl OffPlane {
    /// The distance from the plane, from below, with 6 significant digits.
    pub fn distance_text(&self) -> String {
        crate::num::sqrt_below(&self.distance_squared, 10_000_000).to_decimal(6)
    }

    /// The refutation in words.
    pub fn reason(&self) -> String {
        format!(
            "contact {}: corner {} {} is not on the plane of face {}: it lies at distance {}              from it (squared distance {}); a rectangle off its face is not a region of grasps              of the object",
            self.contact,
            self.corner,
            self.point,
            self.face,
            self.distance_text(),
            self.distance_squared
        )
    }
}

/// Reads a region claims file and the object it names (relative to the file).
pub fn read_region_claims_file(path: &Path) -> Result<RegionClaimsFile, FormatError> {
    let text = read_text(path)?;
    let record: RegionClaimsFileRecord = from_text(&text).map_err(|e| e.in_file(path))?;
    region_claims_of_record(record, base_dir(path)).map_err(|e| e.in_file(path))
}

/// The claims of a region claims file (the object path relative to `base`).
pub fn region_claims_of_record(
    record: RegionClaimsFileRecord,
    base: &Path,
) -> Result<RegionClaimsFile, FormatError> {
    let object_file = base.join(&record.object);
    let (object, object_bytes) = crate::grasp::faces::load_object_and_bytes(&object_file)
        .map_err(|e| FormatError::at("object", e.to_string()))?;
    let mu = record.mu.0;
    if !mu.is_positive() {
        return Err(FormatError::at("mu", format!("mu is {mu}; it must be > 0")));
    }
    crate::grasp::check_mu_digits(&mu).map_err(|e| FormatError::at("mu", e))?;
    let regions = record
        .regions
        .iter()
        .enumerate()
        .map(|(i, r)| named_claim(&object, r, i).map_err(|e| e.within(&format!("regions[{i}]"))))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(RegionClaimsFile {
        object,
        object_path: record.object,
        object_file,
        object_bytes,
        mu,
        m: record.m.0,
        regions,
    })
}

fn named_claim(
    object: &Object,
    r: &RegionClaimRecord,
    i: usize,
) -> Result<NamedClaim, FormatError> {
    // Regions are numbered from 1, as the proofs `--proofs` writes (region-0001, ...).
    let number = i + 1;
    let label = r
        .name
        .as_ref()
        .map_or_else(|| number.to_string(), |n| format!("{number} ({n})"));
    let (claim, off_plane) = match (&r.faces, &r.boxes, &r.rectangles) {
        (Some(faces), Some(boxes), None) => (ab_claim(faces, boxes, r.signs)?, Vec::new()),
        (None, None, Some(rectangles)) => object_claim(object, rectangles, r.signs)?,
        _ => {
            return Err(FormatError::new(
                "give either \"faces\" and \"box\" (our face numbers and (a, b) boxes) or \
                 \"rectangles\" (rectangles in object coordinates)",
            ))
        }
    };
    Ok(NamedClaim {
        label,
        kind: r.claim,
        claim,
        off_plane,
    })
}

fn face_index(f: u64) -> usize {
    // Out of range of usize only on 32-bit targets; then no object has that face.
    usize::try_from(f).unwrap_or(usize::MAX)
}

/// The current form: our face numbers and (a, b) boxes.
fn ab_claim(faces: &[u64; 4], boxes: &[AbBox; 4], signs: Signs) -> Result<BoxClaim, FormatError> {
    let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
        let b = &boxes[i];
        [
            b.a[0].0.clone(),
            b.a[1].0.clone(),
            b.b[0].0.clone(),
            b.b[1].0.clone(),
        ]
    });
    BoxClaim::from_bounds(faces.map(face_index), signs.0, &bounds)
        .map_err(|e| FormatError::new(e.to_string()))
}

/// The object-coordinate form: each rectangle's face found, its corners in (a, b).
fn object_claim(
    object: &Object,
    rectangles: &[ObjectRectangle; 4],
    signs: Signs,
) -> Result<(BoxClaim, Vec<OffPlane>), FormatError> {
    let mut faces = [0; 4];
    let mut corners: [[(Q, Q); 4]; 4] = Default::default();
    let mut off_plane = Vec::new();
    for (i, rect) in rectangles.iter().enumerate() {
        let place = format!("rectangles[{i}]");
        let points = rect.corner_points().map_err(|e| e.within(&place))?;
        let f = rect
            .face_of(object, &points)
            .map_err(|e| e.within(&place))?;
        let face = &object.faces[f];
        // (n . (p - o))^2 / |n|^2 for each corner; the farthest is reported.
        let normal_squared = face.normal.norm_squared();
        let farthest = points
            .iter()
            .enumerate()
            .map(|(j, p)| {
                let along = face.normal.dot(&p.sub(&face.origin));
                (j, &(&along * &along) / &normal_squared)
            })
            .max_by(|x, y| x.1.cmp(&y.1).then(y.0.cmp(&x.0)));
        if let Some((corner, distance_squared)) = farthest {
            if distance_squared.is_positive() {
                off_plane.push(OffPlane {
                    contact: i,
                    corner,
                    face: f,
                    point: points[corner].clone(),
                    distance_squared,
                });
            }
        }
        faces[i] = f;
        corners[i] = points.map(|p| face.coordinates(&p));
    }
    let claim = BoxClaim {
        faces,
        signs: signs.0,
        corners,
    };
    Ok((claim, off_plane))
}

impl ObjectRectangle {
    /// The four corners, numbered as box vertices take them (corner j of contact i at box
    /// vertex k when `(k >> 2i) & 3 == j`).
    fn corner_points(&self) -> Result<[Vec3; 4], FormatError> {
        match (&self.corner, &self.edges, &self.corners) {
            (Some(c), Some([e1, e2]), None) => {
                let (c, e1, e2) = (vec3(c), vec3(e1), vec3(e2));
                let c1 = c.add(&e1);
                let c2 = c.add(&e2);
                let c3 = c1.add(&e2);
                Ok([c, c1, c2, c3])
            }
            (None, None, Some(corners)) => Ok(corners.each_ref().map(vec3)),
            _ => Err(FormatError::new(
                "give \"corner\" and \"edges\" (two edge vectors), or \"corners\" (four points)",
            )),
        }
    }

    /// The face the rectangle lies on. A polygon index or a point may name several faces
    /// (a polygon split into convex pieces, a point on an edge): then the one whose plane
    /// and polygon contain every corner.
    fn face_of(&self, object: &Object, corners: &[Vec3; 4]) -> Result<usize, FormatError> {
        let (candidates, what): (Vec<usize>, String) =
            match (self.polygon, &self.face_point, self.face) {
                (Some(p), None, None) => {
                    let faces = (0..object.faces.len())
                        .filter(|&f| {
                            object.faces[f]
                                .source_polygons
                                .iter()
                                .any(|&s| s as u64 == p)
                        })
                        .collect();
                    (faces, format!("polygon {p}"))
                }
                (None, Some(point), None) => {
                    let point = vec3(point);
                    let faces = (0..object.faces.len())
                        .filter(|&f| holds(&object.faces[f], &point))
                        .collect();
                    (faces, format!("the point {point}"))
                }
                (None, None, Some(f)) => {
                    let f = face_index(f);
                    if f >= object.faces.len() {
                        return Err(FormatError::at(
                            "face",
                            format!(
                                "face {f} does not exist (the object has {} faces)",
                                object.faces.len()
                            ),
                        ));
                    }
                    return Ok(f);
                }
                _ => {
                    return Err(FormatError::new(
                        "name the face by exactly one of \"polygon\" (the mesh's polygon \
                         index), \"face_point\" (a point on it) or \"face\" (our face number)",
                    ))
                }
            };
        match candidates.as_slice() {
            [] => Err(FormatError::new(format!(
                "no face of the object has {what}"
            ))),
            [f] => Ok(*f),
            several => several
                .iter()
                .copied()
                .find(|&f| corners.iter().all(|c| holds(&object.faces[f], c)))
                .ok_or_else(|| {
                    let list: Vec<String> = several.iter().map(usize::to_string).collect();
                    FormatError::new(format!(
                        "{what} is on faces {}, and the rectangle lies in none of them",
                        list.join(", ")
                    ))
                }),
        }
    }
}

/// Whether the closed face holds `p` (in its plane and inside its edges).
fn holds(face: &Face, p: &Vec3) -> bool {
    if !face.plane_contains(p) {
        return false;
    }
    let (a, b) = face.coordinates(p);
    face.violated_edge(&a, &b).is_none()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signs(json: &str) -> Result<Signs, String> {
        let record: Result<Signs, FormatError> = super::super::from_text(json);
        record.map_err(|e| e.to_string())
    }

    #[test]
    fn sign_patterns_in_every_form() {
        assert_eq!(signs("null").unwrap(), Signs(None));
        assert_eq!(signs("\"+-++\"").unwrap(), Signs(Some([1, -1, 1, 1])));
        assert_eq!(
            signs("[1, -1, 1, -1]").unwrap(),
            Signs(Some([1, -1, 1, -1]))
        );
        assert!(signs("[1, 0, 1, 1]")
            .unwrap_err()
            .starts_with("[1]: expected 1 or -1"));
        assert!(signs("\"++\"").is_err());
        assert!(signs("[1, 1, 1]").is_err());
        assert!(signs("[1, 1, 1, 1, 1]").is_err());
        assert!(signs("\"++x+\"").is_err());
    }
}
