//! `certify-grasp repair IN -o OUT.off [--json] [--hull]`: exact mesh repair by listed
//! transformations only (`grasp::mesh::repair`), the result checked as `plan` reads it (a
//! closed, oriented, embedded surface), written as an exact OFF with the report of every
//! change beside it (`OUT.repair.json`) and on stdout. With `--hull`, the mesh repaired is
//! the exact convex hull of all the input's vertices (`grasp::mesh::hull`).

use super::{CliError, CliResult, Outcome};
use crate::grasp::faces::build_object;
use crate::grasp::mesh::hull::{convex_hull, HullError};
use crate::grasp::mesh::repair::{repair, to_off, RepairReport};
use crate::grasp::mesh::{
    check_coordinate_digits, parse_mesh, read_mesh_bytes, Format, Origin, RawMesh,
};
use crate::plan::interrupt::shell_words;
use clap::Args;
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct RepairArgs {
    /// The mesh to repair (.off, .obj, .ply or .stl).
    pub input: PathBuf,
    /// Where to write the repaired mesh (an exact OFF file; the report goes beside it as
    /// OUT.repair.json).
    #[arg(short, long, value_name = "OUT.off")]
    pub output: PathBuf,
    /// Print the report as JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the exact convex hull of all the input's vertices instead (one solid from a
    /// convex decomposition's pieces, or from any mesh: the object becomes its hull).
    #[arg(long)]
    pub hull: bool,
}

/// The report file: both files bound by their hashes, and what changed.
#[derive(Serialize)]
struct ReportFile<'a> {
    format: &'static str,
    input: String,
    input_sha256: String,
    output: String,
    output_sha256: String,
    /// Present with `--hull`: OUT is the convex hull of the input's vertices.
    #[serde(skip_serializing_if = "Option::is_none")]
    hull: Option<HullReport>,
    changes: &'a RepairReport,
}

/// What `--hull` did: the input's vertices and polygons, the hull's triangles (before the
/// repair's own steps, which merge nothing and drop the vertices inside).
#[derive(Serialize, Clone, Debug)]
pub struct HullReport {
    pub input_vertices: usize,
    pub input_polygons: usize,
    pub hull_triangles: usize,
}

/// Where the report of a repair to `output` goes: `OUT.repair.json` beside it.
pub fn report_path(output: &Path) -> PathBuf {
    output.with_extension("repair.json")
}

pub fn run(args: RepairArgs) -> CliResult {
    let (report, hull, json) = repair_file_with(&args.input, &args.output, args.hull)?;
    if args.json {
        print!(
            "{}",
            crate::io::printable_json(&String::from_utf8_lossy(&json))
        );
    } else {
        if let Some(h) = &hull {
            println!(
                "convex hull of the input's {} vertices (its {} polygons set aside): {} triangles, \
                 repaired as follows",
                h.input_vertices, h.input_polygons, h.hull_triangles
            );
        }
        for line in report.lines() {
            println!("{}", crate::io::printable(&line));
        }
    }
    eprintln!(
        "wrote {} and its report {}; plan it: certify-grasp {}",
        crate::io::shown(&args.output),
        crate::io::shown(&report_path(&args.output)),
        shell_words([
            "plan".to_string(),
            args.output.to_string_lossy().into_owned()
        ])
    );
    Ok(Outcome::Success)
}

/// Repairs `input` into `output` and writes the report beside it; returns the changes and
/// the report file's bytes (the entry point of library callers: Python `repair`).
pub fn repair_file(input: &Path, output: &Path) -> Result<(RepairReport, Vec<u8>), CliError> {
    repair_file_with(input, output, false).map(|(report, _, json)| (report, json))
}

/// [`repair_file`], of the input's convex hull when `hull` (then also what the hull
/// replaced).
pub fn repair_file_with(
    input: &Path,
    output: &Path,
    hull: bool,
) -> Result<(RepairReport, Option<HullReport>, Vec<u8>), CliError> {
    let args = RepairArgs {
        input: input.to_path_buf(),
        output: output.to_path_buf(),
        json: false,
        hull,
    };
    check_output(&args)?;
    let format = Format::of_path(&args.input)?;
    let bytes = read_mesh_bytes(&args.input)?;
    let raw = parse_mesh(format, &bytes).map_err(|e| e.in_file(&args.input))?;
    check_coordinate_digits(&raw.vertices).map_err(|e| e.in_file(&args.input))?;
    let (raw, hull) = if args.hull {
        let (raw, report) = hull_mesh(raw)
            .map_err(|e| format!("{}: --hull: {e}", crate::io::shown(&args.input)))?;
        (raw, Some(report))
    } else {
        (raw, None)
    };
    let repaired = repair(raw).map_err(|e| e.in_file(&args.input))?;
    // The result must be what plan reads: checked by the same reader, embeddedness included.
    build_object(repaired.mesh.clone()).map_err(|e| -> CliError {
        format!(
            "{}: cannot be repaired by welding, dropping zero-area and repeated polygons, \
             splitting edges at T-junctions and orienting: after those, {} (faces and \
             vertices numbered as in the input)",
            crate::io::shown(&args.input),
            repaired.in_input_numbering(e)
        )
        .into()
    })?;
    let (mesh, report) = (repaired.mesh, repaired.report);
    let input_sha256 = crate::plan::stages::sha256_hex(&bytes);
    let comment = vec![
        format!(
            "repaired by certify-grasp from {} (SHA-256 {input_sha256})",
            crate::io::printable(&args.input.to_string_lossy())
        ),
        match &hull {
            Some(h) => format!(
                "the exact convex hull of the input's {} vertices (every one inside or on it); no vertex moved",
                h.input_vertices
            ),
            None => "no vertex moved: welded, zero-area and repeated polygons dropped, T-junctions split, oriented".to_string(),
        },
    ];
    let text = to_off(&mesh, &comment);
    let file = ReportFile {
        format: "certify-grasp-repair",
        input: args.input.to_string_lossy().into_owned(),
        input_sha256,
        output: args.output.to_string_lossy().into_owned(),
        output_sha256: crate::plan::stages::sha256_hex(text.as_bytes()),
        hull: hull.clone(),
        changes: &report,
    };
    let json = crate::plan::store::to_json_bytes(&file);
    write_both(
        &args.output,
        text.as_bytes(),
        &report_path(&args.output),
        &json,
    )?;
    Ok((report, hull, json))
}

/// The mesh of the convex hull of `raw`'s vertices (all of them, used by a polygon or not)
/// and what it replaced.
fn hull_mesh(raw: RawMesh) -> Result<(RawMesh, HullReport), HullError> {
    let triangles = convex_hull(&raw.vertices)?;
    let report = HullReport {
        input_vertices: raw.vertices.len(),
        input_polygons: raw.polygons.len(),
        hull_triangles: triangles.len(),
    };
    let mesh = RawMesh {
        origins: vec![Origin::Memory; triangles.len()],
        polygons: triangles.into_iter().map(|t| t.to_vec()).collect(),
        vertices: raw.vertices,
    };
    Ok((mesh, report))
}

/// `-o` must name an OFF file (what is written), other than the input.
fn check_output(args: &RepairArgs) -> Result<(), CliError> {
    let is_off = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("off"));
    if !is_off {
        return Err(format!(
            "-o {}: the repaired mesh is written as OFF: name a file ending in .off",
            crate::io::shown(&args.output)
        )
        .into());
    }
    let same = std::fs::canonicalize(&args.input)
        .ok()
        .zip(std::fs::canonicalize(&args.output).ok())
        .is_some_and(|(a, b)| a == b);
    if same {
        return Err(format!(
            "-o {} is the input: name another file (the input stays as it is)",
            crate::io::shown(&args.output)
        )
        .into());
    }
    Ok(())
}

/// Writes both files or neither: each to a temporary file beside it, then both renamed.
fn write_both(a: &Path, a_bytes: &[u8], b: &Path, b_bytes: &[u8]) -> Result<(), CliError> {
    let temporary = |p: &Path| {
        let mut name = p.file_name().unwrap_or_default().to_os_string();
        name.push(".tmp");
        p.with_file_name(name)
    };
    let (ta, tb) = (temporary(a), temporary(b));
    let fail = |path: &Path, e: std::io::Error| -> CliError {
        let _ = std::fs::remove_file(&ta);
        let _ = std::fs::remove_file(&tb);
        format!("{}: cannot write: {e}", crate::io::shown(path)).into()
    };
    std::fs::write(&ta, a_bytes).map_err(|e| fail(a, e))?;
    std::fs::write(&tb, b_bytes).map_err(|e| fail(b, e))?;
    std::fs::rename(&tb, b).map_err(|e| fail(b, e))?;
    std::fs::rename(&ta, a).map_err(|e| {
        let _ = std::fs::remove_file(b);
        fail(a, e)
    })?;
    Ok(())
}
