//! `certify-grasp merge`: combine the plan directories of shards (or of interrupted runs)
//! into the result one run would have given, byte for byte.

use super::{CliError, CliResult, Outcome};
use crate::plan::output::{finish, print_result, written_message, Coverage, ObjectFile};
use crate::plan::store::{merge_records, read_manifest};
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct MergeArgs {
    /// Plan directories written by `plan --out` (for example one per `--shard`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Write the merged records, proofs and result.json to this directory.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Keep only the best K regions.
    #[arg(long)]
    pub top: Option<usize>,
    /// Drop regions whose shortest side is below LEN, in object units.
    #[arg(long, value_name = "LEN")]
    pub min_side: Option<String>,
    /// Print the result as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: MergeArgs) -> CliResult {
    let selection = super::plan::selection(args.top, args.min_side.as_deref())?;
    if let Some(out) = &args.out {
        refuse_input_as_output(out, &args.dirs)?;
    }
    // The object the first directory's manifest names, read first: every directory's
    // records are decided again from it (`plan::audit`) before they are merged.
    let first = args
        .dirs
        .first()
        .ok_or_else(|| -> CliError { "no plan directory given".into() })?;
    let planned = read_manifest(first)?;
    let object_path = PathBuf::from(&planned.object);
    let (object, bytes) =
        crate::plan::stages::load_object_and_bytes(&object_path).map_err(|e| -> CliError {
            format!(
                "{e} (the object named by the manifest; run merge from the directory plan ran in)"
            )
            .into()
        })?;
    let sha = crate::plan::stages::sha256_hex(&bytes);
    if sha != planned.object_sha256 {
        return Err(format!(
            "{}: SHA-256 {sha} differs from the planned object's {}",
            crate::io::shown(&object_path),
            planned.object_sha256
        )
        .into());
    }
    if planned.faces != object.faces.len() {
        return Err(format!(
            "{}: the manifest says {} faces, the object has {}",
            crate::io::shown(&object_path),
            planned.faces,
            object.faces.len()
        )
        .into());
    }
    let (manifest, records) = merge_records(&args.dirs, &object)?;
    let file = ObjectFile {
        object: &object,
        path: &object_path,
        bytes: &bytes,
    };
    // A run above the filter's threshold has records of its candidates only: count the
    // rest again (the filter is deterministic in the manifest's settings).
    let mode = crate::plan::pyramids::PyramidMode::parse(&manifest.pyramids).unwrap_or_default();
    let kind = crate::plan::candidates::filter_kind_of(mode);
    let filtered =
        crate::plan::candidates::filtered_count(&object, &manifest.mu, manifest.cone, kind)
            .map_err(|e| -> CliError { e.to_string().into() })?;
    let coverage = Coverage {
        filtered,
        best_first: None,
    };
    let result = finish(
        &manifest,
        &records,
        &file,
        &selection,
        &coverage,
        args.out.as_deref(),
    )?;
    print_result(&result, args.json);
    if let Some(dir) = &args.out {
        eprintln!("{}", written_message(dir, &result));
    }
    Ok(Outcome::Success)
}

/// `--out` may not be one of the merged directories or inside one: writing there would
/// replace or mix with an input shard's records and proofs (compared as canonical paths, so
/// `s0`, `./s0` and a link to it are the same).
fn refuse_input_as_output(out: &Path, dirs: &[PathBuf]) -> Result<(), CliError> {
    // The nearest existing ancestor, canonical, with the rest of the path after it.
    let mut existing = out.to_path_buf();
    let mut rest = Vec::new();
    while std::fs::canonicalize(&existing).is_err() {
        match (existing.file_name(), existing.parent()) {
            (Some(name), Some(parent)) => {
                rest.push(name.to_os_string());
                existing = parent.to_path_buf();
            }
            _ => return Ok(()),
        }
        if existing.as_os_str().is_empty() {
            existing = PathBuf::from(".");
        }
    }
    let Ok(mut target) = std::fs::canonicalize(&existing) else {
        return Ok(());
    };
    target.extend(rest.iter().rev());
    match dirs
        .iter()
        .find(|d| std::fs::canonicalize(d).is_ok_and(|d| target.starts_with(d)))
    {
        Some(dir) => Err(format!(
            "--out {} is in the input directory {}: the merge would overwrite it; name a new directory",
            crate::io::shown(out),
            crate::io::shown(dir)
        )
        .into()),
        None => Ok(()),
    }
}
