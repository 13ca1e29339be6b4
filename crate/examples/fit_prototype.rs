//! Refits `Limits::paper_prototype()` (docs/prototype.md): the cone half-angle ("Lima", the
//! same at B_i and C_i) and the knee-cone rotation γ that bring the parallel-actuators
//! workspace's joint ranges closest to the paper's θ1, θ2 ∈ [−17°, 38°], θ3 ∈ [−35°, 35°]
//! (θ3 measured from home), with the knee clearance fixed at θ_i ≥ −17°.
//!
//! A coarse grid (1° of cone, 2° of γ, coarse workspaces), then a coordinate search at the
//! paper's resolution (360 rays, 1° torsion steps, 0.01° tolerance) with halving steps. The
//! objective is the largest of the six range residuals (|lo − paper lo|, |hi − paper hi| of θ1,
//! θ2, θ3).
//!
//! `cargo run --release -p vertebra --example fit_prototype`

use vertebra::workspace::{compute_workspace, WorkspaceOptions};
use vertebra::{Design, Limits};

const PAPER: [[f64; 2]; 3] = [[-17.0, 38.0], [-17.0, 38.0], [-35.0, 35.0]];

struct Fit {
    ranges: [[f64; 2]; 3],
    torsion: [f64; 2],
    worst: f64,
}

fn evaluate(cone_deg: f64, rotation_deg: f64, options: &WorkspaceOptions) -> Option<Fit> {
    let limits = Limits {
        cone_limit: cone_deg.to_radians(),
        knee_cone_rotation: rotation_deg.to_radians(),
        ..Limits::paper_prototype()
    };
    let w = compute_workspace(&Design::default(), &limits, options).ok()?;
    let ranges = w.joint_ranges_from_home?.map(|r| r.map(f64::to_degrees));
    let torsion = w.torsion_range?.map(f64::to_degrees);
    let worst = (0..3)
        .flat_map(|j| (0..2).map(move |k| (j, k)))
        .map(|(j, k)| (ranges[j][k] - PAPER[j][k]).abs())
        .fold(0.0, f64::max);
    Some(Fit {
        ranges,
        torsion,
        worst,
    })
}

fn report(cone: f64, rotation: f64, f: &Fit) {
    println!("cone {cone:.3}°, knee-cone rotation {rotation:.3}° (positive: towards x = 0)");
    for (j, name) in ["θ1", "θ2", "θ3 − home"].iter().enumerate() {
        println!(
            "  {name}: [{:.2}°, {:.2}°], paper [{}°, {}°], residuals {:+.2}°, {:+.2}°",
            f.ranges[j][0],
            f.ranges[j][1],
            PAPER[j][0],
            PAPER[j][1],
            f.ranges[j][0] - PAPER[j][0],
            f.ranges[j][1] - PAPER[j][1]
        );
    }
    println!(
        "  torsion: [{:.1}°, {:.1}°], paper [−18°, 18°]; worst actuated residual {:.2}°",
        f.torsion[0], f.torsion[1], f.worst
    );
}

fn main() {
    // `fit_prototype CONE_DEG ROTATION_DEG [TORSION_STEP_DEG]` evaluates one pair (by default
    // at the paper's resolution, 1° torsion steps).
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if let [cone, rotation, ref rest @ ..] = args[..] {
        let options = WorkspaceOptions {
            torsion_step: rest.first().copied().unwrap_or(1.0).to_radians(),
            ..Default::default()
        };
        match evaluate(cone, rotation, &options) {
            Some(f) => report(cone, rotation, &f),
            None => println!("no workspace"),
        }
        return;
    }
    let coarse = WorkspaceOptions {
        rays: 90,
        torsion_step: 0.5f64.to_radians(),
        tolerance: 0.02f64.to_radians(),
        ..Default::default()
    };
    // Torsion slices every 0.1°: θ3's extremes sit at the top and bottom slices, so at 1° steps
    // they move in 1° jumps.
    let fine = WorkspaceOptions {
        torsion_step: 0.1f64.to_radians(),
        ..Default::default()
    };
    let mut grid = Vec::new();
    for cone in (60..=92).map(|c| 0.5 * f64::from(c)) {
        for rotation in (-10..=30).map(f64::from) {
            if let Some(f) = evaluate(cone, rotation, &coarse) {
                grid.push((f.worst, cone, rotation));
            }
        }
    }
    grid.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Up to four starts, 3° apart, from the best grid points.
    let mut starts: Vec<(f64, f64, f64)> = Vec::new();
    for g in &grid {
        if starts.len() < 4
            && starts
                .iter()
                .all(|s| (s.1 - g.1).abs() + (s.2 - g.2).abs() > 3.0)
        {
            starts.push(*g);
        }
    }
    let mut best = (f64::INFINITY, 0.0, 0.0);
    for (worst, mut cone, mut rotation) in starts {
        println!("start: cone {cone:.1}°, rotation {rotation:.1}°, coarse residual {worst:.2}°");
        let mut score = evaluate(cone, rotation, &fine).map_or(f64::INFINITY, |f| f.worst);
        let mut step = 0.5;
        while step >= 0.02 {
            let mut moved = false;
            for (dc, dr) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
                if let Some(f) = evaluate(cone + dc, rotation + dr, &fine) {
                    if f.worst < score {
                        (score, cone, rotation) = (f.worst, cone + dc, rotation + dr);
                        moved = true;
                    }
                }
            }
            if !moved {
                step /= 2.0;
            }
        }
        println!("  → cone {cone:.3}°, rotation {rotation:.3}°, residual {score:.3}°");
        if score < best.0 {
            best = (score, cone, rotation);
        }
    }
    let (_, cone, rotation) = best;
    for (name, options) in [
        ("fit, 0.1° torsion steps", fine),
        (
            "the same at the CLI's default resolution",
            WorkspaceOptions::default(),
        ),
    ] {
        let f = evaluate(cone, rotation, &options).expect("the best fit has a workspace");
        print!("{name}: ");
        report(cone, rotation, &f);
    }
}
