//! `certify-grasp render`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: RenderArgs) -> CliResult {
    Err(not_yet("render"))
}
