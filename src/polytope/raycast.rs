//! Exact ray shooting from a point inside an H-polytope: which rows does the ray
//! `z + t dir` (t > 0) cross first? Used by redundancy removal to find facets cheaply.

use super::gauss::primitive_scaling;
use super::hrep::Inequality;
use crate::num::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed};

/// Rows as primitive integer vectors `(a, b)`, prepared once for many points.
pub struct PreparedRows {
    rows: Vec<(Vec<BigInt>, BigInt)>,
}

impl PreparedRows {
    pub fn new(rows: &[&Inequality]) -> PreparedRows {
        let rows = rows
            .iter()
            .map(|row| {
                let mut values = row.coeffs.clone();
                values.push(row.rhs.clone());
                let (_, mut v) = primitive_scaling(&values);
                let b = v.pop().unwrap_or_default();
                (v, b)
            })
            .collect();
        PreparedRows { rows }
    }

    /// Positive multiples of the slacks `b - a . z` of every row (same sign as the slack).
    pub fn scaled_slacks(&self, z: &[Q]) -> Vec<BigInt> {
        self.scaled_slacks_of(z, 0..self.rows.len())
    }

    /// Positive multiples of the slacks `b - a . z` of the rows `indices`, in their order
    /// (the same multiple for all of them).
    pub fn scaled_slacks_of(
        &self,
        z: &[Q],
        indices: impl IntoIterator<Item = usize>,
    ) -> Vec<BigInt> {
        let (q, p) = to_integers(z);
        indices
            .into_iter()
            .map(|i| {
                let (a, b) = &self.rows[i];
                let ap: BigInt = a.iter().zip(&p).map(|(a, x)| a * x).sum();
                b * &q - ap
            })
            .collect()
    }
}

/// Rows prepared for repeated shooting from one fixed point `z`: primitive integer
/// coefficients and the (scaled) slack of `z`.
pub struct RayCaster<'a> {
    z: Vec<Q>,
    rows: &'a PreparedRows,
    slacks: Vec<BigInt>,
}

/// The first crossing of a ray.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FirstHit {
    /// No row is crossed: the ray stays inside for ever.
    None,
    /// Exactly one row (by position in the caster) is crossed first, at parameter `t`; the
    /// point at parameter `beyond` violates that row and satisfies every other row.
    Unique { row: usize, t: Q, beyond: Q },
    /// Several rows are crossed at the same first parameter `t`.
    Tie { rows: Vec<usize>, t: Q },
}

fn to_integers(values: &[Q]) -> (BigInt, Vec<BigInt>) {
    let mut lcm = BigInt::one();
    for v in values {
        lcm = crate::num::lcm(&lcm, v.denom());
    }
    let ints = values
        .iter()
        .map(|v| v.numer() * (&lcm / v.denom()))
        .collect();
    (lcm, ints)
}

impl<'a> RayCaster<'a> {
    /// Prepares rays from `z`, which must satisfy every row that will be shot at.
    pub fn new(rows: &'a PreparedRows, z: &[Q]) -> RayCaster<'a> {
        RayCaster {
            z: z.to_vec(),
            slacks: rows.scaled_slacks(z),
            rows,
        }
    }

    /// The point `z + t dir`.
    pub fn point(&self, dir: &[Q], t: &Q) -> Vec<Q> {
        self.z.iter().zip(dir).map(|(z, d)| z + &(d * t)).collect()
    }

    /// Shoots `z + t dir` against the rows whose position `alive` accepts. `original` gives
    /// the rows again (unscaled) to compute the exact parameters.
    pub fn shoot(
        &self,
        dir: &[Q],
        alive: impl Fn(usize) -> bool,
        original: &[&Inequality],
    ) -> FirstHit {
        let (_, d) = to_integers(dir);
        // Best and second best crossing (as slack / rate fractions, rate > 0).
        let mut best: Vec<usize> = Vec::new();
        let mut best_frac: Option<(BigInt, BigInt)> = None;
        let mut second: Option<(BigInt, BigInt, usize)> = None;
        for (j, (row, _)) in self.rows.rows.iter().enumerate() {
            if !alive(j) {
                continue;
            }
            let rate: BigInt = row.iter().zip(&d).map(|(a, x)| a * x).sum();
            if !rate.is_positive() {
                continue;
            }
            let slack = &self.slacks[j];
            match &best_frac {
                None => {
                    best_frac = Some((slack.clone(), rate));
                    best.push(j);
                }
                Some((bs, br)) => {
                    let lhs = slack * br;
                    let rhs = bs * &rate;
                    if lhs < rhs {
                        let old = best_frac.replace((slack.clone(), rate));
                        if let Some((os, or)) = old {
                            second = Some((os, or, best[0]));
                        }
                        best.clear();
                        best.push(j);
                    } else if lhs == rhs {
                        best.push(j);
                    } else {
                        let better_second = match &second {
                            None => true,
                            Some((ss, sr, _)) => slack * sr < ss * &rate,
                        };
                        if better_second {
                            second = Some((slack.clone(), rate, j));
                        }
                    }
                }
            }
        }
        let exact_t = |j: usize| -> Q {
            let r = original[j];
            let rate = r.lhs(dir);
            &r.slack(&self.z) / &rate
        };
        match best.len() {
            0 => FirstHit::None,
            1 => {
                let row = best[0];
                let t = exact_t(row);
                let beyond = match &second {
                    Some((_, _, j)) => (&t + &exact_t(*j)) / Q::from_int(2),
                    None => &t + &Q::one(),
                };
                FirstHit::Unique { row, t, beyond }
            }
            _ => FirstHit::Tie {
                t: exact_t(best[0]),
                rows: best,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_hit_in_a_square() {
        let rows = [
            Inequality::from_ints(&[1, 0], 1),
            Inequality::from_ints(&[0, 1], 2),
            Inequality::from_ints(&[-1, 0], 1),
        ];
        let refs: Vec<&Inequality> = rows.iter().collect();
        let z = [Q::zero(), Q::zero()];
        let prepared = PreparedRows::new(&refs);
        let caster = RayCaster::new(&prepared, &z);
        let hit = caster.shoot(&[Q::one(), Q::one()], |_| true, &refs);
        // x = 1 at t = 1, y = 2 at t = 2: row 0 first; beyond = 3/2.
        assert_eq!(
            hit,
            FirstHit::Unique {
                row: 0,
                t: Q::one(),
                beyond: Q::new(3, 2).unwrap()
            }
        );
        let hit = caster.shoot(&[Q::one(), Q::from_int(2)], |_| true, &refs);
        assert_eq!(
            hit,
            FirstHit::Tie {
                rows: vec![0, 1],
                t: Q::one()
            }
        );
        let hit = caster.shoot(&[Q::zero(), Q::from_int(-1)], |_| true, &refs);
        assert_eq!(hit, FirstHit::None);
    }
}
