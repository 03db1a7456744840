//! `certify-grasp plan`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct PlanArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: PlanArgs) -> CliResult {
    Err(not_yet("plan"))
}
