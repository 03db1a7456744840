//! The best-first search's stopping rule against an adversarial planner: every region's
//! value is set at its quadruple's bound (`plan::value_bound`) or just below it, with many
//! exact ties (within a quadruple and across quadruples of a symmetric object), so the
//! search may skip nothing it should not. The first K regions of the search must be the
//! first K of all quadruples' regions, ranked independently here by (value, quadruple index,
//! pattern), for every K, with and without `--min-side` and the candidate filter; and the
//! reported `next_bound` must bound every quadruple the search left out.

use certify_grasp::grasp::faces::load_object;
use certify_grasp::grasp::Object;
use certify_grasp::num::Q;
use certify_grasp::plan::best_first::run_best_first;
use certify_grasp::plan::candidates::{all_candidates, Directions, FilterKind};
use certify_grasp::plan::driver::RunSettings;
use certify_grasp::plan::interrupt::Interrupt;
use certify_grasp::plan::pipeline::{PlanError, QuadrupleOutput};
use certify_grasp::plan::quadruples::quadruple_index;
use certify_grasp::plan::record::sign_patterns;
use certify_grasp::plan::value_bound::ValueBounds;
use certify_grasp::plan::{
    quadruples, P3Record, PatternOutcome, PatternRecord, QuadrupleRecord, RegionRecord, Shard,
};
use certify_grasp::regions::box_lp::Weights;
use certify_grasp::regions::ranking::Selection;
use std::collections::BTreeMap;
use std::path::Path;

fn object(path: &str) -> Object {
    load_object(&Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// Settings of a run without a directory or progress.
fn in_memory(threads: Option<usize>, interrupt: Option<&Interrupt>) -> RunSettings<'_> {
    RunSettings {
        dir: None,
        existing: None,
        manifest: None,
        shard: Shard::all(),
        threads,
        progress: false,
        interrupt,
    }
}

/// A deterministic hash of a quadruple index (splitmix64).
fn mix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

fn region(optimum: Q, u: Q) -> PatternOutcome {
    PatternOutcome::Region(Box::new(RegionRecord {
        facets: 0,
        vertex_rows: 0,
        lower: Vec::new(),
        upper: Vec::new(),
        u,
        v: Q::zero(),
        lp_optimum: optimum.clone(),
        optimum,
        focus: certify_grasp::plan::record::Point(Vec::new()),
        forces: Vec::new(),
    }))
}

/// The adversary: a quadruple with no region, or regions at its bound, at the bound
/// rounded down to a coarse grid (ties across quadruples), and below it.
fn adversary(bounds: &ValueBounds, index: u64, faces: [usize; 4]) -> QuadrupleRecord {
    let bound = bounds.value(bounds.quadruple_bound(&faces));
    let h = mix(index);
    let grid = Q::from_int(64);
    let coarse = &Q::from_bigint((&bound * &grid).floor()) / &grid;
    let patterns = if h.is_multiple_of(5) {
        Vec::new()
    } else {
        sign_patterns()
            .into_iter()
            .enumerate()
            .map(|(p, signs)| {
                let pick = mix(h ^ p as u64) % 7;
                let u = Q::from_int((pick % 3) as i64) / Q::from_int(2);
                let outcome = match pick {
                    0 => region(bound.clone(), u),
                    1 | 2 => region(coarse.clone(), u),
                    3 => region(&bound - &Q::from_int(1 + (h % 3) as i64), u),
                    _ => PatternOutcome::EmptyPolytope,
                };
                PatternRecord {
                    signs,
                    tilted: false,
                    outcome,
                }
            })
            .collect()
    };
    QuadrupleRecord {
        index,
        faces,
        p3: if patterns.is_empty() {
            P3Record::Fails {
                largest_mu: None,
                reason: String::new(),
                tilt: None,
            }
        } else {
            P3Record::Holds
        },
        patterns,
    }
}

/// (value, quadruple, pattern) of the kept regions, best first.
fn ranked(records: &BTreeMap<u64, QuadrupleRecord>, min_side: Option<&Q>) -> Vec<(Q, u64, usize)> {
    let mut out = Vec::new();
    for record in records.values() {
        for (p, pattern) in record.patterns.iter().enumerate() {
            if let PatternOutcome::Region(r) = &pattern.outcome {
                if min_side.is_none_or(|m| &r.u >= m) {
                    out.push((r.optimum.clone(), record.index, p));
                }
            }
        }
    }
    out.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    out
}

fn check(path: &str, weights: Weights, filtered: bool, threads: usize) {
    let object = object(path);
    let n = object.faces.len();
    let bounds = ValueBounds::new(&object, &weights.wu, &weights.wv);
    let directions = filtered.then(|| {
        Directions::new(&object, &Q::new(1, 4).unwrap(), 4, FilterKind::Pyramids).unwrap()
    });
    let list: Vec<[usize; 4]> = match &directions {
        Some(d) => all_candidates(d),
        None => quadruples(n).collect(),
    };
    let all: BTreeMap<u64, QuadrupleRecord> = list
        .iter()
        .map(|q| {
            let index = quadruple_index(q, n).unwrap() as u64;
            (index, adversary(&bounds, index, *q))
        })
        .collect();
    let plan_one = |index: u64, faces: [usize; 4]| -> Result<QuadrupleOutput, PlanError> {
        Ok(QuadrupleOutput {
            record: adversary(&bounds, index, faces),
            stats: Vec::new(),
        })
    };
    let settings = in_memory(Some(threads), None);
    for min_side in [None, Some(Q::new(1, 2).unwrap())] {
        let full = ranked(&all, min_side.as_ref());
        assert!(full.len() > 40, "{path}: only {} regions", full.len());
        for k in [1, 3, 10, 40, full.len(), full.len() + 1] {
            let selection = Selection {
                top: Some(k),
                min_side: min_side.clone(),
                ..Selection::default()
            };
            let (output, summary) = run_best_first(
                &object,
                &weights,
                directions.as_ref(),
                &selection,
                k,
                &settings,
                plan_one,
            )
            .unwrap();
            let top = ranked(&output.records, min_side.as_ref());
            let k_shown = k.min(full.len());
            assert_eq!(
                &top[..k_shown.min(top.len())],
                &full[..k_shown],
                "{path} {weights:?} filtered {filtered} min_side {min_side:?} K = {k}"
            );
            assert!(summary.planned <= list.len() as u64);
            // `next_bound` bounds every quadruple left out, and is there exactly when one is.
            let left_out = list
                .iter()
                .filter(|q| {
                    !output
                        .records
                        .contains_key(&(quadruple_index(q, n).unwrap() as u64))
                })
                .map(|q| bounds.quadruple_bound(q))
                .max();
            match (&summary.next_bound, left_out) {
                (None, None) => {}
                (Some(next), Some(left)) => assert!(
                    &bounds.value(left) <= next,
                    "{path} K = {k}: a quadruple left out has bound {} above next_bound {next}",
                    bounds.value(left)
                ),
                (next, left) => panic!(
                    "{path} K = {k}: next_bound {next:?} but the largest bound left out is {:?}",
                    left.map(|b| bounds.value(b))
                ),
            }
        }
    }
}

#[test]
fn search_is_exact_against_regions_at_their_bounds() {
    let half = Q::new(1, 2).unwrap();
    let default = Weights {
        wu: half.clone(),
        wv: half,
    };
    check("corpus/scale/icosphere-20.off", default.clone(), false, 2);
    check(
        "corpus/objects/perturbed-icosahedron.off",
        default.clone(),
        true,
        2,
    );
    check(
        "corpus/objects/irregular.off",
        Weights {
            wu: Q::one(),
            wv: Q::from_int(3),
        },
        false,
        2,
    );
    check(
        "corpus/scale/hull-20.off",
        Weights {
            wu: "1000000000000000000000000000000".parse().unwrap(),
            wv: "1/1000000000000000000000000000".parse().unwrap(),
        },
        false,
        2,
    );
    check(
        "corpus/objects/chamfered-cube.off",
        Weights {
            wu: Q::zero(),
            wv: Q::one(),
        },
        false,
        2,
    );
}

#[test]
fn top_zero_plans_nothing() {
    let object = object("corpus/scale/icosphere-20.off");
    let weights = Weights {
        wu: Q::one(),
        wv: Q::one(),
    };
    let bounds = ValueBounds::new(&object, &weights.wu, &weights.wv);
    let settings = in_memory(Some(1), None);
    let selection = Selection {
        top: Some(0),
        min_side: None,
        ..Selection::default()
    };
    let plan_one = |index: u64, faces: [usize; 4]| -> Result<QuadrupleOutput, PlanError> {
        Ok(QuadrupleOutput {
            record: adversary(&bounds, index, faces),
            stats: Vec::new(),
        })
    };
    let (output, summary) =
        run_best_first(&object, &weights, None, &selection, 0, &settings, plan_one).unwrap();
    assert!(output.records.is_empty());
    assert_eq!((summary.planned, summary.skipped_by_bound), (0, 4845));
}

#[test]
fn a_stop_is_seen_while_the_filter_rejects_every_quadruple() {
    // No four of the cube's normals positively span R^3: the filter rejects every
    // quadruple, the search plans none, and must still stop when asked to.
    let object = object("corpus/objects/cube.off");
    let weights = Weights {
        wu: Q::one(),
        wv: Q::one(),
    };
    let directions =
        Directions::new(&object, &Q::new(1, 2).unwrap(), 4, FilterKind::Pyramids).unwrap();
    let interrupt = Interrupt::new();
    interrupt.request(2);
    let settings = in_memory(Some(1), Some(&interrupt));
    let selection = Selection {
        top: Some(3),
        min_side: None,
        ..Selection::default()
    };
    let plan_one = |_: u64, _: [usize; 4]| -> Result<QuadrupleOutput, PlanError> {
        panic!("the filter rejects every quadruple of the cube")
    };
    let (output, summary) = run_best_first(
        &object,
        &weights,
        Some(&directions),
        &selection,
        3,
        &settings,
        plan_one,
    )
    .unwrap();
    assert_eq!(output.interrupted, Some(2));
    assert_eq!(summary.searched, 0);
}

#[test]
fn a_panic_in_planning_ends_the_search_with_its_progress_ticker() {
    // With progress shown, a ticker thread prints lines until the search ends; a panic in
    // planning must end it too (it waited for the ticker forever before), and surface.
    let object = object("corpus/objects/tetrahedron.off");
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let settings = RunSettings {
            progress: true,
            ..in_memory(Some(1), None)
        };
        let panicked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            run_best_first(
                &object,
                &Weights::default(),
                None,
                &Selection::default(),
                1,
                &settings,
                |_, _| -> Result<QuadrupleOutput, PlanError> { panic!("planning failed") },
            )
            .is_ok()
        }))
        .is_err();
        let _ = sender.send(panicked);
    });
    assert_eq!(
        receiver.recv_timeout(std::time::Duration::from_secs(30)),
        Ok(true),
        "the search did not end"
    );
}
