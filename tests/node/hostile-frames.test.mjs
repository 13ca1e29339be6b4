// JS code that runs while the per-frame calls, stepFor's clock or optimizeDesign's onStep are
// served must never throw into wasm: a throw that unwinds through wasm frames leaves the
// handle borrowed and, a few thousand later, corrupts the module. Typed arrays are read and
// written through the intrinsic %TypedArray% accessors (their subclasses' and own getters never
// run, a Proxy is refused), the clock and the callback inside a JS try. Each hostile call is
// repeated past the count that used to corrupt the module, then the module and the handle are
// checked to still work.
import assert from "node:assert/strict";
import { test } from "node:test";
import { thrown, vertebra as v, withPerformance } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const flatLimits = new Float64Array(v.limitsToArray(limits));
const boom = () => {
  throw new Error("boom");
};

class ThrowingLength extends Float64Array {
  get length() {
    return boom();
  }
}
class ThrowingSet extends Float64Array {
  set() {
    return boom();
  }
}
const ownLength = (n) => {
  const a = new Float64Array(n);
  Object.defineProperty(a, "length", { get: boom });
  return a;
};
const proxied = (n) => new Proxy(new Float64Array(n), { get: boom });
const detached = (n) => {
  const a = new Float64Array(n);
  structuredClone(a.buffer, { transfer: [a.buffer] });
  return a;
};

/** The module still answers, and the handle is free to be freed. */
function healthy(handle) {
  assert.equal(v.presetDesign("parallel-axes").legs.length, 2);
  const d = v.Design.preset("orthogonal-axes");
  assert.equal(
    d.inverseKinematicsInto(flatLimits, new Float64Array([0.8, 0, 0]), new Float64Array(28)) > 0,
    true,
  );
  d.free();
  handle.free();
}

test("typed arrays with throwing getters or set are read and written by their contents", () => {
  const d = new v.Design(design);
  const want = new Float64Array(28);
  const n = d.inverseKinematicsInto(flatLimits, new Float64Array([0.8, 0.1, 0]), want);
  for (let i = 0; i < 3000; i++) {
    const ypr =
      i % 2 ? ThrowingLength.of(0.8, 0.1, 0) : ownLength(3).fill(0.1, 1, 2).fill(0.8, 0, 1);
    const out = i % 3 ? new ThrowingSet(28) : new ThrowingLength(28);
    assert.equal(d.inverseKinematicsInto(flatLimits, ypr, out), n);
    assert.deepEqual(Float64Array.from(out), want);
  }
  const out = new ThrowingSet(51);
  d.poseGeometryInto(new Float64Array([0.8, 0.1, 0, 0, 0, 0.8]), out);
  assert.ok(out.some((x) => x !== 0));
  healthy(d);
});

test("a Proxy or a detached array is refused as not a Float64Array, thousands of times", () => {
  const d = new v.Design(design);
  const ypr = new Float64Array([0.8, 0.1, 0]);
  for (let i = 0; i < 3000; i++) {
    const input = i % 2 ? proxied(3) : detached(3);
    assert.equal(
      thrown(() => d.inverseKinematicsInto(flatLimits, input, new Float64Array(28))).message,
      "ypr: must be a Float64Array of 3 numbers",
    );
    const out = i % 2 ? proxied(28) : detached(28);
    assert.equal(
      thrown(() => d.directKinematicsInto(flatLimits, ypr, out)).message,
      "out: must be a Float64Array of 28 numbers",
    );
    assert.match(thrown(() => d.checkPoseFlat(proxied(5), proxied(6))).message, /^limits: /);
  }
  healthy(d);
});

test("Eel.frameInto writes into a subclass whose set throws, refuses a Proxy", () => {
  const eel = new v.Eel(design, limits);
  const n = eel.frameInto(0.1, new Float64Array(47 * 10));
  const want = new Float64Array(47 * n);
  eel.frameInto(0.1, want);
  for (let i = 0; i < 2000; i++) {
    const out = new ThrowingSet(47 * n);
    eel.frameInto(0.1, out);
    assert.deepEqual(Float64Array.from(out), want);
    assert.match(thrown(() => eel.frameInto(0.1, proxied(47 * n))).message, /^out: must be/);
  }
  healthy(eel);
});

test("stepFor: a clock that throws at once is one Error; later, it ends the time slice", () => {
  const options = { rays: 8, torsionStep: 0.2 };
  for (let i = 0; i < 3000; i++) {
    const w = new v.Workspace(design, limits, options);
    assert.equal(
      thrown(() => withPerformance({ now: boom }, () => w.stepFor(1000))).message,
      "performance.now: threw or gave no finite number of milliseconds",
    );
    assert.equal(w.progress().slices, 0);
    let readings = 0;
    const clock = { now: () => (readings++ ? boom() : 0) };
    assert.equal(withPerformance(clock, () => w.stepFor(1000)).length, 1);
    assert.equal(
      withPerformance({ now: () => "soon" }, () => thrown(() => w.stepFor(5))).message.startsWith(
        "performance.now:",
      ),
      true,
    );
    // Not left busy: the next call computes (the sweep's second slice).
    w.step();
    assert.equal(w.progress().slices, 2);
    w.free();
  }
  healthy(new v.Design(design));
});

test("optimizeDesign: an onStep error whose message cannot be read is described, not rethrown raw", () => {
  const spec = {
    bounds: [{ param: "coneLimit", min: 0.5, max: 0.9 }],
    goal: "volume",
    starts: 1,
    maxEvaluations: 2,
  };
  const coarse = { workspace: { rays: 8, torsionStep: 0.5 }, radialSamples: 1 };
  const unreadable = () => {
    const e = new Error("x");
    Object.defineProperty(e, "message", { get: boom });
    throw e;
  };
  const cases = [
    [unreadable, "onStep: an exception whose message could not be read"],
    [
      () => {
        throw { value: 5 };
      },
      "onStep: an exception without a message",
    ],
    [
      () => {
        throw new Proxy(new Error("p"), { get: boom });
      },
      "onStep: an exception whose message could not be read",
    ],
  ];
  const d = new v.Design(design);
  for (let i = 0; i < 300; i++) {
    const [f, message] = cases[i % cases.length];
    assert.equal(thrown(() => v.optimizeDesign(design, limits, spec, coarse, f)).message, message);
    assert.equal(thrown(() => d.optimizeDesign(limits, spec, coarse, f)).message, message);
  }
  healthy(d);
});
