//! `certify-grasp oracle`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct OracleArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: OracleArgs) -> CliResult {
    Err(not_yet("oracle"))
}
