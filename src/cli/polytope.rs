//! `certify-grasp polytope OBJECT --faces 0,1,2,3 --signs ++-+ --mu 1/2 --cone 4 [-o P.ine]`:
//! the concurrent-grasp polytope P_s in R^11 as a cdd H-representation.

use super::{CliError, CliResult, Outcome};
use crate::grasp::concurrent::{check_faces, concurrent_grasp_polytope, parse_signs};
use crate::grasp::faces::load_object;
use crate::grasp::friction::{inscribed_pyramid, FrictionError};
use crate::num::Q;
use crate::polytope::cdd;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct PolytopeArgs {
    /// The object (.off, .obj, .ply or .stl).
    pub input: PathBuf,
    /// Four distinct face indices, comma-separated (as listed by `faces`).
    #[arg(long)]
    pub faces: String,
    /// Sign pattern: `+` puts the focus point in finger i's internal cone, `-` external.
    #[arg(long, default_value = "++++", allow_hyphen_values = true)]
    pub signs: String,
    /// Friction coefficient (exact: integer, p/q or decimal).
    #[arg(long, default_value = "1/2", allow_hyphen_values = true)]
    pub mu: String,
    /// Sides of each friction pyramid (3 to 64).
    #[arg(long, default_value_t = 4)]
    pub cone: usize,
    /// Output file (default: standard output).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

pub fn run(args: PolytopeArgs) -> CliResult {
    let faces = parse_faces(&args.faces)?;
    let signs = parse_signs(&args.signs)?;
    let mu = Q::parse(&args.mu).map_err(|e| format!("--mu: {e}"))?;
    if !mu.is_positive() {
        return Err(FrictionError::NonPositiveMu(mu).into());
    }
    crate::grasp::check_mu_digits(&mu).map_err(|e| format!("--mu: {e}"))?;
    crate::grasp::check_sides(args.cone)?;
    let object = load_object(&args.input)?;
    check_faces(&object, &faces)?;
    let mut pyramids = Vec::with_capacity(4);
    for &f in &faces {
        let pyramid = inscribed_pyramid(&object.faces[f], &mu, args.cone)
            .map_err(|e| format!("face {f}: {e}"))?;
        pyramids.push(pyramid);
    }
    let polytope = concurrent_grasp_polytope(&object, &faces, &signs, &pyramids)?;
    let comment = format!(
        "certify-grasp polytope {}: faces {}, signs {}, mu {mu}, m {}\n\
         variables a1 b1 a2 b2 a3 b3 a4 b4 x0 y0 z0",
        crate::io::shown(&args.input),
        crate::io::printable(&args.faces),
        crate::io::printable(&args.signs),
        args.cone
    );
    let mut text: String = comment.lines().map(|l| format!("* {l}\n")).collect();
    text.push_str(&cdd::write_ine(&polytope, None));
    match args.output {
        Some(path) => {
            std::fs::write(&path, text)
                .map_err(|e| format!("cannot write {}: {e}", crate::io::shown(&path)))?;
            // The tuple method's count is at most this (rows that involve x0, y0, z0).
            let rows = polytope.inequalities.len();
            let tuples = crate::polytope::projection::tuple_elimination::tuples_examined(rows, 3);
            let method = if tuples > crate::polytope::projection::tuple_elimination::TUPLE_LIMIT {
                " --method fm"
            } else {
                ""
            };
            let command = crate::plan::interrupt::shell_words([
                "project".to_string(),
                path.to_string_lossy().into_owned(),
            ]);
            eprintln!(
                "wrote P_s in R^11 ({rows} inequalities, {} equalities) to {}; its projection \
                 onto the grasp space: certify-grasp {command} --eliminate 9,10,11{method}",
                polytope.equalities.len(),
                crate::io::shown(&path)
            );
        }
        None => print!("{text}"),
    }
    Ok(Outcome::Success)
}

/// Four comma-separated face indices.
fn parse_faces(text: &str) -> Result<[usize; 4], CliError> {
    let bad = || format!("bad --faces '{text}': expected four comma-separated face indices");
    let list: Vec<usize> = text
        .split(',')
        .map(|t| t.trim().parse::<usize>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    Ok(list.try_into().map_err(|_| bad())?)
}
