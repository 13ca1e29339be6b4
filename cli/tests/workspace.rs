//! `vertebra workspace`, `surface` and `map` (issue 3's CLI).

mod common;
use common::{json, vertebra};
use std::collections::HashMap;

#[test]
fn workspace_json_has_sorted_slices_and_ranges() {
    let v = json(&["workspace", "--rays", "24", "--torsion-step-deg", "5"]);
    let slices = v["slices"].as_array().unwrap();
    assert!(slices.len() > 10);
    let torsions: Vec<f64> = slices
        .iter()
        .map(|s| s["torsion"].as_f64().unwrap())
        .collect();
    assert!(torsions.windows(2).all(|p| p[0] < p[1]));
    let range = v["torsion_range"].as_array().unwrap();
    assert_eq!(range[0].as_f64().unwrap(), torsions[0]);
    for s in slices {
        let b = s["boundary"].as_array().unwrap();
        assert_eq!(b.len(), 24);
        assert_eq!(s["joints"].as_array().unwrap().len(), 24);
        assert_eq!(s["star_shaped"], true);
        for p in b {
            let (x, tilt, az) = (
                &p["x"],
                p["tilt"].as_f64().unwrap(),
                p["azimuth"].as_f64().unwrap(),
            );
            assert!((x.as_f64().unwrap() - tilt * az.cos()).abs() < 1e-12);
            assert!(p["bound_by"].as_str().unwrap().starts_with(['c', 'b']));
        }
    }
    // θ1 ≥ −asin(0.2 / (√2/2)) = −16.43°: the base limit of the default limits.
    let t1 = &v["joint_ranges_from_home"][0];
    assert!((t1[0].as_f64().unwrap().to_degrees() + 16.43).abs() < 0.05);
    assert_eq!(v["stop_up"], "center_invalid");
    assert_eq!(v["angle_unit"], "rad");
}

#[test]
fn workspace_csv_has_a_row_per_boundary_point() {
    let run = vertebra(&[
        "--deg",
        "workspace",
        "--rays",
        "12",
        "--torsion-step-deg",
        "10",
        "--format",
        "csv",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let rows: Vec<&str> = run.stdout.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(
        rows[0],
        "torsion,ray,azimuth,tilt,x,y,bound_by,theta1,theta2,theta3,star_shaped"
    );
    assert_eq!((rows.len() - 1) % 12, 0);
    let zero: Vec<&str> = rows[1..]
        .iter()
        .copied()
        .filter(|r| r.starts_with("0,"))
        .collect();
    assert_eq!(zero.len(), 12, "one slice at torsion 0");
    let range = run
        .stdout
        .lines()
        .find_map(|l| l.strip_prefix("# torsion_range,"))
        .unwrap();
    let [lo, hi]: [f64; 2] = range
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect::<Vec<_>>()
        .try_into()
        .unwrap();
    assert!(
        (lo + 30.0).abs() < 1e-9 && (hi - 30.0).abs() < 1e-9,
        "{range}"
    );
}

#[test]
fn surfaces_are_closed_meshes() {
    for of in ["workspace", "joints"] {
        let run = vertebra(&[
            "surface",
            "--of",
            of,
            "--format",
            "obj",
            "--rays",
            "16",
            "--torsion-step-deg",
            "5",
        ]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let faces: Vec<[usize; 3]> = run
            .stdout
            .lines()
            .filter_map(|l| l.strip_prefix("f "))
            .map(|l| {
                let v: Vec<usize> = l.split(' ').map(|x| x.parse().unwrap()).collect();
                [v[0], v[1], v[2]]
            })
            .collect();
        let mut edges: HashMap<(usize, usize), i32> = HashMap::new();
        for [a, b, c] in &faces {
            for (p, q) in [(a, b), (b, c), (c, a)] {
                *edges.entry((*p, *q)).or_default() += 1;
            }
        }
        assert!(edges
            .iter()
            .all(|(&(p, q), &n)| n == 1 && edges.get(&(q, p)) == Some(&1)));
    }
    let run = vertebra(&[
        "surface",
        "--rays",
        "8",
        "--torsion-step-deg",
        "10",
        "--offset",
        "-0.01",
    ]);
    assert_eq!(run.code, 0);
    let facets = run.stdout.matches("facet normal").count();
    assert!(run.stdout.starts_with("solid vertebra_workspace") && facets % 16 == 0);
}

#[test]
fn map_cells_cover_the_grid() {
    let v = json(&[
        "map",
        "--torsion",
        "0",
        "--resolution",
        "5",
        "--extent-deg",
        "40",
    ]);
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 25);
    let home = &cells[12];
    assert_eq!(
        (
            home["x"].as_f64().unwrap(),
            home["valid"].as_bool().unwrap()
        ),
        (0.0, true)
    );
    assert!((home["det_a"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    for c in cells {
        assert_eq!(c["valid"].as_bool().unwrap(), c["first_broken"].is_null());
    }
    let run = vertebra(&["map", "--resolution", "3", "--format", "csv"]);
    assert_eq!(run.stdout.lines().count(), 10);
}

#[test]
fn bad_options_exit_2_naming_the_flag() {
    for (args, flag) in [
        (&["workspace", "--rays", "0"][..], "--rays"),
        (
            &["workspace", "--tolerance-deg", "-0.01"][..],
            "--tolerance-deg",
        ),
        (
            &["workspace", "--tolerance-deg", "nan"][..],
            "--tolerance-deg",
        ),
        (
            &["workspace", "--torsion-step-deg", "0"][..],
            "--torsion-step-deg",
        ),
        (
            &["workspace", "--star-scan-step-deg", "-1"][..],
            "--star-scan-step-deg",
        ),
        (&["surface", "--offset", "inf"][..], "--offset"),
        (&["map", "--resolution", "0"][..], "--resolution"),
        (&["map", "--extent-deg", "0"][..], "--extent-deg"),
        (&["map", "--center", "1"][..], "--center"),
    ] {
        let run = vertebra(args);
        assert_eq!(run.code, 2, "{args:?}");
        assert!(run.stdout.is_empty());
        assert!(
            run.stderr.starts_with(&format!("error: {flag}:")),
            "{args:?}: {}",
            run.stderr
        );
    }
}
