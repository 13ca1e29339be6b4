// Arguments that throw while they are read (issue 12), and every export with arguments as a
// table of calls whose argument `i` can be replaced: what the throwing fuzz of fuzz.test.mjs and
// the handle tests of handles.test.mjs call.
import { vertebra as v } from "./helpers.mjs";

const boom = () => new Error("boom");

/** Each kind makes a fresh value whose reading throws (or, for `getPrototypeOf`, runs a trap the
 * module must never call; its target has an unknown key, so the call still fails). */
export const throwingKinds = {
  ownKeys: () =>
    new Proxy(
      { a: 1 },
      {
        ownKeys: () => {
          throw boom();
        },
      },
    ),
  get: () =>
    new Proxy(
      { a: 1 },
      {
        get: () => {
          throw boom();
        },
      },
    ),
  getOwnPropertyDescriptor: () =>
    new Proxy(
      { a: 1 },
      {
        getOwnPropertyDescriptor: () => {
          throw boom();
        },
      },
    ),
  getPrototypeOf: () =>
    new Proxy(
      { bogus: 1 },
      {
        getPrototypeOf: () => {
          throw boom();
        },
      },
    ),
  arrayGet: () =>
    new Proxy([0, 0, 0], {
      get: () => {
        throw boom();
      },
    }),
  revoked: () => {
    const r = Proxy.revocable({}, {});
    r.revoke();
    return r.proxy;
  },
  getter: () => ({
    get a() {
      throw boom();
    },
  }),
  getterThrowingSymbol: () => ({
    get a() {
      throw Symbol("thrown");
    },
  }),
  getterThrowingBadToString: () => ({
    get a() {
      throw {
        toString() {
          throw boom();
        },
        get message() {
          throw boom();
        },
      };
    },
  }),
  badToString: () => ({
    toString() {
      throw boom();
    },
    [Symbol.toPrimitive]() {
      throw boom();
    },
  }),
};

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const ypr = { yaw: 0.8, pitch: 0.1, roll: 0 };
const tt = { azimuth: 0.1, tilt: 0.2, torsion: 0 };
const theta = [0, 0, Math.PI / 4];
const small = { rays: 4, torsionStep: 1.5 };

/** [name, argument names, valid arguments, call(args)] for every export that takes arguments. */
export function exportCalls(handles) {
  const { d, w, e } = handles;
  return [
    ["presetDesign", ["name"], ["parallel-axes"], (a) => v.presetDesign(...a)],
    ["validateDesign", ["design"], [design], (a) => v.validateDesign(...a)],
    ["homeOrientation", ["design"], [design], (a) => v.homeOrientation(...a)],
    ["yprToTiltTorsion", ["design", "ypr"], [design, ypr], (a) => v.yprToTiltTorsion(...a)],
    ["tiltTorsionToYpr", ["design", "tt"], [design, tt], (a) => v.tiltTorsionToYpr(...a)],
    ["yprToQuaternion", ["ypr"], [ypr], (a) => v.yprToQuaternion(...a)],
    ["quaternionToYpr", ["q"], [{ w: 1, x: 0, y: 0, z: 0 }], (a) => v.quaternionToYpr(...a)],
    [
      "inverseKinematics",
      ["design", "limits", "ypr"],
      [design, limits, ypr],
      (a) => v.inverseKinematics(...a),
    ],
    [
      "directKinematics",
      ["design", "limits", "theta"],
      [design, limits, theta],
      (a) => v.directKinematics(...a),
    ],
    [
      "jacobians",
      ["design", "limits", "ypr", "theta"],
      [design, limits, ypr, theta],
      (a) => v.jacobians(...a),
    ],
    [
      "checkPose",
      ["design", "limits", "ypr", "theta"],
      [design, limits, ypr, theta],
      (a) => v.checkPose(...a),
    ],
    ["poseGeometry", ["design", "ypr", "theta"], [design, ypr, theta], (a) => v.poseGeometry(...a)],
    [
      "workspaceSlice",
      ["design", "limits", "torsion", "center", "options"],
      [design, limits, 0, [0, 0], small],
      (a) => v.workspaceSlice(...a),
    ],
    [
      "computeWorkspace",
      ["design", "limits", "options"],
      [design, limits, small],
      (a) => v.computeWorkspace(...a),
    ],
    [
      "torsionMap",
      ["design", "limits", "torsion", "options"],
      [design, limits, 0, { resolution: 2 }],
      (a) => v.torsionMap(...a),
    ],
    [
      "swim",
      ["design", "limits", "gait", "body", "options"],
      [design, limits, {}, { vertebrae: 2 }, { duration: 0.02 }],
      (a) => v.swim(...a),
    ],
    [
      "swimFrame",
      ["design", "limits", "gait", "body", "t"],
      [design, limits, {}, {}, 0.1],
      (a) => v.swimFrame(...a),
    ],
    ["new Design", ["design"], [design], (a) => new v.Design(...a).free()],
    ["Design.preset", ["name"], ["parallel-axes"], (a) => v.Design.preset(...a).free()],
    [
      "new Workspace",
      ["design", "limits", "options"],
      [design, limits, small],
      (a) => new v.Workspace(...a).free(),
    ],
    [
      "new Eel",
      ["design", "limits", "gait", "body"],
      [design, limits, {}, {}],
      (a) => new v.Eel(...a).free(),
    ],
    ["Design.yprToTiltTorsion", ["ypr"], [ypr], (a) => d.yprToTiltTorsion(...a)],
    ["Design.tiltTorsionToYpr", ["tt"], [tt], (a) => d.tiltTorsionToYpr(...a)],
    [
      "Design.inverseKinematics",
      ["limits", "ypr"],
      [limits, ypr],
      (a) => d.inverseKinematics(...a),
    ],
    [
      "Design.directKinematics",
      ["limits", "theta"],
      [limits, theta],
      (a) => d.directKinematics(...a),
    ],
    [
      "Design.jacobians",
      ["limits", "ypr", "theta"],
      [limits, ypr, theta],
      (a) => d.jacobians(...a),
    ],
    [
      "Design.checkPose",
      ["limits", "ypr", "theta"],
      [limits, ypr, theta],
      (a) => d.checkPose(...a),
    ],
    ["Design.poseGeometry", ["ypr", "theta"], [ypr, theta], (a) => d.poseGeometry(...a)],
    ["Workspace.mesh", ["surface"], ["workspace"], (a) => w.mesh(...a)],
    ["Workspace.stl", ["surface", "name"], ["workspace", "x"], (a) => w.stl(...a)],
    ["Workspace.stlBinary", ["surface"], ["joints"], (a) => w.stlBinary(...a)],
    ["Workspace.obj", ["surface"], ["joints"], (a) => w.obj(...a)],
    ["Eel.frame", ["t"], [0.1], (a) => e.frame(...a)],
  ];
}

/** The handles `exportCalls` uses; free them with `freeHandles`. */
export function makeHandles() {
  return {
    d: new v.Design(design),
    w: new v.Workspace(design, limits, small),
    e: new v.Eel(design, limits),
  };
}

/** `value` with the leaf at `path` (keys and indices) replaced by `leaf`. */
export function withLeaf(value, path, leaf) {
  if (path.length === 0) return leaf;
  const copy = Array.isArray(value) ? [...value] : { ...value };
  copy[path[0]] = withLeaf(value[path[0]], path.slice(1), leaf);
  return copy;
}

/** The paths of every leaf of a plain value (where a thrower can be nested). */
export function leafPaths(value, prefix = []) {
  if (value === null || typeof value !== "object") return [prefix];
  const keys = Object.keys(value);
  if (keys.length === 0) return [prefix];
  return [
    prefix,
    ...keys.flatMap((k) => leafPaths(value[k], [...prefix, Array.isArray(value) ? Number(k) : k])),
  ];
}
