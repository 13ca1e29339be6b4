//! README.md's comparison table of the three presets is `vertebra compare` rounded: each row
//! is formatted again from the JSON the CLI prints and must equal the README's row.

mod common;

use serde_json::Value;

/// Degrees with one decimal and a true minus sign.
fn deg1(rad: f64) -> String {
    format!("{:.1}°", rad.to_degrees()).replace('-', "−")
}

fn range(v: &Value) -> String {
    format!("[{}, {}]", deg1(num(&v[0])), deg1(num(&v[1])))
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("a number, got {v}"))
}

/// "cone_b1/b2 20 % each" for a mirrored pair of equal (rounded) shares, else the two
/// largest shares.
fn bounded_most_by(shares: &Value) -> String {
    let top: Vec<(String, i64)> = shares
        .as_array()
        .unwrap()
        .iter()
        .take(2)
        .map(|s| {
            (
                s["constraint"].as_str().unwrap().to_string(),
                (100.0 * num(&s["share"])).round() as i64,
            )
        })
        .collect();
    let [(a, sa), (b, sb)] = &top[..] else {
        return top.iter().map(|(c, s)| format!("{c} {s} %")).collect();
    };
    let mirrored = a.len() == b.len()
        && a[..a.len() - 1] == b[..b.len() - 1]
        && a.ends_with('1')
        && b.ends_with('2');
    if mirrored && sa == sb {
        format!("{a}/{} {sa} % each", &b[b.len() - 2..])
    } else {
        format!("{a} {sa} %, {b} {sb} %")
    }
}

fn row(r: &Value) -> String {
    let t = &r["torsion_range"];
    let (lo, hi) = (num(&t[0]).to_degrees(), num(&t[1]).to_degrees());
    let torsion = if lo.round() == -hi.round() {
        format!("±{}°", hi.round())
    } else {
        format!("{}° to {}°", lo.round(), hi.round()).replace('-', "−")
    };
    let j = &r["joint_ranges_from_home"];
    format!(
        "| {} | {torsion} | {} | {:.5} | {} | {} | {} | {:.3} | {:.3} | {:.3} | {} | {:.3} ({}) |",
        r["name"].as_str().unwrap(),
        num(&r["volume_deg3"]).round(),
        num(&r["so3_fraction"]),
        range(&j[0]),
        range(&j[1]),
        range(&j[2]),
        num(&r["mean_dexterity"]),
        num(&r["min_dexterity"]),
        num(&r["min_abs_det_a"]),
        bounded_most_by(&r["bound_by"]),
        num(&r["envelope"]["scale"]),
        r["envelope"]["binding"].as_str().unwrap(),
    )
}

#[test]
fn readme_comparison_table_is_what_compare_prints() {
    let run = common::vertebra(&["compare"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: Value = serde_json::from_str(&run.stdout).unwrap();
    let rows: Vec<String> = json["rows"].as_array().unwrap().iter().map(row).collect();
    assert_eq!(rows.len(), 3);
    let readme = common::readme();
    let shown: Vec<&str> = readme
        .lines()
        .skip_while(|l| !l.starts_with("With the default limits and resolution"))
        .filter(|l| {
            rows.iter()
                .any(|r| r.split(" | ").next() == l.split(" | ").next())
        })
        .take(3)
        .collect();
    assert_eq!(shown.len(), 3, "the README table has a row per preset");
    for (want, got) in shown.iter().zip(&rows) {
        assert_eq!(
            *want, got,
            "README.md's comparison table against `vertebra compare`"
        );
    }
}
