// Handles (Design, Workspace, Eel) as issue 12 attacked them: methods called on a foreign
// `this`, use after free(), calls made from inside an argument's getter, and handles used after
// calls whose arguments threw (none is left borrowed).
import assert from "node:assert/strict";
import { test } from "node:test";
import { thrown, vertebra as v } from "./helpers.mjs";
import { throwingKinds } from "./throwers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const ypr = { yaw: 0.8, pitch: 0.1, roll: 0 };
const small = { rays: 6, torsionStep: 0.6 };

function throwsType(f, pattern) {
  const e = thrown(f);
  assert.ok(e instanceof TypeError, `not a TypeError: ${e?.message ?? String(e)}`);
  assert.match(e.message, pattern);
}

test("methods called on a foreign `this` throw a TypeError naming the class", () => {
  const d = new v.Design(design);
  const w = new v.Workspace(design, limits, small);
  const e = new v.Eel(design, limits);
  throwsType(
    () => v.Design.prototype.free.call(w),
    /^this: Design\.prototype\.free called on a Workspace, not on a Design$/,
  );
  throwsType(
    () => v.Design.prototype.spec.call(w),
    /^this: Design\.prototype\.spec called on a Workspace/,
  );
  throwsType(
    () => v.Design.prototype.inverseKinematics.call(e, limits, ypr),
    /on an Eel, not on a Design/,
  );
  throwsType(
    () => v.Workspace.prototype.step.call({ __wbg_ptr: 2 ** 31 }),
    /^this: Workspace\.prototype\.step called on an object that is not a vertebra handle/,
  );
  throwsType(() => v.Workspace.prototype.step.call(d), /called on a Design/);
  throwsType(() => v.Workspace.prototype.free.call(e), /called on an Eel/);
  throwsType(() => v.Eel.prototype.frame.call(undefined, 0), /called on undefined, not on an Eel/);
  throwsType(() => v.Design.prototype.spec.call(new Proxy({}, {})), /not a vertebra handle/);
  throwsType(
    () => v.Design.prototype.spec.call(Object.create(v.Design.prototype)),
    /not a vertebra handle/,
  );
  // Nothing was freed or corrupted: each handle still answers.
  assert.equal(d.spec().legs.length, 2);
  assert.notEqual(w.step(), null);
  assert.equal(e.frame(0).vertebrae, 10);
  assert.deepEqual(d.inverseKinematics(limits, ypr), v.inverseKinematics(design, limits, ypr));
  assert.ok(d instanceof v.Design && w instanceof v.Workspace && e instanceof v.Eel);
  assert.ok(v.Design.preset("parallel-axes") instanceof v.Design);
  for (const h of [d, w, e]) h.free();
});

test("use after free() says which object was freed; a second free() does nothing", () => {
  const d = new v.Design(design);
  const w = new v.Workspace(design, limits, small);
  const e = new v.Eel(design, limits);
  d.free();
  w.free();
  e.free();
  assert.match(thrown(() => d.spec()).message, /^this: Design was freed/);
  assert.match(thrown(() => d.inverseKinematics(limits, ypr)).message, /Design was freed/);
  assert.match(thrown(() => w.step()).message, /^this: Workspace was freed/);
  assert.match(thrown(() => w.progress()).message, /Workspace was freed/);
  assert.match(thrown(() => e.frame(0)).message, /^this: Eel was freed/);
  d.free();
  w[Symbol.dispose]?.();
  assert.doesNotMatch(thrown(() => d.spec()).message, /null pointer/);
});

test("after calls whose arguments throw, handles are not left borrowed", () => {
  const d = new v.Design(design);
  const w = new v.Workspace(design, limits, small);
  const e = new v.Eel(design, limits);
  for (let i = 0; i < 500; i++) {
    for (const make of Object.values(throwingKinds)) {
      assert.ok(thrown(() => d.inverseKinematics(limits, make())) instanceof Error);
      assert.ok(thrown(() => d.checkPose(make(), ypr, [0, 0, 0])) instanceof Error);
      assert.ok(thrown(() => w.mesh(make())) instanceof Error);
      assert.ok(thrown(() => w.stl("workspace", make())) instanceof Error);
      assert.ok(thrown(() => e.frame(make())) instanceof Error);
    }
  }
  assert.notEqual(w.step(), null);
  assert.equal(w.progress().slices, 1);
  assert.equal(e.frame(0.1).vertebrae, 10);
  assert.equal(
    d.inverseKinematics(limits, ypr).length,
    v.inverseKinematics(design, limits, ypr).length,
  );
  for (const h of [d, w, e]) h.free();
  const h = new v.Design(design);
  h.free();
});

test("a call made from inside an argument's getter is refused, and nothing breaks", () => {
  const w = new v.Workspace(design, limits, small);
  const reentrant = {
    yaw: 0.8,
    pitch: 0.1,
    get roll() {
      v.inverseKinematics(design, limits, ypr);
      return 0;
    },
  };
  const e = thrown(() => v.inverseKinematics(design, limits, reentrant));
  assert.match(
    e.message,
    /^ypr\.roll: could not be read: inverseKinematics: called from inside inverseKinematics/,
  );
  // A getter that frees the handle whose method is reading it.
  const surface = new Proxy(
    {},
    {
      ownKeys() {
        w.free();
        return [];
      },
    },
  );
  assert.match(
    thrown(() => w.mesh(surface)).message,
    /^surface: could not be read: Workspace\.free: called from inside Workspace\.mesh/,
  );
  assert.notEqual(w.step(), null);
  w.free();
  assert.equal(v.inverseKinematics(design, limits, ypr).length > 0, true);
});
