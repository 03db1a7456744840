//! Projection benchmark: the concurrent-grasp polytopes of the regular tetrahedron
//! (11-D -> 8-D, m = 3..8), by Fourier-Motzkin and by tuple elimination, and by lrslib /
//! cddlib when installed. Prints a table like the paper's Table 1.
//!
//! `cargo bench --bench projection [-- MAX_M] [--no-fm] [--fm-max M] [--write-ine DIR]`
//! (Fourier-Motzkin runs for m <= 4 by default: at m = 5 it takes minutes.)

mod common;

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
    let max_m: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(8);
    let run_fm = !args.iter().any(|a| a == "--no-fm");
    let fm_max: usize = args
        .iter()
        .position(|a| a == "--fm-max")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(4);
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
    println!("(the paper's Table 1 columns; tuples = (k+1)-tuples checked + smaller tuples for");
    println!(" degenerate dependencies; cand = distinct candidate rows; same = equal canonical");
    println!(" facets to contour tracking (tuple) or to tuple elimination (FM); times in seconds,");
    println!(" wall clock, and cpu = the tuple projection's CPU time, to 0.01 s)");
    if run_fm {
        println!(
            "Fourier-Motzkin runs for m <= {fm_max} only (beyond, it takes minutes; --fm-max M)"
        );
    }
    println!(
        "{:>2} {:>5} | {:>13} {:>6} {:>6} {:>4} {:>7} {:>5} | {:>6} {:>6} {:>6} {:>4} {:>7} | {:>7}",
        "m",
        "rows",
        "tuple tuples",
        "cand",
        "facets",
        "same",
        "s",
        "cpu",
        "FM prs",
        "cand",
        "facets",
        "same",
        "s",
        "lrs s"
    );
    for m in 3..=max_m {
        let p = grasp_polytope(m);
        let cpu_before = cpu_seconds();
        let tuple = project(&p, &[8, 9, 10], Method::Tuple);
        let cpu = match (cpu_before, cpu_seconds()) {
            (Some(a), Some(b)) => format!("{:.2}", b - a),
            _ => "n/a".into(),
        };
        let t = match tuple {
            Ok(t) => t,
            Err(e) => {
                println!("m = {m}: tuple elimination failed: {e}");
                continue;
            }
        };
        let same_as_contour = match project(&p, &[8, 9, 10], Method::Contour) {
            Ok(c) => yes_no(c.polytope == t.polytope),
            Err(_) => "err",
        };
        let fm = if run_fm && m <= fm_max {
            match project(&p, &[8, 9, 10], Method::FourierMotzkin) {
                Ok(f) => format!(
                    "{:>6} {:>6} {:>6} {:>4} {:>7.3}",
                    f.stats.tuples_checked,
                    f.stats.candidates,
                    f.stats.final_facets,
                    yes_no(f.polytope == t.polytope),
                    f.stats.seconds
                ),
                Err(e) => format!("error {e}"),
            }
        } else {
            format!(
                "{:>6} {:>6} {:>6} {:>4} {:>7}",
                "-", "-", "-", "-", "skipped"
            )
        };
        let lrs_time = if lrs {
            let mut text = write_ine(&p, Some("tetrahedron"));
            text.push_str("project 8 1 2 3 4 5 6 7 8\n");
            time_external("lrs", &[], &text, Duration::from_secs(60)).unwrap_or_default()
        } else {
            "n/a".into()
        };
        let tuples = format!(
            "{}+{}",
            t.stats.tuples_checked, t.stats.small_tuples_checked
        );
        println!(
            "{:>2} {:>5} | {:>13} {:>6} {:>6} {:>4} {:>7.3} {:>5} | {} | {:>7}",
            m,
            t.stats.rows_in,
            tuples,
            t.stats.candidates,
            t.stats.final_facets,
            same_as_contour,
            t.stats.seconds,
            cpu,
            fm,
            lrs_time
        );
    }
}

/// CPU time of this process (user + system), from `/proc/self/stat`, in seconds.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn yes_no(same: bool) -> &'static str {
    if same {
        "yes"
    } else {
        "NO"
    }
}
