//! `certify-grasp redund`: exact redundancy removal of a cdd `.ine` H-polytope.
//!
//! Kept rows stay in input order; equalities (given ones and implicit ones found) come first
//! as `linearity` rows. Every row's certificate is verified before the output is written.
//! An empty polytope is written as the single row `0 <= -1` (and said on stderr).

use super::project::{emit, read_polytope};
use super::{CliResult, Outcome};
use crate::polytope::cdd::write_ine;
use crate::polytope::projection::empty_polytope;
use crate::polytope::redundancy::{
    remove_redundancy, verify_redundancy_certificate, RedundancyOutcome,
};
use clap::Args;

#[derive(Args, Debug)]
pub struct RedundArgs {
    /// Input H-representation (cdd .ine).
    pub input: std::path::PathBuf,
    /// Write the result here instead of stdout.
    #[arg(short, long, value_name = "OUT.ine")]
    pub output: Option<std::path::PathBuf>,
}

pub fn run(args: RedundArgs) -> CliResult {
    let p = read_polytope(&args.input)?;
    let outcome =
        remove_redundancy(&p).map_err(|e| format!("{}: {e}", crate::io::shown(&args.input)))?;
    verify_redundancy_certificate(&p, &outcome).map_err(|e| {
        format!(
            "{}: certificate check failed: {e}",
            crate::io::shown(&args.input)
        )
    })?;
    let minimal = match &outcome {
        RedundancyOutcome::Empty { .. } => {
            eprintln!("{}: the polytope is empty", crate::io::shown(&args.input));
            empty_polytope(p.dim)
        }
        RedundancyOutcome::NonEmpty(r) => r.minimal.clone(),
    };
    emit(
        &write_ine(&minimal, None),
        args.output.as_deref(),
        &format!(
            "wrote the minimal H-representation ({} of {} inequalities, {} equalities) to {{path}}",
            minimal.inequalities.len(),
            p.inequalities.len(),
            minimal.equalities.len()
        ),
    )?;
    Ok(Outcome::Success)
}
