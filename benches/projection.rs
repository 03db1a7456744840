//! Projection benchmark: the concurrent-grasp polytopes of the regular tetrahedron
//! (11-D -> 8-D, m = 3..8), by Fourier-Motzkin and by tuple elimination, and by lrslib
//! when installed. Prints a table like the paper's Table 1.
//!
//! lrslib 7.1 (Debian's) has no projection: its `project` option is ignored and lrs only
//! enumerates the vertices. So its columns time exactly what it does: the vertex
//! enumeration of P (checked: the vertex count is reported), and the full projection route,
//! that enumeration followed by lrs's facet enumeration of the projected vertices, within
//! a time limit; when the route finishes its facets are compared with ours in canonical
//! form. Every comparison that fails (tuple against contour tracking, Fourier-Motzkin
//! against tuple, lrs against tuple) makes the bench exit with status 1.
//!
//! `cargo bench --bench projection [-- MAX_M] [--no-fm] [--fm-max M] [--lrs-limit S]
//! [--write-ine DIR]` (Fourier-Motzkin runs for m <= 4 by default: at m = 5 it takes
//! minutes; the lrs route is stopped after `--lrs-limit` seconds, 60 by default).

mod common;

use certify_grasp::polytope::canonical::canonical_form;
use certify_grasp::polytope::cdd::{read_ext, read_ine, write_ext, write_ine};
use certify_grasp::polytope::projection::{project, Method};
use certify_grasp::polytope::vrep::VPolytope;
use certify_grasp::polytope::HPolytope;
use common::tetra::grasp_polytope;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How an external run ended.
enum External {
    /// Finished: its wall time and standard output.
    Done(Duration, String),
    /// Stopped at the time limit.
    Stopped,
    /// Could not run, or failed.
    Failed,
}

/// Runs `program` on `input` written to a file named `name`, within `timeout`.
fn run_external(program: &str, name: &str, input: &str, timeout: Duration) -> External {
    let dir = std::env::temp_dir().join(format!("certify-grasp-bench-{}", std::process::id()));
    let path = dir.join(name);
    let output = dir.join(format!("{name}.out"));
    let written = std::fs::create_dir_all(&dir).and_then(|_| std::fs::write(&path, input));
    let Ok(out_file) = written.and_then(|_| std::fs::File::create(&output)) else {
        return External::Failed;
    };
    let start = Instant::now();
    let Ok(mut child) = Command::new(program)
        .arg(&path)
        .stdout(out_file)
        .stderr(Stdio::null())
        .spawn()
    else {
        return External::Failed;
    };
    loop {
        match child.try_wait() {
            Ok(Some(status)) if status.success() => {
                let wall = start.elapsed();
                return match std::fs::read_to_string(&output) {
                    Ok(text) => External::Done(wall, text),
                    Err(_) => External::Failed,
                };
            }
            Ok(Some(_)) | Err(_) => return External::Failed,
            Ok(None) => {}
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return External::Stopped;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// lrs's columns for one polytope: the vertex enumeration of P (time, vertex count) and the
/// full route (vertex enumeration + facet enumeration of the projected vertices: total
/// time, and whether its facets equal `ours` in canonical form).
struct LrsColumns {
    vertices_time: String,
    vertices: String,
    route_time: String,
    same: &'static str,
}

/// lrs's output as a cdd file the library reads: the last `begin ... end` block (lrs prints
/// a partial block first when it restarts with wider arithmetic), its `*****` row count
/// replaced by the count, comment lines dropped, the representation and linearity lines
/// before the block kept.
fn lrs_output(text: &str) -> Option<String> {
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    let begin = lines.iter().rposition(|l| *l == "begin")?;
    let end = begin + lines[begin..].iter().position(|l| *l == "end")?;
    let header: Vec<&str> = lines[..begin]
        .iter()
        .copied()
        .filter(|l| l.ends_with("-representation") || l.starts_with("linearity"))
        .collect();
    let representation = header
        .iter()
        .rev()
        .find(|l| l.ends_with("-representation"))?;
    let rows: Vec<&str> = lines[begin + 2..end]
        .iter()
        .copied()
        .filter(|l| !l.is_empty() && !l.starts_with('*'))
        .collect();
    let columns = lines[begin + 1].split_whitespace().nth(1)?;
    let mut out = format!("{representation}\n");
    if let Some(linearity) = header.iter().rev().find(|l| l.starts_with("linearity")) {
        out += &format!("{linearity}\n");
    }
    out += &format!("begin\n{} {columns} rational\n", rows.len());
    for row in rows {
        out += row;
        out.push('\n');
    }
    out += "end\n";
    Some(out)
}

fn lrs_columns(p: &HPolytope, keep: usize, ours: &HPolytope, limit: Duration) -> LrsColumns {
    let failed = |what: &str| LrsColumns {
        vertices_time: what.to_string(),
        vertices: "-".to_string(),
        route_time: "-".to_string(),
        same: "-",
    };
    let (enumeration, text) = match run_external("lrs", "p.ine", &write_ine(p, None), limit) {
        External::Done(wall, text) => (wall, text),
        External::Stopped => return failed(&format!(">{}", limit.as_secs())),
        External::Failed => return failed("failed"),
    };
    let Some(Ok(vertices)) = lrs_output(&text).map(|t| read_ext(&t)) else {
        return failed("unread");
    };
    let mut projected = VPolytope::new(keep);
    projected.points = vertices.points.iter().map(|x| x[..keep].to_vec()).collect();
    projected.points.sort();
    projected.points.dedup();
    let mut columns = LrsColumns {
        vertices_time: format!("{:.3}", enumeration.as_secs_f64()),
        vertices: format!("{}", vertices.points.len()),
        route_time: format!(">{}", limit.as_secs()),
        same: "-",
    };
    if !vertices.rays.is_empty() || !vertices.lines.is_empty() {
        columns.route_time = "unbounded".to_string();
        return columns;
    }
    let hull = match run_external("lrs", "q.ext", &write_ext(&projected, None), limit) {
        External::Done(wall, text) => {
            columns.route_time = format!("{:.3}", (enumeration + wall).as_secs_f64());
            text
        }
        External::Stopped => return columns,
        External::Failed => {
            columns.route_time = "failed".to_string();
            return columns;
        }
    };
    columns.same = match lrs_output(&hull).map(|t| read_ine(&t)) {
        Some(Ok(theirs)) => yes_no(canonical_form(&theirs) == canonical_form(ours)),
        _ => "unread",
    };
    columns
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
    let lrs_limit = Duration::from_secs(
        args.iter()
            .position(|a| a == "--lrs-limit")
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(60),
    );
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
    println!("lrs (7.1, no projection): `lrs V s` = vertex enumeration of P, V = its vertices;");
    println!(
        " `route s` = that plus lrs's facet enumeration of the projected vertices (stopped at {} s),",
        lrs_limit.as_secs()
    );
    println!(" same = its facets equal ours in canonical form (- when it did not finish)");
    if run_fm {
        println!(
            "Fourier-Motzkin runs for m <= {fm_max} only (beyond, it takes minutes; --fm-max M)"
        );
    }
    println!(
        "{:>2} {:>5} | {:>13} {:>6} {:>6} {:>4} {:>7} {:>5} | {:>6} {:>6} {:>6} {:>4} {:>7} | {:>7} {:>6} {:>8} {:>4}",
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
        "lrs V s",
        "V",
        "route s",
        "same"
    );
    let mut failures = 0;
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
        failures += usize::from(same_as_contour != "yes");
        let fm = if run_fm && m <= fm_max {
            match project(&p, &[8, 9, 10], Method::FourierMotzkin) {
                Ok(f) => {
                    failures += usize::from(f.polytope != t.polytope);
                    format!(
                        "{:>6} {:>6} {:>6} {:>4} {:>7.3}",
                        f.stats.tuples_checked,
                        f.stats.candidates,
                        f.stats.final_facets,
                        yes_no(f.polytope == t.polytope),
                        f.stats.seconds
                    )
                }
                Err(e) => {
                    failures += 1;
                    format!("error {e}")
                }
            }
        } else {
            format!(
                "{:>6} {:>6} {:>6} {:>4} {:>7}",
                "-", "-", "-", "-", "skipped"
            )
        };
        let lrs_columns = if lrs {
            let c = lrs_columns(&p, 8, &t.polytope, lrs_limit);
            failures += usize::from(c.same == "NO");
            format!(
                "{:>7} {:>6} {:>8} {:>4}",
                c.vertices_time, c.vertices, c.route_time, c.same
            )
        } else {
            format!("{:>7} {:>6} {:>8} {:>4}", "n/a", "-", "-", "-")
        };
        let tuples = format!(
            "{}+{}",
            t.stats.tuples_checked, t.stats.small_tuples_checked
        );
        println!(
            "{:>2} {:>5} | {:>13} {:>6} {:>6} {:>4} {:>7.3} {:>5} | {} | {}",
            m,
            t.stats.rows_in,
            tuples,
            t.stats.candidates,
            t.stats.final_facets,
            same_as_contour,
            t.stats.seconds,
            cpu,
            fm,
            lrs_columns
        );
    }
    if failures > 0 {
        eprintln!("FAILED: {failures} comparisons disagree");
        std::process::exit(1);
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
