//! The extreme rays of the tangent cone `{ y : a_i . y <= 0, i tight }` at a vertex of P,
//! computed exactly by double description on the tight rows only. This is how degenerate
//! vertices (many more than d tight rows) are handled: the edges of P at the vertex are exactly
//! these rays, whatever the number of tight rows.

use super::bits::Bits;
use super::int::{dot, make_primitive, simplicial_rays, Span};
use num_bigint::BigInt;
use num_traits::Signed;
use num_traits::Zero;

/// An extreme ray of a tangent cone with the tight rows vanishing on it.
#[derive(Clone, Debug)]
pub struct Ray {
    pub direction: Vec<BigInt>,
    /// The tight rows `i` with `a_i . direction == 0`.
    pub zero: Bits,
    /// `Some(j)` when this is ray `j` of the starting simplicial cone, unchanged.
    pub origin: Option<usize>,
}

/// A simplicial cone `{ y : a_i . y <= 0, i in basis }` of `d` independent tight rows with its
/// rays `-D B^{-1}` (`D = |det B|`, so the rays are integer and pivoting divides exactly).
#[derive(Clone, Debug)]
pub struct Seed {
    pub basis: Vec<usize>,
    pub rays: Vec<Vec<BigInt>>,
    pub scale: BigInt,
}

/// The simplicial cone of `basis` (rows independent), or `None` when they are not.
fn seed_of(rows: &[Vec<BigInt>], basis: Vec<usize>) -> Option<Seed> {
    let matrix: Vec<Vec<BigInt>> = basis.iter().map(|&i| rows[i].clone()).collect();
    let (rays, scale) = simplicial_rays(&matrix)?;
    Some(Seed { basis, rays, scale })
}

/// The seed after row `entering` replaces the basis row at position `leaving`, where
/// `alpha = a_entering . ray_leaving > 0` (a simplex pivot, fraction-free: exact divisions).
pub fn pivot(
    rows: &[Vec<BigInt>],
    seed: &Seed,
    leaving: usize,
    entering: usize,
    alpha: &BigInt,
) -> Seed {
    let row = &rows[entering];
    let out = &seed.rays[leaving];
    let rays = seed
        .rays
        .iter()
        .enumerate()
        .map(|(l, ray)| {
            if l == leaving {
                return out.iter().map(|x| -x.clone()).collect();
            }
            let value = dot(row, ray);
            ray.iter()
                .zip(out)
                .map(|(x, y)| {
                    let combined = if value.is_zero() {
                        alpha * x
                    } else {
                        alpha * x - &value * y
                    };
                    combined / &seed.scale
                })
                .collect()
        })
        .collect();
    let mut basis = seed.basis.clone();
    basis[leaving] = entering;
    Seed {
        basis,
        rays,
        scale: alpha.clone(),
    }
}

/// The extreme rays of `{ y : rows[i] . y <= 0 for i in tight }`, starting from `seed` (a
/// simplicial cone of tight rows) when given, with the seed used; `None` when the tight rows
/// have rank below the dimension (the point is not a vertex). `n` is the total row count.
pub fn tangent_rays(
    rows: &[Vec<BigInt>],
    tight: &Bits,
    n: usize,
    seed: Option<Seed>,
) -> Option<(Seed, Vec<Ray>)> {
    let d = rows.first().map_or(0, Vec::len);
    let seed = match seed {
        Some(seed) => seed,
        None => {
            let mut span = Span::new();
            let mut basis = Vec::with_capacity(d);
            for i in tight.iter() {
                if span.rank() < d && span.add(rows[i].clone()) {
                    basis.push(i);
                }
            }
            if basis.len() < d {
                return None;
            }
            seed_of(rows, basis)?
        }
    };
    let in_basis = Bits::from_indices(n, &seed.basis);
    let mut rays: Vec<Ray> = seed
        .rays
        .iter()
        .enumerate()
        .map(|(j, direction)| {
            let mut zero = Bits::empty(n);
            for (l, &i) in seed.basis.iter().enumerate() {
                if l != j {
                    zero.insert(i);
                }
            }
            Ray {
                direction: direction.clone(),
                zero,
                origin: Some(j),
            }
        })
        .collect();
    for i in tight.iter().filter(|&i| !in_basis.contains(i)) {
        rays = add_row(rays, &rows[i], i, d);
    }
    Some((seed, rays))
}

/// One double-description step: intersect the cone spanned by `rays` with `row . y <= 0`.
fn add_row(rays: Vec<Ray>, row: &[BigInt], index: usize, d: usize) -> Vec<Ray> {
    let values: Vec<BigInt> = rays.iter().map(|r| dot(row, &r.direction)).collect();
    let positive: Vec<usize> = (0..rays.len())
        .filter(|&j| values[j].is_positive())
        .collect();
    if positive.is_empty() {
        let mut rays = rays;
        for (ray, value) in rays.iter_mut().zip(&values) {
            if value.sign() == num_bigint::Sign::NoSign {
                ray.zero.insert(index);
            }
        }
        return rays;
    }
    let negative: Vec<usize> = (0..rays.len())
        .filter(|&j| values[j].is_negative())
        .collect();
    let mut created = Vec::new();
    for &p in &positive {
        for &q in &negative {
            let common = rays[p].zero.and(&rays[q].zero);
            if common.len() + 2 < d {
                continue;
            }
            let adjacent = rays
                .iter()
                .enumerate()
                .all(|(j, r)| j == p || j == q || !common.is_subset(&r.zero));
            if !adjacent {
                continue;
            }
            let mut direction: Vec<BigInt> = rays[q]
                .direction
                .iter()
                .zip(&rays[p].direction)
                .map(|(yq, yp)| &values[p] * yq - &values[q] * yp)
                .collect();
            make_primitive(&mut direction);
            let mut zero = common;
            zero.insert(index);
            created.push(Ray {
                direction,
                zero,
                origin: None,
            });
        }
    }
    let mut kept: Vec<Ray> = rays
        .into_iter()
        .zip(values)
        .filter(|(_, v)| !v.is_positive())
        .map(|(mut ray, v)| {
            if v.sign() == num_bigint::Sign::NoSign {
                ray.zero.insert(index);
            }
            ray
        })
        .collect();
    kept.extend(created);
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    fn big(rows: &[&[i64]]) -> Vec<Vec<BigInt>> {
        rows.iter()
            .map(|r| r.iter().map(|&x| BigInt::from(x)).collect())
            .collect()
    }

    #[test]
    fn apex_of_a_square_pyramid_has_four_edges() {
        // Cone over a square: -z + x <= 0, -z - x <= 0, -z + y <= 0, -z - y <= 0.
        let rows = big(&[&[1, 0, -1], &[-1, 0, -1], &[0, 1, -1], &[0, -1, -1]]);
        let tight = Bits::from_indices(4, &[0, 1, 2, 3]);
        let (_, rays) = tangent_rays(&rows, &tight, 4, None).unwrap();
        let mut directions: Vec<Vec<i64>> = rays
            .iter()
            .map(|r| {
                r.direction
                    .iter()
                    .map(|x| i64::try_from(x).unwrap())
                    .collect()
            })
            .collect();
        directions.sort();
        assert_eq!(
            directions,
            vec![
                vec![-1, -1, 1],
                vec![-1, 1, 1],
                vec![1, -1, 1],
                vec![1, 1, 1]
            ]
        );
        for ray in &rays {
            assert_eq!(ray.zero.len(), 2);
        }
    }

    #[test]
    fn duplicated_rows_do_not_add_rays() {
        let rows = big(&[&[-1, 0], &[0, -1], &[-2, 0], &[-1, -1]]);
        let tight = Bits::from_indices(4, &[0, 1, 2, 3]);
        let (_, rays) = tangent_rays(&rows, &tight, 4, None).unwrap();
        assert_eq!(rays.len(), 2);
        assert!(tangent_rays(
            &big(&[&[1, 0], &[2, 0]]),
            &Bits::from_indices(2, &[0, 1]),
            2,
            None
        )
        .is_none());
    }

    #[test]
    fn pivot_gives_the_simplicial_cone_of_the_new_basis() {
        let rows = big(&[
            &[2, 1, 0],
            &[0, 1, 0],
            &[1, 0, 3],
            &[1, 1, 1],
            &[-1, -2, 1],
            &[-3, 1, -1],
        ]);
        let seed = seed_of(&rows, vec![0, 1, 2]).unwrap();
        let mut pivots = 0;
        for (leaving, entering) in (0..3).flat_map(|l| (3..6).map(move |e| (l, e))) {
            let alpha = dot(&rows[entering], &seed.rays[leaving]);
            if !alpha.is_positive() {
                continue;
            }
            pivots += 1;
            let mut basis = seed.basis.clone();
            basis[leaving] = entering;
            let pivoted = pivot(&rows, &seed, leaving, entering, &alpha);
            let fresh = seed_of(&rows, basis).unwrap();
            assert_eq!(pivoted.basis, fresh.basis);
            assert_eq!(pivoted.scale, fresh.scale);
            assert_eq!(pivoted.rays, fresh.rays);
        }
        assert!(pivots > 0);
    }
}
