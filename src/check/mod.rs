//! The independent checker, the trusted kernel. It imports only `crate::num` and
//! `crate::proof` (a test enforces this) and never calls the planner or an LP.
