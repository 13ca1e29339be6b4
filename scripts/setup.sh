#!/usr/bin/env bash
# Installs what building and testing vertebra needs, skipping what is already present at the right
# version: everything comes from crates.io, npm, PyPI or Debian, never from GitHub downloads.
# Safe to run again: a second run costs seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/[^0-9.]/, ""); print; exit}' Cargo.lock)
WASM_PACK_MIN=0.14.0
log() { printf '[setup] %s\n' "$*" >&2; }
# true when version $1 >= version $2
version_ge() { [ "$(printf '%s\n%s\n' "$2" "$1" | sort -V | head -n1)" = "$2" ]; }

for component in rustfmt clippy; do
  if ! rustup component list --installed | grep -q "^$component"; then
    log "adding the $component component"
    rustup component add "$component"
  fi
done

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

WASM_PACK_HAVE=$(wasm-pack --version 2>/dev/null | awk '{print $2}' || true)
if [ -z "$WASM_PACK_HAVE" ] || ! version_ge "$WASM_PACK_HAVE" "$WASM_PACK_MIN"; then
  log "installing wasm-pack from crates.io (~5 min; have '${WASM_PACK_HAVE:-none}', need >= $WASM_PACK_MIN)"
  cargo install wasm-pack
fi

if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $WASM_BINDGEN_VERSION"; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (~6 min; must match Cargo.lock)"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
  log "installing Debian's chromium (~1.5 min)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver >/dev/null
fi

# npm ci again when a pinned tool is missing or web/package-lock.json changed since the install.
npm_stale=false
for bin in wasm-opt biome vite tsc; do
  [ -x "web/node_modules/.bin/$bin" ] || npm_stale=true
done
for dir in three lil-gui playwright-core @types/three; do
  [ -d "web/node_modules/$dir" ] || npm_stale=true
done
if [ ! -f web/node_modules/.package-lock.json ] ||
  [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  npm_stale=true
fi
if [ "$npm_stale" = true ]; then
  log "installing npm packages (binaryen's wasm-opt, biome, three, vite, playwright-core, ...)"
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi
# Python and MuJoCo for tests/mujoco (scripts/test-mujoco.sh), in a virtual environment under
# the ignored .venv, pinned (mujoco 4.0.1 ships the engine in its wheel; numpy is its one
# numerical dependency).
MUJOCO_VERSION=4.0.1
if ! .venv/bin/python -c "import mujoco, sys; sys.exit(mujoco.__version__ != '$MUJOCO_VERSION')" 2>/dev/null; then
  log "installing mujoco $MUJOCO_VERSION in .venv (~10 s)"
  python3 -m venv .venv
  .venv/bin/pip install --quiet --disable-pip-version-check "mujoco==$MUJOCO_VERSION" "numpy==2.4.6"
fi
log "toolchain ready"
