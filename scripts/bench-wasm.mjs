#!/usr/bin/env node
// The wasm speed figures of issue 4, native and wasm in the same run: the paper-resolution
// workspace (1° torsion step, 360 rays, 0.01° tolerance), one torsion slice, its meshes (the
// page's display meshes at 120 points per slice, the downloads' at every ray), and the per-call
// cost of inverseKinematics from JS: free, on the Design handle, and the flat per-frame path
// (Design.inverseKinematicsInto, issue 11 item 4), best of 9 runs of 50 000 calls each. Native numbers come from the `bench_wasm_native` example
// (built with --release); wasm numbers from binding/pkg-node (run scripts/build-wasm.sh first).
//
// Then one page frame (pageFrames, below): what the page computes per animation frame, through the object API as the page did before and through the flat path it uses now,
// at the wasm API and through the page's facade (web/src/kinematics).
//
//   node scripts/bench-wasm.mjs            # prints a table and one JSON line
//   node scripts/bench-wasm.mjs --no-native
//   node scripts/bench-wasm.mjs --calls-only   # only the per-call and per-frame figures (no workspace)
//   node scripts/bench-wasm.mjs --frames-only  # only the per-frame figures
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createRequire, register } from 'node:module';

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

const framesOnly = process.argv.includes('--frames-only');
if (framesOnly) {
  const frames = await pageFrames();
  console.log(JSON.stringify({ frames }));
  process.exit(0);
}
const callsOnly = process.argv.includes('--calls-only');
let slices = 0;
let workspaceMs;
let steppedMs;
let sliceMs;
let displayMeshesMs;
let fullMeshesMs;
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
  // The page's displayed surfaces of the finished workspace (both, 120 points per slice, what
  // the worker posts) and the downloads' meshes (both, every ray), best of 30 and of 10.
  const w = new v.Workspace(design, limits, options);
  w.result();
  for (let i = 0; i < 3; i++) w.displayMeshesDeg(120);
  displayMeshesMs = bestPerCallMs(30, 1, () => w.displayMeshesDeg(120));
  fullMeshesMs = bestPerCallMs(10, 1, () => {
    w.mesh('workspace');
    w.mesh('joints');
  });
  w.free();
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
  displayMeshesMs,
  fullMeshesMs,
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
  row('display meshes (120 per slice)', displayMeshesMs);
  row('meshes, every ray (downloads)', fullMeshesMs);
}
row('inverseKinematics per call', inverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
row('Design.inverseKinematics per call', handleInverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
row('Design.inverseKinematicsInto (flat)', flatInverseKinematicsMs, native?.inverseKinematicsMs, 'µs', 1e3);
const frames = await pageFrames();
console.log(JSON.stringify({ wasm, native, frames }));

// ---- One page frame, object path vs flat path (issue 11 item 4) ----
//
// A frame of Play on the pose view: the tilt-and-torsion path point to yaw/pitch/roll, the
// inverse kinematics, then for the home working mode's joints the pose check, the geometry to
// draw and the readouts (Jacobian measures, T&T); "IK + check + geometry" is that frame without
// the conversion and the readouts. A frame of the swim: the eel's ten vertebrae at one instant.
// Each is timed at the wasm API (object-returning methods vs the *Into / Flat methods) and
// through the page's facade (web/src/kinematics: the previous object-API code, inlined below as
// it was, vs the flat path it now takes), on the page's package (binding/pkg-web), along the
// Play rosette (180 points), best of 9 runs.
async function pageFrames() {
  const pkg = new URL('binding/pkg-web/vertebra.js', `file://${root}`);
  register(
    `data:text/javascript,${encodeURIComponent(`export async function resolve(s, c, next) {
      return s === 'vertebra-wasm' ? { url: ${JSON.stringify(pkg.href)}, shortCircuit: true } : next(s, c);
    }`)}`,
  );
  const w = await import(pkg.href);
  w.initSync({ module: readFileSync(new URL('vertebra_bg.wasm', pkg)) });
  const facade = await import(`file://${root}web/src/kinematics/poses.js`);
  const { Swimmer } = await import(`file://${root}web/src/kinematics/swim.js`);
  const units = await import(`file://${root}web/src/kinematics/wasm.js`);
  const kin = await facade.loadKinematics();
  const d = kin.handle;
  const lim = kin.limits;
  const DEG = Math.PI / 180;
  const N = 180;
  const ttDeg = Array.from({ length: N }, (_, k) => {
    const a = (2 * Math.PI * k) / N;
    return { azimuth: a / DEG, tilt: 20 * (0.65 + 0.35 * Math.sin(3 * a)), torsion: 10 * Math.sin(2 * a) };
  });
  const ttRad = ttDeg.map(units.ttRad);
  const ttFlat = ttRad.map((t) => new Float64Array([t.azimuth, t.tilt, t.torsion]));
  const fl = new Float64Array(w.limitsToArray(lim));
  const yprOut = new Float64Array(3);
  const sol = new Float64Array(28);
  const pose = new Float64Array(6);
  const geo = new Float64Array(51);
  const rd = new Float64Array(15);
  const yprs = ttRad.map((t) => d.tiltTorsionToYpr(t));

  // The wasm API.
  const apiObject = (i, full) => {
    const ypr = full ? d.tiltTorsionToYpr(ttRad[i]) : yprs[i];
    const s = d.inverseKinematics(lim, ypr)[0];
    const theta = [s.theta[0], s.theta[1], ypr.yaw];
    d.checkPose(lim, ypr, theta);
    d.poseGeometry(ypr, theta);
    if (full) {
      d.jacobians(lim, ypr, theta);
      d.yprToTiltTorsion(ypr);
    }
  };
  const apiFlat = (i, full) => {
    if (full) d.tiltTorsionToYprInto(ttFlat[i], yprOut);
    else yprOut.set([yprs[i].yaw, yprs[i].pitch, yprs[i].roll]);
    d.inverseKinematicsInto(fl, yprOut, sol);
    pose.set(yprOut);
    pose[3] = sol[0];
    pose[4] = sol[1];
    pose[5] = yprOut[0];
    d.checkPoseFlat(fl, pose);
    d.poseGeometryInto(pose, geo);
    if (full) d.poseReadoutsInto(fl, pose, rd);
  };
  // The facade as it was (object API, degrees) and as it is (flat path).
  const { yprDeg, yprRad, vec3Deg, vec3Rad } = units;
  const before = {
    ttToYpr: (tt) => yprDeg(d.tiltTorsionToYpr(units.ttRad(tt))),
    inverse: (ypr) =>
      d.inverseKinematics(kin.limits, yprRad(ypr)).map((s) => ({ ...s, theta: vec3Deg(s.theta) })),
    frame(ypr, theta) {
      const j = d.jacobians(kin.limits, yprRad(ypr), vec3Rad(theta));
      const jac = { ...j, condA: j.condA ?? Infinity, condB: j.condB ?? Infinity, condJInv: j.condJInv ?? Infinity };
      const check = d.checkPose(kin.limits, yprRad(ypr), vec3Rad(theta));
      const g = d.poseGeometry(yprRad(ypr), vec3Rad(theta));
      if (kin.limits.kneeConeRotation) g.kneeConeAxes = d.kneeConeAxes(kin.limits, yprRad(ypr), vec3Rad(theta));
      return { jac, check, g };
    },
  };
  const facadeObject = (i) => {
    const ypr = before.ttToYpr(ttDeg[i]);
    const s = before.inverse(ypr)[0];
    before.frame(ypr, [s.theta[0], s.theta[1], ypr.yaw]);
  };
  const facadeFlat = (i) => {
    const ypr = kin.ttToYpr(ttDeg[i]);
    const s = kin.inverse(ypr)[0];
    kin.poseFrame(ypr, [s.theta[0], s.theta[1], ypr.yaw]);
  };

  // The eel (ten vertebrae, default gait) at 60 frames a second.
  const swimmer = new Swimmer(kin);
  const gaitUi = swimmer.defaultGaitUi();
  const eel = new w.Eel(kin.design, kin.limits, units.gaitFromUi(gaitUi), swimmer.body);
  const eelOut = new Float64Array(swimmer.body.vertebrae * w.flatLayouts().eelVertebra);
  const eelObjectFacade = (t) => {
    const f = eel.frame(t);
    return [units.float64Deg(f.bends), units.float64Deg(f.theta), units.float64Deg(f.tiltTorsion)];
  };

  const best = (runs, frames, f) => {
    for (let i = 0; i < frames; i++) f(i % N);
    let b = Number.POSITIVE_INFINITY;
    for (let r = 0; r < runs; r++) {
      const start = process.hrtime.bigint();
      for (let i = 0; i < frames; i++) f(i % N);
      b = Math.min(b, Number(process.hrtime.bigint() - start) / 1e3 / frames);
    }
    return b;
  };
  const F = 3000;
  const E = 600;
  const us = {
    poseApiObject: best(9, F, (i) => apiObject(i, true)),
    poseApiFlat: best(9, F, (i) => apiFlat(i, true)),
    ikCheckGeometryApiObject: best(9, F, (i) => apiObject(i, false)),
    ikCheckGeometryApiFlat: best(9, F, (i) => apiFlat(i, false)),
    poseFacadeObject: best(9, F, facadeObject),
    poseFacadeFlat: best(9, F, facadeFlat),
    eelApiObject: best(9, E, (i) => eel.frame(i / 60)),
    eelApiFlat: best(9, E, (i) => eel.frameInto(i / 60, eelOut)),
    eelFacadeObject: best(9, E, (i) => eelObjectFacade(i / 60)),
    eelFacadeFlat: best(9, E, (i) => swimmer.frame(gaitUi, i / 60)),
  };
  eel.free();
  const line = (name, object, flat) =>
    console.log(
      `${name.padEnd(42)} object ${object.toFixed(2).padStart(7)} µs   flat ${flat.toFixed(2).padStart(7)} µs   ×${(object / flat).toFixed(2)}`,
    );
  console.log('one page frame (best of 9, µs per frame):');
  line('pose frame, wasm API (T&T, IK, check, geometry, readouts)', us.poseApiObject, us.poseApiFlat);
  line('IK + check + geometry, wasm API', us.ikCheckGeometryApiObject, us.ikCheckGeometryApiFlat);
  line('pose frame through the page facade', us.poseFacadeObject, us.poseFacadeFlat);
  line('eel frame (10 vertebrae), wasm API', us.eelApiObject, us.eelApiFlat);
  line('eel frame through the page facade', us.eelFacadeObject, us.eelFacadeFlat);
  return us;
}
