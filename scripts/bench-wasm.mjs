#!/usr/bin/env node
// The wasm speed figures of issue 4, native and wasm in the same run: the paper-resolution
// workspace (1° torsion step, 360 rays, 0.01° tolerance), one torsion slice, and the per-call
// cost of inverseKinematics from JS: free, on the Design handle, and the flat per-frame path
// (Design.inverseKinematicsInto, issue 11 item 4), best of 9 runs of 50 000 calls each. Native numbers come from the `bench_wasm_native` example
// (built with --release); wasm numbers from binding/pkg-node (run scripts/build-wasm.sh first).
//
//   node scripts/bench-wasm.mjs            # prints a table and one JSON line
//   node scripts/bench-wasm.mjs --no-native
//   node scripts/bench-wasm.mjs --calls-only   # only the per-call figures (no workspace)
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';

const root = new URL('../', import.meta.url).pathname;
const require = createRequire(import.meta.url);
const v = require(`${root}binding/pkg-node/vertebra.js`);

function medianMs(runs, f) {
  const t = [];
  for (let i = 0; i < runs; i++) {
    const start = process.hrtime.bigint();
    f();
    t.push(Number(process.hrtime.bigint() - start) / 1e6);
  }
  t.sort((a, b) => a - b);
  return t[runs >> 1];
}

function nativeFigures() {
  const out = execFileSync(
    'cargo',
    ['run', '--quiet', '--release', '-p', 'vertebra', '--example', 'bench_wasm_native'],
    { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] },
  );
  return JSON.parse(out.trim().split('\n').at(-1));
}

const design = v.presetDesign('parallel-actuators');
const limits = v.defaultLimits();
const options = v.defaultWorkspaceOptions();
const ypr = { yaw: 0.8, pitch: 0.1, roll: -0.05 };

/** The least time per call of `f` over `runs` runs of `calls` calls, ms (best of N). */
function bestPerCallMs(runs, calls, f) {
  let best = Number.POSITIVE_INFINITY;
  for (let r = 0; r < runs; r++) {
    const start = process.hrtime.bigint();
    for (let i = 0; i < calls; i++) f();
    best = Math.min(best, Number(process.hrtime.bigint() - start) / 1e6 / calls);
  }
  return best;
}

const callsOnly = process.argv.includes('--calls-only');
let slices = 0;
let workspaceMs;
let steppedMs;
let sliceMs;
if (!callsOnly) {
  // Warm up the JIT and the wasm tiers first.
  for (let i = 0; i < 3; i++) v.computeWorkspace(design, limits, options);
  workspaceMs = medianMs(9, () => {
    slices = v.computeWorkspace(design, limits, options).slices.length;
  });
  steppedMs = medianMs(5, () => {
    const w = new v.Workspace(design, limits, options);
    while (w.step() !== null);
    w.free();
  });
  sliceMs = medianMs(31, () => {
    if (v.workspaceSlice(design, limits, 0.1, [0, 0], options) === null) throw new Error('no slice');
  });
}
const handle = new v.Design(design);
const flatLimits = new Float64Array(v.limitsToArray(limits));
const flatYpr = new Float64Array([ypr.yaw, ypr.pitch, ypr.roll]);
const out = new Float64Array(4 * v.flatLayouts().solution);
const perCall = {
  free: () => v.inverseKinematics(design, limits, ypr),
  handle: () => handle.inverseKinematics(limits, ypr),
  flat: () => handle.inverseKinematicsInto(flatLimits, flatYpr, out),
};
for (const f of Object.values(perCall)) for (let i = 0; i < 20_000; i++) f();
const calls = 50_000;
const inverseKinematicsMs = bestPerCallMs(9, calls, perCall.free);
const handleInverseKinematicsMs = bestPerCallMs(9, calls, perCall.handle);
const flatInverseKinematicsMs = bestPerCallMs(9, calls, perCall.flat);
handle.free();

const wasm = {
  workspaceMs,
  slices,
  steppedMs,
  sliceMs,
  inverseKinematicsMs,
  handleInverseKinematicsMs,
  flatInverseKinematicsMs,
};
const native = process.argv.includes('--no-native') ? null : nativeFigures();
const row = (name, w, n, unit = 'ms', scale = 1) =>
  console.log(
    `${name.padEnd(34)} wasm ${(w * scale).toFixed(3).padStart(9)} ${unit}` +
      (n === undefined ? '' : `   native ${(n * scale).toFixed(3).padStart(9)} ${unit}   wasm/native ${(w / n).toFixed(2)}`),
  );
if (!callsOnly) {
  row(`workspace (${slices} slices)`, workspaceMs, native?.workspaceMs);
  row('workspace via Workspace.step()', steppedMs);
  row('one slice (torsion 0.1 rad)', sliceMs, native?.sliceMs);
}
row('inverseKinematics per call', inverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
row('Design.inverseKinematics per call', handleInverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
row('Design.inverseKinematicsInto (flat)', flatInverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
console.log(JSON.stringify({ wasm, native }));
