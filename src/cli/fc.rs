//! `certify-grasp fc`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct FcArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: FcArgs) -> CliResult {
    Err(not_yet("fc"))
}
