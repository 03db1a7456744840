//! The float implementations, kept to be compared with the exact code and never used for a
//! decision, a result or a proof: the float LP (good_lp + minilp, also the source of the
//! region LP's starting-basis hint), the interior-point hint of the exact facet test, the
//! float force-closure test, the float planner and its
//! run over a quadruple, and the comparison of float regions with exact ones.
//!
//! Outside this folder `f64` appears only where `tests/float_confinement.rs` allows it: as
//! a hint (the region LP's starting basis, the rational circle point of a pyramid edge),
//! for display and timing, and in the exact conversion of binary mesh numbers.

pub mod compare;
pub mod force_closure;
pub mod interior;
pub mod lp;
pub mod pipeline;
pub mod plan;
pub mod quality;
