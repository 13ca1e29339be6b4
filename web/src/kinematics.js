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

/** The named limit sets (the core's `Limits::default` and `Limits::paper_prototype`). */
export const LIMITS_PRESETS = ["default", "paper-prototype"];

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
    kneeConeRotationDeg: toDeg(l.kneeConeRotation ?? 0),
  };
}

export function limitsFromUi(u) {
  return {
    coneLimit: toRad(u.coneLimitDeg),
    baseClearance: u.baseClearance,
    rodClearance: u.rodClearance,
    singularityMargin: u.singularityMargin,
    kneeConeRotation: toRad(u.kneeConeRotationDeg ?? 0),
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

/** The live slice: half the rays of the full workspace, a coarser tolerance (≈ 1 ms). */
export const LIVE_SLICE_OPTIONS = { rays: 180, tolerance: toRad(0.02) };

/** A slice from the core (radians, typed arrays) in degrees, rays as {x, y, azimuth, tilt, bound}. */
function sliceToUi(s, names) {
  const points = Array.from(s.x, (x, k) => ({
    x: toDeg(x),
    y: toDeg(s.y[k]),
    azimuth: toDeg(s.azimuth[k]),
    tilt: toDeg(s.tilt[k]),
    bound: s.boundBy[k] === 255 ? null : names[s.boundBy[k]],
  }));
  return {
    torsion: toDeg(s.torsion),
    center: s.center.map(toDeg),
    centerJoints: s.centerJoints.map(toDeg),
    starShaped: s.starShaped,
    nonStarRays: Array.from(s.nonStarRays),
    points,
    joints: Array.from(s.joints, toDeg),
    area: s.area * DEG_AREA,
    centroid: s.centroid.map(toDeg),
  };
}
const DEG_AREA = (180 / Math.PI) ** 2;

/** A slice as typed arrays in degrees; boundBy keeps the codes (255 = none). */
function sliceCompact(s) {
  const deg = (a) => Float64Array.from(a, toDeg);
  return {
    torsion: toDeg(s.torsion),
    center: s.center.map(toDeg),
    starShaped: s.starShaped,
    azimuth: deg(s.azimuth),
    tilt: deg(s.tilt),
    x: deg(s.x),
    y: deg(s.y),
    boundBy: Uint8Array.from(s.boundBy),
    joints: deg(s.joints),
  };
}

/** The buffers of compact slices, to transfer them from the worker. */
export function sliceBuffers(slices) {
  return slices.flatMap((s) =>
    [s.azimuth, s.tilt, s.x, s.y, s.boundBy, s.joints].map((a) => a.buffer),
  );
}
const rangesDeg = (r) => (r ? r.map((pair) => pair.map(toDeg)) : null);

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

  /** This vertebra as a MuJoCo model (MJCF text, issue 15); `note` goes in its leading comment. */
  mjcf(note) {
    return wasm.vertebraMjcf(this.design, this.limits, undefined, note);
  }

  /** The limits of a named preset ("default" or "paper-prototype", the CLI's `--limits`). */
  limitsPresetUi(name) {
    if (!LIMITS_PRESETS.includes(name)) throw new Error(`limits: unknown preset ${name}`);
    return limitsToUi(
      name === "paper-prototype" ? wasm.paperPrototypeLimits() : wasm.defaultLimits(),
    );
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
    // The cones the check uses: turned by the limits' knee-cone rotation when there is one.
    if (this.limits.kneeConeRotation) {
      g.kneeConeAxes = wasm.kneeConeAxes(this.design, this.limits, yprRad(ypr), arrRad(theta));
    }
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

  /**
   * One torsion slice of the workspace (Figs. 19–20) traced from `centerDeg`, in degrees; null
   * when the centre itself is not a valid pose.
   */
  slice(torsionDeg, centerDeg = [0, 0], options = LIVE_SLICE_OPTIONS) {
    const s = wasm.workspaceSlice(
      this.design,
      this.limits,
      toRad(torsionDeg),
      centerDeg.map(toRad),
      options,
    );
    return s && sliceToUi(s, this.constraintNames);
  }

  /**
   * The per-cell map of one torsion plane, degrees: det A and 1/κ(J⁻¹) (NaN where a leg cannot
   * reach), cells centred at (x0 + i·dx, y0 + j·dy), row-major with y growing with the row.
   */
  torsionMap(torsionDeg, extentDeg, resolution = 72) {
    const m = wasm.torsionMap(this.design, this.limits, toRad(torsionDeg), {
      resolution,
      extent: toRad(extentDeg),
      center: [0, 0],
    });
    const dx = (2 * extentDeg) / resolution;
    const inverseCondition = Float64Array.from(m.inverseCondition, (v, k) =>
      Number.isNaN(m.detA[k]) ? Number.NaN : v,
    );
    return {
      nx: resolution,
      ny: resolution,
      dx,
      dy: dx,
      x0: -extentDeg + dx / 2,
      y0: -extentDeg + dx / 2,
      detA: m.detA,
      inverseCondition,
      valid: m.valid,
      loci: this.singularLoci(torsionDeg, extentDeg, resolution),
    };
  }

  /**
   * The singularity loci of one torsion plane on the map's grid, degrees: det A = 0 and
   * det B = 0 (B₁₁ = 0, B₂₂ = 0 as polylines of [x, y], cos pitch = 0 as points).
   */
  singularLoci(torsionDeg, extentDeg, resolution = 48) {
    const l = wasm.singularLoci(this.design, this.limits, toRad(torsionDeg), {
      resolution,
      extent: toRad(extentDeg),
      center: [0, 0],
    });
    const lines = (ls) => ls.map((line) => line.map((p) => [toDeg(p[0]), toDeg(p[1])]));
    return {
      detA: lines(l.detA),
      detB: [lines(l.detB[0]), lines(l.detB[1])],
      cosPitch: l.cosPitch.map((p) => [toDeg(p[0]), toDeg(p[1])]),
    };
  }

  /** A full-workspace computation (Fig. 18), one slice per `step()`; used by the worker. */
  workspaceJob(options = {}) {
    return new WorkspaceJob(this, options);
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

/** Wraps the core's incremental `Workspace`; everything it returns is in degrees. */
export class WorkspaceJob {
  constructor(kin, options) {
    this.names = kin.constraintNames;
    this.handle = new wasm.Workspace(kin.design, kin.limits, options);
  }

  /** Computes one more slice; false when the sweep is over. */
  step() {
    return this.handle.step() !== null;
  }

  progress() {
    const p = this.handle.progress();
    return {
      slices: p.slices,
      maxSlices: p.maxSlices,
      torsion: p.torsion === null ? null : toDeg(p.torsion),
      done: p.done,
    };
  }

  result() {
    const r = this.handle.result();
    return {
      // Compact (typed arrays, degrees) so the worker can transfer them without a copy.
      slices: r.slices.map(sliceCompact),
      constraintNames: this.names,
      torsionRange: r.torsionRange ? r.torsionRange.map(toDeg) : null,
      jointRanges: rangesDeg(r.jointRanges),
      jointRangesFromHome: rangesDeg(r.jointRangesFromHome),
      homeJoints: r.homeJoints.map(toDeg),
      starShaped: r.starShaped,
      stopUp: r.stopUp,
      stopDown: r.stopDown,
    };
  }

  /** A surface ("workspace" or "joints") as positions in degrees and triangle indices. */
  mesh(surface) {
    const m = this.handle.mesh(surface);
    return {
      positions: Float32Array.from(m.positions, toDeg),
      indices: Uint32Array.from(m.indices),
    };
  }

  /** A surface with its positions in degrees at full precision (for the CAD downloads). */
  meshDeg(surface) {
    const m = this.handle.mesh(surface);
    return {
      positions: Float64Array.from(m.positions, toDeg),
      indices: Uint32Array.from(m.indices),
    };
  }

  /** The surface as ASCII STL or OBJ text in the core's units (radians; see meshText). */
  text(surface, format) {
    return format === "stl"
      ? this.handle.stl(surface, `vertebra_${surface}`)
      : this.handle.obj(surface);
  }

  free() {
    this.handle.free();
  }
}

// ---- The swimming eel (issue 6): the core's `swim` and `swimFrame`, gait in degrees. ----

/** The gait as the UI shows it: amplitudes in degrees, the rest as the core has it. */
export function gaitToUi(g) {
  return {
    frequency: g.frequency,
    wavelength: g.wavelength,
    tailAmplitudeDeg: toDeg(g.tailAmplitude),
    envelopeGrowth: g.envelopeGrowth,
    direction: g.direction,
    divePitchDeg: toDeg(g.divePitch),
    rollCompensation: g.rollCompensation,
  };
}

export function gaitFromUi(u) {
  return {
    frequency: u.frequency,
    wavelength: u.wavelength,
    tailAmplitude: toRad(u.tailAmplitudeDeg),
    envelopeGrowth: u.envelopeGrowth,
    direction: u.direction,
    divePitch: toRad(u.divePitchDeg),
    rollCompensation: u.rollCompensation,
  };
}

const degOrNull = (x) => (x === null || x === undefined ? null : toDeg(x));

/** The core's feasibility report with every angle in degrees. */
function swimReportToUi(r) {
  const e = r.paperEnvelope;
  return {
    feasible: r.feasible,
    vertebrae: r.vertebrae.map((v) => ({
      index: v.index,
      position: v.position,
      leavesWorkspace: v.leavesWorkspace,
      invalidIntervals: v.invalidIntervals.map((pair) => Array.from(pair)),
      invalidFraction: v.invalidFraction,
      worstDistance: degOrNull(v.worstDistance),
      broken: Array.from(v.broken),
      jointRanges: rangesDeg(v.jointRanges),
    })),
    maxTailAmplitude: degOrNull(r.maxTailAmplitude),
    paperEnvelope: {
      halfWidths: e.halfWidths.map(toDeg),
      fits: e.fits,
      validFraction: e.validFraction,
      firstInvalid: e.firstInvalid && {
        bend: e.firstInvalid.bend.map(toDeg),
        violations: Array.from(e.firstInvalid.violations),
      },
      scale: e.scale,
      binding: e.binding && {
        bend: e.binding.bend.map(toDeg),
        violations: Array.from(e.binding.violations),
      },
      yawRange: e.yawRange.map(toDeg),
      yawBoundBy: e.yawBoundBy,
    },
  };
}

/** The eel of the current design and limits; every call reads `kin.design` and `kin.limits`. */
export class Swimmer {
  constructor(kin) {
    this.kin = kin;
    this.body = wasm.defaultBody();
  }

  defaultGaitUi() {
    return gaitToUi(wasm.defaultGait());
  }

  /** The eel as a MuJoCo model (MJCF text in metres, issue 15), the gait in its comment. */
  mjcf(gaitUi, note) {
    const { design, limits } = this.kin;
    return wasm.eelMjcf(design, limits, gaitFromUi(gaitUi), this.body, undefined, note);
  }

  /** The eel model's actuator targets (CSV, radians) over three gait cycles at 100 Hz. */
  ctrlCsv(gaitUi, note) {
    const duration = gaitUi.frequency > 0 ? Math.min(3 / gaitUi.frequency, 10) : 3;
    const { design, limits } = this.kin;
    const options = { duration, rate: 100 };
    return wasm.eelCtrlCsv(design, limits, gaitFromUi(gaitUi), this.body, options, note);
  }

  /** Constraint names of a violations bitset (bit c is constraintNames()[c]). */
  names(bits) {
    return this.kin.constraintNames.filter((_, c) => bits & (1 << c));
  }

  /**
   * One cycle of the gait (`samples` instants; 1 s when the frequency is 0): the joint series of
   * every vertebra in degrees and the feasibility report in degrees.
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
      theta: Float64Array.from(run.theta, toDeg), // NaN where a leg cannot reach
      valid: run.valid,
      boundaryDistance: Float64Array.from(run.boundaryDistance, toDeg),
      report: swimReportToUi(run.report),
    };
  }

  /**
   * The eel at time t (seconds), for drawing: world poses of the wrists (metres, z along the
   * body at rest; rotations row-major), each vertebra's parts in its own frame (design units),
   * validity, joints and tilt-and-torsion in degrees.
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
      bendsDeg: Float64Array.from(f.bends, toDeg),
      positions: f.positions,
      rotations: f.rotations,
      valid: f.valid,
      violations: f.violations,
      thetaDeg: Float64Array.from(f.theta, toDeg),
      tiltTorsionDeg: Float64Array.from(f.tiltTorsion, toDeg),
      knees: f.knees,
      tips: f.tips,
      fixedFromMobile: f.fixedFromMobile,
      headLength: this.body.headLength,
      tailLength: this.body.tailLength,
      spacing: this.body.spacing,
    };
  }
}
