//! Hard-finger contacts and their zero-pitch primitive wrenches `(e, x cross e)` in Q^6.
//!
//! A [`Grasp`] is a list of [`Contact`]s; each contact is a point with the primitive force
//! directions its friction pyramid allows (the pyramid's edges). The primitive wrenches are
//! numbered contact by contact, edge by edge: that numbering is what certificates refer to.

use crate::linalg::Vec3;
use crate::num::Q;
use std::fmt;

/// A wrench `(force, moment)` in R^6, exact.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Wrench(pub [Q; 6]);

impl Wrench {
    /// The zero-pitch wrench of the force `force` acting at `point`: `(f, x cross f)`.
    pub fn of_force(point: &Vec3, force: &Vec3) -> Wrench {
        let moment = point.cross(force);
        let [f1, f2, f3] = force.0.clone();
        let [m1, m2, m3] = moment.0;
        Wrench([f1, f2, f3, m1, m2, m3])
    }

    /// The six coordinates.
    pub fn coords(&self) -> &[Q; 6] {
        &self.0
    }

    /// The dot product with a (dual) wrench given by its six coordinates.
    pub fn dot(&self, h: &[Q; 6]) -> Q {
        self.0.iter().zip(h).map(|(a, b)| a * b).sum()
    }

    pub fn is_zero(&self) -> bool {
        self.0.iter().all(Q::is_zero)
    }
}

impl fmt::Debug for Wrench {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a, b, c, d, e, g] = &self.0;
        write!(f, "({a}, {b}, {c}; {d}, {e}, {g})")
    }
}

impl fmt::Display for Wrench {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// One hard finger: a contact point and the primitive force directions it can exert
/// (the edges of its friction pyramid; any non-negative combination of them).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Contact {
    pub point: Vec3,
    pub edges: Vec<Vec3>,
}

impl Contact {
    pub fn new(point: Vec3, edges: Vec<Vec3>) -> Contact {
        Contact { point, edges }
    }
}

/// Where primitive wrench number `index` of a grasp comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct WrenchSource {
    pub contact: usize,
    pub edge: usize,
}

/// A multi-finger grasp: hard-finger contacts with their primitive force directions.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Grasp {
    pub contacts: Vec<Contact>,
}

impl Grasp {
    pub fn new(contacts: Vec<Contact>) -> Grasp {
        Grasp { contacts }
    }

    /// All primitive wrenches, contact by contact and edge by edge.
    pub fn primitive_wrenches(&self) -> Vec<Wrench> {
        self.contacts
            .iter()
            .flat_map(|c| c.edges.iter().map(|e| Wrench::of_force(&c.point, e)))
            .collect()
    }

    /// The contact and edge of primitive wrench `index`, or `None` past the end.
    pub fn source(&self, index: usize) -> Option<WrenchSource> {
        let mut rest = index;
        for (contact, c) in self.contacts.iter().enumerate() {
            if rest < c.edges.len() {
                return Some(WrenchSource {
                    contact,
                    edge: rest,
                });
            }
            rest -= c.edges.len();
        }
        None
    }

    /// The number of primitive wrenches.
    pub fn wrench_count(&self) -> usize {
        self.contacts.iter().map(|c| c.edges.len()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrench_is_force_and_moment_about_the_origin() {
        // A unit force along y at (1, 0, 0) turns about +z: moment (0, 0, 1).
        let w = Wrench::of_force(&Vec3::from_ints(1, 0, 0), &Vec3::from_ints(0, 1, 0));
        let expected = [0, 1, 0, 0, 0, 1].map(Q::from_int);
        assert_eq!(w.0, expected);
        // Zero-pitch wrenches lie on the Klein quadric: f . m = 0.
        let w = Wrench::of_force(&Vec3::from_ints(2, -3, 5), &Vec3::from_ints(-1, 4, 7));
        let klein = &w.0[0] * &w.0[3] + &w.0[1] * &w.0[4] + &w.0[2] * &w.0[5];
        assert!(klein.is_zero());
    }

    #[test]
    fn sources_follow_contact_then_edge_order() {
        let c = |k: usize| Contact::new(Vec3::zero(), vec![Vec3::from_ints(1, 0, 0); k]);
        let g = Grasp::new(vec![c(2), c(0), c(3)]);
        assert_eq!(g.wrench_count(), 5);
        assert_eq!(g.primitive_wrenches().len(), 5);
        assert_eq!(
            g.source(1),
            Some(WrenchSource {
                contact: 0,
                edge: 1
            })
        );
        assert_eq!(
            g.source(2),
            Some(WrenchSource {
                contact: 2,
                edge: 0
            })
        );
        assert_eq!(
            g.source(4),
            Some(WrenchSource {
                contact: 2,
                edge: 2
            })
        );
        assert_eq!(g.source(5), None);
    }
}
