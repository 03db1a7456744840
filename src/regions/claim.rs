//! Deciding exactly, box vertex by box vertex, a region that a (float) planner claims (a box
//! in the faces' (a, b) coordinates, or per contact any quadrilateral of its face, such as a
//! rectangle turned against our frame: the region is the convex hull of the four corners,
//! and the product of the hulls is the hull of its 256 corner combinations): the
//! exact force-closure verdict at each of the 256 vertices, and whether the box is a region of
//! concurrent equilibrium grasps (a focus point in the signed pyramids at every vertex for one
//! sign pattern, and P3: by convexity of P_s, SPEC section 4, the whole box is then in
//! non-marginal equilibrium).

use crate::grasp::friction::{inscribed_pyramid, FrictionError, Pyramid};
use crate::grasp::p3::{p3_holds_pyramids, P3Failure, P3Result};
use crate::grasp::verdict::{self, Verdict, VerdictError};
use crate::grasp::wrench::{Contact, Grasp};
use crate::grasp::Object;
use crate::linalg::Vec3;
use crate::lp::{maximize_inequalities, verify_inequalities, LpOutcome};
use crate::num::Q;
use std::fmt;

/// The number of vertices of an 8-D box.
pub const VERTICES: usize = 256;

/// A claimed region: four faces, an optional sign pattern, and per contact four points
/// (a, b) of its face whose convex hull is the contact's region (an axis-aligned box, or
/// any rectangle or quadrilateral of the face). The grasps claimed are the product of the
/// four hulls, the convex hull of its 256 vertices: box vertex k takes corner
/// `(k >> 2i) & 3` of contact i.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoxClaim {
    pub faces: [usize; 4],
    /// `+1` / `-1` per contact, or `None` for "some pattern".
    pub signs: Option<[i8; 4]>,
    pub corners: [[(Q, Q); 4]; 4],
}

impl BoxClaim {
    /// The box with per contact `[a-, a+, b-, b+]`: corners (a-, b-), (a+, b-), (a-, b+),
    /// (a+, b+), so vertex k takes a_i+ when bit 2i is set and b_i+ when bit 2i+1 is (the
    /// proof format's numbering).
    pub fn from_bounds(
        faces: [usize; 4],
        signs: Option<[i8; 4]>,
        bounds: &[[Q; 4]; 4],
    ) -> Result<BoxClaim, ClaimError> {
        for (contact, b) in bounds.iter().enumerate() {
            for (coordinate, lo, hi) in [('a', &b[0], &b[1]), ('b', &b[2], &b[3])] {
                if lo > hi {
                    return Err(ClaimError::UnorderedInterval {
                        contact,
                        coordinate,
                    });
                }
            }
        }
        let corners = bounds.clone().map(|[a0, a1, b0, b1]| {
            [
                (a0.clone(), b0.clone()),
                (a1.clone(), b0.clone()),
                (a0, b1.clone()),
                (a1, b1),
            ]
        });
        Ok(BoxClaim {
            faces,
            signs,
            corners,
        })
    }

    /// `[a-, a+, b-, b+]` per contact when every contact's corners are those of an
    /// axis-aligned box in [`BoxClaim::from_bounds`] order (what a region proof holds).
    pub fn bounds(&self) -> Option<[[Q; 4]; 4]> {
        let mut bounds: [[Q; 4]; 4] = Default::default();
        for (i, [c0, c1, c2, c3]) in self.corners.iter().enumerate() {
            let aligned = c2.0 == c0.0 && c3.0 == c1.0 && c1.1 == c0.1 && c3.1 == c2.1;
            if !aligned || c0.0 > c1.0 || c0.1 > c2.1 {
                return None;
            }
            bounds[i] = [c0.0.clone(), c1.0.clone(), c0.1.clone(), c2.1.clone()];
        }
        Some(bounds)
    }
}

/// Why a claim cannot be decided at all (bad input, not a refutation).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ClaimError {
    /// A face index not below the object's face count.
    NoSuchFace {
        contact: usize,
        face: usize,
        faces: usize,
    },
    /// `a- > a+` or `b- > b+`.
    UnorderedInterval { contact: usize, coordinate: char },
    /// A sign that is not +1 or -1.
    BadSign { contact: usize },
    /// The friction pyramid of a face cannot be built (mu <= 0, m < 3, ...).
    Pyramid {
        contact: usize,
        error: FrictionError,
    },
    /// The exact verdict failed (an internal error of the LP).
    Verdict { vertex: usize, error: VerdictError },
}

impl fmt::Display for ClaimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ClaimError::NoSuchFace {
                contact,
                face,
                faces,
            } => write!(
                f,
                "faces[{contact}]: face {face} does not exist (the object has {faces} faces)"
            ),
            ClaimError::UnorderedInterval {
                contact,
                coordinate,
            } => write!(
                f,
                "box[{contact}].{coordinate}: the lower end exceeds the upper end"
            ),
            ClaimError::BadSign { contact } => write!(f, "signs[{contact}]: expected 1 or -1"),
            ClaimError::Pyramid { contact, error } => {
                write!(f, "faces[{contact}]: no friction pyramid: {error}")
            }
            ClaimError::Verdict { vertex, error } => {
                write!(f, "box vertex {vertex}: the exact verdict failed: {error}")
            }
        }
    }
}

impl std::error::Error for ClaimError {}

/// One box vertex: its index and, per contact, (a, b) and the point in space.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoxVertex {
    pub index: usize,
    pub ab: [(Q, Q); 4],
    pub points: [Vec3; 4],
}

/// A contact of a box vertex that lies outside its face.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OutsideFace {
    pub vertex: usize,
    pub contact: usize,
    /// The face's edge constraint that is violated.
    pub edge: usize,
}

/// Whether the box is a region of concurrent (hence non-marginal) equilibrium grasps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Concurrency {
    /// P3 holds and every vertex has a focus point for `signs`: the box lies in the convex
    /// Q_s, so every grasp of the box is in non-marginal equilibrium.
    Certified { signs: [i8; 4] },
    /// The given pattern has no focus point at this vertex (the box is not inside Q_s).
    NoFocusPoint { signs: [i8; 4], vertex: usize },
    /// No pattern was given and none has a focus point at every vertex: `vertex` is the first
    /// at which the last patterns that worked so far all fail.
    NoCommonPattern { vertex: usize },
    /// P3 fails for the four pyramids: focus points would not give equilibrium.
    P3Fails(P3Failure),
    /// A contact lies outside its face: the box is not a set of grasps of the object.
    OutsideFace,
}

/// The exact decision of a claimed box.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoxDecision {
    /// The first vertex (in index order) with a contact outside its face, if any.
    pub outside: Option<OutsideFace>,
    /// The exact single-grasp verdict at every vertex (empty when `outside` is set).
    pub verdicts: Vec<Verdict>,
    pub concurrency: Concurrency,
}

impl BoxDecision {
    /// Whether every vertex grasp is in force closure.
    pub fn force_closure_at_every_vertex(&self) -> bool {
        self.outside.is_none()
            && self.verdicts.len() == VERTICES
            && self.verdicts.iter().all(|&v| v == Verdict::ForceClosure)
    }

    /// The first vertex whose verdict is not force closure.
    pub fn first_not_force_closure(&self) -> Option<usize> {
        self.verdicts
            .iter()
            .position(|&v| v != Verdict::ForceClosure)
    }

    /// The first vertex with no equilibrium at all.
    pub fn first_without_equilibrium(&self) -> Option<usize> {
        self.verdicts.iter().position(|&v| v == Verdict::None)
    }

    /// How many vertices have verdict `v`.
    pub fn count(&self, v: Verdict) -> usize {
        self.verdicts.iter().filter(|&&w| w == v).count()
    }
}

/// The four pyramids of the claim's faces (inscribed, `mu`, `m` edges).
pub fn claim_pyramids(
    object: &Object,
    claim: &BoxClaim,
    mu: &Q,
    m: usize,
) -> Result<Vec<Pyramid>, ClaimError> {
    check_claim(object, claim)?;
    claim
        .faces
        .iter()
        .enumerate()
        .map(|(contact, &f)| {
            inscribed_pyramid(&object.faces[f], mu, m)
                .map_err(|error| ClaimError::Pyramid { contact, error })
        })
        .collect()
}

/// Checks the face indices and signs of a claim.
fn check_claim(object: &Object, claim: &BoxClaim) -> Result<(), ClaimError> {
    for (contact, &face) in claim.faces.iter().enumerate() {
        if face >= object.faces.len() {
            return Err(ClaimError::NoSuchFace {
                contact,
                face,
                faces: object.faces.len(),
            });
        }
    }
    if let Some(signs) = claim.signs {
        if let Some(contact) = signs.iter().position(|s| *s != 1 && *s != -1) {
            return Err(ClaimError::BadSign { contact });
        }
    }
    Ok(())
}

/// Box vertex `k` (0..256): contact i takes corner `(k >> 2i) & 3` (for a box: a_i+ when
/// bit 2i of k is set, b_i+ when bit 2i+1 is set, the proof format's numbering). Face
/// indices must be valid.
pub fn box_vertex(object: &Object, claim: &BoxClaim, k: usize) -> BoxVertex {
    let ab = |i: usize| claim.corners[i][(k >> (2 * i)) & 3].clone();
    let ab = [ab(0), ab(1), ab(2), ab(3)];
    let point = |i: usize| object.faces[claim.faces[i]].point(&ab[i].0, &ab[i].1);
    BoxVertex {
        index: k,
        points: [point(0), point(1), point(2), point(3)],
        ab,
    }
}

/// The first contact of `vertex` outside its face, with the violated edge constraint.
fn outside_face(object: &Object, claim: &BoxClaim, vertex: &BoxVertex) -> Option<OutsideFace> {
    (0..4).find_map(|contact| {
        let face = &object.faces[claim.faces[contact]];
        let (a, b) = &vertex.ab[contact];
        face.edges
            .iter()
            .position(|e| &(&e.ca * a) + &(&e.cb * b) > e.rhs)
            .map(|edge| OutsideFace {
                vertex: vertex.index,
                contact,
                edge,
            })
    })
}

/// The grasp of a box vertex with the four pyramids' edges as primitive forces.
pub fn vertex_grasp(vertex: &BoxVertex, pyramids: &[Pyramid]) -> Grasp {
    Grasp::new(
        vertex
            .points
            .iter()
            .zip(pyramids)
            .map(|(p, pyramid)| Contact::new(p.clone(), pyramid.edges.clone()))
            .collect(),
    )
}

/// Whether some focus point x0 has `s_i (x0 - x_i) . n_ij >= 0` for every contact i and
/// facet j, decided by an exact LP whose certificate (a feasible point or a Farkas vector)
/// is verified.
pub fn has_focus_point(points: &[Vec3; 4], pyramids: &[Pyramid], signs: &[i8; 4]) -> bool {
    // As `c . x0 <= rhs`: -s_i n_ij . x0 <= -s_i n_ij . x_i.
    let mut rows: Vec<(Vec<Q>, Q)> = Vec::new();
    for i in 0..4 {
        let s = Q::from_int(-i64::from(signs[i]));
        for n in &pyramids[i].facet_normals {
            let c = n.scale(&s);
            let rhs = c.dot(&points[i]);
            rows.push((c.0.to_vec(), rhs));
        }
    }
    let zero = [Q::zero(), Q::zero(), Q::zero()];
    let outcome = maximize_inequalities(&zero, &rows);
    let verified = verify_inequalities(&zero, &rows, &outcome).is_ok();
    // A rejected certificate would be a solver bug; it never counts as a focus point.
    verified && matches!(outcome, LpOutcome::Optimal(_))
}

/// The 16 sign patterns, `++++` first (pattern p has -1 at contact i when bit i is set).
fn all_patterns() -> Vec<[i8; 4]> {
    (0..16usize)
        .map(|p| [0, 1, 2, 3].map(|i| if (p >> i) & 1 == 1 { -1 } else { 1 }))
        .collect()
}

/// Decides the concurrent-grasp claim over the vertices (all contacts in their faces).
fn concurrency(
    object: &Object,
    claim: &BoxClaim,
    pyramids: &[Pyramid],
    vertices: &[BoxVertex],
) -> Concurrency {
    let normals = [0, 1, 2, 3].map(|i| &object.faces[claim.faces[i]].normal);
    let quad = [&pyramids[0], &pyramids[1], &pyramids[2], &pyramids[3]];
    if let P3Result::Fails(failure) = p3_holds_pyramids(normals, quad) {
        return Concurrency::P3Fails(failure);
    }
    let mut candidates = match claim.signs {
        Some(s) => vec![s],
        None => all_patterns(),
    };
    for v in vertices {
        candidates.retain(|s| has_focus_point(&v.points, pyramids, s));
        if candidates.is_empty() {
            return match claim.signs {
                Some(signs) => Concurrency::NoFocusPoint {
                    signs,
                    vertex: v.index,
                },
                None => Concurrency::NoCommonPattern { vertex: v.index },
            };
        }
    }
    // Non-empty here: the loop returns when it empties.
    let signs = candidates.first().copied().unwrap_or([1; 4]);
    Concurrency::Certified { signs }
}

/// Decides a claimed box exactly at its 256 vertices, for the inscribed pyramids of `mu`
/// with `m` edges.
pub fn decide_box(
    object: &Object,
    claim: &BoxClaim,
    mu: &Q,
    m: usize,
) -> Result<BoxDecision, ClaimError> {
    let pyramids = claim_pyramids(object, claim, mu, m)?;
    let vertices: Vec<BoxVertex> = (0..VERTICES)
        .map(|k| box_vertex(object, claim, k))
        .collect();
    if let Some(outside) = vertices.iter().find_map(|v| outside_face(object, claim, v)) {
        return Ok(BoxDecision {
            outside: Some(outside),
            verdicts: Vec::new(),
            concurrency: Concurrency::OutsideFace,
        });
    }
    // Neighbouring vertices have nearly the same wrenches: each verdict's LP starts from
    // the previous one's optimal basis (the verdicts do not depend on it).
    let mut hint = Vec::new();
    let verdicts = vertices
        .iter()
        .map(|v| {
            verdict::decide_grasp_from(&vertex_grasp(v, &pyramids), &mut hint)
                .map(|c| c.verdict())
                .map_err(|error| ClaimError::Verdict {
                    vertex: v.index,
                    error,
                })
        })
        .collect::<Result<Vec<Verdict>, ClaimError>>()?;
    Ok(BoxDecision {
        outside: None,
        verdicts,
        concurrency: concurrency(object, claim, &pyramids, &vertices),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::faces::object_from_polygons;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    /// The regular tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1), outward winding.
    fn tetrahedron() -> Object {
        let v = |x: i64, y: i64, z: i64| Vec3::new(Q::from_int(x), Q::from_int(y), Q::from_int(z));
        let vertices = vec![v(1, 1, 1), v(1, -1, -1), v(-1, 1, -1), v(-1, -1, 1)];
        let polygons = vec![vec![1, 0, 3], vec![2, 0, 1], vec![2, 1, 3], vec![3, 0, 2]];
        object_from_polygons(vertices, polygons).unwrap()
    }

    /// The (a, b) of a face's centroid (the mean of its corners), in its frame.
    fn centroid_ab(face: &crate::grasp::Face) -> (Q, Q) {
        let n = Q::from_int(face.corners.len() as i64);
        let centroid = face
            .corners
            .iter()
            .fold(Vec3::zero(), |acc, c| acc.add(c))
            .scale(&(Q::one() / n));
        let d = centroid.sub(&face.origin);
        (
            d.dot(&face.u) / face.u.norm_squared(),
            d.dot(&face.v) / face.v.norm_squared(),
        )
    }

    /// The box of half-sides (h, h) about each face's centroid.
    fn centred(object: &Object, h: Q) -> BoxClaim {
        let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
            let (a, b) = centroid_ab(&object.faces[i]);
            [&a - &h, &a + &h, &b - &h, &b + &h]
        });
        BoxClaim::from_bounds([0, 1, 2, 3], Some([1; 4]), &bounds).unwrap()
    }

    #[test]
    fn vertex_numbering_follows_the_proof_format() {
        let object = tetrahedron();
        let claim = centred(&object, q(1, 100));
        // Bits (b a) per contact, contact 3 first: 10 01 00 10, so contact 0 (a-, b+),
        // 1 (a-, b-), 2 (a+, b-), 3 (a-, b+).
        let v = box_vertex(&object, &claim, 0b1001_0010);
        let bounds = claim.bounds().unwrap();
        let lo = |i: usize| bounds[i][0].clone();
        let hi = |i: usize| bounds[i][1].clone();
        let blo = |i: usize| bounds[i][2].clone();
        let bhi = |i: usize| bounds[i][3].clone();
        assert_eq!(v.ab[0], (lo(0), bhi(0)));
        assert_eq!(v.ab[1], (lo(1), blo(1)));
        assert_eq!(v.ab[2], (hi(2), blo(2)));
        assert_eq!(v.ab[3], (lo(3), bhi(3)));
    }

    #[test]
    fn a_point_box_at_the_face_centroids_is_force_closure_and_concurrent() {
        // The four face centroids of the regular tetrahedron: the normals meet at the
        // centre, so the focus point is 0 and the grasp is in force closure for any mu.
        let object = tetrahedron();
        let decision = decide_box(&object, &centred(&object, Q::zero()), &q(1, 4), 4).unwrap();
        assert!(decision.force_closure_at_every_vertex());
        assert_eq!(
            decision.concurrency,
            Concurrency::Certified { signs: [1; 4] }
        );
    }

    #[test]
    fn a_box_reaching_past_the_face_is_refuted_at_its_first_vertex() {
        let object = tetrahedron();
        // Face 0's frame, by hand: the equilateral triangle's longest edges tie, so the
        // frame starts at its corner of smallest vertex index (its first corner): u is the
        // first edge and v its height, the corners are (0, 0), (1, 0), (1/2, 1) and the
        // centroid is (1/2, 1/3). Its edges, in corner order: b >= 0, 2a + b <= 2, b <= 2a.
        let face = &object.faces[0];
        assert_eq!(face.origin, face.corners[0]);
        assert_eq!(face.u, face.corners[1].sub(&face.corners[0]));
        assert_eq!(centroid_ab(face), (q(1, 2), q(1, 3)));
        // h = 1/3: a in [1/6, 5/6], b in [0, 2/3]. Contact 0 at vertex 0 (1/6, 0) and
        // vertex 1 (5/6, 0) is inside; vertex 2 is (a-, b+) = (1/6, 2/3): 2/3 > 2 * 1/6
        // breaks edge 2 (b <= 2a), the first violation in vertex order.
        let decision = decide_box(&object, &centred(&object, q(1, 3)), &q(1, 4), 4).unwrap();
        let outside = decision.outside.clone().unwrap();
        assert_eq!((outside.vertex, outside.contact, outside.edge), (2, 0, 2));
        assert!(!decision.force_closure_at_every_vertex());
    }

    #[test]
    fn bad_inputs_are_errors() {
        let object = tetrahedron();
        let mut claim = centred(&object, q(1, 100));
        claim.faces[2] = 4;
        assert!(matches!(
            decide_box(&object, &claim, &q(1, 4), 4),
            Err(ClaimError::NoSuchFace { contact: 2, .. })
        ));
        let mut bounds = centred(&object, q(1, 100)).bounds().unwrap();
        bounds[1].swap(2, 3);
        assert!(matches!(
            BoxClaim::from_bounds([0, 1, 2, 3], None, &bounds),
            Err(ClaimError::UnorderedInterval {
                contact: 1,
                coordinate: 'b'
            })
        ));
        let mut claim = centred(&object, q(1, 100));
        claim.signs = Some([1, 0, 1, 1]);
        assert!(matches!(
            decide_box(&object, &claim, &q(1, 4), 4),
            Err(ClaimError::BadSign { contact: 1 })
        ));
    }

    #[test]
    fn a_diamond_inside_a_certified_box_is_certified_and_is_no_box() {
        let object = tetrahedron();
        let h = q(1, 100);
        let boxed = centred(&object, h.clone());
        let certified = decide_box(&object, &boxed, &q(1, 4), 4).unwrap();
        assert_eq!(
            certified.concurrency,
            Concurrency::Certified { signs: [1; 4] }
        );
        // Corners at the box's side midpoints: a square turned by 45 degrees in (a, b). Every
        // face of the regular tetrahedron has its centroid at the same (a, b) of its frame.
        let (a, b) = centroid_ab(&object.faces[0]);
        assert!(object
            .faces
            .iter()
            .all(|f| centroid_ab(f) == (a.clone(), b.clone())));
        let diamond = [
            (&a - &h, b.clone()),
            (a.clone(), &b - &h),
            (a.clone(), &b + &h),
            (&a + &h, b.clone()),
        ];
        let claim = BoxClaim {
            faces: [0, 1, 2, 3],
            signs: Some([1; 4]),
            corners: [diamond.clone(), diamond.clone(), diamond.clone(), diamond],
        };
        assert_eq!(claim.bounds(), None);
        assert_eq!(
            boxed.bounds().map(|b| b[0].clone()),
            Some([&a - &h, &a + &h, &b - &h, &b + &h])
        );
        // Vertex 0b01 of contact 0 is corner 1, (a, b - h).
        assert_eq!(box_vertex(&object, &claim, 1).ab[0], (a.clone(), &b - &h));
        let decision = decide_box(&object, &claim, &q(1, 4), 4).unwrap();
        assert_eq!(
            decision.concurrency,
            Concurrency::Certified { signs: [1; 4] }
        );
        assert!(decision.force_closure_at_every_vertex());
    }

    #[test]
    fn the_external_pattern_has_no_focus_point_at_the_centroids() {
        // ++++: the normals through the centroids meet at 0. ----: x0 - x_i in -C_i gives
        // N_i . x0 <= N_i . x_i = -1 for all four faces; summing, (sum N_i) . x0 = 0 <= -4.
        let object = tetrahedron();
        let claim = centred(&object, Q::zero());
        let pyramids = claim_pyramids(&object, &claim, &q(1, 4), 4).unwrap();
        let v = box_vertex(&object, &claim, 0);
        assert!(has_focus_point(&v.points, &pyramids, &[1; 4]));
        assert!(!has_focus_point(&v.points, &pyramids, &[-1; 4]));
    }
}
