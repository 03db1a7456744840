//! The planning pipeline over all face quadruples: one quadruple planned exactly
//! (`pipeline`: P3, the 16 sign patterns, projection, region LP), the quadruples and their
//! shards, the run over them (`driver`: parallel, resumable), what the user sees of it
//! (`progress`) and how it stops on a signal (`interrupt`), the plan directory and its
//! records (`store`, `record`; `audit`: every record decided again from the object before
//! `merge` or `--resume` uses it), and the end of a run (`output`: ranking, proofs,
//! `result.json`).

pub mod audit;
pub mod best_first;
pub mod candidates;
pub mod driver;
pub mod interrupt;
pub mod output;
pub mod pipeline;
pub mod progress;
pub mod pyramids;
pub mod quadruples;
pub mod record;
pub mod stages;
pub mod store;
pub mod value_bound;

pub use quadruples::{quadruples, Shard};
pub use record::{P3Record, PatternOutcome, PatternRecord, QuadrupleRecord, RegionRecord, Signs};
