//! Building region proofs (a focus point at each of the 256 box vertices, from which the
//! checker derives the forces) and writing proof files atomically with deterministic bytes.

use super::types::{
    point, FaceRecord, MeshFormat, ObjectRef, Proof, QualityBoundRecord, Rat, Rect, RegionRecord,
    RegionsProof, VertexCertificate, CLAIM_EQUILIBRIUM, CLAIM_FORCE_CLOSURE, FORMAT, KIND_REGIONS,
    VERSION,
};
use crate::check;
use crate::grasp::friction::Pyramid;
use crate::grasp::mesh::{Format, MeshError};
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::lp::{self, LpOutcome};
use crate::num::Q;
use std::fmt;
use std::path::Path;

/// Why a region proof could not be built.
#[derive(Debug)]
pub enum BuildError {
    /// A face index is not a face of the object.
    NoSuchFace { face: usize },
    /// A pyramid has not one facet normal per edge.
    DegeneratePyramid { contact: usize },
    /// At box vertex `vertex` no focus point satisfies the signed pyramid constraints.
    NoFocusPoint { vertex: usize },
    /// The built proof did not pass the checker (a bug, or inconsistent inputs).
    Rejected(check::Failure),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::NoSuchFace { face } => write!(f, "face {face} is not a face of the object"),
            BuildError::DegeneratePyramid { contact } => {
                write!(
                    f,
                    "the pyramid of contact {contact} has not one facet normal per edge"
                )
            }
            BuildError::NoFocusPoint { vertex } => {
                write!(
                    f,
                    "box vertex {vertex}: no focus point lies in all four signed cones"
                )
            }
            BuildError::Rejected(failure) => write!(f, "the built proof is rejected: {failure}"),
        }
    }
}

impl std::error::Error for BuildError {}

/// Everything a region proof is built from.
pub struct RegionInput<'a> {
    pub object: &'a Object,
    /// The object path to record: relative to the proof file's directory, or absolute.
    pub object_path: &'a str,
    /// The mesh format the object was read in (recorded; the checker reads it so).
    pub object_format: MeshFormat,
    /// The object file's bytes (hashed into the proof, and read back by the checker).
    pub object_bytes: &'a [u8],
    pub mu: &'a Q,
    /// The region's number, from 1 (its rank in a plan, its position in a claims file).
    pub number: usize,
    /// The four faces (indices into `object.faces`).
    pub faces: [usize; 4],
    /// s_i = +1 (focus point in the internal cone) or -1.
    pub signs: [i8; 4],
    /// The four contacts' friction pyramids (edges in cyclic order, inward facet normals).
    pub pyramids: [&'a Pyramid; 4],
    /// Per contact `[a-, a+, b-, b+]`.
    pub bounds: [[Q; 4]; 4],
    /// A lower bound on the Ferrari-Canny epsilon over the box, with its evidence
    /// (`plan --quality`), written when the checker accepts it.
    pub quality: Option<QualityBoundRecord>,
}

/// The proof's name for a mesh format of the planner's readers.
pub fn mesh_format(format: Format) -> MeshFormat {
    match format {
        Format::Off => MeshFormat::Off,
        Format::Obj => MeshFormat::Obj,
        Format::Stl => MeshFormat::Stl,
        Format::Ply => MeshFormat::Ply,
    }
}

/// The format the planner reads the object file `path` in (by its extension).
pub fn object_format(path: &Path) -> Result<MeshFormat, MeshError> {
    Format::of_path(path).map(mesh_format)
}

fn pt(v: &Vec3) -> super::types::Point {
    point(v.0.clone())
}

/// A focus point for one box vertex, or `None` if the polyhedron `(c . x0 >= rhs)` over all
/// rows is empty. One exact LP in `(x0, t)`: maximise `t` subject to
/// `(c . x0 - rhs) / |c| >= t` and `t <= 1`, so the optimum is a point as deep inside the
/// cell as the rows allow, up to depth 1 (the cap keeps it bounded when the cell is
/// unbounded); then a nearby point with small dyadic coordinates is preferred when it is
/// still feasible. (With unscaled rows, depth 1 could mean 1e-15 from a facet: the point
/// then sat in the apex of a narrow cone and no rounding stayed inside.)
fn focus_point(rows: &[(Vec3, Q)]) -> Option<Vec3> {
    let mut lp_rows: Vec<(Vec<Q>, Q)> = rows
        .iter()
        .map(|(c, r)| {
            // -(c . x0) / |c| + t <= -rhs / |c|, with |c| the largest |c_j|: so t is a
            // distance (up to a factor sqrt 3) whatever the rows' scale, and the optimum is
            // a point that a coarse rounding keeps inside.
            let norm = c.0.iter().map(Q::abs).max().unwrap_or_else(Q::one);
            let scale = norm.recip().unwrap_or_else(Q::one);
            let mut coeffs: Vec<Q> = c.0.iter().map(|x| -(x * &scale)).collect();
            coeffs.push(Q::one());
            (coeffs, -(r * &scale))
        })
        .collect();
    lp_rows.push((vec![Q::zero(), Q::zero(), Q::zero(), Q::one()], Q::one()));
    let objective = [Q::zero(), Q::zero(), Q::zero(), Q::one()];
    let LpOutcome::Optimal(optimum) = lp::maximize_inequalities(&objective, &lp_rows) else {
        return None;
    };
    if optimum.value.is_negative() {
        return None;
    }
    let x = Vec3::new(
        optimum.x[0].clone(),
        optimum.x[1].clone(),
        optimum.x[2].clone(),
    );
    Some(simplest_nearby(&x, rows))
}

/// Whether `x` satisfies every row `c . x >= rhs`.
fn feasible(x: &Vec3, rows: &[(Vec3, Q)]) -> bool {
    rows.iter().all(|(c, r)| c.dot(x) >= *r)
}

/// A point with small dyadic coordinates near `x` that is still feasible (the nearest
/// multiple of 2^-k for the smallest k in 0, 4, ..., 48 that works), or `x` itself.
fn simplest_nearby(x: &Vec3, rows: &[(Vec3, Q)]) -> Vec3 {
    let half = Q::new(1, 2).unwrap_or_default();
    for k in (0..=48u32).step_by(4) {
        let scale = Q::from_int(2).pow(k);
        let Some(unscale) = scale.recip() else {
            break;
        };
        let round = |c: &Q| Q::from_bigint((c * &scale + &half).floor()) * &unscale;
        let y = Vec3::new(round(x.x()), round(x.y()), round(x.z()));
        if feasible(&y, rows) {
            return y;
        }
    }
    x.clone()
}

/// The signed pyramid rows `s_i n_ij . x0 >= s_i n_ij . x_i` for contacts `x`.
fn focus_rows(signs: &[i8; 4], facets: &[Vec<Vec3>; 4], x: &[Vec3; 4]) -> Vec<(Vec3, Q)> {
    let mut rows = Vec::new();
    for i in 0..4 {
        let s = Q::from_int(i64::from(signs[i]));
        for n in &facets[i] {
            let c = n.scale(&s);
            let rhs = c.dot(&x[i]);
            rows.push((c, rhs));
        }
    }
    rows
}

/// The certificate at one box vertex with contacts `x`: a focus point in the four signed
/// pyramids (the first candidate that is, else one from an LP) and, where it is a contact,
/// the pyramid's interior direction (the sum of its edges). The checker derives the forces.
fn vertex_certificate(
    input: &RegionInput,
    facets: &[Vec<Vec3>; 4],
    x: &[Vec3; 4],
    candidates: &[Option<&Vec3>],
    vertex: usize,
) -> Result<VertexCertificate, BuildError> {
    let rows = focus_rows(&input.signs, facets, x);
    let reusable = candidates.iter().flatten().find(|p| feasible(p, &rows));
    let focus = match reusable {
        Some(p) => (*p).clone(),
        None => focus_point(&rows).ok_or(BuildError::NoFocusPoint { vertex })?,
    };
    let mut directions: Vec<Option<super::types::Point>> = x
        .iter()
        .zip(input.pyramids)
        .map(|(xi, pyramid)| {
            (focus == *xi).then(|| {
                let axis = pyramid.edges.iter().fold(Vec3::zero(), |s, e| s.add(e));
                pt(&axis)
            })
        })
        .collect();
    if directions.iter().all(Option::is_none) {
        directions.clear();
    }
    Ok(VertexCertificate {
        focus: pt(&focus),
        forces: None,
        directions,
    })
}

fn face_record(object: &Object, index: usize, pyramid: &[Vec3]) -> Option<FaceRecord> {
    let face = object.faces.get(index)?;
    Some(FaceRecord {
        index,
        corners: face.corners.iter().map(pt).collect(),
        normal: pt(&face.normal),
        origin: pt(&face.origin),
        u: pt(&face.u),
        v: pt(&face.v),
        source_polygons: face.source_polygons.clone(),
        pyramid: pyramid.iter().map(pt).collect(),
    })
}

/// Builds the proof of one region: certificates at the 256 box vertices, and the strongest
/// claim the checker accepts (force closure if it can be certified, else non-marginal
/// equilibrium). Fails if some vertex has no certificate.
pub fn region_proof(input: &RegionInput) -> Result<RegionsProof, BuildError> {
    let mut faces = Vec::new();
    let mut facets = Vec::new();
    for (i, &index) in input.faces.iter().enumerate() {
        let pyramid = input.pyramids[i];
        let record = face_record(input.object, index, &pyramid.edges)
            .ok_or(BuildError::NoSuchFace { face: index })?;
        faces.push(record);
        if pyramid.edges.len() != pyramid.facet_normals.len() {
            return Err(BuildError::DegeneratePyramid { contact: i });
        }
        facets.push(pyramid.facet_normals.clone());
    }
    let facets: [Vec<Vec3>; 4] = [
        facets[0].clone(),
        facets[1].clone(),
        facets[2].clone(),
        facets[3].clone(),
    ];
    let half = Q::new(1, 2).unwrap_or_default();
    let centre = |i: usize| {
        let b = &input.bounds[i];
        let a = (&b[0] + &b[1]) * &half;
        let bb = (&b[2] + &b[3]) * &half;
        input.object.faces[input.faces[i]].point(&a, &bb)
    };
    let centres = [centre(0), centre(1), centre(2), centre(3)];
    // A focus point found at the box centre serves every vertex where it is feasible.
    let shared = focus_point(&focus_rows(&input.signs, &facets, &centres));
    let mut vertices: Vec<VertexCertificate> = Vec::new();
    for k in 0..256 {
        let x = |i: usize| {
            let b = &input.bounds[i];
            let a = &b[(k >> (2 * i)) & 1];
            let bb = &b[2 + ((k >> (2 * i + 1)) & 1)];
            input.object.faces[input.faces[i]].point(a, bb)
        };
        let x = [x(0), x(1), x(2), x(3)];
        // Neighbouring vertices often share a focus point: try the last one found first.
        let previous = vertices.last().map(|v| {
            Vec3::new(
                v.focus[0].0.clone(),
                v.focus[1].0.clone(),
                v.focus[2].0.clone(),
            )
        });
        let candidates = [shared.as_ref(), previous.as_ref()];
        vertices.push(vertex_certificate(input, &facets, &x, &candidates, k)?);
    }
    let rect = |i: usize| {
        let b = &input.bounds[i];
        Rect {
            a: [Rat(b[0].clone()), Rat(b[1].clone())],
            b: [Rat(b[2].clone()), Rat(b[3].clone())],
        }
    };
    let mut faces_sorted = faces;
    faces_sorted.sort_by_key(|f| f.index);
    let mut proof = RegionsProof {
        format: FORMAT.to_string(),
        version: VERSION,
        kind: KIND_REGIONS.to_string(),
        object: ObjectRef {
            path: input.object_path.to_string(),
            format: input.object_format,
            sha256: check::sha256_hex(input.object_bytes),
            centre_of_mass: pt(&input.object.centre_of_mass),
        },
        mu: Rat(input.mu.clone()),
        m: input.pyramids[0].edges.len(),
        faces: faces_sorted,
        regions: vec![RegionRecord {
            number: input.number,
            claim: CLAIM_FORCE_CLOSURE.to_string(),
            faces: input.faces,
            signs: input.signs,
            rects: [rect(0), rect(1), rect(2), rect(3)],
            vertices,
            quality: None,
        }],
    };
    let strongest = check::check_regions(&proof, input.object_bytes);
    if strongest.is_err() {
        proof.regions[0].claim = CLAIM_EQUILIBRIUM.to_string();
        check::check_regions(&proof, input.object_bytes).map_err(BuildError::Rejected)?;
    }
    // The quality bound is added to a proof that stands without it, and kept only if the
    // checker accepts it (a record past the checker's limits, e.g. a box with corners of
    // more bits than a quality check takes, is left out: the bound stays in the result).
    if let Some(quality) = &input.quality {
        proof.regions[0].quality = Some(quality.clone());
        if check::check_regions(&proof, input.object_bytes).is_err() {
            proof.regions[0].quality = None;
        }
    }
    Ok(proof)
}

/// The bytes of a proof file: pretty JSON in the types' field order, ending in a newline.
pub fn to_bytes(proof: &Proof) -> Vec<u8> {
    let json = match proof {
        Proof::Regions(p) => super::layout::to_vec(p),
        Proof::GraspVerdict(p) => super::layout::to_vec(p),
    };
    // Serialising these plain structs cannot fail (no maps with non-string keys).
    let mut bytes = json.unwrap_or_default();
    bytes.push(b'\n');
    bytes
}

/// Writes a proof file whole to a temporary name beside `path`, then renames it.
pub fn write_proof(path: &Path, proof: &Proof) -> std::io::Result<()> {
    let mut temp = path.as_os_str().to_owned();
    temp.push(".tmp");
    let temp = std::path::PathBuf::from(temp);
    std::fs::write(&temp, to_bytes(proof))?;
    std::fs::rename(&temp, path)
}

/// Wraps a single grasp's verdict certificate (from `grasp::verdict`) in the proof envelope,
/// with the grasp's contacts and primitive directions; `object` names the object if any.
pub fn grasp_verdict_proof(
    grasp: &crate::grasp::wrench::Grasp,
    certificate: &crate::grasp::verdict::Certificate,
    object: Option<ObjectRef>,
) -> super::types::GraspVerdictProof {
    use super::types::{grasp_claim, ContactRecord, GraspVerdictProof, VerdictCertificate};
    use crate::grasp::verdict::Certificate;
    let rats = |v: &[Q]| v.iter().cloned().map(Rat).collect::<Vec<_>>();
    let six = |h: &[Q; 6]| h.clone().map(Rat);
    let data = match certificate {
        Certificate::ForceClosure { basis, multipliers } => VerdictCertificate {
            basis: basis.to_vec(),
            multipliers: rats(multipliers),
            separator: None,
        },
        Certificate::Marginal {
            equilibrium,
            separating,
        } => VerdictCertificate {
            basis: Vec::new(),
            multipliers: rats(equilibrium),
            separator: Some(six(separating)),
        },
        Certificate::None { separating } => VerdictCertificate {
            basis: Vec::new(),
            multipliers: Vec::new(),
            separator: Some(six(separating)),
        },
    };
    let verdict = certificate.verdict().name();
    GraspVerdictProof {
        format: FORMAT.to_string(),
        version: VERSION,
        kind: super::types::KIND_GRASP_VERDICT.to_string(),
        object,
        claim: grasp_claim(verdict).unwrap_or_default().to_string(),
        verdict: verdict.to_string(),
        contacts: grasp
            .contacts
            .iter()
            .map(|c| ContactRecord {
                point: pt(&c.point),
                directions: c.edges.iter().map(pt).collect(),
            })
            .collect(),
        certificate: data,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(c: [i64; 3], rhs: i64) -> (Vec3, Q) {
        (Vec3::from_ints(c[0], c[1], c[2]), Q::from_int(rhs))
    }

    #[test]
    fn focus_point_lies_in_a_bounded_cell_and_is_simple() {
        // The simplex x, y, z >= 0, x + y + z <= 3 (written c . x >= rhs).
        let rows = [
            row([1, 0, 0], 0),
            row([0, 1, 0], 0),
            row([0, 0, 1], 0),
            row([-1, -1, -1], -3),
        ];
        let x = focus_point(&rows).expect("the simplex is not empty");
        assert!(feasible(&x, &rows));
        assert!(x
            .0
            .iter()
            .all(|c| c.denom() <= &num_bigint::BigInt::from(1 << 16)));
    }

    #[test]
    fn focus_point_is_deep_whatever_the_scale_of_the_rows() {
        // The simplex x, y, z >= 0, x + y + z <= 30 with every row scaled by 10^12 (pyramid
        // facet normals are large integers): the point must still be at depth >= 1/2 from
        // every facet, and simple, not a point 1e-12 from the corner.
        let big = 1_000_000_000_000i64;
        let rows = [
            row([big, 0, 0], 0),
            row([0, big, 0], 0),
            row([0, 0, big], 0),
            row([-big, -big, -big], -30 * big),
        ];
        let x = focus_point(&rows).expect("the simplex is not empty");
        let half = Q::new(1, 2).unwrap();
        for c in &x.0 {
            assert!(c >= &half, "coordinate {c} is within 1/2 of a facet");
            assert!(c.denom() <= &num_bigint::BigInt::from(16));
        }
        assert!(x.x() + x.y() + x.z() <= Q::from_int(30) - &half);
    }

    #[test]
    fn focus_point_of_an_unbounded_cell_and_of_a_single_point() {
        // An unbounded cone x, y, z >= 0: the cap t <= 1 keeps the LP bounded.
        let cone = [row([1, 0, 0], 0), row([0, 1, 0], 0), row([0, 0, 1], 0)];
        assert!(feasible(&focus_point(&cone).unwrap(), &cone));
        // The single point (1, 2, 3): x >= 1, -x >= -1, and so on.
        let point: Vec<(Vec3, Q)> = (0..3)
            .flat_map(|k| {
                let mut e = [0; 3];
                e[k] = 1;
                let m = [-e[0], -e[1], -e[2]];
                let v = k as i64 + 1;
                [row(e, v), row(m, -v)]
            })
            .collect();
        assert_eq!(focus_point(&point), Some(Vec3::from_ints(1, 2, 3)));
    }

    #[test]
    fn focus_point_of_an_empty_cell_is_none() {
        // x >= 1 and x <= 0.
        let rows = [row([1, 0, 0], 1), row([-1, 0, 0], 0)];
        assert_eq!(focus_point(&rows), None);
    }
}
