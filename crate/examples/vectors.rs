//! Writes the shared numeric vectors `tests/vectors/poses.json`: native results at fixed poses of
//! every preset, which the native, wasm and browser tests compare against to 1e-12.
//!
//! `cargo run -p vertebra --example vectors > tests/vectors/poses.json`

fn main() {
    let all = vertebra_vectors::cases();
    // One case per line: diffable and a quarter of the pretty-printed size.
    println!("{{");
    println!("  \"about\": {},", all["about"]);
    println!("  \"limits\": {},", all["limits"]);
    println!("  \"cases\": [");
    let cases = all["cases"].as_array().expect("cases");
    for (i, case) in cases.iter().enumerate() {
        let comma = if i + 1 < cases.len() { "," } else { "" };
        println!("    {case}{comma}");
    }
    println!("  ]");
    println!("}}");
}

#[path = "../tests/common/vectors.rs"]
#[allow(dead_code)]
mod vertebra_vectors;
