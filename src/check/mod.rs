//! The independent checker, the trusted kernel. It imports only `crate::num` and
//! `crate::proof` (a test enforces this) and never calls the planner or an LP: it reads the
//! object file with its own reader and verifies every item of SPEC section 6 exactly.

pub mod face;
pub mod failure;
pub mod mesh;
pub mod pyramid;
pub mod region;
pub mod vector;
pub mod verdict;

pub use failure::{Failure, Item};

use crate::proof::reader::read_proof;
use crate::proof::types::{ObjectRef, Proof, RegionsProof, CLAIM_EQUILIBRIUM, CLAIM_FORCE_CLOSURE};
use sha2::{Digest, Sha256};
use std::fmt;
use std::path::{Path, PathBuf};

/// Why a file was not verified: it could not be read (exit 2), or it was read and rejected.
#[derive(Debug)]
pub enum CheckError {
    /// A file that does not exist, cannot be read, is not a regular file or is larger than
    /// its cap ([`crate::io`]).
    Unreadable(crate::io::ReadError),
    /// The proof is wrong, or is not a proof of this format.
    Rejected(Failure),
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckError::Unreadable(error) => write!(f, "{error}"),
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
/// directory) unless `object` overrides the path. Returns the verified claims.
pub fn check_file(proof_path: &Path, object: Option<&Path>) -> Result<Vec<String>, CheckError> {
    let read =
        |path: &Path, cap: u64| crate::io::read_bytes(path, cap).map_err(CheckError::Unreadable);
    let bytes = read(proof_path, crate::io::PROOF_CAP)?;
    let proof = read_proof(&bytes)
        .map_err(|e| CheckError::Rejected(Failure::at(Item::File, e.to_string())))?;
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
            Some((
                path.to_string_lossy().into_owned(),
                read(&path, crate::io::MESH_CAP)?,
            ))
        }
    };
    let object_bytes = object_bytes
        .as_ref()
        .map(|(n, b)| (n.as_str(), b.as_slice()));
    check_proof(&proof, object_bytes).map_err(CheckError::Rejected)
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

/// Checks a parsed proof against the object's (file name, bytes); returns the claims.
pub fn check_proof(proof: &Proof, object: Option<(&str, &[u8])>) -> Result<Vec<String>, Failure> {
    match (proof, object) {
        (Proof::Regions(p), Some((name, bytes))) => check_regions(p, name, bytes),
        (Proof::Regions(_), None) => Err(Failure::at(Item::Object, "no object file given")),
        (Proof::GraspVerdict(p), object) => {
            if let (Some(r), Some((_, bytes))) = (&p.object, object) {
                check_hash(r, bytes)?;
            }
            verdict::check(p).map(|claim| vec![claim])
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

/// Items 1 and 2: the object file's hash, the mesh, the centre of mass, mu, every face and
/// every pyramid.
pub fn check_object_and_faces(
    proof: &RegionsProof,
    name: &str,
    bytes: &[u8],
) -> Result<Verified, Failure> {
    let object = Item::Object;
    check_hash(&proof.object, bytes)?;
    let mesh = mesh::parse(name, bytes).map_err(|e| Failure::at(object.clone(), e))?;
    mesh.closed_and_oriented()
        .map_err(|e| Failure::at(object.clone(), e))?;
    let sigma = mesh
        .orientation()
        .map_err(|e| Failure::at(object.clone(), e))?;
    let centre = mesh.centre_of_mass();
    let claimed = vector::of(&proof.object.centre_of_mass);
    failure::ensure(centre.as_ref() == Some(&claimed), &object, || {
        format!(
            "centre of mass is {}, not {}",
            centre.as_ref().map_or("undefined".into(), vector::show),
            vector::show(&claimed)
        )
    })?;
    let mu = &proof.mu.0;
    failure::ensure(mu.is_positive(), &Item::File, || {
        format!("mu = {mu} is not positive")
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
        let p = pyramid::check(&edges, &f.normal, mu, proof.m, record.index)?;
        faces.push((record.index, f, p));
    }
    Ok(Verified { mesh, sigma, faces })
}

/// The positions in the face list of a region's four faces (distinct, all listed).
fn region_faces(
    verified: &Verified,
    region: &crate::proof::types::RegionRecord,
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

/// Checks one vertex's certificate on its own (with the faces and pyramids it uses).
pub fn check_one_vertex(
    proof: &RegionsProof,
    verified: &Verified,
    r: usize,
    k: usize,
) -> Result<(), Failure> {
    let item = Item::Vertex {
        region: r,
        vertex: k,
    };
    let region = proof
        .regions
        .get(r)
        .ok_or_else(|| Failure::at(Item::Region { region: r }, "no such region"))?;
    let cert = region
        .vertices
        .get(k)
        .ok_or_else(|| Failure::at(item.clone(), "no such vertex"))?;
    let picked = region_faces(verified, region, &Item::Region { region: r })?;
    let contacts = contacts(verified, &picked);
    let x = region::vertex_contacts(&contacts, &region.rects, k % 256);
    region::check_vertex(&contacts, &region.signs, &x, cert, &item)
}

/// Checks a file of region proofs against the object file's bytes (`name` gives the
/// format by its extension). Returns one claim sentence per region, prefixed by its number.
pub fn check_regions(
    proof: &RegionsProof,
    name: &str,
    bytes: &[u8],
) -> Result<Vec<String>, Failure> {
    let verified = check_object_and_faces(proof, name, bytes)?;
    let mut convex = None;
    let mut claims = Vec::new();
    for (r, region) in proof.regions.iter().enumerate() {
        let item = Item::Region { region: r };
        region::check_shape(region, &item)?;
        let picked = region_faces(&verified, region, &item)?;
        let contacts = contacts(&verified, &picked);
        pyramid::check_p3(contacts.each_ref().map(|c| c.pyramid), r)?;
        for (k, cert) in region.vertices.iter().enumerate() {
            let x = region::vertex_contacts(&contacts, &region.rects, k);
            region::check_vertex(
                &contacts,
                &region.signs,
                &x,
                cert,
                &Item::Vertex {
                    region: r,
                    vertex: k,
                },
            )?;
        }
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
        claims.push(format!("region {r}: {}", region.claim));
    }
    Ok(claims)
}
