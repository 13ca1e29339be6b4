// The package as shipped: every export is covered by this suite, and the generated TypeScript
// declarations type every argument and result (no `any`), naming the types the page uses.
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { declarations, vertebra as v } from "./helpers.mjs";

// Exports this suite exercises (kinematics.test, workspace.test, errors.test, fuzz.test,
// handles.test, budget.test, ranges.test), plus those other suites own (swim.test; mjcf.test:
// vertebraMjcf and the eel MJCF exports; loci.test).
const covered = new Set([
  "presetNames",
  "presetDesign",
  "defaultLimits",
  "paperPrototypeLimits",
  "constraintNames",
  "validateDesign",
  "homeOrientation",
  "yprToTiltTorsion",
  "tiltTorsionToYpr",
  "yprToQuaternion",
  "quaternionToYpr",
  "inverseKinematics",
  "directKinematics",
  "jacobians",
  "checkPose",
  "poseGeometry",
  "Design",
  "defaultWorkspaceOptions",
  "workspaceSlice",
  "computeWorkspace",
  "Workspace",
  "torsionMap",
  "vertebraMjcf",
  "memoryBytes",
  "start",
  // loci.test
  "singularLoci",
  "kneeConeAxes",
  // explore.test
  "exploreCatalog",
  "designMetrics",
  "sweepPlan",
  "sweepPoint",
  "optimizeDesign",
  // handle-first.test, nearest.test
  "validateLimits",
  "nearestInverse",
  "nearestDirect",
  // flat.test
  "limitsToArray",
  "flatLayouts",
]);

test("every export of the package is covered by a test", () => {
  const names = Object.keys(v).filter((n) => !n.startsWith("__"));
  const swim = names.filter((n) => /swim|gait|body|eel/i.test(n));
  const uncovered = names.filter((n) => !covered.has(n) && !swim.includes(n));
  assert.deepEqual(uncovered, []);
  for (const n of covered) assert.ok(n in v, `${n} is not exported`);
});

test("README.md's list of exports names every export, and nothing the package lacks", () => {
  const readme = readFileSync(new URL("../../README.md", import.meta.url), "utf8");
  const at = readme.indexOf("Exports: `");
  const list = readme.slice(at, readme.indexOf("\n\n", at));
  const named = new Set([...list.matchAll(/`(\w+)`/g)].map((m) => m[1]));
  const exports = Object.keys(v).filter((n) => !n.startsWith("__"));
  assert.deepEqual(
    exports.filter((n) => !named.has(n)),
    [],
    "exports the README does not list",
  );
  const methods = [
    "step",
    "stepFor",
    "progress",
    "result",
    "jointSpace",
    "mesh",
    "displayMeshesDeg",
    "stl",
    "obj",
  ];
  for (const m of methods) assert.equal(typeof v.Workspace.prototype[m], "function", m);
  const web = ["initSync", "init"];
  const unknown = [...named].filter((n) => !(n in v) && !methods.includes(n) && !web.includes(n));
  assert.deepEqual(unknown, [], "names the README lists that the package lacks");
});

test("no field of the .d.ts is `T | undefined`: an empty result field is null, so typed", () => {
  const fields = declarations()
    .split("\n")
    .filter((l) => /^\s+\w+\??: .*\| undefined;$/.test(l) && !l.includes("("));
  assert.deepEqual(fields, []);
  // As the values say: a Workspace's progress before its first slice.
  const w = new v.Workspace(v.presetDesign("parallel-actuators"), v.defaultLimits(), { rays: 8 });
  assert.equal(w.progress().torsion, null);
  w.free();
});

test("the .d.ts types every export, generated from the Rust types", () => {
  const dts = declarations();
  assert.doesNotMatch(dts, /\bany\b/, "an `any` in the declarations");
  for (const type of [
    "DesignSpec",
    "RusLeg",
    "Limits",
    "YawPitchRoll",
    "TiltTorsion",
    "Quaternion",
    "InverseSolution",
    "DirectSolution",
    "Jacobians",
    "PoseCheck",
    "PoseGeometry",
    "ConstraintName",
    "PresetName",
    "WorkspaceOptions",
    "MapOptions",
    "SliceData",
    "WorkspaceData",
    "MeshData",
    "TorsionMapData",
    "JointSpace",
    "Progress",
    "Surface",
  ]) {
    assert.match(dts, new RegExp(`export (interface|type) ${type}\\b`), `${type} is not declared`);
  }
  for (const sig of [
    "export function inverseKinematics(design: DesignSpec, limits: Limits, ypr: YawPitchRoll): InverseSolution[];",
    "export function presetDesign(name: PresetName): DesignSpec;",
    "export function workspaceSlice(design: DesignSpec, limits: Limits, torsion: number, center: [number, number], options?: WorkspaceOptions): SliceData | null;",
    "export function torsionMap(design: DesignSpec, limits: Limits, torsion: number, options?: MapOptions): TorsionMapData;",
    "export function directKinematics(design: DesignSpec, limits: Limits, theta: Theta): DirectSolution[];",
  ]) {
    assert.ok(dts.includes(sig), `missing: ${sig}`);
  }
  assert.match(dts, /x: Float64Array;/);
  assert.match(dts, /boundBy: Uint8Array;/);
  assert.match(dts, /indices: Uint32Array;/);
  assert.match(dts, /step\(\): SliceData \| null;/);
});

test("the package's entry is the brand-checked wrapper over the glue, for node and the web", async () => {
  const { readFileSync } = await import("node:fs");
  const root = new URL("../../", import.meta.url);
  for (const dir of ["binding/pkg-node", "binding/pkg-web"]) {
    const pkg = JSON.parse(readFileSync(new URL(`${dir}/package.json`, root), "utf8"));
    assert.equal(pkg.main, "vertebra.js");
    assert.equal(pkg.types, "vertebra.d.ts");
    assert.ok(pkg.files.includes("vertebra_glue.js"));
    const entry = readFileSync(new URL(`${dir}/${pkg.main}`, root), "utf8");
    assert.match(entry, /function wrapModule\(glue\)/);
  }
  const web = await import(new URL("binding/pkg-web/vertebra.js", root).href);
  web.initSync({ module: readFileSync(new URL("binding/pkg-web/vertebra_bg.wasm", root)) });
  assert.deepEqual(
    Object.keys(web)
      .filter((k) => !["default", "initSync"].includes(k))
      .sort(),
    Object.keys(v).sort(),
  );
  const d = new web.Design(web.presetDesign("parallel-axes"));
  assert.throws(() => web.Design.prototype.spec.call({}), TypeError);
  d.free();
  assert.throws(() => d.spec(), /Design was freed/);
});

test("the node package: named ESM imports, and loading where require() cannot load ES modules", async () => {
  const entry = new URL("../../binding/pkg-node/vertebra.js", import.meta.url);
  const esm = await import(entry.href);
  const names = Object.keys(v).filter((n) => !n.startsWith("__"));
  for (const n of names) assert.equal(esm[n], v[n], `import { ${n} }`);
  // A node whose require() cannot load ES modules (as before 20.19) loads it too.
  const out = execFileSync(
    process.execPath,
    [
      "--no-experimental-require-module",
      "-e",
      `console.log(require(${JSON.stringify(entry.pathname)}).presetNames().length)`,
    ],
    { encoding: "utf8" },
  );
  assert.equal(out.trim(), "3");
  const pkg = JSON.parse(readFileSync(new URL("package.json", entry), "utf8"));
  assert.deepEqual(pkg.engines, { node: ">=20" });
});
