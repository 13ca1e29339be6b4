#!/usr/bin/env bash
# Builds the wasm package twice: crate/pkg-web (--target web, for the page) and crate/pkg-node
# (--target nodejs, for node tests and benchmarks), optimised by binaryen's wasm-opt from npm
# (web/node_modules/.bin; never Debian's wasm-opt 108, whose output traps at load with "WebAssembly.Table.set(): Argument 1 is invalid for table").
# Each package's vertebra.js is then the brand-checked entry (scripts/wasm-entry.mjs over the
# generated glue, moved to vertebra_glue.js; vertebra.d.ts is unchanged).
# Fails if the optimised wasm exceeds 224 KB gzipped (200 KB before the explorations of
# crate/src/wasm/explore.rs, about 35 KB); prints its size.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[build-wasm] %s\n' "$*" >&2; }

if [ ! -x web/node_modules/.bin/wasm-opt ]; then
  log "web/node_modules/.bin/wasm-opt missing: run scripts/setup.sh first"
  exit 1
fi
export PATH="$PWD/web/node_modules/.bin:$PATH"
opt_version=$(wasm-opt --version | grep -oE '[0-9]+' | head -1)
if [ "$opt_version" -lt 116 ]; then
  log "wasm-opt $opt_version on PATH is too old (need binaryen >= 116)"
  exit 1
fi

for target in web nodejs; do
  out=pkg-${target%js}
  log "wasm-pack build --target $target -> crate/$out"
  wasm-pack --log-level warn build crate --release --target "$target" --out-dir "$out" \
    --out-name vertebra
  if [ ! -f "crate/$out/vertebra_bg.wasm" ]; then
    log "wasm-pack produced no crate/$out/vertebra_bg.wasm"
    exit 1
  fi
  node scripts/wasm-entry.mjs "crate/$out" "$target"
done

limit=$((224 * 1024))
raw=$(stat -c %s crate/pkg-web/vertebra_bg.wasm)
gz=$(gzip -9 -c crate/pkg-web/vertebra_bg.wasm | wc -c)
log "vertebra_bg.wasm: $raw bytes, $gz bytes gzipped (limit $limit)"
if [ "$gz" -gt "$limit" ]; then
  log "the wasm is over 224 KB gzipped"
  exit 1
fi
