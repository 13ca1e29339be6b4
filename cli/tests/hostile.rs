//! Issue 12's reproducers: every hostile input is refused quickly with exit status 2, one
//! stderr line naming the flag given and nothing on stdout; accepted jobs are bounded in work
//! and memory, streamed, and stop on Ctrl-C.

mod common;

use common::{interrupted, temp_file, vertebra};
use std::io::Write;
use std::process::{Command, Stdio};

const BIN: &str = env!("CARGO_BIN_EXE_vertebra");

/// Status 2, empty stdout, one stderr line starting `error: FIELD`; the line.
#[track_caller]
fn rejects(args: &[&str], field: &str) -> String {
    let run = vertebra(args);
    assert_eq!(run.code, 2, "vertebra {args:?}: {}", run.stderr);
    assert_eq!(run.stdout, "", "vertebra {args:?} printed on stdout");
    assert_eq!(run.stderr.lines().count(), 1, "{:?}", run.stderr);
    let prefix = format!("error: {field}: ");
    assert!(
        run.stderr.starts_with(&prefix),
        "vertebra {args:?}: {:?} should start with {prefix:?}",
        run.stderr
    );
    run.stderr.trim_end().to_string()
}

#[test]
fn the_budget_refuses_runaway_jobs_naming_the_estimate() {
    let line = rejects(
        &["workspace", "--rays", "100000", "--torsion-step-deg", "0.1"],
        "--rays",
    );
    assert!(line.contains("about 30222 MiB"), "{line}");
    let line = rejects(&["workspace", "--rays", "20000"], "--rays");
    assert!(
        line.contains("about 2.60e8 units of work") && line.contains("over the budget of 1e8"),
        "{line}"
    );
    assert!(line.contains("--max-work"), "{line}");
    rejects(&["workspace", "--rays", "100000"], "--rays");
    rejects(
        &["swim", "--duration", "99999.9", "--rate", "10"],
        "--duration",
    );
    let line = rejects(&["swim", "--duration", "5000"], "--duration");
    assert!(line.contains("over the budget of 1e8"), "{line}");
    // Tiny tolerance and tiny star-scan step: months of work before, and a ray's scan
    // samples (held at once) over the memory ceiling.
    for tol in ["5.73e-6", "5.73e-8"] {
        let line = rejects(
            &[
                "workspace",
                "--rays",
                "3",
                "--tolerance-deg",
                tol,
                "--star-scan-step-deg",
                tol,
                "--star-scan-extent-deg",
                "360",
            ],
            "--star-scan-step-deg",
        );
        assert!(line.contains("memory ceiling"), "{line}");
    }
    rejects(&["surface", "--rays", "20000"], "--rays");
    rejects(
        &["map", "--resolution", "2000", "--max-work", "1e7"],
        "--resolution",
    );
    // --max-work raises the budget, never the memory ceiling.
    let line = rejects(
        &["workspace", "--rays", "100000", "--max-work", "1e12"],
        "--rays",
    );
    assert!(line.contains("memory ceiling"), "{line}");
    rejects(&["workspace", "--max-work", "0"], "--max-work");
    rejects(&["workspace", "--max-work", "1e13"], "--max-work");
}

#[test]
fn errors_name_the_flag_given_with_the_range_enforced() {
    assert_eq!(
        rejects(&["workspace", "--rays", "-1"], "--rays"),
        "error: --rays: must be a whole number ≥ 0, got -1"
    );
    rejects(&["map", "--resolution", "-5"], "--resolution");
    rejects(&["swim", "--duration", "1e6"], "--duration");
    let line = rejects(
        &["workspace", "--tolerance-deg", "5.729"],
        "--tolerance-deg",
    );
    assert!(line.contains("--star-scan-step-deg (2)"), "{line}");
    assert_eq!(
        rejects(
            &["workspace", "--torsion-step-deg", "0.0057"],
            "--torsion-step-deg"
        ),
        "error: --torsion-step-deg: must be in [0.00573, 180], got 0.0057"
    );
    for (flag, value) in [
        ("--tolerance-deg", "5.7e-8"),
        ("--tolerance-deg", "5.73"),
        ("--star-scan-step-deg", "57.3"),
    ] {
        let line = rejects(&["workspace", flag, value], flag);
        assert!(line.ends_with(&format!("got {value}")), "{line}");
    }
    // The bounds printed are accepted.
    for (flag, value) in [
        ("--torsion-step-deg", "180"),
        ("--tolerance-deg", "1"),
        ("--max-torsion-deg", "2"),
    ] {
        let run = vertebra(&["workspace", "--rays", "3", flag, value, "--format", "csv"]);
        assert_eq!(run.code, 0, "{flag} {value}: {}", run.stderr);
    }
    assert_eq!(
        rejects(&["map", "--format", "xml"], "--format"),
        "error: --format: unknown value `xml`, expected one of json, csv"
    );
    assert_eq!(
        rejects(&["surface", "--of", "nothing"], "--of"),
        "error: --of: unknown value `nothing`, expected one of workspace, joints"
    );
    assert_eq!(
        rejects(&["--deg", "swim", "--dive-pitch", "181"], "--dive-pitch"),
        "error: --dive-pitch: must be in [-180, 180], got 181"
    );
    assert_eq!(
        rejects(&["swim", "--frequency", "2000"], "--frequency"),
        "error: --frequency: must be in [0, 1000], got 2000"
    );
    assert_eq!(
        rejects(&["map", "--extent-deg", "181"], "--extent-deg"),
        "error: --extent-deg: must be in (0, 180], got 181"
    );
}

fn design_text() -> String {
    serde_json::to_string(&vertebra::Design::default().spec()).unwrap()
}

#[test]
fn design_files_are_strict_json_and_errors_one_escaped_line() {
    let base = design_text();
    let path = temp_file("trailing.json", &format!("{base} x"));
    rejects(
        &["--design-file", &path, "dk", "--theta", "0,0,0.7"],
        "--design-file",
    );
    let path = temp_file("trailing2.json", &format!("{base}{{}}"));
    rejects(
        &["--design-file", &path, "dk", "--theta", "0,0,0.7"],
        "--design-file",
    );
    let home = base.replace("\"roll\":0.0", "\"roll\":0.0,\"spin\":1");
    assert_ne!(home, base);
    let path = temp_file("home.json", &home);
    let line = rejects(
        &["--design-file", &path, "dk", "--theta", "0,0,0.7"],
        "design file home.spin",
    );
    assert!(line.contains("unknown field `spin`"), "{line}");
    // Newlines and terminal escapes in a key stay on one line, escaped; a huge key is cut.
    for key in ["a\\nb\\nc", "\\u001b]0;PWNED\\u0007\\u001b[2J"] {
        let text = base.replacen('{', &format!("{{\"{key}\":1,"), 1);
        let path = temp_file("key.json", &text);
        let run = vertebra(&["--design-file", &path, "dk", "--theta", "0,0,0.7"]);
        assert_eq!((run.code, run.stdout.as_str()), (2, ""));
        assert_eq!(run.stderr.lines().count(), 1, "{:?}", run.stderr);
        let line = run.stderr.trim_end();
        assert!(line.starts_with("error: design file "), "{line:?}");
        assert!(!line.chars().any(char::is_control), "{line:?}");
    }
    let text = base.replacen('{', &format!("{{\"{}\":1,", "k".repeat(1_100_000)), 1);
    let path = temp_file("bigkey.json", &text);
    let line = rejects(
        &["--design-file", &path, "dk", "--theta", "0,0,0.7"],
        "--design-file",
    );
    assert!(line.contains("larger than 1048576 bytes"), "{line}");
    let text = base.replacen('{', &format!("{{\"{}\":1,", "k".repeat(100_000)), 1);
    let path = temp_file("longkey.json", &text);
    let run = vertebra(&["--design-file", &path, "dk", "--theta", "0,0,0.7"]);
    assert_eq!((run.code, run.stdout.as_str()), (2, ""));
    assert_eq!(run.stderr.lines().count(), 1);
    assert!(
        run.stderr.starts_with("error: design file kkk"),
        "{}",
        run.stderr
    );
    // The key is cut to 80 characters, in the field and in the message.
    assert!(run.stderr.len() < 600, "{} bytes", run.stderr.len());
}

#[test]
fn design_files_are_capped_from_devices_pipes_and_stdin() {
    let line = rejects(
        &["--design-file", "/dev/zero", "dk", "--theta", "0,0,0.7"],
        "--design-file",
    );
    assert!(line.contains("larger than 1048576 bytes"), "{line}");
    // stdin: `-`, with the same cap.
    let mut child = Command::new(BIN)
        .args([
            "--design-file",
            "-",
            "dk",
            "--theta",
            "0,0,0.7853981633974483",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(design_text().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A FIFO nobody writes: given up on after the read timeout, not forever.
    let fifo = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("design.fifo");
    let _ = std::fs::remove_file(&fifo);
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let line = rejects(
        &[
            "--design-file",
            fifo.to_str().unwrap(),
            "dk",
            "--theta",
            "0,0,0.7",
        ],
        "--design-file",
    );
    assert!(line.contains("nothing to read within 10 s"), "{line}");
}

#[test]
fn a_full_stderr_or_a_closed_stdout_never_panics() {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let status = Command::new(BIN)
        .args(["ik", "--yaw", "nan", "--pitch", "0", "--roll", "0"])
        .stderr(full)
        .status()
        .unwrap();
    assert_eq!(status.code(), Some(2));
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let out = Command::new(BIN)
        .args(["map", "--format", "csv"])
        .stdout(full)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(
        stderr.starts_with("error: stdout: ") && stderr.lines().count() == 1,
        "{stderr}"
    );
    // A reader that stops early: exit 0, nothing on stderr.
    let mut child = Command::new(BIN)
        .args(["map", "--format", "csv", "--resolution", "500"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 10];
    std::io::Read::read_exact(child.stdout.as_mut().unwrap(), &mut first).unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8(out.stderr).unwrap(), "");
}

#[test]
fn ctrl_c_stops_a_long_workspace_between_slices() {
    // About 1.3e10 pose checks (minutes: 3 rays took 1.6 s once the scan's samples were
    // checked four at a time, sooner than the signal), allowed by --max-work.
    let run = interrupted(&common::fine_scan_workspace("100"), 1500);
    assert_eq!(run.stdout, "");
}

#[test]
fn ctrl_c_stops_a_long_map_or_swim_too() {
    for args in [
        &[
            "map",
            "--resolution",
            "2000",
            "--max-work",
            "1e12",
            "--format",
            "csv",
        ][..],
        &[
            "swim",
            "--duration",
            "2000",
            "--max-work",
            "1e12",
            "--format",
            "csv",
        ][..],
    ] {
        let run = interrupted(args, 1000);
        assert_eq!(run.stdout, "", "{args:?}");
    }
}
