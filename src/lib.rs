//! certify-grasp: exact, certified four-finger equilibrium and force-closure grasps of
//! polyhedral objects, after Ponce, Sullivan, Sudsang, Boissonnat and Merlet (IJRR 1997).
//!
//! Every decision, result and proof is computed over the rationals ([`num::Q`]); floats
//! appear only as hints and as the float implementation the exact oracle is compared with.

pub mod check;
pub mod cli;
pub mod float;
pub mod formats;
pub mod grasp;
pub mod io;
pub mod linalg;
pub mod lp;
pub mod num;
pub mod oracle;
pub mod plan;
pub mod polytope;
pub mod proof;
pub mod quality;
pub mod regions;
