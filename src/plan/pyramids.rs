//! Which friction pyramids a face quadruple is planned with: one decision, asked by every
//! stage (the planner, the candidate filter, the record checks, the proofs and the report).
//!
//! SPEC 2: any pyramid inside the Coulomb cone of mu is valid, so a plan may use, per
//! quadruple, the pyramids that certify the most:
//! - **full**: the inscribed pyramids of mu, centred on the normals (the paper);
//! - **shrunk**: the centred pyramids of the largest scale `mu' <= mu` at which P3 holds
//!   (the fixed scale grid of `num::scale_grid`; see [`largest_centred_scale`]);
//! - **tilted**: sub-pyramids of the cones of mu about axes off the normals (`grasp::tilt`),
//!   for quadruples whose normals do not positively span R^3 (boxes, prisms, cylinders) or
//!   barely do.
//!
//! The default, [`PyramidMode::Best`], plans the centred pyramids at their largest scale
//! (the full ones where P3 holds at mu), and also tilted sub-pyramids where the centred
//! scale is below `mu / TILT_BELOW` (or there is none) and the quadruple is near-degenerate
//! (see [`TILT_BELOW`]); where both are planned,
//! each sign pattern keeps the region of larger value. The centred pyramids of scale `t`
//! are nested in `t` and the scale is the largest grid point `<= mu` that passes, a
//! non-decreasing function of mu, so with centred pyramids more friction never certifies
//! less, exactly. Tilted sub-pyramids are chosen afresh at each mu (their axes follow the
//! cones), so for them this holds as measured, not as proved.

use super::pipeline::PlanError;
use super::record::{P3Record, Point, TiltFailure, TiltRecord};
use crate::grasp::friction::{inscribed_pyramid, tilted_pyramid, FrictionError, Pyramid};
use crate::grasp::p3::{p3_holds_with_normals, p3_sign, positively_span, P3Result};
use crate::grasp::tilt::{directions_can_balance, tilt, Tilt};
use crate::grasp::{Face, Object};
use crate::linalg::Vec3;
use crate::num::{largest_grid_point, Q};

/// The pyramids a plan may use (`--pyramids`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum PyramidMode {
    /// Per quadruple, the pyramids that certify the most: centred at the largest scale that
    /// passes P3, and tilted where centred ones cannot (or only at a small scale).
    #[default]
    Best,
    /// The centred pyramids of mu only (the paper's method).
    Full,
    /// The centred pyramids of the largest grid scale `mu' <= mu` at which P3 holds.
    Shrunk,
    /// Tilted sub-pyramids of the cones of mu, for every quadruple where they are found.
    Tilted,
}

/// Tilted sub-pyramids are planned (in [`PyramidMode::Best`]) for the quadruples whose
/// centred scale is at most `mu / TILT_BELOW` (or which have none) and whose normals are
/// near-degenerate: some directions inside the cones of `mu / TILT_BELOW` already sum to
/// zero. These are the quadruples of boxes, prisms and cylinders (normals coplanar, or
/// coplanar up to a mesh's rounding, where centred P3 passes only at scales of 10^-6),
/// where tilting gives useful regions. Quadruples whose normals lie well inside a
/// hemisphere (four faces on one side of a sphere) need forces far off their normals and
/// are not tilted: on a mesh of many faces they are most quadruples, and their regions are
/// small. Both conditions are monotone in mu, so a quadruple tilted at mu stays tilted
/// above.
pub const TILT_BELOW: i64 = 8;

impl PyramidMode {
    /// The name the CLI, the manifest and the Python binding use.
    pub fn name(self) -> &'static str {
        match self {
            PyramidMode::Best => "best",
            PyramidMode::Full => "full",
            PyramidMode::Shrunk => "shrunk",
            PyramidMode::Tilted => "tilted",
        }
    }

    /// The mode of a name.
    pub fn parse(name: &str) -> Option<PyramidMode> {
        [
            PyramidMode::Best,
            PyramidMode::Full,
            PyramidMode::Shrunk,
            PyramidMode::Tilted,
        ]
        .into_iter()
        .find(|m| m.name() == name)
    }

    /// Whether records of this mode may say `kind` (`holds`, `shrunk`, `tilted`, `both`).
    pub fn allows(self, record: &P3Record) -> bool {
        match record {
            P3Record::Holds | P3Record::Fails { .. } => self != PyramidMode::Tilted,
            P3Record::Shrunk { .. } => matches!(self, PyramidMode::Best | PyramidMode::Shrunk),
            P3Record::Tilted(_) => matches!(self, PyramidMode::Best | PyramidMode::Tilted),
            P3Record::Both { .. } => self == PyramidMode::Best,
        }
    }
}

/// One set of four pyramids a quadruple is planned with.
#[derive(Clone, Debug)]
pub struct PyramidSet {
    /// Whether these are the tilted sub-pyramids (else centred).
    pub tilted: bool,
    pub pyramids: Vec<Pyramid>,
}

/// What [`choose`] decided for a quadruple.
#[derive(Clone, Debug)]
pub enum Choice {
    /// Plan with these sets (one or two; with two, each sign pattern keeps the better
    /// region), recorded as `record`.
    Plan {
        record: P3Record,
        sets: Vec<PyramidSet>,
    },
    /// No pyramids of the mode satisfy P3: the record says why.
    Fails(P3Record),
}

/// The four faces of a quadruple.
fn quadruple<'a>(object: &'a Object, faces: &[usize; 4]) -> [&'a Face; 4] {
    std::array::from_fn(|i| &object.faces[faces[i]])
}

/// The centred pyramids of scale `t` (the inscribed pyramids of coefficient `t`).
pub fn centred_pyramids(faces: [&Face; 4], t: &Q, m: usize) -> Result<Vec<Pyramid>, FrictionError> {
    faces.iter().map(|f| inscribed_pyramid(f, t, m)).collect()
}

/// Whether the centred pyramids of scale `t` satisfy P3.
fn centred_p3(faces: [&Face; 4], t: &Q, m: usize) -> Result<bool, FrictionError> {
    let pyramids = centred_pyramids(faces, t, m)?;
    let edges: [&[Vec3]; 4] = std::array::from_fn(|i| pyramids[i].edges.as_slice());
    Ok(p3_sign(edges).is_some())
}

/// The smallest scale searched: 2^-64 (a friction coefficient below it holds nothing).
pub fn smallest_scale() -> Q {
    Q::one() / Q::from_int(2).pow(64)
}

/// The largest grid scale `t <= mu` (`num::scale_grid`) at which the centred pyramids of
/// scale `t` satisfy P3, or `None` (the normals do not positively span R^3, the limit of
/// the pyramids as `t -> 0`, or no scale from 2^-64 on passes). The pyramids are nested
/// in `t`, so P3 holds on an interval `(0, t*)` and the search is exact.
pub fn largest_centred_scale(
    faces: [&Face; 4],
    mu: &Q,
    m: usize,
) -> Result<Option<Q>, FrictionError> {
    let normals: [&Vec3; 4] = std::array::from_fn(|i| &faces[i].normal);
    if positively_span(normals).is_err() {
        return Ok(None);
    }
    largest_grid_point(&smallest_scale(), mu, |t| centred_p3(faces, t, m))
}

/// The pyramids of quadruple `faces` under `mode` at friction `mu` with `m` edges each.
pub fn choose(
    object: &Object,
    faces: &[usize; 4],
    mode: PyramidMode,
    mu: &Q,
    m: usize,
) -> Result<Choice, PlanError> {
    let four = quadruple(object, faces);
    let friction = |error: FrictionError| PlanError::Tilt {
        faces: *faces,
        error,
    };
    let normals: [&Vec3; 4] = std::array::from_fn(|i| &four[i].normal);
    let full = centred_pyramids(four, mu, m).map_err(friction)?;
    let full_edges: [&[Vec3]; 4] = std::array::from_fn(|i| full[i].edges.as_slice());
    let full_p3 = p3_holds_with_normals(normals, full_edges);
    let reason = match &full_p3 {
        P3Result::Holds { .. } => None,
        P3Result::Fails(failure) => Some(failure.to_string()),
    };
    let centred = |tilted: bool, pyramids: Vec<Pyramid>| PyramidSet { tilted, pyramids };
    if mode == PyramidMode::Full {
        return Ok(match reason {
            None => Choice::Plan {
                record: P3Record::Holds,
                sets: vec![centred(false, full)],
            },
            Some(reason) => Choice::Fails(P3Record::Fails {
                largest_mu: largest_centred_scale(four, mu, m).map_err(friction)?,
                reason,
                tilt: None,
            }),
        });
    }
    if mode == PyramidMode::Tilted {
        return Ok(match tilted(four, mu, m).map_err(friction)? {
            Ok((record, pyramids)) => Choice::Plan {
                record: P3Record::Tilted(record),
                sets: vec![PyramidSet {
                    tilted: true,
                    pyramids,
                }],
            },
            Err(why) => Choice::Fails(P3Record::Fails {
                largest_mu: largest_centred_scale(four, mu, m).map_err(friction)?,
                reason: reason.unwrap_or_else(|| "P3 holds for the centred pyramids".into()),
                tilt: Some(why),
            }),
        });
    }
    let scale = largest_centred_scale(four, mu, m).map_err(friction)?;
    let centred_set = match &scale {
        Some(t) => Some(centred(
            false,
            centred_pyramids(four, t, m).map_err(friction)?,
        )),
        None => None,
    };
    let small = mu / &Q::from_int(TILT_BELOW);
    let wants_tilt = mode == PyramidMode::Best
        && scale.as_ref().is_none_or(|t| t <= &small)
        && directions_can_balance(four, &small, m).map_err(friction)?;
    let tilt_found = if wants_tilt {
        Some(tilted(four, mu, m).map_err(friction)?)
    } else {
        None
    };
    let centred_record = |t: &Q| {
        if t == mu {
            P3Record::Holds
        } else {
            P3Record::Shrunk { mu_used: t.clone() }
        }
    };
    Ok(match (scale, centred_set, tilt_found) {
        (Some(t), Some(set), Some(Ok((tilt, pyramids)))) => Choice::Plan {
            record: P3Record::Both { mu_used: t, tilt },
            sets: vec![
                set,
                PyramidSet {
                    tilted: true,
                    pyramids,
                },
            ],
        },
        (Some(t), Some(set), _) => Choice::Plan {
            record: centred_record(&t),
            sets: vec![set],
        },
        (_, _, Some(Ok((tilt, pyramids)))) => Choice::Plan {
            record: P3Record::Tilted(tilt),
            sets: vec![PyramidSet {
                tilted: true,
                pyramids,
            }],
        },
        (_, _, tilt) => Choice::Fails(P3Record::Fails {
            largest_mu: None,
            reason: reason.unwrap_or_else(|| "P3 fails".into()),
            tilt: tilt.and_then(Result::err),
        }),
    })
}

/// Tilted sub-pyramids of the cones of `mu` (`grasp::tilt`): the record and the pyramids,
/// or why none were found.
fn tilted(
    faces: [&Face; 4],
    mu: &Q,
    m: usize,
) -> Result<Result<(TiltRecord, Vec<Pyramid>), TiltFailure>, FrictionError> {
    Ok(match tilt(faces, mu, m)? {
        Tilt::Found {
            axes,
            scale,
            pyramids,
        } => Ok((
            TiltRecord {
                axes: axes.iter().map(Point::of).collect(),
                scale,
            },
            pyramids,
        )),
        Tilt::Impossible => Err(TiltFailure::Impossible),
        Tilt::NotInInscribed => Err(TiltFailure::NotInInscribed),
        Tilt::NotFound => Err(TiltFailure::NotFound),
    })
}

/// The pyramids a region of quadruple `faces` was planned with, rebuilt from its record at
/// the plan's `mu`: centred at `mu_used` (`mu` itself when P3 held there), or the recorded
/// tilted sub-pyramids. `None` when the record has no pyramids (P3 failed) or they cannot
/// be rebuilt.
pub fn rebuild(
    object: &Object,
    faces: &[usize; 4],
    used: &PyramidsUsed,
    mu: &Q,
    m: usize,
) -> Result<Option<Vec<Pyramid>>, PlanError> {
    if faces.iter().any(|&f| f >= object.faces.len()) {
        return Ok(None);
    }
    let four = quadruple(object, faces);
    let friction = |face: usize| move |error: FrictionError| PlanError::Friction { face, error };
    match &used.tilt {
        None => centred_pyramids(four, &used.mu, m)
            .map(Some)
            .map_err(friction(faces[0])),
        Some(record) => {
            if record.axes.len() != 4 {
                return Ok(None);
            }
            let mut out = Vec::with_capacity(4);
            for ((&face, f), axis) in faces.iter().zip(four).zip(&record.axes) {
                let axis = match axis.0.as_slice() {
                    [x, y, z] => Vec3::new(x.clone(), y.clone(), z.clone()),
                    _ => return Ok(None),
                };
                out.push(tilted_pyramid(f, &axis, &record.scale, mu, m).map_err(friction(face))?);
            }
            Ok(Some(out))
        }
    }
}

/// The pyramids one region used, as its record says: centred of scale `mu` (the plan's mu
/// or a shrunk mu'), or tilted sub-pyramids of the cones of the plan's mu.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PyramidsUsed {
    /// The centred scale, or for tilted sub-pyramids the plan's mu.
    pub mu: Q,
    pub tilt: Option<TiltRecord>,
}

impl PyramidsUsed {
    /// What a pattern of a quadruple with P3 record `p3` used (`tilted`: the pattern's own
    /// flag, meaningful under [`P3Record::Both`]), at the plan's `mu`; `None` if P3 failed.
    pub fn of(p3: &P3Record, tilted: bool, mu: &Q) -> Option<PyramidsUsed> {
        let centred = |t: &Q| PyramidsUsed {
            mu: t.clone(),
            tilt: None,
        };
        let tilt = |record: &TiltRecord| PyramidsUsed {
            mu: mu.clone(),
            tilt: Some(record.clone()),
        };
        match p3 {
            P3Record::Holds => Some(centred(mu)),
            P3Record::Shrunk { mu_used } => Some(centred(mu_used)),
            P3Record::Tilted(record) => Some(tilt(record)),
            P3Record::Both {
                mu_used,
                tilt: record,
            } => Some(if tilted {
                tilt(record)
            } else {
                centred(mu_used)
            }),
            P3Record::Fails { .. } => None,
        }
    }

    /// The kind, as the report names it: `full`, `shrunk` or `tilted`.
    pub fn kind(&self, mu: &Q) -> &'static str {
        match (&self.tilt, &self.mu == mu) {
            (Some(_), _) => "tilted",
            (None, true) => "full",
            (None, false) => "shrunk",
        }
    }
}
