//! The proof reader and checker against byte-level mutations of the golden proofs (a
//! region proof and a grasp verdict): every mutated file is read and checked, and gives a
//! report, a rejection or a read error, never a panic. A mutated region proof that is still
//! VERIFIED must claim exactly what the golden claims (a byte in whitespace, or in a number
//! the claim does not depend on, may change without changing the claim). The object's file
//! name is where to find it, not part of the claim (the claim binds the object by its hash),
//! so the report's object line is compared without the name.

mod proof_support;

use certify_grasp::check::check_proof;
use certify_grasp::proof::read_proof;
use proof_support::*;
use proptest::prelude::*;

/// The report's lines with the object's file name left out of its "object:" line (the
/// format and hash after the name stay).
fn claim_lines(lines: Vec<String>) -> Vec<String> {
    lines
        .into_iter()
        .map(
            |line| match (line.strip_prefix("object: "), line.rfind(" (")) {
                (Some(_), Some(at)) => format!("object:{}", &line[at..]),
                _ => line,
            },
        )
        .collect()
}

fn golden_report() -> Vec<String> {
    let bytes = std::fs::read(repo(GOLDEN)).unwrap();
    let proof = read_proof(&bytes).unwrap();
    let object = std::fs::read(repo(OBJECT)).unwrap();
    check_proof(&proof, Some(&object)).unwrap().lines
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn mutated_proofs_are_checked_or_refused_never_a_panic(
        verdict in any::<bool>(),
        edits in proptest::collection::vec(
            (any::<usize>(), prop_oneof![any::<u8>(), Just(b'"'), Just(b'0'), Just(b'-'),
                Just(b'/'), Just(b'1'), Just(b']'), Just(b',')], any::<bool>()),
            1..4,
        ),
    ) {
        let name = if verdict { "proofs/grasp-cube-one-face.proof.json" } else { GOLDEN };
        let mut bytes = std::fs::read(repo(name)).unwrap();
        for (at, b, insert) in edits {
            let at = at % bytes.len();
            if insert { bytes.insert(at, b) } else { bytes[at] = b }
        }
        let object = std::fs::read(repo(if verdict { "corpus/objects/cube.off" } else { OBJECT }))
            .unwrap();
        if let Ok(proof) = read_proof(&bytes) {
            if let Ok(report) = check_proof(&proof, Some(&object)) {
                if !verdict {
                    prop_assert_eq!(claim_lines(report.lines), claim_lines(golden_report()));
                }
            }
        }
    }
}
