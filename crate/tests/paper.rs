//! The paper's worked examples and the presets' home properties, from the shared vectors in
//! `tests/vectors/paper.json`. The same bodies run natively and under `wasm-pack test --node`.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use serde_json::Value;
use vertebra::angular_velocity;
use vertebra::{
    direct_kinematics, inverse_kinematics, jacobians, Design, Limits, Preset, Vec3, YawPitchRoll,
};

fn vectors() -> Value {
    serde_json::from_str(include_str!("../../tests/vectors/paper.json")).expect("paper.json parses")
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

fn nums<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("an array");
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| num(&a[i]))
}

fn design(v: &Value) -> Design {
    Design::preset(v.as_str().unwrap().parse::<Preset>().unwrap())
}

fn close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} ± {tol}"
    );
}

#[test]
fn direct_kinematics_matches_fig_13() {
    let v = vectors();
    let tol = num(&v["tolerance"]);
    for case in v["direct"].as_array().unwrap() {
        let d = design(&case["design"]);
        let theta = nums::<3>(&case["theta"]);
        let got = direct_kinematics(&d, &Limits::default(), theta).unwrap();
        let want = case["solutions"].as_array().unwrap();
        assert_eq!(got.len(), want.len(), "number of direct solutions");
        for w in want {
            let pitch = num(&w["pitch"]);
            let roll = num(&w["roll"]);
            let loose = w["looseTolerance"].as_f64().unwrap_or(tol);
            let s = got
                .iter()
                .find(|s| {
                    (s.orientation.pitch - pitch).abs() < loose
                        && (s.orientation.roll - roll).abs() < loose
                })
                .unwrap_or_else(|| panic!("no solution near pitch {pitch}, roll {roll}: {got:?}"));
            assert_eq!(s.degenerate, w["degenerate"].as_bool().unwrap());
            assert_eq!(s.valid, w["valid"].as_bool().unwrap(), "validity of {s:?}");
            assert_eq!(s.orientation.yaw, theta[2], "yaw is θ3");
            if let Some(m) = w["assemblyMode"].as_i64() {
                assert_eq!(i64::from(s.assembly_mode), m);
            }
            let r = s.orientation.to_rotation();
            let j = jacobians(&d, &r, theta, 0.05);
            if let Some(det) = w["detA"].as_f64() {
                close(j.det_a, det, 5e-4, "det A");
            }
            if w["bDiagonal"].is_array() {
                let b = nums::<3>(&w["bDiagonal"]);
                for (k, want) in b.iter().enumerate() {
                    close(j.b[k][k], *want, 5e-4, "B diagonal");
                }
            }
        }
        // The physical solution is the first one listed, and the only valid one.
        assert!(got[0].valid && !got[0].degenerate && got[0].assembly_mode == 1);
        assert_eq!(got.iter().filter(|s| s.valid).count(), 1);
    }
}

#[test]
fn degenerate_solutions_sit_on_a_serial_singularity_of_leg_1() {
    let d = Design::default();
    let theta = [0.1, 0.2, std::f64::consts::FRAC_PI_4];
    for s in direct_kinematics(&d, &Limits::default(), theta).unwrap() {
        let j = jacobians(&d, &s.orientation.to_rotation(), theta, 0.05);
        if s.degenerate {
            assert!(j.b[0][0].abs() < 1e-9, "B_11 = 0 at a degenerate solution");
            assert!(j.j_inv.is_none() || j.cond_j_inv > 1e6);
        }
    }
}

#[test]
fn inverse_kinematics_matches_fig_14() {
    let v = vectors();
    let tol = num(&v["tolerance"]);
    for case in v["inverse"].as_array().unwrap() {
        let d = design(&case["design"]);
        let o = &case["orientation"];
        let ypr = YawPitchRoll::new(num(&o["yaw"]), num(&o["pitch"]), num(&o["roll"]));
        let got = inverse_kinematics(&d, &Limits::default(), &ypr.to_rotation()).unwrap();
        assert_eq!(got.len(), 4);
        let t1 = nums::<2>(&case["theta1"]);
        let t2 = nums::<2>(&case["theta2"]);
        for (s, (m1, m2)) in got.iter().zip([(0, 0), (0, 1), (1, 0), (1, 1)]) {
            close(s.theta[0], t1[m1], tol, "θ1");
            close(s.theta[1], t2[m2], tol, "θ2");
            close(s.theta[2], ypr.yaw, 1e-12, "θ3 = yaw");
            let want_mode = [[1, -1][m1], [1, -1][m2]];
            assert_eq!(s.working_mode, want_mode);
        }
        let home = nums::<3>(&case["homeMode"]);
        for (got, want) in got[0].theta.iter().zip(home) {
            close(*got, want, tol, "home working mode");
        }
        // θ1 = −21.4° drops crank 1 by L sin θ1 = 0.258 > the default base clearance 0.2 (the
        // paper's prototype range is θ1 ≥ −17°): only that constraint is broken.
        assert_eq!(got[0].violations.names(), vec!["base_b1"]);
        for s in &got[1..] {
            let wrong_mode = s.violations.contains(vertebra::Constraint::WorkingModeLeg1)
                || s.violations.contains(vertebra::Constraint::WorkingModeLeg2);
            assert!(
                wrong_mode && !s.valid,
                "other modes break the working mode: {s:?}"
            );
        }
    }
}

#[test]
fn presets_home_properties() {
    let v = vectors();
    for case in v["home"].as_array().unwrap() {
        let d = design(&case["design"]);
        let theta = nums::<3>(&case["theta"]);
        for (got, want) in d.home_theta().iter().zip(theta) {
            close(*got, want, 1e-12, "home joints");
        }
        let r = d.home_rotation();
        let j = jacobians(&d, &r, theta, 0.05);
        close(j.cond_a, num(&case["condA"]), 1e-12, "κ(A) at home");
        close(j.det_a, num(&case["detA"]), 1e-12, "det A at home");
        let b = nums::<3>(&case["bDiagonal"]);
        for (k, want) in b.iter().enumerate() {
            close(j.b[k][k], *want, 1e-12, "B at home");
        }
        assert_eq!(j.singular, None);
        if case["omegaForThetaDot110"].is_array() {
            let w = nums::<3>(&case["omegaForThetaDot110"]);
            let got = angular_velocity(&d, &r, theta, Vec3::new(1.0, 1.0, 0.0)).unwrap();
            assert!(
                (got - Vec3::from(w)).norm() < 1e-12,
                "ω for θ̇ = (1,1,0): {got}"
            );
        }
        let checks = vertebra::check_pose(&d, &Limits::default(), &r, theta);
        assert!(checks.is_empty(), "home is valid: {:?}", checks.names());
    }
}

#[test]
fn parallel_actuators_yaw_is_shared_by_all_three_actuators() {
    // Fig. 11: "the angular velocity of the actuated joints of legs 1 and 2 is equal to yaw
    // velocity" at home.
    let d = Design::default();
    let qd = vertebra::joint_velocities(&d, &d.home_rotation(), d.home_theta(), Vec3::z()).unwrap();
    assert!((qd - Vec3::new(0.0, 0.0, 1.0)).norm() < 1e-12);
    let w = angular_velocity(
        &d,
        &d.home_rotation(),
        d.home_theta(),
        Vec3::new(1.0, 1.0, 0.0),
    )
    .unwrap();
    // Legs 1 and 2 together tilt the platform about x with unit gain: B_ii = √2/2 and the rows
    // of A have norm 1, so no amplification, unlike the parallel-axes design (ω = (√2, 0, 0)).
    assert!((w - Vec3::new(1.0, 0.0, 0.0)).norm() < 1e-12, "{w}");
}
