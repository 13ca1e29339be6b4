// A randomized loop of garbage calls: every export, arguments drawn from nasty JS values and
// from valid inputs with one leaf replaced by garbage. A call may return or throw an `Error`
// with a message; it must never trap (`WebAssembly.RuntimeError`) nor throw a non-Error.
import assert from "node:assert/strict";
import { test } from "node:test";
import { vertebra as v } from "./helpers.mjs";
import { exportCalls, leafPaths, makeHandles, throwingKinds, withLeaf } from "./throwers.mjs";

const CALLS = 100_000;

// Deterministic xorshift so a failure can be replayed.
let seed = 0x2008_4951;
function rand() {
  seed ^= seed << 13;
  seed ^= seed >>> 17;
  seed ^= seed << 5;
  return (seed >>> 0) / 4294967296;
}
const pick = (xs) => xs[Math.floor(rand() * xs.length)];

const numbers = [
  0,
  -0,
  1,
  -1,
  0.5,
  3,
  7,
  1e-300,
  1e300,
  -1e300,
  Number.MAX_VALUE,
  Number.MIN_VALUE,
  2 ** 53,
  2 ** 32,
  4.5,
  Math.PI,
  -Math.PI,
  NaN,
  Infinity,
  -Infinity,
];
const sparse = new Array(2 ** 32 - 1);
const longArray = new Array(100_000).fill(0.5);
const longTyped = new Float64Array(1_000_000);

function garbage(depth = 0) {
  switch (Math.floor(rand() * 16)) {
    case 0:
      return pick(numbers);
    case 1:
      return (rand() - 0.5) * 10 ** Math.floor(rand() * 8);
    case 2:
      return pick([
        "",
        "x",
        "parallel-actuators",
        "workspace",
        "joints",
        "1",
        "💥",
        "a".repeat(10_000),
      ]);
    case 3:
      return pick([null, undefined, true, false]);
    case 4:
      return pick([10n, -(2n ** 70n), Symbol("s"), () => 1, new Date(0), new Map([[1, 2]]), /re/]);
    case 5:
      return pick([[], [0], [0, 0], [0, 0, 0], [0, 0, 0, 0], sparse, longArray, longTyped]);
    case 6:
      return pick([
        {},
        { length: 3 },
        Object.create(null),
        { yaw: 0, pitch: 0, roll: 0, extra: 1 },
      ]);
    case 7:
      return new Float64Array(Math.floor(rand() * 5));
    case 8:
      return depth < 2 ? [garbage(depth + 1), garbage(depth + 1), garbage(depth + 1)] : 0;
    case 9:
      return depth < 2 ? { yaw: garbage(depth + 1), pitch: garbage(depth + 1), roll: 0 } : {};
    default:
      return mutate(pick(valid)(), depth);
  }
}

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const valid = [
  () => v.presetDesign(pick(v.presetNames())),
  () => v.defaultLimits(),
  () => ({ yaw: rand() * 2, pitch: rand() - 0.5, roll: rand() - 0.5 }),
  () => ({ azimuth: rand() * 6 - 3, tilt: rand(), torsion: rand() - 0.5 }),
  () => ({ w: rand(), x: rand(), y: rand(), z: rand() }),
  () => [rand() - 0.5, rand() - 0.5, rand() + 0.3],
  () => ({ rays: 6, torsionStep: 0.6, tolerance: 0.01, starScanStep: 0.2 }),
  () => ({ resolution: 3, extent: rand() + 0.1 }),
];

// A copy of `value` with one leaf (or the whole thing) replaced by garbage.
function mutate(value, depth) {
  if (depth >= 2 || value === null || typeof value !== "object" || rand() < 0.2) {
    return depth >= 2 ? pick(numbers) : garbage(depth + 1);
  }
  const copy = Array.isArray(value) ? [...value] : { ...value };
  const keys = Object.keys(copy);
  if (keys.length === 0) return copy;
  const k = pick(keys);
  copy[k] = rand() < 0.6 ? mutate(copy[k], depth + 1) : garbage(depth + 1);
  return copy;
}

// Arguments: mostly plausible with one bad, sometimes all garbage.
const arg = (good) => (rand() < 0.7 ? good() : garbage());
const smallOptions = () => ({ rays: 6, torsionStep: 0.6 });
const exports = [
  () => v.presetNames(),
  () => v.presetDesign(arg(() => pick(v.presetNames()))),
  () => v.defaultLimits(),
  () => v.constraintNames(),
  () => v.validateDesign(garbage()),
  () => v.homeOrientation(garbage()),
  () =>
    v.yprToTiltTorsion(
      arg(() => design),
      garbage(),
    ),
  () =>
    v.tiltTorsionToYpr(
      arg(() => design),
      garbage(),
    ),
  () => v.yprToQuaternion(garbage()),
  () => v.quaternionToYpr(garbage()),
  () =>
    v.inverseKinematics(
      arg(() => design),
      arg(() => limits),
      garbage(),
    ),
  () =>
    v.inverseKinematics(
      garbage(),
      arg(() => limits),
      valid[2](),
    ),
  () =>
    v.directKinematics(
      arg(() => design),
      arg(() => limits),
      garbage(),
    ),
  () =>
    v.jacobians(
      arg(() => design),
      arg(() => limits),
      garbage(),
      garbage(),
    ),
  () =>
    v.checkPose(
      arg(() => design),
      garbage(),
      arg(valid[2]),
      arg(valid[5]),
    ),
  () =>
    v.poseGeometry(
      arg(() => design),
      garbage(),
      garbage(),
    ),
  () => new v.Design(garbage()).free(),
  () => v.Design.preset(garbage()).free(),
  () => {
    const h = new v.Design(design);
    try {
      return h.inverseKinematics(garbage(), garbage());
    } finally {
      h.free();
    }
  },
  () =>
    v.workspaceSlice(
      arg(() => design),
      arg(() => limits),
      garbage(),
      garbage(),
      smallOptions(),
    ),
  () =>
    v.workspaceSlice(
      arg(() => design),
      arg(() => limits),
      rand() - 0.5,
      [0, 0],
      mutate(smallOptions(), 0),
    ),
  () =>
    v.torsionMap(
      arg(() => design),
      arg(() => limits),
      garbage(),
      { resolution: 2 },
    ),
  () =>
    v.torsionMap(
      arg(() => design),
      arg(() => limits),
      0,
      mutate({ resolution: 2, extent: 0.5 }, 0),
    ),
  () => {
    const w = new v.Workspace(
      arg(() => design),
      arg(() => limits),
      mutate(smallOptions(), 0),
    );
    try {
      w.step();
      w.progress();
      return pick([
        () => w.mesh(garbage()),
        () => w.obj(garbage()),
        () => w.stl(garbage(), garbage()),
      ])();
    } finally {
      w.free();
    }
  },
];

test(`${CALLS} garbage calls never trap`, () => {
  let threw = 0;
  for (let i = 0; i < CALLS; i++) {
    const call = pick(exports);
    try {
      call();
    } catch (e) {
      threw++;
      if (e instanceof WebAssembly.RuntimeError || !(e instanceof Error) || !e.message) {
        assert.fail(`call ${i} (export #${exports.indexOf(call)}): ${e?.stack ?? e}`);
      }
    }
  }
  // The loop must exercise both outcomes, and the module must still work afterwards.
  assert.ok(threw > CALLS / 10 && threw < CALLS, `threw ${threw} of ${CALLS}`);
  assert.equal(v.inverseKinematics(design, limits, v.homeOrientation(design))[0].valid, true);
});

// Arguments that throw while they are read (issue 12): Proxies with throwing traps, a revoked
// Proxy, throwing getters, getters throwing a Symbol or an object whose toString throws, each as
// a whole argument or nested at a leaf of a valid one, over every export with arguments. Each
// call must throw an Error naming the argument or field, and afterwards the module must answer
// exactly as before, its handles still usable, its memory bounded. A bounded slice runs here;
// VERTEBRA_FUZZ_THROWING=1000000 runs the full issue-12 count.
const THROWING = Number(process.env.VERTEBRA_FUZZ_THROWING ?? 10_000);
const MEMORY_CEILING = 64 * 1024 * 1024;

test(`${THROWING} calls with throwing arguments never escape nor corrupt the module`, () => {
  const ypr = { yaw: 0.8, pitch: 0.1, roll: -0.05 };
  const before = v.inverseKinematics(design, limits, ypr);
  const handles = makeHandles();
  const calls = exportCalls(handles);
  const kinds = Object.entries(throwingKinds);
  const seen = new Set();
  let memoryAfterWarmUp = 0;
  for (let i = 0; i < THROWING; i++) {
    if (i === Math.min(1000, THROWING >> 1)) memoryAfterWarmUp = v.memoryBytes();
    const [name, argNames, args, call] = calls[i % calls.length];
    const [kind, make] = kinds[Math.floor(rand() * kinds.length)];
    const k = Math.floor(rand() * args.length);
    const paths = leafPaths(args[k]);
    const path = paths[Math.floor(rand() * paths.length)];
    const bad = [...args];
    bad[k] = withLeaf(args[k], path, make());
    let error = null;
    try {
      call(bad);
    } catch (e) {
      error = e;
    }
    const where = `call ${i}: ${name}, ${argNames[k]} at [${path}] is a ${kind}`;
    assert.ok(
      error instanceof Error,
      `${where}: ${error === null ? "returned" : `threw ${typeof error}`}`,
    );
    assert.ok(!(error instanceof WebAssembly.RuntimeError), `${where}: trap ${error.message}`);
    assert.match(error.message, new RegExp(`^${argNames[k]}[.\\[:]`), where);
    assert.ok(
      ![...error.message].some((c) => c.charCodeAt(0) < 32),
      `${where}: a control character`,
    );
    seen.add(`${name}/${kind}`);
  }
  assert.ok(
    seen.size >= Math.min(THROWING, calls.length * kinds.length) * 0.9,
    `${seen.size} pairs`,
  );
  // Exactly as before, handles still usable (none left borrowed), memory bounded.
  assert.deepEqual(v.inverseKinematics(design, limits, ypr), before);
  assert.deepEqual(handles.d.inverseKinematics(limits, ypr), before);
  assert.notEqual(handles.w.step(), null);
  assert.equal(handles.e.frame(0.2).vertebrae, 10);
  for (const h of Object.values(handles)) h.free();
  const memory = v.memoryBytes();
  console.log(
    `# ${THROWING} throwing calls: wasm memory ${memoryAfterWarmUp} B after warm-up, ${memory} B after`,
  );
  assert.ok(memory <= MEMORY_CEILING, `wasm memory ${memory} B over ${MEMORY_CEILING}`);
  assert.ok(memory - memoryAfterWarmUp <= 1024 * 1024, `grew ${memory - memoryAfterWarmUp} B`);
});
