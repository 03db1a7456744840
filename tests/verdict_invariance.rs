//! Laws: verdicts and P3 are invariant under exact rigid motions (rational rotations from
//! integer quaternions) and positive scalings; every computed certificate verifies.

use certify_grasp::grasp::p3::p3_holds;
use certify_grasp::grasp::verdict::{decide_grasp, verify_grasp_certificate};
use certify_grasp::grasp::wrench::{Contact, Grasp};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use proptest::prelude::*;

/// The rotation of the unit quaternion (a, b, c, d) / |.|:
/// R = (1 / (a^2+b^2+c^2+d^2)) [[a^2+b^2-c^2-d^2, 2(bc-ad), 2(bd+ac)],
///                              [2(bc+ad), a^2-b^2+c^2-d^2, 2(cd-ab)],
///                              [2(bd-ac), 2(cd+ab), a^2-b^2-c^2+d^2]].
fn rotation(a: i64, b: i64, c: i64, d: i64) -> [[Q; 3]; 3] {
    let n = a * a + b * b + c * c + d * d;
    let e = |x: i64| Q::new(x, n).unwrap();
    [
        [
            e(a * a + b * b - c * c - d * d),
            e(2 * (b * c - a * d)),
            e(2 * (b * d + a * c)),
        ],
        [
            e(2 * (b * c + a * d)),
            e(a * a - b * b + c * c - d * d),
            e(2 * (c * d - a * b)),
        ],
        [
            e(2 * (b * d - a * c)),
            e(2 * (c * d + a * b)),
            e(a * a - b * b - c * c + d * d),
        ],
    ]
}

fn apply(r: &[[Q; 3]; 3], x: &Vec3) -> Vec3 {
    let row = |i: usize| &(&(&r[i][0] * x.x()) + &(&r[i][1] * x.y())) + &(&r[i][2] * x.z());
    Vec3::new(row(0), row(1), row(2))
}

#[derive(Clone, Debug)]
/// x -> s R x + t for points, e -> k R e for forces (k > 0: any positive multiple of a
/// force direction generates the same ray).
struct Motion {
    r: [[Q; 3]; 3],
    s: Q,
    k: Q,
    t: Vec3,
}

impl Motion {
    fn grasp(&self, g: &Grasp) -> Grasp {
        Grasp::new(
            g.contacts
                .iter()
                .map(|c| {
                    Contact::new(
                        apply(&self.r, &c.point).scale(&self.s).add(&self.t),
                        c.edges
                            .iter()
                            .map(|e| apply(&self.r, e).scale(&self.k))
                            .collect(),
                    )
                })
                .collect(),
        )
    }
}

fn small_vec() -> impl Strategy<Value = Vec3> {
    (-2i64..=2, -2i64..=2, -2i64..=2).prop_map(|(x, y, z)| Vec3::from_ints(x, y, z))
}

/// The contact at p with inward normal N and a square pyramid 2N +- t1, 2|N|^2 N +- t2
/// (t1 = N x e for a coordinate axis e, t2 = N x t1, so |t2| = |N| |t1|): not tied to any
/// friction coefficient, which the law does not need.
fn contact_at(p: Vec3, n: Vec3, k: usize) -> Contact {
    let n = if n.is_zero() {
        Vec3::from_ints(0, 0, 1)
    } else {
        n
    };
    let mut e = Vec3::zero();
    e.0[k] = Q::one();
    let t1 = n.cross(&e);
    let t1 = if t1.is_zero() {
        n.cross(&Vec3::from_ints(1, 1, 0))
    } else {
        t1
    };
    let t2 = n.cross(&t1);
    let a = n.scale(&Q::from_int(2));
    let b = n.scale(&(Q::from_int(2) * n.norm_squared()));
    Contact::new(p, vec![a.add(&t1), b.add(&t2), a.sub(&t1), b.sub(&t2)])
}

/// Roughly antipodal pairs: contacts at p and -p + q with normals -2p + d and 2p + d',
/// so that equilibria (marginal for one pair) and force closure (several pairs) are common.
fn pair() -> impl Strategy<Value = Vec<Contact>> {
    (
        small_vec(),
        small_vec(),
        small_vec(),
        small_vec(),
        0usize..3,
        any::<bool>(),
    )
        .prop_map(|(p, q, d, d2, k, exact)| {
            // Exactly antipodal (q = 0, d' = -d): the pair alone is marginal when p != 0.
            let (q, d2) = if exact {
                (Vec3::zero(), d.neg())
            } else {
                (q, d2)
            };
            let minus = p.neg().add(&q.scale(&Q::new(1, 4).unwrap()));
            vec![
                contact_at(p.clone(), p.scale(&Q::from_int(-2)).add(&d), k),
                contact_at(minus, p.scale(&Q::from_int(2)).add(&d2), (k + 1) % 3),
            ]
        })
}

fn motion() -> impl Strategy<Value = Motion> {
    (
        (-3i64..=3, -3i64..=3, -3i64..=3, -3i64..=3),
        1i64..=5,
        1i64..=4,
        1i64..=7,
        small_vec(),
    )
        .prop_filter_map("zero quaternion", |((a, b, c, d), sn, sd, kn, t)| {
            if a == 0 && b == 0 && c == 0 && d == 0 {
                return None;
            }
            Some(Motion {
                r: rotation(a, b, c, d),
                s: Q::new(sn, sd).unwrap(),
                k: Q::new(kn, 3).unwrap(),
                t: t.scale(&Q::new(1, 3).unwrap()),
            })
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    #[test]
    fn verdicts_are_invariant_under_rigid_motions_and_scaling(
        pairs in prop::collection::vec(pair(), 1..=3),
        m in motion(),
    ) {
        let g = Grasp::new(pairs.into_iter().flatten().collect());
        let before = decide_grasp(&g).unwrap();
        prop_assert_eq!(verify_grasp_certificate(&g, &before), Ok(()));
        let moved = m.grasp(&g);
        let after = decide_grasp(&moved).unwrap();
        prop_assert_eq!(verify_grasp_certificate(&moved, &after), Ok(()));
        prop_assert_eq!(before.verdict(), after.verdict());
    }

    #[test]
    fn p3_is_invariant_under_rotations_and_scaling(
        sets in prop::collection::vec(prop::collection::vec(small_vec(), 1..=3), 4),
        m in motion(),
    ) {
        let before = p3_holds([&sets[0], &sets[1], &sets[2], &sets[3]]).holds();
        let moved: Vec<Vec<Vec3>> = sets
            .iter()
            .map(|s| s.iter().map(|e| apply(&m.r, e).scale(&m.k)).collect())
            .collect();
        let after = p3_holds([&moved[0], &moved[1], &moved[2], &moved[3]]).holds();
        prop_assert_eq!(before, after);
    }
}

/// The rotation really is one: R R^T = I and det R = 1 for a sample quaternion.
#[test]
fn quaternion_matrix_is_a_rotation() {
    let r = rotation(1, 2, -1, 3);
    for i in 0..3 {
        for j in 0..3 {
            let d: Q = (0..3).map(|k| &r[i][k] * &r[j][k]).sum();
            assert_eq!(d, if i == j { Q::one() } else { Q::zero() });
        }
    }
    let rows: Vec<Vec3> = r
        .iter()
        .map(|row| Vec3::new(row[0].clone(), row[1].clone(), row[2].clone()))
        .collect();
    assert_eq!(Vec3::triple(&rows[0], &rows[1], &rows[2]), Q::one());
}
