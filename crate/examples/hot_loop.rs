//! Runs the pose check's hot path `N` times (first argument), for instruction counting with
//! `valgrind --tool=callgrind` (counts are repeatable whatever the machine's load).
use std::hint::black_box;
use vertebra::{Design, Limits, PoseChecker, TiltTorsion};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let design = Design::default();
    let checker = PoseChecker::new(&design, &Limits::default());
    let poses: Vec<_> = (0..64)
        .map(|k| {
            let k = k as f64;
            TiltTorsion::new(k * 0.7, 0.01 * k % 0.5, (k * 0.013) % 0.3 - 0.15)
                .to_rotation(&design.home_rotation())
        })
        .collect();
    let mut valid = 0usize;
    for i in 0..n {
        let (theta, v) = checker.inverse_home(black_box(&poses[i % 64]));
        valid += usize::from(v.is_empty() && theta.is_some());
    }
    println!("{valid} of {n} valid");
}
