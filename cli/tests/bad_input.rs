//! Every bad input exits 2 with one line on stderr naming the offending field, and nothing on
//! stdout.

mod common;

use common::{temp_file, vertebra};
use vertebra::{Design, Preset};

/// Runs `args` and checks the failure: status 2, empty stdout, one stderr line that starts
/// with `error: ` followed by `field`.
#[track_caller]
fn rejects(args: &[&str], field: &str) -> String {
    let run = vertebra(args);
    assert_eq!(run.code, 2, "vertebra {args:?}: {}", run.stderr);
    assert_eq!(run.stdout, "", "vertebra {args:?} printed on stdout");
    assert_eq!(
        run.stderr.lines().count(),
        1,
        "one line expected: {:?}",
        run.stderr
    );
    let prefix = format!("error: {field}");
    assert!(
        run.stderr.starts_with(&prefix),
        "vertebra {args:?}: {:?} should start with {prefix:?}",
        run.stderr
    );
    run.stderr.trim_end().to_string()
}

const YPR: [&str; 6] = ["--yaw", "0.8", "--pitch", "0.1", "--roll", "0.1"];

fn ik(extra: &[&str]) -> Vec<String> {
    ["ik"].iter().chain(extra).map(|s| s.to_string()).collect()
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

#[test]
fn non_finite_angles_name_their_flag() {
    for (flag, value) in [
        ("--yaw", "nan"),
        ("--pitch", "inf"),
        ("--roll", "-inf"),
        ("--yaw", "NaN"),
        ("--pitch", "1e999"),
        ("--roll", "abc"),
    ] {
        let mut args = YPR.map(String::from).to_vec();
        let k = args.iter().position(|a| a == flag).unwrap();
        args[k + 1] = value.into();
        let line = rejects(&strs(&ik(&strs(&args))), flag);
        assert!(
            line.contains("finite") || line.contains("not a number"),
            "{line}"
        );
    }
    let line = rejects(
        &["ik", "--azimuth", "0", "--tilt", "inf", "--torsion", "0"],
        "--tilt",
    );
    assert_eq!(line, "error: --tilt: must be a finite number, got inf");
    rejects(&["dk", "--theta", "0.1,nan,0.3"], "--theta: theta[1]");
    rejects(&["dk", "--theta", "0.1,0.2,inf"], "--theta: theta[2]");
    let line = rejects(
        &[
            "jacobian", "--theta", "x,0,0", "--yaw", "0", "--pitch", "0", "--roll", "0",
        ],
        "--theta",
    );
    assert!(line.contains("theta[0]"), "{line}");
}

#[test]
fn theta_needs_exactly_three_angles() {
    assert_eq!(
        rejects(&["dk", "--theta", "1,2"], "--theta"),
        "error: --theta: needs 3 values, got 2"
    );
    assert_eq!(
        rejects(&["dk", "--theta", "1,2,3,4"], "--theta"),
        "error: --theta: needs 3 values, got 4"
    );
    rejects(&["dk", "--theta", "-1,2"], "--theta");
    rejects(&["dk", "--theta"], "--theta");
    rejects(&["dk"], "--theta");
    rejects(&["dk", "--theta", "1,2,3", "--theta", "1,2,3"], "--theta");
}

#[test]
fn orientations_need_one_complete_set() {
    rejects(&["ik", "--yaw", "1", "--pitch", "0"], "--roll");
    rejects(&["ik", "--tilt", "0.1", "--torsion", "0"], "--azimuth");
    rejects(&["jacobian", "--yaw", "1", "--roll", "0"], "--pitch");
    rejects(&["ik"], "--yaw");
    // Mixing leg-3 angles and T&T.
    let line = rejects(
        &[
            "ik", "--yaw", "1", "--pitch", "0", "--roll", "0", "--tilt", "0.1",
        ],
        "--",
    );
    assert!(line.contains("--yaw") && line.contains("--tilt"), "{line}");
    rejects(&["jacobian", "--azimuth", "1", "--pitch", "0"], "--");
}

#[test]
fn unknown_designs_and_conflicting_design_flags_are_refused() {
    let line = rejects(
        &[&["ik", "--design", "nope"][..], &YPR[..]].concat(),
        "--design",
    );
    assert!(line.contains("parallel-actuators"), "{line}");
    let file = temp_file("conflict.json", &spec_text(|_| ()));
    rejects(
        &[
            &["ik", "--design", "parallel-axes", "--design-file", &file][..],
            &YPR[..],
        ]
        .concat(),
        "--design",
    );
}

/// The parallel-actuators design as a JSON file, edited by `edit`.
fn spec_text(edit: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v = serde_json::to_value(Design::preset(Preset::ParallelActuators).spec()).unwrap();
    edit(&mut v);
    v.to_string()
}

#[test]
fn design_files_that_are_not_json_name_the_flag() {
    let file = temp_file("not-json.json", "{ \"legs\": [");
    let line = rejects(
        &["dk", "--theta", "0,0,0", "--design-file", &file],
        "--design-file",
    );
    assert!(line.contains("not valid JSON"), "{line}");
    rejects(
        &[
            "dk",
            "--theta",
            "0,0,0",
            "--design-file",
            "/no/such/design.json",
        ],
        "--design-file",
    );
    let file = temp_file("empty.json", "");
    rejects(
        &["dk", "--theta", "0,0,0", "--design-file", &file],
        "--design-file",
    );
}

#[test]
fn design_files_that_cannot_be_built_name_the_field_inside() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "negative-crank.json",
            spec_text(|v| v["legs"][1]["crankLength"] = (-1.0).into()),
            "error: design file legs[1].crankLength: must be positive, got -1",
        ),
        (
            "long-axis.json",
            spec_text(|v| v["legs"][0]["axis"] = serde_json::json!([2.0, 0.0, 0.0])),
            "error: design file legs[0].axis:",
        ),
        (
            "skew-crank.json",
            spec_text(|v| v["legs"][0]["crank"] = serde_json::json!([1.0, 0.0, 0.0])),
            "error: design file legs[0].crank:",
        ),
        (
            "short-rod.json",
            spec_text(|v| v["legs"][0]["rodLength"] = 0.01.into()),
            "error: design file legs[0]:",
        ),
        (
            "wrong-type.json",
            spec_text(|v| v["legs"][1]["rodLength"] = "long".into()),
            "error: design file legs[1].rodLength:",
        ),
        (
            "unknown-key.json",
            spec_text(|v| v["legs"][0]["colour"] = "red".into()),
            "error: design file legs[0].colour: unknown field `colour`",
        ),
        (
            "one-leg.json",
            spec_text(|v| {
                let leg = v["legs"][0].clone();
                v["legs"] = serde_json::json!([leg]);
            }),
            "error: design file legs:",
        ),
        (
            "no-legs.json",
            "{}".to_string(),
            "error: design file: missing field `legs`",
        ),
    ];
    for (name, text, expected) in cases {
        let file = temp_file(name, &text);
        let line = rejects(
            &["dk", "--theta", "0,0,0", "--design-file", &file],
            "design file",
        );
        assert!(
            line.starts_with(expected),
            "{name}: {line:?} should start with {expected:?}"
        );
    }
}

#[test]
fn limits_out_of_range_name_their_flag() {
    for (flag, value) in [
        ("--cone-limit-deg", "0"),
        ("--cone-limit-deg", "181"),
        ("--cone-limit-deg", "nan"),
        ("--rod-clearance", "-0.1"),
        ("--base-clearance", "inf"),
        ("--singularity-margin", "1"),
        ("--singularity-margin", "-0.5"),
    ] {
        rejects(&["dk", "--theta", "0,0,0", flag, value], flag);
    }
}

#[test]
fn joints_that_do_not_fit_the_orientation_are_refused() {
    // Home orientation, but θ1 = 0.3 does not close leg 1 there.
    let home = ["--yaw", "0.7853981633974483", "--pitch", "0", "--roll", "0"];
    let line = rejects(
        &[
            &["jacobian", "--theta", "0.3,0,0.7853981633974483"][..],
            &home[..],
        ]
        .concat(),
        "--theta",
    );
    assert!(line.contains("leg 1"), "{line}");
    let line = rejects(
        &[&["jacobian", "--theta", "0,0,0.5"][..], &home[..]].concat(),
        "--theta",
    );
    assert!(line.contains("theta[2]"), "{line}");
}

#[test]
fn usage_errors_are_one_line_too() {
    rejects(&[&["ik", "--bogus"][..], &YPR[..]].concat(), "--bogus");
    rejects(&["frobnicate"], "command");
    rejects(&[], "command");
    rejects(&[&["ik", "--yaw", "1"][..], &YPR[..]].concat(), "--yaw");
    rejects(&[&["ik", "stray"][..], &YPR[..]].concat(), "stray");
}

#[test]
fn help_and_version_are_not_errors() {
    for args in [
        &["--help"][..],
        &["ik", "--help"],
        &["--version"],
        &["help", "dk"],
    ] {
        let run = vertebra(args);
        assert_eq!(run.code, 0, "{args:?}: {}", run.stderr);
        assert!(!run.stdout.is_empty() && run.stderr.is_empty(), "{args:?}");
    }
}
