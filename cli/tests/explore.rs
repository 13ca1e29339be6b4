//! `vertebra compare`, `sweep` and `optimize` (issue 14 items 2–4 on the command line).

mod common;
use common::{interrupted, json, temp_file, vertebra};
use serde_json::Value;

/// A quick resolution, the same for `workspace` and the explore commands.
const RES: [&str; 6] = [
    "--rays",
    "36",
    "--torsion-step-deg",
    "3",
    "--star-scan-step-deg",
    "0",
];

fn with(args: &[&str]) -> Vec<String> {
    args.iter()
        .chain(RES.iter())
        .map(|s| s.to_string())
        .collect()
}

fn run_json(args: &[String]) -> Value {
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&refs)
}

#[test]
fn compare_rows_have_the_ranges_of_vertebra_workspace() {
    for deg in [false, true] {
        let mut args = with(&["compare", "--radial-samples", "2"]);
        if deg {
            args.insert(0, "--deg".into());
        }
        let c = run_json(&args);
        assert_eq!(c["angle_unit"], if deg { "deg" } else { "rad" });
        let rows = c["rows"].as_array().unwrap();
        let names: Vec<&str> = rows.iter().map(|r| r["name"].as_str().unwrap()).collect();
        assert_eq!(
            names,
            ["parallel-actuators", "parallel-axes", "orthogonal-axes"]
        );
        for row in rows {
            let name = row["name"].as_str().unwrap();
            let mut w = with(&["--design", name, "workspace"]);
            if deg {
                w.insert(0, "--deg".into());
            }
            let w = run_json(&w);
            for key in ["torsion_range", "joint_ranges", "joint_ranges_from_home"] {
                assert_eq!(row[key], w[key], "{name} {key}");
            }
            assert!(row["volume_deg3"].as_f64().unwrap() > 0.0);
            let f = row["so3_fraction"].as_f64().unwrap();
            assert!(f > 0.0 && f < 1.0);
            let shares: f64 = row["bound_by"]
                .as_array()
                .unwrap()
                .iter()
                .map(|b| b["share"].as_f64().unwrap())
                .sum();
            assert!((shares - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn compare_adds_a_row_per_design_file() {
    let spec =
        serde_json::to_string(&vertebra::Design::preset(vertebra::Preset::ParallelAxes).spec())
            .unwrap();
    let path = temp_file("explore_parallel_axes.json", &spec);
    let c = run_json(&with(&[
        "compare",
        "--radial-samples",
        "2",
        "--design-file",
        &path,
        "--design-file",
        &path,
    ]));
    let rows = c["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[3]["name"], path.as_str());
    // The file holds the parallel-axes preset: the same numbers to the last digit.
    let strip = |r: &Value| {
        let mut r = r.clone();
        r.as_object_mut().unwrap().remove("name");
        r
    };
    assert_eq!(strip(&rows[3]), strip(&rows[1]));
    assert_eq!(strip(&rows[4]), strip(&rows[1]));
    let only = run_json(&with(&[
        "compare",
        "--no-presets",
        "--radial-samples",
        "2",
        "--design-file",
        &path,
    ]));
    assert_eq!(only["rows"].as_array().unwrap().len(), 1);
    // --pretty is the same document.
    let pretty = vertebra(&[
        "compare",
        "--pretty",
        "--rays",
        "12",
        "--radial-samples",
        "1",
    ]);
    let compact = json(&["compare", "--rays", "12", "--radial-samples", "1"]);
    assert_eq!(pretty.code, 0, "{}", pretty.stderr);
    assert_eq!(
        serde_json::from_str::<Value>(&pretty.stdout).unwrap(),
        compact
    );
}

#[test]
fn sweep_json_has_a_point_per_step_and_gaps_with_reasons() {
    let s = run_json(&with(&[
        "sweep",
        "--param",
        "c",
        "--from",
        "-3",
        "--to",
        "-1",
        "--steps",
        "3",
        "--radial-samples",
        "1",
    ]));
    assert_eq!(s["param"], "c");
    assert_eq!(s["base_value"], -1.0);
    let points = s["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    let values: Vec<f64> = points
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    assert_eq!(values, [-3.0, -2.0, -1.0]);
    assert_eq!(points[0]["gap"]["field"], "legs[0]");
    assert!(points[0]["gap"]["reason"]
        .as_str()
        .unwrap()
        .contains("home"));
    assert!(points[0]["metrics"].is_null());
    assert!(points[2]["gap"].is_null());
    assert_eq!(points[2]["design"]["legs"][0]["pivot"][2], -1.0);
    // The last point is the base design: its metrics are compare's first row.
    let c = run_json(&with(&["compare", "--radial-samples", "1"]));
    let mut row = c["rows"][0].clone();
    row.as_object_mut().unwrap().remove("name");
    let limits = row.as_object_mut().unwrap().remove("limits").unwrap();
    assert_eq!(points[2]["metrics"], row);
    assert_eq!(points[2]["limits"], limits);
}

#[test]
fn sweep_csv_has_a_row_per_step_in_degrees() {
    let args = with(&[
        "--deg",
        "sweep",
        "--param",
        "coneLimit",
        "--from",
        "0",
        "--to",
        "40",
        "--steps",
        "3",
        "--format",
        "csv",
        "--radial-samples",
        "1",
    ]);
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    let run = vertebra(&refs);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let rows: Vec<&str> = run.stdout.lines().filter(|l| !l.starts_with('#')).collect();
    let header: Vec<&str> = rows[0].split(',').collect();
    assert_eq!(header.len(), 24);
    assert_eq!(rows.len(), 4);
    // 0° is not a cone: a gap, its reason quoted.
    assert!(rows[1].starts_with("0,gap,"), "{}", rows[1]);
    assert!(rows[1].contains("limits.coneLimit"), "{}", rows[1]);
    for r in &rows[2..] {
        let cells: Vec<&str> = r.split(',').collect();
        assert_eq!(cells.len(), 24, "{r}");
        assert_eq!(cells[1], "ok");
    }
    assert!(rows[2].starts_with("20,ok,"));
    assert!(rows[3].starts_with("40,ok,"));
    assert!(run.stdout.contains("# base_value,45\n"));
}

#[test]
fn optimize_ends_at_least_at_every_start_point() {
    let o = run_json(&with(&[
        "optimize",
        "--bound",
        "crankLength:0.5:1",
        "--goal",
        "meanDexterity",
        "--starts",
        "3",
        "--max-evaluations",
        "14",
        "--radial-samples",
        "1",
    ]));
    let best = o["metric"].as_f64().unwrap();
    let starts = o["start_points"].as_array().unwrap();
    assert_eq!(starts.len(), 4);
    for s in starts {
        assert!(s["metric"].as_f64().unwrap() <= best);
    }
    assert!(o["evaluations"].as_u64().unwrap() <= 14);
    let history = o["history"].as_array().unwrap();
    assert_eq!(history.last().unwrap()["metric"], o["metric"]);
    let length = o["values"][0].as_f64().unwrap();
    assert!((0.5..=1.0).contains(&length));
    assert_eq!(o["design"]["legs"][0]["crankLength"], length);
    assert!(o["method"].as_str().unwrap().contains("compass search"));
}

#[track_caller]
fn refused_owned(args: &[String], flag: &str) {
    let refs: Vec<&str> = args.iter().map(String::as_str).collect();
    refused(&refs, flag);
}

/// Exit 2, nothing on stdout, one line on stderr naming `flag`.
#[track_caller]
fn refused(args: &[&str], flag: &str) {
    let run = vertebra(args);
    assert_eq!(run.code, 2, "{args:?}: {}", run.stderr);
    assert_eq!(run.stdout, "", "{args:?}");
    assert_eq!(run.stderr.lines().count(), 1, "{}", run.stderr);
    assert!(
        // The flag and its colon: `--tolerance` is not `--tolerance-deg`.
        run.stderr.starts_with(&format!("error: {flag}:")),
        "{args:?}: {}",
        run.stderr
    );
}

#[test]
fn a_star_scan_finer_than_the_tolerance_is_the_same_line_as_for_workspace() {
    let line = "error: --star-scan-step-deg: --star-scan-step-deg (0.001) must be 0 (off) or at \
                least --tolerance-deg (0.01)\n";
    for command in ["workspace", "compare", "sweep"] {
        let mut args = vec![
            command,
            "--star-scan-step-deg",
            "0.001",
            "--tolerance-deg",
            "0.01",
        ];
        if command == "sweep" {
            args.extend(["--param", "crankLength", "--from", "0.8", "--to", "1"]);
        }
        let run = vertebra(&args);
        assert_eq!((run.code, run.stdout.as_str()), (2, ""), "{command}");
        assert_eq!(run.stderr, line, "{command}");
    }
}

#[test]
fn bad_input_is_one_line_naming_the_flag() {
    refused(&["compare", "--rays", "0"], "--rays");
    refused(&["compare", "--rays", "20000"], "--rays");
    refused(&["compare", "--radial-samples", "0"], "--radial-samples");
    refused(
        &["compare", "--torsion-step-deg", "nan"],
        "--torsion-step-deg",
    );
    refused(&["compare", "--no-presets"], "--no-presets");
    refused(&["compare", "--max-work", "10"], "--max-work");
    let files: Vec<String> = (0..17)
        .flat_map(|_| ["--design-file".to_string(), "/nonexistent".to_string()])
        .collect();
    let mut args = vec!["compare"];
    args.extend(files.iter().map(String::as_str));
    refused(&args, "--design-file");
    refused(
        &["--design-file", "/nonexistent", "compare"],
        "--design-file",
    );
    let sweep = |extra: &[&str]| {
        let mut a = vec!["sweep", "--param", "a", "--from", "0", "--to", "1"];
        a.extend_from_slice(extra);
        a.iter().map(|s| s.to_string()).collect::<Vec<String>>()
    };
    refused_owned(&(sweep(&["--steps", "0"])), "--steps");
    refused_owned(&(sweep(&["--steps", "10001"])), "--steps");
    refused_owned(&(sweep(&["--steps", "5000"])), "--steps");
    refused_owned(&(sweep(&["--steps", "-1"])), "--steps");
    refused_owned(&(sweep(&["--format", "xml"])), "--format");
    refused(
        &["sweep", "--param", "leg3.a", "--from", "0", "--to", "1"],
        "--param",
    );
    refused(
        &["sweep", "--param", "a", "--from", "inf", "--to", "1"],
        "--from",
    );
    let long = "x".repeat(100_000);
    let r = vertebra(&["sweep", "--param", &long, "--from", "0", "--to", "1"]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.len() < 2000, "{} bytes", r.stderr.len());
    refused(
        &["sweep", "--param", "a", "--from", "-1e308", "--to", "1e308"],
        "--to",
    );
    refused(
        &["optimize", "--bound", "a:-1e308:1e308", "--goal", "volume"],
        "--bound",
    );
    refused(&["optimize", "--goal", "volume"], "--bound");
    refused(
        &["optimize", "--bound", "a:1", "--goal", "volume"],
        "--bound",
    );
    refused(
        &["optimize", "--bound", "a:1:0", "--goal", "volume"],
        "--bound",
    );
    refused(
        &["optimize", "--bound", "a:0:nan", "--goal", "volume"],
        "--bound",
    );
    refused(
        &[
            "optimize", "--bound", "a:0:1", "--bound", "a:0:2", "--goal", "volume",
        ],
        "--bound",
    );
    refused(
        &["optimize", "--bound", "a:0:1", "--goal", "size"],
        "--goal",
    );
    refused(
        &[
            "optimize",
            "--bound",
            "a:0:1",
            "--goal",
            "volume",
            "--max-evaluations",
            "3",
        ],
        "--starts",
    );
    refused(
        &[
            "optimize",
            "--bound",
            "a:0:1",
            "--goal",
            "volume",
            "--max-evaluations",
            "10000",
        ],
        "--max-evaluations",
    );
    refused(
        &[
            "optimize",
            "--bound",
            "a:0:1",
            "--goal",
            "volume",
            "--tolerance",
            "0.9",
        ],
        "--tolerance",
    );
    // Below its range too: optimize's own --tolerance, never the resolution's --tolerance-deg.
    let run = vertebra(&[
        "optimize",
        "--bound",
        "crankLength:0.5:1",
        "--goal",
        "volume",
        "--tolerance",
        "1e-7",
    ]);
    assert_eq!(
        run.stderr,
        "error: --tolerance: must be in [1e-6, 0.5], got 1e-7\n"
    );
}

#[test]
fn ctrl_c_stops_a_long_sweep_between_designs() {
    let run = interrupted(
        &[
            "sweep",
            "--param",
            "crankLength",
            "--from",
            "0.5",
            "--to",
            "1",
            "--steps",
            "10000",
            "--format",
            "csv",
            "--max-work",
            "1e12",
        ],
        1500,
    );
    // What was streamed before the signal is whole rows.
    let stdout = run.stdout;
    assert!(stdout.ends_with('\n'));
    let rows: Vec<&str> = stdout.lines().filter(|l| !l.starts_with('#')).collect();
    assert!(rows.len() > 1 && rows.len() < 10_001, "{} rows", rows.len());
    assert!(rows[1..].iter().all(|r| r.split(',').count() == 24));
}
