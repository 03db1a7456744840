//! The fixed grid of friction scales a pyramid family is taken at, and the search for the
//! largest grid scale at which a monotone property holds.
//!
//! The grid is `G = D ∪ F`: the binary numbers with 11 significant bits,
//! `D = {k 2^e : 1024 <= k < 2048, e in Z}`, and the simple fractions
//! `F = {p / q : 1 <= q <= 100, 1/100 <= p / q <= 100}` (so `1/4`, `1/3`, `0.35`, `1` are
//! grid points). Consecutive points of `D` are at most 2^-10 apart relative to their size.
//!
//! Why a fixed grid. A pyramid family `P(t)` is nested (`P(t) ⊆ P(t')` for `t <= t'`) and its
//! property (P3) holds on an interval `[lo, t*)` open at the exact threshold `t*`, which is
//! not attained. The scale used at friction `mu` is the largest grid point `<= mu` in that
//! interval: a non-decreasing function of `mu`, exactly, because it is the maximum of a
//! fixed set intersected with `(0, mu]`. A threshold found by bisection from `mu` would
//! depend on where the bisection started, and a `mu` just below `t*` could get a larger
//! scale than any `mu` above it.

use super::Q;
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive};

/// Exponents are clamped to this magnitude (a scale of 2^(2^20) is far beyond any friction
/// coefficient the readers accept).
const MAX_EXPONENT: u32 = 1 << 20;

/// Significant bits of the binary grid points.
const BITS: u32 = 11;

/// The largest denominator of the simple fractions in the grid.
const SIMPLE_DENOMINATOR: i64 = 100;

/// The simple fractions lie in `[1 / SIMPLE_RANGE, SIMPLE_RANGE]`.
const SIMPLE_RANGE: i64 = 100;

/// Index `L` of the binary grid point `(2^(BITS-1) + L mod 2^(BITS-1)) 2^(L div 2^(BITS-1))`:
/// increasing in `L`, every point of `D` has one index.
fn binary_point(index: &BigInt) -> Q {
    let half = BigInt::one() << (BITS - 1);
    let (e, r) = (
        num_integer::Integer::div_floor(index, &half),
        num_integer::Integer::mod_floor(index, &half),
    );
    let k = Q::from_bigint(&half + r);
    let two = Q::from_int(2);
    power_of_two(&two, &e) * k
}

/// `2^e` for an integer `e` of any size that fits a `u32` in absolute value (larger ones are
/// clamped: such scales are far outside anything a friction search reaches).
fn power_of_two(two: &Q, e: &BigInt) -> Q {
    let magnitude = e.abs().to_u32().unwrap_or(MAX_EXPONENT).min(MAX_EXPONENT);
    let p = two.pow(magnitude);
    if e.is_negative() {
        p.recip().unwrap_or_else(Q::zero)
    } else {
        p
    }
}

/// The number of bits of a positive integer.
fn bits(n: &BigInt) -> i64 {
    n.bits() as i64
}

/// The index of the largest binary grid point `<= x` (`x > 0`).
fn binary_floor_index(x: &Q) -> BigInt {
    // 2^(b - 1) <= x < 2^(b + 1) with b = bits(numer) - bits(denom); find e with
    // 2^(BITS - 1) <= x / 2^e < 2^BITS.
    let b = bits(x.numer()) - bits(x.denom());
    let mut e = BigInt::from(b - BITS as i64);
    let two = Q::from_int(2);
    let lo = Q::from_int(1 << (BITS - 1));
    let hi = Q::from_int(1 << BITS);
    for _ in 0..4 {
        let scaled = x / &power_of_two(&two, &e);
        if scaled < lo {
            e -= 1;
        } else if scaled >= hi {
            e += 1;
        } else {
            let k = scaled.floor();
            let half = BigInt::one() << (BITS - 1);
            return e * &half + (k - half);
        }
    }
    // Unreachable for positive x (the estimate is off by at most one); keep a safe answer.
    e * (BigInt::one() << (BITS - 1))
}

/// Whether `x` is a simple fraction of the grid.
fn in_simple_range(x: &Q) -> bool {
    let range = Q::from_int(SIMPLE_RANGE);
    x.denom() <= &BigInt::from(SIMPLE_DENOMINATOR)
        && x <= &range
        && x >= &range.recip().unwrap_or_else(Q::zero)
}

/// Whether `x` is a grid point.
pub fn on_grid(x: &Q) -> bool {
    x.is_positive() && (in_simple_range(x) || binary_point(&binary_floor_index(x)) == *x)
}

/// The largest grid point `<= x`, for `x > 0`.
pub fn grid_floor(x: &Q) -> Option<Q> {
    if !x.is_positive() {
        return None;
    }
    let binary = binary_point(&binary_floor_index(x));
    let simple = simple_points_in(&binary, x).into_iter().next_back();
    Some(match simple {
        Some(s) if s > binary => s,
        _ => binary,
    })
}

/// The simple fractions of the grid in `(lo, hi]`, increasing (few: `lo` and `hi` are
/// neighbouring binary points or closer).
fn simple_points_in(lo: &Q, hi: &Q) -> Vec<Q> {
    let range = Q::from_int(SIMPLE_RANGE);
    let bottom = range.recip().unwrap_or_else(Q::zero);
    if hi < &bottom || lo >= &range {
        return Vec::new();
    }
    let mut out = Vec::new();
    for q in 1..=SIMPLE_DENOMINATOR {
        let qq = Q::from_int(q);
        // p from floor(lo q) + 1 while p / q <= hi.
        let mut p: BigInt = (lo * &qq).floor() + 1;
        loop {
            let x = Q::from_bigints(p.clone(), BigInt::from(q)).unwrap_or_else(Q::zero);
            if &x > hi || x > range {
                break;
            }
            if x >= bottom && x.denom() == &BigInt::from(q) {
                out.push(x);
            }
            p += 1;
        }
    }
    out.sort();
    out.dedup();
    out
}

/// The largest grid point `t` with `lowest <= t <= highest` at which `holds(t)` is true,
/// for a `holds` that is monotone on `[lowest, highest]` (true up to some threshold, false
/// above it); `None` if it holds at no grid point there. At most about `2 log2(log2(
/// highest / lowest)) + 11` calls for the binary points and `log2` of a few dozen for the
/// simple fractions.
pub fn largest_grid_point<E>(
    lowest: &Q,
    highest: &Q,
    mut holds: impl FnMut(&Q) -> Result<bool, E>,
) -> Result<Option<Q>, E> {
    if !lowest.is_positive() || highest < lowest {
        return Ok(None);
    }
    let top = match grid_floor(highest) {
        Some(t) if &t >= lowest => t,
        _ => return Ok(None),
    };
    if holds(&top)? {
        return Ok(Some(top));
    }
    // Binary points: exponential search down from the top, then bisection on indices.
    let mut fail = binary_floor_index(&top);
    if binary_point(&fail) == top {
        // `top` is binary and fails: start below it.
    } else {
        // `top` is a simple fraction above the binary floor: the floor may still hold.
        let floor = binary_point(&fail);
        if floor >= *lowest && holds(&floor)? {
            return finish(&floor, &top, holds);
        }
    }
    let mut step = BigInt::one();
    let found = loop {
        let index = &fail - &step;
        let point = binary_point(&index);
        if &point < lowest {
            // Bisection between the failing index and the lowest grid index above `lowest`.
            let floor: BigInt = binary_floor_index(lowest);
            let bottom: BigInt = if binary_point(&floor) == *lowest {
                floor
            } else {
                floor + 1
            };
            if bottom >= fail || !holds(&binary_point(&bottom))? {
                return finish_simple_only(lowest, &binary_point(&fail), holds);
            }
            break bottom;
        }
        if holds(&point)? {
            break index;
        }
        fail = index;
        step *= 2;
    };
    // holds(found) and !holds(fail): bisect the indices.
    let (mut good, mut bad) = (found, fail);
    while &bad - &good > BigInt::one() {
        let mid: BigInt = (&good + &bad) >> 1;
        if holds(&binary_point(&mid))? {
            good = mid;
        } else {
            bad = mid;
        }
    }
    let next = binary_point(&bad).min(top.clone());
    finish(&binary_point(&good), &next, holds)
}

/// The largest of `good` (which holds) and the simple fractions in `(good, above)` that hold
/// (`above` fails, or is the top of the search).
fn finish<E>(
    good: &Q,
    above: &Q,
    mut holds: impl FnMut(&Q) -> Result<bool, E>,
) -> Result<Option<Q>, E> {
    let mut candidates = simple_points_in(good, above);
    candidates.retain(|c| c < above);
    Ok(Some(
        largest_holding(&candidates, &mut holds)?.unwrap_or_else(|| good.clone()),
    ))
}

/// The largest simple fraction in `[lowest, above)` that holds, when no binary point there
/// does.
fn finish_simple_only<E>(
    lowest: &Q,
    above: &Q,
    mut holds: impl FnMut(&Q) -> Result<bool, E>,
) -> Result<Option<Q>, E> {
    let below = lowest - &(lowest / &Q::from_int(1 << 20));
    let mut candidates = simple_points_in(&below, above);
    candidates.retain(|c| c < above && c >= lowest);
    largest_holding(&candidates, &mut holds)
}

/// The largest element of the increasing `candidates` at which the monotone `holds` is
/// true, by bisection.
fn largest_holding<E>(
    candidates: &[Q],
    holds: &mut impl FnMut(&Q) -> Result<bool, E>,
) -> Result<Option<Q>, E> {
    // Invariant: everything at positions >= hi fails; positions < lo hold (if lo > 0).
    let (mut lo, mut hi) = (0usize, candidates.len());
    while lo < hi {
        let mid = (lo + hi) / 2;
        if holds(&candidates[mid])? {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    Ok(lo.checked_sub(1).map(|i| candidates[i].clone()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Q {
        Q::new(n, d).unwrap()
    }

    /// Every grid point in `[lo, hi]` by brute force: the simple fractions and the binary
    /// points with exponents in a range wide enough for the tests.
    fn brute_grid(lo: &Q, hi: &Q) -> Vec<Q> {
        let mut out = Vec::new();
        for e in -40i64..20 {
            for k in 1024..2048 {
                let x = if e >= 0 {
                    Q::from_int(k) * Q::from_int(2).pow(e as u32)
                } else {
                    Q::from_int(k) / Q::from_int(2).pow((-e) as u32)
                };
                if &x >= lo && &x <= hi {
                    out.push(x);
                }
            }
        }
        for d in 1..=SIMPLE_DENOMINATOR {
            for n in 1..=SIMPLE_RANGE * d {
                let x = q(n, d);
                if in_simple_range(&x) && &x >= lo && &x <= hi {
                    out.push(x);
                }
            }
        }
        out.sort();
        out.dedup();
        out
    }

    #[test]
    fn simple_values_are_grid_points_and_floors_are_exact() {
        for x in [
            q(1, 4),
            q(1, 2),
            q(1, 3),
            q(7, 20),
            Q::one(),
            q(1, 5),
            q(3, 2),
        ] {
            assert!(on_grid(&x), "{x}");
            assert_eq!(grid_floor(&x), Some(x.clone()));
        }
        assert!(!on_grid(&q(1234, 10000)));
        let floor = grid_floor(&q(1234, 10000)).unwrap();
        assert!(floor < q(1234, 10000) && floor > q(1233, 10000), "{floor}");
        for x in [q(1, 7000), q(9999, 7), q(31415926, 10000000), q(2, 3000)] {
            let brute = brute_grid(&(&x / &Q::from_int(2)), &x);
            assert_eq!(grid_floor(&x).as_ref(), brute.last(), "{x}");
        }
    }

    #[test]
    fn the_search_finds_the_largest_holding_point_like_brute_force() {
        // Thresholds near simple fractions, near binary points, far below the top.
        let thresholds = [
            q(3661, 10000),
            q(1, 3),
            q(7, 20),
            q(1, 1_000_000),
            q(2049, 4096),
            q(1, 2),
            q(97, 100),
        ];
        for t in &thresholds {
            for top in [q(1, 2), Q::one(), q(3, 1), q(1, 4)] {
                let lowest = q(1, 1 << 30);
                let mut calls = 0;
                let got = largest_grid_point::<()>(&lowest, &top, |x| {
                    calls += 1;
                    Ok(x < t)
                })
                .unwrap();
                let brute = brute_grid(&lowest, &top);
                let expected = brute.iter().rev().find(|x| *x < t).cloned();
                assert_eq!(got, expected, "threshold {t}, top {top}");
                assert!(calls < 60, "{calls} calls");
            }
        }
    }

    #[test]
    fn the_search_respects_its_lower_end_and_is_monotone_in_the_top() {
        let t = q(3661, 10000);
        let holds = |x: &Q| -> Result<bool, ()> { Ok(x < &t) };
        assert_eq!(
            largest_grid_point(&q(1, 2), &Q::one(), holds).unwrap(),
            None
        );
        let mut previous = Q::zero();
        for n in 1..200 {
            let top = q(n, 100);
            let got = largest_grid_point(&q(1, 1 << 20), &top, holds)
                .unwrap()
                .unwrap_or_else(Q::zero);
            assert!(got >= previous, "top {top}: {got} < {previous}");
            assert!(got <= top);
            previous = got;
        }
    }
}
