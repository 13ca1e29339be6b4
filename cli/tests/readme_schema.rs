//! README.md's outlines of each command's JSON (`{"angle_unit","slices":[{"torsion",…}],…}`)
//! name the keys the CLI prints, no more and no fewer, at every level the outline spells out.

mod common;

use serde_json::Value;

/// One level of an outline: its keys, in order, each with the outline of its value when the
/// README spells one out (`"loci":{…}`, `"slices":[{…}]`).
#[derive(Debug)]
struct Outline(Vec<(String, Option<Outline>)>);

/// Parses the outline that starts at the `{` of `text`; returns it and what follows it.
/// Keys are quoted (`"torsion"`) or bare (`design`); `[x,y]` and `[[θ1,θ2,θ3]]` are values
/// without keys.
fn outline(text: &str) -> (Outline, &str) {
    let mut rest = text.strip_prefix('{').expect("an outline opens with {");
    let mut keys = Vec::new();
    loop {
        rest = rest.trim_start_matches(|c: char| c == ',' || c.is_whitespace());
        if let Some(r) = rest.strip_prefix('}') {
            return (Outline(keys), r);
        }
        let (key, r) = match rest.strip_prefix('"') {
            Some(r) => {
                let end = r.find('"').expect("a closed key");
                (&r[..end], &r[end + 1..])
            }
            None => {
                let end = rest
                    .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .expect("a bare key");
                (&rest[..end], &rest[end..])
            }
        };
        assert!(!key.is_empty(), "an empty key before {rest:.40}");
        rest = r.trim_start();
        let mut child = None;
        if let Some(r) = rest.strip_prefix(':') {
            let r = r.trim_start();
            rest = if r.starts_with('{') {
                let (o, r) = outline(r);
                child = Some(o);
                r
            } else {
                // An array: of objects (`[{…}]`, outlined) or of plain values (`[x,y]`).
                let inner = r.strip_prefix('[').expect("a value outline: {…} or […]");
                let (o, r) = if inner.trim_start().starts_with('{') {
                    let (o, r) = outline(inner.trim_start());
                    (Some(o), r)
                } else {
                    (None, skip_brackets(r))
                };
                child = o;
                r.trim_start().strip_prefix(']').unwrap_or(r)
            };
        }
        keys.push((key.to_string(), child));
    }
}

/// What follows the balanced `[…]` at the start of `text`.
fn skip_brackets(text: &str) -> &str {
    let mut depth = 0;
    for (i, c) in text.char_indices() {
        match c {
            '[' => depth += 1,
            ']' => {
                depth -= 1;
                if depth == 0 {
                    // Leave the closing bracket for the caller to strip.
                    return &text[i..];
                }
            }
            _ => {}
        }
    }
    panic!("unbalanced brackets in {text:.40}")
}

/// The outline that follows `prefix` in README.md (its lines joined).
fn readme_outline(prefix: &str) -> Outline {
    let readme = common::readme().replace('\n', " ");
    let at = readme
        .find(prefix)
        .unwrap_or_else(|| panic!("README.md has {prefix:?}"));
    outline(&readme[at + prefix.len()..]).0
}

/// `value` has the outline's keys, and so do its objects at every outlined level (each element
/// of an outlined array). (serde_json's maps are sorted: the keys are compared as sets.)
#[track_caller]
fn follows(value: &Value, o: &Outline, path: &str) {
    let object = value
        .as_object()
        .unwrap_or_else(|| panic!("{path}: an object expected, got {value:.80}"));
    let printed: Vec<&str> = object.keys().map(String::as_str).collect();
    let mut shown: Vec<&str> = o.0.iter().map(|(k, _)| k.as_str()).collect();
    shown.sort_unstable();
    assert_eq!(printed, shown, "{path}: printed keys against README.md's");
    for (key, child) in &o.0 {
        let Some(child) = child else { continue };
        match &object[key] {
            Value::Array(items) => {
                assert!(
                    !items.is_empty(),
                    "{path}.{key}: an example needs an element"
                );
                for (i, item) in items.iter().enumerate() {
                    follows(item, child, &format!("{path}.{key}[{i}]"));
                }
            }
            Value::Null => {}
            v => follows(v, child, &format!("{path}.{key}")),
        }
    }
}

#[test]
fn outlines_parse_quoted_bare_and_nested_keys() {
    let (o, rest) = outline(r#"{"a","b":[{"c", d}],"e":[x,y],"f":{"g"},"h":[[1,2]]} tail"#);
    assert_eq!(rest, " tail");
    let keys: Vec<&str> = o.0.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(keys, ["a", "b", "e", "f", "h"]);
    let b = o.0[1].1.as_ref().unwrap();
    assert_eq!(
        b.0.iter().map(|(k, _)| k.as_str()).collect::<Vec<_>>(),
        ["c", "d"]
    );
    assert!(o.0[2].1.is_none() && o.0[3].1.is_some() && o.0[4].1.is_none());
    // A nested key missing or extra is found.
    let good = r#"{"a":1,"b":[{"d":1,"c":2}],"e":[],"f":{"g":0},"h":[]}"#;
    follows(&serde_json::from_str(good).unwrap(), &o, "good");
    for bad in [
        good.replace(r#""c":2"#, r#""x":2"#),
        good.replace(r#""g":0"#, r#""g":0,"i":1"#),
    ] {
        let v: Value = serde_json::from_str(&bad).unwrap();
        let caught = std::panic::catch_unwind(|| follows(&v, &o, "v"));
        assert!(caught.is_err(), "{bad}");
    }
}

#[test]
fn readme_json_outlines_are_what_the_cli_prints() {
    let coarse = ["--rays", "12", "--torsion-step-deg", "15"];
    let with = |head: &[&str]| -> Vec<String> {
        head.iter().chain(&coarse).map(|s| s.to_string()).collect()
    };
    let run = |args: Vec<String>| {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        common::json(&refs)
    };
    follows(
        &run(with(&["workspace"])),
        &readme_outline("JSON of `workspace`: `"),
        "workspace",
    );
    let map = common::json(&["map", "--resolution", "41"]);
    follows(
        &map["loci"],
        &readme_outline("singularity loci: `\"loci\":"),
        "map.loci",
    );
    follows(
        &common::json(&["swim", "--duration", "0.1", "--rate", "20"]),
        &readme_outline("JSON: `"),
        "swim",
    );
    follows(
        &run(with(&["compare"])),
        &readme_outline("JSON of `compare`: `"),
        "compare",
    );
    follows(
        &run(with(&[
            "sweep", "--param", "a", "--from", "0.6", "--to", "0.8", "--steps", "2",
        ])),
        &readme_outline("`sweep`: `"),
        "sweep",
    );
    follows(
        &run(with(&[
            "optimize",
            "--bound",
            "crankLength:0.6:0.8",
            "--goal",
            "volume",
            "--max-evaluations",
            "12",
        ])),
        &readme_outline("`optimize`: `"),
        "optimize",
    );
}
