//! `certify-grasp project`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct ProjectArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: ProjectArgs) -> CliResult {
    Err(not_yet("project"))
}
