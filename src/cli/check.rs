//! `certify-grasp check`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: CheckArgs) -> CliResult {
    Err(not_yet("check"))
}
