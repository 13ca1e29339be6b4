//! Fuzzing of the two hostile inputs of the CLI, run in-process by proptest: design-file bytes
//! (random and structured) into the design-file parser, and random argument lists into the
//! whole CLI (parse, validate, run with a small work budget). Every outcome must be either
//! output or one clean error line: no panic, no control character, a bounded length.
//!
//! `cargo test -p vertebra-cli --bin vertebra fuzz` runs a bounded slice (256 cases per
//! target); `VERTEBRA_FUZZ_CASES=100000` runs a long one.

use crate::design_file::parse_design;
use crate::error::CliError;
use proptest::prelude::*;
use proptest::test_runner::Config;

fn cases() -> u32 {
    std::env::var("VERTEBRA_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(256)
}

/// An error line is one line, has no control characters and is not huge.
fn clean(e: &CliError) -> Result<(), TestCaseError> {
    let line = format!("error: {e}");
    prop_assert!(!line.chars().any(char::is_control), "{line:?}");
    prop_assert!(line.chars().count() < 700, "{} chars", line.chars().count());
    Ok(())
}

/// A JSON value of bounded depth with hostile strings and numbers.
fn json_value() -> impl Strategy<Value = serde_json::Value> {
    let leaf = prop_oneof![
        Just(serde_json::Value::Null),
        any::<bool>().prop_map(serde_json::Value::Bool),
        any::<f64>().prop_map(|x| serde_json::json!(x)),
        prop_oneof![
            Just(-1.0),
            Just(0.0),
            Just(1.0),
            Just(std::f64::consts::FRAC_1_SQRT_2),
            Just(1e308)
        ]
        .prop_map(|x: f64| serde_json::json!(x)),
        "\\PC{0,12}".prop_map(serde_json::Value::String),
        "[\\x00-\\x1f\\x7f\\u{1b}a-z]{0,200}".prop_map(serde_json::Value::String),
    ];
    leaf.prop_recursive(4, 48, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..5).prop_map(serde_json::Value::Array),
            prop::collection::vec(
                (
                    prop_oneof![
                        Just("legs".to_string()),
                        Just("home".to_string()),
                        Just("pivot".to_string()),
                        Just("axis".to_string()),
                        Just("crank".to_string()),
                        Just("crankLength".to_string()),
                        Just("rodLength".to_string()),
                        Just("platformRadius".to_string()),
                        Just("yaw".to_string()),
                        "[\\x00-\\x1f\\u{1b}\\u{7}a-z\\]\\[;]{0,300}",
                    ],
                    inner
                ),
                0..6
            )
            .prop_map(|kv| serde_json::Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// A preset's design file with one leaf replaced by a hostile value.
fn mutated_design() -> impl Strategy<Value = String> {
    let base = serde_json::to_value(vertebra::Design::default().spec()).expect("a spec");
    (0usize..2, 0usize..7, json_value(), 0usize..3).prop_map(move |(leg, key, value, tail)| {
        let mut v = base.clone();
        let keys = [
            "pivot",
            "axis",
            "crank",
            "crankLength",
            "rodLength",
            "platformRadius",
            "extra",
        ];
        v["legs"][leg][keys[key]] = value;
        let mut text = v.to_string();
        match tail {
            1 => text.push_str(" {}"),
            2 => text.push('x'),
            _ => {}
        }
        text
    })
}

/// A `vertebra-design/1` file with one of its parts (or a leaf of its limits or resolution)
/// replaced by a hostile value, or an unknown key added.
fn mutated_wrapper() -> impl Strategy<Value = (String, bool)> {
    let base = serde_json::json!({
        "format": "vertebra-design/1",
        "name": "fuzz",
        "design": vertebra::Design::default().spec(),
        "limits": vertebra::Limits::default(),
        "workspace": { "rays": 12, "torsionStep": 0.1 },
    });
    (0usize..12, json_value()).prop_map(move |(part, value)| {
        let mut v = base.clone();
        let unknown = part == 11;
        match part {
            0 => v["format"] = value,
            1 => v["name"] = value,
            2 => v["design"] = value,
            3 => v["limits"] = value,
            4 => v["workspace"] = value,
            5 => v["limits"]["coneLimit"] = value,
            6 => v["limits"]["kneeConeRotation"] = value,
            7 => v["workspace"]["rays"] = value,
            8 => v["workspace"]["starScanStep"] = value,
            9 => v["workspace"]["tolerance"] = value,
            10 => v["design"]["legs"][0]["crankLength"] = value,
            _ => v["limits"]["extra"] = value,
        }
        (v.to_string(), unknown)
    })
}

proptest! {
    #![proptest_config(Config { cases: cases(), failure_persistence: None, ..Config::default() })]

    #[test]
    fn fuzz_design_file_bytes(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        if let Err(e) = parse_design(&bytes, "fuzz.json") {
            clean(&e)?;
        }
    }

    #[test]
    fn fuzz_design_file_json(v in json_value()) {
        if let Err(e) = parse_design(v.to_string().as_bytes(), "fuzz.json") {
            clean(&e)?;
        }
    }

    #[test]
    fn fuzz_design_file_mutations(text in mutated_design()) {
        match parse_design(text.as_bytes(), "fuzz.json") {
            Err(e) => clean(&e)?,
            // Trailing data and unknown keys are never accepted.
            Ok(_) => {
                let strict = !text.ends_with('x') && !text.ends_with(" {}");
                prop_assert!(strict && !text.contains("\"extra\""), "accepted: {}", text);
            }
        }
    }

    #[test]
    fn fuzz_design_file_wrappers((text, unknown) in mutated_wrapper()) {
        match parse_design(text.as_bytes(), "fuzz.json") {
            Err(e) => clean(&e)?,
            Ok(f) => {
                // An unknown key is never accepted; what is accepted is valid.
                prop_assert!(!unknown, "accepted: {}", text);
                if let Some(l) = f.limits {
                    prop_assert!(l.validate().is_ok());
                }
                if let Some(r) = f.workspace.rays {
                    prop_assert!((3..=100_000).contains(&r));
                }
            }
        }
    }

    #[test]
    fn fuzz_cli_arguments(args in prop::collection::vec(argument(), 0..8)) {
        // A small budget keeps every job this fuzz can start short.
        let argv = std::iter::once("vertebra".to_string())
            .chain(args)
            .chain(["--max-work".to_string(), "2e5".to_string()]);
        let mut out = Vec::new();
        match crate::run(argv, &mut out) {
            Ok(()) => {}
            Err(e) => {
                clean(&e)?;
                prop_assert!(out.is_empty(), "bad input printed on stdout");
            }
        }
    }
}

/// One argument: a command, a flag, a value (numbers, hostile text), or garbage.
fn argument() -> impl Strategy<Value = String> {
    const WORDS: &[&str] = &[
        "ik",
        "dk",
        "jacobian",
        "swim",
        "workspace",
        "surface",
        "map",
        "--yaw",
        "--pitch",
        "--roll",
        "--azimuth",
        "--tilt",
        "--torsion",
        "--theta",
        "--deg",
        "--pretty",
        "--rays",
        "--torsion-step-deg",
        "--tolerance-deg",
        "--star-scan-step-deg",
        "--star-scan-extent-deg",
        "--max-torsion-deg",
        "--resolution",
        "--extent-deg",
        "--center",
        "--format",
        "--of",
        "--offset",
        "--duration",
        "--rate",
        "--frequency",
        "--wavelength",
        "--tail-amplitude",
        "--dive-pitch",
        "--design",
        "--limits",
        "--cone-limit-deg",
        "--base-clearance",
        "--rod-clearance",
        "--singularity-margin",
        "--max-work",
        "--backward",
        "json",
        "csv",
        "stl",
        "obj",
        "joints",
        "-1",
        "0",
        "1e6",
        "nan",
        "inf",
        "-inf",
        "0.1",
        "3",
        "1,2,3",
        "0,0",
        "parallel-axes",
        "--help",
    ];
    prop_oneof![
        4 => prop::sample::select(WORDS).prop_map(String::from),
        1 => any::<f64>().prop_map(|x| x.to_string()),
        1 => "\\PC{0,20}",
        1 => "[\\x01-\\x1f\\u{1b}-]{0,20}",
    ]
}
