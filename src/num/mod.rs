//! Exact numbers: the rational type [`Q`], the [`Sign`] of a predicate, exact parsing, and
//! the stack-allocated fixed-width integer [`Wide`] for determinant signs.
//!
//! `Q` is a newtype so that a small-integer fast path can later live behind the same API
//! without touching callers. Nothing here goes through `f64`, except [`Q::to_f64`], which
//! exists only for the float hint path and for display of approximate values.

mod common;
mod gcd;
mod parse;
mod rational;
mod scale_grid;
mod sign;
mod sqrt;
mod wide;

pub use common::{points_over_common_denominator, CommonPoints};
pub use gcd::{gcd, lcm};
pub use parse::ParseError;
pub use rational::Q;
pub use scale_grid::{grid_floor, largest_grid_point, on_grid};
pub use sign::Sign;
pub use sqrt::{sqrt_below, sqrt_strictly_below, SMOOTH_BOUND};
pub use wide::Wide;
