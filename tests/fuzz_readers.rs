//! Fuzzing every reader on mutations of the corpus: byte-level (flip, insert, delete,
//! duplicate, truncate) and structured (a token replaced by an awkward number, a line
//! deleted, duplicated or moved). Each input must give a typed error or a success, never a
//! panic; a mesh that reads must pass or fail the topology checks the same way.
//!
//! `FUZZ_CASES` sets the number of inputs per reader (default 512, which keeps this file
//! at a few seconds); `FUZZ_CASES=20000 cargo test --release --test fuzz_readers` is the
//! longer run described in the README. Found failures are kept in
//! `tests/fuzz_readers.proptest-regressions` and replayed first.

use certify_grasp::cli::render::{drawable, parse_view, render_svg};
use certify_grasp::grasp::faces::{build_object, load_object};
use certify_grasp::grasp::mesh::{parse_mesh, Format};
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use certify_grasp::plan::pipeline::{plan_quadruple, PlanOptions};
use certify_grasp::plan::pyramids::PyramidMode;
use certify_grasp::plan::record::QuadrupleRecord;
use certify_grasp::plan::store::{check_manifest, check_record, Manifest, MANIFEST_VERSION};
use certify_grasp::polytope::cdd::{read_ext, read_ine};
use certify_grasp::proof::read_proof;
use certify_grasp::regions::box_lp::{VertexRows, Weights};
use certify_grasp::regions::ranking::{rank, PlanResult, Selection};
use certify_grasp::regions::solve::Hint;
use proptest::prelude::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(512)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        max_shrink_iters: 200,
        ..ProptestConfig::default()
    }
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// The files of `dirs` whose names end with one of `extensions`, sorted, with their bytes.
fn corpus(dirs: &[&str], extensions: &[&str]) -> Vec<(String, Vec<u8>)> {
    let mut files = Vec::new();
    for dir in dirs {
        for entry in std::fs::read_dir(repo(dir)).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if extensions.iter().any(|e| name.ends_with(e)) {
                files.push((name, std::fs::read(&path).unwrap()));
            }
        }
    }
    files.sort();
    assert!(!files.is_empty(), "no corpus files in {dirs:?}");
    files
}

/// Numbers and tokens that readers find awkward.
const AWKWARD: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "3",
    "255",
    "256",
    "-129",
    "65536",
    "2147483647",
    "2147483648",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "9223372036854775808",
    "99999999999999999999999999",
    "1e10000",
    "1e10001",
    "1e-10001",
    "-1e99999999999999999999",
    "1/0",
    "0/0",
    "1/3",
    "-7/2",
    "0.1",
    ".5",
    "5.",
    "1e",
    "e5",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "x",
    "",
    "#",
    "/",
    "//",
    "1//2",
    "3/x/",
    "1/2/3/4",
    "end",
    "begin",
    "endsolid",
    "solid",
    "facet",
    "vertex",
    "endloop",
    "outer",
    "loop",
    "end_header",
    "element",
    "property",
    "list",
    "f",
    "v",
    "vn",
    "vt",
    "l",
    "OFF",
    "ply",
    "\u{feff}",
    "\u{0}",
    "\u{7f}",
    "é",
];

/// One mutation of a byte string: its kind and parameters (positions are taken modulo the
/// length when applied).
#[derive(Clone, Debug)]
enum Mutation {
    Flip(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize),
    Truncate(usize),
    /// Replace the k-th white-space separated token by an awkward one.
    Token(usize, usize),
    /// Delete, duplicate or move the k-th line (0, 1, 2: which).
    Line(usize, u8, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(at, b)| Mutation::Flip(at, b)),
        (any::<usize>(), prop::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(at, bytes)| Mutation::Insert(at, bytes)),
        (any::<usize>(), 1usize..64).prop_map(|(at, n)| Mutation::Delete(at, n)),
        (any::<usize>(), 1usize..256).prop_map(|(at, n)| Mutation::Duplicate(at, n)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 0..AWKWARD.len()).prop_map(|(k, t)| Mutation::Token(k, t)),
        (any::<usize>(), 0u8..3, any::<usize>()).prop_map(|(k, w, to)| Mutation::Line(k, w, to)),
    ]
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    let len = bytes.len();
    let at = |p: usize| if len == 0 { 0 } else { p % (len + 1) };
    match m {
        Mutation::Flip(p, b) if len > 0 => bytes[p % len] ^= b | 1,
        Mutation::Flip(..) => {}
        Mutation::Insert(p, new) => {
            let p = at(*p);
            bytes.splice(p..p, new.iter().copied());
        }
        Mutation::Delete(p, n) => {
            let p = at(*p).min(len);
            bytes.drain(p..(p + n).min(len));
        }
        Mutation::Duplicate(p, n) => {
            let p = at(*p).min(len);
            let copy: Vec<u8> = bytes[p..(p + n).min(len)].to_vec();
            bytes.splice(p..p, copy);
        }
        Mutation::Truncate(p) => bytes.truncate(at(*p)),
        Mutation::Token(k, t) => {
            let spans = token_spans(bytes);
            if !spans.is_empty() {
                let (s, e) = spans[k % spans.len()];
                bytes.splice(s..e, AWKWARD[*t].bytes());
            }
        }
        Mutation::Line(k, which, to) => {
            let mut lines: Vec<Vec<u8>> =
                bytes.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
            let n = lines.len();
            let k = k % n;
            match which {
                0 => {
                    lines.remove(k);
                }
                1 => {
                    let copy = lines[k].clone();
                    lines.insert(k, copy);
                }
                _ => {
                    let line = lines.remove(k);
                    lines.insert(to % n, line);
                }
            }
            *bytes = lines.join(&b'\n');
        }
    }
}

/// The byte ranges of the white-space separated tokens.
fn token_spans(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut start = None;
    for (i, b) in bytes.iter().enumerate() {
        match (b.is_ascii_whitespace(), start) {
            (false, None) => start = Some(i),
            (true, Some(s)) => {
                spans.push((s, i));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        spans.push((s, bytes.len()));
    }
    spans
}

/// A corpus file (by position) with up to four mutations applied.
fn mutated(files: usize) -> impl Strategy<Value = (usize, Vec<Mutation>)> {
    (0..files, prop::collection::vec(mutation(), 1..5))
}

fn mutate(files: &[(String, Vec<u8>)], which: usize, mutations: &[Mutation]) -> (String, Vec<u8>) {
    let (name, bytes) = &files[which];
    let mut bytes = bytes.clone();
    for m in mutations {
        apply(&mut bytes, m);
    }
    (name.clone(), bytes)
}

fn mesh_corpus() -> &'static Vec<(String, Vec<u8>)> {
    static FILES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    FILES.get_or_init(|| {
        corpus(
            &["corpus/objects", "corpus/broken"],
            &[".off", ".obj", ".stl", ".ply"],
        )
    })
}

/// Reads mesh bytes as the format of `name` and builds the object: any outcome but a panic.
fn read_and_build(name: &str, bytes: &[u8]) -> Result<Object, String> {
    let format = Format::of_path(Path::new(name)).map_err(|e| e.to_string())?;
    let raw = parse_mesh(format, bytes).map_err(|e| e.to_string())?;
    build_object(raw).map_err(|e| e.to_string())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn meshes_give_an_object_or_an_error((which, mutations) in mutated(mesh_corpus().len())) {
        let (name, bytes) = mutate(mesh_corpus(), which, &mutations);
        if let Err(message) = read_and_build(&name, &bytes) {
            prop_assert!(!message.is_empty());
        }
        // The same bytes read as every other format: still no panic.
        for other in ["x.off", "x.obj", "x.stl", "x.ply"] {
            let _ = read_and_build(other, &bytes);
        }
    }

    #[test]
    fn cdd_files_give_a_polytope_or_an_error((which, mutations) in mutated(ine_corpus().len())) {
        let (_, bytes) = mutate(ine_corpus(), which, &mutations);
        let text = String::from_utf8_lossy(&bytes);
        if let Err(e) = read_ine(&text) {
            prop_assert!(e.line >= 1, "{e}");
        }
        let _ = read_ext(&text);
    }

    #[test]
    fn proofs_parse_or_give_an_error((which, mutations) in mutated(proof_corpus().len())) {
        let (_, bytes) = mutate(proof_corpus(), which, &mutations);
        if let Err(e) = read_proof(&bytes) {
            prop_assert!(!e.to_string().is_empty());
        }
    }

    #[test]
    fn plan_records_are_checked_before_use((which, mutations) in mutated(2)) {
        let plan = plan();
        let files = [
            ("record".to_string(), plan.record_json.clone()),
            ("manifest".to_string(), plan.manifest_json.clone()),
        ];
        let (name, bytes) = mutate(&files, which, &mutations);
        if name == "manifest" {
            if let Ok(manifest) = serde_json::from_slice::<Manifest>(&bytes) {
                let _ = check_manifest(&manifest);
            }
        } else if let Ok(record) = serde_json::from_slice::<QuadrupleRecord>(&bytes) {
            if check_record(&record, &plan.manifest).is_ok() {
                // A record that passes can be ranked and drawn without a panic.
                let records = BTreeMap::from([(record.index, record)]);
                let result = rank(&plan.manifest, &records, &plan.object, &Selection::default());
                for region in &result.regions {
                    if drawable(&plan.object, region).is_ok() {
                        let svg = render_svg(&plan.object, region, [-1.0, -0.6, -0.45]);
                        prop_assert!(!svg.contains("NaN"));
                    }
                }
            }
        }
    }

    #[test]
    fn render_draws_or_refuses(
        (which, mutations) in mutated(1),
        view in prop::collection::vec((0..AWKWARD.len(), -1000i64..1000), 1..5),
    ) {
        let plan = plan();
        let files = [("result".to_string(), plan.result_json.clone())];
        let (_, bytes) = mutate(&files, which, &mutations);
        let text: Vec<String> = view
            .iter()
            .map(|&(t, n)| if n % 3 == 0 { AWKWARD[t].to_string() } else { format!("{n}e{}", n % 400) })
            .collect();
        let view = parse_view(&text.join(",")).ok();
        if let Some(v) = view {
            prop_assert!(v.iter().all(|c| c.is_finite() && c.abs() <= 1.0), "{v:?}");
        }
        if let Ok(result) = serde_json::from_slice::<PlanResult>(&bytes) {
            for region in &result.regions {
                if drawable(&plan.object, region).is_ok() {
                    let svg = render_svg(&plan.object, region, view.unwrap_or([-1.0, -0.6, -0.45]));
                    prop_assert!(!svg.contains("NaN") && !svg.contains("inf"), "{}", text.join(","));
                }
            }
        }
    }
}

fn ine_corpus() -> &'static Vec<(String, Vec<u8>)> {
    static FILES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    FILES.get_or_init(|| corpus(&["corpus/polytopes"], &[".ine"]))
}

fn proof_corpus() -> &'static Vec<(String, Vec<u8>)> {
    static FILES: OnceLock<Vec<(String, Vec<u8>)>> = OnceLock::new();
    FILES.get_or_init(|| corpus(&["proofs", "proofs/rejected"], &[".json"]))
}

/// The tetrahedron planned once in this process: its object, manifest, record and result.
struct Plan {
    object: Object,
    manifest: Manifest,
    manifest_json: Vec<u8>,
    record_json: Vec<u8>,
    result_json: Vec<u8>,
}

fn plan() -> &'static Plan {
    static PLAN: OnceLock<Plan> = OnceLock::new();
    PLAN.get_or_init(|| {
        let object = load_object(&repo("corpus/objects/tetrahedron.off")).unwrap();
        let mu = Q::new(1, 4).unwrap();
        let options = PlanOptions {
            mu: mu.clone(),
            cone: 4,
            weights: Weights {
                wu: Q::new(1, 2).unwrap(),
                wv: Q::new(1, 2).unwrap(),
            },
            method: certify_grasp::polytope::projection::Method::Tuple,
            pyramids: PyramidMode::Full,
            rows: VertexRows::All,
            hint: Hint::None,
        };
        let record = plan_quadruple(&object, 0, [0, 1, 2, 3], &options)
            .unwrap()
            .record;
        let manifest = Manifest {
            format: "certify-grasp-plan".into(),
            version: MANIFEST_VERSION,
            object: "tetrahedron.off".into(),
            object_sha256: "00".into(),
            faces: 4,
            quadruples: 1,
            mu,
            cone: 4,
            method: "tuple".into(),
            wu: Q::new(1, 2).unwrap(),
            wv: Q::new(1, 2).unwrap(),
            pyramids: "full".into(),
            float: false,
        };
        check_manifest(&manifest).unwrap();
        check_record(&record, &manifest).unwrap();
        let records = BTreeMap::from([(0, record.clone())]);
        let result = rank(&manifest, &records, &object, &Selection::default());
        assert_eq!(result.regions.len(), 5);
        Plan {
            manifest_json: serde_json::to_vec_pretty(&manifest).unwrap(),
            record_json: serde_json::to_vec_pretty(&record).unwrap(),
            result_json: serde_json::to_vec_pretty(&result).unwrap(),
            object,
            manifest,
        }
    })
}
