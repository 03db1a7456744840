//! Checking a single grasp's verdict certificate against the primitive wrenches
//! (d, p x d) recomputed from the contacts.

use super::failure::{ensure, Failure, Item};
use super::vector::{self as vec};
use crate::num::Q;
use crate::proof::types::{grasp_claim, GraspVerdictProof};

type Wrench = [Q; 6];

fn wrenches(proof: &GraspVerdictProof) -> Vec<Wrench> {
    let mut out = Vec::new();
    for c in &proof.contacts {
        let p = vec::of(&c.point);
        for d in &c.directions {
            let d = vec::of(d);
            let [m0, m1, m2] = vec::cross(&p, &d);
            let [d0, d1, d2] = d;
            out.push([d0, d1, d2, m0, m1, m2]);
        }
    }
    out
}

fn dot6(a: &Wrench, b: &Wrench) -> Q {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Whether the square matrix (rows) is non-singular (Gaussian elimination over Q).
fn non_singular(mut rows: Vec<Vec<Q>>) -> bool {
    let n = rows.len();
    for col in 0..n {
        let Some(pivot) = (col..n).find(|&r| !rows[r][col].is_zero()) else {
            return false;
        };
        rows.swap(col, pivot);
        let Some(inv) = rows[col][col].recip() else {
            return false;
        };
        let (top, bottom) = rows.split_at_mut(col + 1);
        let pivot_row = &top[col];
        for row in bottom {
            let factor = &row[col] * &inv;
            for (x, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *x -= &factor * p;
            }
        }
    }
    true
}

/// The combination sum lambda_k w_k.
fn combination(w: &[Wrench], lambda: &[Q]) -> Wrench {
    let mut sum: Wrench = Default::default();
    for (wk, l) in w.iter().zip(lambda) {
        for (s, x) in sum.iter_mut().zip(wk) {
            *s += l * x;
        }
    }
    sum
}

/// The grasp has at least one contact, each with at least one direction, and no
/// direction is zero (a zero wrench would let any multiplier on it "balance" the grasp).
fn check_contacts(proof: &GraspVerdictProof) -> Result<(), Failure> {
    let item = Item::Verdict;
    ensure(!proof.contacts.is_empty(), &item, || {
        "the grasp has no contact: it claims nothing".into()
    })?;
    for (i, c) in proof.contacts.iter().enumerate() {
        ensure(!c.directions.is_empty(), &item, || {
            format!("contact {i} has no force direction")
        })?;
        for (j, d) in c.directions.iter().enumerate() {
            ensure(!vec::is_zero(&vec::of(d)), &item, || {
                format!("contact {i}, direction {j} is the zero vector")
            })?;
        }
    }
    Ok(())
}

/// Verifies the verdict, its claim sentence and its certificate; returns the claim.
pub fn check(proof: &GraspVerdictProof) -> Result<String, Failure> {
    let item = Item::Verdict;
    let claim = grasp_claim(&proof.verdict)
        .ok_or_else(|| Failure::at(item.clone(), format!("unknown verdict '{}'", proof.verdict)))?;
    ensure(proof.claim == claim, &item, || {
        format!(
            "claim '{}' does not match verdict '{}'",
            proof.claim, proof.verdict
        )
    })?;
    check_contacts(proof)?;
    let w = wrenches(proof);
    let cert = &proof.certificate;
    let lambda: Vec<Q> = cert.multipliers.iter().map(|r| r.0.clone()).collect();
    let zero_combination = |what: &str| -> Result<(), Failure> {
        ensure(lambda.len() == w.len(), &item, || {
            format!(
                "{} multipliers for {} primitive wrenches",
                lambda.len(),
                w.len()
            )
        })?;
        let sum = combination(&w, &lambda);
        ensure(sum.iter().all(Q::is_zero), &item, || {
            format!("the {what} combination of the wrenches is not 0")
        })
    };
    let separator = |strict: bool| -> Result<(), Failure> {
        let h: Wrench = cert
            .separator
            .clone()
            .map(|h| h.map(|r| r.0))
            .ok_or_else(|| Failure::at(item.clone(), "no separating wrench recorded"))?;
        ensure(!h.iter().all(Q::is_zero), &item, || {
            "separating wrench is 0".into()
        })?;
        for (k, wk) in w.iter().enumerate() {
            let d = dot6(&h, wk);
            ensure(d.is_positive() || (!strict && d.is_zero()), &item, || {
                format!("separating wrench has h . w = {d} at primitive wrench {k}")
            })?;
        }
        Ok(())
    };
    match proof.verdict.as_str() {
        "force-closure" => {
            ensure(lambda.iter().all(Q::is_positive), &item, || {
                "a multiplier is not positive".into()
            })?;
            zero_combination("positive")?;
            ensure(
                cert.basis.len() == 6 && cert.basis.iter().all(|&k| k < w.len()),
                &item,
                || "basis is not six primitive wrench indices".into(),
            )?;
            let rows = cert.basis.iter().map(|&k| w[k].to_vec()).collect();
            ensure(non_singular(rows), &item, || {
                "basis wrenches are dependent: rank below 6".into()
            })?;
        }
        "marginal" => {
            ensure(
                lambda.iter().all(|l| !l.is_negative()) && lambda.iter().any(Q::is_positive),
                &item,
                || "multipliers are not non-negative and non-zero".into(),
            )?;
            zero_combination("non-negative")?;
            separator(false)?;
        }
        _ => separator(true)?,
    }
    Ok(claim.to_string())
}
