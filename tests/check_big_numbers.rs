//! Large numbers in a valid proof: the golden proof with every pyramid edge e replaced by
//! K e + (P + 3j + k + 1) in coordinate k of edge j, K = 10^3999 + 7 and P = 10^3987 (a
//! 4,000-digit multiple, moved by a relative 1e-12: still strictly inside the cone, convex,
//! P3 and every focus point with room to spare), must be VERIFIED. Its coordinates have no
//! common factor, so reducing them is a real gcd of 4,000-digit numbers (the checker's
//! rational Euclid took 40-80 s on such a proof; exact multiples were fast). How long it
//! takes is measured by `cargo bench --bench proof_check`, not asserted.

mod proof_support;

use certify_grasp::check::check_proof;
use certify_grasp::num::Q;
use certify_grasp::proof::writer::to_bytes;
use certify_grasp::proof::{read_proof, Proof};
use proof_support::*;

#[test]
fn a_proof_with_4000_digit_pyramid_edges_verifies() {
    let mut proof = golden();
    let k = Q::from_int(10).pow(3999) + Q::from_int(7);
    let p = Q::from_int(10).pow(3987);
    assert_eq!(k.to_string().len(), 4000);
    for face in &mut proof.faces {
        for (j, edge) in face.pyramid.iter_mut().enumerate() {
            for (i, c) in edge.iter_mut().enumerate() {
                c.0 = &c.0 * &k + &p + Q::from_int((3 * j + i + 1) as i64);
            }
        }
    }
    let bytes = to_bytes(&Proof::Regions(Box::new(proof)));
    let read = read_proof(&bytes).unwrap();
    let Proof::Regions(p) = &read else {
        unreachable!("a region proof")
    };
    assert!(p.faces[0].pyramid[0][0].to_string().len() >= 4000);
    let object = std::fs::read(repo(OBJECT)).unwrap();
    let report = check_proof(&read, Some(&object)).unwrap();
    assert_eq!(report.claims.len(), 1);
    assert!(report.claims[0].ends_with("and in force closure"));
}
