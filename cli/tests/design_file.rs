//! The design file that carries its limits and resolution (`"format": "vertebra-design/1"`,
//! docs/design-file.md) next to the bare `DesignSpec`: each row of `compare` measured under
//! its file's own limits, the flags given overriding the file's values for every row, and
//! hostile wrappers refused with one line naming the field.

mod common;
use common::{json, temp_file, vertebra};
use serde_json::{json, Value};
use vertebra::{Design, Preset};

/// The parallel-axes preset with a longer crank 1, as a `DesignSpec` value.
fn spec() -> Value {
    let mut v = serde_json::to_value(Design::preset(Preset::ParallelAxes).spec()).unwrap();
    v["legs"][0]["crankLength"] = 0.85.into();
    v
}

/// 40° cones, knees 0.25 below their pivots, the knee cones turned 5°.
fn own_limits() -> Value {
    json!({
        "coneLimit": 40f64.to_radians(),
        "baseClearance": 0.25,
        "rodClearance": 0.1,
        "singularityMargin": 0.05,
        "kneeConeRotation": 5f64.to_radians(),
    })
}

/// The same limits as flags (degrees as the flags take them).
const OWN_LIMIT_FLAGS: [&str; 10] = [
    "--cone-limit-deg=40",
    "--base-clearance=0.25",
    "--rod-clearance=0.1",
    "--singularity-margin=0.05",
    "--knee-cone-rotation-deg=5",
    "--rays=24",
    "--torsion-step-deg=4",
    "--star-scan-step-deg=0",
    "--radial-samples=2",
    "--no-presets",
];

/// A wrapper file: the design, its limits, 24 rays at 4° slices.
fn wrapper(name: &str) -> Value {
    json!({
        "format": "vertebra-design/1",
        "name": name,
        "design": spec(),
        "limits": own_limits(),
        "workspace": { "rays": 24, "torsionStep": 4f64.to_radians(), "starScanStep": 0.0 },
    })
}

fn file(name: &str, v: &Value) -> String {
    temp_file(name, &v.to_string())
}

fn run(args: &[&str]) -> Value {
    json(args)
}

/// A row without its name.
fn metrics(row: &Value) -> Value {
    let mut r = row.clone();
    r.as_object_mut().unwrap().remove("name");
    r
}

#[test]
fn a_file_with_limits_is_measured_as_the_bare_file_with_the_flags() {
    let wrapped = file("df_wrapped.json", &wrapper("long crank"));
    let bare = file("df_bare.json", &spec());
    let from_file = run(&[
        "compare",
        "--no-presets",
        "--radial-samples=2",
        "--design-file",
        &wrapped,
    ]);
    let mut args = vec!["compare", "--design-file", &bare];
    args.extend(OWN_LIMIT_FLAGS);
    let from_flags = run(&args);
    let (a, b) = (&from_file["rows"][0], &from_flags["rows"][0]);
    // The file's name names the row; a bare file's row is named by its path.
    assert_eq!(a["name"], "long crank");
    assert_eq!(b["name"], bare.as_str());
    // To the last digit: the same limits and resolution.
    assert_eq!(metrics(a), metrics(b));
    assert_eq!(a["limits"], own_limits());
    assert!(a["slices"].as_u64().unwrap() > 5);
    // Not what the default limits give: the file's limits were used.
    let default = run(&[
        "compare",
        "--no-presets",
        "--radial-samples=2",
        "--rays=24",
        "--torsion-step-deg=4",
        "--design-file",
        &bare,
    ]);
    assert_ne!(metrics(&default["rows"][0]), metrics(a));
}

#[test]
fn each_row_is_measured_under_its_own_files_limits() {
    let mut other = wrapper("proto");
    other["limits"] = serde_json::to_value(vertebra::Limits::paper_prototype()).unwrap();
    let (f1, f2) = (
        file("df_row1.json", &wrapper("own")),
        file("df_row2.json", &other),
    );
    let both = run(&[
        "compare",
        "--radial-samples=2",
        "--rays=24",
        "--torsion-step-deg=4",
        "--design-file",
        &f1,
        "--design-file",
        &f2,
    ]);
    let rows = both["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    // The presets under the command's limits (the defaults), the files under their own.
    let default = serde_json::to_value(vertebra::Limits::default()).unwrap();
    assert_eq!(both["limits"], default);
    for r in &rows[..3] {
        assert_eq!(r["limits"], default);
    }
    assert_eq!(rows[3]["limits"], own_limits());
    assert_eq!(rows[4]["limits"], other["limits"]);
    for (row, f) in rows[3..].iter().zip([&f1, &f2]) {
        let alone = run(&[
            "compare",
            "--no-presets",
            "--radial-samples=2",
            "--design-file",
            f,
        ]);
        assert_eq!(row, &alone["rows"][0]);
    }
    assert_ne!(metrics(&rows[3]), metrics(&rows[4]));
}

#[test]
fn flags_given_override_the_files_values_for_every_row() {
    let f = file("df_precedence.json", &wrapper("own"));
    // A limit flag replaces that field of the file's limits and of the presets'.
    let c = run(&[
        "compare",
        "--radial-samples=1",
        "--rays=12",
        "--torsion-step-deg=6",
        "--cone-limit-deg=45",
        "--design-file",
        &f,
    ]);
    let rows = c["rows"].as_array().unwrap();
    for r in rows {
        assert_eq!(r["limits"]["coneLimit"], 45f64.to_radians());
    }
    // The file's other limits stay.
    assert_eq!(rows[3]["limits"]["baseClearance"], 0.25);
    assert_eq!(rows[0]["limits"]["baseClearance"], 0.2);
    // --limits replaces the file's limits whole.
    let p = run(&[
        "compare",
        "--no-presets",
        "--radial-samples=1",
        "--limits",
        "paper-prototype",
        "--design-file",
        &f,
    ]);
    assert_eq!(
        p["rows"][0]["limits"],
        serde_json::to_value(vertebra::Limits::paper_prototype()).unwrap()
    );
    // A resolution flag replaces the file's: --rays 12 against the file's 24 (the boundary
    // of `workspace` has one point per ray).
    let w = |extra: &[&str]| {
        let mut args = vec!["workspace", "--design-file", &f];
        args.extend(extra);
        run(&args)["slices"][0]["boundary"]
            .as_array()
            .unwrap()
            .len()
    };
    assert_eq!(w(&[]), 24);
    assert_eq!(w(&["--rays", "12"]), 12);
    // `workspace` takes the file's limits and resolution: the same as the bare file with flags.
    let bare = file("df_precedence_bare.json", &spec());
    let from_file = run(&["workspace", "--design-file", &f]);
    let from_flags = run(&[
        "workspace",
        "--design-file",
        &bare,
        "--cone-limit-deg=40",
        "--base-clearance=0.25",
        "--knee-cone-rotation-deg=5",
        "--rays=24",
        "--torsion-step-deg=4",
        "--star-scan-step-deg=0",
    ]);
    assert_eq!(from_file, from_flags);
}

#[test]
fn sweep_and_optimize_start_from_the_files_design_and_limits() {
    let f = file("df_sweep.json", &wrapper("own"));
    let s = run(&[
        "--deg",
        "sweep",
        "--param",
        "coneLimit",
        "--from",
        "36",
        "--to",
        "40",
        "--steps",
        "2",
        "--radial-samples=2",
        "--design-file",
        &f,
    ]);
    assert!((s["base_value"].as_f64().unwrap() - 40.0).abs() < 1e-12);
    let last = &s["points"][1];
    assert_eq!(last["design"], spec());
    assert_eq!(last["limits"]["baseClearance"], 0.25);
    // The point at the file's own value is the file's compare row (in degrees).
    let c = run(&[
        "--deg",
        "compare",
        "--no-presets",
        "--radial-samples=2",
        "--design-file",
        &f,
    ]);
    let mut row = metrics(&c["rows"][0]);
    row.as_object_mut().unwrap().remove("limits");
    assert_eq!(last["metrics"], row);
    let o = run(&[
        "optimize",
        "--bound",
        "coneLimit:0.6:0.7",
        "--goal",
        "volume",
        "--starts",
        "1",
        "--max-evaluations",
        "2",
        "--radial-samples=1",
        "--design-file",
        &f,
    ]);
    assert_eq!(o["limits"]["baseClearance"], 0.25);
    assert_eq!(o["design"]["legs"][0]["crankLength"], 0.85);
}

/// Runs `args`, expects status 2, one line on stderr starting with `prefix`; returns it.
#[track_caller]
fn refused(args: &[&str], prefix: &str) -> String {
    let r = vertebra(args);
    assert_eq!(
        (r.code, r.stdout.as_str()),
        (2, ""),
        "{args:?}: {}",
        r.stderr
    );
    assert_eq!(r.stderr.lines().count(), 1, "{:?}", r.stderr);
    let line = r.stderr.trim_end().to_string();
    assert!(
        line.starts_with(prefix),
        "{line:?} should start with {prefix:?}"
    );
    assert!(!line.chars().any(char::is_control), "{line:?}");
    line
}

#[test]
fn hostile_wrappers_are_refused_naming_the_field() {
    let bad = |name: &str, edit: &dyn Fn(&mut Value)| {
        let mut v = wrapper("w");
        edit(&mut v);
        let path = file(name, &v);
        let line = refused(&["compare", "--design-file", &path], "error: design file");
        assert!(line.contains(&format!("(in `{path}`)")), "{line}");
        line
    };
    let line = bad("df_unknown.json", &|v| v["colour"] = "red".into());
    assert!(
        line.starts_with("error: design file colour: unknown field `colour`"),
        "{line}"
    );
    let line = bad("df_limits_key.json", &|v| v["limits"]["cone"] = 1.into());
    assert!(
        line.starts_with("error: design file limits.cone: unknown field"),
        "{line}"
    );
    let line = bad("df_limits_range.json", &|v| {
        v["limits"]["coneLimit"] = 7.into()
    });
    assert!(
        line.starts_with("error: design file limits.coneLimit: must be in (0, π], got 7"),
        "{line}"
    );
    let line = bad("df_limits_type.json", &|v| {
        v["limits"]["rodClearance"] = "wide".into()
    });
    assert!(
        line.starts_with("error: design file limits.rodClearance: invalid type"),
        "{line}"
    );
    let line = bad("df_budget.json", &|v| {
        v["workspace"]["maxWork"] = 1e12.into()
    });
    assert!(
        line.starts_with("error: design file workspace.maxWork: unknown field `maxWork`"),
        "{line}"
    );
    let line = bad("df_rays.json", &|v| v["workspace"]["rays"] = 2.into());
    assert!(
        line.starts_with("error: design file workspace.rays: "),
        "{line}"
    );
    let line = bad("df_scan.json", &|v| {
        v["workspace"]["starScanStep"] = 1e-9.into();
    });
    assert!(
        line.starts_with("error: design file workspace.starScanStep"),
        "{line}"
    );
    let line = bad("df_crank.json", &|v| {
        v["design"]["legs"][1]["crankLength"] = (-1.0).into()
    });
    assert!(
        line.starts_with("error: design file design.legs[1].crankLength: must be positive"),
        "{line}"
    );
    let line = bad("df_nodesign.json", &|v| {
        v.as_object_mut().unwrap().remove("design");
    });
    assert!(
        line.starts_with("error: design file: missing field `design`"),
        "{line}"
    );
    let line = bad("df_name.json", &|v| v["name"] = "x".repeat(61).into());
    assert!(
        line.starts_with("error: design file name: must be 1 to 60"),
        "{line}"
    );
    let line = bad("df_name_ctl.json", &|v| v["name"] = "a\u{1b}[2J".into());
    assert!(line.starts_with("error: design file name: "), "{line}");
}

#[test]
fn the_format_version_is_checked_first() {
    let mut v = wrapper("w");
    v["format"] = "vertebra-design/2".into();
    // Even with keys version 1 does not know: the version is the first thing said.
    v["future"] = true.into();
    let path = file("df_v2.json", &v);
    let line = refused(
        &[
            "ik",
            "--yaw=0.8",
            "--pitch=0",
            "--roll=0",
            "--design-file",
            &path,
        ],
        "error: design file format: ",
    );
    assert!(
        line.contains("unsupported version `vertebra-design/2`")
            && line.contains("vertebra-design/1"),
        "{line}"
    );
    v["format"] = 1.into();
    let path = file("df_v_number.json", &v);
    refused(
        &["compare", "--design-file", &path],
        "error: design file format: must be the text",
    );
    // A wrapper's keys without `format`: said so, not "unknown field `design`".
    let mut v = wrapper("w");
    v.as_object_mut().unwrap().remove("format");
    let path = file("df_no_format.json", &v);
    let line = refused(
        &["compare", "--design-file", &path],
        "error: design file format: missing",
    );
    assert!(line.contains("\"format\": \"vertebra-design/1\""), "{line}");
    // A repeated key is refused, not silently the last one.
    let text = wrapper("w")
        .to_string()
        .replacen('{', "{\"name\":\"a\",", 1);
    let path = temp_file("df_dup_key.json", &text);
    let line = refused(&["compare", "--design-file", &path], "error: design file");
    assert!(line.contains("duplicate field `name`"), "{line}");
}

#[test]
fn a_bare_file_is_still_a_design_and_takes_the_command_line_limits() {
    let bare = file("df_still_bare.json", &spec());
    let wrapped = file("df_ik.json", &wrapper("w"));
    let ik = |path: &str, pitch: f64, extra: &[&str]| {
        let pitch = format!("--pitch={pitch}");
        let mut args = vec!["ik", "--yaw=0.8", &pitch, "--roll=0", "--design-file", path];
        args.extend(extra);
        run(&args)["solutions"].clone()
    };
    // The wrapped file is the bare one under the limit flags of its limits, and some pose
    // tells it from the bare one under the default limits.
    let mut differ = 0;
    for k in -8..=8 {
        let pitch = 0.05 * f64::from(k);
        let w = ik(&wrapped, pitch, &[]);
        assert_eq!(w, ik(&bare, pitch, &OWN_LIMIT_FLAGS[..5]), "pitch {pitch}");
        differ += usize::from(w != ik(&bare, pitch, &[]));
    }
    assert!(differ > 0);
}
