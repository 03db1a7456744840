//! Maximal independent contact regions (8-D boxes): the 18-variable region LP and its exact
//! solve, the ranking of regions over quadruples, the focus-point bound, and the decision of
//! claimed boxes.

pub mod box_lp;
pub mod claim;
pub mod focus_bound;
pub mod ranking;
pub mod reported;
pub mod solve;

pub use box_lp::{build_region_lp, GraspBox, RegionLp, RegionLpError, VertexRows, Weights};
