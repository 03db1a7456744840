//! Exact simplex against the float minilp solve of the same LPs: a region-LP-like problem
//! (18 variables, ~800 rows) and polytope-redundancy-like problems (11 variables, 28-44
//! rows, one LP per row). Run with `cargo bench --bench lp`.

use certify_grasp::float::lp as float;
use certify_grasp::lp::{self, LpOutcome};
use certify_grasp::num::Q;
use std::time::{Duration, Instant};

/// A small deterministic generator (64-bit LCG), so every run builds the same problems.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }

    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % ((hi - lo + 1) as u64)) as i64
    }
}

type Rows = Vec<(Vec<Q>, Q)>;

/// `m` random rows with entries in [-k, k] around the interior point 0 (slack 1..=20),
/// plus the simplex x_j >= -50, sum x_j <= 50 n (n + 1 rows) so the polytope is bounded.
fn random_polytope(rng: &mut Lcg, n: usize, m: usize, k: i64) -> Rows {
    let mut rows = Vec::new();
    for _ in 0..m {
        let a: Vec<Q> = (0..n).map(|_| Q::from_int(rng.range(-k, k))).collect();
        rows.push((a, Q::from_int(rng.range(1, 20))));
    }
    for j in 0..n {
        let mut a = vec![Q::zero(); n];
        a[j] = Q::from_int(-1);
        rows.push((a, Q::from_int(50)));
    }
    rows.push((vec![Q::one(); n], Q::from_int(50 * n as i64)));
    rows
}

/// The polytope moved so that its interior point is `x0` (random, entries in [-30, 30]):
/// the origin is then far outside and Phase 1 has work to do.
fn shifted(rng: &mut Lcg, rows: Rows) -> Rows {
    let n = rows.first().map_or(0, |r| r.0.len());
    let x0: Vec<Q> = (0..n).map(|_| Q::from_int(rng.range(-30, 30))).collect();
    rows.into_iter()
        .map(|(a, b)| {
            let shift = certify_grasp::linalg::dot(&a, &x0);
            (a, b + shift)
        })
        .collect()
}

fn time<T>(repeats: u32, mut f: impl FnMut() -> T) -> (Duration, T) {
    let start = Instant::now();
    let mut last = f();
    for _ in 1..repeats {
        last = f();
    }
    (start.elapsed() / repeats, last)
}

fn value(outcome: &LpOutcome) -> String {
    match outcome {
        LpOutcome::Optimal(s) => format!("{:.6}", s.value.to_f64()),
        LpOutcome::Infeasible(_) => "infeasible".to_string(),
        LpOutcome::Unbounded(_) => "unbounded".to_string(),
    }
}

fn row(name: &str, exact: Duration, hinted: Duration, float: Duration, note: &str) {
    let ratio = exact.as_secs_f64() / float.as_secs_f64().max(1e-9);
    let hratio = hinted.as_secs_f64() / float.as_secs_f64().max(1e-9);
    println!(
        "{name:<34} {:>10.3} {:>10.3} {:>10.3} {:>7.2} {:>7.2}  {note}",
        exact.as_secs_f64() * 1e3,
        hinted.as_secs_f64() * 1e3,
        float.as_secs_f64() * 1e3,
        ratio,
        hratio
    );
}

fn region_like(rng: &mut Lcg, rows_count: usize, shift: bool) {
    let n = 18;
    let mut rows = random_polytope(rng, n, rows_count - n - 1, 6);
    if shift {
        rows = shifted(rng, rows);
    }
    let c: Vec<Q> = (0..n).map(|_| Q::from_int(rng.range(-3, 3))).collect();
    let (exact, outcome) = time(3, || lp::maximize_inequalities(&c, &rows));
    if let Err(e) = lp::verify_inequalities(&c, &rows, &outcome) {
        println!("certificate rejected: {e}");
    }
    let (float_t, fl) = time(3, || float::maximize_inequalities_float(&c, &rows));
    let (hinted, hinted_outcome) = time(3, || float::maximize_inequalities_hinted(&c, &rows));
    if let Err(e) = lp::verify_inequalities(&c, &rows, &hinted_outcome) {
        println!("hinted certificate rejected: {e}");
    }
    let note = format!(
        "exact {} float {:.6}",
        value(&outcome),
        fl.map_or(f64::NAN, |s| s.value)
    );
    row(
        &format!(
            "region-like 18 vars, {} rows{}",
            rows.len(),
            if shift { ", shifted" } else { "" }
        ),
        exact,
        hinted,
        float_t,
        &note,
    );
}

/// One LP per row: maximise the row over the others (the redundancy test).
fn redundancy_like(rng: &mut Lcg, m: usize) {
    let n = 11;
    let base = random_polytope(rng, n, m - n - 1, 3);
    let rows = shifted(rng, base);
    let others = |i: usize| -> Rows {
        rows.iter()
            .enumerate()
            .filter(|(k, _)| *k != i)
            .map(|(_, r)| r.clone())
            .collect()
    };
    let problems: Vec<(Vec<Q>, Rows)> = (0..rows.len())
        .map(|i| (rows[i].0.clone(), others(i)))
        .collect();
    let (exact, _) = time(1, || {
        for (c, r) in &problems {
            let o = lp::maximize_inequalities(c, r);
            if let Err(e) = lp::verify_inequalities(c, r, &o) {
                println!("certificate rejected: {e}");
            }
        }
    });
    let (hinted, _) = time(1, || {
        for (c, r) in &problems {
            let o = float::maximize_inequalities_hinted(c, r);
            if let Err(e) = lp::verify_inequalities(c, r, &o) {
                println!("certificate rejected: {e}");
            }
        }
    });
    let (float_t, _) = time(1, || {
        for (c, r) in &problems {
            let _ = float::maximize_inequalities_float(c, r);
        }
    });
    let k = problems.len() as u32;
    row(
        &format!("redundancy 11 vars, {m} rows (per LP)"),
        exact / k,
        hinted / k,
        float_t / k,
        &format!("{k} LPs incl. verify"),
    );
}

fn main() {
    println!(
        "{:<34} {:>10} {:>10} {:>10} {:>7} {:>7}",
        "problem", "exact ms", "hinted ms", "float ms", "ratio", "h-ratio"
    );
    let mut rng = Lcg(20261214);
    for (rows, shift) in [(200, false), (800, false), (200, true), (800, true)] {
        region_like(&mut rng, rows, shift);
    }
    for m in [28, 36, 44] {
        redundancy_like(&mut rng, m);
    }
}
