// @ts-check
// The swimming eel (issue 6): the core's `swim` and the validated `Eel`'s frames, the gait in
// degrees (gaitToUi / gaitFromUi in wasm.js). Frames come through the flat path
// (`Eel.frameInto`, 47 numbers per vertebra, FlatLayouts.eelVertebra) into buffers reused
// frame after frame: no serde object and no new array per animation frame.

import {
  DEG,
  degOrNull,
  float64Deg,
  gaitFromUi,
  gaitToUi,
  listDeg,
  rangesDeg,
  wasm,
} from "./wasm.js";

/** @typedef {import("./poses.js").Kinematics} Kinematics */
/** @typedef {import("./wasm.js").GaitUi} GaitUi */
/** @typedef {import("vertebra-wasm").FeasibilityReport} FeasibilityReport */
/** @typedef {import("vertebra-wasm").EnvelopeFailure} EnvelopeFailure */
/** @typedef {import("vertebra-wasm").Limits} Limits */

/** Numbers per vertebra of Eel.frameInto (FlatLayouts.eelVertebra). */
const STRIDE = 47;

/**
 * One instant of the eel (Swimmer.frame): per-vertebra series laid out as the core's
 * `SwimFrame` (3, 9 or 6 numbers per vertebra), angles in degrees.
 * @typedef {{
 *   n: number,
 *   t: number,
 *   bendsDeg: Float64Array,
 *   positions: Float64Array,
 *   rotations: Float64Array,
 *   valid: Uint8Array,
 *   violations: Uint16Array,
 *   thetaDeg: Float64Array,
 *   tiltTorsionDeg: Float64Array,
 *   knees: Float64Array,
 *   tips: Float64Array,
 *   fixedFromMobile: Float64Array,
 *   headLength: number,
 *   tailLength: number,
 *   spacing: number,
 * }} EelFrame
 */

/** @param {number} n vertebrae @param {import("vertebra-wasm").Body} body @returns {EelFrame} */
function emptyFrame(n, body) {
  return {
    n,
    t: 0,
    bendsDeg: new Float64Array(3 * n),
    positions: new Float64Array(3 * n),
    rotations: new Float64Array(9 * n),
    valid: new Uint8Array(n),
    violations: new Uint16Array(n),
    thetaDeg: new Float64Array(3 * n),
    tiltTorsionDeg: new Float64Array(3 * n),
    knees: new Float64Array(6 * n),
    tips: new Float64Array(6 * n),
    fixedFromMobile: new Float64Array(9 * n),
    headLength: body.headLength,
    tailLength: body.tailLength,
    spacing: body.spacing,
  };
}

/**
 * Copies `count` numbers per vertebra from offset `at` of each flat row into `to`, divided by
 * `scale` (radians to degrees for angles; NaN stays NaN).
 * @param {Float64Array} from @param {number} n @param {number} at @param {number} count
 * @param {Float64Array} to @param {number} [scale]
 */
function gather(from, n, at, count, to, scale = 1) {
  for (let k = 0; k < n; k++) {
    const o = k * STRIDE + at;
    for (let j = 0; j < count; j++) to[k * count + j] = from[o + j] / scale;
  }
}

/** @param {EnvelopeFailure | null | undefined} f */
const failureToUi = (f) => f && { bend: listDeg(f.bend), violations: Array.from(f.violations) };

/**
 * The core's feasibility report with every angle in degrees.
 * @param {FeasibilityReport} r
 */
function swimReportToUi(r) {
  const e = r.paperEnvelope;
  return {
    feasible: r.feasible,
    vertebrae: r.vertebrae.map((v) => ({
      ...v,
      worstDistance: degOrNull(v.worstDistance),
      jointRanges: rangesDeg(v.jointRanges),
    })),
    maxTailAmplitude: degOrNull(r.maxTailAmplitude),
    paperEnvelope: {
      ...e,
      halfWidths: listDeg(e.halfWidths),
      firstInvalid: failureToUi(e.firstInvalid),
      binding: failureToUi(e.binding),
      yawRange: listDeg(e.yawRange),
    },
  };
}

/** The eel of the current design and limits; every call goes through `kin.handle` with `kin.limits`. */
export class Swimmer {
  /** @param {Kinematics} kin */
  constructor(kin) {
    this.kin = kin;
    this.body = wasm.defaultBody();
    /**
     * The validated eel, its flat buffer and the frame decoded from it.
     * @type {{ handle: import("vertebra-wasm").Eel, design: import("vertebra-wasm").Design, limits: Limits, key: string, flat: Float64Array, frame: EelFrame } | undefined}
     */
    this.eel = undefined;
  }

  defaultGaitUi() {
    return gaitToUi(wasm.defaultGait());
  }

  /** The eel as a MuJoCo model (MJCF text in metres, issue 15), the gait in its comment. @param {GaitUi} gaitUi @param {string} note */
  mjcf(gaitUi, note) {
    const { handle, limits } = this.kin;
    return handle.eelMjcf(limits, gaitFromUi(gaitUi), this.body, undefined, note);
  }

  /** The eel model's actuator targets (CSV, radians) over three gait cycles at 100 Hz. @param {GaitUi} gaitUi @param {string} note */
  ctrlCsv(gaitUi, note) {
    const duration = gaitUi.frequency > 0 ? Math.min(3 / gaitUi.frequency, 10) : 3;
    const { handle, limits } = this.kin;
    const options = { duration, rate: 100 };
    return handle.eelCtrlCsv(limits, gaitFromUi(gaitUi), this.body, options, note);
  }

  /** Constraint names of a violations bitset (bit c is constraintNames()[c]). @param {number} bits */
  names(bits) {
    return this.kin.constraintNames.filter((_, c) => bits & (1 << c));
  }

  /**
   * One cycle of the gait (`samples` instants; 1 s when the frequency is 0): the joint series of
   * every vertebra in degrees and the feasibility report in degrees.
   * @param {GaitUi} gaitUi @param {number} [samples]
   */
  cycle(gaitUi, samples = 60) {
    const period = gaitUi.frequency > 0 ? 1 / gaitUi.frequency : 1;
    const run = this.kin.handle.swim(this.kin.limits, gaitFromUi(gaitUi), this.body, {
      duration: period,
      rate: samples / period,
    });
    return {
      n: run.vertebrae,
      period,
      times: run.times,
      theta: float64Deg(run.theta), // NaN where a leg cannot reach
      valid: run.valid,
      boundaryDistance: float64Deg(run.boundaryDistance),
      report: swimReportToUi(run.report),
    };
  }

  /**
   * The eel at time t (seconds), for drawing: world poses of the wrists (metres, z along the
   * body at rest; rotations row-major), each vertebra's parts in its own frame (design units),
   * validity, joints and tilt-and-torsion in degrees. The frame's arrays are reused: they hold
   * until the next call.
   * @param {GaitUi} gaitUi @param {number} t
   * @returns {EelFrame}
   */
  frame(gaitUi, t) {
    const gait = gaitFromUi(gaitUi);
    const key = JSON.stringify(gait);
    // A validated eel (the core's `Eel`), rebuilt when the design, limits or gait change: each
    // frame then skips re-validating them (≈ 60 µs of the ≈ 0.1 ms of `swimFrame`).
    if (
      this.eel?.design !== this.kin.handle ||
      this.eel.limits !== this.kin.limits ||
      this.eel.key !== key
    ) {
      const handle = this.kin.handle.eel(this.kin.limits, gait, this.body);
      this.eel?.handle.free();
      const n = this.body.vertebrae;
      this.eel = {
        handle,
        design: this.kin.handle,
        limits: this.kin.limits,
        key,
        flat: new Float64Array(n * STRIDE),
        frame: emptyFrame(n, this.body),
      };
    }
    const { flat, frame: f } = this.eel;
    const n = this.eel.handle.frameInto(t, flat);
    f.t = t;
    // FlatLayouts.eelVertebra: bend 3, position 3, rotation 9, valid, violations, theta 3,
    // thetaDot 3, tiltTorsion 3, knees 6, tips 6, fixedFromMobile 9.
    gather(flat, n, 0, 3, f.bendsDeg, DEG);
    gather(flat, n, 3, 3, f.positions);
    gather(flat, n, 6, 9, f.rotations);
    for (let k = 0; k < n; k++) {
      f.valid[k] = flat[k * STRIDE + 15];
      f.violations[k] = flat[k * STRIDE + 16];
    }
    gather(flat, n, 17, 3, f.thetaDeg, DEG);
    gather(flat, n, 23, 3, f.tiltTorsionDeg, DEG);
    gather(flat, n, 26, 6, f.knees);
    gather(flat, n, 32, 6, f.tips);
    gather(flat, n, 38, 9, f.fixedFromMobile);
    return f;
  }
}
