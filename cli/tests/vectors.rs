//! The CLI agrees with the library at the 72 fixed poses of tests/vectors/poses.json (ik from
//! T&T input, jacobian without --theta, dk of the home-mode joints), to 1e-12.

mod common;

use common::{arg, json, num, nums};
use serde_json::Value;
use std::path::PathBuf;

fn poses() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/vectors/poses.json");
    serde_json::from_str(&std::fs::read_to_string(path).expect("poses.json")).expect("JSON")
}

#[track_caller]
fn same(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * b.abs().max(1.0),
        "{what}: {a} vs {b}"
    );
}

fn same_matrix(a: &Value, b: &Value, what: &str) {
    for i in 0..3 {
        for (x, y) in nums(&a[i]).iter().zip(nums(&b[i])) {
            same(*x, y, what);
        }
    }
}

#[test]
fn cli_matches_the_library_at_the_shared_poses() {
    let vectors = poses();
    let cases = vectors["cases"].as_array().unwrap();
    assert!(cases.len() >= 72, "{} cases", cases.len());
    for case in cases {
        let design = case["design"].as_str().unwrap();
        let tt = &case["tiltTorsion"];
        let pose = [
            "--design".to_string(),
            design.into(),
            "--azimuth".into(),
            arg(num(&tt["azimuth"])),
            "--tilt".into(),
            arg(num(&tt["tilt"])),
            "--torsion".into(),
            arg(num(&tt["torsion"])),
        ];
        let with = |command: &str| {
            let mut args = vec![command];
            args.extend(pose.iter().map(String::as_str));
            json(&args)
        };
        let ik = with("ik");
        let got = ik["solutions"].as_array().unwrap();
        let expected = case["inverse"].as_array().unwrap();
        assert_eq!(got.len(), expected.len(), "{case}");
        for (g, e) in got.iter().zip(expected) {
            for (x, y) in nums(&g["theta"]).iter().zip(nums(&e["theta"])) {
                same(*x, y, "theta");
            }
            assert_eq!(g["working_mode"], e["workingMode"]);
            assert_eq!(g["valid"], e["valid"]);
            assert_eq!(g["violations"], e["violations"]);
        }
        let jacobian = with("jacobian");
        match &case["jacobians"] {
            Value::Null => assert_eq!(jacobian["reachable"], false, "{jacobian}"),
            j => {
                same_matrix(&jacobian["A"], &j["a"], "A");
                same_matrix(&jacobian["B"], &j["b"], "B");
                match &j["jInv"] {
                    Value::Null => assert_eq!(jacobian["J_inv"], Value::Null),
                    m => same_matrix(&jacobian["J_inv"], m, "J_inv"),
                }
                for (ours, theirs) in [
                    ("det_A", "detA"),
                    ("det_B", "detB"),
                    ("cond_A", "condA"),
                    ("cond_B", "condB"),
                    ("cond_J_inv", "condJInv"),
                ] {
                    match &j[theirs] {
                        Value::Null => assert_eq!(jacobian[ours], Value::Null, "{ours}"),
                        v => same(num(&jacobian[ours]), num(v), ours),
                    }
                }
                assert_eq!(jacobian["singular"], j["singular"]);
            }
        }
        if let Value::Array(direct) = &case["direct"] {
            let theta = nums(&expected[0]["theta"]);
            let theta = theta.iter().map(|t| arg(*t)).collect::<Vec<_>>().join(",");
            let dk = json(&["dk", "--design", design, "--theta", &theta]);
            let got = dk["solutions"].as_array().unwrap();
            assert_eq!(got.len(), direct.len(), "{dk}");
            for (g, e) in got.iter().zip(direct) {
                let o = &e["orientation"];
                for angle in ["yaw", "pitch", "roll"] {
                    same(num(&g[angle]), num(&o[angle]), angle);
                }
                assert_eq!(g["degenerate"], e["degenerate"]);
                assert_eq!(g["assembly_mode"], e["assemblyMode"]);
                assert_eq!(g["valid"], e["valid"]);
                assert_eq!(g["violations"], e["violations"]);
            }
        }
    }
}
