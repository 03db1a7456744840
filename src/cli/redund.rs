//! `certify-grasp redund`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct RedundArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: RedundArgs) -> CliResult {
    Err(not_yet("redund"))
}
