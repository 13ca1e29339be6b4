// The three.js adapters (web/src/three-adapters.js): the core's row-major matrices (nested 3 × 3
// or flat, 9 per matrix) become three.js's column-major Matrix4 with the same action on vectors,
// flat vector arrays are read at their offsets, and a pose's geometry keeps every point.
import assert from "node:assert/strict";
import { test } from "node:test";
import {
  poseToThree,
  rotationAt,
  toMatrix4,
  toVector3,
  vector3At,
} from "../../web/src/three-adapters.js";

// Rz(30°) Ry(20°), row-major: m[row][column].
const c = Math.cos;
const s = Math.sin;
const a = Math.PI / 6;
const b = Math.PI / 9;
const R = [
  [c(a) * c(b), -s(a), c(a) * s(b)],
  [s(a) * c(b), c(a), s(a) * s(b)],
  [-s(b), 0, c(b)],
];
const apply = (m, v) => [0, 1, 2].map((r) => m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2]);

test("toMatrix4 acts on vectors as the core's row-major matrix does", () => {
  const m = toMatrix4(R);
  for (const v of [
    [1, 0, 0],
    [0, 1, 0],
    [0.3, -0.7, 2],
  ]) {
    // three.js applies elements column-major: x' = e[0] x + e[4] y + e[8] z, …
    const e = m.elements;
    const got = [0, 1, 2].map((r) => e[r] * v[0] + e[4 + r] * v[1] + e[8 + r] * v[2]);
    const want = apply(R, v);
    for (const [k, x] of got.entries()) {
      assert.ok(Math.abs(x - want[k]) < 1e-15, `${got} vs ${want}`);
    }
  }
  // Column-major storage: elements[4 * column + row].
  assert.equal(m.elements[4 * 1 + 0], R[0][1]);
  assert.equal(m.elements[4 * 0 + 1], R[1][0]);
  assert.deepEqual([m.elements[3], m.elements[7], m.elements[11], m.elements[15]], [0, 0, 0, 1]);
});

test("rotationAt reads the matrix at its offset of a flat array (9 per matrix)", () => {
  const flat = Float64Array.from([...Array(9).fill(7), ...R.flat()]);
  assert.deepEqual(rotationAt(flat, 9).elements, toMatrix4(R).elements);
  assert.deepEqual(rotationAt(R.flat()).elements, toMatrix4(R).elements);
});

test("vectors: toVector3 and vector3At keep x, y, z (z up: no axis swap)", () => {
  assert.deepEqual(toVector3([1, 2, 3]).toArray(), [1, 2, 3]);
  assert.deepEqual(vector3At(Float64Array.from([9, 9, 9, 4, 5, 6]), 3).toArray(), [4, 5, 6]);
});

test("poseToThree keeps every point of the core's geometry", () => {
  const p = (k) => [k, k + 0.5, -k];
  const g = {
    pivots: [p(1), p(2)],
    axes: [p(3), p(4)],
    knees: [p(5), p(6)],
    tips: [p(7), p(8)],
    leg3Axes: [p(9), p(10), p(11)],
    kneeConeAxes: [p(12), p(13)],
    platformNormal: p(14),
    fixedFromMobile: R,
  };
  const t = poseToThree(g);
  for (const key of ["pivots", "axes", "knees", "tips", "leg3Axes", "kneeConeAxes"]) {
    assert.deepEqual(
      t[key].map((v) => v.toArray()),
      g[key],
      key,
    );
  }
  assert.deepEqual(t.platformNormal.toArray(), g.platformNormal);
  assert.deepEqual(t.rotation.elements, toMatrix4(R).elements);
});
