// @ts-check
// The swimming eel (issue 6): the core's `swim` and the validated `Eel`'s frames, the gait in
// degrees (gaitToUi / gaitFromUi in wasm.js).

import { degOrNull, float64Deg, gaitFromUi, gaitToUi, listDeg, rangesDeg, wasm } from "./wasm.js";

/** @typedef {import("./poses.js").Kinematics} Kinematics */
/** @typedef {import("./wasm.js").GaitUi} GaitUi */
/** @typedef {import("vertebra-wasm").FeasibilityReport} FeasibilityReport */
/** @typedef {import("vertebra-wasm").EnvelopeFailure} EnvelopeFailure */
/** @typedef {import("vertebra-wasm").DesignSpec} DesignSpec */
/** @typedef {import("vertebra-wasm").Limits} Limits */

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

/** The eel of the current design and limits; every call reads `kin.design` and `kin.limits`. */
export class Swimmer {
  /** @param {Kinematics} kin */
  constructor(kin) {
    this.kin = kin;
    this.body = wasm.defaultBody();
    /** @type {{ handle: import("vertebra-wasm").Eel, design: DesignSpec, limits: Limits, key: string } | undefined} */
    this.eel = undefined;
  }

  defaultGaitUi() {
    return gaitToUi(wasm.defaultGait());
  }

  /** The eel as a MuJoCo model (MJCF text in metres, issue 15), the gait in its comment. @param {GaitUi} gaitUi @param {string} note */
  mjcf(gaitUi, note) {
    const { design, limits } = this.kin;
    return wasm.eelMjcf(design, limits, gaitFromUi(gaitUi), this.body, undefined, note);
  }

  /** The eel model's actuator targets (CSV, radians) over three gait cycles at 100 Hz. @param {GaitUi} gaitUi @param {string} note */
  ctrlCsv(gaitUi, note) {
    const duration = gaitUi.frequency > 0 ? Math.min(3 / gaitUi.frequency, 10) : 3;
    const { design, limits } = this.kin;
    const options = { duration, rate: 100 };
    return wasm.eelCtrlCsv(design, limits, gaitFromUi(gaitUi), this.body, options, note);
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
    const run = wasm.swim(this.kin.design, this.kin.limits, gaitFromUi(gaitUi), this.body, {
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
   * validity, joints and tilt-and-torsion in degrees.
   * @param {GaitUi} gaitUi @param {number} t
   */
  frame(gaitUi, t) {
    const gait = gaitFromUi(gaitUi);
    const key = JSON.stringify(gait);
    // A validated eel (the core's `Eel`), rebuilt when the design, limits or gait change: each
    // frame then skips re-validating them (≈ 60 µs of the ≈ 0.1 ms of `swimFrame`).
    if (
      this.eel?.design !== this.kin.design ||
      this.eel.limits !== this.kin.limits ||
      this.eel.key !== key
    ) {
      const handle = new wasm.Eel(this.kin.design, this.kin.limits, gait, this.body);
      this.eel?.handle.free();
      this.eel = { handle, design: this.kin.design, limits: this.kin.limits, key };
    }
    const f = this.eel.handle.frame(t);
    return {
      n: f.vertebrae,
      t,
      bendsDeg: float64Deg(f.bends),
      positions: f.positions,
      rotations: f.rotations,
      valid: f.valid,
      violations: f.violations,
      thetaDeg: float64Deg(f.theta),
      tiltTorsionDeg: float64Deg(f.tiltTorsion),
      knees: f.knees,
      tips: f.tips,
      fixedFromMobile: f.fixedFromMobile,
      headLength: this.body.headLength,
      tailLength: this.body.tailLength,
      spacing: this.body.spacing,
    };
  }
}
