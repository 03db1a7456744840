//! `certify-grasp check PROOF [--object OBJECT]`: verify a proof file independently of the
//! planner. Prints `VERIFIED` and the claims (exit 0), or `REJECTED` and the first failure
//! (exit 1). A proof that is truncated, not JSON or of an unknown version is REJECTED; only
//! a file that cannot be read at all (missing, unreadable) is an error (exit 2).

use super::{CliResult, Outcome};
use crate::check::{check_file, CheckError};
use clap::Args;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The proof file.
    pub input: PathBuf,
    /// Read this object file instead of the one the proof names (its hash is still checked).
    #[arg(long)]
    pub object: Option<PathBuf>,
    /// Print the time the check took (to stderr).
    #[arg(long)]
    pub timing: bool,
}

pub fn run(args: CheckArgs) -> CliResult {
    let start = Instant::now();
    let result = check_file(&args.input, args.object.as_deref());
    if args.timing {
        eprintln!("checked in {:.3} s", start.elapsed().as_secs_f64());
    }
    match result {
        Ok(claims) => {
            println!("VERIFIED");
            for claim in claims {
                println!("{claim}");
            }
            Ok(Outcome::Success)
        }
        Err(CheckError::Rejected(failure)) => {
            println!("REJECTED");
            println!("{failure}");
            Ok(Outcome::Refuted)
        }
        Err(unreadable) => Err(unreadable.into()),
    }
}
