#!/usr/bin/env bash
# The wasm test suite: build both packages (scripts/build-wasm.sh, with the size check), run the
# Rust tests inside wasm under node (`wasm-pack test --node crate`: the shared vectors and the core
# tests aliased to wasm_bindgen_test; `wasm-pack test --node binding`: the binding's own tests),
# then the node suite that imports binding/pkg-node as a user would (`node --test tests/node`). The throwing-argument fuzz
# runs a bounded slice (10⁴ calls); VERTEBRA_FUZZ_THROWING=1000000 runs the full issue-12 count.
# Tools missing? run scripts/setup.sh first (it installs only what is absent).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
export PATH="$PWD/web/node_modules/.bin:$PATH"

log() { printf '[test-wasm] %s\n' "$*" >&2; }

scripts/build-wasm.sh
log "wasm-pack test --node crate (the core's suites inside wasm)"
wasm-pack --log-level warn test --node crate
log "wasm-pack test --node binding (the binding's own suites)"
wasm-pack --log-level warn test --node binding
log "node --test tests/node"
node --test tests/node/
log "wasm tests passed"
