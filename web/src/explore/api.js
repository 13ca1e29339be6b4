// @ts-check
// The page's one door to the core's explorations (crate::explore through the `Design` handle's
// methods of binding/src/explore.rs, one handle per design: `withHandle`): the calls, and the
// conversions to what the page shows (degrees, deg³, percent). Used by the exploration worker
// (worker.js) and the views.

import init, * as wasm from "vertebra-wasm";
// Degrees at the edges, by the facade's one conversion (kinematics/wasm.js brings no three.js).
import { DEG_VOLUME, toDeg, toRad } from "../kinematics/wasm.js";
import { PAGE_RESOLUTION } from "./saved-store.js";

let ready = null;
/** Instantiates the wasm module once (in the page it is already; in a worker, here). */
export function load() {
  ready ??= init().then(() => wasm.exploreCatalog());
  return ready;
}

/**
 * The comparison's resolution: the 3D workspace view's (the paper's: 360 rays, 1° slices, the
 * star-shape scan on, saved-store.js PAGE_RESOLUTION), so its torsion and joint ranges are the
 * ones that view shows. Spelled out: a workspace's missing fields would be the explorations'
 * coarser defaults.
 */
export const COMPARE_OPTIONS = { workspace: { ...PAGE_RESOLUTION }, maxWork: 1e9 };
/** Sweeps and the search measure each design as `vertebra sweep`/`optimize` do by default. */
export const SWEEP_OPTIONS = {};
/** The search's budget: its `maxEvaluations` designs at the default resolution. */
export const OPTIMIZE_OPTIONS = { maxWork: 1e10 };

export const presetDesign = (name) => wasm.presetDesign(name);
/** The core's validation of outside input (saved designs, design files): Errors name the field. */
export const CHECK = {
  design: (d) => {
    // Not cached: outside input is read once, by the core's bounded reader.
    const handle = new wasm.Design(d);
    try {
      return handle.spec();
    } finally {
      handle.free();
    }
  },
  limits: (l) => wasm.validateLimits(l),
};
/**
 * The validated `Design` handles of the designs seen lately, by their JSON: a job (a sweep's
 * steps, a comparison's redraws) names the same design again and again, and each call then
 * skips re-validating it. The least recently used handle is freed past `HANDLES` designs.
 */
const HANDLES = 8;
/** @type {Map<string, import("vertebra-wasm").Design>} */
const handles = new Map();
/**
 * `use(handle)` with the handle of a design spec (validated the first time: an invalid one
 * throws, naming the field), cached by the spec's JSON. The spec is read once, by
 * JSON.stringify, and the handle is made from that JSON's plain copy, so the cache key is the
 * design the handle holds (a `toJSON` or a getter that answers differently on each read cannot
 * file one design under another's key). A spec JSON.stringify cannot write (a getter that
 * throws, a BigInt, a cycle) is read by the core's bounded reader instead, which names the
 * field it cannot read; valid after all, its handle serves this one call and is freed.
 * @template T
 * @param {import("vertebra-wasm").DesignSpec} design
 * @param {(handle: import("vertebra-wasm").Design) => T} use
 * @returns {T}
 */
export function withHandle(design, use) {
  let key;
  try {
    key = JSON.stringify(design);
  } catch {
    key = undefined;
  }
  if (key === undefined) return once(design, use);
  let handle = handles.get(key);
  if (handle) {
    handles.delete(key);
  } else {
    try {
      handle = new wasm.Design(JSON.parse(key));
    } catch {
      // JSON's copy refused: the spec itself names its field (a NaN, which JSON writes as
      // null), or, valid after all (a toJSON of its own), serves this one call.
      return once(design, use);
    }
    if (handles.size >= HANDLES) {
      const [oldest, old] = handles.entries().next().value;
      handles.delete(oldest);
      old.free();
    }
  }
  handles.set(key, handle);
  return use(handle);
}

/** `use(handle)` with a handle made for this one call, then freed. */
function once(design, use) {
  const handle = new wasm.Design(design);
  try {
    return use(handle);
  } finally {
    handle.free();
  }
}

export const designMetrics = (design, limits, options) =>
  withHandle(design, (h) => h.designMetrics(limits, options));
export const sweepPlan = (design, limits, spec) =>
  withHandle(design, (h) => h.sweepPlan(limits, spec));
export const sweepPoint = (design, limits, param, value, options) =>
  withHandle(design, (h) => h.sweepPoint(limits, param, value, options));
export const optimizeDesign = (design, limits, spec, options, onStep) =>
  withHandle(design, (h) => h.optimizeDesign(limits, spec, options, onStep));
/** One torsion slice of a design (the cross-section's rays), boundary points in degrees. */
export function section(design, limits, torsionDeg) {
  const options = { rays: 180, tolerance: toRad(0.02) };
  const s = withHandle(design, (h) => h.workspaceSlice(limits, toRad(torsionDeg), [0, 0], options));
  return s && Array.from(s.x, (x, k) => [toDeg(x), toDeg(s.y[k])]);
}

/** The metrics the page plots and maximises, with their labels and units on screen. */
export const METRICS = {
  torsionRange: { label: "torsion range (°)", value: (m) => toDeg(m.torsionSpan) },
  volume: { label: "volume (deg³)", value: (m) => m.volumeDeg3 },
  so3Fraction: { label: "share of SO(3) (%)", value: (m) => 100 * m.so3Fraction },
  meanDexterity: { label: "mean 1/κ(J⁻¹)", value: (m) => m.meanDexterity },
  minDexterity: { label: "min 1/κ(J⁻¹)", value: (m) => m.minDexterity },
  minAbsDetA: { label: "min |det A|", value: (m) => m.minAbsDetA },
  envelopeMargin: { label: "swimming-envelope margin", value: (m) => m.envelope.margin },
};

/** A parameter's value as the page shows it (angles in degrees) and back. */
export const paramToUi = (param, v) => (param.angle ? toDeg(v) : v);
export const paramFromUi = (param, v) => (param.angle ? toRad(v) : v);

/** Joint and torsion ranges of metrics in degrees ([lo, hi] pairs, null when absent). */
export const rangeDeg = (r) => (r ? [toDeg(r[0]), toDeg(r[1])] : null);

/** A goal's value from the core (radians, rad³, fractions) as the page shows it. */
export function goalToUi(goal, v) {
  if (v === null || v === undefined) return null;
  if (goal === "torsionRange") return toDeg(v);
  if (goal === "volume") return v * DEG_VOLUME;
  if (goal === "so3Fraction") return 100 * v;
  return v;
}
