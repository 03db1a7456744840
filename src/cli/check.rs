//! `certify-grasp check PROOF [--object OBJECT]`: verify a proof file independently of the
//! planner. Prints `VERIFIED` and the whole claim (exit 0), or `REJECTED` and the first
//! failure, prefixed by the proof file (exit 1). A file that cannot be read, or is not a
//! proof this checker reads (not UTF-8, not complete JSON, another format or version, a
//! body that does not fit the format), is an error naming the file (exit 2).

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
        Ok(report) => {
            println!("VERIFIED");
            // The report quotes the proof (the object's path, its format, the claims):
            // each line is printed escaped, so that none forges another.
            for line in report.lines {
                println!("{}", crate::io::printable(&line));
            }
            Ok(Outcome::Success)
        }
        Err(CheckError::Rejected(failure)) => {
            println!("REJECTED");
            println!(
                "{}: {}",
                crate::io::shown(&args.input),
                crate::io::printable(&failure.to_string())
            );
            Ok(Outcome::Refuted)
        }
        Err(unreadable) => Err(unreadable.into()),
    }
}
