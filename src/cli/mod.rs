//! The command-line interface: one file per subcommand, each with its clap `Args` and a
//! `run` that returns an [`Outcome`] or an error (exit code 2).

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub mod check;
pub mod faces;
pub mod fc;
pub mod merge;
pub mod oracle;
pub mod oracle_regions;
pub mod plan;
pub mod polytope;
pub mod project;
pub mod redund;
pub mod render;

/// What a successful run concluded: exit code 0 or 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Certified, verified, or simply done: exit 0.
    Success,
    /// Refuted, rejected, or a disagreement found: exit 1.
    Refuted,
    /// Stopped by a signal (`plan` on SIGINT or SIGTERM): exit 128 + the signal's number
    /// (130, 143), as a shell reports a process the signal ended.
    Interrupted(i32),
}

/// Any failure to do the job (bad input, unreadable file): exit 2.
pub type CliError = Box<dyn std::error::Error>;

pub type CliResult = Result<Outcome, CliError>;

#[derive(Parser, Debug)]
#[command(
    name = "certify-grasp",
    version,
    about = "Exact, certified four-finger equilibrium and force-closure grasps of polyhedra",
    long_about = "Computes and proves stable four-finger grasps of polyhedral objects in exact \
                  rational arithmetic (Ponce, Sullivan, Sudsang, Boissonnat, Merlet, IJRR 1997).\n\n\
                  Exit codes: 0 ok / certified / verified, 1 refuted / rejected / disagreement, \
                  2 bad input or error, 130 / 143 plan stopped by SIGINT / SIGTERM."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Project an H-polytope (cdd .ine) by eliminating variables.
    Project(project::ProjectArgs),
    /// Remove redundant rows of an H-polytope (cdd .ine), exactly.
    Redund(redund::RedundArgs),
    /// Export a concurrent-grasp polytope P_s in R^11 as cdd .ine.
    Polytope(polytope::PolytopeArgs),
    /// List an object's faces, normals, convexity and centre of mass.
    Faces(faces::FacesArgs),
    /// Exact force-closure verdict for a grasp given as a contact file.
    Fc(fc::FcArgs),
    /// Decide exactly the grasps (or regions) a float tool made claims about.
    Oracle(oracle::OracleArgs),
    /// Plan certified grasps: all face quadruples, projection, maximal regions, ranking.
    Plan(plan::PlanArgs),
    /// Merge the outputs of sharded plan runs into the result of one run.
    Merge(merge::MergeArgs),
    /// Draw a planned region: object, contact rectangles, forces, focus point.
    Render(render::RenderArgs),
    /// Verify a proof file independently of the planner.
    Check(check::CheckArgs),
}

/// Parses the arguments, runs the subcommand, and maps the result to an exit code.
pub fn run() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(error) => return refused_arguments(&error),
    };
    let result = match cli.command {
        Command::Project(args) => project::run(args),
        Command::Redund(args) => redund::run(args),
        Command::Polytope(args) => polytope::run(args),
        Command::Faces(args) => faces::run(args),
        Command::Fc(args) => fc::run(args),
        Command::Oracle(args) => oracle::run(args),
        Command::Plan(args) => plan::run(args),
        Command::Merge(args) => merge::run(args),
        Command::Render(args) => render::run(args),
        Command::Check(args) => check::run(args),
    };
    match result {
        Ok(Outcome::Success) => ExitCode::from(0),
        Ok(Outcome::Refuted) => ExitCode::from(1),
        Ok(Outcome::Interrupted(signal)) => {
            ExitCode::from(u8::try_from(128 + signal.clamp(0, 127)).unwrap_or(255))
        }
        Err(error) => {
            // Error messages are one line: everything in them that a user or a file gave is
            // escaped, the line breaks included, so none can forge a line or send an escape.
            eprintln!("error: {}", crate::io::printable(&error.to_string()));
            ExitCode::from(2)
        }
    }
}

/// What clap says about arguments it refuses (or `--help`, `--version`), with every
/// argument that holds a non-printing character shown escaped where clap quotes it, and any
/// other non-printing character escaped line by line. Exit code 2 for an error, 0 for help.
fn refused_arguments(error: &clap::Error) -> ExitCode {
    let mut text = error.render().to_string();
    let mut raw: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .filter(|a| a.chars().any(crate::io::non_printing))
        .collect();
    // Longest first, so that an argument holding another is replaced whole.
    raw.sort_by_key(|a| std::cmp::Reverse(a.len()));
    for arg in &raw {
        text = text.replace(arg.as_str(), &crate::io::printable(arg));
        // `--opt=value` is quoted as its value.
        if let Some((_, value)) = arg.split_once('=') {
            if !value.is_empty() {
                text = text.replace(value, &crate::io::printable(value));
            }
        }
    }
    let text = crate::io::printable_lines(&text);
    if error.use_stderr() {
        eprint!("{text}");
        ExitCode::from(2)
    } else {
        print!("{text}");
        ExitCode::from(0)
    }
}

/// The error of a subcommand that a later change implements.
pub fn not_yet(what: &str) -> CliError {
    format!("`{what}` is not implemented in this build").into()
}
