//! `certify-grasp merge`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: MergeArgs) -> CliResult {
    Err(not_yet("merge"))
}
