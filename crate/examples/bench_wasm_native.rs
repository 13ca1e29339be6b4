//! Native timings for `scripts/bench-wasm.mjs`, which compares them with the same work done in
//! wasm under node in the same run: prints one JSON object of medians in milliseconds.
//!
//! `cargo run --release -p vertebra --example bench_wasm_native`

use std::time::Instant;
use vertebra::workspace::{compute_slice, compute_workspace, WorkspaceOptions};
use vertebra::{inverse_kinematics, Design, Limits, YawPitchRoll};

/// The median of `runs` timings of `f`, in milliseconds.
fn median_ms(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[runs / 2]
}

fn main() {
    let design = Design::default();
    let limits = Limits::default();
    let options = WorkspaceOptions::default();
    let mut slices = 0;
    let workspace = median_ms(9, || {
        let w = compute_workspace(&design, &limits, &options).expect("valid options");
        slices = w.slices.len();
    });
    let slice = median_ms(31, || {
        let s = compute_slice(&design, &limits, 0.1, [0.0, 0.0], &options).expect("valid");
        assert!(s.is_some());
    });
    let r = YawPitchRoll::new(0.8, 0.1, -0.05).to_rotation();
    let n = 100_000;
    let ik = median_ms(5, || {
        for _ in 0..n {
            let s = inverse_kinematics(&design, &limits, std::hint::black_box(&r)).expect("valid");
            std::hint::black_box(s);
        }
    }) / n as f64;
    println!(
        "{{\"workspaceMs\": {workspace}, \"slices\": {slices}, \"sliceMs\": {slice}, \"inverseKinematicsMs\": {ik}}}"
    );
}
