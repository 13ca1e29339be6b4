//! Prints the feasibility of the default gait on each preset with default limits.
use vertebra::swim::{swim, Body, Gait, SwimOptions};
use vertebra::{Design, Limits, Preset};

fn main() {
    for p in Preset::ALL {
        let run = swim(
            &Design::preset(p),
            &Limits::default(),
            &Gait::default(),
            &Body::default(),
            &SwimOptions::default(),
        )
        .expect("valid");
        let r = &run.report;
        println!(
            "{p}: feasible {} max tail amplitude {:?}° envelope fits {} ({:.0}% valid, first invalid {:?})",
            r.feasible,
            r.max_tail_amplitude.map(f64::to_degrees),
            r.paper_envelope.fits,
            100.0 * r.paper_envelope.valid_fraction,
            r.paper_envelope.first_invalid.map(|f| (f.bend.map(f64::to_degrees), f.violations.names()))
        );
        for v in &r.vertebrae {
            println!(
                "  v{} s={:.2} leaves {} frac {:.2} worst {:?} broken {:?}",
                v.index,
                v.position,
                v.leaves_workspace,
                v.invalid_fraction,
                v.worst_distance.map(f64::to_degrees),
                v.broken.names()
            );
        }
    }
}
