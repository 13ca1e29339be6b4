// The exploration exports (crate/src/wasm/explore.rs): one design's measures, a sweep's plan
// and steps, the search; the same numbers as the core's workspace, gaps with their reason,
// errors naming the field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { cliJson, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const coarse = { workspace: { rays: 24, torsionStep: (5 * Math.PI) / 180 }, radialSamples: 2 };

test("designMetrics at the workspace's resolution has its torsion and joint ranges", () => {
  const m = v.designMetrics(design, limits, {
    workspace: v.defaultWorkspaceOptions(),
    maxWork: 1e9,
  });
  const w = v.computeWorkspace(design, limits);
  assert.deepEqual(m.torsionRange, w.torsionRange);
  assert.deepEqual(m.jointRanges, w.jointRanges);
  assert.equal(m.slices, w.slices.length);
  assert.ok(Math.abs(m.volumeDeg3 - m.volume * (180 / Math.PI) ** 3) < 1e-6 * m.volumeDeg3);
  assert.ok(m.so3Fraction > 0 && m.so3Fraction < 1);
  assert.ok(m.minDexterity <= m.meanDexterity && m.meanDexterity <= 1);
  assert.ok(Math.abs(m.boundBy.reduce((s, b) => s + b.share, 0) - 1) < 1e-12);
  // The catalog names every parameter and metric the page offers.
  const c = v.exploreCatalog();
  assert.ok(c.params.some((p) => p.name === "coneLimit" && p.limit && p.angle));
  assert.ok(c.params.some((p) => p.name === "leg2.c" && !p.limit));
  assert.deepEqual(c.metrics.slice(0, 2), ["torsionRange", "volume"]);
});

test("a workspace's missing fields are the explorations' defaults, as the CLI's flags are", () => {
  const defaults = v.exploreCatalog().options.workspace;
  const m = (o) => v.designMetrics(design, limits, o);
  assert.deepEqual(m({ workspace: {} }), m({}));
  assert.deepEqual(m({ workspace: { rays: 24 } }), m({ workspace: { ...defaults, rays: 24 } }));
  const cli = cliJson(["compare", "--rays", "24"]).rows[0];
  assert.equal(cli.name, "parallel-actuators");
  assert.equal(m({ workspace: { rays: 24 } }).volume, cli.volume_rad3);
});

test("a sweep step is the design measured alone, a leg that cannot reach home is a gap", () => {
  const plan = v.sweepPlan(design, limits, { param: "c", from: -1, to: -3, steps: 5 });
  assert.deepEqual(plan.values, [-1, -1.5, -2, -2.5, -3]);
  assert.equal(plan.baseValue, -1);
  const same = v.sweepPoint(design, limits, "c", -1, coarse);
  assert.deepEqual(same.metrics, v.designMetrics(design, limits, coarse));
  assert.deepEqual(same.design.legs, design.legs);
  const far = v.sweepPoint(design, limits, "c", -3, coarse);
  assert.equal(far.metrics, null);
  assert.equal(far.gap.field, "legs[0]");
  assert.match(far.gap.reason, /legs\[0\]/);
  // Tightening the cone never grows the torsion range or the volume.
  const tight = v.sweepPoint(design, limits, "coneLimit", limits.coneLimit / 2, coarse).metrics;
  const base = same.metrics;
  assert.ok(tight.torsionSpan <= base.torsionSpan && tight.volume <= base.volume);
});

test("optimizeDesign is at least as good as the base design, reports steps, stops on false", () => {
  const spec = {
    bounds: [{ param: "coneLimit", min: 0.5, max: 1.0 }],
    goal: "torsionRange",
    maxEvaluations: 12,
  };
  const steps = [];
  const r = v.optimizeDesign(design, limits, spec, coarse, (s) => {
    steps.push(s);
  });
  const base = v.designMetrics(design, limits, coarse).torsionSpan;
  assert.ok(r.metric >= base, `${r.metric} < ${base}`);
  assert.ok(r.evaluations <= 12 && r.values[0] >= 0.5 && r.values[0] <= 1.0);
  assert.equal(r.limits.coneLimit, r.values[0]);
  assert.equal(r.metrics.torsionSpan, r.metric);
  assert.ok(steps.length >= 1 && steps[0].iteration === 0);
  assert.equal(
    v.optimizeDesign(design, limits, spec, coarse, () => false),
    null,
  );
  assert.throws(() => v.optimizeDesign(design, limits, spec, coarse, 3), /^Error: onStep:/);
  assert.throws(
    () =>
      v.optimizeDesign(design, limits, spec, coarse, () => {
        throw new Error("stop");
      }),
    /onStep: stop/,
  );
});

test("bad arguments name their field", () => {
  assert.throws(() => v.sweepPoint(design, limits, "nope", 1), /^Error: param/);
  assert.throws(() => v.sweepPoint(design, limits, "c", Number.NaN), /^Error: value/);
  assert.throws(
    () => v.designMetrics(design, limits, { radialSamples: 0 }),
    /options\.radialSamples/,
  );
  assert.throws(
    () => v.designMetrics(design, limits, { workspace: { rays: 1 } }),
    /options\.workspace\.rays/,
  );
  assert.throws(
    () => v.sweepPlan(design, limits, { param: "c", from: 0, to: 1, steps: 0 }),
    /spec\.steps/,
  );
  assert.throws(
    () => v.optimizeDesign(design, limits, { bounds: [], goal: "volume" }),
    /^Error: spec\.bounds/,
  );
  assert.throws(() => v.designMetrics({ legs: [] }, limits), /^Error: design\.legs/);
});
