//! The core computes the same bits natively and in wasm (docs/design.md, "Same numbers native
//! and in wasm"): no source file outside `crate/src/math.rs` calls std's transcendental
//! functions (`f64::sin`, `cos`, `atan2`, …) or nalgebra's constructors that call them
//! (`from_axis_angle`, `from_euler_angles`, …), whose last bits differ between the platform's C
//! library and wasm's. Read from the sources, comments and doc examples left out (the examples
//! are the user's code). The numbers themselves are compared native against wasm by
//! tests/node/same-bits.test.mjs. Native only: it reads the source files.
#![cfg(not(target_arch = "wasm32"))]

use std::fs;
use std::path::{Path, PathBuf};

const STD_TRANSCENDENTALS: [&str; 22] = [
    ".sin(",
    ".cos(",
    ".tan(",
    ".asin(",
    ".acos(",
    ".atan(",
    ".atan2(",
    ".sin_cos(",
    ".hypot(",
    ".exp(",
    ".exp2(",
    ".exp_m1(",
    ".ln(",
    ".ln_1p(",
    ".log(",
    ".log2(",
    ".log10(",
    ".powf(",
    ".cbrt(",
    ".sinh(",
    ".cosh(",
    ".tanh(",
];
const NALGEBRA_TRIG: [&str; 6] = [
    "from_axis_angle",
    "from_euler_angles",
    "from_scaled_axis",
    "euler_angles(",
    ".angle()",
    "slerp(",
];

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_platform_transcendental_outside_math() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    files(&src, &mut paths);
    assert!(paths.len() > 30, "{} source files", paths.len());
    let mut found = Vec::new();
    for p in &paths {
        let rel = p.strip_prefix(&src).unwrap().display().to_string();
        if rel == "math.rs" {
            continue;
        }
        for (n, line) in fs::read_to_string(p).unwrap().lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            for pat in STD_TRANSCENDENTALS.iter().chain(&NALGEBRA_TRIG) {
                if code.contains(pat) {
                    found.push(format!("{rel}:{}: {pat} in `{}`", n + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "use crate::math instead:\n{}",
        found.join("\n")
    );
}
