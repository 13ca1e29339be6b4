// @ts-check
// Loading the wasm core, and units: the one place that converts between the core's radians and
// the page's degrees. The core works in radians, with row-major 3 × 3 matrices, in the paper's
// frame (z up, O at the wrist centre); the three.js side (three-adapters.js, beside scene.js)
// takes the core's arrays as they are.

import init, * as wasmModule from "vertebra-wasm";
import { DEG, toDeg, toRad } from "./units.js";

/** @typedef {import("vertebra-wasm").YawPitchRoll} YawPitchRoll */
/** @typedef {import("vertebra-wasm").TiltTorsion} TiltTorsion */
/** @typedef {import("vertebra-wasm").Limits} Limits */
/** @typedef {import("vertebra-wasm").Gait} Gait */
/** @typedef {import("vertebra-wasm").Vec3} Vec3 */
/** @typedef {[[number, number], [number, number], [number, number]]} Ranges */

/**
 * Limits as the UI shows them: the cone half-angle and the knee-cone rotation in degrees,
 * lengths in design units.
 * @typedef {{
 *   coneLimitDeg: number,
 *   baseClearance: number,
 *   rodClearance: number,
 *   singularityMargin: number,
 *   kneeConeRotationDeg?: number,
 * }} LimitsUi
 */

/**
 * The gait as the UI shows it: amplitudes in degrees, the rest as the core has it.
 * @typedef {{
 *   frequency: number,
 *   wavelength: number,
 *   tailAmplitudeDeg: number,
 *   envelopeGrowth: number,
 *   direction: import("vertebra-wasm").SwimDirection,
 *   divePitchDeg: number,
 *   rollCompensation: boolean,
 * }} GaitUi
 */

/** The package's exports (a plain object, so the call-counting test hook can wrap them). */
export const wasm = { ...wasmModule };

/** @type {Promise<unknown> | null} */
let ready = null;

/** Loads and instantiates the wasm module once. */
export function loadWasm() {
  ready ??= init().then((module) => {
    const scope = /** @type {any} */ (globalThis);
    if (scope.__vertebraCountCalls === true) scope.__vertebraCalls = countCalls();
    return module;
  });
  return ready;
}

/**
 * Test hook (set `globalThis.__vertebraCountCalls = true` before the page loads, as the browser
 * tests' init script does): counts every call of the package's free functions (`wasm.name`) and
 * of the `Design` and `Eel` handles' methods (`Design.name`) by name, so a test can see which
 * wasm calls a frame makes (the flat ones, not the object API).
 * @returns {Record<string, number>}
 */
function countCalls() {
  /** @type {Record<string, number>} */
  const calls = {};
  const table = /** @type {Record<string, unknown>} */ (wasm);
  for (const [key, f] of /** @type {[string, any][]} */ (Object.entries(wasmModule))) {
    // Functions only: the classes (a prototype with free) are counted method by method below.
    if (typeof f !== "function" || key === "default" || f.prototype?.free) continue;
    const label = `wasm.${key}`;
    calls[label] = 0;
    table[key] = (...args) => {
      calls[label]++;
      return f(...args);
    };
  }
  for (const [name, cls] of [
    ["Design", wasm.Design],
    ["Eel", wasm.Eel],
  ]) {
    const proto = /** @type {any} */ (cls).prototype;
    for (const key of Object.getOwnPropertyNames(proto)) {
      const d = Object.getOwnPropertyDescriptor(proto, key);
      if (key === "constructor" || key === "free" || typeof d?.value !== "function") continue;
      const method = d.value;
      const label = `${name}.${key}`;
      calls[label] = 0;
      proto[key] = function (...args) {
        calls[label]++;
        return method.apply(this, args);
      };
    }
  }
  return calls;
}

// The unit factors: defined in units.js (no imports, for pure modules), exported here.
export { DEG, DEG_AREA, DEG_VOLUME, toDeg, toRad } from "./units.js";

/** @param {number | null | undefined} x radians, or none (the core sends none as null) */
export const degOrNull = (x) => (x === null || x === undefined ? null : toDeg(x));

/** @param {YawPitchRoll} o @returns {YawPitchRoll} */
export const yprDeg = (o) => ({ yaw: toDeg(o.yaw), pitch: toDeg(o.pitch), roll: toDeg(o.roll) });
/** @param {YawPitchRoll} o @returns {YawPitchRoll} */
export const yprRad = (o) => ({ yaw: toRad(o.yaw), pitch: toRad(o.pitch), roll: toRad(o.roll) });
/** @param {TiltTorsion} o @returns {TiltTorsion} */
export const ttDeg = (o) => ({
  azimuth: toDeg(o.azimuth),
  tilt: toDeg(o.tilt),
  torsion: toDeg(o.torsion),
});
/** @param {TiltTorsion} o @returns {TiltTorsion} */
export const ttRad = (o) => ({
  azimuth: toRad(o.azimuth),
  tilt: toRad(o.tilt),
  torsion: toRad(o.torsion),
});
/** @param {ArrayLike<number>} a @returns {Vec3} */
export const vec3Deg = (a) => /** @type {Vec3} */ (Array.from(a, toDeg));
/** @param {ArrayLike<number>} a @returns {Vec3} */
export const vec3Rad = (a) => /** @type {Vec3} */ (Array.from(a, toRad));
/** @template {number[]} T @param {T} a @returns {T} */
export const listDeg = (a) => /** @type {T} */ (a.map(toDeg));
// Radians to degrees as plain loops, `a[i] / DEG` (the same numbers as toDeg): V8's
// TypedArray.from with a map function costs about 80 times more (tens of ms per workspace).
/** @param {ArrayLike<number>} a */
export const float64Deg = (a) => {
  const out = new Float64Array(a.length);
  for (let i = 0; i < a.length; i++) out[i] = a[i] / DEG;
  return out;
};
/** @param {ArrayLike<number>} a */
export const float32Deg = (a) => {
  const out = new Float32Array(a.length);
  for (let i = 0; i < a.length; i++) out[i] = a[i] / DEG;
  return out;
};
/** [min, max] pairs in degrees; null stays null. @param {Ranges | null} r @returns {Ranges | null} */
export const rangesDeg = (r) =>
  r ? /** @type {Ranges} */ (r.map((pair) => pair.map(toDeg))) : null;

/** @param {Limits} l @returns {LimitsUi} */
export function limitsToUi(l) {
  return {
    coneLimitDeg: toDeg(l.coneLimit),
    baseClearance: l.baseClearance,
    rodClearance: l.rodClearance,
    singularityMargin: l.singularityMargin,
    kneeConeRotationDeg: toDeg(l.kneeConeRotation ?? 0),
  };
}

/** @param {LimitsUi} u @returns {Limits} */
export function limitsFromUi(u) {
  return {
    coneLimit: toRad(u.coneLimitDeg),
    baseClearance: u.baseClearance,
    rodClearance: u.rodClearance,
    singularityMargin: u.singularityMargin,
    kneeConeRotation: toRad(u.kneeConeRotationDeg ?? 0),
  };
}

/** @param {Gait} g @returns {GaitUi} */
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

/** @param {GaitUi} u @returns {Gait} */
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
