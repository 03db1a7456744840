//! Compares a `plan --float` run with an exact `plan` run of the same object, pattern by
//! pattern (`float::compare`): each float region's 256 box vertices are decided exactly
//! (a focus point in the exact P_s or not), and regions the exact planner has and the float
//! planner misses (or the other way round) are counted.
//!
//! ```sh
//! certify-grasp plan OBJECT --mu 1/4 --out exact-dir
//! certify-grasp plan OBJECT --mu 1/4 --float --out float-dir
//! cargo run --release --example float_vs_exact -- OBJECT exact-dir float-dir
//! ```
//!
//! Prints one line per pattern that is not "both empty", then the counts.

use certify_grasp::float::compare::{compare_records, Difference};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::plan::store::{read_manifest, read_records};
use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args_os().skip(1).map(PathBuf::from).collect();
    let [object_path, exact_dir, float_dir] = args.as_slice() else {
        eprintln!("usage: float_vs_exact OBJECT EXACT_DIR FLOAT_DIR");
        return ExitCode::from(2);
    };
    match run(object_path, exact_dir, float_dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
    }
}

#[derive(Default)]
struct Counts {
    agree: usize,
    wrong: usize,
    wrong_vertices: usize,
    wrong_without_exact: usize,
    missing: usize,
    extra: usize,
    both_empty: usize,
}

fn run(
    object_path: &std::path::Path,
    exact_dir: &std::path::Path,
    float_dir: &std::path::Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let object = load_object(object_path)?;
    let manifest = read_manifest(exact_dir)?;
    let float_manifest = read_manifest(float_dir)?;
    if manifest.mu != float_manifest.mu || manifest.cone != float_manifest.cone {
        return Err("the two runs differ in mu or cone".into());
    }
    let exact = read_records(exact_dir, &manifest)?;
    let float = read_records(float_dir, &float_manifest)?;
    let mut counts = Counts::default();
    for (index, e) in &exact {
        let Some(f) = float.get(index) else {
            continue;
        };
        for comparison in compare_records(&object, e, f, &manifest.mu, manifest.cone)? {
            match &comparison.difference {
                Difference::Agree { .. } => counts.agree += 1,
                Difference::Wrong {
                    bad,
                    exact_has_region,
                    ..
                } => {
                    counts.wrong += 1;
                    counts.wrong_vertices += bad;
                    if !exact_has_region {
                        counts.wrong_without_exact += 1;
                    }
                }
                Difference::Missing { .. } => counts.missing += 1,
                Difference::Extra => counts.extra += 1,
                Difference::BothEmpty => counts.both_empty += 1,
            }
            if comparison.difference != Difference::BothEmpty {
                println!("quadruple {index}: {comparison}");
            }
        }
    }
    println!(
        "{}: mu = {}, m = {}: {} agree, {} wrong ({} box vertices without equilibrium; {} where \
         the exact planner has no region), {} missing, {} extra, {} both empty",
        object_path.display(),
        manifest.mu,
        manifest.cone,
        counts.agree,
        counts.wrong,
        counts.wrong_vertices,
        counts.wrong_without_exact,
        counts.missing,
        counts.extra,
        counts.both_empty
    );
    Ok(())
}
