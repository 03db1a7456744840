//! The independent checker, the trusted kernel. It imports only `crate::num`, the proof
//! types and reader (a test enforces this) and never calls the planner or an LP: it reads
//! the object file with its own reader, in the format the proof declares, and verifies
//! every item of SPEC section 6 exactly.

pub mod face;
pub mod failure;
pub mod mesh;
pub mod pyramid;
pub mod region;
pub mod report;
pub mod vector;
pub mod verdict;

pub use failure::{Failure, Item};
pub use report::Report;

use crate::proof::reader::{read_proof, ReadError};
use crate::proof::types::{
    ObjectRef, Proof, RegionRecord, RegionsProof, CLAIM_EQUILIBRIUM, CLAIM_FORCE_CLOSURE, M_RANGE,
    VERSIONS_READ,
};
use sha2::{Digest, Sha256};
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
                    crate::io::shown(path)
                )
            }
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
pub fn check_file(proof_path: &Path, object: Option<&Path>) -> Result<Report, CheckError> {
    let read =
        |path: &Path, cap: u64| crate::io::read_bytes(path, cap).map_err(CheckError::Unreadable);
    let bytes = read(proof_path, crate::io::PROOF_CAP)?;
    let proof = read_proof(&bytes).map_err(|error| CheckError::NotAProof {
        path: proof_path.to_path_buf(),
        error,
    })?;
    let object_ref = match &proof {
        Proof::Regions(p) => Some(&p.object),
        Proof::GraspVerdict(p) => p.object.as_ref(),
    };
    let object_bytes = match object_ref {
        None => None,
        Some(r) => {
            let path = match object {
                Some(path) => path.to_path_buf(),
                None => resolve(proof_path, &r.path),
            };
            Some(read(&path, crate::io::MESH_CAP)?)
        }
    };
    check_proof(&proof, object_bytes.as_deref()).map_err(CheckError::Rejected)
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

/// What a proof must claim before anything is computed: a version this checker reads, with
/// forces recorded in version 2 only, mu > 0, m in [`M_RANGE`], at least one region,
/// region numbers from 1 and distinct. (The reader refuses the first two already; a proof
/// built in memory comes here without it.)
fn check_claim_shape(proof: &RegionsProof) -> Result<(), Failure> {
    let item = Item::Proof;
    failure::ensure(VERSIONS_READ.contains(&proof.version), &item, || {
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
    let mu = &proof.mu.0;
    failure::ensure(mu.is_positive(), &item, || {
        format!("mu = {mu} is not positive")
    })?;
    failure::ensure(M_RANGE.contains(&proof.m), &item, || {
        format!(
            "m = {} is outside {} to {} (P3 costs m^4 checks)",
            proof.m,
            M_RANGE.start(),
            M_RANGE.end()
        )
    })?;
    failure::ensure(!proof.regions.is_empty(), &item, || {
        "claims no region (a proof must claim at least one)".into()
    })?;
    for (k, region) in proof.regions.iter().enumerate() {
        let number = region.number;
        failure::ensure(number >= 1, &item, || {
            format!(
                "the region at position {k} of the list has number 0; regions are numbered from 1"
            )
        })?;
        failure::ensure(
            proof.regions[..k].iter().all(|r| r.number != number),
            &item,
            || format!("region number {number} is used twice"),
        )?;
    }
    Ok(())
}

/// Items 1 and 2: the object file's hash, the mesh (read in the declared format), its
/// polygons, closedness, connectedness, orientation and embeddedness, the centre of mass,
/// mu, m, every face and every pyramid.
pub fn check_object_and_faces(proof: &RegionsProof, bytes: &[u8]) -> Result<Verified, Failure> {
    check_claim_shape(proof)?;
    let object = Item::Object;
    check_hash(&proof.object, bytes)?;
    let in_object = |e: String| Failure::at(object.clone(), e);
    let mesh = mesh::parse(proof.object.format, bytes).map_err(in_object)?;
    mesh.check_polygons().map_err(in_object)?;
    mesh.closed_and_oriented().map_err(in_object)?;
    mesh.connected().map_err(in_object)?;
    let sigma = mesh.orientation().map_err(in_object)?;
    mesh.embedded().map_err(in_object)?;
    let centre = mesh.centre_of_mass();
    let claimed = vector::of(&proof.object.centre_of_mass);
    failure::ensure(centre.as_ref() == Some(&claimed), &object, || {
        format!(
            "centre of mass is {}, not {}",
            centre.as_ref().map_or("undefined".into(), vector::show),
            vector::show(&claimed)
        )
    })?;
    let mut faces: Vec<(usize, face::Face, pyramid::Pyramid)> = Vec::new();
    for record in &proof.faces {
        failure::ensure(
            faces.iter().all(|(i, _, _)| *i != record.index),
            &Item::Face {
                index: record.index,
            },
            || "listed twice".into(),
        )?;
        let f = face::check(record, &mesh, &sigma)?;
        let edges: Vec<vector::V> = record.pyramid.iter().map(vector::of).collect();
        let p = pyramid::check(&edges, &f.normal, &proof.mu.0, proof.m, record.index)?;
        faces.push((record.index, f, p));
    }
    Ok(Verified { mesh, sigma, faces })
}

/// The positions in the face list of a region's four faces (distinct, all listed).
fn region_faces(
    verified: &Verified,
    region: &RegionRecord,
    item: &Item,
) -> Result<[usize; 4], Failure> {
    let mut picked = Vec::new();
    for (i, index) in region.faces.iter().enumerate() {
        let found = verified.faces.iter().position(|(k, _, _)| k == index);
        let at = found.ok_or_else(|| {
            Failure::at(
                item.clone(),
                format!("face {index} of contact {i} is not in the proof's face list"),
            )
        })?;
        failure::ensure(!picked.contains(&at), item, || {
            format!("face {index} is used twice")
        })?;
        picked.push(at);
    }
    Ok([picked[0], picked[1], picked[2], picked[3]])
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
        verified,
        region,
        &Item::Region {
            region: region.number,
        },
    )?;
    let contacts = contacts(verified, &picked);
    let x = region::vertex_contacts(&contacts, &region.rects, k % 256);
    region::check_vertex(&contacts, &region.signs, &x, cert, &item)
}

/// Checks a file of region proofs against the object file's bytes (read in the format the
/// proof declares). Returns the claim in full: object, mu, m, and per region its sentence,
/// faces, signs and box in face and object coordinates.
pub fn check_regions(proof: &RegionsProof, bytes: &[u8]) -> Result<Report, Failure> {
    let verified = check_object_and_faces(proof, bytes)?;
    let mut convex = None;
    let mut regions = Vec::new();
    for region in &proof.regions {
        let item = Item::Region {
            region: region.number,
        };
        region::check_shape(region, &item)?;
        let picked = region_faces(&verified, region, &item)?;
        let contacts = contacts(&verified, &picked);
        // Each vertex's certificate first (it stands on its own), then P3, which extends
        // them to every grasp of the box.
        for (k, cert) in region.vertices.iter().enumerate() {
            let x = region::vertex_contacts(&contacts, &region.rects, k);
            region::check_vertex(
                &contacts,
                &region.signs,
                &x,
                cert,
                &Item::Vertex {
                    region: region.number,
                    vertex: k,
                },
            )?;
        }
        pyramid::check_p3(contacts.each_ref().map(|c| c.pyramid), region.number)?;
        if region.claim == CLAIM_FORCE_CLOSURE
            && region::non_collinear_triple(&contacts, &region.rects).is_none()
        {
            let is_convex = *convex.get_or_insert_with(|| verified.mesh.is_convex(&verified.sigma));
            failure::ensure(is_convex, &item, || {
                "claims force closure but the object is not convex".into()
            })?;
            for &at in &picked {
                face::check_maximal(&proof.faces[at], &verified.faces[at].1, &verified.mesh)?;
            }
            region::check_rects_apart(&contacts, &region.rects, &item)?;
        } else if region.claim != CLAIM_FORCE_CLOSURE {
            failure::ensure(region.claim == CLAIM_EQUILIBRIUM, &item, || {
                format!("unknown claim '{}'", region.claim)
            })?;
        }
        regions.push(report::region(region, &contacts));
    }
    Ok(report::regions(proof, regions))
}
