//! The paper's prototype numbers (docs/prototype.md): the bound |θ3 − ψ| ≤ atan(1/√cos t) −
//! atan(√cos t) between leg 3's actuated joint and the torsion, and the infeasibility of the
//! paper's four ranges together.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use vertebra::closed_form::wrap;
use vertebra::{Design, Preset, TiltTorsion, YawPitchRoll};

/// The largest |θ3 − ψ| at tilt `t` (docs/prototype.md), for t < π/2.
fn bound(t: f64) -> f64 {
    let c = t.cos().sqrt();
    (1.0 / c).atan() - c.atan()
}

/// θ3 − home yaw, wrapped to (−π, π].
fn theta3_from_home(d: &Design, t: &TiltTorsion) -> f64 {
    let r = t.to_rotation(&d.home_rotation());
    wrap(YawPitchRoll::from_rotation(&r).yaw - d.home().yaw)
}

fn presets() -> impl Strategy<Value = Design> {
    prop::sample::select(Preset::ALL.to_vec()).prop_map(Design::preset)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// The bound holds at every pose of every preset with tilt below 90° (their homes are pure
    /// yaw rotations, which the derivation needs).
    #[test]
    fn yaw_minus_torsion_is_bounded_by_the_tilt(
        d in presets(),
        azimuth in -PI..PI,
        tilt in 0.0f64..1.5,
        torsion in -PI..PI,
    ) {
        let t = TiltTorsion::new(azimuth, tilt, torsion);
        let gap = wrap(theta3_from_home(&d, &t) - torsion);
        prop_assert!(gap.abs() <= bound(tilt) + 1e-12, "gap {gap} > bound {}", bound(tilt));
    }
}

#[test]
fn the_bound_is_reached_where_tan_of_the_relative_angle_is_root_cos_tilt() {
    let d = Design::default();
    for tilt_deg in [10.0, 30.0, 35.0, 60.0, 85.0] {
        let tilt: f64 = f64::to_radians(tilt_deg);
        // β = torsion − azimuth + home yaw with tan β = √cos t (docs/prototype.md).
        let beta = tilt.cos().sqrt().atan();
        for azimuth in [-2.0, 0.0, 1.0] {
            let torsion = beta + azimuth - d.home().yaw;
            let t = TiltTorsion::new(azimuth, tilt, torsion);
            let gap = wrap(theta3_from_home(&d, &t) - torsion);
            assert!(
                (gap - bound(tilt)).abs() < 1e-12,
                "{tilt_deg}°: {gap} vs {}",
                bound(tilt)
            );
        }
    }
    // The figures quoted in docs/prototype.md.
    assert!((bound(30f64.to_radians()).to_degrees() - 4.117).abs() < 1e-3);
    assert!((bound(35f64.to_radians()).to_degrees() - 5.705).abs() < 1e-3);
    // tan(bound) = (1 − cos t) / (2 √cos t), the same number.
    let t = 0.7f64;
    assert!((bound(t).tan() - (1.0 - t.cos()) / (2.0 * t.cos().sqrt())).abs() < 1e-15);
}

#[test]
fn past_ninety_degrees_of_tilt_no_such_bound_holds() {
    // With cos t < 0 (the formula's √cos t is not real), θ3 − ψ reaches nearly 180°: at
    // β = torsion − azimuth + home yaw just above 0, yaw − azimuth = atan2(sin β, cos t cos β)
    // is near π. The bound needs t < 90°.
    let d = Design::default();
    let beta = 0.01;
    let torsion = beta - d.home().yaw;
    let t = TiltTorsion::new(0.0, 100f64.to_radians(), torsion);
    assert!(wrap(theta3_from_home(&d, &t) - torsion).abs() > 170f64.to_radians());
    assert!(bound(100f64.to_radians()).is_nan());
    assert!(bound(89f64.to_radians()) < FRAC_PI_2);
}

/// Whether the home working mode of each leg puts θ1, θ2 in [−17°, 38°] at this pose (the
/// paper's ranges are those of its workspace, which keeps the home working mode).
fn joints_in_paper_range(d: &Design, t: &TiltTorsion) -> bool {
    let r = t.to_rotation(&d.home_rotation());
    let (lo, hi) = (-17f64.to_radians(), 38f64.to_radians());
    (0..2).all(|i| {
        d.inverse_leg(i, &r)
            .is_some_and(|roots| (lo..=hi).contains(&wrap(roots.minus - d.home_theta()[i])))
    })
}

#[test]
fn the_papers_four_ranges_cannot_hold_together() {
    // Over the poses with θ1, θ2 ∈ [−17°, 38°] (home working mode, whatever the other
    // constraints) and |ψ| ≤ 18° that home reaches along its ray, the largest |θ3| (from home)
    // stays under 24°, far from the paper's 35°. Dense grid: torsion every 1°, azimuth every
    // 1°, tilt every 0.5° up to 89.5°. Every ray leaves that set by tilt 38.5° and comes back
    // only past 85°, in a region cut off from home (docs/prototype.md), where |θ3| reaches
    // 96°: the claim is about the part connected to home.
    let d = Design::default();
    let mut max_theta3: f64 = 0.0;
    let mut max_exit: f64 = 0.0;
    let mut min_reentry: f64 = f64::INFINITY;
    for torsion_deg in -18..=18 {
        let torsion = f64::from(torsion_deg).to_radians();
        for az in 0..360 {
            let azimuth = f64::from(az).to_radians();
            let mut exited = false;
            for k in 0..180 {
                let tilt = (0.5 * f64::from(k)).to_radians();
                let t = TiltTorsion::new(azimuth, tilt, torsion);
                match (joints_in_paper_range(&d, &t), exited) {
                    (true, false) => max_theta3 = max_theta3.max(theta3_from_home(&d, &t).abs()),
                    (false, false) => {
                        exited = true;
                        max_exit = max_exit.max(tilt);
                    }
                    (true, true) => min_reentry = min_reentry.min(tilt),
                    (false, true) => {}
                }
            }
        }
    }
    let (m, exit, back) = (
        max_theta3.to_degrees(),
        max_exit.to_degrees(),
        min_reentry.to_degrees(),
    );
    assert!(m > 20.0 && m < 24.0, "max |θ3| {m}°");
    assert!(
        exit <= 39.0 && back >= 80.0,
        "exit {exit}°, re-entry {back}°"
    );
    // The bound alone, with the largest tilt, gives 18° + g(39°) ≈ 25.2°: the largest tilt
    // and the largest gap are not reached together. And θ3 = 35° would need
    // |ψ| ≥ 35° − g(39°) > 27°.
    assert!(18.0 + bound(39f64.to_radians()).to_degrees() < 25.5);
    assert!(35.0 - bound(39f64.to_radians()).to_degrees() > 27.0);
    eprintln!("max |θ3| {m:.3}°, rays leave by tilt {exit}°, re-enter from {back}°");
}
