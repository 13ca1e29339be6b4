#!/usr/bin/env bash
# Installs what building and testing vertebra needs, skipping what is already present at the right
# version (see shared TOOLCHAIN.md: everything comes from crates.io, npm or Debian, never GitHub).
# Safe to run again: a second run costs seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

WASM_BINDGEN_VERSION=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/[^0-9.]/, ""); print; exit}' Cargo.lock)
WASM_PACK_VERSION=0.14
log() { printf '[setup] %s\n' "$*" >&2; }

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

if ! command -v wasm-pack >/dev/null || ! wasm-pack --version 2>/dev/null | grep -q "wasm-pack"; then
  log "installing wasm-pack from crates.io (~5 min)"
  cargo install wasm-pack
fi

if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $WASM_BINDGEN_VERSION"; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION (~6 min; must match Cargo.lock)"
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

if ! command -v chromium >/dev/null; then
  log "installing Debian's chromium (~1.5 min)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq chromium chromium-driver >/dev/null
fi

if [ ! -x web/node_modules/.bin/wasm-opt ] || [ ! -d web/node_modules/three ]; then
  log "installing npm packages (binaryen's wasm-opt, three, vite, playwright-core, ...)"
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi
log "toolchain ready"
