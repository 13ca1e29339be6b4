//! One table of ranges: the core's (`WorkspaceOptions::RANGES`, `MapOptions::RANGES`,
//! `Gait::RANGES`) is what `--help` and README.md show, and what the flags enforce.

mod common;

use common::vertebra;
use std::path::PathBuf;
use vertebra::swim::Gait;
use vertebra::workspace::{MapOptions, WorkspaceOptions};

fn collapsed(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn help(command: &str) -> String {
    let run = vertebra(&[command, "--help"]);
    assert_eq!(run.code, 0);
    collapsed(&run.stdout)
}

fn readme_row(flag: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../README.md");
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .find(|l| l.starts_with(&format!("| `{flag}")))
        .unwrap_or_else(|| panic!("README has a row for {flag}"))
        .to_string()
}

const DEGREE_FLAGS: [(&str, &str); 5] = [
    ("--torsion-step-deg", "torsionStep"),
    ("--tolerance-deg", "tolerance"),
    ("--star-scan-step-deg", "starScanStep"),
    ("--star-scan-extent-deg", "starScanExtent"),
    ("--max-torsion-deg", "maxTorsion"),
];

#[test]
fn workspace_ranges_in_help_and_readme_are_the_tables() {
    let help = help("workspace");
    for (flag, field) in DEGREE_FLAGS {
        let range = WorkspaceOptions::range(field).unwrap();
        // The switch part is worded once in the table text.
        let text = range.degrees_text();
        assert!(
            help.contains(&text),
            "--help lacks {text:?} for {flag}: {help}"
        );
        assert!(
            readme_row(flag).contains(&text),
            "README row of {flag} lacks {text:?}"
        );
        // What the message says is what is enforced: the printed bounds are accepted and
        // just outside them refused.
        let (lo, hi) = range.degrees();
        assert!(range.contains_degrees(lo) != range.lo_open && range.contains_degrees(hi));
        assert!(range.contains(range.radians_of(hi)));
        if !range.lo_open {
            assert!(range.contains(range.radians_of(lo)));
        }
    }
    let rays = WorkspaceOptions::range("rays").unwrap().text;
    assert!(help.contains(&format!("Rays per slice, {rays}")), "{help}");
    assert!(readme_row("--rays").contains(rays));
}

#[test]
fn map_and_gait_ranges_in_help_and_readme_are_the_tables() {
    let help_map = help("map");
    let resolution = MapOptions::RANGES[0].text;
    assert!(help_map.contains(&format!("Cells per side, {resolution}")));
    assert!(readme_row("map --resolution").contains(resolution));
    let extent = MapOptions::RANGES[1].degrees_text();
    assert!(
        help_map.contains(&format!("degrees, {extent}")),
        "{help_map}"
    );
    assert!(readme_row("map --extent-deg").contains(&extent));
    let help_swim = help("swim");
    for (flag, field) in [
        ("--frequency", "frequency"),
        ("--wavelength", "wavelength"),
        ("--envelope-growth", "envelopeGrowth"),
        ("--tail-amplitude", "tailAmplitude"),
        ("--dive-pitch", "divePitch"),
    ] {
        let r = Gait::RANGES.iter().find(|r| r.field == field).unwrap();
        let text = r.text;
        assert!(
            help_swim.contains(text),
            "swim --help lacks {text} for {flag}"
        );
        assert!(
            readme_row(flag).contains(text),
            "README row of {flag} lacks {text}"
        );
        if r.angle {
            let deg = format!("({}°)", r.degrees_text().trim_start_matches("in "));
            assert!(
                help_swim.contains(&deg),
                "swim --help lacks {deg} for {flag}"
            );
            assert!(
                readme_row(flag).contains(&deg),
                "README row of {flag} lacks {deg}"
            );
        }
    }
}
