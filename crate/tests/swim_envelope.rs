//! The paper's swimming envelope (±30° eel yaw, ±15° pitch, ±4° roll per vertebra) answered per
//! design and limit preset (docs/prototype.md): it never fits; the largest fraction that does,
//! the binding constraint, and the eel yaw allowed on each side.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::swim::{swim, Body, Gait, SwimOptions};
use vertebra::{Constraint, Design, Limits, Preset};

struct Expected {
    preset: Preset,
    prototype: bool,
    scale: f64,
    yaw: [f64; 2],
    yaw_bound_by: [Option<Constraint>; 2],
}

#[test]
fn envelope_figures_per_design() {
    use Constraint::{BaseB1, ConeB1, ConeC1};
    let cases = [
        (
            Preset::ParallelActuators,
            false,
            0.3618,
            [-16.43, 44.99],
            [Some(BaseB1), Some(ConeB1)],
        ),
        (
            Preset::ParallelAxes,
            false,
            0.3615,
            [-16.43, 50.25],
            [Some(BaseB1), Some(ConeC1)],
        ),
        (
            Preset::OrthogonalAxes,
            false,
            0.2545,
            [-11.54, 90.0],
            [Some(BaseB1), None],
        ),
        (
            Preset::ParallelActuators,
            true,
            0.3741,
            [-16.99, 34.82],
            [Some(BaseB1), Some(ConeB1)],
        ),
        (
            Preset::ParallelAxes,
            true,
            0.3738,
            [-17.0, 40.57],
            [Some(BaseB1), Some(ConeC1)],
        ),
        (
            Preset::OrthogonalAxes,
            true,
            0.2632,
            [-11.93, 84.21],
            [Some(BaseB1), Some(ConeB1)],
        ),
    ]
    .map(|(preset, prototype, scale, yaw, yaw_bound_by)| Expected {
        preset,
        prototype,
        scale,
        yaw,
        yaw_bound_by,
    });
    let options = SwimOptions {
        duration: 0.02,
        rate: 50.0,
        ..Default::default()
    };
    for c in cases {
        let limits = if c.prototype {
            Limits::paper_prototype()
        } else {
            Limits::default()
        };
        let d = Design::preset(c.preset);
        let run = swim(&d, &limits, &Gait::default(), &Body::default(), &options).unwrap();
        let e = run.report.paper_envelope;
        let name = format!(
            "{} {}",
            c.preset,
            if c.prototype {
                "paper-prototype"
            } else {
                "default"
            }
        );
        assert!(!e.fits, "{name}");
        assert!(
            (e.scale - c.scale).abs() < 2e-4,
            "{name}: scale {}",
            e.scale
        );
        // What binds: leg 2's knee clearance at the (−, −, −) corner of the scaled box.
        let vertebra::swim::EnvelopeFailure {
            bend,
            violations: broken,
        } = e
            .binding
            .expect("a binding constraint when it does not fit");
        assert_eq!(broken.first(), Some(Constraint::BaseB2), "{name}");
        let corner = [30f64, 15.0, 4.0].map(|h| -(h * e.scale).to_radians());
        assert!(
            bend.iter().zip(corner).all(|(b, c)| (b - c).abs() < 1e-3),
            "{name}: {bend:?}"
        );
        let yaw = e.yaw_range.map(f64::to_degrees);
        assert!(
            (yaw[0] - c.yaw[0]).abs() < 0.02 && (yaw[1] - c.yaw[1]).abs() < 0.02,
            "{name}: {yaw:?}"
        );
        assert_eq!(e.yaw_bound_by, c.yaw_bound_by, "{name}");
    }
}

#[test]
fn the_prototype_knee_clearance_caps_the_eel_yaw_at_minus_17_degrees() {
    // Eel yaw about x moves the parallel-actuators legs as a parallelogram, θ1 = θ2 = yaw:
    // θ_i ≥ −17° caps the negative side at −17°, within the 0.01° search.
    let d = Design::default();
    let o = SwimOptions {
        duration: 0.02,
        rate: 50.0,
        ..Default::default()
    };
    let run = swim(
        &d,
        &Limits::paper_prototype(),
        &Gait::default(),
        &Body::default(),
        &o,
    )
    .unwrap();
    let e = run.report.paper_envelope;
    assert!((e.yaw_range[0].to_degrees() + 17.0).abs() < 0.015);
    assert!(e.yaw_range[1].to_degrees() > 30.0); // the paper's +30° side fits
}
