//! The swimming eel (issue 6): the wave travels, rest is home, joint speeds are derivatives,
//! and the report tells the truth.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::closed_form::angle_diff;
use vertebra::swim::{swim, Body, Gait, SwimDirection, SwimOptions};
use vertebra::{Design, Limits};

/// The time within one period at which joint k's bend peaks.
fn peak_time(gait: &Gait, body: &Body, k: usize) -> f64 {
    let s = body.joint_position(k);
    (0..10_000)
        .map(|i| i as f64 / 10_000.0 / gait.frequency)
        .max_by(|a, b| gait.bend(s, *a).yaw.total_cmp(&gait.bend(s, *b).yaw))
        .unwrap()
}

#[test]
fn the_wave_travels_tailward_forward_and_headward_backward() {
    let body = Body::default();
    for (direction, sign) in [
        (SwimDirection::Forward, 1.0),
        (SwimDirection::Backward, -1.0),
    ] {
        let gait = Gait {
            direction,
            ..Gait::default()
        };
        let period = 1.0 / gait.frequency;
        for k in 1..body.vertebrae {
            // the phase lag between neighbours is Δs/λ of a period, in the wave's direction
            let lag = angle_diff(
                peak_time(&gait, &body, k - 1) / period * std::f64::consts::TAU,
                peak_time(&gait, &body, k) / period * std::f64::consts::TAU,
            ) / std::f64::consts::TAU;
            let want =
                sign * (body.joint_position(k) - body.joint_position(k - 1)) / gait.wavelength;
            assert!((lag - want).abs() < 2e-4, "joint {k}: lag {lag} vs {want}");
        }
    }
}

#[test]
fn the_envelope_grows_toward_the_tail() {
    let g = Gait::default();
    let body = Body::default();
    let amplitudes: Vec<f64> = (0..body.vertebrae)
        .map(|k| g.amplitude(body.joint_position(k)))
        .collect();
    assert!(amplitudes.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn zero_amplitude_is_the_home_pose_everywhere() {
    let d = Design::default();
    let gait = Gait {
        tail_amplitude: 0.0,
        ..Gait::default()
    };
    let run = swim(
        &d,
        &Limits::default(),
        &gait,
        &Body::default(),
        &SwimOptions::default(),
    )
    .unwrap();
    for row in &run.samples {
        for s in row {
            let theta = s.theta.unwrap();
            for ((t, home), rate) in theta.iter().zip(d.home_theta()).zip(s.theta_dot.unwrap()) {
                assert!((t - home).abs() < 1e-12 && rate.abs() < 1e-12);
            }
            assert!(s.valid);
        }
    }
    assert!(run.report.feasible);
}

// Heavy (thousands of swims' worth of samples): native only; the wasm binding's node tests
// (tests/node/swim.test.mjs) check the same properties through the page's API.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn joint_speeds_match_finite_differences_of_the_joint_series() {
    let d = Design::default();
    let options = SwimOptions {
        duration: 1.0,
        rate: 2000.0,
        ..Default::default()
    };
    let run = swim(
        &d,
        &Limits::default(),
        &Gait::default(),
        &Body::default(),
        &options,
    )
    .unwrap();
    let h = 1.0 / options.rate;
    let mut checked = 0;
    for i in 1..run.times.len() - 1 {
        for k in 0..10 {
            let (Some(a), Some(b), Some(qd)) = (
                run.samples[i - 1][k].theta,
                run.samples[i + 1][k].theta,
                run.samples[i][k].theta_dot,
            ) else {
                continue;
            };
            for j in 0..3 {
                let fd = angle_diff(a[j], b[j]) / (2.0 * h);
                assert!(
                    (fd - qd[j]).abs() < 1e-4 * qd[j].abs().max(1.0),
                    "t {} v{k} θ̇{}: {fd} vs {}",
                    run.times[i],
                    j + 1,
                    qd[j]
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 10_000);
}

// Heavy (thousands of swims' worth of samples): native only; the wasm binding's node tests
// (tests/node/swim.test.mjs) check the same properties through the page's API.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn the_reports_infeasible_vertebrae_really_are_invalid() {
    use vertebra::{PoseChecker, Preset};
    // The orthogonal-axes design cannot take the default gait at the tail (see the swim demo).
    let d = Design::preset(Preset::OrthogonalAxes);
    let limits = Limits::default();
    let gait = Gait::default();
    let body = Body::default();
    let run = swim(&d, &limits, &gait, &body, &SwimOptions::default()).unwrap();
    let report = &run.report;
    assert!(!report.feasible);
    let checker = PoseChecker::new(&d, &limits);
    for v in &report.vertebrae {
        for [start, end] in &v.invalid_intervals {
            for (t, row) in run.times.iter().zip(&run.samples) {
                if t >= start && t <= end {
                    let bend = gait.bend(body.joint_position(v.index), *t);
                    let r = vertebra::swim::orientation_of(&bend, &d.home_rotation());
                    let (_, violations) = checker.inverse_home(&r);
                    assert!(
                        !violations.is_empty(),
                        "v{} at {t} should be invalid",
                        v.index
                    );
                    assert_eq!(row[v.index].violations, violations);
                    assert!(row[v.index].boundary_distance.unwrap() < 0.0);
                }
            }
        }
        assert_eq!(v.leaves_workspace, !v.invalid_intervals.is_empty());
    }
    // The largest amplitude: feasible at it, infeasible a little above it.
    let max = report.max_tail_amplitude.unwrap();
    assert!(max < gait.tail_amplitude);
    let at = |a: f64| {
        let g = Gait {
            tail_amplitude: a,
            ..gait
        };
        swim(
            &d,
            &limits,
            &g,
            &body,
            &SwimOptions {
                duration: 1.0,
                rate: 50.0,
                ..Default::default()
            },
        )
        .unwrap()
        .report
        .feasible
    };
    assert!(at(max));
    assert!(!at(max + 0.5f64.to_radians()));
}

#[test]
fn bad_gait_body_and_options_name_the_field() {
    let d = Design::default();
    let l = Limits::default();
    let err = swim(
        &d,
        &l,
        &Gait {
            frequency: f64::NAN,
            ..Gait::default()
        },
        &Body::default(),
        &SwimOptions::default(),
    )
    .unwrap_err();
    assert_eq!(err.field(), "gait.frequency");
    let err = swim(
        &d,
        &l,
        &Gait::default(),
        &Body {
            spacing: -1.0,
            ..Body::default()
        },
        &SwimOptions::default(),
    )
    .unwrap_err();
    assert_eq!(err.field(), "body.spacing");
    let err = swim(
        &d,
        &l,
        &Gait::default(),
        &Body::default(),
        &SwimOptions {
            duration: 1e9,
            rate: 1e9,
            ..Default::default()
        },
    )
    .unwrap_err();
    // The sample count names the option further above its default (1e9 s against 1 s).
    assert_eq!(err.field(), "options.duration");
}
