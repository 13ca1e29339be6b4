// Accepted-looking options that used to trap or run for minutes (issue 12) throw an Error naming
// a field instead, at once; within bounds, a Workspace steps one slice at a time.
//
// These pass with the wasm side's own guard (binding/src/budget.rs); the core's work budget
// (issue 12, CLI and wasm alike) may refuse the same calls first, also naming an option field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { thrown, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();

test("computeWorkspace with huge rays throws an Error naming the field, not a trap", () => {
  for (const o of [
    { rays: 100_000, torsionStep: 0.002 },
    { rays: 100_000 },
    { rays: 50_000, torsionStep: 0.01 },
  ]) {
    const e = thrown(() => v.computeWorkspace(design, limits, o));
    assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
    assert.match(e.message, /^options\.(rays|torsionStep): /);
    assert.match(
      thrown(() => new v.Workspace(design, limits, o)).message,
      /^options\.(rays|torsionStep): /,
    );
  }
});

test("options whose one step would run for minutes are refused naming the field", () => {
  for (const tiny of [1e-7, 1e-9]) {
    const o = { rays: 3, tolerance: tiny, starScanStep: tiny, starScanExtent: 2 * Math.PI };
    assert.match(
      thrown(() => new v.Workspace(design, limits, o)).message,
      /^options\.starScanStep: /,
    );
    assert.match(
      thrown(() => v.workspaceSlice(design, limits, 0, [0, 0], o)).message,
      /^options\.starScanStep: /,
    );
  }
});

test("a long sweep steps one slice at a time but is not run whole in one call", () => {
  // maxWork lets the core accept the sweep; the wasm side still refuses to run it whole.
  const o = { rays: 3, torsionStep: 1e-4, starScanStep: 2e-4, maxWork: 1e12 };
  const w = new v.Workspace(design, limits, o);
  const first = w.step();
  assert.equal(first.torsion, 0);
  assert.equal(w.progress().slices, 1);
  assert.match(
    thrown(() => w.result()).message,
    /^options\.(starScanStep|torsionStep): .*step\(\)/,
  );
  assert.notEqual(w.step(), null);
  w.free();
  assert.match(
    thrown(() => v.computeWorkspace(design, limits, o)).message,
    /^options\.(starScanStep|torsionStep): /,
  );
});

test("the defaults and the paper's resolution stay within the bounds", () => {
  const w = new v.Workspace(design, limits);
  assert.notEqual(w.step(), null);
  w.free();
  const paper = { torsionStep: Math.PI / 180, rays: 360, tolerance: 1e-4 };
  assert.ok(v.computeWorkspace(design, limits, paper).slices.length > 10);
});
