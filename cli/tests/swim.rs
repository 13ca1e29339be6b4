//! `vertebra swim`: the eel's time series and feasibility report, in JSON and CSV.

mod common;
use common::{json, vertebra};

#[test]
fn json_has_every_vertebra_at_every_sample_and_the_report() {
    let v = json(&["swim", "--duration", "0.5", "--rate", "10"]);
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 6);
    assert_eq!(samples[3]["t"], 0.3);
    for step in samples {
        let row = step["vertebrae"].as_array().unwrap();
        assert_eq!(row.len(), 10);
        for s in row {
            assert_eq!(s["theta"].as_array().unwrap().len(), 3);
            assert_eq!(s["valid"], s["violations"].as_array().unwrap().is_empty());
        }
    }
    let report = &v["report"];
    assert_eq!(report["vertebrae"].as_array().unwrap().len(), 10);
    assert!(report["max_tail_amplitude"].as_f64().unwrap() > 0.3);
    assert_eq!(
        report["paper_envelope"]["half_widths"][0].as_f64().unwrap(),
        30f64.to_radians()
    );
    assert_eq!(v["parameters"]["gait"]["wavelength"], 0.6);
    assert_eq!(v["parameters"]["data_angle_unit"], "rad");
}

#[test]
fn degrees_convert_inputs_and_outputs() {
    let rad = json(&[
        "swim",
        "--duration",
        "0.2",
        "--rate",
        "10",
        "--tail-amplitude",
        "0.2",
    ]);
    let deg = json(&[
        "swim",
        "--deg",
        "--duration",
        "0.2",
        "--rate",
        "10",
        "--tail-amplitude",
        &0.2f64.to_degrees().to_string(),
    ]);
    let a = rad["samples"][1]["vertebrae"][9]["eel_yaw"]
        .as_f64()
        .unwrap();
    let b = deg["samples"][1]["vertebrae"][9]["eel_yaw"]
        .as_f64()
        .unwrap();
    assert!((a.to_degrees() - b).abs() < 1e-9, "{a} rad vs {b}°");
}

#[test]
fn backward_swimming_reverses_the_phase_lag() {
    let fwd = json(&[
        "swim",
        "--duration",
        "0.5",
        "--rate",
        "1",
        "--envelope-growth",
        "0",
    ]);
    let bwd = json(&[
        "swim",
        "--duration",
        "0.5",
        "--rate",
        "1",
        "--envelope-growth",
        "0",
        "--backward",
    ]);
    // at t = 0, yaw_k = A sin(∓2π s_k/λ): opposite signs
    for k in 0..10 {
        let f = fwd["samples"][0]["vertebrae"][k]["eel_yaw"]
            .as_f64()
            .unwrap();
        let b = bwd["samples"][0]["vertebrae"][k]["eel_yaw"]
            .as_f64()
            .unwrap();
        assert!((f + b).abs() < 1e-12);
    }
}

#[test]
fn csv_has_a_row_per_vertebra_and_sample_with_its_parameters() {
    let run = vertebra(&["swim", "--format", "csv", "--duration", "1", "--rate", "4"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert!(lines[0].starts_with("# vertebra swim parameters: {"));
    assert!(lines[1].starts_with("# report: {"));
    let params: serde_json::Value =
        serde_json::from_str(lines[0].trim_start_matches("# vertebra swim parameters: ")).unwrap();
    assert_eq!(params["rate"], 4.0);
    assert_eq!(lines[2].split(',').count(), 15);
    assert_eq!(lines.len(), 3 + 5 * 10);
    let row: Vec<&str> = lines[3].split(',').collect();
    assert_eq!((row[0], row[1]), ("0", "0"));
}

#[test]
fn bad_gait_flags_exit_2_naming_the_flag() {
    for (args, flag) in [
        (vec!["swim", "--rate", "nan"], "--rate"),
        (vec!["swim", "--wavelength", "0"], "--wavelength"),
        (vec!["swim", "--duration", "-1"], "--duration"),
        (vec!["swim", "--envelope-growth", "-1"], "--envelope-growth"),
        (vec!["swim", "--format", "xml"], "--format"),
    ] {
        let run = vertebra(&args);
        assert_eq!(run.code, 2, "{args:?}");
        assert_eq!(run.stdout, "");
        assert_eq!(run.stderr.lines().count(), 1, "{}", run.stderr);
        assert!(run.stderr.contains(flag), "{args:?}: {}", run.stderr);
    }
}
