//! `certify-grasp project`: exact projection of a cdd `.ine` H-polytope by eliminating
//! columns (numbered 1..d as in cdd), by Fourier-Motzkin or by tuple elimination.
//!
//! The output is a valid, minimal, canonical `.ine` (stdout unless `-o`), byte for byte
//! deterministic. Bad input exits with code 2 and a message naming the line or argument.

use super::{CliResult, Outcome};
use crate::polytope::cdd::{read_ine, write_ine};
use crate::polytope::projection::{project, Method};
use crate::polytope::HPolytope;
use clap::{Args, ValueEnum};
use std::path::{Path, PathBuf};

/// The projection method as named on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MethodArg {
    /// Fourier-Motzkin, one variable at a time, redundancy removal after each step.
    Fm,
    /// The paper's (k+1)-tuple Gaussian elimination, then redundancy removal.
    Tuple,
    /// The paper's contour tracking (bounded input, full-dimensional projection).
    Contour,
}

impl From<MethodArg> for Method {
    fn from(m: MethodArg) -> Method {
        match m {
            MethodArg::Fm => Method::FourierMotzkin,
            MethodArg::Tuple => Method::Tuple,
            MethodArg::Contour => Method::Contour,
        }
    }
}

#[derive(Args, Debug)]
pub struct ProjectArgs {
    /// Input H-representation (cdd .ine).
    pub input: PathBuf,
    /// Columns to eliminate, 1-based and comma-separated (e.g. `9,10,11`).
    #[arg(long, value_name = "COLS")]
    pub eliminate: String,
    /// Projection method.
    #[arg(long, value_enum, default_value_t = MethodArg::Tuple)]
    pub method: MethodArg,
    /// Write the projection here instead of stdout.
    #[arg(short, long, value_name = "OUT.ine")]
    pub output: Option<PathBuf>,
    /// Print counters (rows in, tuples checked, candidates, final facets, time) to stderr.
    #[arg(long)]
    pub stats: bool,
}

/// Reads and parses an `.ine` file; errors name the file and line.
pub fn read_polytope(path: &Path) -> Result<HPolytope, String> {
    let text = crate::io::read_text(path, crate::io::INE_CAP).map_err(|e| e.to_string())?;
    let p = read_ine(&text).map_err(|e| format!("{}: {e}", crate::io::shown(path)))?;
    if p.dim == 0 {
        return Err(format!(
            "{}: the polytope has no variables (n = 1 column: d = 0)",
            crate::io::shown(path)
        ));
    }
    Ok(p)
}

/// Parses `--eliminate` (1-based, comma-separated) into 0-based columns of a `dim`-variable
/// polytope.
pub fn parse_columns(text: &str, dim: usize) -> Result<Vec<usize>, String> {
    let mut out: Vec<usize> = Vec::new();
    for token in text.split(',').map(str::trim) {
        let column: usize = token.parse().map_err(|_| {
            format!("--eliminate: `{token}` is not a column number (expected e.g. 9,10,11)")
        })?;
        if column == 0 || column > dim {
            return Err(format!(
                "--eliminate: column {column} does not exist (the polytope has {dim} variables, columns 1..{dim})"
            ));
        }
        if out.contains(&(column - 1)) {
            return Err(format!("--eliminate: column {column} is listed twice"));
        }
        out.push(column - 1);
    }
    Ok(out)
}

/// Writes `text` to `output`, or to stdout. Written to a file, `what` (a sentence: what
/// was written and the next command, `{path}` standing for the file) goes to stderr.
pub fn emit(text: &str, output: Option<&Path>, what: &str) -> Result<(), String> {
    match output {
        Some(path) => {
            std::fs::write(path, text)
                .map_err(|e| format!("{}: cannot write: {e}", crate::io::shown(path)))?;
            eprintln!("{}", what.replace("{path}", &crate::io::shown(path)));
            Ok(())
        }
        None => {
            use std::io::Write;
            std::io::stdout()
                .write_all(text.as_bytes())
                .map_err(|e| format!("cannot write to stdout: {e}"))
        }
    }
}

pub fn run(args: ProjectArgs) -> CliResult {
    let p = read_polytope(&args.input)?;
    let eliminate = parse_columns(&args.eliminate, p.dim)?;
    let method = Method::from(args.method);
    let projection = project(&p, &eliminate, method)
        .map_err(|e| format!("{}: {e}", crate::io::shown(&args.input)))?;
    let done = &projection.polytope;
    let what = if done.dim == 0 {
        let answer = if done.inequalities.is_empty() {
            "non-empty: the input has a point"
        } else {
            "empty: the input has no point"
        };
        format!("wrote the projection onto no variables ({answer}) to {{path}}")
    } else {
        format!(
            "wrote the projection onto {} variables ({} facets, {} equalities) to {{path}} \
             (a minimal, canonical cdd .ine, as lrslib and cddlib read it)",
            done.dim,
            done.inequalities.len(),
            done.equalities.len()
        )
    };
    emit(&write_ine(done, None), args.output.as_deref(), &what)?;
    if args.stats {
        let s = &projection.stats;
        eprintln!(
            "method {}: rows in {}, tuples checked {}, candidates {}, final facets {}, equalities {}, time {:.3} s",
            method.name(),
            s.rows_in,
            s.tuples_checked,
            s.candidates,
            s.final_facets,
            s.final_equalities,
            s.seconds
        );
    }
    Ok(Outcome::Success)
}
