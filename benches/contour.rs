//! Contour tracking on the concurrent-grasp polytopes of the regular tetrahedron
//! (faces 0..3, mu = 1/4, inscribed m-sided pyramids, m = 3..8), the paper's Table 2.

use certify_grasp::grasp::concurrent::{concurrent_grasp_polytope, parse_signs};
use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::friction::inscribed_pyramid;
use certify_grasp::num::Q;
use certify_grasp::polytope::projection::contour::contour_project;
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

fn main() {
    println!(
        "{:>2} {:>5} {:>5} {:>8} {:>8} {:>8} {:>7} {:>6} {:>9}",
        "m", "signs", "rows", "combos", "vertices", "edges", "output", "final", "seconds"
    );
    // CONTOUR_ONLY="m signs" restricts the run to one polytope (for profiling).
    let only = std::env::var("CONTOUR_ONLY").ok();
    for signs in ["++++", "+++-"] {
        for m in 3..=8 {
            if only.as_ref().is_some_and(|o| *o != format!("{m} {signs}")) {
                continue;
            }
            let p = grasp_polytope(m, signs);
            if std::env::var("CONTOUR_ROWS").is_ok() {
                for r in &p.inequalities {
                    let c: Vec<String> = r.coeffs.iter().map(|q| q.to_string()).collect();
                    println!("{} <= {}", c.join(" "), r.rhs);
                }
            }
            match contour_project(&p, &[8, 9, 10]) {
                Ok(r) => {
                    let s = r.stats;
                    println!(
                        "{:>2} {:>5} {:>5} {:>8} {:>8} {:>8} {:>7} {:>6} {:>9.3}",
                        m,
                        signs,
                        s.rows_in,
                        s.combinations_checked,
                        s.vertices_found,
                        s.edges_found,
                        s.output_size,
                        s.final_size,
                        s.seconds
                    );
                }
                Err(e) => println!("{m:>2} {signs:>5}: {e}"),
            }
        }
    }
}
