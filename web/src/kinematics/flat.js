// @ts-check
// The per-frame path of a pose (issue 11 item 4): the `Design` handle's flat methods
// (`inverseKinematicsInto`, `directKinematicsInto`, `nearestInverseFlat`, `nearestDirectFlat`,
// `checkPoseFlat`, `poseGeometryInto`, `poseReadoutsInto`, `tiltTorsionToYprInto`; layouts
// `FlatLayouts` in vertebra.d.ts) over
// Float64Arrays owned here, one set per handle, so an animation frame crosses the wasm boundary
// without serde objects. Degrees in and out, as the rest of the facade; the decoded shapes are
// the object API's (InverseSolution, DirectSolution, PoseCheck, PoseGeometry).

import { DEG } from "./wasm.js";

/** @typedef {import("vertebra-wasm").YawPitchRoll} YawPitchRoll */
/** @typedef {import("vertebra-wasm").TiltTorsion} TiltTorsion */
/** @typedef {import("vertebra-wasm").Limits} Limits */
/** @typedef {import("vertebra-wasm").Vec3} Vec3 */
/** @typedef {import("vertebra-wasm").ConstraintName} ConstraintName */
/** @typedef {import("vertebra-wasm").Singularity} Singularity */
/** @typedef {import("vertebra-wasm").InverseSolution} InverseSolution */
/** @typedef {import("vertebra-wasm").DirectSolution} DirectSolution */
/** @typedef {import("vertebra-wasm").PoseCheck} PoseCheck */
/** @typedef {import("vertebra-wasm").PoseGeometry} PoseGeometry */

/**
 * What the readouts show beside the check: the orientation's tilt-and-torsion in degrees and
 * the Jacobians' measures (Eqs. 7–9; condition numbers Infinity at a singularity).
 * @typedef {{
 *   tt: TiltTorsion,
 *   detA: number,
 *   detB: number,
 *   condA: number,
 *   condB: number,
 *   condJInv: number,
 *   singular: Singularity | null,
 * }} Readouts
 */

/** Numbers per solution, of a pose geometry, of the readouts (FlatLayouts, poseReadoutsInto). */
const SOLUTION = 7;
const GEOMETRY = 51;
const READOUTS = 15;
/** The singularity code of poseReadoutsInto (0 none, 1 parallel, 2 serial, 3 both). */
const SINGULAR = /** @type {(Singularity | null)[]} */ ([
  null,
  "parallel",
  "serial",
  "parallel_and_serial",
]);

/** @param {number} n @returns {Vec3[]} */
const vec3s = (n) => Array.from({ length: n }, () => /** @type {Vec3} */ ([0, 0, 0]));

/** A PoseGeometry whose arrays the flat geometry is decoded into (reused frame after frame). */
function emptyGeometry() {
  return /** @type {PoseGeometry} */ ({
    pivots: vec3s(2),
    axes: vec3s(2),
    knees: vec3s(2),
    tips: vec3s(2),
    leg3Axes: vec3s(3),
    kneeConeAxes: vec3s(2),
    platformNormal: [0, 0, 0],
    fixedFromMobile: vec3s(3),
  });
}

/** The flat geometry's order (FlatLayouts.geometry): field and number of 3-vectors. */
const GEOMETRY_FIELDS = /** @type {const} */ ([
  ["pivots", 2],
  ["axes", 2],
  ["knees", 2],
  ["tips", 2],
  ["leg3Axes", 3],
  ["kneeConeAxes", 2],
]);

export class FlatPose {
  /**
   * @param {import("vertebra-wasm").Design} handle
   * @param {ConstraintName[]} constraintNames bit k of a violations code is constraintNames[k]
   */
  constructor(handle, constraintNames) {
    this.handle = handle;
    this.constraintNames = constraintNames;
    this.limits = new Float64Array(5);
    this.kneeConeRotation = 0;
    this.ypr = new Float64Array(3);
    this.theta = new Float64Array(3);
    this.tt = new Float64Array(3);
    this.pose = new Float64Array(6);
    this.solutions = new Float64Array(4 * SOLUTION);
    this.geometryOut = new Float64Array(GEOMETRY);
    this.readoutsOut = new Float64Array(READOUTS);
    this.yprOut = new Float64Array(3);
    /** The candidates and the previous pose of a nearest-solution choice (radians). */
    this.candidates = new Float64Array(4 * SOLUTION);
    this.previous = new Float64Array(3);
    /** The geometry `frame` decodes into (valid until its next call). */
    this.geometryView = emptyGeometry();
    /** Constraint names per violations code, decoded once each. @type {Map<number, ConstraintName[]>} */
    this.namesOf = new Map();
  }

  /**
   * The limits every call uses (the core's, already validated), in FlatLayouts.limits' order
   * (as `limitsToArray` writes them; tests/web/flat-facade checks the two agree).
   * @param {Limits} limits
   */
  setLimits(limits) {
    const l = this.limits;
    l[0] = limits.coneLimit;
    l[1] = limits.baseClearance;
    l[2] = limits.rodClearance;
    l[3] = limits.singularityMargin;
    l[4] = limits.kneeConeRotation ?? 0;
    this.kneeConeRotation = l[4];
  }

  /** The names of a violations code (shared arrays: do not modify). @param {number} bits */
  names(bits) {
    let list = this.namesOf.get(bits);
    if (!list) {
      list = this.constraintNames.filter((_, k) => bits & (1 << k));
      this.namesOf.set(bits, list);
    }
    return list;
  }

  /** @param {YawPitchRoll} ypr degrees @param {ArrayLike<number>} theta degrees */
  setPose(ypr, theta) {
    const p = this.pose;
    p[0] = ypr.yaw * DEG;
    p[1] = ypr.pitch * DEG;
    p[2] = ypr.roll * DEG;
    p[3] = theta[0] * DEG;
    p[4] = theta[1] * DEG;
    p[5] = theta[2] * DEG;
  }

  /** @param {YawPitchRoll} ypr degrees @returns {InverseSolution[]} theta in degrees */
  inverse(ypr) {
    this.ypr[0] = ypr.yaw * DEG;
    this.ypr[1] = ypr.pitch * DEG;
    this.ypr[2] = ypr.roll * DEG;
    const n = this.handle.inverseKinematicsInto(this.limits, this.ypr, this.solutions);
    const s = this.solutions;
    /** @type {InverseSolution[]} */
    const out = [];
    for (let k = 0, o = 0; k < n; k++, o += SOLUTION) {
      out.push({
        theta: [s[o] / DEG, s[o + 1] / DEG, s[o + 2] / DEG],
        workingMode: [s[o + 3] > 0 ? 1 : -1, s[o + 4] > 0 ? 1 : -1],
        valid: s[o + 5] === 1,
        violations: this.names(s[o + 6]),
      });
    }
    return out;
  }

  /** @param {ArrayLike<number>} theta degrees @returns {DirectSolution[]} orientations in degrees */
  direct(theta) {
    this.theta[0] = theta[0] * DEG;
    this.theta[1] = theta[1] * DEG;
    this.theta[2] = theta[2] * DEG;
    const n = this.handle.directKinematicsInto(this.limits, this.theta, this.solutions);
    const s = this.solutions;
    /** @type {DirectSolution[]} */
    const out = [];
    for (let k = 0, o = 0; k < n; k++, o += SOLUTION) {
      out.push({
        orientation: { yaw: s[o] / DEG, pitch: s[o + 1] / DEG, roll: s[o + 2] / DEG },
        degenerate: s[o + 3] === 1,
        assemblyMode: s[o + 4] > 0 ? 1 : -1,
        valid: s[o + 5] === 1,
        violations: this.names(s[o + 6]),
      });
    }
    return out;
  }

  /**
   * The index of the inverse solution (degrees, as `inverse` returns them) whose joints are
   * nearest `previous` (degrees), -1 for none: the core's nearest_inverse.
   * @param {InverseSolution[]} solutions @param {ArrayLike<number>} previous
   */
  nearestInverse(solutions, previous) {
    const n = Math.min(solutions.length, 4);
    const c = this.candidates;
    for (let k = 0; k < n; k++) {
      const t = solutions[k].theta;
      for (let j = 0; j < 3; j++) c[SOLUTION * k + j] = t[j] * DEG;
    }
    for (let j = 0; j < 3; j++) this.previous[j] = previous[j] * DEG;
    return this.handle.nearestInverseFlat(c, n, this.previous);
  }

  /**
   * The index of the direct solution (degrees, as `direct` returns them) whose orientation is
   * nearest `previous` (degrees), -1 for none: the core's nearest_direct.
   * @param {DirectSolution[]} solutions @param {YawPitchRoll} previous
   */
  nearestDirect(solutions, previous) {
    const n = Math.min(solutions.length, 4);
    const c = this.candidates;
    for (let k = 0; k < n; k++) {
      const o = solutions[k].orientation;
      c[SOLUTION * k] = o.yaw * DEG;
      c[SOLUTION * k + 1] = o.pitch * DEG;
      c[SOLUTION * k + 2] = o.roll * DEG;
    }
    this.previous[0] = previous.yaw * DEG;
    this.previous[1] = previous.pitch * DEG;
    this.previous[2] = previous.roll * DEG;
    return this.handle.nearestDirectFlat(c, n, this.previous);
  }

  /** @param {TiltTorsion} tt degrees @returns {YawPitchRoll} degrees */
  ttToYpr(tt) {
    this.tt[0] = tt.azimuth * DEG;
    this.tt[1] = tt.tilt * DEG;
    this.tt[2] = tt.torsion * DEG;
    this.handle.tiltTorsionToYprInto(this.tt, this.yprOut);
    const o = this.yprOut;
    return { yaw: o[0] / DEG, pitch: o[1] / DEG, roll: o[2] / DEG };
  }

  /** The check of the pose last set by setPose. @returns {PoseCheck} */
  check() {
    const bits = this.handle.checkPoseFlat(this.limits, this.pose);
    return { valid: bits === 0, violations: this.names(bits) };
  }

  /** The readouts of the pose last set by setPose (their knee-cone axes stay in readoutsOut). @returns {Readouts} */
  readouts() {
    this.handle.poseReadoutsInto(this.limits, this.pose, this.readoutsOut);
    const r = this.readoutsOut;
    return {
      tt: { azimuth: r[0] / DEG, tilt: r[1] / DEG, torsion: r[2] / DEG },
      detA: r[3],
      detB: r[4],
      condA: r[5],
      condB: r[6],
      condJInv: r[7],
      singular: SINGULAR[r[8]] ?? null,
    };
  }

  /**
   * The geometry of the pose last set by setPose, decoded into `into` (fresh arrays by
   * default). The knee-cone axes are the limits' (turned by their knee-cone rotation): from the
   * readouts when `readoutsDone` (readouts() ran for this pose), else computed here.
   * @param {PoseGeometry} [into] @param {boolean} [readoutsDone]
   * @returns {PoseGeometry}
   */
  geometry(into = emptyGeometry(), readoutsDone = false) {
    this.handle.poseGeometryInto(this.pose, this.geometryOut);
    const g = this.geometryOut;
    let at = 0;
    for (const [field, count] of GEOMETRY_FIELDS) {
      const list = into[field];
      for (let i = 0; i < count; i++, at += 3) {
        list[i][0] = g[at];
        list[i][1] = g[at + 1];
        list[i][2] = g[at + 2];
      }
    }
    for (let j = 0; j < 3; j++) into.platformNormal[j] = g[at + j];
    at += 3;
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) into.fixedFromMobile[i][j] = g[at + 3 * i + j];
    }
    if (this.kneeConeRotation) {
      if (!readoutsDone) this.handle.poseReadoutsInto(this.limits, this.pose, this.readoutsOut);
      const r = this.readoutsOut;
      for (let i = 0; i < 2; i++) {
        for (let j = 0; j < 3; j++) into.kneeConeAxes[i][j] = r[9 + 3 * i + j];
      }
    }
    return into;
  }

  /**
   * Everything one frame of a pose shows, in one pass over the pose buffer: the check, the
   * readouts and the geometry (decoded into `geometryView`, overwritten by the next call).
   * @param {YawPitchRoll} ypr degrees @param {ArrayLike<number>} theta degrees
   */
  frame(ypr, theta) {
    this.setPose(ypr, theta);
    const check = this.check();
    const readouts = this.readouts();
    const geometry = this.geometry(this.geometryView, true);
    return { check, readouts, geometry };
  }
}
