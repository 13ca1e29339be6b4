// @ts-check
// The workspace (Figs. 18–21) in degrees: live torsion slices, torsion maps with their
// singularity loci, and the full sweep one slice at a time (the worker's `WorkspaceJob`).

import {
  DEG_AREA,
  degOrNull,
  float32Deg,
  float64Deg,
  listDeg,
  rangesDeg,
  toDeg,
  toRad,
  vec3Deg,
  wasm,
} from "./wasm.js";

/** @typedef {import("./poses.js").Kinematics} Kinematics */
/** @typedef {import("vertebra-wasm").SliceData} SliceData */
/** @typedef {import("vertebra-wasm").ConstraintName} ConstraintName */
/** @typedef {import("vertebra-wasm").WorkspaceOptions} WorkspaceOptions */
/** @typedef {import("vertebra-wasm").Surface} Surface */
/** @typedef {import("vertebra-wasm").Vec3} Vec3 */
/** @typedef {import("./wasm.js").Ranges} Ranges */
/** @typedef {[number, number]} Point2 */

/**
 * One boundary point of a slice, degrees; `bound` names the constraint that stops its ray
 * (null when the ray reaches tilt = 180°).
 * @typedef {{ x: number, y: number, azimuth: number, tilt: number, bound: ConstraintName | null }} SlicePoint
 */

/**
 * A slice for the plots, degrees (area in square degrees), rays as {@link SlicePoint}s.
 * @typedef {{
 *   torsion: number, center: Point2, centerJoints: Vec3, starShaped: boolean,
 *   nonStarRays: number[], points: SlicePoint[], joints: number[], area: number, centroid: Point2,
 * }} SliceUi
 */

/**
 * A slice as typed arrays in degrees, to transfer from the worker; boundBy keeps the codes
 * (255 = none).
 * @typedef {{
 *   torsion: number, center: Point2, centerJoints: Vec3, starShaped: boolean, azimuth: Float64Array,
 *   tilt: Float64Array, x: Float64Array, y: Float64Array, boundBy: Uint8Array, joints: Float64Array,
 * }} CompactSlice
 */

/** The singularity loci of a plane, degrees: polylines of [x, y], cos pitch = 0 as points. @typedef {{ detA: Point2[][], detB: [Point2[][], Point2[][]], cosPitch: Point2[] }} LociUi */

/** The live slice: half the rays of the full workspace, a coarser tolerance (≈ 1 ms). */
export const LIVE_SLICE_OPTIONS = { rays: 180, tolerance: toRad(0.02) };

/**
 * A slice from the core (radians, typed arrays) in degrees, rays as {x, y, azimuth, tilt, bound}.
 * @param {SliceData} s @param {ConstraintName[]} names @returns {SliceUi}
 */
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
    center: listDeg(s.center),
    centerJoints: listDeg(s.centerJoints),
    starShaped: s.starShaped,
    nonStarRays: Array.from(s.nonStarRays),
    points,
    joints: Array.from(s.joints, toDeg),
    area: s.area * DEG_AREA,
    centroid: listDeg(s.centroid),
  };
}

/** @param {SliceData} s @returns {CompactSlice} */
function sliceCompact(s) {
  return {
    torsion: toDeg(s.torsion),
    center: listDeg(s.center),
    centerJoints: listDeg(s.centerJoints),
    starShaped: s.starShaped,
    azimuth: float64Deg(s.azimuth),
    tilt: float64Deg(s.tilt),
    x: float64Deg(s.x),
    y: float64Deg(s.y),
    boundBy: Uint8Array.from(s.boundBy),
    joints: float64Deg(s.joints),
  };
}

/** The buffers of compact slices, to transfer them from the worker. @param {CompactSlice[]} slices */
export function sliceBuffers(slices) {
  return slices.flatMap((s) =>
    [s.azimuth, s.tilt, s.x, s.y, s.boundBy, s.joints].map((a) => a.buffer),
  );
}

/**
 * One torsion slice of the workspace (Figs. 19–20) traced from `centerDeg`, in degrees; null
 * when the centre itself is not a valid pose.
 * @param {Kinematics} kin @param {number} torsionDeg @param {Point2} centerDeg
 * @param {WorkspaceOptions} options
 * @returns {SliceUi | null}
 */
export function slice(kin, torsionDeg, centerDeg, options) {
  const s = kin.handle.workspaceSlice(
    kin.limits,
    toRad(torsionDeg),
    /** @type {Point2} */ (centerDeg.map(toRad)),
    options,
  );
  return s && sliceToUi(s, kin.constraintNames);
}

/**
 * The per-cell map of one torsion plane, degrees: det A and 1/κ(J⁻¹) (NaN where a leg cannot
 * reach), cells centred at (x0 + i·dx, y0 + j·dy), row-major with y growing with the row. The
 * extent is at most 180° (the tilt cap: the core's range, a plot that zooms out past it to show
 * a large tilt gets the whole plane).
 * @param {Kinematics} kin @param {number} torsionDeg @param {number} plotExtentDeg @param {number} resolution
 */
export function torsionMap(kin, torsionDeg, plotExtentDeg, resolution) {
  const extentDeg = Math.min(plotExtentDeg, 180);
  const m = kin.handle.torsionMap(kin.limits, toRad(torsionDeg), {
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
    loci: singularLoci(kin, torsionDeg, extentDeg, resolution),
  };
}

/**
 * The singularity loci of one torsion plane on the map's grid, degrees: det A = 0 and
 * det B = 0 (B₁₁ = 0, B₂₂ = 0 as polylines of [x, y], cos pitch = 0 as points); the extent
 * at most 180°, as torsionMap's.
 * @param {Kinematics} kin @param {number} torsionDeg @param {number} extentDeg @param {number} resolution
 * @returns {LociUi}
 */
export function singularLoci(kin, torsionDeg, extentDeg, resolution) {
  const l = kin.handle.singularLoci(kin.limits, toRad(torsionDeg), {
    resolution,
    extent: toRad(Math.min(extentDeg, 180)),
    center: [0, 0],
  });
  /** @param {Point2[][]} ls */
  const lines = (ls) => ls.map((line) => line.map(listDeg));
  return {
    detA: lines(l.detA),
    detB: [lines(l.detB[0]), lines(l.detB[1])],
    cosPitch: l.cosPitch.map(listDeg),
  };
}

/** Wraps the core's incremental `Workspace`; everything it returns is in degrees. */
export class WorkspaceJob {
  /** @param {Kinematics} kin @param {WorkspaceOptions} options */
  constructor(kin, options) {
    this.names = kin.constraintNames;
    this.handle = kin.handle.workspace(kin.limits, options);
  }

  /** Computes one more slice; false when the sweep is over. */
  step() {
    return this.handle.step() !== null;
  }

  progress() {
    const p = this.handle.progress();
    return { ...p, torsion: degOrNull(p.torsion) };
  }

  result() {
    const r = this.handle.result();
    return {
      // Compact (typed arrays, degrees) so the worker can transfer them without a copy.
      slices: r.slices.map(sliceCompact),
      constraintNames: this.names,
      torsionRange: r.torsionRange ? listDeg(r.torsionRange) : null,
      jointRanges: rangesDeg(r.jointRanges),
      jointRangesFromHome: rangesDeg(r.jointRangesFromHome),
      homeJoints: vec3Deg(r.homeJoints),
      starShaped: r.starShaped,
      stopUp: r.stopUp,
      stopDown: r.stopDown,
    };
  }

  /** A surface as positions in degrees and triangle indices. @param {Surface} surface */
  mesh(surface) {
    const m = this.handle.mesh(surface);
    return {
      positions: float32Deg(m.positions),
      indices: Uint32Array.from(m.indices),
    };
  }

  /**
   * Both displayed surfaces, the core's meshes at `samples` points per slice: positions in
   * degrees and normals as Float32Array (ready for WebGL), indices as Uint32Array.
   * @param {number} samples
   */
  displayMeshes(samples) {
    return this.handle.displayMeshesDeg(samples);
  }

  /** A surface with its positions in degrees at full precision (for the CAD downloads). @param {Surface} surface */
  meshDeg(surface) {
    const m = this.handle.mesh(surface);
    return { positions: float64Deg(m.positions), indices: Uint32Array.from(m.indices) };
  }

  /** The surface as ASCII STL or OBJ text in the core's units (radians; see meshText). @param {Surface} surface @param {string} format */
  text(surface, format) {
    return format === "stl"
      ? this.handle.stl(surface, `vertebra_${surface}`)
      : this.handle.obj(surface);
  }

  free() {
    this.handle.free();
  }
}
