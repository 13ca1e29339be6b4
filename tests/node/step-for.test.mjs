// Workspace.stepFor(ms): slices until a millisecond budget of the global scope's
// performance.now() is used (the clock a worker time-slices with). A fake clock that advances
// 1 ms per reading makes the count exact; the slices are the ones step() gives, in order.
import assert from "node:assert/strict";
import { test } from "node:test";
import { vertebra as v, withPerformance } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const options = { rays: 36, torsionStep: 0.1 };

test("stepFor reads globalThis.performance: a 3 ms budget at 1 ms per reading is 3 slices", () => {
  const w = new v.Workspace(design, limits, options);
  const reference = new v.Workspace(design, limits, options);
  let t = 0;
  const slices = withPerformance({ now: () => t++ }, () => w.stepFor(3));
  assert.equal(slices.length, 3);
  for (const s of slices) assert.deepEqual(s, reference.step());
  assert.equal(w.progress().slices, 3);
});

test("stepFor: at least one slice per call, the rest with a large budget, then []", () => {
  const w = new v.Workspace(design, limits, options);
  assert.equal(w.stepFor(0).length, 1);
  const rest = w.stepFor(1e9);
  const total = w.progress();
  assert.equal(total.done, true);
  assert.equal(rest.length + 1, total.slices);
  assert.deepEqual(w.stepFor(1e9), []);
  assert.equal(w.done(), true);
  assert.equal(w.result().slices.length, v.computeWorkspace(design, limits, options).slices.length);
});

test("stepFor: ms must be a finite number ≥ 0; no performance clock is an Error", () => {
  const w = new v.Workspace(design, limits, options);
  for (const bad of [-1, Number.NaN, Number.POSITIVE_INFINITY, "5", null, undefined]) {
    assert.throws(() => w.stepFor(bad), /^Error: ms: /, String(bad));
  }
  assert.throws(
    () => withPerformance(undefined, () => w.stepFor(1)),
    /^Error: performance: the global scope has no performance clock$/,
  );
  assert.equal(w.progress().slices, 0);
});
