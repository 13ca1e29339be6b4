//! Writes the paper-resolution workspace of each preset under three limit sets (default, the
//! paper's prototype, and a tight one), with and without the star-shape scan, as text: one line
//! per boundary point (slice torsion, ray, x, y, tilt, azimuth, bound_by, joints as f64 bits),
//! so two builds' outputs can be compared bit by bit or within the tolerance
//! (`cargo run --release -p vertebra --example workspace_dump > FILE`).
use vertebra::workspace::{compute_workspace, WorkspaceOptions};
use vertebra::{Design, Limits, Preset};

fn main() {
    let tight = Limits {
        cone_limit: 30f64.to_radians(),
        rod_clearance: 0.15,
        ..Limits::default()
    };
    for preset in Preset::ALL {
        let design = Design::preset(preset);
        for (name, limits) in [
            ("default", Limits::default()),
            ("prototype", Limits::paper_prototype()),
            ("tight", tight),
        ] {
            for scan in [true, false] {
                let options = WorkspaceOptions {
                    star_scan_step: if scan { 2f64.to_radians() } else { 0.0 },
                    ..Default::default()
                };
                let w = compute_workspace(&design, &limits, &options).unwrap();
                println!(
                    "# {preset} {name} scan={scan} slices={} star={} stop={:?}/{:?}",
                    w.slices.len(),
                    w.star_shaped,
                    w.stop_up,
                    w.stop_down
                );
                for s in &w.slices {
                    println!(
                        "S {:e} c {:e} {:e} star {} {:?} area {:e}",
                        s.torsion, s.center[0], s.center[1], s.star_shaped, s.non_star_rays, s.area
                    );
                    for (k, (p, j)) in s.boundary.iter().zip(&s.joints).enumerate() {
                        println!(
                            "P {k} {:e} {:e} {:e} {:e} {:?} {:e} {:e} {:e}",
                            p.x, p.y, p.tilt, p.azimuth, p.bound_by, j[0], j[1], j[2]
                        );
                    }
                }
            }
        }
    }
}
