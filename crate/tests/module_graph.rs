//! Checks read from the core's sources (native only: they read the source files).
//!
//! - The core's modules import one another without a cycle: every `crate::module` (or
//!   `crate::Item`, resolved through the root's re-exports) a module's code names is an edge,
//!   and the graph of the top-level modules has a topological order.
//! - The core computes the same bits natively and in wasm (docs/design.md, "Same numbers native
//!   and in wasm"): no file outside `math.rs` calls std's transcendental functions (`f64::sin`,
//!   `cos`, `atan2`, …) or nalgebra's constructors that call them (`from_axis_angle`, …), whose
//!   last bits differ between the platform's C library and wasm's. The numbers themselves are
//!   compared native against wasm by tests/node/same-bits.test.mjs.
#![cfg(not(target_arch = "wasm32"))]

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file under `dir`.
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

/// The code of a file without its comments (line comments and doc comments: examples in docs
/// are the user's view, not an import).
fn code(text: &str) -> String {
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// Identifiers following `crate::` in `code`, and after `use crate::{` the first segment of
/// each group member.
fn crate_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for member in group[..end].split(',') {
                let name: String = member
                    .trim()
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                out.push(name);
            }
        } else {
            out.push(
                rest.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect(),
            );
        }
    }
    out
}

/// Root re-exports: item name → the module that defines it (`pub use design::{Design, …}`).
fn root_items(lib: &str) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let lib = code(lib);
    for stmt in lib.split(';') {
        let Some(rest) = stmt.trim().strip_prefix("pub use ") else {
            continue;
        };
        let (module, items) = rest.split_once("::").unwrap();
        for item in items
            .trim_matches(|c: char| c == '{' || c == '}' || c.is_whitespace())
            .split(',')
        {
            let item = item.trim();
            if !item.is_empty() {
                out.insert(item.to_string(), module.trim().to_string());
            }
        }
    }
    out
}

#[test]
fn the_core_modules_have_no_cycle() {
    let root = src();
    let lib = fs::read_to_string(root.join("lib.rs")).unwrap();
    let items = root_items(&lib);
    assert_eq!(
        items.get("Constraint").map(String::as_str),
        Some("violations")
    );
    let mut all = Vec::new();
    files(&root, &mut all);
    // Module → modules it names. The binding (wasm) is a leaf over everything, and lib.rs only
    // declares and re-exports.
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for path in &all {
        let rel = path.strip_prefix(&root).unwrap();
        let first = rel.iter().next().unwrap().to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "wasm" {
            continue;
        }
        let text = fs::read_to_string(path).unwrap();
        let targets = edges.entry(module.clone()).or_default();
        for name in crate_paths(&code(&text)) {
            let target = items.get(&name).cloned().unwrap_or(name);
            if target != module && !target.is_empty() {
                targets.insert(target);
            }
        }
    }
    for module in [
        "leg",
        "design",
        "preset",
        "constraints",
        "jacobian",
        "error",
        "budget",
    ] {
        assert!(edges.contains_key(module), "{module} not read");
    }
    assert!(edges["preset"].contains("leg") && !edges["preset"].contains("design"));
    // Kahn's algorithm: whatever cannot be ordered lies on a cycle.
    let mut left = edges.clone();
    loop {
        let ready: Vec<String> = left
            .iter()
            .filter(|(_, to)| to.iter().all(|t| !left.contains_key(t)))
            .map(|(m, _)| m.clone())
            .collect();
        if ready.is_empty() {
            break;
        }
        for m in ready {
            left.remove(&m);
        }
    }
    // Then drop what only leads into a cycle, to name the cycle's modules alone.
    loop {
        let pointed: BTreeSet<String> = left.values().flatten().cloned().collect();
        let before = left.len();
        left.retain(|m, _| pointed.contains(m));
        if left.len() == before {
            break;
        }
    }
    assert!(left.is_empty(), "modules on a cycle: {left:?}");
}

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

/// Whether `line` names std's `f64::name` (or `f32::name`) as a path: followed by anything but
/// another identifier character (`f64::sin` is not `f64::sinh`).
fn std_path_call(line: &str, name: &str) -> bool {
    ["f64::", "f32::"].iter().any(|ty| {
        let pat = format!("{ty}{name}");
        line.match_indices(&pat).any(|(i, _)| {
            !line[i + pat.len()..].starts_with(|c: char| c.is_alphanumeric() || c == '_')
        })
    })
}

#[test]
fn std_path_calls_are_recognised() {
    assert!(std_path_call(
        "let sc = theta.map(f64::sin_cos);",
        "sin_cos"
    ));
    assert!(std_path_call("f64::sin(x)", "sin"));
    assert!(!std_path_call("f64::sinh(x)", "sin"));
    assert!(!std_path_call("use std::f64::consts::PI;", "cos"));
    assert!(!std_path_call("math::sincos(x)", "sin_cos"));
}

#[test]
fn no_platform_transcendental_outside_math() {
    let src = src();
    let mut paths = Vec::new();
    files(&src, &mut paths);
    assert!(paths.len() > 30, "{} source files", paths.len());
    let mut found = Vec::new();
    for p in &paths {
        let rel = p.strip_prefix(&src).unwrap().display().to_string();
        if rel == "math.rs" {
            continue;
        }
        for (n, line) in code(&fs::read_to_string(p).unwrap()).lines().enumerate() {
            for pat in STD_TRANSCENDENTALS.iter().chain(&NALGEBRA_TRIG) {
                if line.contains(pat) {
                    found.push(format!("{rel}:{}: {pat} in `{}`", n + 1, line.trim()));
                }
            }
            // The same functions named as paths (`theta.map(f64::sin_cos)`, `f64::sin(x)`).
            for name in STD_TRANSCENDENTALS.map(|m| &m[1..m.len() - 1]) {
                if std_path_call(line, name) {
                    found.push(format!("{rel}:{}: f64::{name} in `{}`", n + 1, line.trim()));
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
