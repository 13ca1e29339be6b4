// Bad input from JavaScript: every export throws a plain `Error` (never a wasm trap) whose
// message starts with the path of the offending field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { thrown, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const ypr = { yaw: 0.8, pitch: 0.1, roll: 0 };
const theta = [0, 0, Math.PI / 4];

function throwsField(f, prefix) {
  const e = thrown(f);
  assert.ok(e instanceof Error, `not an Error: ${e}`);
  assert.ok(!(e instanceof WebAssembly.RuntimeError), `wasm trap: ${e.message}`);
  assert.ok(
    e.message.startsWith(prefix),
    `message ${JSON.stringify(e.message)} should start with ${JSON.stringify(prefix)}`,
  );
}

function withField(path, value) {
  const d = structuredClone(design);
  let node = d;
  for (const k of path.slice(0, -1)) node = node[k];
  node[path.at(-1)] = value;
  return d;
}

const badDesigns = [
  [null, "design:"],
  [undefined, "design:"],
  ["parallel-actuators", "design:"],
  [42, "design:"],
  [[], "design:"],
  [{}, "design: missing field `legs`"],
  [{ legs: [] }, "design.legs:"],
  [{ legs: [design.legs[0]] }, "design.legs:"],
  [{ legs: new Array(1e8) }, "design.legs"],
  [{ legs: new Array(1e6).fill(design.legs[0]) }, "design.legs:"],
  [withField(["legs", 0, "axis"], "x"), "design.legs[0].axis:"],
  [withField(["legs", 0, "axis"], [0, 1, 0]), "design.legs[0].crank:"],
  [withField(["legs", 0, "axis"], [1, 0]), "design.legs[0].axis:"],
  [withField(["legs", 0, "axis"], [1, 0, 0, 0]), "design.legs[0].axis:"],
  [withField(["legs", 0, "axis"], [2, 0, 0]), "design.legs[0].axis:"],
  [withField(["legs", 1, "pivot"], [0, NaN, 0]), "design.legs[1].pivot[1]:"],
  [withField(["legs", 1, "pivot"], [0, null, 0]), "design.legs[1].pivot[1]:"],
  [withField(["legs", 1, "pivot"], new Float64Array(1e7)), "design.legs[1].pivot:"],
  [withField(["legs", 1, "crankLength"], -1), "design.legs[1].crankLength:"],
  [withField(["legs", 1, "crankLength"], Infinity), "design.legs[1].crankLength:"],
  [withField(["legs", 1, "crankLength"], "1"), "design.legs[1].crankLength:"],
  [withField(["legs", 1, "crankLength"], 10n), "design.legs[1].crankLength:"],
  [withField(["legs", 1, "rodLength"], 0), "design.legs[1].rodLength:"],
  [withField(["legs", 1, "rodLength"], 100), "design.legs[1]:"],
  [withField(["legs", 0, "platformRadius"], {}), "design.legs[0].platformRadius:"],
  [withField(["legs", 0], null), "design.legs[0]:"],
  [withField(["home"], "up"), "design.home:"],
  [withField(["home"], null), "design.home:"],
  [withField(["home", "roll"], NaN), "design.home.roll:"],
];

test("bad designs name the field, in every export that takes one", () => {
  const calls = [
    (d) => v.validateDesign(d),
    (d) => v.homeOrientation(d),
    (d) => v.yprToTiltTorsion(d, ypr),
    (d) => v.tiltTorsionToYpr(d, { azimuth: 0, tilt: 0, torsion: 0 }),
    (d) => v.inverseKinematics(d, limits, ypr),
    (d) => v.directKinematics(d, limits, theta),
    (d) => v.jacobians(d, limits, ypr, theta),
    (d) => v.checkPose(d, limits, ypr, theta),
    (d) => v.poseGeometry(d, ypr, theta),
    (d) => new v.Design(d),
    (d) => v.workspaceSlice(d, limits, 0, [0, 0], { rays: 8 }),
    (d) => new v.Workspace(d, limits, { rays: 8 }),
    (d) => v.computeWorkspace(d, limits, { rays: 8 }),
    (d) => v.torsionMap(d, limits, 0, { resolution: 4 }),
  ];
  for (const [d, prefix] of badDesigns)
    for (const call of calls) throwsField(() => call(d), prefix);
});

test("bad limits, orientations, joints and quaternions name the field", () => {
  for (const [l, prefix] of [
    [null, "limits:"],
    ["default", "limits:"],
    [{ coneLimit: "x" }, "limits.coneLimit:"],
    [{ coneLimit: NaN }, "limits.coneLimit:"],
    [{ coneLimit: -1 }, "limits.coneLimit:"],
    [{ coneLimit: 4 }, "limits.coneLimit:"],
    [{ rodClearance: -0.1 }, "limits.rodClearance:"],
    [{ baseClearance: Infinity }, "limits.baseClearance:"],
    [{ singularityMargin: 1 }, "limits.singularityMargin:"],
    [{ singularityMargin: null }, "limits.singularityMargin:"],
    [{ kneeConeRotation: 4 }, "limits.kneeConeRotation:"],
    [{ kneeConeRotation: Number.NaN }, "limits.kneeConeRotation:"],
  ]) {
    throwsField(() => v.inverseKinematics(design, l, ypr), prefix);
    throwsField(() => v.directKinematics(design, l, theta), prefix);
    throwsField(() => v.jacobians(design, l, ypr, theta), prefix);
    throwsField(() => v.checkPose(design, l, ypr, theta), prefix);
    throwsField(() => v.workspaceSlice(design, l, 0, [0, 0]), prefix);
    throwsField(() => v.torsionMap(design, l, 0), prefix);
  }
  for (const [o, prefix] of [
    [null, "ypr:"],
    [[0.8, 0.1, 0], "ypr:"],
    [{}, "ypr: missing field `yaw`"],
    [{ yaw: 1, roll: 0 }, "ypr: missing field `pitch`"],
    [{ yaw: 1, pitch: NaN, roll: 0 }, "ypr.pitch:"],
    [{ yaw: 1, pitch: "0", roll: 0 }, "ypr.pitch:"],
    [{ yaw: -Infinity, pitch: 0, roll: 0 }, "ypr.yaw:"],
  ]) {
    throwsField(() => v.inverseKinematics(design, limits, o), prefix);
    throwsField(() => v.yprToTiltTorsion(design, o), prefix);
    throwsField(() => v.yprToQuaternion(o), prefix);
    throwsField(() => v.jacobians(design, limits, o, theta), prefix);
    throwsField(() => v.poseGeometry(design, o, theta), prefix);
  }
  for (const [t, prefix] of [
    [null, "theta:"],
    ["abc", "theta:"],
    [{}, "theta:"],
    [[1, 2], "theta:"],
    [[1, 2, 3, 4], "theta:"],
    [new Array(1e8), "theta:"],
    [new Array(1e7).fill(0), "theta:"],
    [[0, NaN, 0], "theta[1]:"],
    [[0, "1", 0], "theta[1]:"],
    [[0, 0, undefined], "theta[2]:"],
  ]) {
    throwsField(() => v.directKinematics(design, limits, t), prefix);
    throwsField(() => v.jacobians(design, limits, ypr, t), prefix);
    throwsField(() => v.checkPose(design, limits, ypr, t), prefix);
    throwsField(() => v.poseGeometry(design, ypr, t), prefix);
  }
  throwsField(() => v.tiltTorsionToYpr(design, { azimuth: 0, tilt: NaN, torsion: 0 }), "tt.tilt:");
  throwsField(() => v.tiltTorsionToYpr(design, { azimuth: 0, tilt: 0 }), "tt: missing field");
  throwsField(() => v.quaternionToYpr({ w: 0, x: 0, y: 0, z: 0 }), "q:");
  throwsField(() => v.quaternionToYpr({ w: 1, x: NaN, y: 0, z: 0 }), "q.x:");
  throwsField(() => v.quaternionToYpr([1, 0, 0, 0]), "q:");
  throwsField(() => v.presetDesign("nope"), "name: unknown variant `nope`");
  throwsField(() => v.presetDesign(null), "name:");
  throwsField(() => v.presetDesign(1), "name:");
  throwsField(() => v.Design.preset({}), "name:");
});

test("bad workspace arguments name the field", () => {
  for (const [o, prefix] of [
    ["fine", "options:"],
    [{ rays: 0 }, "options.rays:"],
    [{ rays: 2.5 }, "options.rays:"],
    [{ rays: -1 }, "options.rays:"],
    [{ rays: 1e12 }, "options.rays:"],
    [{ rays: "360" }, "options.rays:"],
    [{ tolerance: 0 }, "options.tolerance:"],
    [{ torsionStep: NaN }, "options.torsionStep:"],
    [{ torsionStep: -1 }, "options.torsionStep:"],
    [{ maxTorsion: 7 }, "options.maxTorsion:"],
    [{ starScanStep: -1 }, "options.starScanStep:"],
  ]) {
    throwsField(() => v.workspaceSlice(design, limits, 0, [0, 0], o), prefix);
    throwsField(() => new v.Workspace(design, limits, o), prefix);
    throwsField(() => v.computeWorkspace(design, limits, o), prefix);
  }
  throwsField(() => v.workspaceSlice(design, limits, NaN, [0, 0]), "torsion:");
  throwsField(() => v.workspaceSlice(design, limits, "0", [0, 0]), "torsion:");
  throwsField(() => v.workspaceSlice(design, limits, null, [0, 0]), "torsion:");
  throwsField(() => v.workspaceSlice(design, limits, 0, [0]), "center:");
  throwsField(() => v.workspaceSlice(design, limits, 0, [0, NaN]), "center[1]:");
  throwsField(() => v.workspaceSlice(design, limits, 0, [9, 0]), "center:");
  throwsField(() => v.workspaceSlice(design, limits, 0, null), "center:");
  for (const [o, prefix] of [
    [{ resolution: 0 }, "options.resolution:"],
    [{ resolution: 1.5 }, "options.resolution:"],
    [{ resolution: 1e9 }, "options.resolution:"],
    [{ extent: 0 }, "options.extent:"],
    [{ center: [0] }, "options.center:"],
    [{ center: [0, Infinity] }, "options.center[1]:"],
    [{ colour: "red" }, "options.colour: unknown field"],
  ]) {
    throwsField(() => v.torsionMap(design, limits, 0, o), prefix);
  }
  throwsField(() => v.torsionMap(design, limits, undefined), "torsion:");
  const w = new v.Workspace(design, limits, { rays: 8, torsionStep: 0.2 });
  throwsField(() => w.mesh("surface"), "surface:");
  throwsField(() => w.mesh(null), "surface:");
  throwsField(() => w.stl("workspace", "two words"), "name:");
  throwsField(() => w.stl("workspace", 7), "name:");
  throwsField(() => w.obj(1), "surface:");
  throwsField(() => w.stlBinary({}), "surface:");
  w.free();
});

test("messages quote input as one escaped line, once, and say what a handle passed as data is", () => {
  const e = thrown(() => v.presetDesign("x\u001b[2J\r\nfake\u202eevil"));
  assert.match(e.message, /^name: unknown variant `x\\u\{1b\}\[2J\\r\\nfake\\u\{202e\}evil`/);
  const raw = (m) => [...m].some((c) => c.charCodeAt(0) < 0x20 || c === "\u202e");
  assert.ok(!raw(e.message), e.message);
  const key = thrown(() => v.validateLimits({ "cone\u202eLimit": 1 }));
  assert.ok(!raw(key.message), key.message);
  // The parameter's field once, wherever it sits.
  assert.match(
    thrown(() => v.sweepPoint(design, limits, "nope", 1)).message,
    /^param: unknown value `nope`, expected one of a, b, c,/,
  );
  assert.match(
    thrown(() => v.sweepPlan(design, limits, { param: "nope", from: 0, to: 1, steps: 2 })).message,
    /^spec\.param: unknown value `nope`/,
  );
  const handle = new v.Design(design);
  assert.equal(
    thrown(() => v.designMetrics(handle, limits)).message,
    "design: a handle (Design, Workspace, Eel), not plain data: pass a Design's spec() here, or call the handle's own method",
  );
  handle.free();
});
