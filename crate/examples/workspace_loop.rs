//! Computes the paper-resolution workspace `N` times (first argument; the second, `no-scan`,
//! turns the star-shape scan off), for instruction counting with
//! `valgrind --tool=callgrind` (counts are repeatable whatever the machine's load).
use std::hint::black_box;
use vertebra::workspace::{compute_workspace, WorkspaceOptions};
use vertebra::{Design, Limits};

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let scan = args.next().as_deref() != Some("no-scan");
    let design = Design::default();
    let limits = Limits::default();
    let options = WorkspaceOptions {
        star_scan_step: if scan { 2f64.to_radians() } else { 0.0 },
        ..Default::default()
    };
    let mut slices = 0;
    for _ in 0..n {
        let w = compute_workspace(&design, &limits, black_box(&options)).unwrap();
        slices += w.slices.len();
    }
    println!("{slices} slices in {n} workspaces (scan {scan})");
}
