//! The rows of a wrench hull's polar as integers: every point of the hull is a sum of
//! base wrenches (one for the L1 hull, one per contact for the L-infinity one), and its
//! constraint `p . y <= 1` is scaled to integers `a . y <= b` by the least common
//! denominator b of the point's coordinates, so that numbers stay the size of one point's
//! (a common denominator for all points made them the size of all together).

use crate::num::{lcm, Q};
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// Points of R^6, the dimension of wrench space: a basis of the polar has six rows.
pub const BASIS_SIZE: usize = 6;

/// A wrench in Q^6.
pub type Point = [Q; BASIS_SIZE];

/// The least common denominator of a point's coordinates.
fn denominator(p: &Point) -> BigInt {
    p.iter().fold(BigInt::one(), |acc, q| lcm(&acc, q.denom()))
}

/// A point as `numerators / denominator`.
fn integer_point(p: &Point, denominator: &BigInt) -> [BigInt; BASIS_SIZE] {
    std::array::from_fn(|c| p[c].numer() * (denominator / p[c].denom()))
}

/// The points of a hull, each the sum of a list of base points, as integer rows.
pub struct HullRows {
    /// Each base point times its denominator, and that denominator.
    base: Vec<([BigInt; BASIS_SIZE], BigInt)>,
    /// Per row, its base points with the multiplier `b / denominator` of each.
    members: Vec<Vec<(u32, BigInt)>>,
    /// Per row, its right-hand side b (the sum's least common denominator).
    rhs: Vec<BigInt>,
}

impl HullRows {
    /// Rows that are the given sums of `base` points (indices into `base`).
    pub fn new(base: &[Point], members: Vec<Vec<u32>>) -> HullRows {
        let base: Vec<([BigInt; BASIS_SIZE], BigInt)> = base
            .iter()
            .map(|p| {
                let d = denominator(p);
                (integer_point(p, &d), d)
            })
            .collect();
        let mut rows = Vec::with_capacity(members.len());
        let mut rhs = Vec::with_capacity(members.len());
        for m in members {
            let b = m
                .iter()
                .fold(BigInt::one(), |acc, &w| lcm(&acc, &base[w as usize].1));
            rows.push(m.iter().map(|&w| (w, &b / &base[w as usize].1)).collect());
            rhs.push(b);
        }
        HullRows {
            base,
            members: rows,
            rhs,
        }
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// Row `i`'s right-hand side b.
    pub fn rhs(&self, i: usize) -> &BigInt {
        &self.rhs[i]
    }

    /// Row `i` in integers: b times its point.
    pub fn row(&self, i: usize) -> Vec<BigInt> {
        let mut sum = vec![BigInt::zero(); BASIS_SIZE];
        for (w, k) in &self.members[i] {
            for (s, x) in sum.iter_mut().zip(&self.base[*w as usize].0) {
                *s += x * k;
            }
        }
        sum
    }

    /// Row `i`'s point, exactly.
    pub fn rational_row(&self, i: usize) -> Vec<Q> {
        let b = Q::from_bigint(self.rhs[i].clone());
        self.row(i)
            .into_iter()
            .map(|x| Q::from_bigint(x) / &b)
            .collect()
    }

    /// The products `a_i m` of every row with the 6 x 6 matrix `m` (given by rows), from
    /// the base rows' products.
    pub fn times_matrix(&self, m: &[Vec<BigInt>]) -> Vec<[BigInt; BASIS_SIZE]> {
        let base: Vec<[BigInt; BASIS_SIZE]> = self
            .base
            .iter()
            .map(|(a, _)| {
                std::array::from_fn(|k| {
                    a.iter()
                        .zip(m)
                        .filter(|(x, _)| !x.is_zero())
                        .fold(BigInt::zero(), |acc, (x, row)| acc + x * &row[k])
                })
            })
            .collect();
        self.members
            .iter()
            .map(|members| match members.as_slice() {
                [(w, k)] if k.is_one() => base[*w as usize].clone(),
                _ => {
                    let mut sum: [BigInt; BASIS_SIZE] = Default::default();
                    for (w, k) in members {
                        for (s, x) in sum.iter_mut().zip(&base[*w as usize]) {
                            *s += x * k;
                        }
                    }
                    sum
                }
            })
            .collect()
    }
}
