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

use super::record::{q_text, QuadrupleRecord};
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
    /// Whether the float planner made the records.
    pub float: bool,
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

/// Reads `DIR/manifest.json`.
pub fn read_manifest(dir: &Path) -> Result<Manifest, StoreError> {
    read_json(&dir.join("manifest.json"))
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

/// The record of quadruple `index` if a complete, readable one is present.
pub fn read_record(dir: &Path, index: u64) -> Option<QuadrupleRecord> {
    let record: QuadrupleRecord = read_json(&record_path(dir, index)).ok()?;
    (record.index == index).then_some(record)
}

/// Every record of the directory, by quadruple index (temporary files are ignored).
pub fn read_records(dir: &Path) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError> {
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
        for (index, record) in read_records(dir)? {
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
            float: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regions::record::P3Record;

    use super::tests_support::manifest;

    fn record(index: u64) -> QuadrupleRecord {
        QuadrupleRecord {
            index,
            faces: [0, 1, 2, 3],
            p3: P3Record::Fails {
                largest_mu: None,
                reason: "normals".to_string(),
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
        assert_eq!(read_record(&a, 2), Some(record(2)));
        assert_eq!(read_record(&a, 3), None);
        let (m, records) = merge_records(&[a.clone(), b.clone()]).unwrap();
        assert_eq!(m, manifest());
        assert_eq!(records.keys().copied().collect::<Vec<_>>(), vec![0, 1, 2]);
        let mut other = record(2);
        other.faces = [0, 1, 2, 4];
        write_record(&b, &other).unwrap();
        assert!(matches!(
            merge_records(&[a.clone(), b.clone()]),
            Err(StoreError::Conflict { quadruple: 2, .. })
        ));
        let _ = fs::remove_dir_all(&a);
        let _ = fs::remove_dir_all(&b);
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
