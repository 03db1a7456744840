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
pub mod repair;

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
    /// Repair a mesh exactly: weld, drop zero-area and repeated polygons, split
    /// T-junctions, orient; writes an OFF file and a report of every change.
    Repair(repair::RepairArgs),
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
        Command::Repair(args) => repair::run(args),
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
/// clap's text drops ANSI escape sequences from the values it quotes, so each argument is
/// looked for both as given and without them; if a line break of an argument is still in
/// the text after that, clap's message is replaced by one that names the argument escaped.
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
        let value = arg
            .split_once('=')
            .map(|(_, v)| v)
            .filter(|v| !v.is_empty());
        // `--opt=value` is quoted as its value.
        for form in std::iter::once(arg.as_str()).chain(value) {
            // Shown as given, its escape sequences escaped, where clap quotes it.
            let shown = crate::io::printable(form);
            // (The stripped form only when it still holds a non-printing character: "a" of
            // "a\x1b[0m" is in the text elsewhere, and cannot forge anything.)
            for quoted in [form.to_string(), strip_ansi(form)] {
                if quoted.chars().any(crate::io::non_printing) && quoted != shown {
                    text = text.replace(&quoted, &shown);
                }
            }
        }
    }
    let forged = raw.iter().any(|arg| {
        arg.split('\n').skip(1).any(|piece| {
            let piece = strip_ansi(piece);
            !piece.is_empty() && text.contains(&format!("\n{piece}"))
        })
    });
    if forged {
        let list: Vec<String> = raw
            .iter()
            .map(|a| format!("'{}'", crate::io::printable(a)))
            .collect();
        text = format!(
            "error: the arguments were refused ({}); among them {}\n",
            error.kind(),
            list.join(", ")
        );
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

/// `text` without its ANSI escape sequences (CSI `ESC [ ... final`, OSC `ESC ] ... BEL` or
/// `ESC ] ... ESC \\`, and two-character `ESC x`), as clap's plain text shows a value.
fn strip_ansi(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '\x1b' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('[') => {
                for c in chars.by_ref() {
                    if ('\x40'..='\x7e').contains(&c) {
                        break;
                    }
                }
            }
            Some(']') => {
                while let Some(c) = chars.next() {
                    if c == '\x07' {
                        break;
                    }
                    if c == '\x1b' && chars.peek() == Some(&'\\') {
                        chars.next();
                        break;
                    }
                }
            }
            _ => {}
        }
    }
    out
}

/// The error of a subcommand that a later change implements.
pub fn not_yet(what: &str) -> CliError {
    format!("`{what}` is not implemented in this build").into()
}

#[cfg(test)]
mod tests {
    use super::strip_ansi;

    #[test]
    fn ansi_sequences_are_stripped_as_clap_shows_values() {
        assert_eq!(
            strip_ansi("evil\nmu = 2\x1b[31m\u{202e}"),
            "evil\nmu = 2\u{202e}"
        );
        assert_eq!(
            strip_ansi("a\x1b]0;title\x07b\x1b]8;;x\x1b\\c\x1bMd"),
            "abcd"
        );
        assert_eq!(strip_ansi("plain"), "plain");
        assert_eq!(strip_ansi("\x1b[1;2"), "");
    }
}
