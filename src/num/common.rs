//! Points written over one common denominator, so that long sums of products of their
//! coordinates are sums of integers: no gcd is taken while summing, where adding fractions
//! one by one reduces every partial sum (a gcd of numbers that grow with the number of
//! terms when the denominators are distinct).

use super::gcd::lcm;
use super::rational::Q;
use num_bigint::BigInt;
use num_traits::One;
use std::collections::BTreeMap;

/// Points written over one common denominator `L` without making every coordinate as
/// long as `L`: point p is `small[p] / d_p` (integers, `d_p` the lcm of its own coordinates'
/// denominators), and `L p = cofactor[p] small[p]` with `cofactor[p] = L / d_p`, `L` the
/// lcm of all `d_p`. A determinant of three points over `L^3` is then the small integer
/// determinant times three cofactors (multilinearity), and a point with distinct
/// 2,000-digit denominators costs products of its own size, not of `L`'s.
pub struct CommonPoints {
    pub small: Vec<[BigInt; 3]>,
    pub cofactor: Vec<BigInt>,
    pub common: BigInt,
}

/// [`CommonPoints`] of `points`; distinct denominators are handled once each.
pub fn points_over_common_denominator<'a>(
    points: impl IntoIterator<Item = [&'a Q; 3]>,
) -> CommonPoints {
    let points: Vec<[&Q; 3]> = points.into_iter().collect();
    let own: Vec<BigInt> = points
        .iter()
        .map(|p| {
            p.iter()
                .filter(|q| !q.denom().is_one())
                .fold(BigInt::one(), |acc, q| lcm(&acc, q.denom()))
        })
        .collect();
    let mut distinct: Vec<&BigInt> = own.iter().collect();
    distinct.sort_unstable();
    distinct.dedup();
    let common = distinct
        .iter()
        .filter(|d| !d.is_one())
        .fold(BigInt::one(), |acc, d| lcm(&acc, d));
    let cofactors: BTreeMap<&BigInt, BigInt> = distinct.iter().map(|&d| (d, &common / d)).collect();
    let small = points
        .iter()
        .zip(&own)
        .map(|(p, d)| {
            p.map(|q| {
                if q.denom() == d {
                    q.numer().clone()
                } else {
                    q.numer() * (d / q.denom())
                }
            })
        })
        .collect();
    let cofactor = own
        .iter()
        .map(|d| cofactors.get(d).cloned().unwrap_or_else(BigInt::one))
        .collect();
    CommonPoints {
        small,
        cofactor,
        common,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_keep_their_own_denominators_under_the_common_one() {
        let q = |n, d| Q::new(n, d).unwrap();
        let points = [
            [q(1, 6), q(-3, 4), q(5, 1)],
            [q(2, 1), q(0, 1), q(7, 10)],
            [q(1, 1), q(2, 1), q(3, 1)],
        ];
        let c = points_over_common_denominator(points.iter().map(|p| [&p[0], &p[1], &p[2]]));
        assert_eq!(c.common, BigInt::from(60));
        assert_eq!(c.cofactor, [5, 6, 60].map(BigInt::from).to_vec());
        assert_eq!(c.small[0], [2, -9, 60].map(BigInt::from));
        for (p, (small, cof)) in points.iter().zip(c.small.iter().zip(&c.cofactor)) {
            for k in 0..3 {
                let value = Q::from_bigints(&small[k] * cof, c.common.clone()).unwrap();
                assert_eq!(value, p[k]);
            }
        }
    }
}
