//! The proof reader and checker against byte-level mutations of the golden proofs (a
//! region proof and a grasp verdict): every mutated file is read and checked, and gives a
//! report, a rejection or a read error, never a panic. A mutated region proof that is still
//! VERIFIED must claim no more than the golden claims: the same object (by hash: its file
//! name is only where to find it), faces, signs, m and kind of claim, a mu at least the
//! golden's (more friction certifies more) and every rectangle's intervals inside the
//! golden's (a sub-box of a region is a region). A byte in whitespace, or in a number the
//! claim does not depend on, may change without changing the claim; a smaller box or a
//! larger mu is a weaker claim that may well be true. A mutated grasp verdict that is still
//! VERIFIED may be about other contacts (a moved point, another direction), so its claim is
//! decided again from the contacts its report lists, by the planner's own verdict code
//! (`grasp::verdict::decide`, which the checker does not use), and must agree.

mod proof_support;

use certify_grasp::check::check_proof;
use certify_grasp::grasp::verdict::{decide, Verdict};
use certify_grasp::grasp::wrench::{Contact, Grasp};
use certify_grasp::linalg::Vec3;
use certify_grasp::num::Q;
use certify_grasp::proof::read_proof;
use certify_grasp::proof::types::grasp_claim;
use proof_support::*;
use proptest::prelude::*;

/// The report's object line with the file name left out (the format and hash after the
/// name stay; the format's " (" is the line's last).
fn without_name(line: &str) -> String {
    match (line.strip_prefix("object: "), line.rfind(" (")) {
        (Some(_), Some(at)) => format!("object:{}", &line[at..]),
        _ => line.to_string(),
    }
}

/// `(mu, m)` of a "mu = X, m = Y" line.
fn friction(line: &str) -> Option<(Q, String)> {
    let (mu, m) = line.strip_prefix("mu = ")?.split_once(", m = ")?;
    Some((Q::parse(mu).ok()?, m.to_string()))
}

/// The text before the intervals and the four ends of a "  contact i: face f, a in [lo,
/// hi], b in [lo, hi]" line.
fn contact(line: &str) -> Option<(String, [Q; 4])> {
    let (head, rest) = line.split_once(", a in [")?;
    let (a, rest) = rest.split_once("], b in [")?;
    let b = rest.strip_suffix(']')?;
    let ends = |text: &str| -> Option<(Q, Q)> {
        let (lo, hi) = text.split_once(", ")?;
        Some((Q::parse(lo).ok()?, Q::parse(hi).ok()?))
    };
    let ((a0, a1), (b0, b1)) = (ends(a)?, ends(b)?);
    Some((head.to_string(), [a0, a1, b0, b1]))
}

/// Why the mutated report claims more than (or other than) the golden one, if it does.
fn claims_more(mutated: &[String], golden: &[String]) -> Option<String> {
    if mutated.len() != golden.len() {
        return Some(format!("{} lines, not {}", mutated.len(), golden.len()));
    }
    for (m, g) in mutated.iter().zip(golden) {
        if g.trim_start().starts_with("corners ") && m.trim_start().starts_with("corners ") {
            continue; // the rectangle's corners, derived from the intervals checked below
        }
        let weaker = match (friction(g), friction(m), contact(g), contact(m)) {
            (Some((gm, gk)), Some((mm, mk)), _, _) => gk == mk && mm >= gm,
            (_, _, Some((gh, ge)), Some((mh, me))) => {
                gh == mh && me[0] >= ge[0] && me[1] <= ge[1] && me[2] >= ge[2] && me[3] <= ge[3]
            }
            _ => without_name(m) == without_name(g),
        };
        if !weaker {
            return Some(format!("'{m}' claims more than '{g}'"));
        }
    }
    None
}

/// The vectors `(x, y, z)` in a line, in order.
fn vectors(text: &str) -> Option<Vec<Vec3>> {
    text.split('(')
        .skip(1)
        .map(|part| {
            let inner = part.split(')').next()?;
            let c: Vec<Q> = inner
                .split(", ")
                .map(|x| Q::parse(x).ok())
                .collect::<Option<_>>()?;
            let [x, y, z]: [Q; 3] = c.try_into().ok()?;
            Some(Vec3([x, y, z]))
        })
        .collect()
}

/// The verdict a grasp report claims, and its contacts (point, then directions), if the
/// report has that shape.
fn claimed_grasp(lines: &[String]) -> Option<(Verdict, Vec<Contact>)> {
    let verdict = Verdict::ALL.into_iter().find(|v| {
        lines
            .iter()
            .any(|l| Some(l.as_str()) == grasp_claim(v.name()))
    })?;
    let contacts = lines
        .iter()
        .filter(|l| l.trim_start().starts_with("contact "))
        .map(|l| {
            let (_, rest) = l.split_once(": point ")?;
            let mut v = vectors(rest)?;
            (v.len() >= 2).then(|| Contact::new(v.remove(0), v))
        })
        .collect::<Option<Vec<_>>>()?;
    (!contacts.is_empty()).then_some((verdict, contacts))
}

/// Why a VERIFIED grasp report's claim is not what its contacts give, if it is not.
fn wrong_verdict(lines: &[String]) -> Option<String> {
    let Some((claimed, contacts)) = claimed_grasp(lines) else {
        return Some(format!("no claim and contacts in {lines:?}"));
    };
    let decided = match decide(&Grasp::new(contacts).primitive_wrenches()) {
        Ok(certificate) => certificate.verdict(),
        Err(e) => return Some(format!("the contacts cannot be decided: {e}")),
    };
    (decided != claimed).then(|| format!("claims {claimed}, the contacts give {decided}"))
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
                if verdict {
                    prop_assert!(wrong_verdict(&report.lines).is_none(),
                        "{:?}\n{:?}", wrong_verdict(&report.lines), report.lines);
                } else {
                    let golden = golden_report();
                    prop_assert!(claims_more(&report.lines, &golden).is_none(),
                        "{:?}\n{:?}\n{:?}", claims_more(&report.lines, &golden), report.lines, golden);
                }
            }
        }
    }
}

#[test]
fn a_stronger_claim_is_told_from_a_weaker_one() {
    let golden = golden_report();
    assert_eq!(claims_more(&golden, &golden), None);
    let edit = |from: &str, to: &str| -> Vec<String> {
        golden.iter().map(|l| l.replacen(from, to, 1)).collect()
    };
    // Weaker: a smaller box, more friction, another file name of the same object.
    assert_eq!(
        claims_more(&edit("[19/40, 21/40]", "[19/40, 1/2]"), &golden),
        None
    );
    assert_eq!(claims_more(&edit("mu = 1/4", "mu = 114"), &golden), None);
    assert_eq!(claims_more(&edit("../corpus", "0./corpus"), &golden), None);
    // Stronger or other: a larger box, less friction, another m, face, hash or sign.
    for (from, to) in [
        ("[19/40, 21/40]", "[19/40, 22/40]"),
        ("[19/40, 21/40]", "[18/40, 21/40]"),
        ("mu = 1/4", "mu = 1/5"),
        ("m = 4", "m = 5"),
        ("contact 0: face 0", "contact 0: face 1"),
        ("SHA-256 1", "SHA-256 2"),
        ("signs ++++", "signs +++-"),
    ] {
        assert!(
            claims_more(&edit(from, to), &golden).is_some(),
            "{from} -> {to}"
        );
    }
}

#[test]
fn a_grasp_report_is_decided_again_from_its_contacts() {
    // The three golden grasp verdicts agree with their contacts; the same contacts under
    // another claim do not, nor does a report without contacts.
    for name in [
        "proofs/grasp-cube-one-face.proof.json",
        "proofs/grasp-cube-antipodal.proof.json",
        "proofs/grasp-tetrahedron-centres.proof.json",
    ] {
        let proof = read_proof(&std::fs::read(repo(name)).unwrap()).unwrap();
        let lines = check_proof(&proof, None).unwrap().lines;
        assert_eq!(wrong_verdict(&lines), None, "{name}");
        let (claimed, _) = claimed_grasp(&lines).unwrap();
        for other in Verdict::ALL.into_iter().filter(|&v| v != claimed) {
            let relabelled: Vec<String> = lines
                .iter()
                .map(|l| match grasp_claim(claimed.name()) {
                    Some(c) if l == c => grasp_claim(other.name()).unwrap().to_string(),
                    _ => l.clone(),
                })
                .collect();
            assert!(wrong_verdict(&relabelled).is_some(), "{name} as {other}");
        }
        let no_contacts: Vec<String> = lines
            .iter()
            .filter(|l| !l.contains("contact "))
            .cloned()
            .collect();
        assert!(wrong_verdict(&no_contacts).is_some(), "{name}");
    }
}
