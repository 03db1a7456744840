//! The rows of a wrench hull's polar as integers: every point of the hull is a sum of
//! base wrenches (one for the L1 hull, one per contact for the L-infinity one), scaled by
//! one common denominator L so that the polar's constraints read `a . y <= L`.

use crate::num::{lcm, Q};
use num_bigint::BigInt;
use num_traits::{One, Zero};

/// Points of R^6, the dimension of wrench space: a basis of the polar has six rows.
pub const BASIS_SIZE: usize = 6;

/// A wrench in Q^6.
pub type Point = [Q; BASIS_SIZE];

/// The points of a hull, each the sum of a list of base points, in integers times `1/L`.
pub struct HullRows {
    base: Vec<[BigInt; BASIS_SIZE]>,
    members: Vec<Vec<u32>>,
    scale: BigInt,
}

impl HullRows {
    /// Rows that are the given sums of `base` points (indices into `base`).
    pub fn new(base: &[Point], members: Vec<Vec<u32>>) -> HullRows {
        let mut scale = BigInt::one();
        for q in base.iter().flatten() {
            if !q.is_zero() {
                scale = lcm(&scale, q.denom());
            }
        }
        let base = base
            .iter()
            .map(|p| std::array::from_fn(|c| p[c].numer() * (&scale / p[c].denom())))
            .collect();
        HullRows {
            base,
            members,
            scale,
        }
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.members.len()
    }

    pub fn is_empty(&self) -> bool {
        self.members.is_empty()
    }

    /// The common denominator L.
    pub fn scale(&self) -> &BigInt {
        &self.scale
    }

    /// Row `i` in integers: `L` times its point.
    pub fn row(&self, i: usize) -> Vec<BigInt> {
        let mut sum = vec![BigInt::zero(); BASIS_SIZE];
        for &b in &self.members[i] {
            for (s, x) in sum.iter_mut().zip(&self.base[b as usize]) {
                *s += x;
            }
        }
        sum
    }

    /// Row `i`'s point, exactly.
    pub fn rational_row(&self, i: usize) -> Vec<Q> {
        let l = Q::from_bigint(self.scale.clone());
        self.row(i)
            .into_iter()
            .map(|x| Q::from_bigint(x) / &l)
            .collect()
    }

    /// The products `a_i m` of every row with the 6 x 6 matrix `m` (given by rows), from
    /// the base rows' products.
    pub fn times_matrix(&self, m: &[Vec<BigInt>]) -> Vec<[BigInt; BASIS_SIZE]> {
        let base: Vec<[BigInt; BASIS_SIZE]> = self
            .base
            .iter()
            .map(|a| {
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
            .map(|members| {
                let mut sum: [BigInt; BASIS_SIZE] = Default::default();
                for &b in members {
                    for (s, x) in sum.iter_mut().zip(&base[b as usize]) {
                        *s += x;
                    }
                }
                sum
            })
            .collect()
    }
}
