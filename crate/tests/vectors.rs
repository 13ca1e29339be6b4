//! Native (and, under `wasm-pack test --node`, wasm) results equal the shared vectors in
//! `tests/vectors/poses.json` to 1e-12.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;

#[test]
fn results_equal_the_shared_vectors() {
    let want: serde_json::Value =
        serde_json::from_str(include_str!("../../tests/vectors/poses.json")).unwrap();
    let got = common::vectors::cases();
    common::vectors::assert_close(&got, &want, 1e-12, "poses");
}
