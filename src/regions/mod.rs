//! Maximal independent contact regions (8-D boxes) by an 18-variable exact LP, and the
//! planning pipeline over all face quadruples.

pub mod box_lp;
pub mod claim;
pub mod compare;
pub mod driver;
pub mod float_pipeline;
pub mod float_plan;
pub mod focus_bound;
pub mod output;
pub mod pipeline;
pub mod quadruples;
pub mod ranking;
pub mod record;
pub mod solve;
pub mod stages;
pub mod store;

pub use box_lp::{build_region_lp, GraspBox, RegionLp, RegionLpError, VertexRows, Weights};
pub use quadruples::{quadruples, Shard};
pub use record::{P3Record, PatternOutcome, PatternRecord, QuadrupleRecord, RegionRecord, Signs};
