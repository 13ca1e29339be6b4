//! The CLI on the paper's worked examples (tests/vectors/paper.json), units, T&T input and the
//! home-pose Jacobians.

mod common;

use common::{arg, close, json, num, nums, paper, temp_file};
use serde_json::Value;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_4};
use vertebra::{Design, Preset, TiltTorsion, YawPitchRoll};

fn theta_arg(theta: &[f64]) -> String {
    theta.iter().map(|t| arg(*t)).collect::<Vec<_>>().join(",")
}

fn solutions(v: &Value) -> &Vec<Value> {
    v["solutions"].as_array().expect("a solutions array")
}

#[test]
fn direct_kinematics_matches_the_papers_fig_13_example() {
    let vectors = paper();
    let tol = num(&vectors["tolerance"]);
    for case in vectors["direct"].as_array().unwrap() {
        let theta = nums(&case["theta"]);
        let design = case["design"].as_str().unwrap();
        let out = json(&["dk", "--design", design, "--theta", &theta_arg(&theta)]);
        let got = solutions(&out);
        let expected = case["solutions"].as_array().unwrap();
        assert_eq!(got.len(), expected.len(), "{out}");
        // The physical solution comes first: home assembly mode, not degenerate, valid.
        let first = &got[0];
        close(num(&first["pitch"]), num(&expected[0]["pitch"]), tol);
        close(num(&first["roll"]), num(&expected[0]["roll"]), tol);
        assert_eq!(first["assembly_mode"], 1);
        assert_eq!(first["degenerate"], false);
        assert_eq!(first["valid"], true);
        assert_eq!(first["violations"], Value::Array(vec![]));
        // Every expected solution is printed once, with its flags.
        for e in expected {
            let loose = e["looseTolerance"].as_f64().unwrap_or(tol).max(tol);
            let matching: Vec<&Value> = got
                .iter()
                .filter(|g| {
                    (num(&g["pitch"]) - num(&e["pitch"])).abs() <= tol
                        && (num(&g["roll"]) - num(&e["roll"])).abs() <= loose
                })
                .collect();
            assert_eq!(matching.len(), 1, "solution {e} in {out}");
            let g = matching[0];
            close(num(&g["yaw"]), theta[2], 1e-15);
            assert_eq!(g["degenerate"], e["degenerate"], "{g}");
            assert_eq!(g["valid"], e["valid"], "{g}");
            if let Some(mode) = e.get("assemblyMode") {
                assert_eq!(&g["assembly_mode"], mode, "{g}");
            }
            assert_eq!(g["valid"] == true, g["violations"] == Value::Array(vec![]));
        }
    }
}

#[test]
fn inverse_kinematics_matches_the_papers_fig_14_example() {
    let vectors = paper();
    let tol = num(&vectors["tolerance"]);
    for case in vectors["inverse"].as_array().unwrap() {
        let o = &case["orientation"];
        let out = json(&[
            "ik",
            "--design",
            case["design"].as_str().unwrap(),
            "--yaw",
            &arg(num(&o["yaw"])),
            "--pitch",
            &arg(num(&o["pitch"])),
            "--roll",
            &arg(num(&o["roll"])),
        ]);
        let got = solutions(&out);
        assert_eq!(got.len(), 4, "{out}");
        let (t1, t2) = (nums(&case["theta1"]), nums(&case["theta2"]));
        // Ordered (+,+), (+,−), (−,+), (−,−); the first root of each leg is its home mode.
        let modes = [[1, 1], [1, -1], [-1, 1], [-1, -1]];
        for (k, s) in got.iter().enumerate() {
            let theta = nums(&s["theta"]);
            assert_eq!(s["working_mode"], serde_json::json!(modes[k]), "{s}");
            close(theta[0], t1[k / 2], tol);
            close(theta[1], t2[k % 2], tol);
            close(theta[2], num(&o["yaw"]), 1e-12);
        }
        let home = nums(&case["homeMode"]);
        let first = nums(&got[0]["theta"]);
        for i in 0..3 {
            close(first[i], home[i], tol);
        }
        // Only the home working mode keeps both legs in mode; the others break it by name.
        for s in &got[1..] {
            assert_eq!(s["valid"], false, "{s}");
            let v = s["violations"].as_array().unwrap();
            assert!(
                v.iter()
                    .any(|n| n.as_str().unwrap().starts_with("working_mode_leg")),
                "{s}"
            );
        }
    }
}

#[test]
fn degrees_in_and_out_round_trip() {
    let rad = json(&["ik", "--yaw", "0.6", "--pitch", "-0.2", "--roll", "0.1"]);
    let deg = json(&[
        "ik",
        "--deg",
        "--yaw",
        &arg(0.6f64.to_degrees()),
        "--pitch",
        &arg((-0.2f64).to_degrees()),
        "--roll",
        &arg(0.1f64.to_degrees()),
    ]);
    for (r, d) in solutions(&rad).iter().zip(solutions(&deg)) {
        for (tr, td) in nums(&r["theta"]).iter().zip(nums(&d["theta"])) {
            close(tr.to_degrees(), td, 1e-9);
        }
        assert_eq!(r["violations"], d["violations"]);
    }
    // dk --deg of the home-mode joints gives the orientation back, in degrees.
    let home = nums(&solutions(&deg)[0]["theta"]);
    let back = json(&["--deg", "dk", "--theta", &theta_arg(&home)]);
    let first = &solutions(&back)[0];
    close(num(&first["yaw"]), 0.6f64.to_degrees(), 1e-9);
    close(num(&first["pitch"]), (-0.2f64).to_degrees(), 1e-9);
    close(num(&first["roll"]), 0.1f64.to_degrees(), 1e-9);
    assert_eq!(first["assembly_mode"], 1);
}

#[test]
fn tilt_and_torsion_input_equals_the_equivalent_yaw_pitch_roll() {
    for design in Preset::ALL {
        let d = Design::preset(design);
        for (azimuth, tilt, torsion) in [(0.3, 0.2, -0.1), (-2.0, 0.35, 0.15), (1.2, 0.0, 0.05)] {
            let r = TiltTorsion::new(azimuth, tilt, torsion).to_rotation(&d.home_rotation());
            let ypr = YawPitchRoll::from_rotation(&r);
            let name = design.name();
            let tt_args = [
                "--azimuth".to_string(),
                arg(azimuth),
                "--tilt".into(),
                arg(tilt),
                "--torsion".into(),
                arg(torsion),
            ];
            let ypr_args = [
                "--yaw".to_string(),
                arg(ypr.yaw),
                "--pitch".into(),
                arg(ypr.pitch),
                "--roll".into(),
                arg(ypr.roll),
            ];
            for command in ["ik", "jacobian"] {
                let with = |angles: &[String]| {
                    let mut a = vec![command, "--design", name];
                    a.extend(angles.iter().map(String::as_str));
                    json(&a)
                };
                assert_values_close(&with(&tt_args), &with(&ypr_args), 1e-9);
            }
        }
    }
}

/// Same shape, same strings and booleans, numbers within `tol`.
fn assert_values_close(a: &Value, b: &Value, tol: f64) {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            close(x.as_f64().unwrap(), y.as_f64().unwrap(), tol)
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{a} vs {b}");
            x.iter()
                .zip(y)
                .for_each(|(x, y)| assert_values_close(x, y, tol));
        }
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(x.keys().collect::<Vec<_>>(), y.keys().collect::<Vec<_>>());
            x.iter()
                .for_each(|(k, v)| assert_values_close(v, &y[k], tol));
        }
        _ => assert_eq!(a, b),
    }
}

#[test]
fn jacobian_at_home_is_isotropic_in_a() {
    let vectors = paper();
    for case in vectors["home"].as_array().unwrap() {
        let design = case["design"].as_str().unwrap();
        // Home by leg-3 angles, by T&T zero, and with the home joints given explicitly.
        let theta = theta_arg(&nums(&case["theta"]));
        let ypr = ["--yaw", &arg(FRAC_PI_4), "--pitch", "0", "--roll", "0"];
        let runs = [
            [&["jacobian", "--design", design][..], &ypr[..]].concat(),
            vec![
                "jacobian",
                "--design",
                design,
                "--azimuth",
                "0",
                "--tilt",
                "0",
                "--torsion",
                "0",
            ],
            [
                &["jacobian", "--design", design, "--theta", &theta][..],
                &ypr[..],
            ]
            .concat(),
        ];
        for args in runs {
            let j = json(&args);
            close(num(&j["cond_A"]), num(&case["condA"]), 1e-12);
            close(num(&j["det_A"]), num(&case["detA"]), 1e-12);
            let b = &j["B"];
            let diagonal = nums(&case["bDiagonal"]);
            for i in 0..3 {
                for k in 0..3 {
                    let expected = if i == k { diagonal[i] } else { 0.0 };
                    close(num(&b[i][k]), expected, 1e-12);
                }
            }
            close(num(&j["det_B"]), diagonal.iter().product(), 1e-12);
            let kappa_b = diagonal.iter().cloned().fold(0.0, f64::max)
                / diagonal.iter().cloned().fold(f64::INFINITY, f64::min);
            close(num(&j["cond_B"]), kappa_b, 1e-12);
            // A is orthogonal, so κ(J⁻¹) = κ(B⁻¹) = κ(B).
            close(num(&j["cond_J_inv"]), kappa_b, 1e-9);
            assert_eq!(j["singular"], Value::Null);
        }
    }
}

#[test]
fn jacobian_of_the_parallel_actuators_home_has_the_papers_b() {
    let args = [
        "jacobian",
        "--yaw",
        &arg(FRAC_PI_4),
        "--pitch",
        "0",
        "--roll",
        "0",
    ];
    // The keys of issue 2, in its order.
    let raw = common::vertebra(&args).stdout;
    let keys = [
        "A",
        "B",
        "J_inv",
        "det_A",
        "det_B",
        "cond_A",
        "cond_B",
        "cond_J_inv",
        "singular",
    ];
    let at: Vec<usize> = keys
        .iter()
        .map(|k| raw.find(&format!("\"{k}\":")).expect(k))
        .collect();
    assert!(at.windows(2).all(|w| w[0] < w[1]), "{raw}");
    let j = json(&args);
    assert_eq!(j.as_object().unwrap().len(), keys.len());
    close(num(&j["B"][0][0]), FRAC_1_SQRT_2, 1e-15);
    close(num(&j["B"][1][1]), FRAC_1_SQRT_2, 1e-15);
    close(num(&j["B"][2][2]), 1.0, 1e-15);
    // J⁻¹ = B⁻¹ A row by row.
    for i in 0..3 {
        for k in 0..3 {
            let b = num(&j["B"][i][i]);
            close(num(&j["J_inv"][i][k]), num(&j["A"][i][k]) / b, 1e-12);
        }
    }
}

#[test]
fn jacobian_at_a_serial_singularity_prints_nulls() {
    // Fig. 13's degenerate direct solutions sit at pitch = π/2, where leg 3 locks
    // (B_33 = cos pitch = 0): take one and ask for its Jacobians with its joints.
    let theta = "0.1,0.2,0.7853981633974483";
    let dk = json(&["dk", "--theta", theta]);
    let s = solutions(&dk)
        .iter()
        .find(|s| s["degenerate"] == true)
        .expect("a degenerate solution");
    let j = json(&[
        "jacobian",
        "--theta",
        theta,
        "--yaw",
        &arg(num(&s["yaw"])),
        "--pitch",
        &arg(num(&s["pitch"])),
        "--roll",
        &arg(num(&s["roll"])),
    ]);
    close(num(&j["B"][2][2]), 0.0, 1e-15);
    assert_eq!(j["J_inv"], Value::Null, "{j}");
    assert_eq!(j["cond_J_inv"], Value::Null, "{j}");
    assert_eq!(j["cond_B"], Value::Null, "{j}");
    assert!(num(&j["cond_A"]).is_finite());
    assert_eq!(j["singular"], "serial", "{j}");
}

#[test]
fn jacobian_out_of_reach_is_data_not_an_error() {
    let j = json(&["jacobian", "--yaw", "0", "--pitch", "1.5", "--roll", "1.5"]);
    assert_eq!(
        j,
        serde_json::json!({"reachable": false, "violations": ["unreachable_leg1", "unreachable_leg2"]})
    );
    let ik = json(&["ik", "--yaw", "0", "--pitch", "1.5", "--roll", "1.5"]);
    assert_eq!(ik, serde_json::json!({"solutions": []}));
}

#[test]
fn a_design_file_gives_the_same_results_as_its_preset() {
    for preset in Preset::ALL {
        let spec = serde_json::to_string_pretty(&Design::preset(preset).spec()).unwrap();
        let file = temp_file(&format!("{}.json", preset.name()), &spec);
        for args in [
            vec!["dk", "--theta", "0.1,0.2,0.7"],
            vec![
                "ik",
                "--azimuth",
                "0.4",
                "--tilt",
                "0.2",
                "--torsion",
                "0.1",
            ],
            vec![
                "jacobian", "--yaw", "0.8", "--pitch", "0.1", "--roll", "-0.1",
            ],
        ] {
            let from_file = json(&[&args[..], &["--design-file", &file]].concat());
            let from_preset = json(&[&args[..], &["--design", preset.name()]].concat());
            assert_values_close(&from_file, &from_preset, 1e-12);
        }
    }
}

#[test]
fn limits_flags_change_the_verdict() {
    // Fig. 14's home-mode solution dips crank 1 to θ1 ≈ −21.4°: below the default base
    // clearance (−16.4°), within a looser one.
    let pose = ["--deg", "--yaw", "45", "--pitch", "15", "--roll", "15"];
    let strict = json(&[&["ik"][..], &pose[..]].concat());
    assert_eq!(
        solutions(&strict)[0]["violations"],
        serde_json::json!(["base_b1"])
    );
    let loose = json(&[&["ik", "--base-clearance", "0.3"][..], &pose[..]].concat());
    assert_eq!(solutions(&loose)[0]["valid"], true);
    let narrow = json(
        &[
            &["ik", "--base-clearance", "0.3", "--cone-limit-deg", "10"][..],
            &pose[..],
        ]
        .concat(),
    );
    let v = solutions(&narrow)[0]["violations"]
        .as_array()
        .unwrap()
        .clone();
    assert!(
        v.iter().any(|n| n.as_str().unwrap().starts_with("cone_")),
        "{v:?}"
    );
}

#[test]
fn pretty_output_is_the_same_json() {
    let args = ["dk", "--theta", "0.1,0.2,0.7853981633974483"];
    let pretty = common::vertebra(&[&args[..], &["--pretty"]].concat());
    assert_eq!(pretty.code, 0);
    assert!(pretty.stdout.lines().count() > 10);
    let parsed: Value = serde_json::from_str(&pretty.stdout).unwrap();
    assert_eq!(parsed, json(&args));
}
