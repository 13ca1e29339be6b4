//! Wall and CPU time of the issue-14 target, a 50-design sweep at 90 rays / 2°, on every
//! core and on one (CPU time from /proc/self/stat, Linux; the wall time suffers on a busy
//! machine, the CPU time much less). `cargo run --release -p vertebra --example explore_timing`.

use std::time::Instant;
use vertebra::explore::{sweep, ExploreOptions, Param, SweepSpec};
use vertebra::{Design, Limits};

/// User + system CPU seconds of this process so far (0 where /proc is absent).
fn cpu_seconds() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    // The fields after the command name (which is in parentheses).
    let rest = stat.rsplit(')').next().unwrap_or("");
    let f: Vec<f64> = rest
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    // utime and stime are fields 14 and 15 of the whole line, 12 and 13 after the name.
    (f.get(11).copied().unwrap_or(0.0) + f.get(12).copied().unwrap_or(0.0)) / 100.0
}

fn main() {
    let (d, l) = (Design::default(), Limits::default());
    let spec = SweepSpec {
        param: Param::ConeLimit,
        from: 30f64.to_radians(),
        to: 60f64.to_radians(),
        steps: 50,
    };
    for parallel in [false, true] {
        let o = ExploreOptions {
            parallel,
            ..ExploreOptions::default()
        };
        for _ in 0..3 {
            let (t, c) = (Instant::now(), cpu_seconds());
            let s = sweep(&d, &l, &spec, &o).unwrap();
            println!(
                "{}: {} designs, wall {:.3} s, CPU {:.2} s",
                if parallel { "every core" } else { "one core" },
                s.points.len(),
                t.elapsed().as_secs_f64(),
                cpu_seconds() - c
            );
        }
    }
}
