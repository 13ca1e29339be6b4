// @ts-check
// The design the page works on (a validated wasm `Design` handle and the limits) and its poses:
// inverse and direct kinematics (Figs. 13–14), Jacobians (Eqs. 7–9), pose checks (Figs. 15–17),
// the geometry to draw, and which solution follows a path. Angles in degrees; the core's
// arrays as the core returns them (three-adapters.js turns them into three.js objects).
// Inverse and direct kinematics, the nearest-solution choice, the check, the geometry, the
// readouts and the tilt-and-torsion drive go through the handle's flat path (flat.js: reused
// Float64Arrays, no serde objects), so a frame of Play or of a dragged slider makes no object
// call; `jacobians` (the matrices), the home orientation and the limits' validation stay on the
// object API.

import { FlatPose } from "./flat.js";
import { limitsFromUi, limitsToUi, loadWasm, vec3Rad, wasm, yprDeg, yprRad } from "./wasm.js";
import { LIVE_SLICE_OPTIONS, singularLoci, slice, torsionMap, WorkspaceJob } from "./workspace.js";

/** @typedef {import("vertebra-wasm").YawPitchRoll} YawPitchRoll */
/** @typedef {import("vertebra-wasm").TiltTorsion} TiltTorsion */
/** @typedef {import("vertebra-wasm").Limits} Limits */
/** @typedef {import("vertebra-wasm").DesignSpec} DesignSpec */
/** @typedef {import("vertebra-wasm").PresetName} PresetName */
/** @typedef {import("vertebra-wasm").ConstraintName} ConstraintName */
/** @typedef {import("vertebra-wasm").InverseSolution} InverseSolution */
/** @typedef {import("vertebra-wasm").DirectSolution} DirectSolution */
/** @typedef {import("vertebra-wasm").Jacobians} Jacobians */
/** @typedef {import("vertebra-wasm").PoseCheck} PoseCheck */
/** @typedef {import("vertebra-wasm").PoseGeometry} PoseGeometry */
/** @typedef {import("vertebra-wasm").WorkspaceOptions} WorkspaceOptions */
/** @typedef {import("vertebra-wasm").Vec3} Vec3 */
/** @typedef {import("./wasm.js").LimitsUi} LimitsUi */

/**
 * The Jacobians' measures the page reads; condition numbers are Infinity at a singularity (the
 * core sends those as null).
 * @typedef {Jacobians & { condA: number, condB: number, condJInv: number }} JacobiansUi
 */

/** The named limit sets (the core's `Limits::default` and `Limits::paper_prototype`). */
export const LIMITS_PRESETS = ["default", "paper-prototype"];

/** @type {Promise<Kinematics> | null} */
let ready = null;
/** Loads and instantiates the wasm module once; resolves to a {@link Kinematics}. */
export function loadKinematics() {
  ready ??= loadWasm().then(() => new Kinematics());
  return ready;
}

/** Infinity for the core's null (an infinite condition number). @param {number | null | undefined} x */
const infinite = (x) => x ?? Number.POSITIVE_INFINITY;

export class Kinematics {
  constructor() {
    /** @type {PresetName[]} */
    this.presetNames = Array.from(wasm.presetNames());
    /** @type {ConstraintName[]} */
    this.constraintNames = Array.from(wasm.constraintNames());
    /** The named limit sets, read once (the design panel compares with them on every input). */
    this.presetLimits = {
      default: wasm.defaultLimits(),
      "paper-prototype": wasm.paperPrototypeLimits(),
    };
    /** @type {Limits} */
    this.coreLimits = this.presetLimits.default;
    /** @type {import("vertebra-wasm").Design | undefined} */
    this.handle = undefined;
    /** The handle's per-frame buffers (flat.js). @type {FlatPose | undefined} */
    this.flat = undefined;
    /** @type {DesignSpec} */
    this.design = undefined;
    /** @type {string} */
    this.presetName = undefined;
    this.usePreset(this.presetNames[0]);
  }

  /** Uses a preset by name. @param {PresetName} name */
  usePreset(name) {
    this.setHandle(wasm.Design.preset(name), name);
  }

  /** Uses a custom design spec (validated by the core; throws an Error naming the field). @param {DesignSpec} spec */
  useDesign(spec) {
    this.setHandle(new wasm.Design(spec), "custom");
  }

  /** @param {import("vertebra-wasm").Design} handle @param {string} name */
  setHandle(handle, name) {
    this.handle?.free();
    // A validated design held by the wasm side: each call skips re-validation.
    this.handle = handle;
    this.flat = new FlatPose(handle, this.constraintNames);
    this.flat.setLimits(this.coreLimits);
    this.design = handle.spec();
    this.presetName = name;
  }

  /** Uses limits given as {coneLimitDeg, baseClearance, rodClearance, singularityMargin}. @param {LimitsUi} ui */
  useLimits(ui) {
    // The core validates them (an Error naming a bad field) and returns them complete.
    this.limits = this.handle.validateLimits(limitsFromUi(ui));
  }

  /** The current limits (the core's, complete and validated). */
  get limits() {
    return this.coreLimits;
  }

  /** Sets limits already validated by the core; the flat path's buffer follows. @param {Limits} limits */
  set limits(limits) {
    this.coreLimits = limits;
    this.flat?.setLimits(limits);
  }

  limitsUi() {
    return limitsToUi(this.limits);
  }

  defaultLimitsUi() {
    return limitsToUi(this.presetLimits.default);
  }

  /** This vertebra as a MuJoCo model (MJCF text, issue 15); `note` goes in its leading comment. @param {string} note */
  mjcf(note) {
    return this.handle.vertebraMjcf(this.limits, undefined, note);
  }

  /** The limits of a named preset ("default" or "paper-prototype", the CLI's `--limits`). @param {string} name */
  limitsPresetUi(name) {
    if (!LIMITS_PRESETS.includes(name)) throw new Error(`limits: unknown preset ${name}`);
    return limitsToUi(this.presetLimits[name]);
  }

  /** The preset the current limits are exactly, or "custom". */
  limitsPresetName() {
    const now = this.limitsUi();
    return (
      LIMITS_PRESETS.find((name) => {
        const p = this.limitsPresetUi(name);
        return Object.keys(p).every((k) => Math.abs(p[k] - now[k]) < 1e-12);
      }) ?? "custom"
    );
  }

  /** @returns {YawPitchRoll} degrees */
  homeYpr() {
    return yprDeg(this.handle.homeOrientation());
  }

  /** @param {YawPitchRoll} ypr degrees @returns {TiltTorsion} degrees */
  yprToTt(ypr) {
    // The readouts' tilt-and-torsion (flat path; the joints do not enter it).
    this.flat.setPose(ypr, [0, 0, 0]);
    return this.flat.readouts().tt;
  }

  /** @param {TiltTorsion} tt degrees @returns {YawPitchRoll} degrees */
  ttToYpr(tt) {
    return this.flat.ttToYpr(tt);
  }

  /**
   * The inverse kinematics (Fig. 14): up to 4 solutions, the core's with theta in degrees.
   * @param {YawPitchRoll} ypr degrees
   * @returns {InverseSolution[]}
   */
  inverse(ypr) {
    return this.flat.inverse(ypr);
  }

  /**
   * The direct kinematics (Fig. 13): up to 4 solutions, the core's with the orientation in degrees.
   * @param {Vec3} theta degrees
   * @returns {DirectSolution[]}
   */
  direct(theta) {
    return this.flat.direct(theta);
  }

  /**
   * det A, det B, condition numbers and the singular flag (Eqs. 7–9 with the erratum's third
   * row); `singular` is null, "parallel", "serial" or "parallel_and_serial".
   * @param {YawPitchRoll} ypr degrees
   * @param {Vec3} theta degrees
   * @returns {JacobiansUi}
   */
  jacobians(ypr, theta) {
    const j = this.handle.jacobians(this.limits, yprRad(ypr), vec3Rad(theta));
    return {
      ...j,
      condA: infinite(j.condA),
      condB: infinite(j.condB),
      condJInv: infinite(j.condJInv),
    };
  }

  /**
   * The mechanical constraints of a pose (Figs. 15–17): {valid, violations: names}.
   * @param {YawPitchRoll} ypr degrees
   * @param {Vec3} theta degrees
   * @returns {PoseCheck}
   */
  checkPose(ypr, theta) {
    this.flat.setPose(ypr, theta);
    return this.flat.check();
  }

  /**
   * The readouts of a pose: its tilt-and-torsion (degrees) and the Jacobians' measures (det A,
   * det B, the condition numbers, Infinity at a singularity, and the singular flag), without
   * the matrices (`jacobians` has them).
   * @param {YawPitchRoll} ypr degrees
   * @param {Vec3} theta degrees
   * @returns {import("./flat.js").Readouts}
   */
  readouts(ypr, theta) {
    this.flat.setPose(ypr, theta);
    return this.flat.readouts();
  }

  /**
   * One frame of a pose: its check, readouts and geometry in one pass (the per-frame call of
   * the pose controller). The geometry's arrays are reused: they hold until the next call.
   * @param {YawPitchRoll} ypr degrees
   * @param {Vec3} theta degrees
   */
  poseFrame(ypr, theta) {
    return this.flat.frame(ypr, theta);
  }

  /**
   * Everything needed to draw a pose (the core's arrays, fixed frame, design units), with the
   * knee cones the check uses: turned by the limits' knee-cone rotation when there is one.
   * @param {YawPitchRoll} ypr degrees
   * @param {Vec3} theta degrees
   * @returns {PoseGeometry}
   */
  geometry(ypr, theta) {
    this.flat.setPose(ypr, theta);
    return this.flat.geometry();
  }

  /**
   * One torsion slice of the workspace (Figs. 19–20) traced from `centerDeg`, in degrees; null
   * when the centre itself is not a valid pose (workspace.js).
   * @param {number} torsionDeg
   * @param {[number, number]} [centerDeg]
   * @param {WorkspaceOptions} [options]
   */
  slice(torsionDeg, centerDeg = [0, 0], options = LIVE_SLICE_OPTIONS) {
    return slice(this, torsionDeg, centerDeg, options);
  }

  /** The per-cell map of one torsion plane, degrees (workspace.js). @param {number} torsionDeg @param {number} extentDeg @param {number} [resolution] */
  torsionMap(torsionDeg, extentDeg, resolution = 72) {
    return torsionMap(this, torsionDeg, extentDeg, resolution);
  }

  /** The singularity loci of one torsion plane, degrees (workspace.js). @param {number} torsionDeg @param {number} extentDeg @param {number} [resolution] */
  singularLoci(torsionDeg, extentDeg, resolution = 48) {
    return singularLoci(this, torsionDeg, extentDeg, resolution);
  }

  /** A full-workspace computation (Fig. 18), one slice per `step()`; used by the worker. @param {WorkspaceOptions} [options] */
  workspaceJob(options = {}) {
    return new WorkspaceJob(this, options);
  }

  // ---- Continuity along a path: which solution follows the previous pose (the core's rule,
  // docs/design.md "Choosing a solution"). ----

  /**
   * The index of the candidate nearest to a previous orientation (degrees), -1 for none: the
   * core's nearest_direct (Frobenius distance of the rotations).
   * @param {DirectSolution[]} solutions @param {YawPitchRoll} previous
   */
  nearestDirect(solutions, previous) {
    return this.flat.nearestDirect(solutions, previous);
  }

  /**
   * The index of the inverse solution nearest to previous joints (degrees), -1 for none: the
   * core's nearest_inverse (largest wrapped joint difference).
   * @param {InverseSolution[]} solutions @param {Vec3} previous
   */
  nearestInverse(solutions, previous) {
    return this.flat.nearestInverse(solutions, previous);
  }
}
