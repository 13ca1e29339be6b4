//! The paper's prototype numbers through the CLI (issue 13): `--limits paper-prototype`
//! reproduces the paper's θ1, θ2, θ3 ranges, `--knee-cone-rotation-deg` is a limit like the
//! others, and `map` prints the singularity loci.

mod common;
use common::{json, vertebra};

fn ranges(v: &serde_json::Value) -> Vec<[f64; 2]> {
    v["joint_ranges_from_home"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| [r[0].as_f64().unwrap(), r[1].as_f64().unwrap()])
        .collect()
}

#[test]
fn paper_prototype_reproduces_the_papers_joint_ranges() {
    // The paper: θ1 = [−17°, 38°], θ2 = [−17°, 38°], θ3 = [−35°, 35°] (θ3 from home).
    let v = json(&["workspace", "--limits", "paper-prototype", "--deg"]);
    let paper = [[-17.0, 38.0], [-17.0, 38.0], [-35.0, 35.0]];
    for (j, (got, want)) in ranges(&v).iter().zip(paper).enumerate() {
        for k in 0..2 {
            assert!(
                (got[k] - want[k]).abs() < 0.5,
                "θ{}: {got:?} against the paper's {want:?}",
                j + 1
            );
        }
    }
    // Torsion is the stated discrepancy: ±35°, not the paper's ±18°.
    let t = &v["torsion_range"];
    assert_eq!(
        (t[0].as_f64().unwrap(), t[1].as_f64().unwrap()),
        (-35.0, 35.0)
    );
}

#[test]
fn the_knee_cone_rotation_flag_overrides_the_preset() {
    let base = ["workspace", "--deg", "--rays", "36"];
    let turned = json(&[&base[..], &["--limits", "paper-prototype"]].concat());
    let flat = json(
        &[
            &base[..],
            &[
                "--limits",
                "paper-prototype",
                "--knee-cone-rotation-deg",
                "0",
            ],
        ]
        .concat(),
    );
    // Without the rotation the prototype's θ1 reaches further and θ3 less far.
    assert!(ranges(&flat)[0][1] > ranges(&turned)[0][1] + 1.0);
    assert!(ranges(&flat)[2][1] < ranges(&turned)[2][1] - 1.0);
    for value in ["181", "-200", "nan"] {
        let run = vertebra(&["dk", "--theta", "0,0,0", "--knee-cone-rotation-deg", value]);
        assert_eq!(run.code, 2, "{value}: {}", run.stderr);
        assert_eq!(run.stderr.lines().count(), 1);
        assert!(
            run.stderr.starts_with("error: --knee-cone-rotation-deg"),
            "{}",
            run.stderr
        );
    }
}

#[test]
fn map_prints_the_singularity_loci() {
    let v = json(&["map", "--deg", "--resolution", "41", "--extent-deg", "100"]);
    let loci = &v["loci"];
    for key in ["det_a", "det_b_leg1", "det_b_leg2"] {
        let lines = loci[key].as_array().unwrap();
        assert!(!lines.is_empty(), "{key}");
        assert!(
            lines.iter().all(|l| l.as_array().unwrap().len() >= 2),
            "{key}"
        );
    }
    // x_m is vertical at tilt 90°: two points of leg 3's serial singularity.
    let points = loci["cos_pitch"].as_array().unwrap();
    assert_eq!(points.len(), 2);
    let (x, y) = (
        points[0][0].as_f64().unwrap(),
        points[0][1].as_f64().unwrap(),
    );
    assert!((x.hypot(y) - 90.0).abs() < 1e-9);
    // Near home no locus crosses the grid: empty lists.
    let near = json(&["map", "--resolution", "5", "--extent-deg", "10"]);
    for key in ["det_a", "det_b_leg1", "det_b_leg2", "cos_pitch"] {
        assert!(near["loci"][key].as_array().unwrap().is_empty(), "{key}");
    }
}

#[test]
fn swim_reports_how_much_of_the_papers_envelope_fits() {
    let v = json(&[
        "swim",
        "--limits",
        "paper-prototype",
        "--deg",
        "--duration",
        "0.02",
    ]);
    let e = &v["report"]["paper_envelope"];
    assert!(!e["fits"].as_bool().unwrap());
    assert!((e["scale"].as_f64().unwrap() - 0.3741).abs() < 2e-4);
    assert_eq!(e["binding"][1][0], "base_b2");
    let yaw = &e["yaw_range"];
    assert!((yaw[0].as_f64().unwrap() + 17.0).abs() < 0.015);
    assert!((yaw[1].as_f64().unwrap() - 34.82).abs() < 0.02);
    assert_eq!(e["yaw_bound_by"], serde_json::json!(["base_b1", "cone_b1"]));
}
