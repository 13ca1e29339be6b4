// One facade owns the unit conversions: no file of web/src but the facade's unit module
// (kinematics/units.js, re-exported by kinematics/wasm.js) defines or applies a degree factor of
// its own (`Math.PI / 180`, `180 / Math.PI`, `* 180) / Math.PI`, 57.29…, 0.01745…); they import
// DEG, toDeg, toRad (or DEG_AREA, DEG_VOLUME) instead.
import assert from "node:assert/strict";
import { readdirSync, readFileSync } from "node:fs";
import { join, relative } from "node:path";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import { DEG, DEG_AREA, DEG_VOLUME, toDeg, toRad } from "../../web/src/kinematics/units.js";

const src = fileURLToPath(new URL("../../web/src/", import.meta.url));
const FACTOR = [
  /Math\.PI\s*\)?\s*\/\s*\(?\s*180\b/,
  /\b180\s*\)?\s*\/\s*\(?\s*Math\.PI\b/,
  /\b57\.29\d*/,
  /\b0\.01745\d*/,
];

/** Every .js file under `dir`, relative to web/src. */
function files(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    if (e.isDirectory()) return files(path);
    return e.name.endsWith(".js") ? [relative(src, path)] : [];
  });
}

/** The lines of `text` that convert degrees by themselves (comments left out). */
function ownFactors(text) {
  return text
    .split("\n")
    .map((line, i) => [i + 1, line.replace(/\/\/.*$/, "").replace(/\/\*.*?\*\//g, "")])
    .filter(([, code]) => FACTOR.some((re) => re.test(code)))
    .map(([n, code]) => `${n}: ${code.trim()}`);
}

test("the check sees the forms a degree factor takes", () => {
  for (const line of [
    "const DEG = 180 / Math.PI;",
    "const rad = (deg) => (deg * Math.PI) / 180;",
    "azimuth: (a * 180) / Math.PI,",
    "const DEG3 = (180 / Math.PI) ** 3;",
    "x * 57.29577951308232",
    "x * 0.017453292519943295",
  ]) {
    assert.equal(ownFactors(line).length, 1, line);
  }
  for (const line of ["toRad(a)", "// 180 / Math.PI in a comment", "min: -180, max: 180"]) {
    assert.deepEqual(ownFactors(line), [], line);
  }
});

test("no web/src file but the facade's unit module converts degrees by itself", () => {
  const found = files(src)
    .filter((f) => f !== join("kinematics", "units.js"))
    .flatMap((f) => ownFactors(readFileSync(join(src, f), "utf8")).map((l) => `${f}:${l}`));
  assert.deepEqual(found, []);
});

test("the facade's factors", () => {
  assert.equal(DEG, Math.PI / 180);
  assert.equal(toRad(180), Math.PI);
  assert.equal(toDeg(Math.PI / 4), 45);
  assert.equal(toRad(toDeg(0.1)), 0.1);
  assert.equal(DEG_AREA, (180 / Math.PI) ** 2);
  assert.equal(DEG_VOLUME, (180 / Math.PI) ** 3);
});
