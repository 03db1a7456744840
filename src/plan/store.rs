//! A plan directory: the run's manifest, the records of the finished quadruples in one
//! SQLite database (WAL journal, one transaction per batch of records, so an interrupted run
//! keeps every batch it committed), the ranked result, and the region proofs.
//!
//! ```text
//! DIR/manifest.json            what was planned (object, mu, m, method, weights, ...)
//! DIR/records.sqlite           table records(quadruple, record): one QuadrupleRecord each
//! DIR/result.json              summary and ranked regions
//! DIR/regions/region-0001.json one proof file per ranked region
//! ```
//!
//! A database is read as hostile input: it must be a regular file, carry this program's
//! application id and schema, be bound to the run (its `plan` table, written when the
//! database is created, holds the object's hash, mu, m, the pyramid mode, the weights, the
//! method and the layout version, and must equal the manifest's), and every record is
//! checked against the manifest ([`check_record`]) and, before `merge` or `--resume` uses
//! it, decided again from the object (`plan::audit`).

use super::pyramids::PyramidMode;
use super::quadruples::{quadruple_count, quadruple_index};
use super::record::{
    q_text, sign_patterns, P3Record, PatternOutcome, QuadrupleRecord, RegionRecord,
};
use crate::grasp::Object;
use crate::num::Q;
use rusqlite::{Connection, OpenFlags};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The format tag of a plan directory's manifest.
pub const MANIFEST_FORMAT: &str = "certify-grasp-plan";
/// The version of the plan directory layout (1: one JSON file per record; 2: the records
/// in `records.sqlite`; 3: the pyramid mode of `plan::pyramids`, centring along the faces'
/// own directions).
pub const MANIFEST_VERSION: u64 = 3;
/// The records database of a plan directory.
pub const RECORDS_FILE: &str = "records.sqlite";
/// `PRAGMA application_id` of a records database ("CGRP").
pub const RECORDS_APPLICATION_ID: i64 = 0x4347_5250;
/// `PRAGMA user_version` of a records database: the version of its schema (1: the
/// `records` table only; 2: and the `plan` table that binds it to its run).
pub const RECORDS_SCHEMA_VERSION: i64 = 2;
/// The table of a records database: a record is the compact JSON of a `QuadrupleRecord`.
const RECORDS_SCHEMA: &str =
    "CREATE TABLE records (quadruple INTEGER PRIMARY KEY, record TEXT NOT NULL) STRICT";
/// The table that binds a records database to its run: one row per field of [`binding`].
const PLAN_SCHEMA: &str = "CREATE TABLE plan (key TEXT PRIMARY KEY, value TEXT NOT NULL) STRICT";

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
    /// Which friction pyramids the quadruples may use: `best`, `full`, `shrunk` or `tilted`
    /// (`plan::pyramids::PyramidMode`).
    pub pyramids: String,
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
    /// The records database could not be opened, read or written.
    Db {
        path: PathBuf,
        error: rusqlite::Error,
    },
    /// Two directories hold different records for the same quadruple.
    Conflict {
        quadruple: u64,
        first: PathBuf,
        second: PathBuf,
    },
    /// A manifest or record that this program cannot have written (what is wrong).
    Invalid { path: PathBuf, message: String },
    /// `--out` names something that exists and is not a directory (a file, /dev/null).
    NotADirectory { path: PathBuf },
}

impl fmt::Display for StoreError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StoreError::Io { path, error } => write!(f, "{}: {error}", crate::io::shown(path)),
            StoreError::Read(error) => write!(f, "{error}"),
            StoreError::Json { path, error } => write!(f, "{}: {error}", crate::io::shown(path)),
            StoreError::Db { path, error } => {
                write!(f, "{}: records database: {error}", crate::io::shown(path))
            }
            StoreError::ManifestMismatch { path, field } => write!(
                f,
                "{}: manifest differs in '{field}': these records come from a different run",
                crate::io::shown(path)
            ),
            StoreError::Conflict {
                quadruple,
                first,
                second,
            } => write!(
                f,
                "quadruple {quadruple}: {} and {} hold different records",
                crate::io::shown(first),
                crate::io::shown(second)
            ),
            StoreError::Invalid { path, message } => {
                write!(f, "{}: {message}", crate::io::shown(path))
            }
            StoreError::NotADirectory { path } => write!(
                f,
                "{}: exists and is not a directory (--out names a directory, new or of \
                 the same run, for the records, the proofs and result.json)",
                crate::io::shown(path)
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

/// Makes the directory ready for a run with `manifest`: creates it, and writes the manifest,
/// or checks that the one present is equal (a directory of another run is an error).
pub fn prepare(dir: &Path, manifest: &Manifest) -> Result<(), StoreError> {
    create_dir(dir)?;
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

/// Creates `dir` and its parents where missing; an existing file in its place is an error
/// that says so (not the system's "File exists").
pub fn create_dir(dir: &Path) -> Result<(), StoreError> {
    if dir.exists() && !dir.is_dir() {
        return Err(StoreError::NotADirectory {
            path: dir.to_path_buf(),
        });
    }
    fs::create_dir_all(dir).map_err(io_error(dir))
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
    if m.version == 1 || m.version == 2 {
        return Err(format!(
            "version {} of the plan directory layout; this program reads version \
             {MANIFEST_VERSION} (friction pyramids chosen per quadruple, centring along the \
             faces' own directions, records in {RECORDS_FILE}): plan again into a new \
             directory",
            m.version
        ));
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
    if !crate::grasp::PLAN_PYRAMID_SIDES.contains(&m.cone) {
        return Err(format!(
            "cone = {} is not from {} to {}, the pyramid sides this version plans (and \
             re-checks records with: a record is planned again, and larger m takes gigabytes)",
            m.cone,
            crate::grasp::PLAN_PYRAMID_SIDES.start(),
            crate::grasp::PLAN_PYRAMID_SIDES.end()
        ));
    }
    if !["tuple", "fm", "contour"].contains(&m.method.as_str()) {
        return Err(format!("unknown method '{}'", m.method));
    }
    if PyramidMode::parse(&m.pyramids).is_none() {
        return Err(format!(
            "unknown pyramid mode '{}' (best, full, shrunk or tilted)",
            m.pyramids
        ));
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
/// (of a kind the pyramid mode allows, mu' in (0, mu]), the 16 sign patterns in order when the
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
    let mode = PyramidMode::parse(&manifest.pyramids).unwrap_or_default();
    if !mode.allows(&record.p3) {
        return Err(format!(
            "a P3 record '{}' in a run with --pyramids {}",
            p3_kind(&record.p3),
            manifest.pyramids
        ));
    }
    let check_tilt = |tilt: &crate::plan::record::TiltRecord| {
        if tilt.axes.len() != 4 || tilt.axes.iter().any(|a| a.0.len() != 3) {
            return Err("tilted pyramids need four axes of three coordinates".to_string());
        }
        if !tilt.scale.is_positive() || tilt.scale > Q::one() {
            return Err(format!("tilt scale {} is not in (0, 1]", tilt.scale));
        }
        Ok(())
    };
    let check_shrunk = |mu_used: &Q| {
        if !mu_used.is_positive() || mu_used > &manifest.mu {
            return Err(format!(
                "mu_used = {mu_used} is not in (0, mu = {}]",
                manifest.mu
            ));
        }
        Ok(())
    };
    let planned = match &record.p3 {
        P3Record::Holds => true,
        P3Record::Shrunk { mu_used } => {
            check_shrunk(mu_used)?;
            true
        }
        P3Record::Tilted(tilt) => {
            check_tilt(tilt)?;
            true
        }
        P3Record::Both { mu_used, tilt } => {
            check_shrunk(mu_used)?;
            check_tilt(tilt)?;
            true
        }
        P3Record::Fails { largest_mu, .. } => {
            if let Some(mu) = largest_mu.as_ref().filter(|mu| !mu.is_positive()) {
                return Err(format!("largest_mu = {mu} is not positive"));
            }
            false
        }
    };
    let both = matches!(record.p3, P3Record::Both { .. });
    if let Some(pattern) = record.patterns.iter().find(|p| p.tilted && !both) {
        return Err(format!(
            "signs {}: a pattern marked tilted outside a 'both' record",
            super::record::signs_text(&pattern.signs)
        ));
    }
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

/// The `p3` tag of a record.
fn p3_kind(p3: &P3Record) -> &'static str {
    match p3 {
        P3Record::Holds => "holds",
        P3Record::Shrunk { .. } => "shrunk",
        P3Record::Tilted(_) => "tilted",
        P3Record::Both { .. } => "both",
        P3Record::Fails { .. } => "fails",
    }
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
        ("pyramids", a.pyramids == b.pyramids),
        ("float", a.float == b.float),
    ];
    fields.iter().find(|(_, same)| !same).map(|(name, _)| *name)
}

/// What binds a records database to its run, as the rows `(key, value)` of its `plan`
/// table: every field of the manifest that decides what a record holds (the layout's format
/// and version, the object's hash and face count, mu, m, the pyramid mode, the method, the
/// weights, the float planner), not the object's path (where it is, not what it is).
pub fn binding(m: &Manifest) -> Vec<(&'static str, String)> {
    vec![
        ("format", m.format.clone()),
        ("version", m.version.to_string()),
        ("object_sha256", m.object_sha256.clone()),
        ("faces", m.faces.to_string()),
        ("quadruples", m.quadruples.to_string()),
        ("mu", m.mu.to_string()),
        ("cone", m.cone.to_string()),
        ("pyramids", m.pyramids.clone()),
        ("method", m.method.clone()),
        ("wu", m.wu.to_string()),
        ("wv", m.wv.to_string()),
        ("float", m.float.to_string()),
    ]
}

/// Whether the database's `plan` table is the binding of `manifest`: the first field that
/// differs, is missing or is unknown is an error that names it.
fn check_binding(conn: &Connection, path: &Path, manifest: &Manifest) -> Result<(), StoreError> {
    let mut statement = conn
        .prepare("SELECT key, value FROM plan ORDER BY key")
        .map_err(db_error(path))?;
    let rows = statement
        .query_map([], |row| {
            Ok((row.get::<_, String>(0)?, row.get::<_, String>(1)?))
        })
        .map_err(db_error(path))?;
    let mut stored = BTreeMap::new();
    for row in rows {
        let (key, value) = row.map_err(db_error(path))?;
        stored.insert(key, value);
    }
    let expected = binding(manifest);
    for (key, value) in &expected {
        match stored.get(*key) {
            None => {
                return Err(invalid(
                    path,
                    format!(
                        "the database does not say which run its records belong to (no '{key}' \
                         in its plan table)"
                    ),
                ))
            }
            Some(present) if present != value => {
                return Err(invalid(
                    path,
                    format!(
                        "the records were planned with {key} = {}, but this run's manifest \
                         says {key} = {}: they belong to another run",
                        crate::io::printable(present),
                        crate::io::printable(value)
                    ),
                ))
            }
            Some(_) => {}
        }
    }
    if let Some(key) = stored
        .keys()
        .find(|k| !expected.iter().any(|(e, _)| e == k))
    {
        return Err(invalid(
            path,
            format!(
                "the plan table has a field '{}' that plan does not write",
                crate::io::printable(key)
            ),
        ));
    }
    Ok(())
}

/// The records database of the plan directory `dir`.
pub fn records_path(dir: &Path) -> PathBuf {
    dir.join(RECORDS_FILE)
}

fn db_error(path: &Path) -> impl FnOnce(rusqlite::Error) -> StoreError + '_ {
    move |error| StoreError::Db {
        path: path.to_path_buf(),
        error,
    }
}

fn invalid(path: &Path, message: impl Into<String>) -> StoreError {
    StoreError::Invalid {
        path: path.to_path_buf(),
        message: message.into(),
    }
}

/// A record as the database holds it: compact JSON.
fn record_text(record: &QuadrupleRecord, path: &Path) -> Result<String, StoreError> {
    serde_json::to_string(record).map_err(|error| StoreError::Json {
        path: path.to_path_buf(),
        error,
    })
}

/// The database key of quadruple `index`.
fn key(index: u64, path: &Path) -> Result<i64, StoreError> {
    i64::try_from(index).map_err(|_| {
        invalid(
            path,
            format!("quadruple {index} is beyond the records database's keys"),
        )
    })
}

/// Limits that hold whoever wrote the database: no text longer than a JSON input may be,
/// and no function of the schema (views, triggers) is trusted.
fn harden(conn: &Connection, path: &Path) -> Result<(), StoreError> {
    let cap = i32::try_from(crate::io::JSON_CAP).unwrap_or(i32::MAX);
    conn.set_limit(rusqlite::limits::Limit::SQLITE_LIMIT_LENGTH, cap)
        .map_err(db_error(path))?;
    conn.pragma_update(None, "trusted_schema", false)
        .map_err(db_error(path))
}

/// Whether the database is a records database this program writes: its application id,
/// schema version and `records` table.
fn check_schema(conn: &Connection, path: &Path) -> Result<(), StoreError> {
    let id: i64 = conn
        .pragma_query_value(None, "application_id", |row| row.get(0))
        .map_err(db_error(path))?;
    if id != RECORDS_APPLICATION_ID {
        return Err(invalid(
            path,
            format!("not a certify-grasp records database (application id {id:#x})"),
        ));
    }
    let version: i64 = conn
        .pragma_query_value(None, "user_version", |row| row.get(0))
        .map_err(db_error(path))?;
    if version == 1 {
        return Err(invalid(
            path,
            format!(
                "records schema version 1, whose records are not bound to their run; this \
                 program reads version {RECORDS_SCHEMA_VERSION} (the database names the object, \
                 mu, m, pyramids, weights and method it was planned for): plan again into a \
                 new directory"
            ),
        ));
    }
    if version != RECORDS_SCHEMA_VERSION {
        return Err(invalid(
            path,
            format!(
                "records schema version {version}; this program reads version \
                 {RECORDS_SCHEMA_VERSION}"
            ),
        ));
    }
    let sql: Option<String> = conn
        .query_row(
            "SELECT sql FROM sqlite_schema WHERE type = 'table' AND name = 'records'",
            [],
            |row| row.get(0),
        )
        .map(Some)
        .or_else(|e| match e {
            rusqlite::Error::QueryReturnedNoRows => Ok(None),
            e => Err(e),
        })
        .map_err(db_error(path))?;
    if sql.as_deref() != Some(RECORDS_SCHEMA) {
        return Err(invalid(
            path,
            "the table 'records' is missing or is not the one plan creates",
        ));
    }
    let sql: Option<String> = conn
        .query_row(
            "SELECT sql FROM sqlite_schema WHERE type = 'table' AND name = 'plan'",
            [],
            |row| row.get(0),
        )
        .map(Some)
        .or_else(|e| match e {
            rusqlite::Error::QueryReturnedNoRows => Ok(None),
            e => Err(e),
        })
        .map_err(db_error(path))?;
    if sql.as_deref() != Some(PLAN_SCHEMA) {
        return Err(invalid(
            path,
            "the table 'plan' is missing or is not the one plan creates",
        ));
    }
    Ok(())
}

/// Every record of the directory's database, by quadruple index, each checked against
/// `manifest` ([`check_record`]) and against its row's key, in a database bound to the run
/// of `manifest` ([`binding`]). A directory without a database is an error. (The records
/// are not yet decided again from the object: [`audited_records`] does that.)
pub fn read_records(
    dir: &Path,
    manifest: &Manifest,
) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError> {
    let path = records_path(dir);
    crate::io::check_regular(&path).map_err(StoreError::Read)?;
    let flags = OpenFlags::SQLITE_OPEN_READ_ONLY | OpenFlags::SQLITE_OPEN_NO_MUTEX;
    let conn = Connection::open_with_flags(&path, flags).map_err(db_error(&path))?;
    harden(&conn, &path)?;
    check_schema(&conn, &path)?;
    check_binding(&conn, &path, manifest)?;
    let mut statement = conn
        .prepare("SELECT quadruple, record FROM records ORDER BY quadruple")
        .map_err(db_error(&path))?;
    let mut rows = statement.query([]).map_err(db_error(&path))?;
    let mut records = BTreeMap::new();
    while let Some(row) = rows.next().map_err(db_error(&path))? {
        let quadruple: i64 = row.get(0).map_err(db_error(&path))?;
        let text = match row.get_ref(1).map_err(db_error(&path))? {
            rusqlite::types::ValueRef::Text(text) => text,
            _ => return Err(invalid(&path, format!("quadruple {quadruple}: not text"))),
        };
        let record: QuadrupleRecord = serde_json::from_slice(text)
            .map_err(|e| invalid(&path, format!("quadruple {quadruple}: {e}")))?;
        if i64::try_from(record.index).ok() != Some(quadruple) {
            return Err(invalid(
                &path,
                format!(
                    "quadruple {quadruple}: holds the record of quadruple {}",
                    record.index
                ),
            ));
        }
        check_record(&record, manifest)
            .map_err(|message| invalid(&path, format!("quadruple {quadruple}: {message}")))?;
        records.insert(record.index, record);
    }
    Ok(records)
}

/// The records of [`read_records`], each decided again from `object` (`plan::audit`): the
/// first that does not match is an error naming the database and the quadruple.
pub fn audited_records(
    dir: &Path,
    manifest: &Manifest,
    object: &Object,
) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError> {
    let records = read_records(dir, manifest)?;
    super::audit::audit_records(object, manifest, &records)
        .map_err(|message| invalid(&records_path(dir), message))?;
    Ok(records)
}

/// The records already in `dir` for `--resume`: those of [`audited_records`], or none when
/// the directory has no database yet.
pub fn resumable_records(
    dir: &Path,
    manifest: &Manifest,
    object: &Object,
) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError> {
    match fs::symlink_metadata(records_path(dir)) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(BTreeMap::new()),
        _ => audited_records(dir, manifest, object),
    }
}

/// Removes the temporary files an interrupted run left in `dir` and `dir/regions` (the
/// `.NAME.tmp-PID` files of [`write_atomic`]); returns how many.
pub fn remove_stale_temporaries(dir: &Path) -> Result<usize, StoreError> {
    let mut removed = 0;
    for folder in [dir.to_path_buf(), dir.join("regions")] {
        let entries = match fs::read_dir(&folder) {
            Ok(entries) => entries,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => continue,
            Err(e) => return Err(io_error(&folder)(e)),
        };
        for entry in entries {
            let entry = entry.map_err(io_error(&folder))?;
            let name = entry.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') && name.contains(".tmp-") {
                let path = entry.path();
                fs::remove_file(&path).map_err(io_error(&path))?;
                removed += 1;
            }
        }
    }
    Ok(removed)
}

/// Records committed together: at most this many in one transaction ...
pub const BATCH_RECORDS: usize = 256;
/// ... or those finished within this time.
pub const BATCH_TIME: Duration = Duration::from_secs(2);

/// Writes records to a directory's database in batches, one transaction each (WAL journal,
/// `synchronous = NORMAL`: a committed batch survives the process being killed).
pub struct RecordWriter {
    conn: Connection,
    path: PathBuf,
    pending: Vec<(i64, String)>,
    last_commit: Instant,
}

impl RecordWriter {
    /// Opens the database of `dir`, creating it (its tables, and the binding to the run of
    /// `manifest`) if there is none; an existing file must be a records database of this
    /// program bound to that run.
    pub fn open(dir: &Path, manifest: &Manifest) -> Result<RecordWriter, StoreError> {
        let path = records_path(dir);
        let exists = fs::symlink_metadata(&path).is_ok();
        if exists {
            crate::io::check_regular(&path).map_err(StoreError::Read)?;
        }
        let conn = Connection::open(&path).map_err(db_error(&path))?;
        harden(&conn, &path)?;
        let mode: String = conn
            .pragma_update_and_check(None, "journal_mode", "WAL", |row| row.get(0))
            .map_err(db_error(&path))?;
        if !mode.eq_ignore_ascii_case("wal") {
            return Err(invalid(&path, format!("journal mode {mode}, not WAL")));
        }
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(db_error(&path))?;
        let tables: i64 = conn
            .query_row("SELECT count(*) FROM sqlite_schema", [], |row| row.get(0))
            .map_err(db_error(&path))?;
        if tables == 0 {
            let tx = conn.unchecked_transaction().map_err(db_error(&path))?;
            tx.execute_batch(&format!(
                "PRAGMA application_id = {RECORDS_APPLICATION_ID}; \
                 PRAGMA user_version = {RECORDS_SCHEMA_VERSION}; {RECORDS_SCHEMA}; {PLAN_SCHEMA};"
            ))
            .map_err(db_error(&path))?;
            for (key, value) in binding(manifest) {
                tx.execute(
                    "INSERT INTO plan (key, value) VALUES (?1, ?2)",
                    rusqlite::params![key, value],
                )
                .map_err(db_error(&path))?;
            }
            tx.commit().map_err(db_error(&path))?;
        }
        check_schema(&conn, &path)?;
        check_binding(&conn, &path, manifest)?;
        Ok(RecordWriter {
            conn,
            path,
            pending: Vec::new(),
            last_commit: Instant::now(),
        })
    }

    /// Adds a record; the batch is committed when it is full or old enough.
    pub fn push(&mut self, record: &QuadrupleRecord) -> Result<(), StoreError> {
        let text = record_text(record, &self.path)?;
        self.pending.push((key(record.index, &self.path)?, text));
        if self.pending.len() >= BATCH_RECORDS || self.last_commit.elapsed() >= BATCH_TIME {
            self.commit()?;
        }
        Ok(())
    }

    /// Commits the pending records in one transaction.
    pub fn commit(&mut self) -> Result<(), StoreError> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let path = self.path.clone();
        let tx = self.conn.transaction().map_err(db_error(&path))?;
        {
            let mut insert = tx
                .prepare_cached(
                    "INSERT OR REPLACE INTO records (quadruple, record) VALUES (?1, ?2)",
                )
                .map_err(db_error(&path))?;
            for (quadruple, text) in self.pending.drain(..) {
                insert
                    .execute(rusqlite::params![quadruple, text])
                    .map_err(db_error(&path))?;
            }
        }
        tx.commit().map_err(db_error(&path))?;
        self.last_commit = Instant::now();
        Ok(())
    }

    /// Makes the database hold exactly these records for their quadruples (a row that
    /// differs is replaced, a missing one added), in one transaction.
    pub fn store_all(
        &mut self,
        records: &BTreeMap<u64, QuadrupleRecord>,
    ) -> Result<(), StoreError> {
        self.commit()?;
        let path = self.path.clone();
        let tx = self.conn.transaction().map_err(db_error(&path))?;
        {
            let mut select = tx
                .prepare_cached("SELECT record FROM records WHERE quadruple = ?1")
                .map_err(db_error(&path))?;
            let mut insert = tx
                .prepare_cached(
                    "INSERT OR REPLACE INTO records (quadruple, record) VALUES (?1, ?2)",
                )
                .map_err(db_error(&path))?;
            for record in records.values() {
                let quadruple = key(record.index, &path)?;
                let text = record_text(record, &path)?;
                let present: Option<String> = select
                    .query_row([quadruple], |row| row.get(0))
                    .map(Some)
                    .or_else(|e| match e {
                        rusqlite::Error::QueryReturnedNoRows => Ok(None),
                        e => Err(e),
                    })
                    .map_err(db_error(&path))?;
                if present.as_deref() != Some(text.as_str()) {
                    insert
                        .execute(rusqlite::params![quadruple, text])
                        .map_err(db_error(&path))?;
                }
            }
        }
        tx.commit().map_err(db_error(&path))
    }
}

/// The records of several directories of the same run, merged: equal manifests are
/// required, every directory's records are those of [`audited_records`] for `object`, and a
/// quadruple present twice must have equal records.
pub fn merge_records(
    dirs: &[PathBuf],
    object: &Object,
) -> Result<(Manifest, BTreeMap<u64, QuadrupleRecord>), StoreError> {
    merge_with(dirs, |dir, manifest| audited_records(dir, manifest, object))
}

/// [`merge_records`] with the records of each directory read by `read`.
fn merge_with(
    dirs: &[PathBuf],
    read: impl Fn(&Path, &Manifest) -> Result<BTreeMap<u64, QuadrupleRecord>, StoreError>,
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
        }
        let records = read(dir, &present)?;
        manifest.get_or_insert(present);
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
            pyramids: "full".to_string(),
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

    fn write(dir: &Path, records: &[QuadrupleRecord]) {
        let mut writer = RecordWriter::open(dir, &manifest()).unwrap();
        for r in records {
            writer.push(r).unwrap();
        }
        writer.commit().unwrap();
    }

    #[test]
    fn records_written_are_read_back_and_merged() {
        let a = temp_dir("a");
        let b = temp_dir("b");
        prepare(&a, &manifest()).unwrap();
        prepare(&b, &manifest()).unwrap();
        write(&a, &[record(0), record(2)]);
        write(&b, &[record(1), record(2)]);
        let read = read_records(&a, &manifest()).unwrap();
        assert_eq!(read.keys().copied().collect::<Vec<_>>(), vec![0, 2]);
        assert_eq!(read[&2], record(2));
        let (m, records) = merge_with(&[a.clone(), b.clone()], read_records).unwrap();
        assert_eq!(m, manifest());
        assert_eq!(records.keys().copied().collect::<Vec<_>>(), vec![0, 1, 2]);
        let mut other = record(2);
        other.p3 = P3Record::Fails {
            largest_mu: None,
            reason: "another".to_string(),
            tilt: None,
        };
        write(&b, &[other.clone()]);
        assert_eq!(read_records(&b, &manifest()).unwrap()[&2], other);
        assert!(matches!(
            merge_with(&[a.clone(), b.clone()], read_records),
            Err(StoreError::Conflict { quadruple: 2, .. })
        ));
        // store_all makes the rows equal to the records given, and leaves the others.
        RecordWriter::open(&b, &manifest())
            .unwrap()
            .store_all(&BTreeMap::from([(2, record(2)), (3, record(3))]))
            .unwrap();
        let read = read_records(&b, &manifest()).unwrap();
        assert_eq!(read.keys().copied().collect::<Vec<_>>(), vec![1, 2, 3]);
        assert_eq!(read[&2], record(2));
        let _ = fs::remove_dir_all(&a);
        let _ = fs::remove_dir_all(&b);
    }

    #[test]
    fn a_batch_is_committed_when_full_and_pending_records_are_not_visible() {
        let dir = temp_dir("batch");
        prepare(&dir, &manifest()).unwrap();
        let mut writer = RecordWriter::open(&dir, &manifest()).unwrap();
        writer.push(&record(0)).unwrap();
        assert!(read_records(&dir, &manifest()).unwrap().is_empty());
        writer.commit().unwrap();
        assert_eq!(read_records(&dir, &manifest()).unwrap().len(), 1);
        // BATCH_RECORDS pushes commit by themselves (indices need not be quadruples of the
        // manifest here: they are only read back by count).
        for _ in 0..BATCH_RECORDS {
            writer.push(&record(1)).unwrap();
        }
        assert_eq!(read_records(&dir, &manifest()).unwrap().len(), 2);
        drop(writer);
        let _ = fs::remove_dir_all(&dir);
    }

    /// A records database with `sql` run on it after it is created by plan's writer.
    fn tampered(name: &str, sql: &str) -> PathBuf {
        let dir = temp_dir(name);
        prepare(&dir, &manifest()).unwrap();
        write(&dir, &[record(0), record(1)]);
        let conn = Connection::open(records_path(&dir)).unwrap();
        conn.execute_batch(sql).unwrap();
        drop(conn);
        dir
    }

    #[test]
    fn tampered_databases_are_refused_with_the_reason() {
        let cases: [(&str, &str, &str); 15] = [
            (
                "bound-mu",
                "UPDATE plan SET value = '1/4' WHERE key = 'mu';",
                "the records were planned with mu = 1/4, but this run's manifest says mu = 1/2: \
                 they belong to another run",
            ),
            (
                "bound-object",
                "UPDATE plan SET value = 'ff' WHERE key = 'object_sha256';",
                "planned with object_sha256 = ff, but this run's manifest says object_sha256 = 00",
            ),
            (
                "unbound",
                "DELETE FROM plan WHERE key = 'cone';",
                "no 'cone' in its plan table",
            ),
            (
                "bound-extra",
                "INSERT INTO plan VALUES ('seed', '7');",
                "a field 'seed' that plan does not write",
            ),
            (
                "no-plan",
                "DROP TABLE plan;",
                "the table 'plan' is missing or is not the one plan creates",
            ),
            (
                "schema-1",
                "PRAGMA user_version = 1;",
                "records schema version 1, whose records are not bound to their run",
            ),
            (
                "app",
                "PRAGMA application_id = 7;",
                "not a certify-grasp records database (application id 0x7)",
            ),
            (
                "schema",
                "PRAGMA user_version = 9;",
                "records schema version 9",
            ),
            (
                "table",
                "DROP TABLE records; CREATE TABLE records (quadruple INTEGER, record TEXT);",
                "the table 'records' is missing or is not the one plan creates",
            ),
            (
                "view",
                "DROP TABLE records; CREATE VIEW records AS SELECT 0 AS quadruple, 'x' AS record;",
                "missing or is not the one plan creates",
            ),
            (
                "json",
                "UPDATE records SET record = '{\"index\": 0' WHERE quadruple = 0;",
                "quadruple 0: EOF while parsing",
            ),
            (
                "text",
                "UPDATE records SET record = 'x' WHERE quadruple = 1; \
                 UPDATE records SET quadruple = 5 WHERE quadruple = 1;",
                "quadruple 5: expected value",
            ),
            (
                "moved",
                "UPDATE records SET quadruple = 7 WHERE quadruple = 1;",
                "quadruple 7: holds the record of quadruple 1",
            ),
            (
                "negative",
                "UPDATE records SET quadruple = -1 WHERE quadruple = 1;",
                "quadruple -1: holds the record of quadruple 1",
            ),
            (
                "faces",
                "UPDATE records SET record = replace(record, '[0,1,2,3]', '[0,1,2,9]') \
                 WHERE quadruple = 0;",
                "quadruple 0: faces [0, 1, 2, 9] are not four increasing face indices below \
                 the face count 6",
            ),
        ];
        for (name, sql, says) in cases {
            let dir = tampered(name, sql);
            let e = read_records(&dir, &manifest()).unwrap_err().to_string();
            assert!(e.contains(RECORDS_FILE) && e.contains(says), "{name}: {e}");
            let e = merge_with(std::slice::from_ref(&dir), read_records)
                .unwrap_err()
                .to_string();
            assert!(e.contains(says), "{name}: {e}");
            let _ = fs::remove_dir_all(&dir);
        }
        // Not a database at all, a directory, none.
        let dir = temp_dir("garbage");
        prepare(&dir, &manifest()).unwrap();
        fs::write(records_path(&dir), b"not a database, just text".repeat(100)).unwrap();
        let e = read_records(&dir, &manifest()).unwrap_err().to_string();
        assert!(
            e.contains("records database: file is not a database"),
            "{e}"
        );
        assert!(RecordWriter::open(&dir, &manifest()).is_err());
        fs::remove_file(records_path(&dir)).unwrap();
        let cube = crate::grasp::faces::load_object(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/cube.off"),
        )
        .unwrap();
        assert!(resumable_records(&dir, &manifest(), &cube)
            .unwrap()
            .is_empty());
        let e = read_records(&dir, &manifest()).unwrap_err().to_string();
        assert!(e.contains("No such file"), "{e}");
        fs::create_dir(records_path(&dir)).unwrap();
        let e = read_records(&dir, &manifest()).unwrap_err().to_string();
        assert!(e.contains("a directory, not a regular file"), "{e}");
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn stale_temporary_files_are_removed() {
        let dir = temp_dir("stale");
        prepare(&dir, &manifest()).unwrap();
        fs::create_dir_all(dir.join("regions")).unwrap();
        fs::write(dir.join(".result.json.tmp-99"), "{").unwrap();
        fs::write(dir.join("regions/.region-0001.json.tmp-99"), "{").unwrap();
        fs::write(dir.join("regions/region-0001.json"), "{}").unwrap();
        assert_eq!(remove_stale_temporaries(&dir).unwrap(), 2);
        assert!(dir.join("regions/region-0001.json").exists());
        assert!(dir.join("manifest.json").exists());
        assert_eq!(remove_stale_temporaries(&dir).unwrap(), 0);
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn manifests_and_records_plan_cannot_write_are_refused() {
        assert_eq!(check_manifest(&manifest()), Ok(()));
        type Edit<T> = (fn(&mut T), &'static str);
        let edits: [Edit<Manifest>; 9] = [
            (|m| m.version = 1, "version 1 of the plan directory layout;"),
            (|m| m.version = 2, "version 2 of the plan directory layout;"),
            (|m| m.version = 4, "version 4"),
            (
                |m| m.pyramids = "auto".into(),
                "unknown pyramid mode 'auto'",
            ),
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
                    tilted: false,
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
                "in a run with --pyramids full",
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
