//! A plan directory: the run's manifest, one record file per finished quadruple (written
//! whole to a temporary file, then renamed, so an interrupted run loses nothing it wrote),
//! the ranked result, and the region proofs.
//!
//! ```text
//! DIR/manifest.json            what was planned (object, mu, m, method, weights, ...)
//! DIR/quadruples/q-000123.json one QuadrupleRecord per finished quadruple
//! DIR/result.json              summary and ranked regions
//! DIR/regions/region-0001.json one proof file per ranked region
//! ```

use super::quadruples::{quadruple_count, quadruple_index};
use super::record::{
    q_text, sign_patterns, P3Record, PatternOutcome, QuadrupleRecord, RegionRecord,
};
use crate::num::Q;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The format tag of a plan directory's manifest.
pub const MANIFEST_FORMAT: &str = "certify-grasp-plan";
/// The version of the plan directory layout.
pub const MANIFEST_VERSION: u64 = 1;

/// What a plan run computes: two runs (or shards) with equal manifests give records that
/// may be merged.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub format: String,
    pub version: u64,
    /// The object file as given on the command line.
    pub object: String,
    /// SHA-256 of the object file's bytes, lower-case hex.
    pub object_sha256: String,
    /// The number of faces of the object.
    pub faces: usize,
    /// The number of face quadruples of the whole run (all shards).
    pub quadruples: u64,
    #[serde(with = "q_text")]
    pub mu: Q,
    /// Edges per friction pyramid.
    pub cone: usize,
    /// The projection method.
    pub method: String,
    #[serde(with = "q_text")]
    pub wu: Q,
    #[serde(with = "q_text")]
    pub wv: Q,
    pub shrink_cone: bool,
    /// Which quadruples got tilted sub-pyramids: `never`, `failing` or `always` (`never`
    /// for plans made before tilting existed).
    #[serde(default = "tilt_never")]
    pub tilt: String,
    /// Whether the float planner made the records.
    pub float: bool,
}

fn tilt_never() -> String {
    "never".to_string()
}

/// Why a plan directory could not be read or written.
#[derive(Debug)]
pub enum StoreError {
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    /// A file that is missing, not a regular file, or larger than its cap.
    Read(crate::io::ReadError),
    Json {
        path: PathBuf,
        error: serde_json::Error,
    },
    /// The directory holds the records of a different run.
    ManifestMismatch { path: PathBuf, field: &'static str },
    /// Two directories hold different records for the same quadruple.
    Conflict {
        quadruple: u64,
        first: PathBuf,
        second: PathBuf,
    },
    /// The record file's name and its content disagree.
    Misplaced { path: PathBuf, index: u64 },
    /// A manifest or record that this program cannot have written (what is wrong).
    Invalid { path: PathBuf, message: String },
}

impl fmt::Display for StoreError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StoreError::Io { path, error } => write!(f, "{}: {error}", path.display()),
            StoreError::Read(error) => write!(f, "{error}"),
            StoreError::Json { path, error } => write!(f, "{}: {error}", path.display()),
            StoreError::ManifestMismatch { path, field } => write!(
                f,
                "{}: manifest differs in '{field}': these records come from a different run",
                path.display()
            ),
            StoreError::Conflict {
                quadruple,
                first,
                second,
            } => write!(
                f,
                "quadruple {quadruple}: {} and {} hold different records",
                first.display(),
                second.display()
            ),
            StoreError::Misplaced { path, index } => write!(
                f,
                "{}: holds the record of quadruple {index}",
                path.display()
            ),
            StoreError::Invalid { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for StoreError {}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> StoreError + '_ {
    move |error| StoreError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// Writes `bytes` to `path` through a temporary file in the same directory and a rename,
/// so that `path` never holds a partial file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temp = path.with_file_name(format!(".{file_name}.tmp-{}", std::process::id()));
    let mut file = fs::File::create(&temp).map_err(io_error(&temp))?;
    file.write_all(bytes).map_err(io_error(&temp))?;
    file.sync_all().map_err(io_error(&temp))?;
    drop(file);
    fs::rename(&temp, path).map_err(io_error(path))
}

/// JSON as written to every file of a plan directory: pretty, with a final newline.
pub fn to_json_bytes<T: Serialize>(value: &T) -> Vec<u8> {
    let mut bytes = serde_json::to_vec_pretty(value).unwrap_or_default();
    bytes.push(b'\n');
    bytes
}

/// The path of the record file of quadruple `index`.
pub fn record_path(dir: &Path, index: u64) -> PathBuf {
    dir.join("quadruples").join(format!("q-{index:06}.json"))
}

/// Makes the directory ready for a run with `manifest`: creates it, and writes the manifest,
/// or checks that the one present is equal (a directory of another run is an error).
pub fn prepare(dir: &Path, manifest: &Manifest) -> Result<(), StoreError> {
    let quadruples = dir.join("quadruples");
    fs::create_dir_all(&quadruples).map_err(io_error(&quadruples))?;
    let path = dir.join("manifest.json");
    if path.exists() {
        let present = read_manifest(dir)?;
        if let Some(field) = first_difference(&present, manifest) {
            return Err(StoreError::ManifestMismatch { path, field });
        }
        return Ok(());
    }
    write_atomic(&path, &to_json_bytes(manifest))
}

/// Reads `DIR/manifest.json` and checks it ([`check_manifest`]).
pub fn read_manifest(dir: &Path) -> Result<Manifest, StoreError> {
    let path = dir.join("manifest.json");
    let manifest: Manifest = read_json(&path)?;
    check_manifest(&manifest).map_err(|message| StoreError::Invalid { path, message })?;
    Ok(manifest)
}

/// What `plan` can have written in a manifest: this format and version, a positive mu, m in
/// 3..64, a known method, weights as `plan` accepts them, and the quadruple count of the
/// face count. (Whether `faces` is the object's face count is checked where the object is
/// read.)
pub fn check_manifest(m: &Manifest) -> Result<(), String> {
    if m.format != MANIFEST_FORMAT {
        return Err(format!("format is '{}', not '{MANIFEST_FORMAT}'", m.format));
    }
    if m.version != MANIFEST_VERSION {
        return Err(format!(
            "version {} of the plan directory layout; this program reads version \
             {MANIFEST_VERSION}",
            m.version
        ));
    }
    if !m.mu.is_positive() {
        return Err(format!("mu = {} is not positive", m.mu));
    }
    if !crate::grasp::PYRAMID_SIDES.contains(&m.cone) {
        return Err(format!("cone = {} is not from 3 to 64", m.cone));
    }
    if !["tuple", "fm", "contour"].contains(&m.method.as_str()) {
        return Err(format!("unknown method '{}'", m.method));
    }
    if !["never", "failing", "always"].contains(&m.tilt.as_str()) {
        return Err(format!("unknown tilt mode '{}'", m.tilt));
    }
    if m.wu.is_negative() || m.wv.is_negative() || (m.wu.is_zero() && m.wv.is_zero()) {
        return Err(format!(
            "weights wu = {}, wv = {} are not non-negative and not both zero",
            m.wu, m.wv
        ));
    }
    if quadruple_count(m.faces) != Some(u128::from(m.quadruples)) {
        return Err(format!(
            "{} quadruples, but {} faces have {}",
            m.quadruples,
            m.faces,
            quadruple_count(m.faces).map_or("more than 2^128".to_string(), |c| c.to_string())
        ));
    }
    Ok(())
}

/// What a record of the run of `manifest` must be: its quadruple (four distinct faces,
/// increasing, below the face count, at its index), a P3 status that fits the manifest
/// (`shrunk` only with `shrink_cone`, mu' in (0, mu)), the 16 sign patterns in order when the
/// quadruple was planned and none when it failed P3, and regions with 8 box ends on each
/// side (lower <= upper), a focus point and zero or four forces of three coordinates.
pub fn check_record(record: &QuadrupleRecord, manifest: &Manifest) -> Result<(), String> {
    let index = quadruple_index(&record.faces, manifest.faces).ok_or_else(|| {
        format!(
            "faces {:?} are not four increasing face indices below the face count {}",
            record.faces, manifest.faces
        )
    })?;
    if index != u128::from(record.index) {
        return Err(format!(
            "faces {:?} are quadruple {index}, not {}",
            record.faces, record.index
        ));
    }
    let planned = match &record.p3 {
        P3Record::Holds => true,
        P3Record::Shrunk { mu_used } => {
            if !manifest.shrink_cone {
                return Err("a shrunk cone in a run without shrink_cone".into());
            }
            if !mu_used.is_positive() || mu_used >= &manifest.mu {
                return Err(format!(
                    "mu_used = {mu_used} is not between 0 and mu = {}",
                    manifest.mu
                ));
            }
            true
        }
        P3Record::Tilted(tilt) => {
            if manifest.tilt == "never" {
                return Err("tilted pyramids in a run without --tilt".into());
            }
            if tilt.axes.len() != 4 || tilt.axes.iter().any(|a| a.0.len() != 3) {
                return Err("tilted pyramids need four axes of three coordinates".into());
            }
            if !tilt.scale.is_positive() || tilt.scale > Q::one() {
                return Err(format!("tilt scale {} is not in (0, 1]", tilt.scale));
            }
            true
        }
        P3Record::Fails { largest_mu, .. } => {
            if let Some(mu) = largest_mu.as_ref().filter(|mu| !mu.is_positive()) {
                return Err(format!("largest_mu = {mu} is not positive"));
            }
            false
        }
    };
    if !planned {
        if !record.patterns.is_empty() {
            return Err("P3 fails but the record has sign patterns".into());
        }
        return Ok(());
    }
    let expected = sign_patterns();
    if record.patterns.len() != expected.len() {
        return Err(format!(
            "{} sign patterns, not the 16 of a planned quadruple",
            record.patterns.len()
        ));
    }
    for (pattern, signs) in record.patterns.iter().zip(&expected) {
        if &pattern.signs != signs {
            return Err(format!(
                "sign pattern {:?} where {signs:?} was expected",
                pattern.signs
            ));
        }
        if let PatternOutcome::Region(region) = &pattern.outcome {
            check_region(region)
                .map_err(|m| format!("signs {}: {m}", super::record::signs_text(signs)))?;
        }
    }
    Ok(())
}

/// A region's box, focus point and forces have their sizes.
fn check_region(region: &RegionRecord) -> Result<(), String> {
    if region.lower.len() != 8 || region.upper.len() != 8 {
        return Err(format!(
            "a box has 8 lower and 8 upper ends, not {} and {}",
            region.lower.len(),
            region.upper.len()
        ));
    }
    if let Some(k) = (0..8).find(|&k| region.lower[k] > region.upper[k]) {
        return Err(format!("box end {k}: lower end above the upper end"));
    }
    if region.focus.0.len() != 3 || region.forces.iter().any(|f| f.0.len() != 3) {
        return Err("a focus point or force without three coordinates".into());
    }
    if !region.forces.is_empty() && region.forces.len() != 4 {
        return Err(format!("{} forces, not 4 (or none)", region.forces.len()));
    }
    Ok(())
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, StoreError> {
    let bytes = crate::io::read_bytes(path, crate::io::JSON_CAP).map_err(StoreError::Read)?;
    serde_json::from_slice(&bytes).map_err(|error| StoreError::Json {
        path: path.to_path_buf(),
        error,
    })
}

/// The first field in which two manifests differ.
pub fn first_difference(a: &Manifest, b: &Manifest) -> Option<&'static str> {
    let fields: [(&'static str, bool); 13] = [
        ("format", a.format == b.format),
        ("version", a.version == b.version),
        ("object", a.object == b.object),
        ("object_sha256", a.object_sha256 == b.object_sha256),
        ("faces", a.faces == b.faces),
        ("quadruples", a.quadruples == b.quadruples),
        ("mu", a.mu == b.mu),
        ("cone", a.cone == b.cone),
        ("method", a.method == b.method),
        ("wu", a.wu == b.wu),
        ("wv", a.wv == b.wv),
        ("shrink_cone", a.shrink_cone == b.shrink_cone),
        ("float", a.float == b.float),
    ];
    fields.iter().find(|(_, same)| !same).map(|(name, _)| *name)
}

/// Writes one quadruple's record atomically.
pub fn write_record(dir: &Path, record: &QuadrupleRecord) -> Result<(), StoreError> {
    write_atomic(&record_path(dir, record.index), &to_json_bytes(record))
}

/// The record of quadruple `index`, checked against `manifest` ([`check_record`]): `None`
/// when there is no record file, an error when there is one that cannot be read or is not
/// a valid record of this quadruple.
pub fn read_record(
    dir: &Path,
    index: u64,
    manifest: &Manifest,
) -> Result<Option<QuadrupleRecord>, StoreError> {
    let path = record_path(dir, index);
    if !path.exists() {
        return Ok(None);
    }
    let record: QuadrupleRecord = read_json(&path)?;
    if record.index != index {
        return Err(StoreError::Misplaced {
            path,
            index: record.index,
        });
    }
    check_record(&record, manifest).map_err(|message| StoreError::Invalid { path, message })?;
    Ok(Some(record))
}

/// Every record of the directory, by quadruple index (temporary files are ignored), each
/// checked against `manifest` ([`check_record`]).
pub fn read_records(
    dir: &Path,
    manifest: &Manifest,
) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError> {
    let quadruples = dir.join("quadruples");
    let mut names: Vec<PathBuf> = Vec::new();
    for entry in fs::read_dir(&quadruples).map_err(io_error(&quadruples))? {
        let entry = entry.map_err(io_error(&quadruples))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name.starts_with("q-") && name.ends_with(".json") {
            names.push(entry.path());
        }
    }
    names.sort();
    let mut records = BTreeMap::new();
    for path in names {
        let record: QuadrupleRecord = read_json(&path)?;
        if record_path(dir, record.index) != path {
            return Err(StoreError::Misplaced {
                path,
                index: record.index,
            });
        }
        check_record(&record, manifest).map_err(|message| StoreError::Invalid { path, message })?;
        records.insert(record.index, record);
    }
    Ok(records)
}

/// The records of several directories of the same run, merged: equal manifests are
/// required, and a quadruple present twice must have equal records.
pub fn merge_records(
    dirs: &[PathBuf],
) -> Result<(Manifest, BTreeMap<u64, QuadrupleRecord>), StoreError> {
    let mut manifest: Option<Manifest> = None;
    let mut merged: BTreeMap<u64, (QuadrupleRecord, PathBuf)> = BTreeMap::new();
    for dir in dirs {
        let present = read_manifest(dir)?;
        let records = read_records(dir, &present)?;
        if let Some(first) = &manifest {
            if let Some(field) = first_difference(first, &present) {
                return Err(StoreError::ManifestMismatch {
                    path: dir.join("manifest.json"),
                    field,
                });
            }
        } else {
            manifest = Some(present);
        }
        for (index, record) in records {
            if let Some((other, other_dir)) = merged.get(&index) {
                if other != &record {
                    return Err(StoreError::Conflict {
                        quadruple: index,
                        first: other_dir.clone(),
                        second: dir.clone(),
                    });
                }
                continue;
            }
            merged.insert(index, (record, dir.clone()));
        }
    }
    let manifest = manifest.ok_or_else(|| StoreError::Io {
        path: PathBuf::new(),
        error: std::io::Error::new(std::io::ErrorKind::InvalidInput, "no plan directory given"),
    })?;
    let records = merged.into_iter().map(|(i, (r, _))| (i, r)).collect();
    Ok((manifest, records))
}

/// A manifest for tests.
#[cfg(test)]
pub mod tests_support {
    use super::*;

    /// A manifest of a cube plan.
    pub fn manifest() -> Manifest {
        Manifest {
            format: MANIFEST_FORMAT.to_string(),
            version: MANIFEST_VERSION,
            object: "cube.off".to_string(),
            object_sha256: "00".to_string(),
            faces: 6,
            quadruples: 15,
            mu: Q::new(1, 2).unwrap(),
            cone: 4,
            method: "tuple".to_string(),
            wu: Q::new(1, 2).unwrap(),
            wv: Q::new(1, 2).unwrap(),
            shrink_cone: false,
            tilt: "failing".to_string(),
            float: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::record::P3Record;

    use super::tests_support::manifest;

    fn record(index: u64) -> QuadrupleRecord {
        QuadrupleRecord {
            index,
            faces: crate::plan::quadruples::quadruples(6)
                .nth(index as usize)
                .unwrap(),
            p3: P3Record::Fails {
                largest_mu: None,
                reason: "normals".to_string(),
                tilt: None,
            },
            patterns: Vec::new(),
        }
    }

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("certify-grasp-store-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn records_written_are_read_back_and_merged() {
        let a = temp_dir("a");
        let b = temp_dir("b");
        prepare(&a, &manifest()).unwrap();
        prepare(&b, &manifest()).unwrap();
        write_record(&a, &record(0)).unwrap();
        write_record(&a, &record(2)).unwrap();
        write_record(&b, &record(1)).unwrap();
        write_record(&b, &record(2)).unwrap();
        // A stray temporary file is ignored.
        fs::write(a.join("quadruples").join(".q-000003.json.tmp-1"), "{").unwrap();
        assert_eq!(read_record(&a, 2, &manifest()).unwrap(), Some(record(2)));
        assert_eq!(read_record(&a, 3, &manifest()).unwrap(), None);
        let (m, records) = merge_records(&[a.clone(), b.clone()]).unwrap();
        assert_eq!(m, manifest());
        assert_eq!(records.keys().copied().collect::<Vec<_>>(), vec![0, 1, 2]);
        let mut other = record(2);
        other.p3 = P3Record::Fails {
            largest_mu: None,
            reason: "another".to_string(),
            tilt: None,
        };
        write_record(&b, &other).unwrap();
        assert!(matches!(
            merge_records(&[a.clone(), b.clone()]),
            Err(StoreError::Conflict { quadruple: 2, .. })
        ));
        let _ = fs::remove_dir_all(&a);
        let _ = fs::remove_dir_all(&b);
    }

    #[test]
    fn manifests_and_records_plan_cannot_write_are_refused() {
        assert_eq!(check_manifest(&manifest()), Ok(()));
        type Edit<T> = (fn(&mut T), &'static str);
        let edits: [Edit<Manifest>; 6] = [
            (|m| m.version = 2, "version 2"),
            (|m| m.faces = 1_000_000, "15 quadruples, but 1000000 faces"),
            (
                |m| m.quadruples = 1_000_000_000_000,
                "1000000000000 quadruples",
            ),
            (|m| m.cone = 65, "cone = 65"),
            (|m| m.mu = Q::zero(), "not positive"),
            (|m| m.method = "lrs".into(), "unknown method"),
        ];
        for (edit, message) in edits {
            let mut m = manifest();
            edit(&mut m);
            let e = check_manifest(&m).unwrap_err();
            assert!(e.contains(message), "{e}");
        }
        let region = || RegionRecord {
            facets: 1,
            vertex_rows: 1,
            lower: vec![Q::zero(); 8],
            upper: vec![Q::one(); 8],
            u: Q::one(),
            v: Q::zero(),
            optimum: Q::zero(),
            lp_optimum: Q::zero(),
            focus: crate::plan::record::Point(vec![Q::zero(); 3]),
            forces: Vec::new(),
        };
        let planned = || QuadrupleRecord {
            index: 14,
            faces: [2, 3, 4, 5],
            p3: P3Record::Holds,
            patterns: sign_patterns()
                .into_iter()
                .map(|signs| crate::plan::record::PatternRecord {
                    signs,
                    outcome: PatternOutcome::Region(Box::new(region())),
                })
                .collect(),
        };
        assert_eq!(check_record(&planned(), &manifest()), Ok(()));
        let edits: [Edit<QuadrupleRecord>; 8] = [
            (|r| r.faces = [2, 3, 4, 6], "below the face count 6"),
            (|r| r.faces = [2, 3, 3, 5], "four increasing"),
            (|r| r.index = 13, "are quadruple 14, not 13"),
            (|r| r.patterns.clear(), "0 sign patterns"),
            (|r| r.patterns.swap(0, 1), "where [1, 1, 1, 1] was expected"),
            (
                |r| r.p3 = P3Record::Shrunk { mu_used: Q::one() },
                "without shrink_cone",
            ),
            (
                |r| {
                    r.p3 = P3Record::Fails {
                        largest_mu: None,
                        reason: String::new(),
                        tilt: None,
                    }
                },
                "P3 fails but",
            ),
            (
                |r| {
                    if let PatternOutcome::Region(b) = &mut r.patterns[3].outcome {
                        b.lower.pop();
                    }
                },
                "signs --++: a box has 8 lower and 8 upper ends, not 7 and 8",
            ),
        ];
        for (edit, message) in edits {
            let mut r = planned();
            edit(&mut r);
            let e = check_record(&r, &manifest()).unwrap_err();
            assert!(e.contains(message), "{e}");
        }
    }

    #[test]
    fn a_directory_of_another_run_is_refused() {
        let a = temp_dir("mismatch");
        prepare(&a, &manifest()).unwrap();
        let mut other = manifest();
        other.mu = Q::new(1, 4).unwrap();
        match prepare(&a, &other) {
            Err(StoreError::ManifestMismatch { field, .. }) => assert_eq!(field, "mu"),
            result => panic!("unexpected {result:?}"),
        }
        prepare(&a, &manifest()).unwrap();
        let _ = fs::remove_dir_all(&a);
    }
}
