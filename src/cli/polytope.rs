//! `certify-grasp polytope`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct PolytopeArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: PolytopeArgs) -> CliResult {
    Err(not_yet("polytope"))
}
