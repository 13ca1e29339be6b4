// @ts-check
// The page's state as URL parameters: the schema (every parameter with its type, range and
// default), a parser that rejects parameters one by one (a rejected parameter falls back to its
// default and is reported), and the serializer for "copy link". Pure functions, no DOM: the
// README's parameter table is checked against PARAMS by tests/web/share-state.test.mjs.
//
// Every angle is in degrees, as on the page (the CLI's `--deg` convention); lengths are in the
// design's unit. Numbers are written with JavaScript's shortest round-trip form, so a link
// reproduces the page's numbers bit for bit.

import { toDeg, toRad } from "../kinematics/units.js";
import { visible } from "../text.js";

export const PRESETS = ["parallel-actuators", "parallel-axes", "orthogonal-axes"];
export const TABS = ["polar", "workspace", "joints", "design", "swim", "compare"];
export const VIEWS = ["all", "vertebra", "polar", "workspace", "joints"];
export const DRIVES = ["ypr", "tt", "joints"];

/**
 * The three ways to give the pose (one per link; the first given wins). Independent of `drive`
 * (which sliders are shown): the serializer picks the group that reproduces the pose exactly.
 */
export const POSE_GROUPS = {
  ypr: ["yaw", "pitch", "roll"],
  tt: ["azimuth", "tilt", "torsion"],
  joints: ["theta1", "theta2", "theta3"],
};

/** Each leg field: name, how many numbers, their bounds. @type {[string, number, number, number][]} */
const LEG_FIELDS = [
  ["pivot", 3, -2, 2],
  ["axis", 3, -2, 2],
  ["crank", 3, -2, 2],
  ["crankLength", 1, 0.05, 3],
  ["rodLength", 1, 0.05, 3],
  ["platformRadius", 1, 0.05, 3],
];
const LEG_SIZE = LEG_FIELDS.reduce((n, f) => n + f[1], 0);

const angle = (name, min, max, doc) => ({ name, type: "number", min, max, default: null, doc });

/**
 * The schema. `default: null` on a pose angle means "the design's home pose" (tilt-and-torsion
 * angles are relative to it, so their home is 0).
 */
export const PARAMS = [
  { name: "embed", type: "bool", default: false, doc: "1: minimal chrome for an iframe" },
  {
    name: "view",
    type: "enum",
    values: VIEWS,
    default: "all",
    doc: "show a single view: the 3D vertebra, the cross-section, the workspace or the joint space",
  },
  { name: "tab", type: "enum", values: TABS, default: "polar", doc: "the open plot tab" },
  {
    name: "design",
    type: "enum",
    values: [...PRESETS, "custom"],
    default: PRESETS[0],
    doc: "a preset, or custom (then `legs` is required)",
  },
  {
    name: "legs",
    type: "list",
    length: 2 * LEG_SIZE,
    min: -3,
    max: 3,
    default: null,
    doc: "custom design, 24 numbers: per leg A (3), i (3), u (3), L, ρ, p (Eq. 1)",
  },
  {
    name: "home",
    type: "list",
    length: 3,
    min: -180,
    max: 180,
    default: [45, 0, 0],
    doc: "custom design's home yaw, pitch, roll (°)",
  },
  {
    name: "limits",
    type: "enum",
    values: ["default", "paper-prototype"],
    default: "default",
    doc: "the limits to start from (the CLI's `--limits`); the four below override them",
  },
  {
    name: "cone-limit-deg",
    type: "number",
    min: 5,
    max: 90,
    default: 45,
    doc: "cone half-angle (°)",
  },
  {
    name: "base-clearance",
    type: "number",
    min: -0.5,
    max: 1,
    default: 0.2,
    doc: "knee below actuator",
  },
  {
    name: "rod-clearance",
    type: "number",
    min: 0,
    max: 0.5,
    default: 0.1,
    doc: "rod–rod clearance",
  },
  {
    name: "singularity-margin",
    type: "number",
    min: 0,
    max: 0.5,
    default: 0.05,
    doc: "margin kept from singularities",
  },
  {
    name: "knee-cone-rotation-deg",
    type: "number",
    min: -90,
    max: 90,
    default: 0,
    doc: "knee cones turned about A_iB_i (°), positive towards the mid-plane x = 0",
  },
  {
    name: "drive",
    type: "enum",
    values: DRIVES,
    default: "ypr",
    doc: "what the sliders drive: yaw/pitch/roll, tilt and torsion, or the joints",
  },
  angle("yaw", -180, 180, "pose as leg 3 angles: yaw = θ₃ (°)"),
  angle("pitch", -90, 90, "pitch (°)"),
  angle("roll", -180, 180, "roll (°)"),
  angle("azimuth", -180, 180, "pose as tilt and torsion from home: azimuth φ (°)"),
  angle("tilt", 0, 180, "tilt θ (°)"),
  angle("torsion", -180, 180, "torsion ψ (°), also the plotted slice"),
  angle("theta1", -180, 180, "pose as actuated joints: θ₁ (°), direct kinematics"),
  angle("theta2", -180, 180, "θ₂ (°)"),
  angle("theta3", -180, 180, "θ₃ (°)"),
  {
    name: "mode1",
    type: "enum",
    values: ["1", "-1"],
    default: "1",
    doc: "leg 1 working mode (IK)",
  },
  {
    name: "mode2",
    type: "enum",
    values: ["1", "-1"],
    default: "1",
    doc: "leg 2 working mode (IK)",
  },
  {
    name: "solution",
    type: "int",
    min: 1,
    max: 4,
    default: null,
    doc: "direct-kinematics solution #, with theta1..3 (default: nearest to home)",
  },
  {
    name: "overlay",
    type: "enum",
    values: ["inverseCondition", "detA", "none"],
    default: "inverseCondition",
    doc: "cross-section overlay",
  },
  { name: "mirror", type: "bool", default: true, doc: "draw the mirrored −ψ slice" },
  {
    name: "compare",
    type: "bool",
    default: false,
    doc: "the −ψ cross-section beside the +ψ one (Fig. 19)",
  },
  {
    name: "camera",
    type: "list",
    length: 6,
    min: -50,
    max: 50,
    default: null,
    doc: "3D view's camera: position x, y, z then target x, y, z (design units)",
  },
  ...[
    ["frequency", 0, 3, 1, "tail-beat frequency (Hz)"],
    ["wavelength", 0.2, 2, 0.6, "wavelength of the bending wave (body lengths)"],
    ["tail-amplitude-deg", 0, 60, 20, "eel-yaw amplitude at the tail (°)"],
    ["envelope-growth", 0, 5, 2, "growth of the amplitude toward the tail"],
    ["dive-pitch-deg", -20, 20, 0, "constant pitch bend of every vertebra (°)"],
  ].map(([key, min, max, def, doc]) => ({
    name: `swim-${key}`,
    type: "number",
    min,
    max,
    default: def,
    always: true,
    doc: `Swim tab: ${doc}`,
  })),
  {
    name: "swim-direction",
    type: "enum",
    values: ["forward", "backward"],
    default: "forward",
    always: true,
    doc: "Swim tab: direction of the wave",
  },
  {
    name: "swim-roll",
    type: "bool",
    default: true,
    always: true,
    doc: "Swim tab: roll compensation",
  },
  {
    name: "play",
    type: "bool",
    default: null,
    doc: "animate (default: 1 unless a pose is given or reduced motion is preferred)",
  },
];

export const BY_NAME = new Map(PARAMS.map((p) => [p.name, p]));
export const LIMIT_KEYS = {
  "cone-limit-deg": "coneLimitDeg",
  "base-clearance": "baseClearance",
  "rod-clearance": "rodClearance",
  "singularity-margin": "singularityMargin",
  "knee-cone-rotation-deg": "kneeConeRotationDeg",
};

/** Longest accepted value and number of parameters: a link is not a place for megabytes. */
export const MAX_VALUE_LENGTH = 600;
export const MAX_PARAMS = 60;

/** The swim parameters and the Swim tab's gait keys (web/src/swim/index.js). */
export const SWIM_KEYS = {
  "swim-frequency": "frequency",
  "swim-wavelength": "wavelength",
  "swim-tail-amplitude-deg": "tailAmplitudeDeg",
  "swim-envelope-growth": "envelopeGrowth",
  "swim-dive-pitch-deg": "divePitchDeg",
  "swim-direction": "direction",
  "swim-roll": "rollCompensation",
};

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d{1,3})?$/;

/** A strictly written decimal number ("0x10", "1e999", "NaN", " 1" are not). */
export function parseNumber(text) {
  if (!NUMBER.test(text)) return null;
  const x = Number(text);
  return Number.isFinite(x) ? x : null;
}

const inRange = (p, x) => x >= p.min && x <= p.max;

/** Parses one value; returns {value} or {reason}. */
export function parseValue(p, text) {
  if (text.length > MAX_VALUE_LENGTH)
    return { reason: `longer than ${MAX_VALUE_LENGTH} characters` };
  switch (p.type) {
    case "bool":
      if (text === "1" || text === "true") return { value: true };
      if (text === "0" || text === "false") return { value: false };
      return { reason: "expected 0 or 1" };
    case "enum":
      return p.values.includes(text)
        ? { value: text }
        : { reason: `expected one of ${p.values.join(", ")}` };
    case "int":
    case "number": {
      const x = parseNumber(text);
      if (x === null) return { reason: "not a finite decimal number" };
      if (p.type === "int" && !Number.isInteger(x)) return { reason: "not an integer" };
      if (!inRange(p, x)) return { reason: `outside [${p.min}, ${p.max}]` };
      return { value: x };
    }
    case "list": {
      const parts = text.split(",");
      if (parts.length !== p.length)
        return { reason: `expected ${p.length} comma-separated numbers` };
      const xs = parts.map(parseNumber);
      const bad = xs.findIndex((x) => x === null || !inRange(p, x));
      if (bad >= 0) return { reason: `item ${bad + 1} is not a number in [${p.min}, ${p.max}]` };
      return { value: xs };
    }
    default:
      return { reason: "unsupported type" };
  }
}

/** At most `n` characters of a rejected value, for the notice (shown as text, never as HTML). */
export const shorten = (text, n = 40) => (text.length > n ? `${text.slice(0, n)}…` : text);

/** The most rejected parameters the notice lists one by one. */
export const NOTICE_ITEMS = 8;

/**
 * What the notice of rejected parameters says: its title, one line per parameter (at most
 * NOTICE_ITEMS, each name, value and reason made visible), and how many more were rejected.
 * @param {{name: string, value: string, reason: string}[]} rejected
 */
export function noticeLines(rejected) {
  const n = rejected.length;
  return {
    title: `${n} link parameter${n === 1 ? " was" : "s were"} not used; the defaults apply instead:`,
    items: rejected.slice(0, NOTICE_ITEMS).map((r) => ({
      code: visible(`${shorten(r.name)}=${shorten(r.value)}`),
      reason: visible(shorten(r.reason, 300)),
    })),
    more: Math.max(0, n - NOTICE_ITEMS),
  };
}

/**
 * Parses a query string. Returns {values, given, rejected}: `values` holds every parameter
 * (given or default), `given` the names actually accepted from the URL, `rejected` a list of
 * {name, value, reason}.
 */
export function parseState(search) {
  // An `always` parameter not given stays null: the page keeps its own value.
  const values = Object.fromEntries(
    PARAMS.map((p) => [p.name, p.always ? null : structuredClone(p.default)]),
  );
  const given = new Set();
  const rejected = [];
  const reject = (name, value, reason) =>
    rejected.push({ name: shorten(name), value: shorten(value), reason });
  let count = 0;
  let firstGroup;
  for (const [name, text] of new URLSearchParams(search)) {
    count += 1;
    if (count > MAX_PARAMS) {
      reject(name, text, `more than ${MAX_PARAMS} parameters`);
      continue;
    }
    const p = BY_NAME.get(name);
    if (!p) {
      reject(name, text, "unknown parameter");
      continue;
    }
    if (given.has(name)) {
      reject(name, text, "given twice (the first is used)");
      continue;
    }
    const r = parseValue(p, text);
    if ("reason" in r) reject(name, text, r.reason);
    else {
      values[name] = r.value;
      given.add(name);
      firstGroup ??= DRIVES.find((d) => POSE_GROUPS[d].includes(name));
    }
  }
  // Cross-parameter rules.
  // One pose group: the first one given wins, the others are reported.
  values.pose = firstGroup ?? null;
  for (const [group, names] of Object.entries(POSE_GROUPS)) {
    if (group === values.pose) continue;
    for (const n of names) {
      if (!given.has(n)) continue;
      reject(
        n,
        String(values[n]),
        `the pose is already given by ${POSE_GROUPS[values.pose].join("/")}`,
      );
      values[n] = null;
      given.delete(n);
    }
  }
  if (values.design === "custom" && !given.has("legs")) {
    reject("design", "custom", "custom needs `legs`; the default design is used");
    values.design = PRESETS[0];
    given.delete("design");
  }
  for (const n of ["legs", "home"]) {
    if (given.has(n) && values.design !== "custom") {
      reject(n, shorten(String(values[n])), "only used with design=custom");
      values[n] = structuredClone(BY_NAME.get(n).default);
      given.delete(n);
    }
  }
  if (!given.has("drive") && values.pose) values.drive = values.pose;
  if (given.has("camera")) {
    const c = values.camera;
    if (Math.hypot(c[0] - c[3], c[1] - c[4], c[2] - c[5]) < 1e-3) {
      reject("camera", c.join(","), "the camera sits on its target");
      values.camera = null;
      given.delete("camera");
    }
  }
  if (given.has("solution") && values.pose !== "joints") {
    reject("solution", String(values.solution), "only used with theta1/theta2/theta3");
    values.solution = null;
    given.delete("solution");
  }
  return { values, given, rejected };
}

const isDefault = (p, v) => JSON.stringify(p.default) === JSON.stringify(v);

const formatValue = (p, v) => {
  if (p.type === "bool") return v ? "1" : "0";
  if (p.type === "list") return v.map(String).join(",");
  return String(v);
};

/**
 * A query string ("?…") for `values` (`values.pose` names the pose group to write). Parameters
 * equal to their default are left out, except the pose, the working modes and the solution.
 */
export function serializeState(values) {
  const group = values.pose ?? null;
  const keep = new Set(["drive", ...(group ? POSE_GROUPS[group] : [])]);
  if (group === "ypr" || group === "tt") keep.add("mode1").add("mode2");
  if (group === "joints") keep.add("solution");
  // With a limits preset other than the default, the four limits are written where they
  // differ from that preset (`values.limitsBase`: its values by parameter name).
  const base = values.limits && values.limits !== "default" ? values.limitsBase : null;
  const poseNames = new Set([...Object.values(POSE_GROUPS).flat(), "mode1", "mode2", "solution"]);
  const out = new URLSearchParams();
  for (const p of PARAMS) {
    const v = values[p.name];
    if (v === null || v === undefined) continue;
    if (poseNames.has(p.name) && !keep.has(p.name)) continue;
    if ((p.name === "legs" || p.name === "home") && values.design !== "custom") continue;
    if (base && p.name in base) {
      if (!Object.is(v, base[p.name])) out.set(p.name, formatValue(p, v));
      continue;
    }
    // `always`: the page leaves these null when untouched, so a value given is written.
    if (!keep.has(p.name) && !p.always && isDefault(p, v)) continue;
    out.set(p.name, formatValue(p, v));
  }
  const s = out.toString();
  return s ? `?${s}` : "";
}

/**
 * The custom design spec (core's DesignSpec, radians for home) from the `legs`/`home` values.
 * @param {number[]} legs @param {number[]} homeDeg
 * @returns {import("vertebra-wasm").DesignSpec}
 */
export function specFromLists(legs, homeDeg) {
  const leg = (k) => {
    const xs = legs.slice(k * LEG_SIZE, (k + 1) * LEG_SIZE);
    const spec = /** @type {import("vertebra-wasm").RusLeg} */ ({});
    let i = 0;
    for (const [key, n] of LEG_FIELDS) {
      spec[key] = n === 1 ? xs[i] : xs.slice(i, i + n);
      i += n;
    }
    return spec;
  };
  return {
    legs: [leg(0), leg(1)],
    home: { yaw: toRad(homeDeg[0]), pitch: toRad(homeDeg[1]), roll: toRad(homeDeg[2]) },
  };
}

/** The `legs`/`home` values of a design spec (the inverse of specFromLists). */
export function listsFromSpec(spec) {
  const legs = spec.legs.flatMap((leg) =>
    LEG_FIELDS.flatMap(([key, n]) => (n === 1 ? [leg[key]] : leg[key])),
  );
  const h = spec.home ?? { yaw: Math.PI / 4, pitch: 0, roll: 0 };
  return { legs, home: [toDeg(h.yaw), toDeg(h.pitch), toDeg(h.roll)] };
}
