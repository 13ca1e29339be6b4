// The Design handle offers every operation: each method equals the free function with the spec
// (which is a one-liner over it), jobs made by the handle step like the constructors', and
// validateLimits fills in defaults and names the bad field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { thrown, vertebra as v } from "./helpers.mjs";

const spec = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const d = new v.Design(spec);
const ypr = { yaw: 0.8, pitch: 0.1, roll: -0.05 };
const theta = d.inverseKinematics(limits, ypr)[0].theta;
const small = { rays: 12, torsionStep: 0.3 };
const map = { resolution: 16 };
const swimOptions = { duration: 0.5, rate: 10 };

test("every design operation is a Design method equal to its free function", () => {
  const pairs = [
    ["workspaceSlice", [limits, 0.1, [0, 0], small]],
    ["torsionMap", [limits, 0.1, map]],
    ["singularLoci", [limits, 0.1, map]],
    ["kneeConeAxes", [limits, ypr, theta]],
    ["computeWorkspace", [limits, small]],
    ["swim", [limits, undefined, undefined, swimOptions]],
    ["swimFrame", [limits, null, null, 0.3]],
    ["vertebraMjcf", [limits, 2, "note"]],
    ["eelMjcf", [limits, undefined, undefined, 0.05]],
    ["eelCtrlCsv", [limits, undefined, undefined, swimOptions, "n"]],
    ["inverseKinematics", [limits, ypr]],
    ["directKinematics", [limits, theta]],
    ["jacobians", [limits, ypr, theta]],
    ["checkPose", [limits, ypr, theta]],
    ["poseGeometry", [ypr, theta]],
    ["homeOrientation", []],
    ["yprToTiltTorsion", [ypr]],
  ];
  for (const [name, args] of pairs) {
    assert.equal(typeof d[name], "function", `Design.${name}`);
    assert.deepEqual(d[name](...args), v[name](spec, ...args), name);
  }
});

test("Design.workspace and Design.eel make the jobs new Workspace / new Eel make", () => {
  const a = d.workspace(limits, small);
  const b = new v.Workspace(spec, limits, small);
  assert.ok(a instanceof v.Workspace);
  for (let k = 0; k < 4; k++) assert.deepEqual(a.step(), b.step(), `step ${k}`);
  assert.deepEqual(a.result(), b.result());
  const e = d.eel(limits);
  assert.ok(e instanceof v.Eel);
  assert.deepEqual(e.frame(0.25), new v.Eel(spec, limits).frame(0.25));
  assert.deepEqual(e.frame(0.25), d.swimFrame(limits, undefined, undefined, 0.25));
  a.free();
  b.free();
  e.free();
});

test("validateLimits: defaults filled in, the bad field named (free and handle)", () => {
  assert.deepEqual(v.validateLimits({}), limits);
  assert.deepEqual(d.validateLimits({ coneLimit: 0.5 }), { ...limits, coneLimit: 0.5 });
  assert.deepEqual(v.validateLimits(v.paperPrototypeLimits()), v.paperPrototypeLimits());
  assert.match(thrown(() => v.validateLimits({ coneLimit: -1 })).message, /^limits\.coneLimit: /);
  assert.match(thrown(() => d.validateLimits({ cone: 1 })).message, /^limits\.cone: unknown field/);
  assert.match(
    thrown(() => v.validateLimits({ rodClearance: null })).message,
    /^limits\.rodClearance: /,
  );
});

test("handle methods check their arguments like the free functions", () => {
  for (const [name, args] of [
    ["workspaceSlice", [limits, "x", [0, 0]]],
    ["torsionMap", [limits, 0, { resolution: -1 }]],
    ["swim", [{ coneLimit: 9 }]],
    ["eelMjcf", [limits, undefined, undefined, -1]],
  ]) {
    assert.equal(
      thrown(() => d[name](...args)).message,
      thrown(() => v[name](spec, ...args)).message,
      name,
    );
  }
});
