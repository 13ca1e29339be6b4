// The package's declarations carry the exports' docs as written: the docs that pass through
// binding/src/export.rs's macros (`design_exports!`, `design_free_exports!`) reach the .d.ts
// without a raw-string `r"` in front, and each `Design` method they make has its doc too.
import assert from "node:assert/strict";
import { existsSync, readFileSync } from "node:fs";
import { test } from "node:test";

const dts = new URL("../../binding/pkg-web/vertebra.d.ts", import.meta.url);
if (!existsSync(dts)) throw new Error(`${dts.pathname} is missing: run scripts/build-wasm.sh`);
const text = readFileSync(dts, "utf8");

test("no doc line of the .d.ts starts with a raw-string prefix", () => {
  const raw = text.split("\n").filter((line) => /^\s*\* r"/.test(line));
  assert.deepEqual(raw, []);
});

test("the docs speak JS: no Rust examples (doc tests) and no Rust `None`", () => {
  assert.ok(!text.includes("```"), "a fenced Rust example is left");
  assert.ok(!/`None`/.test(text), "`None` where JS gets null");
  assert.ok(!/^\s*\*\n\s*\*\//m.test(text), "a blank line closing a doc");
  // The prose around a dropped example stays.
  assert.match(text, /How each design of an exploration is measured, and the whole job's budget\./);
});

test("the macros' free functions and Design methods are documented", () => {
  assert.match(
    text,
    /\* The home orientation of a design\.\n \*\/\nexport function homeOrientation\(/,
  );
  const design = text.match(/^export class Design \{\n((?:.*\n)*?)\}$/m)?.[1] ?? "";
  assert.match(design, /\* The home orientation of a design\.\n\s+\*\/\n\s+homeOrientation\(\)/);
  for (const name of ["nearestInverse", "nearestDirect", "validateLimits", "swim", "torsionMap"]) {
    assert.match(design, new RegExp(`\\*/\\n\\s+${name}\\(`), name);
  }
});
