//! `certify-grasp oracle --regions CLAIMS.json`: decides exactly, at all 256 box vertices,
//! the regions a (float) planner claims (format in docs/FORMATS.md), and prints per region
//! VERIFIED, REFUTED (with a counterexample vertex) or UNDECIDED, and what was checked.
//!
//! Exit codes: 0 every claim holds, 1 some claim is refuted or undecided, 2 bad input.

use super::fc::{number, parse_json, read_text};
use super::{CliResult, Outcome};
use crate::grasp::coulomb::{cone_verdict, ConeContact, ConeVerdict};
use crate::grasp::faces::load_object;
use crate::grasp::friction::Pyramid;
use crate::grasp::verdict::{self, Verdict};
use crate::grasp::Object;
use crate::num::Q;
use crate::proof::types::CLAIM_FORCE_CLOSURE;
use crate::proof::writer::{object_format, region_proof, write_proof, RegionInput};
use crate::proof::{Proof, RegionsProof};
use crate::regions::claim::{
    box_vertex, claim_pyramids, decide_box, vertex_grasp, BoxClaim, BoxDecision, Concurrency,
    VERTICES,
};
use crate::regions::output::relative_to;
use serde_json::{json, Map, Value};
use std::fmt;
use std::path::{Path, PathBuf};

/// What a region claims.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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

/// A region claims file, parsed.
struct ClaimsFile {
    object: Object,
    /// The object path as the proofs record it.
    object_path: String,
    /// The object file as opened.
    object_file: PathBuf,
    object_bytes: Vec<u8>,
    mu: Q,
    m: usize,
    regions: Vec<NamedClaim>,
}

struct NamedClaim {
    label: String,
    kind: RegionClaimKind,
    claim: BoxClaim,
}

/// What is wrong with a region claims file: the file, the region and the field.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RegionClaimsError {
    pub file: PathBuf,
    /// The region, by position and name.
    pub region: Option<String>,
    pub message: String,
}

impl fmt::Display for RegionClaimsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.file.display())?;
        if let Some(region) = &self.region {
            write!(f, "region {region}: ")?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for RegionClaimsError {}

type Field<T> = Result<T, String>;

fn exact(value: &Value, what: &str) -> Field<Q> {
    number(value, what).map_err(|e| e.message)
}

fn known_fields(object: &Map<String, Value>, known: &[&str], what: &str) -> Field<()> {
    match object.keys().find(|k| !known.contains(&k.as_str())) {
        Some(key) => Err(format!("{what}unknown field \"{key}\"")),
        None => Ok(()),
    }
}

fn faces_field(value: Option<&Value>) -> Field<[usize; 4]> {
    let list = value
        .and_then(Value::as_array)
        .filter(|l| l.len() == 4)
        .ok_or("faces: expected a list of four face indices")?;
    let mut faces = [0; 4];
    for (i, f) in list.iter().enumerate() {
        faces[i] = f
            .as_u64()
            .and_then(|f| usize::try_from(f).ok())
            .ok_or_else(|| format!("faces[{i}]: expected a face index, found {f}"))?;
    }
    Ok(faces)
}

/// `null` / absent, a list of four 1 / -1, or a string such as `"++-+"`.
fn signs_field(value: Option<&Value>) -> Field<Option<[i8; 4]>> {
    let bad = || "signs: expected null, four of 1 / -1, or a pattern such as \"++-+\"".to_string();
    match value {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(text)) => {
            let signs: Vec<i8> = text
                .chars()
                .map(|c| match c {
                    '+' => Ok(1),
                    '-' => Ok(-1),
                    _ => Err(bad()),
                })
                .collect::<Field<_>>()?;
            signs.try_into().map(Some).map_err(|_| bad())
        }
        Some(Value::Array(list)) if list.len() == 4 => {
            let mut signs = [0; 4];
            for (i, s) in list.iter().enumerate() {
                signs[i] = match s.as_i64() {
                    Some(1) => 1,
                    Some(-1) => -1,
                    _ => return Err(format!("signs[{i}]: expected 1 or -1, found {s}")),
                };
            }
            Ok(Some(signs))
        }
        Some(_) => Err(bad()),
    }
}

/// Four rectangles `{"a": [a-, a+], "b": [b-, b+]}` as `[a-, a+, b-, b+]`.
fn box_field(value: Option<&Value>) -> Field<[[Q; 4]; 4]> {
    let list = value
        .and_then(Value::as_array)
        .filter(|l| l.len() == 4)
        .ok_or("box: expected a list of four rectangles {\"a\": [lo, hi], \"b\": [lo, hi]}")?;
    let mut bounds: [[Q; 4]; 4] = Default::default();
    for (i, rect) in list.iter().enumerate() {
        let rect = rect
            .as_object()
            .ok_or_else(|| format!("box[{i}]: expected {{\"a\": [lo, hi], \"b\": [lo, hi]}}"))?;
        known_fields(rect, &["a", "b"], &format!("box[{i}]: "))?;
        for (c, key) in ["a", "b"].iter().enumerate() {
            let ends = rect
                .get(*key)
                .and_then(Value::as_array)
                .filter(|e| e.len() == 2)
                .ok_or_else(|| format!("box[{i}].{key}: expected two numbers [lo, hi]"))?;
            for (e, end) in ends.iter().enumerate() {
                bounds[i][2 * c + e] = exact(end, &format!("box[{i}].{key}[{e}]"))?;
            }
        }
    }
    Ok(bounds)
}

fn region_claim(value: &Value) -> Field<(Option<String>, RegionClaimKind, BoxClaim)> {
    let r = value.as_object().ok_or("expected a JSON object")?;
    known_fields(r, &["name", "claim", "faces", "signs", "box"], "")?;
    let name = match r.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(n)) => Some(n.clone()),
        Some(other) => return Err(format!("name: expected a string, found {other}")),
    };
    let kind = match r.get("claim").and_then(Value::as_str) {
        Some("force-closure") => RegionClaimKind::ForceClosure,
        Some("equilibrium") => RegionClaimKind::Equilibrium,
        _ => return Err("claim: expected \"force-closure\" or \"equilibrium\"".to_string()),
    };
    let claim = BoxClaim {
        faces: faces_field(r.get("faces"))?,
        signs: signs_field(r.get("signs"))?,
        bounds: box_field(r.get("box"))?,
    };
    Ok((name, kind, claim))
}

fn read_claims(path: &Path) -> Result<ClaimsFile, Box<dyn std::error::Error>> {
    let text = read_text(path)?;
    let value = parse_json(path, &text)?;
    let err = |region: Option<String>, message: String| RegionClaimsError {
        file: path.to_path_buf(),
        region,
        message,
    };
    let top = value
        .as_object()
        .ok_or_else(|| err(None, "expected a JSON object at the top level".into()))?;
    known_fields(top, &["tool", "object", "mu", "m", "regions"], "").map_err(|m| err(None, m))?;
    let object_path = top
        .get("object")
        .and_then(Value::as_str)
        .ok_or_else(|| err(None, "object: expected the mesh file's path".into()))?
        .to_string();
    let full = path.parent().unwrap_or(Path::new("")).join(&object_path);
    let object_bytes = std::fs::read(&full)
        .map_err(|e| err(None, format!("object: cannot read {}: {e}", full.display())))?;
    let object = load_object(&full).map_err(|e| err(None, format!("object: {e}")))?;
    let mu = top
        .get("mu")
        .ok_or_else(|| "mu: missing".to_string())
        .and_then(|v| exact(v, "mu"))
        .map_err(|m| err(None, m))?;
    if !mu.is_positive() {
        return Err(err(None, format!("mu is {mu}; it must be > 0")).into());
    }
    let m = top
        .get("m")
        .and_then(Value::as_u64)
        .filter(|m| (3..=64).contains(m))
        .ok_or_else(|| err(None, "m: expected the pyramid's edge count, 3 to 64".into()))?;
    let list = top
        .get("regions")
        .and_then(Value::as_array)
        .ok_or_else(|| err(None, "regions: expected a list".into()))?;
    let mut regions = Vec::with_capacity(list.len());
    for (i, r) in list.iter().enumerate() {
        // Regions are numbered from 1, as their proofs `region-0001.proof.json`, ...
        let number = i + 1;
        let (name, kind, claim) = region_claim(r).map_err(|m| err(Some(number.to_string()), m))?;
        let label = name.map_or_else(|| number.to_string(), |n| format!("{number} ({n})"));
        regions.push(NamedClaim { label, kind, claim });
    }
    Ok(ClaimsFile {
        object,
        object_path,
        object_file: full,
        object_bytes,
        mu,
        // Bounded by 64 above.
        m: m as usize,
        regions,
    })
}

/// The conclusion for one claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Status {
    Verified,
    Refuted,
    Undecided,
}

impl Status {
    fn name(self) -> &'static str {
        match self {
            Status::Verified => "VERIFIED",
            Status::Refuted => "REFUTED",
            Status::Undecided => "UNDECIDED",
        }
    }
}

/// A counterexample: a box vertex and why it contradicts the claim.
struct Counterexample {
    vertex: usize,
    reason: String,
}

/// What the exact certificate at a counterexample vertex shows for the true Coulomb cones of
/// mu (the verdicts are for the inscribed pyramids, which lie strictly inside them).
fn cone_conclusion(file: &ClaimsFile, claim: &BoxClaim, vertex: usize) -> Option<ConeVerdict> {
    let pyramids = claim_pyramids(&file.object, claim, &file.mu, file.m).ok()?;
    let v = box_vertex(&file.object, claim, vertex);
    let certificate = verdict::decide_grasp(&vertex_grasp(&v, &pyramids)).ok()?;
    let cones: Vec<ConeContact> = (0..4)
        .map(|i| ConeContact {
            point: v.points[i].clone(),
            normal: file.object.faces[claim.faces[i]].normal.clone(),
            mu: file.mu.clone(),
        })
        .collect();
    Some(cone_verdict(&certificate, &cones))
}

fn describe_cones(c: ConeVerdict) -> &'static str {
    match c {
        ConeVerdict::ForceClosure => {
            "force closure: the refutation holds for the inscribed pyramids only"
        }
        ConeVerdict::NotForceClosure => {
            "not force closure either (h . w >= 0 on every cone force): refuted for the cones too"
        }
        ConeVerdict::None => {
            "no equilibrium either (h . w > 0 on every cone force): refuted for the cones too"
        }
        ConeVerdict::Undecided => {
            "undecided (the certificate holds for the pyramids only; the cones are larger)"
        }
    }
}

/// A decided claim with everything the report says.
struct Judged {
    label: String,
    kind: RegionClaimKind,
    claim: BoxClaim,
    decision: BoxDecision,
    status: Status,
    counterexample: Option<Counterexample>,
    /// Why an undecided claim is undecided.
    undecided: Option<String>,
    /// Whether a region proof with the force-closure claim passes the checker.
    whole_box_force_closure: Result<(), String>,
    /// The region proof the checker accepts, when the box is a concurrent-grasp region.
    proof: Option<RegionsProof>,
    /// For a counterexample vertex whose contacts are in their faces: the conclusion for
    /// the true Coulomb cones.
    cones: Option<ConeVerdict>,
}

fn signs_text(signs: &[i8; 4]) -> String {
    signs
        .iter()
        .map(|&s| if s < 0 { '-' } else { '+' })
        .collect()
}

/// The counterexample to the force-closure claim, if any.
fn force_closure_counterexample(d: &BoxDecision, faces: &[usize; 4]) -> Option<Counterexample> {
    if let Some(o) = &d.outside {
        return Some(outside_counterexample(o.vertex, o.contact, o.edge, faces));
    }
    d.first_not_force_closure().map(|vertex| Counterexample {
        vertex,
        reason: format!(
            "not force closure (exact verdict: {})",
            d.verdicts.get(vertex).copied().unwrap_or(Verdict::None)
        ),
    })
}

fn outside_counterexample(
    vertex: usize,
    contact: usize,
    edge: usize,
    faces: &[usize; 4],
) -> Counterexample {
    Counterexample {
        vertex,
        reason: format!(
            "contact {contact} lies outside face {} (edge constraint {edge})",
            faces[contact]
        ),
    }
}

/// The status of the equilibrium claim, its counterexample, or why it is undecided.
fn equilibrium_status(
    d: &BoxDecision,
    faces: &[usize; 4],
) -> (Status, Option<Counterexample>, Option<String>) {
    if let Some(o) = &d.outside {
        let c = outside_counterexample(o.vertex, o.contact, o.edge, faces);
        return (Status::Refuted, Some(c), None);
    }
    if let Some(vertex) = d.first_without_equilibrium() {
        let reason = "no equilibrium (exact verdict: none)".to_string();
        return (
            Status::Refuted,
            Some(Counterexample { vertex, reason }),
            None,
        );
    }
    match &d.concurrency {
        Concurrency::Certified { .. } => (Status::Verified, None, None),
        Concurrency::NoFocusPoint { signs, vertex } => {
            let reason = format!("no focus point for signs {}", signs_text(signs));
            let c = Counterexample {
                vertex: *vertex,
                reason,
            };
            (Status::Refuted, Some(c), None)
        }
        Concurrency::NoCommonPattern { vertex } => {
            let reason =
                "no focus point for any sign pattern that has one at every lower-numbered \
                          vertex (no pattern fits the whole box)"
                    .to_string();
            let c = Counterexample {
                vertex: *vertex,
                reason,
            };
            (Status::Refuted, Some(c), None)
        }
        Concurrency::P3Fails(failure) => (
            Status::Undecided,
            None,
            Some(format!(
                "P3 fails for the four pyramids ({failure}), so focus points would not give \
                 equilibrium; every vertex is in equilibrium, but only the vertices were checked"
            )),
        ),
        Concurrency::OutsideFace => (Status::Refuted, None, None),
    }
}

/// Builds the region proof of a concurrent box (the builder runs the checker on it and keeps
/// the strongest claim accepted).
fn concurrent_region_proof(
    file: &ClaimsFile,
    number: usize,
    claim: &BoxClaim,
    decision: &BoxDecision,
    pyramids: &[Pyramid],
) -> Result<RegionsProof, String> {
    let Concurrency::Certified { signs } = decision.concurrency else {
        return Err("the box is not certified as a concurrent-grasp region".to_string());
    };
    let input = RegionInput {
        object: &file.object,
        object_path: &file.object_path,
        object_format: object_format(&file.object_file).map_err(|e| e.to_string())?,
        object_bytes: &file.object_bytes,
        mu: &file.mu,
        number,
        faces: claim.faces,
        signs,
        pyramids: [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]],
        bounds: claim.bounds.clone(),
    };
    region_proof(&input).map_err(|e| format!("no region proof: {e}"))
}

/// `Ok` when the proof's claim is force closure over the whole box.
fn whole_box_force_closure(proof: &Result<RegionsProof, String>) -> Result<(), String> {
    let proof = proof.as_ref().map_err(Clone::clone)?;
    match proof.regions.first() {
        Some(r) if r.claim == CLAIM_FORCE_CLOSURE => Ok(()),
        _ => Err(
            "the checker accepts only non-marginal equilibrium: no certificate that the \
             contacts are never collinear (docs/PROOF_FORMAT.md, item 6)"
                .to_string(),
        ),
    }
}

/// Judges the claim numbered `number` (from 1).
fn judge(
    path: &Path,
    file: &ClaimsFile,
    number: usize,
    named: &NamedClaim,
) -> Result<Judged, RegionClaimsError> {
    let in_region = |message: String| RegionClaimsError {
        file: path.to_path_buf(),
        region: Some(named.label.clone()),
        message,
    };
    let claim = &named.claim;
    let decision =
        decide_box(&file.object, claim, &file.mu, file.m).map_err(|e| in_region(e.to_string()))?;
    let pyramids = claim_pyramids(&file.object, claim, &file.mu, file.m)
        .map_err(|e| in_region(e.to_string()))?;
    let (status, counterexample, undecided) = match named.kind {
        RegionClaimKind::ForceClosure => {
            match force_closure_counterexample(&decision, &claim.faces) {
                Some(c) => (Status::Refuted, Some(c), None),
                None => (Status::Verified, None, None),
            }
        }
        RegionClaimKind::Equilibrium => equilibrium_status(&decision, &claim.faces),
    };
    let cones = match (&counterexample, &decision.outside) {
        (Some(c), None) => cone_conclusion(file, claim, c.vertex),
        _ => None,
    };
    let proof = concurrent_region_proof(file, number, claim, &decision, &pyramids);
    let whole = whole_box_force_closure(&proof);
    Ok(Judged {
        label: named.label.clone(),
        kind: named.kind,
        claim: claim.clone(),
        decision,
        status,
        counterexample,
        undecided,
        whole_box_force_closure: whole,
        proof: proof.ok(),
        cones,
    })
}

/// Runs `oracle --regions`; with `proofs`, writes the region proof of every box that is a
/// concurrent-grasp region to `proofs/region-NNNN.proof.json` (NNNN from 0001, in file order).
pub fn run(path: &Path, as_json: bool, proofs: Option<&Path>) -> CliResult {
    let mut file = read_claims(path)?;
    if let Some(dir) = proofs {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
        file.object_path = relative_to(&file.object_file, dir);
    }
    let mut judged = Vec::with_capacity(file.regions.len());
    for (i, named) in file.regions.iter().enumerate() {
        judged.push(judge(path, &file, i + 1, named)?);
    }
    if let Some(dir) = proofs {
        let written = write_proofs(dir, &judged)?;
        eprintln!("wrote {written} region proofs to {}", dir.display());
    }
    if as_json {
        let list: Vec<Value> = judged.iter().map(|j| judged_json(&file, j)).collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({ "regions": list }))?
        );
    } else {
        for j in &judged {
            print_judged(&file, j);
        }
        let count = |s: Status| judged.iter().filter(|j| j.status == s).count();
        println!(
            "{} regions: {} verified, {} refuted, {} undecided",
            judged.len(),
            count(Status::Verified),
            count(Status::Refuted),
            count(Status::Undecided)
        );
    }
    Ok(if judged.iter().all(|j| j.status == Status::Verified) {
        Outcome::Success
    } else {
        Outcome::Refuted
    })
}

/// Writes the proofs of the concurrent regions; returns how many.
fn write_proofs(dir: &Path, judged: &[Judged]) -> Result<usize, String> {
    let mut written = 0;
    for (i, j) in judged.iter().enumerate() {
        if let Some(proof) = &j.proof {
            let path = dir.join(format!("region-{:04}.proof.json", i + 1));
            write_proof(&path, &Proof::Regions(Box::new(proof.clone())))
                .map_err(|e| format!("{}: cannot write: {e}", path.display()))?;
            written += 1;
        }
    }
    Ok(written)
}

/// What was checked at the vertices, as one line.
fn vertices_checked(d: &BoxDecision) -> String {
    match &d.outside {
        Some(o) => format!(
            "the contacts of every vertex against their faces; vertex {} has a contact \
             outside its face, so no verdicts were computed",
            o.vertex
        ),
        None => format!(
            "every vertex ({VERTICES} of {VERTICES}), exact verdict for the inscribed pyramids: \
             force-closure at {}, marginal at {}, none at {}",
            d.count(Verdict::ForceClosure),
            d.count(Verdict::Marginal),
            d.count(Verdict::None)
        ),
    }
}

/// What the concurrent-grasp test showed, as one line.
fn equilibrium_line(d: &BoxDecision) -> String {
    match &d.concurrency {
        Concurrency::Certified { signs } => format!(
            "the whole box is in non-marginal equilibrium (signs {}: a focus point at every \
             vertex, P3 holds, and P_s is convex)",
            signs_text(signs)
        ),
        Concurrency::NoFocusPoint { signs, vertex } => format!(
            "not a concurrent-grasp region: vertex {vertex} has no focus point for signs {}",
            signs_text(signs)
        ),
        Concurrency::NoCommonPattern { vertex } => format!(
            "not a concurrent-grasp region: no sign pattern has a focus point at every vertex \
             (the last candidates fail at vertex {vertex})"
        ),
        Concurrency::P3Fails(f) => format!("not certified: P3 fails ({f})"),
        Concurrency::OutsideFace => "not a region of grasps of the object".to_string(),
    }
}

fn force_closure_line(j: &Judged) -> String {
    match &j.whole_box_force_closure {
        Ok(()) => "the whole box (Proposition 1: the region proof with the force-closure claim \
                   passes the checker: non-marginal equilibrium, and the contacts are never \
                   collinear)"
            .to_string(),
        Err(why) => format!("only the vertices were checked inside the box ({why})"),
    }
}

fn print_judged(file: &ClaimsFile, j: &Judged) {
    println!(
        "region {}: claimed {}: {}",
        j.label,
        j.kind.name(),
        j.status.name()
    );
    if let Some(c) = &j.counterexample {
        println!("  counterexample: vertex {}: {}", c.vertex, c.reason);
        let v = box_vertex(&file.object, &j.claim, c.vertex);
        for i in 0..4 {
            println!(
                "    contact {i}: face {}, (a, b) = ({}, {}), point {}",
                j.claim.faces[i], v.ab[i].0, v.ab[i].1, v.points[i]
            );
        }
        if let Some(cones) = j.cones {
            println!("    Coulomb cones: {}", describe_cones(cones));
        }
    }
    if let Some(why) = &j.undecided {
        println!("  undecided: {why}");
    }
    println!("  checked: {}", vertices_checked(&j.decision));
    println!("  equilibrium: {}", equilibrium_line(&j.decision));
    println!("  force closure: {}", force_closure_line(j));
}

fn judged_json(file: &ClaimsFile, j: &Judged) -> Value {
    let counterexample = j.counterexample.as_ref().map(|c| {
        let v = box_vertex(&file.object, &j.claim, c.vertex);
        let contacts: Vec<Value> = (0..4)
            .map(|i| {
                json!({
                    "face": j.claim.faces[i],
                    "a": v.ab[i].0.to_string(),
                    "b": v.ab[i].1.to_string(),
                    "point": v.points[i].0.iter().map(Q::to_string).collect::<Vec<_>>(),
                })
            })
            .collect();
        json!({
            "vertex": c.vertex,
            "reason": c.reason,
            "contacts": contacts,
            "cones": j.cones.map(ConeVerdict::name),
        })
    });
    let d = &j.decision;
    let certified_signs = match &d.concurrency {
        Concurrency::Certified { signs } => Some(signs.to_vec()),
        _ => None,
    };
    json!({
        "name": j.label,
        "claim": j.kind.name(),
        "status": j.status.name(),
        "counterexample": counterexample,
        "undecided": j.undecided,
        "contacts_outside_faces": d.outside.is_some(),
        "verdicts": {
            "force-closure": d.count(Verdict::ForceClosure),
            "marginal": d.count(Verdict::Marginal),
            "none": d.count(Verdict::None),
        },
        "equilibrium_whole_box": certified_signs.is_some(),
        "equilibrium_signs": certified_signs,
        "equilibrium": equilibrium_line(d),
        "force_closure_whole_box": j.whole_box_force_closure.is_ok(),
        "proof_claim": j.proof.as_ref().and_then(|p| p.regions.first()).map(|r| r.claim.clone()),
        "force_closure": force_closure_line(j),
    })
}
