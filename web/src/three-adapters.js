// @ts-check
// The core's arrays as three.js objects, for the viewports (scene.js, space.js, swim/eel.js).
// The core's frame is the paper's (z up) and so is every scene here: each camera sets
// camera.up = (0, 0, 1) (createViewport), so no axis swap is needed. What changes is the
// layout: the core's matrices are row-major (nested 3 × 3, or flat 9 per matrix), three.js
// stores column-major, and Matrix4.set takes row-major arguments.

import { Matrix4, Vector3 } from "three";

/** @typedef {import("vertebra-wasm").Vec3} Vec3 */
/** @typedef {import("vertebra-wasm").Mat3} Mat3 */
/** @typedef {import("vertebra-wasm").PoseGeometry} PoseGeometry */

/** A point or direction of the core (an [x, y, z] array, fixed frame) as a three.js vector. @param {ArrayLike<number>} a */
export const toVector3 = (a) => new Vector3(a[0], a[1], a[2]);

/** The 3-vector at `offset` of a flat array (x, y, z per entry). @param {ArrayLike<number>} a @param {number} offset */
export const vector3At = (a, offset) => new Vector3(a[offset], a[offset + 1], a[offset + 2]);

/** The core's row-major fixed_from_mobile as a three.js rotation matrix. @param {Mat3} m */
export function toMatrix4(m) {
  return rotationAt([...m[0], ...m[1], ...m[2]], 0);
}

/** The row-major 3 × 3 rotation at `offset` of a flat array (9 per matrix) as a Matrix4. @param {ArrayLike<number>} m @param {number} [o] */
export function rotationAt(m, o = 0) {
  return new Matrix4().set(
    m[o],
    m[o + 1],
    m[o + 2],
    0,
    m[o + 3],
    m[o + 4],
    m[o + 5],
    0,
    m[o + 6],
    m[o + 7],
    m[o + 8],
    0,
    0,
    0,
    0,
    1,
  );
}

/**
 * A pose's geometry (Kinematics.geometry: the core's arrays) as three.js objects in the Z-up
 * frame.
 * @param {PoseGeometry} g
 */
export function poseToThree(g) {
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
