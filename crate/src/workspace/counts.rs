//! Evaluation counts of the paper-resolution workspace (instrumented in test builds): the
//! speed of the ray search measured in evaluations, which do not depend on the machine.

use super::eval::EVALS;
use super::slice::{RayStat, RAYS};
use super::{compute_workspace, WorkspaceOptions};
use crate::{Design, Limits, Preset};

/// Trial points, scan points and trial rounds (a pair checked at once is one) per ray, and
/// every ray's statistics.
fn counts(design: &Design, limits: &Limits, o: &WorkspaceOptions) -> (f64, f64, f64, Vec<RayStat>) {
    RAYS.with(|r| r.borrow_mut().clear());
    let before = EVALS.with(|c| c.get());
    let w = compute_workspace(design, limits, o).unwrap();
    let after = EVALS.with(|c| c.get());
    let rays: usize = w.slices.iter().map(|s| s.boundary.len()).sum();
    let stats = RAYS.with(|r| r.take());
    assert_eq!(stats.len(), rays);
    let per = |i: usize| (after[i] - before[i]) as f64 / rays as f64;
    (per(0), per(1), per(2), stats)
}

#[test]
fn evaluations_per_ray_at_paper_resolution() {
    let paper = WorkspaceOptions::default();
    let no_scan = WorkspaceOptions {
        star_scan_step: 0.0,
        ..paper
    };
    for preset in Preset::ALL {
        for (name, l) in [
            ("default", Limits::default()),
            ("prototype", Limits::paper_prototype()),
        ] {
            let d = Design::preset(preset);
            let (full, partial, rounds, stats) = counts(&d, &l, &paper);
            let (full_ns, partial_ns, rounds_ns, _) = counts(&d, &l, &no_scan);
            let mut hist = [0usize; 8];
            let mut err = [0usize; 6];
            for s in &stats {
                hist[(s.rounds as usize).min(7)] += 1;
                if s.warm {
                    let e = s.guess_error.abs();
                    let b = [0.25, 0.5, 0.75, 1.0, 2.0]
                        .iter()
                        .take_while(|b| e > **b)
                        .count();
                    err[b] += 1;
                }
            }
            eprintln!(
                "{preset} {name}: {full:.3} trial points in {rounds:.3} rounds + {partial:.3} scan points per ray; no scan {full_ns:.3} in {rounds_ns:.3} + {partial_ns:.3}; rounds histogram {hist:?}; |guess error|/tol in (≤.25, ≤.5, ≤.75, ≤1, ≤2, >2) {err:?}"
            );
            // One round (a pair of trials checked at once) closes a ray whose warm start is
            // right. The benchmarked case (parallel actuators, default limits) took 2.78
            // sequential trials per ray before the warm starts were corrected ray by ray and
            // the trials stopped at the first broken constraint, 2.54 before slice 0's memos
            // were seen from the next slices' centre, 2.37 before the warm starts followed a
            // smooth drift past its cap, linearly, 2.316 before a ray followed its
            // neighbour's change of constraint at a takeover front, 2.222 before the first two
            // trials were a pair (1.296 rounds of 2.298 points).
            assert!(
                rounds < 2.0 && full < 3.5 && rounds_ns <= rounds,
                "{preset} {name}: {full} in {rounds}"
            );
            if preset == Preset::ParallelActuators && name == "default" {
                assert!(
                    rounds < 1.32 && full < 2.32 && partial < 2.0,
                    "{full} in {rounds} + {partial}"
                );
            }
        }
    }
}
