//! Projection benchmark: the concurrent-grasp polytopes of the regular tetrahedron
//! (11-D -> 8-D, m = 3..8), by Fourier-Motzkin and by tuple elimination, and by lrslib /
//! cddlib when installed. Prints a table like the paper's Table 1.
//!
//! `cargo bench --bench projection [-- MAX_M] [--no-fm] [--write-ine DIR]`

mod common;

use certify_grasp::polytope::canonical_form;
use certify_grasp::polytope::cdd::write_ine;
use certify_grasp::polytope::projection::{project, Method};
use common::tetra::grasp_polytope;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Runs `program args` with `input` written to a temporary file, within `timeout`.
fn time_external(program: &str, args: &[&str], input: &str, timeout: Duration) -> Option<String> {
    let dir = std::env::temp_dir().join(format!("certify-grasp-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok()?;
    let path = dir.join("p.ine");
    std::fs::write(&path, input).ok()?;
    let mut full: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    full.push(path.to_string_lossy().into_owned());
    let start = Instant::now();
    let mut child = Command::new(program)
        .args(&full)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    loop {
        if let Ok(Some(_)) = child.try_wait() {
            return Some(format!("{:.3}", start.elapsed().as_secs_f64()));
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Some(format!("> {} s", timeout.as_secs()));
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn installed(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program}")])
        .stdout(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let max_m: usize = args.iter().find_map(|a| a.parse().ok()).unwrap_or(8);
    let run_fm = !args.iter().any(|a| a == "--no-fm");
    if let Some(dir) = args
        .iter()
        .position(|a| a == "--write-ine")
        .and_then(|i| args.get(i + 1))
    {
        for m in 3..=max_m {
            let path = std::path::Path::new(dir).join(format!("tetrahedron_m{m}.ine"));
            let name = format!(
                "tetrahedron concurrent-grasp polytope P_++++, m = {m}, vars a1 b1 .. a4 b4 x0 y0 z0"
            );
            let text = write_ine(&grasp_polytope(m), Some(&name));
            if let Err(e) = std::fs::write(&path, text) {
                eprintln!("{}: {e}", path.display());
            }
        }
        return;
    }
    let lrs = installed("lrs");
    println!("Projection of the tetrahedron grasp polytope P_++++ (R^11 -> R^8), exact");
    println!(
        "{:>2} {:>5} | {:>7} {:>6} {:>6} {:>8} | {:>6} {:>6} {:>8} | {:>9}",
        "m", "rows", "tuples", "cand", "facets", "tuple s", "FM cand", "facets", "FM s", "lrs s"
    );
    for m in 3..=max_m {
        let p = grasp_polytope(m);
        let t = match project(&p, &[8, 9, 10], Method::Tuple) {
            Ok(t) => t,
            Err(e) => {
                println!("m = {m}: tuple elimination failed: {e}");
                continue;
            }
        };
        let (fm_cand, fm_facets, fm_time) = if run_fm {
            match project(&p, &[8, 9, 10], Method::FourierMotzkin) {
                Ok(f) => {
                    let same = canonical_form(&f.polytope) == canonical_form(&t.polytope);
                    let mark = if same { "" } else { " DIFFERENT" };
                    (
                        f.stats.candidates.to_string(),
                        format!("{}{mark}", f.stats.final_facets),
                        format!("{:.3}", f.stats.seconds),
                    )
                }
                Err(e) => (String::new(), format!("error {e}"), String::new()),
            }
        } else {
            ("-".into(), "-".into(), "-".into())
        };
        let lrs_time = if lrs {
            let mut text = write_ine(&p, Some("tetrahedron"));
            text.push_str("project 8 1 2 3 4 5 6 7 8\n");
            time_external("lrs", &[], &text, Duration::from_secs(60)).unwrap_or_default()
        } else {
            "n/a".into()
        };
        println!(
            "{:>2} {:>5} | {:>7} {:>6} {:>6} {:>8.3} | {:>6} {:>6} {:>8} | {:>9}",
            m,
            t.stats.rows_in,
            t.stats.tuples_checked,
            t.stats.candidates,
            t.stats.final_facets,
            t.stats.seconds,
            fm_cand,
            fm_facets,
            fm_time,
            lrs_time
        );
    }
}
