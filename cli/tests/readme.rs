//! README.md shows real runs: every `$ vertebra …` line of its console blocks is run again
//! and must print exactly what the README shows, with the exit status it states.

mod common;

use common::readme;
use std::path::PathBuf;
use std::process::Command;
use vertebra::{Design, DesignSpec, Preset};

/// The fenced blocks of `lang`, as lists of lines.
fn blocks(text: &str, lang: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut current: Option<Vec<String>> = None;
    for line in text.lines() {
        match &mut current {
            None if line.trim_end() == format!("```{lang}") => current = Some(Vec::new()),
            Some(_) if line.trim_end() == "```" => out.push(current.take().unwrap()),
            Some(lines) => lines.push(line.to_string()),
            None => {}
        }
    }
    out
}

/// One shown run: the arguments, what it printed, its exit status.
struct Shown {
    args: Vec<String>,
    output: Vec<String>,
    code: i32,
}

fn shown_runs(text: &str) -> Vec<Shown> {
    let mut runs: Vec<Shown> = Vec::new();
    for block in blocks(text, "console") {
        for line in block {
            if let Some(cmd) = line.strip_prefix("$ vertebra ") {
                runs.push(Shown {
                    args: cmd.split_whitespace().map(String::from).collect(),
                    output: Vec::new(),
                    code: 0,
                });
            } else if let Some(status) = line
                .strip_prefix("(exit status ")
                .and_then(|s| s.strip_suffix(')'))
            {
                runs.last_mut().expect("a command first").code = status.parse().unwrap();
            } else {
                runs.last_mut().expect("a command first").output.push(line);
            }
        }
    }
    runs
}

#[test]
fn readme_examples_print_what_the_readme_shows() {
    // The error example loads `crank.json`: the parallel-actuators design with a bad crank.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("readme");
    std::fs::create_dir_all(&dir).unwrap();
    let mut spec = serde_json::to_value(Design::preset(Preset::ParallelActuators).spec()).unwrap();
    spec["legs"][0]["crankLength"] = (-1.0).into();
    std::fs::write(dir.join("crank.json"), spec.to_string()).unwrap();
    // And two wrapped files: a later format version, and limits out of range.
    let wrapped = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut w = serde_json::json!({
            "format": "vertebra-design/1",
            "design": Design::preset(Preset::ParallelActuators).spec(),
            "limits": vertebra::Limits::default(),
        });
        edit(&mut w);
        w.to_string()
    };
    std::fs::write(
        dir.join("future.json"),
        wrapped(&|w| w["format"] = "vertebra-design/2".into()),
    )
    .unwrap();
    std::fs::write(
        dir.join("cone.json"),
        wrapped(&|w| w["limits"]["coneLimit"] = 7.into()),
    )
    .unwrap();

    let run = |args: &[String]| {
        let out = Command::new(env!("CARGO_BIN_EXE_vertebra"))
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap();
        let printed = format!(
            "{}{}",
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(out.stderr).unwrap()
        );
        let lines: Vec<String> = printed.lines().map(String::from).collect();
        (lines, out.status.code().unwrap())
    };

    if std::env::var_os("VERTEBRA_UPDATE_README").is_some() {
        update_readme(&run);
    }
    let runs = shown_runs(&readme());
    assert!(runs.len() >= 8, "{} runs shown", runs.len());
    for shown in runs {
        let (printed, code) = run(&shown.args);
        let hint = "rerun with VERTEBRA_UPDATE_README=1 to refresh README.md";
        assert_eq!(
            printed.len(),
            shown.output.len(),
            "vertebra {} ({hint})",
            shown.args.join(" ")
        );
        for (got, want) in printed.iter().zip(&shown.output) {
            same_output(
                got,
                want,
                &format!("vertebra {} ({hint})", shown.args.join(" ")),
            );
        }
        assert_eq!(
            code,
            shown.code,
            "vertebra {} ({hint})",
            shown.args.join(" ")
        );
    }
}

/// A printed line equals the README's to the last character: the core computes the same bits
/// whatever the build (every transcendental function from the `libm` crate, `crate::math`), so
/// a number that moved in its last digit is a README that was not refreshed, or a build that
/// no longer computes what the others do.
fn same_output(got: &str, want: &str, what: &str) {
    assert_eq!(got, want, "{what}");
}

/// Runs `vertebra ARGS`: the printed lines (stdout then stderr) and the exit status.
type Runner<'a> = dyn Fn(&[String]) -> (Vec<String>, i32) + 'a;

/// Rewrites the output under every `$ vertebra …` line of README.md's console blocks.
fn update_readme(run: &Runner) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../README.md");
    let mut out = Vec::new();
    let mut in_console = false;
    for line in readme().lines() {
        if !in_console {
            in_console = line.trim_end() == "```console";
            out.push(line.to_string());
        } else if line.trim_end() == "```" {
            in_console = false;
            out.push(line.to_string());
        } else if let Some(cmd) = line.strip_prefix("$ vertebra ") {
            let args: Vec<String> = cmd.split_whitespace().map(String::from).collect();
            let (printed, code) = run(&args);
            out.push(line.to_string());
            out.extend(printed);
            if code != 0 {
                out.push(format!("(exit status {code})"));
            }
        }
    }
    std::fs::write(path, out.join("\n") + "\n").unwrap();
}

#[test]
fn readme_design_files_are_the_parallel_actuators_preset_bare_and_wrapped() {
    let text = readme();
    let json = blocks(&text, "json");
    assert_eq!(
        json.len(),
        2,
        "two JSON examples: the bare form, the wrapped form"
    );
    let spec: DesignSpec = serde_json::from_str(&json[0].join("\n")).expect("a DesignSpec");
    let design = Design::new(spec).expect("buildable");
    let preset = Design::preset(Preset::ParallelActuators);
    for (a, b) in design.legs().iter().zip(preset.legs()) {
        assert!(
            (a.pivot - b.pivot).norm() < 1e-15 && (a.crank_length - b.crank_length).abs() < 1e-15
        );
        assert_eq!((a.axis, a.crank), (b.axis, b.crank));
    }
    assert_eq!(design.home(), preset.home());
    // The wrapped one: the CLI reads it, under the paper-prototype limits, at 24 rays.
    let path = common::temp_file("readme_wrapped.json", &json[1].join("\n"));
    let c = common::json(&["compare", "--no-presets", "--design-file", &path]);
    let row = &c["rows"][0];
    assert_eq!(row["name"], "prototype, coarse");
    assert_eq!(
        row["limits"],
        serde_json::to_value(vertebra::Limits::paper_prototype()).unwrap()
    );
    let bare = common::temp_file(
        "readme_bare.json",
        &serde_json::to_string(&preset.spec()).unwrap(),
    );
    let flags = common::json(&[
        "compare",
        "--no-presets",
        "--limits",
        "paper-prototype",
        "--rays",
        "24",
        "--design-file",
        &bare,
    ]);
    let strip = |r: &serde_json::Value| {
        let mut r = r.clone();
        r.as_object_mut().unwrap().remove("name");
        r
    };
    assert_eq!(strip(row), strip(&flags["rows"][0]));
}
