// The one place that talks to the wasm core and converts units and frames.
//
// The core works in radians, with row-major 3 × 3 matrices, in the paper's frame (z up, O at the
// wrist centre). The page shows degrees; three.js gets Vector3/Matrix4 in the same Z-up frame
// (every three.js camera here sets camera.up = (0, 0, 1), so no axis swap is needed anywhere).

import { Matrix4, Vector3 } from "three";
import init, * as wasm from "vertebra-wasm";

const DEG = Math.PI / 180;
export const toRad = (deg) => deg * DEG;
export const toDeg = (rad) => rad / DEG;

/** Loads and instantiates the wasm module once; resolves to a {@link Kinematics}. */
let ready = null;
export function loadKinematics() {
  ready ??= init().then(() => new Kinematics());
  return ready;
}

const yprDeg = (o) => ({ yaw: toDeg(o.yaw), pitch: toDeg(o.pitch), roll: toDeg(o.roll) });
const yprRad = (o) => ({ yaw: toRad(o.yaw), pitch: toRad(o.pitch), roll: toRad(o.roll) });
const ttDeg = (o) => ({
  azimuth: toDeg(o.azimuth),
  tilt: toDeg(o.tilt),
  torsion: toDeg(o.torsion),
});
const ttRad = (o) => ({
  azimuth: toRad(o.azimuth),
  tilt: toRad(o.tilt),
  torsion: toRad(o.torsion),
});
const arrDeg = (a) => Array.from(a, toDeg);
const arrRad = (a) => Array.from(a, toRad);

/** Limits as the UI shows them: the cone half-angle in degrees, lengths in design units. */
export function limitsToUi(l) {
  return {
    coneLimitDeg: toDeg(l.coneLimit),
    baseClearance: l.baseClearance,
    rodClearance: l.rodClearance,
    singularityMargin: l.singularityMargin,
  };
}

export function limitsFromUi(u) {
  return {
    coneLimit: toRad(u.coneLimitDeg),
    baseClearance: u.baseClearance,
    rodClearance: u.rodClearance,
    singularityMargin: u.singularityMargin,
  };
}

/** A point or direction of the core (an [x, y, z] array, fixed frame) as a three.js vector. */
export const toVector3 = (a) => new Vector3(a[0], a[1], a[2]);

/** The core's row-major fixed_from_mobile as a three.js rotation matrix (Matrix4.set is row-major). */
export function toMatrix4(m) {
  return new Matrix4().set(
    m[0][0],
    m[0][1],
    m[0][2],
    0,
    m[1][0],
    m[1][1],
    m[1][2],
    0,
    m[2][0],
    m[2][1],
    m[2][2],
    0,
    0,
    0,
    0,
    1,
  );
}

/** Angular distance between two yaw/pitch/roll orientations (degrees in, radians out). */
function orientationDistance(a, b) {
  const qa = wasm.yprToQuaternion(yprRad(a));
  const qb = wasm.yprToQuaternion(yprRad(b));
  const dot = Math.abs(qa.w * qb.w + qa.x * qb.x + qa.y * qb.y + qa.z * qb.z);
  return 2 * Math.acos(Math.min(1, dot));
}

const jointDistance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

export class Kinematics {
  constructor() {
    this.presetNames = Array.from(wasm.presetNames());
    this.constraintNames = Array.from(wasm.constraintNames());
    this.limits = wasm.defaultLimits();
    this.usePreset(this.presetNames[0]);
  }

  /** Uses a preset by name. */
  usePreset(name) {
    this.setHandle(wasm.Design.preset(name), name);
  }

  /** Uses a custom design spec (validated by the core; throws an Error naming the field). */
  useDesign(spec) {
    this.setHandle(new wasm.Design(spec), "custom");
  }

  setHandle(handle, name) {
    this.handle?.free();
    // A validated design held by the wasm side: each call skips re-validation.
    this.handle = handle;
    this.design = handle.spec();
    this.presetName = name;
  }

  /** Uses limits given as {coneLimitDeg, baseClearance, rodClearance, singularityMargin}. */
  useLimits(ui) {
    const limits = limitsFromUi(ui);
    // Any call validates the limits and throws an Error naming a bad field.
    this.handle.checkPose(limits, this.handle.homeOrientation(), [0, 0, 0]);
    this.limits = limits;
  }

  limitsUi() {
    return limitsToUi(this.limits);
  }

  defaultLimitsUi() {
    return limitsToUi(wasm.defaultLimits());
  }

  paperLimitsUi() {
    return limitsToUi(wasm.paperPrototypeLimits());
  }

  homeYpr() {
    return yprDeg(this.handle.homeOrientation());
  }

  yprToTt(ypr) {
    return ttDeg(this.handle.yprToTiltTorsion(yprRad(ypr)));
  }

  ttToYpr(tt) {
    return yprDeg(this.handle.tiltTorsionToYpr(ttRad(tt)));
  }

  /** The inverse kinematics (Fig. 14): up to 4 solutions {theta (deg), workingMode, valid, violations}. */
  inverse(ypr) {
    return Array.from(this.handle.inverseKinematics(this.limits, yprRad(ypr)), (s) => ({
      theta: arrDeg(s.theta),
      workingMode: Array.from(s.workingMode),
      valid: s.valid,
      violations: Array.from(s.violations),
    }));
  }

  /** The direct kinematics (Fig. 13): up to 4 solutions {orientation (deg), degenerate, assemblyMode, valid, violations}. */
  direct(theta) {
    return Array.from(this.handle.directKinematics(this.limits, arrRad(theta)), (s) => ({
      orientation: yprDeg(s.orientation),
      degenerate: s.degenerate,
      assemblyMode: s.assemblyMode,
      valid: s.valid,
      violations: Array.from(s.violations),
    }));
  }

  /** det A, det B, condition numbers and the singular flag (Eqs. 7–9 with the erratum's third row). */
  jacobians(ypr, theta) {
    const j = this.handle.jacobians(this.limits, yprRad(ypr), arrRad(theta));
    return {
      detA: j.detA,
      detB: j.detB,
      // The core sends an infinite condition number (a singular matrix) as null.
      condA: j.condA ?? Number.POSITIVE_INFINITY,
      condB: j.condB ?? Number.POSITIVE_INFINITY,
      condJInv: j.condJInv ?? Number.POSITIVE_INFINITY,
      singular: j.singular, // null, "parallel", "serial" or "parallel_and_serial"
    };
  }

  /** The mechanical constraints of a pose (Figs. 15–17): {valid, violations: names}. */
  checkPose(ypr, theta) {
    const c = this.handle.checkPose(this.limits, yprRad(ypr), arrRad(theta));
    return { valid: c.valid, violations: Array.from(c.violations) };
  }

  /** Everything needed to draw a pose, as three.js objects in the Z-up frame. */
  geometry(ypr, theta) {
    const g = this.handle.poseGeometry(yprRad(ypr), arrRad(theta));
    return {
      pivots: g.pivots.map(toVector3),
      axes: g.axes.map(toVector3),
      knees: g.knees.map(toVector3),
      tips: g.tips.map(toVector3),
      leg3Axes: g.leg3Axes.map(toVector3),
      kneeConeAxes: g.kneeConeAxes.map(toVector3),
      platformNormal: toVector3(g.platformNormal),
      rotation: toMatrix4(g.fixedFromMobile),
    };
  }

  /** The index of the candidate nearest to a previous orientation (continuity along a path). */
  nearestDirect(solutions, previous) {
    let best = -1;
    let bestDistance = Number.POSITIVE_INFINITY;
    solutions.forEach((s, k) => {
      const d = orientationDistance(s.orientation, previous) + (s.degenerate ? 1e-3 : 0);
      if (d < bestDistance) {
        bestDistance = d;
        best = k;
      }
    });
    return best;
  }

  /** The index of the inverse solution nearest to previous joints. */
  nearestInverse(solutions, previous) {
    let best = -1;
    let bestDistance = Number.POSITIVE_INFINITY;
    solutions.forEach((s, k) => {
      const d = jointDistance(s.theta, previous);
      if (d < bestDistance) {
        bestDistance = d;
        best = k;
      }
    });
    return best;
  }
}
