//! Contour tracking beside Fourier-Motzkin and tuple elimination on the concurrent-grasp
//! polytopes of the regular tetrahedron (faces 0..3, mu = 1/4, inscribed m-sided pyramids,
//! m = 3..8, R^11 -> R^8): the paper's Tables 1 and 2 side by side.
//!
//! `cargo bench --bench contour [-- MAX_M] [-- --no-fm] [-- --no-tuple] [-- --signs ++-+]`
//!
//! A method whose facets differ from contour tracking's, or that fails, makes the bench exit
//! with status 1.

use certify_grasp::grasp::concurrent::{concurrent_grasp_polytope, parse_signs};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid;
use certify_grasp::num::Q;
use certify_grasp::polytope::projection::{project, Method, Projection};
use certify_grasp::polytope::HPolytope;
use std::path::Path;

fn grasp_polytope(m: usize, signs: &str) -> HPolytope {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus/objects/tetrahedron.off");
    let object = load_object(&path).expect("corpus tetrahedron");
    let mu = Q::new(1, 4).expect("mu");
    let pyramids: Vec<_> = object
        .faces
        .iter()
        .map(|f| inscribed_pyramid(f, &mu, m).expect("pyramid"))
        .collect();
    let signs = parse_signs(signs).expect("signs");
    concurrent_grasp_polytope(&object, &[0, 1, 2, 3], &signs, &pyramids).expect("polytope")
}

fn cell(result: &Option<Result<Projection, String>>, reference: Option<&Projection>) -> String {
    match result {
        None => format!("{:>28}", "-"),
        Some(Err(e)) => format!("{:>28}", format!("error: {e}")),
        Some(Ok(p)) => {
            let mark = match reference {
                Some(r) if r.polytope != p.polytope => "!",
                _ => "",
            };
            format!(
                "{:>7} {:>6} {:>5}{:1} {:>7.3}",
                p.stats.tuples_checked,
                p.stats.candidates,
                p.stats.final_facets,
                mark,
                p.stats.seconds
            )
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let max_m: usize = args.iter().find_map(|a| a.parse().ok()).unwrap_or(8);
    let run_fm = !args.iter().any(|a| a == "--no-fm");
    let run_tuple = !args.iter().any(|a| a == "--no-tuple");
    let patterns: Vec<String> = match args.iter().position(|a| a == "--signs") {
        Some(i) => args.get(i + 1).into_iter().cloned().collect(),
        None => vec!["++++".into(), "+++-".into()],
    };
    println!("Tetrahedron grasp polytopes P_s, faces 0..3, mu = 1/4, R^11 -> R^8, exact.");
    println!("Per method: combinations checked, output size (candidates), final size, seconds;");
    println!("'!' marks a result that differs from contour tracking's.");
    let mut failures = 0;
    println!(
        "{:>2} {:>5} {:>4} | {:^28} | {:^28} | {:^28} | {:>8} {:>7}",
        "m",
        "signs",
        "rows",
        "Fourier-Motzkin",
        "tuple elimination",
        "contour tracking",
        "vertices",
        "edges"
    );
    for signs in &patterns {
        for m in 3..=max_m {
            let p = grasp_polytope(m, signs);
            let run = |method| Some(project(&p, &[8, 9, 10], method).map_err(|e| e.to_string()));
            let contour = run(Method::Contour);
            let reference = contour.as_ref().and_then(|c| c.as_ref().ok());
            let tuple = if run_tuple { run(Method::Tuple) } else { None };
            let fm = if run_fm {
                run(Method::FourierMotzkin)
            } else {
                None
            };
            let differs = |r: &Option<Result<Projection, String>>| match (r, reference) {
                (None, _) => false,
                (Some(Ok(p)), Some(c)) => p.polytope != c.polytope,
                _ => true,
            };
            failures += usize::from(contour.as_ref().is_some_and(|c| c.is_err()));
            failures += usize::from(differs(&fm)) + usize::from(differs(&tuple));
            let (vertices, edges) = reference
                .map(|c| (c.stats.vertices_found, c.stats.edges_found))
                .unwrap_or_default();
            println!(
                "{:>2} {:>5} {:>4} | {} | {} | {} | {:>8} {:>7}",
                m,
                signs,
                p.inequalities.len(),
                cell(&fm, reference),
                cell(&tuple, reference),
                cell(&contour, None),
                vertices,
                edges
            );
        }
    }
    if failures > 0 {
        eprintln!("FAILED: {failures} projections differ from contour tracking's or failed");
        std::process::exit(1);
    }
}
