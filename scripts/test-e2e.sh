#!/usr/bin/env bash
# Browser tests: builds the wasm and the page, serves web/dist on a free localhost port, runs the
# Playwright tests (tests/e2e/*.test.mjs, Debian's /usr/bin/chromium), stops the server.
# SKIP_BUILD=1 reuses an existing build.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${SKIP_BUILD:-0}" != 1 ]; then
  scripts/build-wasm.sh
  (cd web && node_modules/.bin/vite build --logLevel warn)
fi
url_file=$(mktemp)
node tests/e2e/server.mjs web/dist 0 >"$url_file" &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$url_file"' EXIT
for _ in $(seq 50); do [ -s "$url_file" ] && break; sleep 0.1; done
BASE_URL=$(cat "$url_file")
echo "[test-e2e] serving web/dist at $BASE_URL" >&2
# The page's pure modules (URL state schema, palette, export records) first: no browser needed.
node --test tests/web/
BASE_URL="$BASE_URL" node --test --test-concurrency=1 tests/e2e/
