// The .d.ts documents exactly the ranges the code enforces (issue 12): every numeric field of
// the option types whose doc states a range ("in [a, b]", "in (a, b]", "a whole number from a
// to b") is probed through the API at each finite bound, just inside (accepted) and just
// outside (rejected with an Error naming that field).
import assert from "node:assert/strict";
import { test } from "node:test";
import { declarations, thrown, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const defaults = v.defaultWorkspaceOptions();

// How each type is passed to the API: the argument's name and a call that validates it.
const probes = {
  WorkspaceOptions: [
    "options",
    (o) => new v.Workspace(design, limits, { rays: 3, torsionStep: Math.PI, ...o }).free(),
  ],
  MapOptions: ["options", (o) => v.torsionMap(design, limits, 0, { resolution: 1, ...o })],
  Limits: ["limits", (o) => v.checkPose(design, o, v.homeOrientation(design), [0, 0, Math.PI / 4])],
  Gait: ["gait", (o) => new v.Eel(design, limits, o).free()],
  Body: ["body", (o) => new v.Eel(design, limits, {}, o).free()],
  SwimOptions: [
    "options",
    (o) => v.swim(design, limits, {}, { vertebrae: 1 }, { duration: 0.01, rate: 1, ...o }),
  ],
};

// Fields that must be found with a range (so the test cannot pass on an empty parse).
const expected = {
  WorkspaceOptions: [
    "torsionStep",
    "rays",
    "tolerance",
    "starScanStep",
    "starScanExtent",
    "maxTorsion",
    "maxWork",
  ],
  MapOptions: ["resolution", "extent", "maxWork"],
  Limits: ["coneLimit", "kneeConeRotation", "rodClearance", "singularityMargin"],
  Gait: ["frequency", "wavelength", "tailAmplitude", "envelopeGrowth", "divePitch"],
  Body: ["vertebrae", "spacing", "headLength", "tailLength"],
  SwimOptions: ["duration", "rate", "maxWork"],
};

const f64 = new Float64Array(1);
const bits = new BigInt64Array(f64.buffer);
function nextUp(x) {
  if (x === 0) return Number.MIN_VALUE;
  f64[0] = x;
  bits[0] += x > 0 ? 1n : -1n;
  return f64[0];
}
const nextDown = (x) => -nextUp(-x);

function value(text) {
  const t = text.trim().replace("−", "-");
  if (t === "∞") return Infinity;
  if (t === "tolerance") return defaults.tolerance; // the default tolerance
  const pi = t.match(/^(-?)(\d*)π$/);
  if (pi) return (pi[1] ? -1 : 1) * (pi[2] ? Number(pi[2]) : 1) * Math.PI;
  const x = Number(t.replace(/\s/g, ""));
  assert.ok(Number.isFinite(x), `cannot read the bound ${JSON.stringify(text)}`);
  return x;
}

/** { type: { field: {lo, hi, loOpen, hiOpen, integer, doc} } } from vertebra.d.ts. */
function documentedRanges() {
  const out = {};
  for (const m of declarations().matchAll(/export interface (\w+) \{([\s\S]*?)\n\}/g)) {
    const [, type, body] = m;
    if (!(type in probes)) continue;
    out[type] = {};
    for (const f of body.matchAll(/\/\*\*([\s\S]*?)\*\/\s*(\w+)\??: number;/g)) {
      const doc = f[1].replace(/\s*\*\s*/g, " ").trim();
      const whole = doc.match(/a whole number from (\S+) to (\S+?)[.,;]?(\s|$)/);
      const real = doc.match(/in ([[(])([^,\]]+), ([^\])]+)([\])])/);
      if (whole) {
        out[type][f[2]] = { lo: value(whole[1]), hi: value(whole[2]), integer: true, doc };
      } else if (real) {
        out[type][f[2]] = {
          lo: value(real[2]),
          hi: value(real[3]),
          loOpen: real[1] === "(",
          hiOpen: real[4] === ")",
          doc,
        };
      }
    }
  }
  return out;
}

test("the .d.ts ranges are the ranges the API enforces", () => {
  const ranges = documentedRanges();
  for (const [type, fields] of Object.entries(expected)) {
    assert.deepEqual(
      Object.keys(ranges[type] ?? {}).sort(),
      [...fields].sort(),
      `${type}'s documented ranges`,
    );
  }
  let probed = 0;
  for (const [type, fields] of Object.entries(ranges)) {
    const [arg, call] = probes[type];
    for (const [field, r] of Object.entries(fields)) {
      // The budget's bounds are probed below: even a tiny job costs more than maxWork = 1.
      if (field === "maxWork") continue;
      const accept = (x) => {
        try {
          call({ [field]: x });
        } catch (e) {
          assert.fail(`${type}.${field} = ${x} should be accepted (doc: ${r.doc}): ${e.message}`);
        }
        probed++;
      };
      const reject = (x) => {
        const e = thrown(() => call({ [field]: x }));
        assert.ok(
          e.message.startsWith(`${arg}.${field}:`),
          `${type}.${field} = ${x} (doc: ${r.doc}): ${JSON.stringify(e.message)} should name ${arg}.${field}`,
        );
        probed++;
      };
      const step = r.integer ? [(x) => x - 1, (x) => x + 1] : [nextDown, nextUp];
      if (Number.isFinite(r.lo)) {
        if (r.loOpen) {
          reject(r.lo);
          accept(nextUp(r.lo));
        } else {
          accept(r.lo);
          reject(step[0](r.lo));
        }
      }
      if (Number.isFinite(r.hi)) {
        if (r.hiOpen) {
          reject(r.hi);
          accept(nextDown(r.hi));
        } else {
          accept(r.hi);
          reject(step[1](r.hi));
        }
      }
      if (/^0 \(off\) or/.test(r.doc)) accept(0);
    }
  }
  assert.ok(probed >= 80, `${probed} probes`);
  // maxWork: [1, 1e12] on every job; 1e12 is accepted, just outside either end is rejected.
  for (const type of ["WorkspaceOptions", "MapOptions", "SwimOptions"]) {
    const r = ranges[type].maxWork;
    assert.deepEqual([r.lo, r.hi, r.loOpen, r.hiOpen], [1, 1e12, false, false], type);
    const [arg, call] = probes[type];
    call({ maxWork: 1e12 });
    for (const x of [nextDown(1), nextUp(1e12)]) {
      const e = thrown(() => call({ maxWork: x }));
      assert.ok(e.message.startsWith(`${arg}.maxWork:`), `${type}.maxWork = ${x}: ${e.message}`);
    }
  }
});

test("{tolerance: 0.1} alone is accepted (the star-scan step's default follows it)", () => {
  const w = v.computeWorkspace(design, limits, { tolerance: 0.1, rays: 8, torsionStep: 0.5 });
  assert.ok(w.slices.length > 0);
  assert.equal(w.options.starScanStep, 0.1);
  const e = thrown(() =>
    v.computeWorkspace(design, limits, { tolerance: 0.1, starScanStep: 0.05 }),
  );
  assert.match(e.message, /^options\.starScanStep:/);
});
