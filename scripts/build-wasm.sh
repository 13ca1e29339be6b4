#!/usr/bin/env bash
# Builds the wasm package twice: binding/pkg-web (--target web, for the page) and binding/pkg-node
# (--target nodejs, for node tests and benchmarks), optimised here by binaryen's wasm-opt -O3 from
# npm (web/node_modules/.bin/wasm-opt, called by its path; never Debian's wasm-opt 108, whose
# output traps at load with "WebAssembly.Table.set(): Argument 1 is invalid for table").
# wasm-pack itself runs no wasm-opt (binding/Cargo.toml: `wasm-opt = false`), so it never
# downloads binaryen and `wasm-pack build binding` alone works offline (unoptimised).
# Each package's vertebra.js is then the brand-checked entry (scripts/wasm-entry.mjs over the
# generated glue, moved to vertebra_glue.js; vertebra.d.ts is unchanged).
# Fails if the optimised wasm exceeds 224 KB gzipped (200 KB before the explorations of
# crate/src/wasm/explore.rs, about 35 KB); prints its size.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[build-wasm] %s\n' "$*" >&2; }

wasm_opt="$PWD/web/node_modules/.bin/wasm-opt"
if [ ! -x "$wasm_opt" ]; then
  log "web/node_modules/.bin/wasm-opt missing: run scripts/setup.sh first"
  exit 1
fi
opt_version=$("$wasm_opt" --version | grep -oE '[0-9]+' | head -1)
if [ "$opt_version" -lt 116 ]; then
  log "web/node_modules/.bin/wasm-opt $opt_version is too old (need binaryen >= 116)"
  exit 1
fi

for target in web nodejs; do
  out=pkg-${target%js}
  log "wasm-pack build --target $target -> binding/$out"
  wasm-pack --log-level warn build binding --release --target "$target" --out-dir "$out" \
    --out-name vertebra
  wasm="binding/$out/vertebra_bg.wasm"
  if [ ! -f "$wasm" ]; then
    log "wasm-pack produced no $wasm"
    exit 1
  fi
  log "wasm-opt -O3 $wasm (binaryen $opt_version from npm)"
  "$wasm_opt" -O3 "$wasm" -o "$wasm.opt"
  mv "$wasm.opt" "$wasm"
  node scripts/wasm-entry.mjs "binding/$out" "$target"
done

limit=$((224 * 1024))
raw=$(stat -c %s binding/pkg-web/vertebra_bg.wasm)
gz=$(gzip -9 -c binding/pkg-web/vertebra_bg.wasm | wc -c)
log "vertebra_bg.wasm: $raw bytes, $gz bytes gzipped (limit $limit)"
if [ "$gz" -gt "$limit" ]; then
  log "the wasm is over 224 KB gzipped"
  exit 1
fi
