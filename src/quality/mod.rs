//! The Ferrari-Canny quality of a grasp, exactly: epsilon, the radius of the largest ball
//! about the origin inside the hull of the grasp's unit contact wrenches, as the rational
//! epsilon^2 with a certificate that [`verify_quality`] checks without the hull code.
//!
//! Wrenches are `(f, (x - c) x f / rho)`: a unit force f at contact point x, c the torque
//! centre (by default the object's centre of mass) and rho the torque scale (by default the
//! largest distance from c to a vertex, from below within 1/1000: see [`TorqueFrame`]).
//! Forces are unit vectors with rational coordinates inside the Coulomb cones
//! ([`unit_edges`]), so every wrench is rational. Two metrics:
//! - [`Metric::L1`]: the hull of the union of the primitive wrenches (the magnitudes of
//!   the contact forces sum to at most 1);
//! - [`Metric::LInfinity`]: the Minkowski sum over contacts of the hull of the contact's
//!   wrenches *and the origin* (each force at most 1, a contact may push with less or not at
//!   all). Its points are the sums of at most one wrench per contact: `(m + 1)^k - 1` of
//!   them for k contacts of m edges. Without the origin a force-closure grasp whose
//!   equilibrium needs unequal forces would have the origin outside the sum.
//!
//! In both, the origin is inside the hull exactly when the wrenches positively span R^6
//! (force closure); otherwise epsilon is 0 and the certificate is the exact verdict's.
//! Inside, the hull's facets are `{w : y . w <= 1}` for the vertices y of the polar
//! `{y : p . y <= 1}` (`polar`), so `epsilon^2 = 1 / max |y|^2`, rational.

pub mod polar;
pub mod record;
pub mod region;
pub mod rows;
pub mod unit_edges;
/// The hull certificate's check, part of the checker's trusted kernel.
pub use crate::check::hull as verify;
pub use crate::proof::types::Metric;

use crate::grasp::coulomb::ConeContact;
use crate::grasp::verdict::{self, Certificate, Verdict};
use crate::grasp::wrench::{Grasp, Wrench};
use crate::linalg::Vec3;
use crate::num::{sqrt_below, Q};
use rows::{HullRows, Point};
use std::fmt;

/// The most lexicographic bases a hull walk visits before it is refused: about 100 MB and,
/// on two cores, a few minutes.
pub const BASIS_LIMIT: usize = 200_000;

/// The relative precision of the default torque scale: `(1 - 1/1000) r <= rho <= r` for
/// the largest distance r.
pub const TORQUE_SCALE_PRECISION: u64 = 1000;

/// Where torques are taken and how they are scaled: the wrench of force f at x is
/// `(f, (x - centre) x f / scale)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TorqueFrame {
    pub centre: Vec3,
    pub scale: Q,
}

impl TorqueFrame {
    /// The frame about `centre` whose scale is the largest distance from it to one of
    /// `points` (the object's vertices), from below within 1/[`TORQUE_SCALE_PRECISION`]
    /// and exact when rational; it scales with the object (`num::sqrt_below`).
    pub fn reaching(centre: Vec3, points: &[Vec3]) -> Result<TorqueFrame, QualityError> {
        let largest = points
            .iter()
            .map(|p| p.sub(&centre).norm_squared())
            .max()
            .unwrap_or_else(Q::zero);
        let scale = sqrt_below(&largest, TORQUE_SCALE_PRECISION);
        TorqueFrame::new(centre, scale)
    }

    /// A frame with a given scale, which must be positive.
    pub fn new(centre: Vec3, scale: Q) -> Result<TorqueFrame, QualityError> {
        if !scale.is_positive() {
            return Err(QualityError::TorqueScale(scale));
        }
        Ok(TorqueFrame { centre, scale })
    }

    /// The wrench of `force` at `point`.
    pub fn wrench(&self, point: &Vec3, force: &Vec3) -> Point {
        let moment = point
            .sub(&self.centre)
            .cross(force)
            .scale(&(Q::one() / &self.scale));
        let [f1, f2, f3] = force.0.clone();
        let [m1, m2, m3] = moment.0;
        [f1, f2, f3, m1, m2, m3]
    }
}

/// A contact with the forces the quality uses (unit vectors inside its cone, or the
/// forces a claim gives).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ForceContact {
    pub point: Vec3,
    pub forces: Vec<Vec3>,
}

/// Why a quality cannot be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum QualityError {
    /// The torque scale must be positive.
    TorqueScale(Q),
    /// A contact has no force.
    NoForces { contact: usize },
    /// No rational unit vector was found near a pyramid edge inside the cone.
    NoUnitForce { contact: usize, edge: usize },
    /// No torque frame: all contacts at one point and no torque scale given.
    NoTorqueFrame,
    /// The hull walk failed or was refused.
    Hull(String),
    /// A computed certificate was rejected (a bug, reported rather than returned).
    Rejected(String),
}

impl fmt::Display for QualityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            QualityError::TorqueScale(s) => write!(
                f,
                "the torque scale is {}; it must be positive",
                s.to_short()
            ),
            QualityError::NoForces { contact } => {
                write!(f, "contact {contact} has no force direction")
            }
            QualityError::NoUnitForce { contact, edge } => write!(
                f,
                "contact {contact}, edge {edge}: no rational unit vector strictly inside the \
                 cone was found near the edge"
            ),
            QualityError::NoTorqueFrame => write!(
                f,
                "all contacts are at one point, so the default torque scale is 0: give \
                 \"centre\" and \"torque_scale\""
            ),
            QualityError::Hull(e) => write!(f, "{e}"),
            QualityError::Rejected(e) => {
                write!(
                    f,
                    "internal error: the computed quality certificate was rejected: {e}"
                )
            }
        }
    }
}

impl std::error::Error for QualityError {}

/// The evidence for an epsilon.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum QualityCertificate {
    /// Not force closure, so epsilon is 0: the exact verdict's certificate over the
    /// quality wrenches (marginal or none).
    Zero(Box<Certificate>),
    /// Force closure: the lexicographically feasible bases of the polar (sorted point
    /// indices, see [`verify::hull_points`]); `attained_by` is the first basis whose vertex
    /// has the largest norm.
    Hull {
        bases: Vec<[u32; 6]>,
        attained_by: usize,
    },
}

/// The hull facet closest to the origin: `normal . w <= 1` (so its distance is
/// `1 / |normal|`), and the hull points lying on it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Facet {
    pub normal: Vec<Q>,
    pub supporting: Vec<usize>,
}

/// The exact quality of a grasp.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quality {
    pub metric: Metric,
    pub epsilon_squared: Q,
    /// The number of hull facets (0 when epsilon is 0).
    pub facets: usize,
    /// The closest facet (none when epsilon is 0).
    pub closest: Option<Facet>,
    pub certificate: QualityCertificate,
}

impl Quality {
    /// epsilon as a float, for display only.
    pub fn approximate_epsilon(&self) -> f64 {
        self.epsilon_squared.to_f64().sqrt()
    }
}

/// The forces the quality uses for each contact of a grasp: rational unit vectors near
/// the pyramid's edges where the contact has a Coulomb cone ([`unit_edges::unit_edges`]),
/// its given forces where it has none (explicit edges, as a float tool gives them).
pub fn force_contacts(
    grasp: &Grasp,
    cones: &[Option<ConeContact>],
) -> Result<Vec<ForceContact>, QualityError> {
    grasp
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let forces = match cones.get(i).and_then(Option::as_ref) {
                Some(cone) => unit_edges::unit_edges(&c.edges, cone).ok_or_else(|| {
                    let edge = (0..c.edges.len())
                        .find(|&e| unit_edges::unit_edges(&c.edges[e..=e], cone).is_none())
                        .unwrap_or(0);
                    QualityError::NoUnitForce { contact: i, edge }
                })?,
                None => c.edges.clone(),
            };
            Ok(ForceContact {
                point: c.point.clone(),
                forces,
            })
        })
        .collect()
}

/// The wrenches of the contacts' forces, contact by contact.
pub fn wrenches(contacts: &[ForceContact], frame: &TorqueFrame) -> Vec<Point> {
    contacts
        .iter()
        .flat_map(|c| c.forces.iter().map(|f| frame.wrench(&c.point, f)))
        .collect()
}

/// The number of forces of each contact.
fn force_counts(contacts: &[ForceContact]) -> Vec<usize> {
    contacts.iter().map(|c| c.forces.len()).collect()
}

/// The exact epsilon of a grasp under `metric`, with its certificate, already checked:
/// the hull's by `verify::verify_hull` (from whose facts epsilon is read, so it is checked
/// once, not twice), the verdict's by [`verify_quality`].
pub fn epsilon(
    contacts: &[ForceContact],
    frame: &TorqueFrame,
    metric: Metric,
) -> Result<Quality, QualityError> {
    if let Some(contact) = contacts.iter().position(|c| c.forces.is_empty()) {
        return Err(QualityError::NoForces { contact });
    }
    let points = wrenches(contacts, frame);
    let as_wrenches: Vec<Wrench> = points.iter().cloned().map(Wrench).collect();
    let decided = verdict::decide(&as_wrenches).map_err(|e| QualityError::Hull(e.to_string()))?;
    if decided.verdict() == Verdict::ForceClosure {
        // Its epsilon is read from `verify::verify_hull`'s check of the walk's bases.
        return hull_quality(&points, &force_counts(contacts), metric);
    }
    let quality = Quality {
        metric,
        epsilon_squared: Q::zero(),
        facets: 0,
        closest: None,
        certificate: QualityCertificate::Zero(Box::new(decided)),
    };
    verify_quality(contacts, frame, &quality).map_err(QualityError::Rejected)?;
    Ok(quality)
}

/// The hull's epsilon when the origin is inside it.
fn hull_quality(
    points: &[Point],
    counts: &[usize],
    metric: Metric,
) -> Result<Quality, QualityError> {
    let members = verify::hull_points(metric, counts).map_err(QualityError::Hull)?;
    let rows = HullRows::new(points, members.clone());
    let bases =
        polar::lex_bases(&rows, BASIS_LIMIT).map_err(|e| QualityError::Hull(e.to_string()))?;
    let facts = verify::verify_hull(points, &members, &bases).map_err(QualityError::Rejected)?;
    let closest = closest_facet(&rows, &bases[facts.attained_by])?;
    Ok(Quality {
        metric,
        epsilon_squared: reciprocal(&facts.largest_norm_squared).map_err(QualityError::Rejected)?,
        facets: facts.facets,
        closest: Some(closest),
        certificate: QualityCertificate::Hull {
            bases,
            attained_by: facts.attained_by,
        },
    })
}

/// The facet of a basis: its vertex of the polar and the points on it.
fn closest_facet(rows: &HullRows, basis: &polar::Basis) -> Result<Facet, QualityError> {
    let view = polar::view(rows, basis)
        .ok_or_else(|| QualityError::Rejected(format!("basis {basis:?} is singular")))?;
    let supporting = view
        .sigma
        .iter()
        .enumerate()
        .filter(|(_, s)| num_traits::Zero::is_zero(*s))
        .map(|(i, _)| i)
        .collect();
    Ok(Facet {
        normal: polar::vertex(&view),
        supporting,
    })
}

/// Checks a quality's certificate against the contacts and returns epsilon^2: the verdict
/// certificate (not force closure) for 0, else the hull certificate
/// (`verify::verify_hull`), whose largest norm must be the claimed one's reciprocal.
pub fn verify_quality(
    contacts: &[ForceContact],
    frame: &TorqueFrame,
    quality: &Quality,
) -> Result<Q, String> {
    let points = wrenches(contacts, frame);
    match &quality.certificate {
        QualityCertificate::Zero(certificate) => {
            if certificate.verdict() == Verdict::ForceClosure {
                return Err("a force-closure certificate cannot show epsilon = 0".into());
            }
            let as_wrenches: Vec<Wrench> = points.iter().cloned().map(Wrench).collect();
            verdict::verify_certificate(&as_wrenches, certificate).map_err(|e| e.to_string())?;
            if !quality.epsilon_squared.is_zero() {
                return Err(format!(
                    "the grasp is not force closure, so epsilon^2 is 0, not {}",
                    quality.epsilon_squared
                ));
            }
            Ok(Q::zero())
        }
        QualityCertificate::Hull { bases, attained_by } => {
            let members = verify::hull_points(quality.metric, &force_counts(contacts))?;
            let facts = verify::verify_hull(&points, &members, bases)?;
            let epsilon_squared = reciprocal(&facts.largest_norm_squared)?;
            if epsilon_squared != quality.epsilon_squared {
                return Err(format!(
                    "the certificate shows epsilon^2 = {epsilon_squared}, not {}",
                    quality.epsilon_squared
                ));
            }
            if facts.attained_by != *attained_by {
                return Err(format!(
                    "the closest facet is that of basis {}, not {attained_by}",
                    facts.attained_by
                ));
            }
            Ok(epsilon_squared)
        }
    }
}

/// `1 / x` for the largest norm of a polar vertex, which is positive (a vertex lies on six
/// rows `p . y = 1`).
fn reciprocal(x: &Q) -> Result<Q, String> {
    x.recip()
        .ok_or_else(|| "the polar's vertices have norm 0".to_string())
}
