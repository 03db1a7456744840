//! The end of a plan (or a merge): rank the records, write one proof file per region with
//! the proof writer (per-vertex equilibrium certificates, checked), write `result.json`,
//! and the readable table. The same records give the same bytes.

use super::pyramids::{rebuild, PyramidsUsed};
use super::record::{signs_text, P3Record, QuadrupleRecord};
use super::store::{self, Manifest, StoreError};
use crate::grasp::tilt::least_balancing_mu;
use crate::grasp::Object;
use crate::num::Q;
use crate::proof::writer::{region_proof, write_proof, RegionInput};
use crate::proof::Proof;
use crate::regions::ranking::{rank, why_empty, PlanResult, RankedRegion, Selection};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Component, Path, PathBuf};

/// The object as the proofs refer to it.
pub struct ObjectFile<'a> {
    pub object: &'a Object,
    /// The path as given on the command line.
    pub path: &'a Path,
    pub bytes: &'a [u8],
}

/// What a run decided without records: quadruples the candidate filter rejected, and the
/// best-first search's skips.
#[derive(Clone, Debug, Default)]
pub struct Coverage {
    pub filtered: u64,
    pub best_first: Option<super::best_first::BestFirstSummary>,
}

/// Region proofs built in memory at once before they are written.
const PROOF_BATCH: usize = 64;

/// Ranks the records and, with `out`, writes the manifest, the records, one proof per
/// ranked region (`regions/region-0001.json`, ...) and `result.json`.
pub fn finish(
    manifest: &Manifest,
    records: &BTreeMap<u64, QuadrupleRecord>,
    object: &ObjectFile<'_>,
    selection: &Selection,
    coverage: &Coverage,
    out: Option<&Path>,
) -> Result<PlanResult, StoreError> {
    let mut result = rank(manifest, records, object.object, selection);
    result.summary.p3_filtered = coverage.filtered;
    if result.summary.regions == 0 {
        nearest_to_balance(&mut result.summary, records, object.object, manifest);
    }
    result.complete = records.len() as u64 + coverage.filtered == manifest.quadruples;
    result.best_first = coverage.best_first.clone();
    let Some(dir) = out else {
        return Ok(result);
    };
    store::prepare(dir, manifest)?;
    store::RecordWriter::open(dir, manifest)?.store_all(records)?;
    let regions_dir = dir.join("regions");
    store::create_dir(&regions_dir)?;
    let object_path = relative_to(object.path, &regions_dir);
    // Proofs are independent: build them in parallel, write them in rank order, a batch at
    // a time (a proof in memory, its rationals as big integers, is about 20 times its file:
    // all 3,099 of the 80-face icosphere at once took 1.5 GB).
    for batch in result.regions.chunks_mut(PROOF_BATCH) {
        let proofs: Vec<Result<crate::proof::RegionsProof, String>> = batch
            .par_iter()
            .map(|region| build_proof(manifest, region, object, &object_path))
            .collect();
        for (region, built) in batch.iter_mut().zip(proofs) {
            let name = format!("region-{:04}.json", region.rank);
            match built {
                Ok(proof) => {
                    let claim = proof.regions.first().map(|r| r.claim.clone());
                    let path = regions_dir.join(&name);
                    write_proof(&path, &Proof::Regions(Box::new(proof)))
                        .map_err(|error| StoreError::Io { path, error })?;
                    region.proof = Some(format!("regions/{name}"));
                    region.claim = claim;
                }
                // An exact region's box is certified by the planner: a box the proof
                // writer cannot certify is a record this program did not plan (a records
                // database is hostile input; `plan::audit` cannot decide that a box lies in
                // Q_s). Only the float planner's boxes may fail.
                Err(error) if !manifest.float => {
                    return Err(StoreError::Invalid {
                        path: store::records_path(dir),
                        message: format!(
                            "quadruple {}: signs {}: the region's box is not certified (the \
                             proof writer says: {error}); the record is not one this program \
                             planned",
                            region.quadruple,
                            signs_text(&region.signs)
                        ),
                    })
                }
                Err(error) => region.proof_error = Some(error),
            }
        }
    }
    let path = dir.join("result.json");
    store::write_atomic(&path, &store::to_json_bytes(&result))?;
    Ok(result)
}

/// Failing quadruples examined for [`nearest_to_balance`].
const NEAREST_SAMPLE: usize = 64;

/// The highest friction coefficient [`nearest_to_balance`] tries.
const NEAREST_UP_TO: i64 = 16;

/// For an answer without regions: among up to 64 quadruples that failed (evenly spread over
/// the records, or a fixed sample of all quadruples when the filter kept no records), the
/// one whose forces inside the cones balance at the smallest mu above the plan's, and that
/// mu (`grasp::tilt::least_balancing_mu`), so the message can say what would change it.
fn nearest_to_balance(
    summary: &mut crate::regions::ranking::Summary,
    records: &BTreeMap<u64, QuadrupleRecord>,
    object: &Object,
    manifest: &Manifest,
) {
    let failing: Vec<[usize; 4]> = records
        .values()
        .filter(|r| matches!(r.p3, P3Record::Fails { .. }))
        .map(|r| r.faces)
        .collect();
    let chosen: Vec<[usize; 4]> = if failing.is_empty() {
        crate::plan::candidates::sample_quadruples(object.faces.len(), NEAREST_SAMPLE)
    } else {
        let step = failing.len().div_ceil(NEAREST_SAMPLE).max(1);
        failing.into_iter().step_by(step).collect()
    };
    let up_to = Q::from_int(NEAREST_UP_TO);
    let mut best: Option<([usize; 4], Option<Q>)> = None;
    for faces in chosen {
        if faces.iter().any(|&f| f >= object.faces.len()) {
            continue;
        }
        let four: [&crate::grasp::Face; 4] = std::array::from_fn(|i| &object.faces[faces[i]]);
        let Ok(need) = least_balancing_mu(four, manifest.cone, &manifest.mu, &up_to) else {
            continue;
        };
        let better = match (&best, &need) {
            (None, _) => true,
            (Some((_, None)), Some(_)) => true,
            (Some((_, Some(old))), Some(new)) => new < old,
            _ => false,
        };
        if better {
            best = Some((faces, need));
        }
    }
    if let Some((faces, need)) = best {
        summary.nearest_faces = Some(faces);
        summary.nearest_mu = need;
    }
}

/// The end of a run stopped by `signal`: the records done so far ranked, and `result.json`
/// written with `complete: false` and `interrupted` naming the signal, without proofs (the
/// `--resume` run writes them). The records are already in the database.
pub fn finish_interrupted(
    manifest: &Manifest,
    records: &BTreeMap<u64, QuadrupleRecord>,
    object: &Object,
    selection: &Selection,
    out: Option<&Path>,
    signal: i32,
) -> Result<PlanResult, StoreError> {
    let mut result = rank(manifest, records, object, selection);
    result.complete = false;
    result.interrupted = Some(super::interrupt::signal_name(signal));
    if let Some(dir) = out {
        store::write_atomic(&dir.join("result.json"), &store::to_json_bytes(&result))?;
    }
    Ok(result)
}

/// Prints the result on stdout: the readable table, or with `json` the result's JSON.
/// What a finished run wrote to `dir`, and the command that checks its best proof: the
/// line `plan --out` and `merge --out` print (on stderr) after the result.
pub fn written_message(dir: &Path, result: &PlanResult) -> String {
    let result_path = crate::io::shown(&dir.join("result.json"));
    match result.regions.first() {
        None => format!("wrote the records and {result_path} (no region, so no proof)"),
        Some(best) => {
            let proof = dir
                .join("regions")
                .join(format!("region-{:04}.json", best.rank));
            format!(
                "wrote {} region proof{} to {} and the ranked result to {result_path}; \
                 check the best: certify-grasp check {}",
                result.regions.len(),
                if result.regions.len() == 1 { "" } else { "s" },
                crate::io::shown(&dir.join("regions")),
                crate::io::shown(&proof)
            )
        }
    }
}

pub fn print_result(result: &PlanResult, json: bool) {
    if json {
        println!(
            "{}",
            crate::io::printable_json(
                String::from_utf8_lossy(&store::to_json_bytes(result)).trim_end()
            )
        );
    } else {
        // The object's path is escaped where the table names it; every line is escaped
        // again, as a last guard (a proof error quotes the proof writer).
        print!("{}", crate::io::printable_lines(&table(result)));
    }
}

/// The proof of one ranked region, built and checked by the proof writer.
fn build_proof(
    manifest: &Manifest,
    region: &RankedRegion,
    object: &ObjectFile<'_>,
    object_path: &str,
) -> Result<crate::proof::RegionsProof, String> {
    let used = PyramidsUsed {
        mu: region.mu_used.clone(),
        tilt: region.tilt.clone(),
    };
    let pyramids = rebuild(
        object.object,
        &region.faces,
        &used,
        &manifest.mu,
        manifest.cone,
    )
    .map_err(|e| e.to_string())?
    .ok_or_else(|| "the region's pyramids cannot be rebuilt".to_string())?;
    let grasp_box = region
        .region
        .grasp_box()
        .ok_or_else(|| "the box does not have 8 coordinates".to_string())?;
    let bounds: [[Q; 4]; 4] = std::array::from_fn(|i| {
        [
            grasp_box.lower[2 * i].clone(),
            grasp_box.upper[2 * i].clone(),
            grasp_box.lower[2 * i + 1].clone(),
            grasp_box.upper[2 * i + 1].clone(),
        ]
    });
    let input = RegionInput {
        object: object.object,
        object_path,
        object_format: crate::proof::writer::object_format(object.path)
            .map_err(|e| e.to_string())?,
        object_bytes: object.bytes,
        mu: &manifest.mu,
        number: region.rank,
        faces: region.faces,
        signs: region.signs,
        pyramids: std::array::from_fn(|i| &pyramids[i]),
        bounds,
        quality: region.quality_proof.clone(),
    };
    region_proof(&input).map_err(|e| e.to_string())
}

/// `target` written relative to directory `base` (both made absolute first), with `/`
/// separators; the absolute path when no relative one exists.
pub fn relative_to(target: &Path, base: &Path) -> String {
    let absolute = |p: &Path| -> PathBuf {
        std::fs::canonicalize(p).unwrap_or_else(|_| {
            std::env::current_dir()
                .map(|d| d.join(p))
                .unwrap_or_else(|_| p.to_path_buf())
        })
    };
    let target = absolute(target);
    let base = absolute(base);
    let t: Vec<Component> = target.components().collect();
    let b: Vec<Component> = base.components().collect();
    let common = t.iter().zip(&b).take_while(|(x, y)| x == y).count();
    if common == 0 {
        return target.to_string_lossy().into_owned();
    }
    let mut parts: Vec<String> = vec!["..".to_string(); b.len() - common];
    parts.extend(
        t[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    parts.join("/")
}

/// The readable report: header, counts, the ranked table with approximate grasp points,
/// and, when there is no region, why.
pub fn table(result: &PlanResult) -> String {
    let m = &result.manifest;
    let s = &result.summary;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "plan of {}: {} faces, {} quadruples, mu = {}, m = {}, method {}, weights wu = {}, wv = {}{}",
        crate::io::printable(&m.object),
        m.faces,
        m.quadruples,
        m.mu,
        m.cone,
        m.method,
        m.wu,
        m.wv,
        if m.float { " (float planner)" } else { "" }
    );
    if let Some(signal) = &result.interrupted {
        let _ = writeln!(
            out,
            "interrupted by {signal}: no proofs written (resume to finish)"
        );
    }
    if let Some(b) = &result.best_first {
        let _ = writeln!(
            out,
            "best-first --top {}: {} quadruples planned, {} rejected by the candidate filter, {} \
             skipped by the bound{} (the regions are the first {} of a full run; the counts below \
             are of the planned quadruples)",
            b.top,
            b.planned,
            b.filtered,
            b.skipped_by_bound,
            match &b.next_bound {
                Some(bound) => format!(
                    " (their values are at most {}, below the value ranked {})",
                    bound.to_decimal(6),
                    b.top
                ),
                None => String::new(),
            },
            b.top
        );
    } else if !result.complete {
        let _ = writeln!(
            out,
            "partial: {} of {} quadruples have records (a shard, or an unfinished run)",
            s.quadruples, m.quadruples
        );
    }
    let _ = writeln!(
        out,
        "P3: {} hold, {} shrunk, {} tilted, {} both shrunk and tilted, {} fail; sign patterns: {} tested, {} empty polytopes, {} empty boxes, {} regions",
        s.p3_holds, s.p3_shrunk, s.p3_tilted, s.p3_both, s.p3_fails, s.patterns, s.empty_polytopes, s.empty_boxes, s.regions
    );
    if s.p3_filtered > 0 {
        let _ = writeln!(
            out,
            "candidate filter: {} quadruples fail P3 exactly (triple signs of the pyramid \
             edges) and were skipped without records",
            s.p3_filtered
        );
    }
    if s.p3_tilted > 0 {
        let _ = writeln!(
            out,
            "note: {} quadruples fail P3 with pyramids centred on the normals and were planned \
             with tilted sub-pyramids (the `tilt` lines give their axes); those lie inside the \
             cones of mu = {}",
            s.p3_tilted, m.mu
        );
    }
    if s.p3_shrunk > 0 {
        let _ = writeln!(
            out,
            "note: {} quadruples fail P3 at mu = {} and were planned with smaller pyramids \
             (column mu'); those lie inside the true cone, so their regions hold for mu = {}",
            s.p3_shrunk, m.mu, m.mu
        );
    }
    let mode = crate::plan::pyramids::PyramidMode::parse(&m.pyramids).unwrap_or_default();
    if let Some(why) = why_empty(s, &m.mu, mode) {
        let _ = writeln!(out, "{why}");
        return out;
    }
    if let Some(min_side) = &result.min_side {
        let _ = writeln!(
            out,
            "--min-side {}: {} regions dropped (shortest side below {} object units)",
            min_side,
            result.dropped_below_min_side,
            min_side.to_decimal(6)
        );
    }
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "sides in object units; value = wu u - wv v with u the shortest side and v the \
         distance of the contacts' centroid from the centre of mass (largest along the four \
         faces' normals and axes); pyramids: full (centred, of mu), shrunk (centred, of mu') \
         or tilted"
    );
    let _ = writeln!(
        out,
        "{:>4}  {:<15} {:<5} {:>10} {:>10} {:>10} {:>10} {:>6} {:>6}  {:<7} {:<10} proof",
        "rank",
        "faces",
        "signs",
        "value",
        "shortest",
        "longest",
        "v",
        "facets",
        "rows",
        "pyramid",
        "mu'"
    );
    for r in &result.regions {
        let faces = format!(
            "{} {} {} {}",
            r.faces[0], r.faces[1], r.faces[2], r.faces[3]
        );
        let proof = match (&r.proof, &r.proof_error) {
            (Some(p), _) => p.clone(),
            (None, Some(e)) => format!("NOT PROVED: {e}"),
            (None, None) => "-".to_string(),
        };
        let _ = writeln!(
            out,
            "{:>4}  {:<15} {:<5} {:>10} {:>10} {:>10} {:>10} {:>6} {:>6}  {:<7} {:<10} {}",
            r.rank,
            faces,
            signs_text(&r.signs),
            r.region.optimum.to_decimal(6),
            r.region.u.to_decimal(6),
            longest_side(r),
            r.region.v.to_decimal(6),
            r.region.facets,
            r.region.vertex_rows,
            r.pyramids,
            r.mu_used.to_short(),
            proof
        );
        let rectangles: Vec<String> = r
            .sides
            .chunks(2)
            .zip(&r.faces)
            .map(|(ab, face)| {
                format!(
                    "F{face} {}",
                    ab.iter().map(|s| short(s)).collect::<Vec<_>>().join(" x ")
                )
            })
            .collect();
        let _ = writeln!(out, "      rectangles: {}", rectangles.join(", "));
        if let Some(tilt) = &r.tilt {
            let axes: Vec<String> = tilt
                .axes
                .iter()
                .zip(&r.faces)
                .map(|(axis, face)| {
                    let c: Vec<String> = axis.0.iter().map(|q| q.to_decimal(4)).collect();
                    format!("F{face} ({})", c.join(", "))
                })
                .collect();
            let _ = writeln!(
                out,
                "      tilted pyramids, scale {}: axes {}",
                tilt.scale.to_decimal(4),
                axes.join(", ")
            );
        }
        let digits = contact_digits(&r.contacts);
        let points: Vec<String> = r
            .contacts
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let c: Vec<String> = p.0.iter().map(|q| q.to_decimal(digits)).collect();
                format!("x{} = ({})", i + 1, c.join(", "))
            })
            .collect();
        let _ = writeln!(out, "      grasp: {}", points.join("  "));
        if let Some(q) = &r.quality {
            let _ = writeln!(out, "      {}", quality_line(q));
        }
    }
    out
}

/// A region's quality as the table prints it.
fn quality_line(q: &crate::regions::ranking::RegionQualityRecord) -> String {
    match &q.error {
        Some(e) => format!("quality ({}): not computed: {e}", q.metric),
        None if q.lower_bound.is_zero() => format!(
            "quality ({}): epsilon {} at the grasp; no positive lower bound is proved over the \
             region",
            q.metric, q.representative_epsilon
        ),
        None => format!(
            "quality ({}): epsilon {} at the grasp, at least {} over the region",
            q.metric,
            q.representative_epsilon,
            q.lower_bound.to_decimal(6)
        ),
    }
}

/// The longest of a region's eight sides, as written in its `sides`.
/// Significant digits that show the contacts' coordinates to about 5 digits of their
/// spread: 5, plus the decimal digits of (largest coordinate / largest difference of a
/// coordinate between two contacts), so that an object far from the origin does not print
/// four equal points. At most 40.
fn contact_digits(contacts: &[crate::plan::record::Point]) -> usize {
    let coordinates = || contacts.iter().flat_map(|p| p.0.iter());
    let largest = coordinates().map(Q::abs).max().unwrap_or_else(Q::zero);
    let spread = (0..3)
        .flat_map(|k| {
            let axis = || contacts.iter().filter_map(move |p| p.0.get(k));
            let (lo, hi) = (axis().min(), axis().max());
            lo.zip(hi).map(|(lo, hi)| hi - lo)
        })
        .max()
        .unwrap_or_else(Q::zero);
    if spread.is_zero() {
        return 5;
    }
    let ratio_digits = (largest / spread).floor().to_string().len();
    (4 + ratio_digits).min(40)
}

fn longest_side(region: &RankedRegion) -> String {
    region
        .sides
        .iter()
        .filter_map(|s| Q::parse(s).ok())
        .max()
        .map(|q| q.to_decimal(6))
        .unwrap_or_else(|| "-".to_string())
}

/// A side written with 4 significant digits.
fn short(side: &str) -> String {
    Q::parse(side)
        .map(|q| q.to_decimal(4))
        .unwrap_or_else(|_| side.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths() {
        let root = std::env::temp_dir().join(format!("certify-grasp-rel-{}", std::process::id()));
        let objects = root.join("corpus");
        let regions = root.join("out").join("regions");
        std::fs::create_dir_all(&objects).unwrap();
        std::fs::create_dir_all(&regions).unwrap();
        let object = objects.join("t.off");
        std::fs::write(&object, "OFF\n").unwrap();
        assert_eq!(relative_to(&object, &regions), "../../corpus/t.off");
        assert_eq!(relative_to(&object, &objects), "t.off");
        let _ = std::fs::remove_dir_all(&root);
    }
}
