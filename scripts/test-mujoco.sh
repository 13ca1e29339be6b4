#!/usr/bin/env bash
# MuJoCo checks of the MJCF export (issue 15): builds the CLI, exports the three presets' vertebra
# and the eel into a temporary directory, and runs the Python tests of tests/mujoco (plain
# unittest) with the virtual environment that scripts/setup.sh makes in .venv (pinned mujoco).
# The last line is unittest's summary (`OK` or `FAILED (...)`). About a minute on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}"
PYTHON=.venv/bin/python
if [ ! -x "$PYTHON" ] || ! "$PYTHON" -c 'import mujoco' 2>/dev/null; then
  echo "[test-mujoco] $PYTHON with mujoco is missing: run scripts/setup.sh" >&2
  exit 1
fi
log() { printf '[test-mujoco] %s\n' "$*" >&2; }

cargo build -q -p vertebra-cli
export VERTEBRA_BIN="$CARGO_TARGET_DIR/debug/vertebra"
MJCF_DIR=$(mktemp -d)
export MJCF_DIR
trap 'rm -rf "$MJCF_DIR"' EXIT
for design in parallel-actuators parallel-axes orthogonal-axes; do
  "$VERTEBRA_BIN" export --format mjcf --design "$design" >"$MJCF_DIR/$design.xml"
done
"$VERTEBRA_BIN" export --format mjcf --eel >"$MJCF_DIR/eel.xml"
log "models exported to $MJCF_DIR; mujoco $("$PYTHON" -c 'import mujoco; print(mujoco.__version__)')"
cd tests/mujoco
"../../$PYTHON" -m unittest -v test_vertebra test_eel
