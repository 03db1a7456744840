//! What a verdict for inscribed pyramids says about the true Coulomb cones.
//!
//! The pyramids lie inside the cones, so `force-closure` carries over. A `marginal` or
//! `none` certificate carries a separating wrench h; h . (f, x cross f) = f . g with
//! g = h_f + h_m x x (since h_m . (x cross f) = f . (h_m x x)), so h . w >= 0 for every
//! force f of the cone of mu about N iff g lies in the dual cone, mu |g_t| <= g_n, and
//! h . w > 0 for every non-zero such f iff mu |g_t| < g_n. Both are decided exactly with
//! squared norms. When the test passes, the certificate's conclusion (not force closure,
//! or no equilibrium) holds for the cones too.

use super::verdict::{Certificate, Verdict};
use crate::linalg::Vec3;
use crate::num::Q;
use serde::{Deserialize, Serialize};
use std::fmt;

/// A contact with its true Coulomb cone: point, inward normal (any length), coefficient.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConeContact {
    pub point: Vec3,
    pub normal: Vec3,
    pub mu: Q,
}

/// What is certified for the Coulomb cones.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ConeVerdict {
    /// The cones achieve force closure (because the pyramids inside them do).
    ForceClosure,
    /// The cones do not achieve force closure: h != 0 with h . w >= 0 on all cone wrenches.
    NotForceClosure,
    /// The cones achieve no equilibrium: h . w > 0 on every non-zero cone wrench.
    None,
    /// The pyramids' certificate does not extend to the cones: not decided for them.
    Undecided,
}

impl ConeVerdict {
    pub fn name(self) -> &'static str {
        match self {
            ConeVerdict::ForceClosure => "force-closure",
            ConeVerdict::NotForceClosure => "not-force-closure",
            ConeVerdict::None => "none",
            ConeVerdict::Undecided => "undecided",
        }
    }
}

impl fmt::Display for ConeVerdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How h separates one cone: `Some(true)` strictly (h . w > 0 for every non-zero force),
/// `Some(false)` weakly (>= 0), `None` not at all.
pub fn separates_cone(h: &[Q; 6], cone: &ConeContact) -> Option<bool> {
    let hf = Vec3::new(h[0].clone(), h[1].clone(), h[2].clone());
    let hm = Vec3::new(h[3].clone(), h[4].clone(), h[5].clone());
    let g = hf.add(&hm.cross(&cone.point));
    let gn = g.dot(&cone.normal);
    if gn.is_negative() {
        return None;
    }
    // mu^2 |g_t|^2 |N|^2 against (g . N)^2, with |g_t|^2 |N|^2 = |g|^2 |N|^2 - (g . N)^2.
    let gn2 = &gn * &gn;
    let tangential = g.norm_squared() * cone.normal.norm_squared() - &gn2;
    let lhs = &cone.mu * &cone.mu * tangential;
    if lhs < gn2 {
        Some(true)
    } else if lhs == gn2 {
        Some(false)
    } else {
        None
    }
}

/// The conclusion a pyramid certificate allows about the cones.
pub fn cone_verdict(certificate: &Certificate, cones: &[ConeContact]) -> ConeVerdict {
    let (h, want_strict) = match certificate {
        Certificate::ForceClosure { .. } => return ConeVerdict::ForceClosure,
        Certificate::Marginal { separating, .. } => (separating, false),
        Certificate::None { separating } => (separating, true),
    };
    if h.iter().all(Q::is_zero) {
        return ConeVerdict::Undecided;
    }
    let mut strict = true;
    for cone in cones {
        match separates_cone(h, cone) {
            None => return ConeVerdict::Undecided,
            Some(s) => strict &= s,
        }
    }
    if want_strict && strict && certificate.verdict() == Verdict::None {
        ConeVerdict::None
    } else {
        ConeVerdict::NotForceClosure
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    fn cone(p: [i64; 3], n: [i64; 3], mu: Q) -> ConeContact {
        ConeContact {
            point: Vec3::from_ints(p[0], p[1], p[2]),
            normal: Vec3::from_ints(n[0], n[1], n[2]),
            mu,
        }
    }

    #[test]
    fn pure_force_separator_against_a_cone() {
        // h = (0,0,1; 0,0,0): h . w = f_z. Cone about +z: f_z > 0 on every non-zero force.
        let h = [0, 0, 1, 0, 0, 0].map(Q::from_int);
        assert_eq!(
            separates_cone(&h, &cone([5, 1, 0], [0, 0, 2], q(7, 1))),
            Some(true)
        );
        // Cone about +x with mu = 1: the boundary force (1, 0, -1) has f_z < 0.
        assert_eq!(
            separates_cone(&h, &cone([0, 0, 0], [1, 0, 0], q(1, 1))),
            None
        );
        // Cone about (1, 0, 1) with mu = 1 (half-angle 45 degrees): the boundary force
        // (1, 0, 0) has f_z = 0, every other force f_z > 0: weak.
        assert_eq!(
            separates_cone(&h, &cone([0, 0, 0], [1, 0, 1], q(1, 1))),
            Some(false)
        );
    }

    #[test]
    fn moment_separator_uses_the_contact_point() {
        // h = (0,0,0; 0,0,1): h . w = moment about z = x f_y - y f_x = f_y at (1, 0, 0).
        // Normal (-1, 1/2, 0), mu = 1/2: the cone's boundary holds f = (-1, 0, 0) with
        // f_y = 0, and every other cone force has f_y > 0: weak separation (the pinwheel's
        // boundary case). With mu = 1 the cone holds (-1, -1/2, 0), f_y < 0: none.
        let h = [0, 0, 0, 0, 0, 1].map(Q::from_int);
        let c = ConeContact {
            point: Vec3::from_ints(1, 0, 0),
            normal: Vec3::new(q(-1, 1), q(1, 2), Q::zero()),
            mu: q(1, 2),
        };
        assert_eq!(separates_cone(&h, &c), Some(false));
        let wider = ConeContact { mu: q(1, 1), ..c };
        assert_eq!(separates_cone(&h, &wider), None);
    }
}
