// explore/api.js keeps one validated `Design` handle per design (by its JSON) and frees the
// least recently used; a design JSON.stringify cannot write (a getter that throws, a BigInt, a
// cycle) is read by the core's bounded reader instead: refused with the field's name, or, valid
// after all, used for the one call and freed (no handle left for the finalizer to find).
import assert from "node:assert/strict";
import { test } from "node:test";
import { v } from "./page-wasm.mjs";

const api = await import("../../web/src/explore/api.js");

// Every `free()` of a Design handle, counted.
let freed = 0;
const free = v.Design.prototype.free;
v.Design.prototype.free = function () {
  freed++;
  return free.call(this);
};

const spec = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const sweep = { param: "coneLimit", from: 0.5, to: 0.7, steps: 3 };
const want = v.sweepPlan(spec, limits, sweep);

/** `spec` whose `legs` getter throws the first time it is read (JSON.stringify's read). */
function throwsOnce() {
  let reads = 0;
  return {
    get legs() {
      if (reads++ === 0) throw new Error("not now");
      return spec.legs;
    },
    home: spec.home,
  };
}

test("a design JSON cannot write but the core reads is used once and freed", () => {
  for (let k = 0; k < 3; k++) {
    const before = freed;
    assert.deepStrictEqual(api.sweepPlan(throwsOnce(), limits, sweep), want);
    assert.equal(freed, before + 1, "the uncached handle is freed");
  }
});

test("one the core refuses too throws naming the field, with no handle made", () => {
  const before = freed;
  const bad = { ...spec, legs: [{ ...spec.legs[0], crankLength: 10n }, spec.legs[1]] };
  assert.throws(
    () => api.sweepPlan(bad, limits, sweep),
    /^Error: design\.legs\[0\]\.crankLength: /,
  );
  const cyclic = { ...spec };
  cyclic.home = { yaw: 0, pitch: 0, roll: 0, self: cyclic };
  assert.throws(() => api.sweepPlan(cyclic, limits, sweep), /^Error: design\.home\./);
  assert.equal(freed, before);
});

test("plain designs are cached: the same handle again, the oldest freed past eight", () => {
  assert.deepStrictEqual(api.sweepPlan(spec, limits, sweep), want);
  const before = freed;
  for (let k = 0; k < 3; k++) api.sweepPlan(spec, limits, sweep);
  assert.equal(freed, before, "a cached handle is not freed after its call");
  for (let k = 0; k < 9; k++) {
    const d = { ...spec, legs: [{ ...spec.legs[0], crankLength: 1 + k / 100 }, spec.legs[1]] };
    api.sweepPlan(d, limits, sweep);
  }
  assert.ok(freed >= before + 2, `evicted handles are freed (${freed - before})`);
});

test("the cache key is the design the handle holds: toJSON or a changing getter cannot mix them", () => {
  const coarse = { workspace: { rays: 12, torsionStep: 0.3 }, radialSamples: 1 };
  const volume = (d) => api.designMetrics(d, limits, coarse).volume;
  const other = v.presetDesign("orthogonal-axes");
  const [mine, theirs] = [spec, other].map((d) => v.designMetrics(d, limits, coarse).volume);
  assert.notEqual(mine, theirs);
  // A spec whose JSON is another design's: measured as its JSON says, under that JSON's key.
  const disguised = structuredClone(spec);
  Object.defineProperty(disguised, "toJSON", { value: () => other });
  assert.equal(volume(disguised), theirs);
  assert.equal(volume(other), theirs);
  assert.equal(volume(spec), mine);
  // Legs that differ on every read: the handle holds what JSON.stringify read.
  let reads = 0;
  const shifty = {
    get legs() {
      return reads++ % 2 ? spec.legs : other.legs;
    },
    home: other.home,
  };
  assert.equal(volume(shifty), theirs);
  assert.equal(volume(spec), mine);
  assert.equal(volume(other), theirs);
  // A NaN is named as a NaN (JSON would write null), and nothing is cached for it.
  const nan = { ...spec, legs: [{ ...spec.legs[0], crankLength: Number.NaN }, spec.legs[1]] };
  assert.throws(() => volume(nan), /^Error: design\.legs\[0\]\.crankLength: .*finite/);
});
