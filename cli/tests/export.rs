//! `vertebra export --format mjcf` and `vertebra swim --format mjcf-ctrl` (issue 15): the model
//! and the actuator series as a user gets them, and bad input.

mod common;
use common::{temp_file, vertebra};

#[track_caller]
fn ok(args: &[&str]) -> String {
    let run = vertebra(args);
    assert_eq!(run.code, 0, "vertebra {args:?}: {}", run.stderr);
    assert_eq!(run.stderr, "");
    run.stdout
}

#[track_caller]
fn rejects(args: &[&str], field: &str) {
    let run = vertebra(args);
    assert_eq!(run.code, 2, "vertebra {args:?}: {}", run.stderr);
    assert_eq!(run.stdout, "");
    assert_eq!(run.stderr.lines().count(), 1, "{:?}", run.stderr);
    assert!(
        run.stderr.starts_with(&format!("error: {field}:")),
        "{:?} should name {field}",
        run.stderr
    );
}

#[test]
fn the_vertebra_model_names_its_parts_and_records_its_parameters() {
    let xml = ok(&["export", "--format", "mjcf", "--design", "parallel-axes"]);
    assert!(xml.starts_with("<!--\n  vertebra MJCF export"), "{xml}");
    assert!(xml.contains("note: design parallel-axes (vertebra export)"));
    assert!(xml.contains("limits: coneLimit 0.7853981633974483 rad, baseClearance 0.2"));
    assert!(xml.trim_end().ends_with("</mujoco>"));
    for name in ["theta1", "theta2", "theta3"] {
        assert_eq!(
            xml.matches(&format!("<position name=\"{name}\"")).count(),
            1
        );
    }
    assert!(xml.contains(r#"<body name="platform""#));
    assert!(xml.contains(r#"<compiler angle="radian""#));
    // Home as qpos0: the yaw hinge's ref is π/4.
    assert!(xml.contains(r#"axis="0 0 1" ref="0.7853981633974483""#));
}

#[test]
fn scale_multiplies_lengths_and_paper_limits_move_the_crank_range() {
    let unit = ok(&["export", "--format", "mjcf"]);
    let half = ok(&["export", "--format", "mjcf", "--scale", "0.5"]);
    assert!(unit.contains(r#"<body name="crank1" pos="0.7071067811865476 0 -1">"#));
    assert!(half.contains(r#"<body name="crank1" pos="0.3535533905932738 0 -0.5">"#));
    let paper = ok(&["export", "--format", "mjcf", "--limits", "paper-prototype"]);
    let lo = -(17f64.to_radians());
    let found = paper
        .split("range=\"")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .unwrap()
        .parse::<f64>()
        .unwrap();
    assert!((found - lo).abs() < 1e-12, "{found} vs {lo}");
}

#[test]
fn a_design_file_is_exported_as_a_custom_design() {
    let spec = serde_json::to_string(&vertebra::Design::default().spec()).unwrap();
    let path = temp_file("export-design.json", &spec);
    let xml = ok(&["export", "--format", "mjcf", "--design-file", &path]);
    // Equal to the preset, so it is named as the preset.
    assert!(xml.contains("design parallel-actuators"));
}

#[test]
fn the_eel_has_thirty_actuators_and_water() {
    let xml = ok(&["export", "--format", "mjcf", "--eel"]);
    assert_eq!(xml.matches("<position ").count(), 30);
    assert_eq!(xml.matches("<connect ").count(), 20);
    assert!(xml.contains(r#"<position name="v1_theta1" joint="v1_crank1""#));
    assert!(xml.contains(r#"<freejoint name="head"/>"#));
    assert!(xml.contains(r#"density="998.2" viscosity="0.001002""#));
    assert_eq!(xml.matches(r#"fluidshape="ellipsoid""#).count(), 11);
    assert!(xml.contains("scale: 0.05"));
}

#[test]
fn the_ctrl_series_has_one_column_per_actuator() {
    let csv = ok(&[
        "swim",
        "--format",
        "mjcf-ctrl",
        "--duration",
        "0.5",
        "--rate",
        "10",
    ]);
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("# vertebra swim actuator targets"));
    assert!(lines[1].starts_with("# parameters: {\"design\""));
    let header: Vec<&str> = lines[2].split(',').collect();
    assert_eq!(header.len(), 31);
    assert_eq!(
        (header[0], header[1], header[30]),
        ("time", "v1_theta1", "v10_theta3")
    );
    assert_eq!(lines.len(), 3 + 6);
    let row: Vec<f64> = lines[3].split(',').map(|x| x.parse().unwrap()).collect();
    // Eel yaw bends about the actuators' common axis x: θ1 = θ2, θ3 near home (π/4).
    assert!((row[1] - row[2]).abs() < 1e-12 && (row[3] - std::f64::consts::FRAC_PI_4).abs() < 0.01);
    // --deg does not change the targets: MuJoCo's qpos is in radians.
    let deg = ok(&[
        "swim",
        "--deg",
        "--format",
        "mjcf-ctrl",
        "--duration",
        "0.5",
        "--rate",
        "10",
    ]);
    assert_eq!(deg.lines().nth(3), lines.get(3).copied());
}

#[test]
fn bad_input_names_the_flag() {
    rejects(&["export"], "--format");
    rejects(&["export", "--format", "urdf"], "--format");
    rejects(&["export", "--format", "mjcf", "--scale", "0"], "--scale");
    rejects(&["export", "--format", "mjcf", "--scale", "nan"], "--scale");
    rejects(
        &["export", "--format", "mjcf", "--eel", "--scale", "1e9"],
        "--scale",
    );
    rejects(
        &["export", "--format", "mjcf", "--cone-limit-deg", "0"],
        "--cone-limit-deg",
    );
    rejects(&["swim", "--format", "mjcf-ctrl", "--rate", "-1"], "--rate");
}
