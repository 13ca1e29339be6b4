#!/usr/bin/env bash
# Builds the wasm package and the page, then serves web/dist on http://127.0.0.1:${PORT:-8080}/.
# Usage: scripts/serve.sh            (Ctrl-C stops it)
# On a fresh machine it first installs the toolchain (scripts/setup.sh: seconds when present).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build-wasm.sh
(cd web && node_modules/.bin/vite build --logLevel warn)
echo "[serve] the page is at http://127.0.0.1:${PORT:-8080}/" >&2
exec node tests/e2e/server.mjs web/dist "${PORT:-8080}"
