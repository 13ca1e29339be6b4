//! Property tests over random poses (native only: proptest does not run on wasm32).
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use vertebra::closed_form::angle_diff;
use vertebra::joint_velocities;
use vertebra::segment_distance_sq;
use vertebra::{
    direct_kinematics, inverse_kinematics, Design, Limits, Preset, Rotation, TiltTorsion, Vec3,
    YawPitchRoll,
};

fn presets() -> impl Strategy<Value = Design> {
    prop::sample::select(Preset::ALL.to_vec()).prop_map(Design::preset)
}

fn rotation_distance(a: &Rotation, b: &Rotation) -> f64 {
    (a.matrix() - b.matrix()).norm()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn yaw_pitch_roll_round_trips(yaw in -3.1f64..3.1, pitch in -1.55f64..1.55, roll in -3.1f64..3.1) {
        let o = YawPitchRoll::new(yaw, pitch, roll);
        let back = YawPitchRoll::from_rotation(&o.to_rotation());
        prop_assert!((back.yaw - yaw).abs() < 1e-9 && (back.pitch - pitch).abs() < 1e-9 && (back.roll - roll).abs() < 1e-9);
    }

    #[test]
    fn tilt_torsion_round_trips(d in presets(), azimuth in -3.1f64..3.1, tilt in 1e-3f64..3.1, torsion in -3.1f64..3.1) {
        let home = d.home_rotation();
        let t = TiltTorsion::new(azimuth, tilt, torsion);
        let back = TiltTorsion::from_rotation(&t.to_rotation(&home), &home);
        prop_assert!(angle_diff(back.azimuth, azimuth).abs() < 1e-9);
        prop_assert!((back.tilt - tilt).abs() < 1e-9);
        prop_assert!(angle_diff(back.torsion, torsion).abs() < 1e-9);
    }

    #[test]
    fn every_rotation_survives_each_representation(yaw in -3.1f64..3.1, pitch in -1.57f64..1.57, roll in -3.1f64..3.1) {
        let d = Design::default();
        let r = YawPitchRoll::new(yaw, pitch, roll).to_rotation();
        let via_ypr = YawPitchRoll::from_rotation(&r).to_rotation();
        let via_tt = TiltTorsion::from_rotation(&r, &d.home_rotation()).to_rotation(&d.home_rotation());
        let q = vertebra::to_quaternion(&r);
        let via_q = vertebra::from_quaternion([q.w, q.i, q.j, q.k]).unwrap();
        prop_assert!(rotation_distance(&r, &via_ypr) < 1e-9);
        prop_assert!(rotation_distance(&r, &via_tt) < 1e-9);
        prop_assert!(rotation_distance(&r, &via_q) < 1e-9);
    }

    /// DK∘IK: every inverse solution of an orientation has that orientation among its direct
    /// solutions.
    #[test]
    fn direct_of_inverse_gives_the_orientation_back(d in presets(), azimuth in -3.1f64..3.1, tilt in 0.0f64..0.9, torsion in -0.9f64..0.9) {
        let r = TiltTorsion::new(azimuth, tilt, torsion).to_rotation(&d.home_rotation());
        let limits = Limits::default();
        for s in inverse_kinematics(&d, &limits, &r).unwrap() {
            let direct = direct_kinematics(&d, &limits, s.theta).unwrap();
            let best = direct.iter().map(|x| rotation_distance(&x.orientation.to_rotation(), &r)).fold(f64::INFINITY, f64::min);
            prop_assert!(best < 1e-8, "θ = {:?}: nearest direct solution {best}", s.theta);
        }
    }

    /// IK∘DK: every direct solution of joints θ (off leg 3's singularity) has θ among its inverse
    /// solutions.
    #[test]
    fn inverse_of_direct_gives_the_joints_back(d in presets(), t1 in -0.6f64..0.9, t2 in -0.6f64..0.9, t3 in -3.1f64..3.1) {
        let limits = Limits::default();
        let theta = [t1, t2, t3];
        for s in direct_kinematics(&d, &limits, theta).unwrap() {
            if s.orientation.pitch.cos() < 1e-3 {
                continue; // yaw is not θ3's representative there (|pitch| ≥ π/2)
            }
            let inverse = inverse_kinematics(&d, &limits, &s.orientation.to_rotation()).unwrap();
            let best = inverse.iter().map(|x| (0..3).map(|k| angle_diff(x.theta[k], theta[k]).abs()).fold(0.0, f64::max)).fold(f64::INFINITY, f64::min);
            prop_assert!(best < 1e-7, "{s:?}: nearest inverse solution off by {best}");
        }
    }

}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn segment_distance_is_the_sampled_minimum(p in prop::array::uniform12(-1.0f64..1.0)) {
        let v = |k: usize| Vec3::new(p[k], p[k + 1], p[k + 2]);
        let (p1, q1, p2, q2) = (v(0), v(3), v(6), v(9));
        let exact = segment_distance_sq(p1, q1, p2, q2).sqrt();
        let mut sampled = f64::INFINITY;
        for i in 0..=100 {
            let a = p1 + (q1 - p1) * (i as f64 / 100.0);
            for j in 0..=100 {
                let b = p2 + (q2 - p2) * (j as f64 / 100.0);
                sampled = sampled.min((a - b).norm());
            }
        }
        prop_assert!(exact <= sampled + 1e-12, "exact {exact} above sampled {sampled}");
        prop_assert!(sampled - exact < 0.04, "exact {exact} far below sampled {sampled}");
    }
}

/// J⁻¹ = B⁻¹A against central finite differences of the inverse kinematics along
/// exp([ω]h)·R, at 2000 random poses of every preset (docs/design.md, "Velocities and singularities").
#[test]
fn inverse_jacobian_matches_finite_differences() {
    let mut rng = proptest::test_runner::TestRng::deterministic_rng(
        proptest::test_runner::RngAlgorithm::ChaCha,
    );
    let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * (rng.next_u64() as f64 / u64::MAX as f64);
    let h = 1e-6;
    let mut tested = 0;
    let mut worst: f64 = 0.0;
    while tested < 2000 {
        let d = Design::preset(Preset::ALL[tested % 3]);
        let r = TiltTorsion::new(uniform(-3.1, 3.1), uniform(0.0, 0.8), uniform(-0.8, 0.8))
            .to_rotation(&d.home_rotation());
        let omega = Vec3::new(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0));
        let home_mode = |r: &Rotation| {
            let (a, b) = (d.inverse_leg(0, r)?, d.inverse_leg(1, r)?);
            Some([a.minus, b.minus, YawPitchRoll::from_rotation(r).yaw])
        };
        let step = |s: f64| Rotation::from_scaled_axis(omega * s) * r;
        let (Some(theta), Some(plus), Some(minus)) =
            (home_mode(&r), home_mode(&step(h)), home_mode(&step(-h)))
        else {
            continue;
        };
        let Some(analytic) = joint_velocities(&d, &r, theta, omega) else {
            continue;
        };
        let (_, b) = vertebra::a_and_b(&d, &r, theta);
        if b.abs().min() < 0.05 {
            continue; // too close to a serial singularity for finite differences
        }
        for k in 0..3 {
            let numeric = angle_diff(minus[k], plus[k]) / (2.0 * h);
            let err = (numeric - analytic[k]).abs() / analytic[k].abs().max(1.0);
            worst = worst.max(err);
            assert!(
                err < 1e-7,
                "pose {tested}, θ̇{}: analytic {} vs numeric {numeric}",
                k + 1,
                analytic[k]
            );
        }
        tested += 1;
    }
    assert!(worst < 1e-7);
}

#[test]
fn degenerate_orientations_convert_exactly() {
    let d = Design::default();
    let home = d.home_rotation();
    // tilt = 0: azimuth undefined, the rotation is a pure torsion about z.
    let t = TiltTorsion::from_rotation(&TiltTorsion::new(1.0, 0.0, 0.4).to_rotation(&home), &home);
    assert_eq!((t.azimuth, t.tilt), (0.0, 0.0));
    assert!((t.torsion - 0.4).abs() < 1e-12);
    // tilt = π: upside down.
    let flipped = TiltTorsion::new(0.3, std::f64::consts::PI, 0.2).to_rotation(&home);
    let t = TiltTorsion::from_rotation(&flipped, &home);
    assert!(rotation_distance(&t.to_rotation(&home), &flipped) < 1e-9);
    // pitch = ±π/2: yaw and roll merge.
    for pitch in [std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2] {
        let r = YawPitchRoll::new(0.7, pitch, 0.2).to_rotation();
        let o = YawPitchRoll::from_rotation(&r);
        assert_eq!(o.roll, 0.0);
        assert!(rotation_distance(&o.to_rotation(), &r) < 1e-9);
    }
}
