//! Contact files (input of `certify-grasp fc`, docs/FORMATS.md): a grasp as a list of
//! hard-finger contacts, each a point with a normal (the inscribed pyramid of `mu`), a point
//! of a face of an object, or a point with explicit primitive force directions.

use super::exact::{vec3, Count, Exact};
use super::{base_dir, from_text, read_text, FormatError};
use crate::grasp::coulomb::ConeContact;
use crate::grasp::friction::{inscribed_pyramid, inscribed_pyramid_about};
use crate::grasp::wrench::{Contact, Grasp};
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::num::Q;
use crate::quality::TorqueFrame;
use serde::Deserialize;
use std::path::Path;

/// A contact file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct ContactFileRecord {
    #[serde(default)]
    pub mu: Option<Exact>,
    #[serde(default)]
    pub cone: Option<Count>,
    #[serde(default)]
    pub object: Option<String>,
    /// The torque centre of the quality metrics (default: the object's centre of mass, or
    /// the contacts' centroid).
    #[serde(default)]
    pub centre: Option<[Exact; 3]>,
    /// The torque scale rho of the quality metrics (default: see `quality::TorqueFrame`).
    #[serde(default)]
    pub torque_scale: Option<Exact>,
    pub contacts: Vec<ContactRecord>,
}

json_object!(ContactFileRecord, "a JSON object with \"contacts\"");

/// One contact as written: `point` + `normal`, `face` + `a` + `b`, or `point` + `edges`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields, remote = "Self")]
pub struct ContactRecord {
    #[serde(default)]
    pub point: Option<[Exact; 3]>,
    #[serde(default)]
    pub normal: Option<[Exact; 3]>,
    #[serde(default)]
    pub edges: Option<Vec<[Exact; 3]>>,
    #[serde(default)]
    pub face: Option<u64>,
    #[serde(default)]
    pub a: Option<Exact>,
    #[serde(default)]
    pub b: Option<Exact>,
}

json_object!(ContactRecord, "a contact (a JSON object)");

/// A contact, exact: what a contact record (or a caller of the library) specifies.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ContactSpec {
    /// A point with an inward normal (any non-zero length): the inscribed pyramid of `mu`.
    Normal { point: Vec3, normal: Vec3 },
    /// The point `origin + a u + b v` of face `face` of the object: the face's pyramid.
    Face { face: u64, a: Q, b: Q },
    /// A point with explicit primitive force directions (non-zero).
    Edges { point: Vec3, edges: Vec<Vec3> },
}

/// The friction settings shared by the contacts of a grasp.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Friction {
    /// The Coulomb coefficient (> 0), needed by normal and face contacts.
    pub mu: Option<Q>,
    /// The pyramid's edge count (3 to 64).
    pub cone: usize,
}

impl Friction {
    /// The settings of a file: `mu` must be > 0; `cone` defaults to 4.
    pub fn new(mu: Option<&Exact>, cone: Option<Count>) -> Result<Friction, FormatError> {
        if let Some(Exact(mu)) = mu {
            if !mu.is_positive() {
                return Err(FormatError::at(
                    "mu",
                    format!("mu is {mu}; the friction coefficient must be > 0"),
                ));
            }
            crate::grasp::check_mu_digits(mu).map_err(|e| FormatError::at("mu", e))?;
        }
        Ok(Friction {
            mu: mu.map(|e| e.0.clone()),
            cone: cone.map_or(4, |c| c.0),
        })
    }

    fn mu(&self) -> Result<&Q, FormatError> {
        self.mu
            .as_ref()
            .ok_or_else(|| FormatError::new("a normal or face contact needs \"mu\""))
    }
}

/// A grasp, and the true Coulomb cones of its contacts when every contact has one (normal
/// and face contacts; not explicit edges).
#[derive(Clone, Debug)]
pub struct ParsedGrasp {
    pub grasp: Grasp,
    pub cones: Option<Vec<ConeContact>>,
    /// Each contact's Coulomb cone, where it has one.
    pub each_cone: Vec<Option<ConeContact>>,
    /// Where the quality metrics take torques: about the object's centre of mass, scaled by
    /// its largest distance to a vertex, or without an object about the contacts' centroid
    /// and their largest distance to it; `None` when that distance is 0 (one contact point).
    pub torque_frame: Option<TorqueFrame>,
}

/// Reads a contact file.
pub fn read_contact_file(path: &Path) -> Result<ParsedGrasp, FormatError> {
    let text = read_text(path)?;
    let record: ContactFileRecord = from_text(&text).map_err(|e| e.in_file(path))?;
    contact_file_grasp(&record, base_dir(path)).map_err(|e| e.in_file(path))
}

/// The grasp of a contact file (relative object paths start from `base`).
pub fn contact_file_grasp(
    record: &ContactFileRecord,
    base: &Path,
) -> Result<ParsedGrasp, FormatError> {
    let friction = Friction::new(record.mu.as_ref(), record.cone)?;
    let object = match &record.object {
        Some(path) => Some(load_object(base, path)?),
        None => None,
    };
    let mut parsed = grasp_of_records(&record.contacts, &friction, object.as_ref())?;
    parsed.torque_frame = torque_frame(
        parsed.torque_frame,
        record.centre.as_ref(),
        record.torque_scale.as_ref(),
    )?;
    Ok(parsed)
}

/// The torque frame with a file's `centre` and `torque_scale` (each optional) in place of
/// the default's. A centre without a scale keeps the default's way of choosing the scale
/// only when there is a default; otherwise the scale is required.
pub fn torque_frame(
    default: Option<TorqueFrame>,
    centre: Option<&[Exact; 3]>,
    scale: Option<&Exact>,
) -> Result<Option<TorqueFrame>, FormatError> {
    let scale = match scale {
        Some(Exact(s)) if !s.is_positive() => {
            return Err(FormatError::at(
                "torque_scale",
                format!("torque_scale is {s}; it must be > 0"),
            ))
        }
        Some(Exact(s)) => Some(s.clone()),
        None => None,
    };
    let centre = centre.map(vec3);
    Ok(match (default, centre, scale) {
        (default, None, None) => default,
        (Some(d), Some(c), None) => Some(TorqueFrame {
            centre: c,
            scale: d.scale,
        }),
        (None, Some(_), None) => {
            return Err(FormatError::at(
                "centre",
                "with a centre and no object, give \"torque_scale\" too",
            ))
        }
        (default, centre, Some(scale)) => {
            let centre = centre.or(default.map(|d| d.centre)).ok_or_else(|| {
                FormatError::at(
                    "torque_scale",
                    "all contacts are at one point: give \"centre\" too",
                )
            })?;
            Some(TorqueFrame { centre, scale })
        }
    })
}

/// Loads the object a file names (relative to `base`); errors are placed at `object`.
pub fn load_object(base: &Path, path: &str) -> Result<Object, FormatError> {
    crate::grasp::faces::load_object(&base.join(path))
        .map_err(|e| FormatError::at("object", e.to_string()))
}

/// The grasp of a list of contact records (errors placed at `contacts[i]`).
pub fn grasp_of_records(
    records: &[ContactRecord],
    friction: &Friction,
    object: Option<&Object>,
) -> Result<ParsedGrasp, FormatError> {
    let specs = records
        .iter()
        .enumerate()
        .map(|(i, r)| r.spec().map_err(|e| e.within(&format!("contacts[{i}]"))))
        .collect::<Result<Vec<_>, _>>()?;
    build_grasp(&specs, friction, object)
}

impl ContactRecord {
    /// The contact this record specifies: exactly one of the three forms.
    pub fn spec(&self) -> Result<ContactSpec, FormatError> {
        let exactly_one = || {
            FormatError::new(
                "give a \"point\" with exactly one of \"normal\" or \"edges\", or a \"face\" \
                 with \"a\" and \"b\"",
            )
        };
        if let Some(face) = self.face {
            if self.point.is_some() || self.normal.is_some() || self.edges.is_some() {
                return Err(exactly_one());
            }
            let coordinate = |value: &Option<Exact>, name: &str| {
                value
                    .as_ref()
                    .map(|e| e.0.clone())
                    .ok_or_else(|| FormatError::new(format!("missing field `{name}`")))
            };
            let (a, b) = (coordinate(&self.a, "a")?, coordinate(&self.b, "b")?);
            return Ok(ContactSpec::Face { face, a, b });
        }
        if self.a.is_some() || self.b.is_some() {
            return Err(exactly_one());
        }
        let point = self
            .point
            .as_ref()
            .map(vec3)
            .ok_or_else(|| FormatError::new("missing field `point`"))?;
        match (&self.normal, &self.edges) {
            (Some(normal), None) => Ok(ContactSpec::Normal {
                point,
                normal: vec3(normal),
            }),
            (None, Some(edges)) => Ok(ContactSpec::Edges {
                point,
                edges: edges.iter().map(vec3).collect(),
            }),
            _ => Err(exactly_one()),
        }
    }
}

/// Builds a grasp: each contact with its primitive force directions, and the Coulomb cones
/// when every contact has one. Errors are placed at `contacts[i]`.
pub fn build_grasp(
    specs: &[ContactSpec],
    friction: &Friction,
    object: Option<&Object>,
) -> Result<ParsedGrasp, FormatError> {
    if specs.is_empty() {
        return Err(FormatError::at("contacts", "the list is empty"));
    }
    let mut contacts = Vec::with_capacity(specs.len());
    let mut cones = Vec::with_capacity(specs.len());
    for (i, spec) in specs.iter().enumerate() {
        let (contact, cone) = build_contact(spec, friction, object)
            .map_err(|e| e.within(&format!("contacts[{i}]")))?;
        contacts.push(contact);
        cones.push(cone);
    }
    let torque_frame = default_torque_frame(&contacts, object);
    Ok(ParsedGrasp {
        grasp: Grasp::new(contacts),
        cones: cones.iter().cloned().collect(),
        each_cone: cones,
        torque_frame,
    })
}

/// The default torque frame: the object's centre of mass and vertices, or the contacts'
/// centroid and points.
fn default_torque_frame(contacts: &[Contact], object: Option<&Object>) -> Option<TorqueFrame> {
    match object {
        Some(o) => TorqueFrame::reaching(o.centre_of_mass.clone(), &o.vertices).ok(),
        None => {
            let points: Vec<Vec3> = contacts.iter().map(|c| c.point.clone()).collect();
            let sum = points.iter().fold(Vec3::zero(), |acc, p| acc.add(p));
            let centroid = sum.scale(&(Q::one() / Q::from_int(points.len().max(1) as i64)));
            TorqueFrame::reaching(centroid, &points).ok()
        }
    }
}

fn build_contact(
    spec: &ContactSpec,
    friction: &Friction,
    object: Option<&Object>,
) -> Result<(Contact, Option<ConeContact>), FormatError> {
    match spec {
        ContactSpec::Normal { point, normal } => {
            if normal.is_zero() {
                return Err(FormatError::at(
                    "normal",
                    "the zero vector has no direction",
                ));
            }
            let mu = friction.mu()?;
            let edges = normal_pyramid(normal, mu, friction.cone)?;
            let cone = ConeContact {
                point: point.clone(),
                normal: normal.clone(),
                mu: mu.clone(),
            };
            Ok((Contact::new(point.clone(), edges), Some(cone)))
        }
        ContactSpec::Face { face, a, b } => {
            let object =
                object.ok_or_else(|| FormatError::new("a face contact needs \"object\""))?;
            face_contact(object, *face, a, b, friction)
        }
        ContactSpec::Edges { point, edges } => {
            if edges.is_empty() {
                return Err(FormatError::at("edges", "the list is empty"));
            }
            if let Some(j) = edges.iter().position(Vec3::is_zero) {
                return Err(FormatError::at(
                    format!("edges[{j}]"),
                    "the zero vector has no direction",
                ));
            }
            Ok((Contact::new(point.clone(), edges.clone()), None))
        }
    }
}

fn face_contact(
    object: &Object,
    index: u64,
    a: &Q,
    b: &Q,
    friction: &Friction,
) -> Result<(Contact, Option<ConeContact>), FormatError> {
    let face = usize::try_from(index)
        .ok()
        .and_then(|i| object.faces.get(i))
        .ok_or_else(|| {
            FormatError::at(
                "face",
                format!(
                    "face {index} does not exist (the object has {} faces)",
                    object.faces.len()
                ),
            )
        })?;
    if let Some(j) = face
        .edges
        .iter()
        .position(|e| &(&e.ca * a) + &(&e.cb * b) > e.rhs)
    {
        return Err(FormatError::new(format!(
            "(a, b) = ({a}, {b}) lies outside face {index} (edge constraint {j})"
        )));
    }
    let mu = friction.mu()?;
    let edges = inscribed_pyramid(face, mu, friction.cone)
        .map_err(|e| FormatError::new(e.to_string()))?
        .edges;
    let point = face.point(a, b);
    let cone = ConeContact {
        point: point.clone(),
        normal: face.normal.clone(),
        mu: mu.clone(),
    };
    Ok((Contact::new(point, edges), Some(cone)))
}

/// The pyramid of a contact given by a point and an inward normal: first face axis
/// t1 = N x e_k (e_k the coordinate axis of the normal's smallest component, the first such).
fn normal_pyramid(normal: &Vec3, mu: &Q, m: usize) -> Result<Vec<Vec3>, FormatError> {
    let axis = (0..3)
        .min_by(|&i, &j| normal.0[i].abs().cmp(&normal.0[j].abs()).then(i.cmp(&j)))
        .unwrap_or(0);
    let mut e = Vec3::zero();
    e.0[axis] = Q::one();
    let t1 = normal.cross(&e);
    let pyramid =
        inscribed_pyramid_about(normal, &t1, mu, m).map_err(|e| FormatError::new(e.to_string()))?;
    Ok(pyramid.edges)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<ParsedGrasp, FormatError> {
        let record: ContactFileRecord = from_text(text)?;
        contact_file_grasp(&record, Path::new(""))
    }

    const P: &str = "\"point\": [\"0\", \"0\", \"0\"]";

    #[test]
    fn a_zero_edge_direction_is_rejected_with_its_place() {
        let e = parse(&format!(
            "{{\"contacts\": [{{{P}, \"edges\": [[1, 0, 0], [0, 0, 0]]}}]}}"
        ))
        .unwrap_err();
        assert_eq!(e.place, "contacts[0].edges[1]");
        assert!(e.message.contains("zero vector"), "{e}");
    }

    #[test]
    fn an_unknown_top_level_field_is_rejected() {
        // Accepted (and ignored) before the typed record: issue 12, item 15.
        let e = parse(&format!(
            "{{\"mu\": \"1\", \"colour\": \"red\", \"contacts\": [{{{P}, \"normal\": [1, 0, 0]}}]}}"
        ))
        .unwrap_err();
        assert!(e.message.starts_with("unknown field `colour`"), "{e}");
    }

    #[test]
    fn a_list_is_not_a_record() {
        // serde's derive would read the list as the fields in order (point, normal).
        let e = parse("{\"mu\": \"1\", \"contacts\": [[[0, 0, 0], [1, 0, 0]]]}").unwrap_err();
        assert_eq!(e.place, "contacts[0]");
        assert!(e.message.starts_with("invalid type: sequence"), "{e}");
        let e = parse("[\"1\", 4, null, []]").unwrap_err();
        assert!(e.message.contains("expected a JSON object"), "{e}");
    }

    #[test]
    fn a_face_contact_with_a_point_is_ambiguous() {
        let e = parse(&format!(
            "{{\"mu\": \"1\", \"contacts\": [{{{P}, \"face\": 0, \"a\": 0, \"b\": 0}}]}}"
        ))
        .unwrap_err();
        assert_eq!(e.place, "contacts[0]");
        assert!(e.message.contains("exactly one"), "{e}");
    }

    #[test]
    fn explicit_edges_are_used_as_given() {
        let g = parse(&format!(
            "{{\"contacts\": [{{{P}, \"edges\": [[\"1/3\", 0, 0]]}}]}}"
        ))
        .unwrap();
        assert_eq!(g.grasp.contacts[0].edges[0].0[0], Q::new(1, 3).unwrap());
        assert!(g.cones.is_none());
    }
}
