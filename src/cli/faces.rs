//! `certify-grasp faces`.

use super::{not_yet, CliResult};
use clap::Args;

#[derive(Args, Debug)]
pub struct FacesArgs {
    /// Input file.
    pub input: std::path::PathBuf,
}

pub fn run(_args: FacesArgs) -> CliResult {
    Err(not_yet("faces"))
}
