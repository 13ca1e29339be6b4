// The page's axis ticks (the sweep chart, the 3D views): 1, 2, 5 × 10ⁿ steps, and labels with one
// number of decimals per axis (a sweep's volume axis read "0.00" beside "50000", its c axis "-1.40"
// beside "-0.800"; a 3D axis with a 0.2° step would have read "0.6000000000000001").
import assert from "node:assert/strict";
import { test } from "node:test";
import { niceStep, tickLabels, ticks } from "../../web/src/ticks.js";

test("ticks and niceStep step by 1, 2 or 5 × 10ⁿ and cover the range", () => {
  const near = (a, b) => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) < 1e-12);
  assert.deepEqual(ticks(0, 91000), [0, 20000, 40000, 60000, 80000]);
  assert.ok(near(ticks(-1.5, -0.5), [-1.4, -1.2, -1, -0.8, -0.6]), String(ticks(-1.5, -0.5)));
  assert.ok(near(ticks(0.003, 0.0071), [0.003, 0.004, 0.005, 0.006, 0.007]));
  assert.deepEqual(ticks(2, 2), [2]);
  assert.deepEqual([0.9, 1, 1.1, 4, 40, 0.03].map(niceStep), [1, 1, 2, 5, 50, 0.05]);
});

test("every label of an axis has the decimals its step needs", () => {
  assert.deepEqual(tickLabels(ticks(0, 91000)), ["0", "20000", "40000", "60000", "80000"]);
  assert.deepEqual(tickLabels(ticks(-1.5, -0.5)), ["-1.4", "-1.2", "-1.0", "-0.8", "-0.6"]);
  assert.deepEqual(tickLabels([0, 0.05, 0.1]), ["0.00", "0.05", "0.10"]);
  assert.deepEqual(tickLabels([0, 0.25, 0.5]), ["0.00", "0.25", "0.50"]);
  assert.deepEqual(tickLabels([30]), ["30"]);
  assert.deepEqual(tickLabels([0]), ["0"]);
  assert.deepEqual(tickLabels([]), []);
  // The 3D views' ticks, k·step rounded as they place them: no float noise in the text.
  const step = 0.2;
  const placed = [0, 1, 2, 3, 4].map((k) => Math.round((k * step) / step) * step);
  assert.equal(`${placed[3]}`, "0.6000000000000001");
  assert.deepEqual(tickLabels(placed), ["0.0", "0.2", "0.4", "0.6", "0.8"]);
});
