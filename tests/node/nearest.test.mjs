// nearestInverse / nearestDirect, free and on the Design handle, reproduce the core's
// continuity rule (tests/vectors/nearest.json, written by the native core:
// crate/tests/nearest_vectors.rs) and reject bad lists with an Error naming the field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { vertebra as v, vectors } from "./helpers.mjs";

const { cases } = vectors("nearest.json");
const limits = v.defaultLimits();

test("nearest solutions equal the core's vectors (free and handle)", () => {
  let checked = 0;
  for (const [c, k] of cases.map((c, k) => [c, k])) {
    const d = v.Design.preset(c.design);
    const inverse = d.inverseKinematics(limits, c.orientation);
    const direct = d.directKinematics(limits, c.theta);
    c.previousTheta.forEach((p, i) => {
      const want = c.inverseNearest[i];
      assert.equal(v.nearestInverse(inverse, p), want, `case ${k} inverse ${i}`);
      assert.equal(d.nearestInverse(inverse, p), want, `case ${k} inverse ${i} (handle)`);
      checked++;
    });
    c.previousOrientation.forEach((p, i) => {
      const want = c.directNearest[i];
      assert.equal(v.nearestDirect(direct, p), want, `case ${k} direct ${i}`);
      assert.equal(d.nearestDirect(direct, p), want, `case ${k} direct ${i} (handle)`);
      checked++;
    });
    d.free();
  }
  assert.ok(checked > 700, `${checked} checks`);
});

test("an empty list has no nearest solution: null", () => {
  assert.equal(v.nearestInverse([], [0, 0, 0]), null);
  assert.equal(v.nearestDirect([], { yaw: 0, pitch: 0, roll: 0 }), null);
});

test("bad lists and previous values throw an Error naming the field", () => {
  const theta = [0.1, 0.2, 0.3];
  const ypr = { yaw: 0, pitch: 0, roll: 0 };
  const cases = [
    [() => v.nearestInverse(null, theta), /^solutions: /],
    [() => v.nearestInverse([{ theta: [0, 0] }], theta), /^solutions\[0\]\.theta: /],
    [() => v.nearestInverse([{ theta: [0, Number.NaN, 0] }], theta), /^solutions\[0\]\.theta/],
    [() => v.nearestInverse([{ valid: true }], theta), /^solutions\[0\]: missing field `theta`/],
    [() => v.nearestInverse([{ theta }], [0, 0]), /^previous: /],
    [() => v.nearestInverse([{ theta }], [0, Number.POSITIVE_INFINITY, 0]), /^previous\[1\]: /],
    [() => v.nearestDirect([{ orientation: { yaw: 0 } }], ypr), /^solutions\[0\]\.orientation/],
    [() => v.nearestDirect([{ orientation: ypr }], { yaw: 0, pitch: 0 }), /^previous: /],
  ];
  for (const [f, pattern] of cases)
    assert.throws(f, (e) => e instanceof Error && pattern.test(e.message));
});
