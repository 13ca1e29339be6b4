//! Runs the real `vertebra` binary and reads the shared test vectors.

#![allow(dead_code)] // each test file uses part of this

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

/// What one run printed.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `vertebra ARGS`.
pub fn vertebra(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_vertebra"))
        .args(args)
        .output()
        .expect("the vertebra binary runs");
    Run {
        code: out.status.code().expect("exited normally"),
        stdout: String::from_utf8(out.stdout).expect("utf-8 stdout"),
        stderr: String::from_utf8(out.stderr).expect("utf-8 stderr"),
    }
}

/// Starts `vertebra ARGS`, checks it still runs after `after_ms`, sends it SIGINT (Ctrl-C) and
/// checks it stopped as the CLI promises: exit status 130 and one line on stderr. Returns
/// what it printed.
pub fn interrupted(args: &[&str], after_ms: u64) -> Run {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_vertebra"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the vertebra binary starts");
    std::thread::sleep(std::time::Duration::from_millis(after_ms));
    assert!(
        child.try_wait().unwrap().is_none(),
        "{args:?} finished before the signal"
    );
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let run = Run {
        code: out.status.code().expect("exited normally"),
        stdout: String::from_utf8(out.stdout).expect("utf-8 stdout"),
        stderr: String::from_utf8(out.stderr).expect("utf-8 stderr"),
    };
    assert_eq!(run.code, 130, "{args:?}");
    assert_eq!(
        run.stderr, "error: interrupted: stopped by Ctrl-C (SIGINT)\n",
        "{args:?}"
    );
    run
}

/// `workspace` with `rays` rays, each scanned 0.001° apart to 360° past its boundary (about
/// 3.6e5 samples a ray and slice): a job of minutes within `--max-work 1e12`.
pub fn fine_scan_workspace(rays: &'static str) -> [&'static str; 11] {
    [
        "workspace",
        "--rays",
        rays,
        "--tolerance-deg",
        "0.001",
        "--star-scan-step-deg",
        "0.001",
        "--star-scan-extent-deg",
        "360",
        "--max-work",
        "1e12",
    ]
}

/// Runs `vertebra ARGS`, expects success and nothing on stderr, and parses the JSON.
pub fn json(args: &[&str]) -> Value {
    let run = vertebra(args);
    assert_eq!(run.code, 0, "vertebra {args:?} failed: {}", run.stderr);
    assert_eq!(run.stderr, "", "vertebra {args:?} wrote on stderr");
    assert_eq!(
        run.stdout.matches('\n').count(),
        1,
        "one line of JSON expected: {}",
        run.stdout
    );
    serde_json::from_str(&run.stdout).expect("stdout is JSON")
}

/// The shared vectors `tests/vectors/paper.json` at the workspace root.
pub fn paper() -> Value {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/vectors/paper.json");
    let text = std::fs::read_to_string(&path).expect("tests/vectors/paper.json exists");
    serde_json::from_str(&text).expect("paper.json is JSON")
}

/// A JSON number.
pub fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// A JSON array of numbers.
pub fn nums(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(num)
        .collect()
}

/// A number as the CLI takes it: full precision, no exponent surprises.
pub fn arg(x: f64) -> String {
    format!("{x:?}")
}

/// Asserts |a − b| ≤ tol.
#[track_caller]
pub fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} vs {b} (tolerance {tol})");
}

/// Writes `text` to a fresh file under the test's temp dir and returns its path.
pub fn temp_file(name: &str, text: &str) -> String {
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&path, text).expect("temp file written");
    path.to_string_lossy().into_owned()
}

/// README.md at the workspace root.
pub fn readme() -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../README.md");
    std::fs::read_to_string(path).expect("README.md at the workspace root")
}
