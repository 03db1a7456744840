//! The independent checker, the trusted kernel. It imports only `crate::num`, the proof
//! types and reader (a test enforces this) and never calls the planner or an LP: it reads
//! the object file with its own reader, in the format the proof declares, and verifies
//! every item of SPEC section 6 exactly.

pub mod face;
pub mod failure;
pub mod hull;
pub mod mesh;
pub mod pyramid;
pub mod quality;
pub mod region;
pub mod report;
pub mod vector;
pub mod verdict;

pub use failure::{Failure, Item};
pub use report::Report;

use crate::proof::reader::{for_each_region, read_proof_head, ProofHead, ReadError};
use crate::proof::types::{
    misplaced_forces_in, FaceRecord, ObjectRef, Proof, Rat, RegionRecord, RegionsHeader,
    RegionsProof, CLAIM_EQUILIBRIUM, CLAIM_FORCE_CLOSURE, MAX_QUALITY_BASES, MAX_QUALITY_WORK,
    M_RANGE, VERSIONS_READ,
};
use sha2::{Digest, Sha256};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::path::{Path, PathBuf};

/// Why a file was not verified: it could not be read or is not a proof this checker reads
/// (exit 2), or it is a proof and its claim was rejected (exit 1).
#[derive(Debug)]
pub enum CheckError {
    /// A file that does not exist, cannot be read, is not a regular file or is larger than
    /// its cap ([`crate::io`]).
    Unreadable(crate::io::ReadError),
    /// The proof file is not UTF-8, not JSON, of another format or version, or does not fit
    /// the format (a missing or unknown field, a malformed number, a string over the limit).
    NotAProof { path: PathBuf, error: ReadError },
    /// The object file the proof names (resolved against the proof's directory, no
    /// `--object` given) cannot be read.
    ObjectUnreadable {
        named: String,
        error: crate::io::ReadError,
    },
    /// The proof is well-formed and its claim is rejected.
    Rejected(Failure),
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckError::Unreadable(error) => write!(f, "{error}"),
            CheckError::NotAProof { path, error } => {
                write!(
                    f,
                    "{}: not a proof this checker reads: {error}",
                    path.display()
                )
            }
            CheckError::ObjectUnreadable { named, error } => write!(
                f,
                "{error} (the object the proof names, '{}', resolved against the proof's \
                 directory; if the object has moved, give its path with --object, whose \
                 hash is still checked)",
                crate::io::printable(named)
            ),
            CheckError::Rejected(failure) => write!(f, "{failure}"),
        }
    }
}

impl std::error::Error for CheckError {}

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Reads and checks a proof file; the object is the one it names (relative to the proof's
/// directory) unless `object` overrides the path. Returns the verified claim in full.
///
/// A region proof is read twice: once whole, keeping everything but its regions (so that
/// a file that is no proof is told apart before anything is checked), then region by
/// region, each checked and dropped: memory for the faces and one region, whatever the
/// number of regions.
pub fn check_file(proof_path: &Path, object: Option<&Path>) -> Result<Report, CheckError> {
    let read =
        |path: &Path, cap: u64| crate::io::read_bytes(path, cap).map_err(CheckError::Unreadable);
    let bytes = read(proof_path, crate::io::PROOF_CAP)?;
    let not_a_proof = |error| CheckError::NotAProof {
        path: proof_path.to_path_buf(),
        error,
    };
    let object_bytes = |r: &ObjectRef| match object {
        Some(path) => read(path, crate::io::MESH_CAP),
        None => crate::io::read_bytes(&resolve(proof_path, &r.path), crate::io::MESH_CAP).map_err(
            |error| CheckError::ObjectUnreadable {
                named: r.path.clone(),
                error,
            },
        ),
    };
    match read_proof_head(&bytes).map_err(not_a_proof)? {
        ProofHead::GraspVerdict(p) => {
            let object = p.object.as_ref().map(object_bytes).transpose()?;
            check_proof(&Proof::GraspVerdict(p), object.as_deref()).map_err(CheckError::Rejected)
        }
        ProofHead::Regions { header, numbers } => {
            let object = object_bytes(&header.object)?;
            let head = Head::of_header(header.as_ref());
            let rejected = CheckError::Rejected;
            check_claim_shape(head, &numbers).map_err(rejected)?;
            let verified = object_and_faces(head, &object).map_err(rejected)?;
            let mut checks = RegionChecks::new(head, &verified);
            let mut failure = None;
            for_each_region(&bytes, |_, region| match checks.region(&region) {
                Ok(()) => true,
                Err(f) => {
                    failure = Some(f);
                    false
                }
            })
            .map_err(not_a_proof)?;
            match failure {
                Some(f) => Err(CheckError::Rejected(f)),
                None => Ok(checks.report()),
            }
        }
    }
}

/// The object path of a proof, resolved against the proof file's directory.
pub fn resolve(proof_path: &Path, object_path: &str) -> PathBuf {
    let p = Path::new(object_path);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        proof_path.parent().unwrap_or(Path::new("")).join(p)
    }
}

/// Checks a parsed proof against the object file's bytes; returns the claim in full.
pub fn check_proof(proof: &Proof, object: Option<&[u8]>) -> Result<Report, Failure> {
    match (proof, object) {
        (Proof::Regions(p), Some(bytes)) => check_regions(p, bytes),
        (Proof::Regions(_), None) => Err(Failure::at(Item::Object, "no object file given")),
        (Proof::GraspVerdict(p), object) => {
            if let (Some(r), Some(bytes)) = (&p.object, object) {
                check_hash(r, bytes)?;
            }
            let claim = verdict::check(p)?;
            Ok(report::grasp(p, claim))
        }
    }
}

fn check_hash(object: &ObjectRef, bytes: &[u8]) -> Result<(), Failure> {
    let actual = sha256_hex(bytes);
    failure::ensure(actual == object.sha256, &Item::Object, || {
        format!(
            "SHA-256 of the object file is {actual}, the proof names {}",
            object.sha256
        )
    })
}

/// The object and faces of a region proof, verified (items 1 and 2).
pub struct Verified {
    pub mesh: mesh::Mesh,
    pub sigma: crate::num::Q,
    /// Per face record, in the proof's order: its index, the face and its pyramid.
    pub faces: Vec<(usize, face::Face, pyramid::Pyramid)>,
}

/// Everything of a region proof but its regions, borrowed (from a proof in memory or from
/// the header of a streamed one).
#[derive(Clone, Copy)]
pub struct Head<'a> {
    pub version: u64,
    pub object: &'a ObjectRef,
    pub mu: &'a Rat,
    pub m: usize,
    pub faces: &'a [FaceRecord],
}

impl<'a> Head<'a> {
    pub fn of(proof: &'a RegionsProof) -> Head<'a> {
        Head {
            version: proof.version,
            object: &proof.object,
            mu: &proof.mu,
            m: proof.m,
            faces: &proof.faces,
        }
    }

    pub fn of_header(header: &'a RegionsHeader) -> Head<'a> {
        Head {
            version: header.version,
            object: &header.object,
            mu: &header.mu,
            m: header.m,
            faces: &header.faces,
        }
    }
}

/// What a proof must claim before anything is computed: a version this checker reads, mu >
/// 0, m in [`M_RANGE`], at least one region, region numbers (in file order) from 1 and
/// distinct. (The reader refuses other versions, and fields of one version in a file of
/// the other, already; a proof built in memory comes here without it.)
fn check_claim_shape(head: Head, numbers: &[usize]) -> Result<(), Failure> {
    let item = Item::Proof;
    failure::ensure(VERSIONS_READ.contains(&head.version), &item, || {
        format!("version {} is not read by this checker", head.version)
    })?;
    let mu = &head.mu.0;
    failure::ensure(mu.is_positive(), &item, || {
        format!("mu = {mu} is not positive")
    })?;
    failure::ensure(M_RANGE.contains(&head.m), &item, || {
        format!(
            "m = {} is outside {} to {} (P3 costs 4 m^3 determinants)",
            head.m,
            M_RANGE.start(),
            M_RANGE.end()
        )
    })?;
    failure::ensure(!numbers.is_empty(), &item, || {
        "claims no region (a proof must claim at least one)".into()
    })?;
    let mut seen = BTreeSet::new();
    for (k, &number) in numbers.iter().enumerate() {
        failure::ensure(number >= 1, &item, || {
            format!(
                "the region at position {k} of the list has number 0; regions are numbered from 1"
            )
        })?;
        failure::ensure(seen.insert(number), &item, || {
            format!("region number {number} is used twice")
        })?;
    }
    Ok(())
}

/// [`check_claim_shape`] for a proof in memory, with its regions' version fields.
fn check_proof_shape(proof: &RegionsProof) -> Result<(), Failure> {
    failure::ensure(VERSIONS_READ.contains(&proof.version), &Item::Proof, || {
        format!("version {} is not read by this checker", proof.version)
    })?;
    if let Some(m) = proof.misplaced_forces() {
        let region = proof.regions[m.region].number;
        return Err(Failure::at(
            Item::Vertex {
                region,
                vertex: m.vertex,
            },
            m.detail,
        ));
    }
    let numbers: Vec<usize> = proof.regions.iter().map(|r| r.number).collect();
    check_claim_shape(Head::of(proof), &numbers)
}

/// Items 1 and 2: the object file's hash, the mesh (read in the declared format), its
/// polygons, closedness, connectedness, orientation and embeddedness, the centre of mass,
/// mu, m, every face and every pyramid.
pub fn check_object_and_faces(proof: &RegionsProof, bytes: &[u8]) -> Result<Verified, Failure> {
    check_proof_shape(proof)?;
    object_and_faces(Head::of(proof), bytes)
}

/// Items 1 and 2 once the claim's shape is checked.
fn object_and_faces(head: Head, bytes: &[u8]) -> Result<Verified, Failure> {
    let object = Item::Object;
    check_hash(head.object, bytes)?;
    let in_object = |e: String| Failure::at(object.clone(), e);
    let mesh = mesh::parse(head.object.format, bytes).map_err(in_object)?;
    mesh.check_polygons().map_err(in_object)?;
    mesh.closed_and_oriented().map_err(in_object)?;
    mesh.connected().map_err(in_object)?;
    let mass = mesh.mass();
    let sigma = mass.orientation().map_err(in_object)?;
    mesh.embedded().map_err(in_object)?;
    let claimed = vector::of(&head.object.centre_of_mass);
    failure::ensure(mass.centre_is(&claimed), &object, || {
        format!(
            "centre of mass is {}, not {}",
            mass.show_centre(),
            vector::show(&claimed)
        )
    })?;
    let mut faces: Vec<(usize, face::Face, pyramid::Pyramid)> = Vec::new();
    let mut indices = BTreeSet::new();
    for record in head.faces {
        failure::ensure(
            indices.insert(record.index),
            &Item::Face {
                index: record.index,
            },
            || "listed twice".into(),
        )?;
        let f = face::check(record, &mesh, &sigma)?;
        let edges: Vec<vector::V> = record.pyramid.iter().map(vector::of).collect();
        let p = pyramid::check(&edges, &f.normal, &head.mu.0, head.m, record.index)?;
        faces.push((record.index, f, p));
    }
    Ok(Verified { mesh, sigma, faces })
}

/// The positions in the face list of a region's four faces (distinct, all listed), by
/// `positions` (face index to position).
fn region_faces(
    positions: &BTreeMap<usize, usize>,
    region: &RegionRecord,
    item: &Item,
) -> Result<[usize; 4], Failure> {
    let mut picked = [0; 4];
    for (i, index) in region.faces.iter().enumerate() {
        let at = positions.get(index).copied().ok_or_else(|| {
            Failure::at(
                item.clone(),
                format!("face {index} of contact {i} is not in the proof's face list"),
            )
        })?;
        failure::ensure(!picked[..i].contains(&at), item, || {
            format!("face {index} is used twice")
        })?;
        picked[i] = at;
    }
    Ok(picked)
}

/// Face index to position in the face list.
fn face_positions(verified: &Verified) -> BTreeMap<usize, usize> {
    verified
        .faces
        .iter()
        .enumerate()
        .map(|(at, (index, _, _))| (*index, at))
        .collect()
}

fn contacts<'a>(verified: &'a Verified, picked: &[usize; 4]) -> [region::Contact<'a>; 4] {
    picked.map(|at| region::Contact {
        face: &verified.faces[at].1,
        pyramid: &verified.faces[at].2,
    })
}

/// Checks one vertex's certificate on its own (with the faces and pyramids it uses); `r`
/// is the region's position in the file's list.
pub fn check_one_vertex(
    proof: &RegionsProof,
    verified: &Verified,
    r: usize,
    k: usize,
) -> Result<(), Failure> {
    let region = proof
        .regions
        .get(r)
        .ok_or_else(|| Failure::at(Item::Proof, format!("no region at position {r}")))?;
    let item = Item::Vertex {
        region: region.number,
        vertex: k,
    };
    let cert = region
        .vertices
        .get(k)
        .ok_or_else(|| Failure::at(item.clone(), "no such vertex"))?;
    let picked = region_faces(
        &face_positions(verified),
        region,
        &Item::Region {
            region: region.number,
        },
    )?;
    let contacts = contacts(verified, &picked);
    let x = region::vertex_contacts(&contacts, &region.rects, k % 256);
    region::check_vertex(&contacts, &region.signs, &x, cert, &item)
}

/// A P3 decision's key: the four pyramids' exact integer edges, in contact order.
type P3Key<'v> = [&'v [vector::IV]; 4];

/// The regions of one proof, checked one at a time against its verified object and faces.
/// What depends only on the faces is decided once and kept: P3 per four pyramids (keyed
/// by their exact edges), maximality per face, and per ordered pair of faces the corners
/// of one on the other's plane; so the cost of a region does not grow with the number of
/// regions or with the faces' corner counts (beyond `O(log n)` point tests).
struct RegionChecks<'v> {
    head: Head<'v>,
    verified: &'v Verified,
    positions: BTreeMap<usize, usize>,
    p3: BTreeMap<P3Key<'v>, Result<(), [usize; 4]>>,
    maximal: BTreeMap<usize, Result<(), Failure>>,
    on_plane: BTreeMap<(usize, usize), region::OnPlane>,
    convex: Option<bool>,
    /// The quality bases listed so far, and their number times their hull's points
    /// (bounded by [`MAX_QUALITY_BASES`] and [`MAX_QUALITY_WORK`] per file).
    quality_bases: usize,
    quality_work: usize,
    lines: Vec<Vec<String>>,
}

impl<'v> RegionChecks<'v> {
    fn new(head: Head<'v>, verified: &'v Verified) -> RegionChecks<'v> {
        RegionChecks {
            head,
            verified,
            positions: face_positions(verified),
            p3: BTreeMap::new(),
            maximal: BTreeMap::new(),
            on_plane: BTreeMap::new(),
            convex: None,
            quality_bases: 0,
            quality_work: 0,
            lines: Vec::new(),
        }
    }

    /// Items 4 to 6 for one region.
    fn region(&mut self, region: &RegionRecord) -> Result<(), Failure> {
        let verified = self.verified;
        let item = Item::Region {
            region: region.number,
        };
        if let Some(m) = misplaced_forces_in(self.head.version, 0, region) {
            let vertex = m.vertex;
            let at = Item::Vertex {
                region: region.number,
                vertex,
            };
            return Err(Failure::at(at, m.detail));
        }
        region::check_shape(region, &item)?;
        let picked = region_faces(&self.positions, region, &item)?;
        let contacts = contacts(verified, &picked);
        // Each vertex's certificate first (it stands on its own), then P3, which extends
        // them to every grasp of the box. A vertex takes one of four corners of each
        // rectangle: those sixteen points are computed, and tested against their faces,
        // once.
        let corners = region::rect_corners(&contacts, &region.rects);
        let fracs = corners
            .each_ref()
            .map(|row| row.each_ref().map(vector::frac));
        let inside = region::corners_in_faces(&contacts, &corners);
        for (k, cert) in region.vertices.iter().enumerate() {
            let at: [region::VertexContact; 4] = std::array::from_fn(|i| {
                let c = region::corner_of(k, i);
                region::VertexContact {
                    x: &corners[i][c],
                    frac: &fracs[i][c],
                    inside: inside[i][c],
                }
            });
            region::check_vertex_at(
                &contacts,
                &region.signs,
                &at,
                cert,
                &Item::Vertex {
                    region: region.number,
                    vertex: k,
                },
            )?;
        }
        let key: P3Key<'v> = picked.map(|at| verified.faces[at].2.int_edges.as_slice());
        let p3 = *self
            .p3
            .entry(key)
            .or_insert_with(|| pyramid::p3([0, 1, 2, 3].map(|i| &verified.faces[picked[i]].2)));
        pyramid::p3_failure(p3, region.number)?;
        if region.claim == CLAIM_FORCE_CLOSURE
            && region::non_collinear_triple_at(&contacts, &region.rects, &fracs).is_none()
        {
            let is_convex = *self
                .convex
                .get_or_insert_with(|| verified.mesh.is_convex(&verified.sigma));
            failure::ensure(is_convex, &item, || {
                "claims force closure but the object is not convex".into()
            })?;
            for &at in &picked {
                self.maximal
                    .entry(at)
                    .or_insert_with(|| {
                        face::check_maximal(
                            &self.head.faces[at],
                            &verified.faces[at].1,
                            &verified.mesh,
                        )
                    })
                    .clone()?;
            }
            let mut on: [[region::OnPlane; 4]; 4] = Default::default();
            for i in 0..4 {
                for j in 0..4 {
                    if i != j {
                        let (fi, fj) = (&verified.faces[picked[i]].1, &verified.faces[picked[j]].1);
                        on[i][j] = self
                            .on_plane
                            .entry((picked[i], picked[j]))
                            .or_insert_with(|| region::corners_on_plane(fi, fj))
                            .clone();
                    }
                }
            }
            region::check_rects_apart_on(&on, &region.rects, &item)?;
        } else if region.claim != CLAIM_FORCE_CLOSURE {
            failure::ensure(region.claim == CLAIM_EQUILIBRIUM, &item, || {
                format!("unknown claim '{}'", region.claim)
            })?;
        }
        let mut lines = report::region(region, &contacts);
        if let Some(record) = &region.quality {
            let points =
                hull::hull_points(record.metric, &record.forces.each_ref().map(|f| f.0.len()))
                    .map_err(|why| Failure::at(item.clone(), format!("quality: {why}")))?;
            self.quality_bases += record.bases.len();
            self.quality_work = self
                .quality_work
                .saturating_add(record.bases.len().saturating_mul(points.len()));
            failure::ensure(
                self.quality_bases <= MAX_QUALITY_BASES && self.quality_work <= MAX_QUALITY_WORK,
                &item,
                || {
                    format!(
                        "quality: the file's quality records list more than {MAX_QUALITY_BASES} \
                         bases, or more than {MAX_QUALITY_WORK} bases times hull points, in all \
                         (the limits)"
                    )
                },
            )?;
            let faces = contacts.each_ref().map(|c| c.face);
            let bound = quality::check_bound(record, &self.head.mu.0, faces, &corners)
                .map_err(|why| Failure::at(item.clone(), format!("quality: {why}")))?;
            let at_centre_of_mass = record.centre == self.head.object.centre_of_mass;
            lines.push(report::quality(record, &bound, at_centre_of_mass));
        }
        self.lines.push(lines);
        Ok(())
    }

    fn report(self) -> Report {
        report::regions(self.head.object, self.head.mu, self.head.m, self.lines)
    }
}

/// Checks a file of region proofs against the object file's bytes (read in the format the
/// proof declares). Returns the claim in full: object, mu, m, and per region its sentence,
/// faces, signs and box in face and object coordinates.
pub fn check_regions(proof: &RegionsProof, bytes: &[u8]) -> Result<Report, Failure> {
    let verified = check_object_and_faces(proof, bytes)?;
    let mut checks = RegionChecks::new(Head::of(proof), &verified);
    for region in &proof.regions {
        checks.region(region)?;
    }
    Ok(checks.report())
}
