//! The fast rotation and the trials against the T&T rotation and the scalar check.

use super::*;
use crate::{Preset, TiltTorsion};
use std::f64::consts::PI;

/// The fast rotation is the T&T one at every tilt up to the cap (π).
#[test]
fn rotation_is_tilt_torsion_to_the_cap() {
    let d = Design::preset(Preset::OrthogonalAxes);
    let home = d.home_rotation();
    let mut worst: f64 = 0.0;
    for i in 0..=200 {
        let tilt = PI * i as f64 / 200.0;
        for (j, torsion) in [-3.0, -0.7, 0.0, 0.4, 2.9].into_iter().enumerate() {
            let ev = Evaluator::new(&d, &Limits::default(), torsion);
            let azimuth = 0.37 * i as f64 + 1.3 * j as f64;
            let (x, y) = (tilt * math::cos(azimuth), tilt * math::sin(azimuth));
            let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&home);
            worst = worst.max((ev.rotation(x, y) - r.matrix()).abs().max());
        }
    }
    assert!(worst < 4e-15, "{worst}");
}

/// The fast rotation and the evaluation agree with `TiltTorsion::to_rotation` and
/// `PoseChecker::inverse_home` on random points of random planes, for every preset.
#[test]
fn agrees_with_inverse_home() {
    let mut rnd = crate::test_rng::uniform(0x2545_f491_4f6c_dd1d_u64);
    let limits = Limits::default();
    let mut valid = 0;
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        let checker = PoseChecker::new(&d, &limits);
        for _ in 0..3000 {
            let torsion = (rnd() - 0.5) * 2.0;
            let (x, y) = ((rnd() - 0.5) * 1.6, (rnd() - 0.5) * 1.6);
            let ev = Evaluator::new(&d, &limits, torsion);
            let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&d.home_rotation());
            assert!((ev.rotation(x, y) - r.matrix()).abs().max() < 1e-14);
            let (theta, v) = checker.inverse_home(&r);
            let p = ev.eval(x, y);
            assert_eq!(p.violations(), v, "{preset} ({x}, {y}) at {torsion}");
            assert_eq!(p.theta().is_some(), theta.is_some());
            if let (Some(a), Some(b)) = (p.theta(), theta) {
                assert!((0..3).all(|i| (a[i] - b[i]).abs() < 1e-12));
            }
            // The partial check agrees on validity and finds the first broken constraint.
            let q = ev.trial(x, y);
            assert_eq!(q.valid(), v.is_empty());
            assert_eq!(q.violations().first(), v.first());
            // So do the verdicts and the trials of two points at once, in either lane.
            for (i, [xs, ys]) in [[[x, 0.1], [y, -0.2]], [[-0.3, x], [0.2, y]]]
                .into_iter()
                .enumerate()
            {
                assert_eq!(
                    ev.valid_lanes::<F>(&xs, &ys, &[0, 1]) >> i & 1 == 1,
                    v.is_empty()
                );
                // The scalar verdict (wasm's), either leg first.
                let m = ev.rotation(x, y);
                assert_eq!(checker.home_valid(&m, 0), v.is_empty());
                assert_eq!(checker.home_valid(&m, 1), v.is_empty());
                let t = ev.trial_lanes(xs, ys)[i];
                let s = ev.trial(x, y);
                assert_eq!(t.violations(), s.violations());
                assert_eq!(t.joints(), s.joints());
                let bits = |p: &Point| p.guide.slacks.map(f64::to_bits);
                assert_eq!(bits(&t), bits(&s), "{preset} ({x}, {y}) at {torsion}");
            }
            // Slack signs match the verdicts.
            for c in Constraint::ALL {
                let s = p.guide.slacks[c.code() as usize];
                if s.is_finite() && s.abs() > 1e-9 {
                    assert_eq!(s < 0.0, v.contains(c), "{c} slack {s}");
                }
            }
            valid += usize::from(v.is_empty());
        }
    }
    assert!(valid > 500, "only {valid} valid samples");
}

/// [`Evaluator::trial_four`] on AVX, where the lockstep tracing uses it.
///
/// # Safety
///
/// Only where `is_x86_feature_detected!("avx")`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn trial_four_avx(a: &Evaluator, b: &Evaluator, xs: [f64; 4], ys: [f64; 4]) -> [Point; 4] {
    a.trial_four(b, xs, ys)
}

/// Four trials on two torsion planes at once are each plane's scalar trial, bit for bit:
/// verdict, slacks and joints, on random points (valid and not) of random plane pairs.
#[cfg(target_arch = "x86_64")]
#[test]
fn four_trials_on_two_planes_are_the_scalar_trials() {
    if !std::is_x86_feature_detected!("avx") {
        return;
    }
    let mut rnd = crate::test_rng::uniform(0x9e37_79b9_7f4a_7c15_u64);
    let (mut valid, mut invalid) = (0, 0);
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        for _ in 0..500 {
            let (ta, tb) = ((rnd() - 0.5) * 2.0, (rnd() - 0.5) * 2.0);
            let (a, b) = (
                Evaluator::new(&d, &Limits::default(), ta),
                Evaluator::new(&d, &Limits::default(), tb),
            );
            let xs: [f64; 4] = std::array::from_fn(|_| (rnd() - 0.5) * 1.6);
            let ys: [f64; 4] = std::array::from_fn(|_| (rnd() - 0.5) * 1.6);
            // SAFETY: AVX is there.
            let four = unsafe { trial_four_avx(&a, &b, xs, ys) };
            for (i, t) in four.iter().enumerate() {
                let ev = if i < 2 { &a } else { &b };
                let s = ev.trial(xs[i], ys[i]);
                assert_eq!(t.violations(), s.violations(), "{preset} lane {i}");
                assert_eq!(t.joints(), s.joints(), "{preset} lane {i}");
                let bits = |p: &Point| p.guide.slacks.map(f64::to_bits);
                assert_eq!(bits(t), bits(&s), "{preset} lane {i}");
                if s.valid() {
                    valid += 1;
                } else {
                    invalid += 1;
                }
            }
        }
    }
    assert!(
        valid > 300 && invalid > 300,
        "{valid} valid, {invalid} invalid"
    );
}
