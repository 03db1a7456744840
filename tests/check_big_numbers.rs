//! Large numbers in a valid proof: the golden proof with every pyramid edge multiplied by a
//! 4,000-digit integer is the same claim (an edge's positive multiple spans the same cone)
//! and must be VERIFIED; the checker reduces such vectors with an integer gcd (a rational
//! Euclid took 40-80 s here). How long it takes is measured by `cargo bench --bench
//! proof_check`, not asserted.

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
    assert_eq!(k.to_string().len(), 4000);
    for face in &mut proof.faces {
        for edge in &mut face.pyramid {
            for c in edge.iter_mut() {
                c.0 = &c.0 * &k;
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
