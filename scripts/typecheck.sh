#!/usr/bin/env bash
# The page's JS (web/src, `// @ts-check` + JSDoc) type-checked by tsc against the wasm package's
# generated vertebra.d.ts, so a Rust type change that breaks the page fails the tests. Needs the
# package built first (scripts/build-wasm.sh; scripts/test.sh runs this after test-wasm.sh).
# web/tsconfig.json checks the page (DOM globals), web/tsconfig.worker.json the workspace worker
# and what it imports (a worker's globals); the package's path is the one `paths` entry there.
# tests/types checks the node package's d.ts itself under --strict, as a TypeScript user would.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[typecheck] %s\n' "$*" >&2; }

if [ ! -x web/node_modules/.bin/tsc ]; then
  log "web/node_modules/.bin/tsc missing: run scripts/setup.sh first"
  exit 1
fi
dts=$(node -e 'const c = require("fs").readFileSync("web/tsconfig.json", "utf8");
  console.log(/"vertebra-wasm":\s*\["([^"]+)"\]/.exec(c)[1])')
if [ ! -f "web/$dts" ]; then
  log "web/$dts missing: run scripts/build-wasm.sh first"
  exit 1
fi
log "tsc -p web/tsconfig.json"
web/node_modules/.bin/tsc -p web/tsconfig.json
log "tsc -p web/tsconfig.worker.json"
web/node_modules/.bin/tsc -p web/tsconfig.worker.json
log "tsc -p tests/types/tsconfig.json (a strict TypeScript user of the node package)"
web/node_modules/.bin/tsc -p tests/types/tsconfig.json
log "the page's JS and a strict TypeScript user match vertebra.d.ts"
