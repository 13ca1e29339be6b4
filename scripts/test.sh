#!/usr/bin/env bash
# THE command that runs every test of vertebra, from a clean clone:
#   toolchain (scripts/setup.sh, skips what is present) → rustfmt → Biome (web/, tests/) →
#   clippy (native, then the core on wasm32) → rustdoc → cargo test (unit, integration, doc) →
#   the MuJoCo checks of the MJCF export (scripts/test-mujoco.sh) → the wasm tests
#   (scripts/test-wasm.sh) → tsc on the page's JS against the wasm .d.ts (scripts/typecheck.sh) →
#   the browser tests (scripts/test-e2e.sh).
# Fails fast: the first failing step stops the run with its status.
set -euo pipefail
cd "$(dirname "$0")/.."

export CARGO_TERM_COLOR="${CARGO_TERM_COLOR:-never}"
START=$SECONDS
STEPS=()

section() {
  printf '\n==== %s ====\n' "$*"
  STEP_NAME="$*"
  STEP_START=$SECONDS
}

done_step() {
  STEPS+=("$(printf '%-52s %4ss' "$STEP_NAME" $((SECONDS - STEP_START)))")
}

section "setup: toolchain (scripts/setup.sh)"
scripts/setup.sh
done_step

section "rustfmt: cargo fmt --all --check"
cargo fmt --all --check
done_step

section "biome: format and lint of web/ and tests/"
web/node_modules/.bin/biome check web tests biome.json
done_step

section "clippy: workspace, all targets, native"
cargo clippy --workspace --all-targets -- -D warnings
done_step

section "clippy: core library and the binding (all targets) on wasm32-unknown-unknown"
cargo clippy -p vertebra --target wasm32-unknown-unknown --lib -- -D warnings
cargo clippy -p vertebra-wasm --target wasm32-unknown-unknown --all-targets -- -D warnings
done_step

section "rustdoc: cargo doc --workspace --no-deps, warnings denied"
RUSTDOCFLAGS=-Dwarnings cargo doc --workspace --no-deps
done_step

section "cargo test --workspace (unit, integration and doc tests)"
cargo test --workspace
done_step

for hook in test-mujoco test-wasm typecheck test-e2e; do
  if [ -f "scripts/$hook.sh" ]; then
    section "$hook: scripts/$hook.sh"
    bash "scripts/$hook.sh"
    done_step
  else
    printf '\n==== %s: skipped, scripts/%s.sh does not exist ====\n' "$hook" "$hook"
  fi
done

printf '\n==== summary ====\n'
printf '%s\n' "${STEPS[@]}"
printf 'all checks passed in %ss\n' $((SECONDS - START))
