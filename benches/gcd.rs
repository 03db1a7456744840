//! Lehmer's gcd (`certify_grasp::num::gcd`) against num-bigint's own (Stein's binary
//! algorithm) on the sizes exact code reduces: coprime pairs, pairs with a shared factor,
//! and `gcd(x, 1)`, at 128 to 2048 bits. Run with `cargo bench --bench gcd`.

use certify_grasp::num::gcd;
use num_bigint::BigInt;
use num_integer::Integer;
use std::time::Instant;

/// A deterministic pseudo-random number of `bits` bits (64-bit LCG).
fn number(seed: &mut u64, bits: usize) -> BigInt {
    let mut x = BigInt::from(1);
    for _ in 0..bits / 32 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        x = (x << 32) + BigInt::from(*seed >> 32);
    }
    x
}

fn time_per_call(pairs: &[(BigInt, BigInt)], f: impl Fn(&BigInt, &BigInt) -> BigInt) -> f64 {
    let start = Instant::now();
    let mut check = BigInt::from(0);
    for (x, y) in pairs {
        check += f(x, y);
    }
    std::hint::black_box(check);
    start.elapsed().as_secs_f64() / pairs.len() as f64
}

fn main() {
    let mut seed = 7u64;
    println!("| bits | pairs | Lehmer (us) | Stein (us) | Stein / Lehmer |");
    println!("|---|---|---|---|---|");
    for bits in [128, 256, 512, 1024, 2048] {
        for kind in ["coprime-ish", "shared factor", "with 1"] {
            let pairs: Vec<(BigInt, BigInt)> = (0..2000)
                .map(|_| {
                    let (x, y) = (number(&mut seed, bits), number(&mut seed, bits));
                    match kind {
                        "shared factor" => {
                            let f = number(&mut seed, bits / 4);
                            (x * &f, y * &f)
                        }
                        "with 1" => (x, BigInt::from(1)),
                        _ => (x, y),
                    }
                })
                .collect();
            for (x, y) in &pairs {
                assert_eq!(gcd(x, y), x.gcd(y), "the two gcds disagree");
            }
            let lehmer = time_per_call(&pairs, gcd);
            let stein = time_per_call(&pairs, |x, y| x.gcd(y));
            println!(
                "| {bits} ({kind}) | {} | {:.2} | {:.2} | {:.1} |",
                pairs.len(),
                lehmer * 1e6,
                stein * 1e6,
                stein / lehmer
            );
        }
    }
}
