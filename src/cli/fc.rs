//! `certify-grasp fc`: the exact force-closure verdict of a grasp given as a contact file
//! (format in docs/FORMATS.md), with its certificate.
//!
//! Exit codes: 0 force closure, 1 marginal or none (or, with `--verify`, a rejected
//! certificate), 2 bad input.

use super::{CliResult, Outcome};
use crate::grasp::coulomb::{cone_verdict, ConeContact, ConeVerdict};
use crate::grasp::faces;
use crate::grasp::friction::{inscribed_pyramid, inscribed_pyramid_about};
use crate::grasp::verdict::{self, Certificate, Verdict};
use crate::grasp::wrench::{Contact, Grasp};
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use crate::num::Q;
use clap::Args;
use serde_json::{json, Map, Value};
use std::fmt;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct FcArgs {
    /// Contact file (JSON, see docs/FORMATS.md).
    pub input: PathBuf,
    /// Write the certificate (JSON, rationals as "p/q" strings) to this file.
    #[arg(long, value_name = "FILE")]
    pub certificate: Option<PathBuf>,
    /// Check this certificate against the grasp instead of computing one (exit 0 if it is
    /// valid, 1 if it is rejected).
    #[arg(long, value_name = "FILE", conflicts_with = "certificate")]
    pub verify: Option<PathBuf>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: FcArgs) -> CliResult {
    let text = read_text(&args.input)?;
    let value = parse_json(&args.input, &text)?;
    let base = args.input.parent().unwrap_or(Path::new(""));
    let ParsedGrasp { grasp, cones } =
        grasp_from_value(&value, base).map_err(|e| e.in_file(&args.input))?;
    if let Some(path) = &args.verify {
        return verify(&grasp, path, args.json);
    }
    let certificate = verdict::decide_grasp(&grasp)?;
    if let Some(path) = &args.certificate {
        std::fs::write(path, certificate.to_json() + "\n")
            .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
    }
    let rank = verdict::rank_profile(&grasp.primitive_wrenches()).rank();
    let on_cones = cones.as_ref().map(|c| cone_verdict(&certificate, c));
    if args.json {
        let out = json!({
            "verdict": certificate.verdict().name(),
            "cones": on_cones.map(ConeVerdict::name),
            "contacts": grasp.contacts.len(),
            "wrenches": grasp.wrench_count(),
            "rank": rank,
            "certificate": serde_json::to_value(&certificate)?,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!("verdict: {}", certificate.verdict());
        println!(
            "{} contacts, {} primitive wrenches, rank {rank}",
            grasp.contacts.len(),
            grasp.wrench_count()
        );
        println!("{}", describe(&certificate));
        if let Some(v) = on_cones {
            println!("{}", describe_cones(v));
        }
    }
    Ok(match certificate.verdict() {
        Verdict::ForceClosure => Outcome::Success,
        Verdict::Marginal | Verdict::None => Outcome::Refuted,
    })
}

fn verify(grasp: &Grasp, path: &Path, as_json: bool) -> CliResult {
    let text = read_text(path)?;
    let certificate =
        Certificate::from_json(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let result = verdict::verify_grasp_certificate(grasp, &certificate);
    if as_json {
        let out = json!({
            "verdict": certificate.verdict().name(),
            "accepted": result.is_ok(),
            "reason": result.as_ref().err().map(|e| e.to_string()),
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    match result {
        Ok(()) => {
            if !as_json {
                println!("certificate accepted: {}", certificate.verdict());
            }
            Ok(Outcome::Success)
        }
        Err(e) => {
            if !as_json {
                println!("certificate rejected: {e}");
            }
            Ok(Outcome::Refuted)
        }
    }
}

/// A one-paragraph human description of a certificate.
fn describe(certificate: &Certificate) -> String {
    let list = |v: &[Q]| v.iter().map(Q::to_string).collect::<Vec<_>>().join(", ");
    match certificate {
        Certificate::ForceClosure { basis, multipliers } => format!(
            "certificate: wrenches {basis:?} are independent; positive multipliers ({}) \
             combine all wrenches to zero",
            list(multipliers)
        ),
        Certificate::Marginal {
            equilibrium,
            separating,
        } => format!(
            "certificate: non-negative multipliers ({}) combine the wrenches to zero; \
             h = ({}) has h . w >= 0 for every wrench, so -h cannot be resisted",
            list(equilibrium),
            list(separating)
        ),
        Certificate::None { separating } => format!(
            "certificate: h = ({}) has h . w > 0 for every wrench, so no equilibrium exists",
            list(separating)
        ),
    }
}

/// What the verdict means for the true Coulomb cones (all contacts have one).
fn describe_cones(v: ConeVerdict) -> &'static str {
    match v {
        ConeVerdict::ForceClosure => {
            "Coulomb cones: force-closure too (the pyramids lie inside the cones)"
        }
        ConeVerdict::NotForceClosure => {
            "Coulomb cones: not force-closure either (h . w >= 0 on every cone force)"
        }
        ConeVerdict::None => "Coulomb cones: no equilibrium either (h . w > 0 on every cone force)",
        ConeVerdict::Undecided => {
            "Coulomb cones: undecided (the certificate holds for the inscribed pyramids only; \
             the cones are larger)"
        }
    }
}

pub(crate) fn read_text(path: &Path) -> Result<String, String> {
    crate::io::read_text(path, crate::io::JSON_CAP).map_err(|e| e.to_string())
}

pub(crate) fn parse_json(path: &Path, text: &str) -> Result<Value, String> {
    serde_json::from_str(text).map_err(|e| format!("{}: malformed JSON: {e}", path.display()))
}

/// What is wrong with a contact file (or one grasp of a claims file).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ContactFileError {
    pub file: Option<PathBuf>,
    /// The grasp of a claims file, by position and name.
    pub grasp: Option<String>,
    /// The contact, by position in the `contacts` list.
    pub contact: Option<usize>,
    pub message: String,
}

impl ContactFileError {
    fn new(message: impl Into<String>) -> ContactFileError {
        ContactFileError {
            file: None,
            grasp: None,
            contact: None,
            message: message.into(),
        }
    }

    fn at_contact(mut self, contact: usize) -> ContactFileError {
        self.contact = Some(contact);
        self
    }

    /// The same error, located in `file`.
    pub fn in_file(mut self, file: &Path) -> ContactFileError {
        self.file = Some(file.to_path_buf());
        self
    }

    /// The same error, located in grasp `grasp` of a claims file.
    pub fn in_grasp(mut self, grasp: String) -> ContactFileError {
        self.grasp = Some(grasp);
        self
    }
}

impl fmt::Display for ContactFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}: ", file.display())?;
        }
        if let Some(grasp) = &self.grasp {
            write!(f, "grasp {grasp}: ")?;
        }
        if let Some(contact) = self.contact {
            write!(f, "contact {contact}: ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for ContactFileError {}

type Parsed<T> = Result<T, ContactFileError>;

/// An exact number: a JSON string (integer, p/q, decimal, exponent) or a JSON integer.
/// JSON non-integers are refused: they have already been rounded to binary.
pub(crate) fn number(value: &Value, what: &str) -> Parsed<Q> {
    match value {
        Value::String(text) => {
            Q::parse(text).map_err(|e| ContactFileError::new(format!("{what}: {e}")))
        }
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => Ok(Q::from_int(i)),
            (None, Some(u)) => Ok(Q::from_bigint(u.into())),
            _ => Err(ContactFileError::new(format!(
                "{what}: {n} is a JSON float; write it as the string \"{n}\" so it is read exactly"
            ))),
        },
        other => Err(ContactFileError::new(format!(
            "{what}: expected a number as a string, found {other}"
        ))),
    }
}

fn vector(value: &Value, what: &str) -> Parsed<Vec3> {
    let items = value
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| ContactFileError::new(format!("{what}: expected 3 numbers")))?;
    let c = |i: usize| number(&items[i], &format!("{what}[{i}]"));
    Ok(Vec3::new(c(0)?, c(1)?, c(2)?))
}

fn field<'a>(object: &'a Map<String, Value>, key: &str) -> Parsed<&'a Value> {
    object
        .get(key)
        .ok_or_else(|| ContactFileError::new(format!("missing field \"{key}\"")))
}

/// The friction settings shared by the contacts of a file.
struct Friction {
    mu: Option<Q>,
    cone: usize,
}

impl Friction {
    fn mu(&self) -> Parsed<&Q> {
        self.mu.as_ref().ok_or_else(|| {
            ContactFileError::new("a normal or face contact needs \"mu\" at the top level")
        })
    }
}

fn friction_settings(top: &Map<String, Value>) -> Parsed<Friction> {
    let mu = match top.get("mu") {
        None => None,
        Some(v) => {
            let mu = number(v, "mu")?;
            if !mu.is_positive() {
                return Err(ContactFileError::new(format!(
                    "mu is {mu}; the friction coefficient must be > 0"
                )));
            }
            Some(mu)
        }
    };
    let cone = match top.get("cone") {
        None => 4,
        Some(v) => {
            let m = v.as_u64().ok_or_else(|| {
                ContactFileError::new(format!("cone: expected an integer >= 3, found {v}"))
            })?;
            if !(3..=64).contains(&m) {
                return Err(ContactFileError::new(format!(
                    "cone: {m} sides; a pyramid needs between 3 and 64"
                )));
            }
            // Bounded by 64 just above.
            m as usize
        }
    };
    Ok(Friction { mu, cone })
}

/// A contact file's grasp, and the true Coulomb cones of its contacts when every contact
/// has one (normal and face contacts; not explicit edges).
#[derive(Clone, Debug)]
pub struct ParsedGrasp {
    pub grasp: Grasp,
    pub cones: Option<Vec<ConeContact>>,
}

/// Builds the grasp of a contact file (`base` is the directory relative paths start from).
pub fn grasp_from_value(value: &Value, base: &Path) -> Parsed<ParsedGrasp> {
    let top = value
        .as_object()
        .ok_or_else(|| ContactFileError::new("expected a JSON object at the top level"))?;
    let friction = friction_settings(top)?;
    let object = match top.get("object") {
        None | Some(Value::Null) => None,
        Some(Value::String(path)) => Some(load_object(&base.join(path))?),
        Some(other) => {
            return Err(ContactFileError::new(format!(
                "object: expected a path string, found {other}"
            )))
        }
    };
    let contacts = field(top, "contacts")?
        .as_array()
        .ok_or_else(|| ContactFileError::new("contacts: expected a list"))?;
    if contacts.is_empty() {
        return Err(ContactFileError::new("contacts: the list is empty"));
    }
    let parsed = contacts
        .iter()
        .enumerate()
        .map(|(i, c)| contact(c, &friction, object.as_ref()).map_err(|e| e.at_contact(i)))
        .collect::<Parsed<Vec<(Contact, Option<ConeContact>)>>>()?;
    let cones = parsed.iter().map(|(_, cone)| cone.clone()).collect();
    let grasp = Grasp::new(parsed.into_iter().map(|(c, _)| c).collect());
    Ok(ParsedGrasp { grasp, cones })
}

fn contact(
    value: &Value,
    friction: &Friction,
    object: Option<&Object>,
) -> Parsed<(Contact, Option<ConeContact>)> {
    let c = value
        .as_object()
        .ok_or_else(|| ContactFileError::new("expected a JSON object"))?;
    let known = ["point", "normal", "face", "a", "b", "edges"];
    if let Some(key) = c.keys().find(|k| !known.contains(&k.as_str())) {
        return Err(ContactFileError::new(format!("unknown field \"{key}\"")));
    }
    if let Some(face) = c.get("face") {
        let index = face.as_u64().ok_or_else(|| {
            ContactFileError::new(format!("face: expected an index, found {face}"))
        })?;
        let object = object.ok_or_else(|| {
            ContactFileError::new("a face contact needs \"object\" at the top level")
        })?;
        let a = number(field(c, "a")?, "a")?;
        let b = number(field(c, "b")?, "b")?;
        return face_contact(object, index, &a, &b, friction);
    }
    let point = vector(field(c, "point")?, "point")?;
    match (c.get("normal"), c.get("edges")) {
        (Some(normal), None) => {
            let normal = vector(normal, "normal")?;
            if normal.is_zero() {
                return Err(ContactFileError::new("normal: the zero vector has no direction"));
            }
            let edges = normal_pyramid(&normal, friction)?;
            let cone = ConeContact {
                point: point.clone(),
                normal,
                mu: friction.mu()?.clone(),
            };
            Ok((Contact::new(point, edges), Some(cone)))
        }
        (None, Some(edges)) => {
            let list = edges
                .as_array()
                .filter(|l| !l.is_empty())
                .ok_or_else(|| ContactFileError::new("edges: expected a non-empty list"))?;
            let edges = list
                .iter()
                .enumerate()
                .map(|(j, e)| {
                    let e = vector(e, &format!("edges[{j}]"))?;
                    if e.is_zero() {
                        Err(ContactFileError::new(format!("edges[{j}] is the zero vector")))
                    } else {
                        Ok(e)
                    }
                })
                .collect::<Parsed<Vec<Vec3>>>()?;
            Ok((Contact::new(point, edges), None))
        }
        _ => Err(ContactFileError::new(
            "give exactly one of \"normal\" or \"edges\" with a \"point\" (or a \"face\" with \"a\" and \"b\")",
        )),
    }
}

fn face_contact(
    object: &Object,
    index: u64,
    a: &Q,
    b: &Q,
    friction: &Friction,
) -> Parsed<(Contact, Option<ConeContact>)> {
    let face = usize::try_from(index)
        .ok()
        .and_then(|i| object.faces.get(i))
        .ok_or_else(|| {
            ContactFileError::new(format!(
                "face {index} does not exist (the object has {} faces)",
                object.faces.len()
            ))
        })?;
    if let Some(j) = face
        .edges
        .iter()
        .position(|e| &(&e.ca * a) + &(&e.cb * b) > e.rhs)
    {
        return Err(ContactFileError::new(format!(
            "(a, b) = ({a}, {b}) lies outside face {index} (edge constraint {j})"
        )));
    }
    let edges = pyramid_edges(face, friction.mu()?, friction.cone)?;
    let point = face.point(a, b);
    let cone = ConeContact {
        point: point.clone(),
        normal: face.normal.clone(),
        mu: friction.mu()?.clone(),
    };
    Ok((Contact::new(point, edges), Some(cone)))
}

/// The pyramid of a contact given by a point and an inward normal: first face axis
/// t1 = N x e_k (e_k the coordinate axis of the normal's smallest component, the first such).
fn normal_pyramid(normal: &Vec3, friction: &Friction) -> Parsed<Vec<Vec3>> {
    let axis = (0..3)
        .min_by(|&i, &j| normal.0[i].abs().cmp(&normal.0[j].abs()).then(i.cmp(&j)))
        .unwrap_or(0);
    let mut e = Vec3::zero();
    e.0[axis] = Q::one();
    let t1 = normal.cross(&e);
    let pyramid = inscribed_pyramid_about(normal, &t1, friction.mu()?, friction.cone)
        .map_err(|e| ContactFileError::new(e.to_string()))?;
    Ok(pyramid.edges)
}

/// The inscribed rational pyramid's edges for a face.
fn pyramid_edges(face: &Face, mu: &Q, m: usize) -> Parsed<Vec<Vec3>> {
    let pyramid =
        inscribed_pyramid(face, mu, m).map_err(|e| ContactFileError::new(e.to_string()))?;
    Ok(pyramid.edges)
}

fn load_object(path: &Path) -> Parsed<Object> {
    faces::load_object(path).map_err(|e| ContactFileError::new(format!("object: {e}")))
}
