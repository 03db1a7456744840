//! Shared fixtures for benchmarks (also included by tests).

pub mod tetra;
