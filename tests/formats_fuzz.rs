//! Fuzzing the contact, claims, quality claims and region claims readers with mutations of the corpus
//! files: byte-level (replace, insert, delete, truncate) and structured (a JSON node
//! replaced by a hostile value, a field removed or added). Every input must give a typed
//! error with a message, or a success: never a panic. The case counts are bounded for CI;
//! `PROPTEST_CASES=20000 cargo test --test formats_fuzz` runs a longer campaign.

use certify_grasp::formats::claims::{claims_of_record, ClaimsFileRecord};
use certify_grasp::formats::contacts::{contact_file_grasp, ContactFileRecord};
use certify_grasp::formats::quality_claims::{quality_claims_of_record, QualityClaimsFileRecord};
use certify_grasp::formats::region_claims::{region_claims_of_record, RegionClaimsFileRecord};
use certify_grasp::formats::{from_text, from_value, FormatError};
use proptest::prelude::*;
use serde_json::Value;
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug)]
enum Kind {
    Contacts,
    Claims,
    Regions,
    Quality,
}

/// The corpus files of each format, with the directory their relative paths start from.
fn corpus() -> Vec<(Kind, PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let mut files = Vec::new();
    for (kind, dir) in [
        (Kind::Contacts, "grasps"),
        (Kind::Claims, "claims"),
        (Kind::Regions, "claims/regions"),
        (Kind::Quality, "claims/quality"),
    ] {
        let dir = root.join(dir);
        let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "json"))
            .collect();
        paths.sort();
        for p in paths {
            files.push((kind, dir.clone(), std::fs::read_to_string(&p).unwrap()));
        }
    }
    assert!(files.len() >= 10, "the corpus has {} files", files.len());
    files
}

/// Parses `text` as a file of `kind`, the way the command line does (text) or the Python
/// bindings do (a JSON value); the two must agree on success or failure.
fn parse(kind: Kind, base: &Path, text: &str) -> Result<(), FormatError> {
    let from_text_result = from_text_any(kind, text).and_then(|r| build(base, r));
    if let Ok(value) = serde_json::from_str::<Value>(text) {
        let from_value_result = from_value_any(kind, value).and_then(|r| build(base, r));
        assert_eq!(
            from_text_result.is_ok(),
            from_value_result.is_ok(),
            "text: {from_text_result:?}, value: {from_value_result:?}"
        );
    }
    from_text_result
}

enum Record {
    Contacts(Box<ContactFileRecord>),
    Claims(ClaimsFileRecord),
    Regions(RegionClaimsFileRecord),
    Quality(Box<QualityClaimsFileRecord>),
}

fn from_text_any(kind: Kind, text: &str) -> Result<Record, FormatError> {
    Ok(match kind {
        Kind::Contacts => Record::Contacts(Box::new(from_text(text)?)),
        Kind::Claims => Record::Claims(from_text(text)?),
        Kind::Regions => Record::Regions(from_text(text)?),
        Kind::Quality => Record::Quality(Box::new(from_text(text)?)),
    })
}

fn from_value_any(kind: Kind, value: Value) -> Result<Record, FormatError> {
    Ok(match kind {
        Kind::Contacts => Record::Contacts(Box::new(from_value(value)?)),
        Kind::Claims => Record::Claims(from_value(value)?),
        Kind::Regions => Record::Regions(from_value(value)?),
        Kind::Quality => Record::Quality(Box::new(from_value(value)?)),
    })
}

fn build(base: &Path, record: Record) -> Result<(), FormatError> {
    match record {
        Record::Contacts(r) => contact_file_grasp(&r, base).map(|_| ()),
        Record::Claims(r) => claims_of_record(&r, base).map(|_| ()),
        Record::Regions(r) => region_claims_of_record(r, base).map(|_| ()),
        Record::Quality(r) => quality_claims_of_record(&r, base).map(|_| ()),
    }
}

fn check(kind: Kind, base: &Path, text: &str) {
    if let Err(e) = parse(kind, base, text) {
        assert!(!e.message.is_empty(), "an error without a message: {e:?}");
    }
}

/// Every node of a JSON value, by a path of child positions.
fn nodes(value: &Value, path: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    out.push(path.clone());
    let children: Vec<&Value> = match value {
        Value::Array(a) => a.iter().collect(),
        Value::Object(o) => o.values().collect(),
        _ => Vec::new(),
    };
    for (i, child) in children.into_iter().enumerate() {
        path.push(i);
        nodes(child, path, out);
        path.pop();
    }
}

fn node_mut<'a>(value: &'a mut Value, path: &[usize]) -> &'a mut Value {
    match path.split_first() {
        None => value,
        Some((&i, rest)) => match value {
            Value::Array(a) => node_mut(&mut a[i], rest),
            Value::Object(o) => node_mut(o.values_mut().nth(i).unwrap(), rest),
            _ => unreachable!("paths come from nodes()"),
        },
    }
}

/// Hostile replacements for a JSON node.
fn hostile(choice: usize) -> Value {
    let v = |s: &str| serde_json::from_str::<Value>(s).unwrap();
    let all = [
        v("null"),
        v("true"),
        v("0.5"),
        v("-1"),
        v("0"),
        v("3"),
        v("65"),
        v("18446744073709551615"),
        v("-9223372036854775808"),
        v("\"\""),
        v("\"1/0\""),
        v("\"1e99999\""),
        v("\"-1e-10000\""),
        v("\"abc\""),
        v("\"++-+\""),
        v("\"force-closure\""),
        v("[]"),
        v("[[], [], [], []]"),
        v("[0, 0, 0]"),
        v("[\"1\", \"0\", \"0\"]"),
        v("{}"),
        v("{\"unknown\": 1}"),
        v(&format!("{}1{}", "[".repeat(40), "]".repeat(40))),
        v("\"../objects/does-not-exist.off\""),
        v("\"../objects/cube.off\""),
    ];
    all[choice % all.len()].clone()
}

/// A structured mutation: replace node `at` by a hostile value, or drop or add a field of
/// it when it is an object.
fn mutate(value: &mut Value, at: usize, op: usize, choice: usize) {
    let mut all = Vec::new();
    nodes(value, &mut Vec::new(), &mut all);
    let path = &all[at % all.len()];
    let node = node_mut(value, path);
    match (op % 4, &mut *node) {
        (1, Value::Object(o)) if !o.is_empty() => {
            let key = o.keys().nth(choice % o.len()).unwrap().clone();
            o.remove(&key);
        }
        (2, Value::Object(o)) => {
            o.insert(format!("extra{choice}"), hostile(choice));
        }
        (3, Value::Array(a)) if !a.is_empty() => {
            let last = a[a.len() - 1].clone();
            a.push(last);
        }
        _ => *node = hostile(choice),
    }
}

fn config(cases: u32) -> ProptestConfig {
    // PROPTEST_CASES in the environment overrides the bounded CI count.
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        cases,
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

#[test]
fn the_corpus_files_parse() {
    for (kind, base, text) in corpus() {
        parse(kind, &base, &text).unwrap_or_else(|e| panic!("{kind:?}: {e}"));
    }
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn byte_mutations_give_an_error_or_a_success(
        file in any::<prop::sample::Index>(),
        edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>(), 0..4u8), 1..6),
    ) {
        let files = corpus();
        let (kind, base, text) = &files[file.index(files.len())];
        let mut bytes = text.as_bytes().to_vec();
        for (at, byte, op) in edits {
            let i = at.index(bytes.len().max(1)).min(bytes.len());
            match op {
                0 if i < bytes.len() => bytes[i] = byte,
                1 => bytes.insert(i, byte),
                2 if i < bytes.len() => { bytes.remove(i); }
                _ => bytes.truncate(i),
            }
        }
        check(*kind, base, &String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn structured_mutations_give_an_error_or_a_success(
        file in any::<prop::sample::Index>(),
        edits in prop::collection::vec((any::<usize>(), any::<usize>(), any::<usize>()), 1..4),
    ) {
        let files = corpus();
        let (kind, base, text) = &files[file.index(files.len())];
        let mut value: Value = serde_json::from_str(text).unwrap();
        for (at, op, choice) in edits {
            mutate(&mut value, at, op, choice);
        }
        check(*kind, base, &serde_json::to_string(&value).unwrap());
    }
}
