// The MJCF exports (issue 15) as a user calls them: `vertebraMjcf` is the native
// `vertebra export --format mjcf` byte for byte, `eelMjcf` the eel model with the gait in its
// comment, `eelCtrlCsv` the rows of `vertebra swim --format mjcf-ctrl`; bad input throws an
// Error naming the argument.
import assert from "node:assert/strict";
import { test } from "node:test";
import { cliText, thrown, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-axes");
const limits = v.defaultLimits();

const cli = cliText;

const NUMBER = /-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/g;

/** Equal texts up to the last bits of their numbers (wasm's libm and the native one differ by an ulp). */
function sameText(got, want) {
  assert.equal(got.replace(NUMBER, "#"), want.replace(NUMBER, "#"));
  const a = got.match(NUMBER) ?? [];
  const b = want.match(NUMBER) ?? [];
  assert.equal(a.length, b.length);
  a.forEach((x, i) => {
    const [p, q] = [Number(x), Number(b[i])];
    assert.ok(Math.abs(p - q) <= 1e-13 * Math.max(1, Math.abs(q)), `number ${i}: ${x} vs ${b[i]}`);
  });
}

test("vertebraMjcf is the CLI's export, number for number", () => {
  const want = cli(["export", "--format", "mjcf", "--design", "parallel-axes", "--scale", "0.05"]);
  const got = v.vertebraMjcf(design, limits, 0.05, "design parallel-axes (vertebra export)");
  sameText(got, want);
  assert.match(got, /<position name="theta3" joint="yaw"/);
});

test("eelMjcf records the gait and equals the CLI's eel otherwise", () => {
  const want = cli(["export", "--format", "mjcf", "--eel", "--design", "parallel-axes"]);
  const gait = { ...v.defaultGait(), direction: "backward" };
  const got = v.eelMjcf(
    design,
    limits,
    gait,
    undefined,
    undefined,
    "design parallel-axes (vertebra export)",
  );
  assert.match(got, /gait: frequency 1 Hz, wavelength 0.6 body lengths, .*direction backward/);
  const drop = (s) => s.replace(/\n {2}gait: [^\n]*/, "");
  sameText(drop(got), drop(want));
  assert.equal((got.match(/<position /g) ?? []).length, 30);
});

test("eelCtrlCsv has the CLI's header and rows", () => {
  const want = cli(["swim", "--format", "mjcf-ctrl", "--duration", "0.5", "--rate", "10"]);
  const got = v.eelCtrlCsv(v.presetDesign("parallel-actuators"), limits, null, null, {
    duration: 0.5,
    rate: 10,
  });
  const data = (s) =>
    s
      .trimEnd()
      .split("\n")
      .filter((l) => !l.startsWith("#"));
  sameText(data(got).join("\n"), data(want).join("\n"));
  assert.equal(data(got)[0].split(",").length, 31);
});

test("bad arguments throw an Error naming them", () => {
  assert.match(thrown(() => v.vertebraMjcf(design, limits, -1)).message, /^scale: /);
  assert.match(
    thrown(() => v.vertebraMjcf(design, limits, "2")).message,
    /^scale: must be a number/,
  );
  assert.match(
    thrown(() => v.vertebraMjcf(design, limits, 1, 7)).message,
    /^note: must be a string/,
  );
  assert.match(
    thrown(() => v.vertebraMjcf(design, limits, 1, "x".repeat(5000))).message,
    /^note: /,
  );
  const bad = structuredClone(design);
  bad.legs[0].rodLength = -1;
  assert.match(thrown(() => v.vertebraMjcf(bad, limits)).message, /^design\.legs\[0\]\.rodLength/);
  assert.match(thrown(() => v.eelMjcf(design, { coneLimit: 9 })).message, /^limits\.coneLimit/);
  assert.match(
    thrown(() => v.eelMjcf(design, limits, { wavelength: 0 })).message,
    /^gait\.wavelength/,
  );
  assert.match(
    thrown(() => v.eelCtrlCsv(design, limits, null, null, { rate: 1e9 })).message,
    /^options\./,
  );
  // Still usable after the errors.
  assert.match(v.vertebraMjcf(design, limits), /<\/mujoco>\n$/);
});
