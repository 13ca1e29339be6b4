//! Core properties over deterministic pseudo-random poses, the same bodies natively and in
//! wasm (`wasm-pack test --node crate`; proptest itself does not run on wasm32): orientation
//! round trips, inverse then direct kinematics closing the loop, the pose check agreeing with
//! the inverse, and the Jacobian matching a finite difference.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::closed_form::angle_diff;
use vertebra::joint_velocities;
use vertebra::{
    check_pose, direct_kinematics, inverse_kinematics, Design, Limits, Preset, TiltTorsion, Vec3,
    YawPitchRoll,
};

/// A deterministic sequence in [0, 1) (64-bit LCG, top 53 bits).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

const CASES: usize = 500;

#[test]
fn orientations_round_trip() {
    let mut g = Lcg(1);
    for preset in Preset::ALL {
        let home = Design::preset(preset).home_rotation();
        for _ in 0..CASES {
            let o = YawPitchRoll::new(g.range(-3.1, 3.1), g.range(-1.5, 1.5), g.range(-3.1, 3.1));
            let back = YawPitchRoll::from_rotation(&o.to_rotation());
            assert!((back.yaw - o.yaw).abs() < 1e-9 && (back.pitch - o.pitch).abs() < 1e-9);
            assert!((back.roll - o.roll).abs() < 1e-9);
            let t = TiltTorsion::new(g.range(-3.1, 3.1), g.range(1e-3, 3.1), g.range(-3.1, 3.1));
            let tb = TiltTorsion::from_rotation(&t.to_rotation(&home), &home);
            assert!(angle_diff(tb.azimuth, t.azimuth).abs() < 1e-9);
            assert!((tb.tilt - t.tilt).abs() < 1e-9);
            assert!(angle_diff(tb.torsion, t.torsion).abs() < 1e-9);
        }
    }
}

#[test]
fn inverse_then_direct_closes_the_loop_and_the_check_agrees() {
    let mut g = Lcg(2);
    let limits = Limits::default();
    let mut solved = 0;
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        for _ in 0..CASES {
            let t = TiltTorsion::new(g.range(-3.1, 3.1), g.range(0.0, 0.6), g.range(-0.5, 0.5));
            let r = t.to_rotation(&d.home_rotation());
            let o = YawPitchRoll::from_rotation(&r);
            for s in inverse_kinematics(&d, &limits, &r).unwrap() {
                solved += 1;
                assert_eq!(check_pose(&d, &limits, &r, s.theta), s.violations);
                let direct = direct_kinematics(&d, &limits, s.theta).unwrap();
                let found = direct.iter().any(|x| {
                    (x.orientation.to_rotation().matrix() - r.matrix()).norm() < 1e-8
                        || (x.degenerate && angle_diff(x.orientation.yaw, o.yaw).abs() < 1e-8)
                });
                assert!(
                    found,
                    "{preset}: direct kinematics of {:?} misses {o:?}",
                    s.theta
                );
            }
        }
    }
    assert!(solved > CASES);
}

#[test]
fn joint_velocities_match_a_finite_difference() {
    let mut g = Lcg(3);
    let limits = Limits::default();
    let h = 1e-6;
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        for _ in 0..CASES / 5 {
            let t = TiltTorsion::new(g.range(-3.1, 3.1), g.range(0.0, 0.3), g.range(-0.2, 0.2));
            let r = t.to_rotation(&d.home_rotation());
            let Some(s) = inverse_kinematics(&d, &limits, &r)
                .unwrap()
                .into_iter()
                .next()
            else {
                continue;
            };
            let omega = Vec3::new(g.range(-1.0, 1.0), g.range(-1.0, 1.0), g.range(-1.0, 1.0));
            let Some(rate) = joint_velocities(&d, &r, s.theta, omega) else {
                continue;
            };
            // Rotate by ω·h in the fixed frame and solve the same working modes again.
            let step = nalgebra::Rotation3::new(omega * h) * r;
            let next = inverse_kinematics(&d, &limits, &step).unwrap();
            let Some(n) = next.iter().find(|n| n.working_mode == s.working_mode) else {
                continue;
            };
            for i in 0..3 {
                let fd = angle_diff(s.theta[i], n.theta[i]) / h;
                assert!(
                    (fd - rate[i]).abs() < 1e-4 * rate[i].abs().max(1.0),
                    "{preset} θ{i}: {fd} vs {}",
                    rate[i]
                );
            }
        }
    }
}
