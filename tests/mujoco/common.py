"""Shared helpers of the MuJoCo tests (issue 15): run our CLI, load the exported models, settle
and swim them, and compare orientations.

Environment: VERTEBRA_BIN (the built CLI) and MJCF_DIR (where scripts/test-mujoco.sh exported
the models); both have defaults for a run from the repository root.
"""

import json
import math
import os
import subprocess
import sys

import mujoco
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("VERTEBRA_BIN", os.path.join(ROOT, "target", "debug", "vertebra"))
MJCF_DIR = os.environ.get("MJCF_DIR", "")
PRESETS = ["parallel-actuators", "parallel-axes", "orthogonal-axes"]


def report(text):
    """A measured number, for the issue note (stderr, so unittest's summary stays last)."""
    print(f"[mujoco] {text}", file=sys.stderr, flush=True)


def cli(*args):
    """Runs our CLI and returns its stdout."""
    return subprocess.run([BIN, *args], check=True, capture_output=True, text=True).stdout


def cli_json(*args):
    return json.loads(cli(*args))


def model_xml(name, *args):
    """The exported model `name` from MJCF_DIR, else exported now with `args`."""
    if MJCF_DIR:
        path = os.path.join(MJCF_DIR, f"{name}.xml")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                return f.read()
    return cli("export", "--format", "mjcf", *args)


def read_csv(text):
    """(header, rows) of a CSV with leading `#` lines; empty cells are NaN."""
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    header = lines[0].split(",")
    rows = [[float(x) if x else math.nan for x in line.split(",")] for line in lines[1:]]
    return header, np.array(rows)


def rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def ry(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def ypr(yaw, pitch, roll):
    """Our fixed_from_mobile: Rz(yaw) Ry(pitch) Rx(roll)."""
    return rz(yaw) @ ry(pitch) @ rx(roll)


def angle_between(a, b):
    """The rotation angle of aᵀb, accurate near zero (atan2 of the skew part and the trace)."""
    e = a.T @ b
    w = np.array([e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1]])
    return math.atan2(np.linalg.norm(w) / 2, (np.trace(e) - 1) / 2)


def wrap_near(theta, reference):
    """theta moved by whole turns to lie within π of reference (a hinge's qpos is not periodic)."""
    return reference + (theta - reference + math.pi) % (2 * math.pi) - math.pi


def settle(model, data, tolerance=1e-11, chunk=250, max_chunks=60):
    """Steps until every joint speed is below `tolerance` (at least 4 chunks); returns steps."""
    for n in range(1, max_chunks + 1):
        mujoco.mj_step(model, data, nstep=chunk)
        if n >= 4 and np.abs(data.qvel).max() < tolerance:
            return n * chunk
    return max_chunks * chunk
