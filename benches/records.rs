//! The plan directory's records: the SQLite database (`plan::store::RecordWriter`: WAL, one
//! transaction per batch) against the layout it replaced (one pretty JSON file per
//! quadruple, written to a temporary file, synced and renamed), side by side on the same
//! records: records per second written, bytes per record (on disk and apparent), and
//! records per second read back and checked (`store::read_records`).
//!
//! The records are real: the tetrahedron's one quadruple planned at mu = 1/4 (16 patterns,
//! five regions) and one that fails P3, copied to the indices of a 40-face object, one
//! planned record per 100 (about the share of the corpus objects at mu = 1/8).
//!
//! `cargo bench --bench records` (`-- N` for N records, default 20,000).

use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::quadruples::quadruples;
use certify_grasp::plan::record::{P3Record, QuadrupleRecord};
use certify_grasp::plan::store::{self, Manifest, RecordWriter};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const FACES: usize = 40;

fn records(n: usize) -> Vec<QuadrupleRecord> {
    let object = certify_grasp::plan::stages::load_object(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/corpus/objects/tetrahedron.off"
    )))
    .expect("the tetrahedron");
    let options = PlanOptions {
        mu: certify_grasp::num::Q::new(1, 4).unwrap(),
        cone: 4,
        weights: certify_grasp::regions::box_lp::Weights::default(),
        method: certify_grasp::polytope::projection::Method::Tuple,
        pyramids: PyramidMode::Full,
        rows: certify_grasp::regions::box_lp::VertexRows::All,
        hint: certify_grasp::regions::solve::Hint::Float,
    };
    let planned = plan_quadruple(&object, 0, [0, 1, 2, 3], &options)
        .expect("the tetrahedron plans")
        .record;
    let failed = QuadrupleRecord {
        index: 0,
        faces: [0, 1, 2, 3],
        p3: P3Record::Fails {
            largest_mu: Some(certify_grasp::num::Q::new(1141, 4096).unwrap()),
            reason: "edges (0, 2, 1, 3) of the four pyramids do not positively span R^3"
                .to_string(),
            tilt: None,
        },
        patterns: Vec::new(),
    };
    quadruples(FACES)
        .take(n)
        .enumerate()
        .map(|(i, faces)| {
            let mut r = if i % 100 == 0 {
                planned.clone()
            } else {
                failed.clone()
            };
            r.index = i as u64;
            r.faces = faces;
            r
        })
        .collect()
}

/// Bytes on disk (allocated blocks) and apparent bytes of the files under `dir`.
fn bytes(dir: &Path) -> (u64, u64) {
    use std::os::unix::fs::MetadataExt;
    let mut disk = 0;
    let mut apparent = 0;
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let entry = entry.unwrap();
            let meta = entry.metadata().unwrap();
            if meta.is_dir() {
                stack.push(entry.path());
            } else {
                disk += meta.blocks() * 512;
                apparent += meta.len();
            }
        }
    }
    (disk, apparent)
}

/// The old layout: `quadruples/q-NNNNNN.json`, each written whole (temporary file, sync,
/// rename), as plan did before the database.
fn write_files(dir: &Path, records: &[QuadrupleRecord]) {
    let folder = dir.join("quadruples");
    std::fs::create_dir_all(&folder).unwrap();
    for r in records {
        let path = folder.join(format!("q-{:06}.json", r.index));
        let temp = folder.join(format!(".q-{:06}.json.tmp", r.index));
        let mut file = std::fs::File::create(&temp).unwrap();
        file.write_all(&store::to_json_bytes(r)).unwrap();
        file.sync_all().unwrap();
        drop(file);
        std::fs::rename(&temp, &path).unwrap();
    }
}

fn read_files(dir: &Path, manifest: &Manifest) -> usize {
    let mut n = 0;
    for entry in std::fs::read_dir(dir.join("quadruples")).unwrap() {
        let bytes = std::fs::read(entry.unwrap().path()).unwrap();
        let record: QuadrupleRecord = serde_json::from_slice(&bytes).unwrap();
        store::check_record(&record, manifest).unwrap();
        n += 1;
    }
    n
}

fn manifest() -> Manifest {
    let count = certify_grasp::plan::quadruples::quadruple_count(FACES).unwrap_or(0) as u64;
    Manifest {
        format: store::MANIFEST_FORMAT.to_string(),
        version: store::MANIFEST_VERSION,
        object: "object.off".to_string(),
        object_sha256: "00".to_string(),
        faces: FACES,
        quadruples: count,
        mu: certify_grasp::num::Q::new(1, 4).unwrap(),
        cone: 4,
        method: "tuple".to_string(),
        wu: certify_grasp::num::Q::new(1, 2).unwrap(),
        wv: certify_grasp::num::Q::new(1, 2).unwrap(),
        pyramids: "full".to_string(),
        float: false,
    }
}

fn per_second(n: usize, d: Duration) -> String {
    format!("{:.0}", n as f64 / d.as_secs_f64())
}

fn main() {
    let n: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(20_000);
    let records = records(n);
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/records-bench");
    let _ = std::fs::remove_dir_all(&root);
    let files_dir = root.join("files");
    let db_dir = root.join("db");
    std::fs::create_dir_all(&db_dir).unwrap();

    let start = Instant::now();
    write_files(&files_dir, &records);
    let files_write = start.elapsed();
    let start = Instant::now();
    assert_eq!(read_files(&files_dir, &manifest()), n);
    let files_read = start.elapsed();

    let start = Instant::now();
    let mut writer = RecordWriter::open(&db_dir, &manifest()).unwrap();
    for r in &records {
        writer.push(r).unwrap();
    }
    writer.commit().unwrap();
    drop(writer);
    let db_write = start.elapsed();
    let start = Instant::now();
    assert_eq!(store::read_records(&db_dir, &manifest()).unwrap().len(), n);
    let db_read = start.elapsed();

    let (files_disk, files_apparent) = bytes(&files_dir);
    let (db_disk, db_apparent) = bytes(&db_dir);
    let per = |b: u64| b / n as u64;
    println!("{n} records (one in 100 planned with 16 patterns and 5 regions)");
    println!("| layout | write records/s | read and check records/s | bytes/record on disk | apparent bytes/record |");
    println!("|---|---|---|---|---|");
    println!(
        "| one JSON file per record | {} | {} | {} | {} |",
        per_second(n, files_write),
        per_second(n, files_read),
        per(files_disk),
        per(files_apparent)
    );
    println!(
        "| records.sqlite | {} | {} | {} | {} |",
        per_second(n, db_write),
        per_second(n, db_read),
        per(db_disk),
        per(db_apparent)
    );
}
