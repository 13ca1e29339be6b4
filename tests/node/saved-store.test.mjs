// Saved designs as data (web/src/explore/saved-store.js, issue 14 item 2): the stored text is
// outside input (bounded, each entry through the core's validation, the bad ones dropped with
// one message line), and a design file the page writes is one the native CLI reads, measured
// by `vertebra compare` with the page's flags to the same numbers as the page's row (1e-9
// relative, as tests/node/explore-cli.test.mjs).
import assert from "node:assert/strict";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test } from "node:test";
import {
  cleanName,
  cliArgs,
  designFileText,
  fileName,
  MAX_SAVED,
  MAX_STORE_CHARS,
  parseDesignFile,
  parseStore,
  storeText,
} from "../../web/src/explore/saved-store.js";
import { cliJson, vertebra as v } from "./helpers.mjs";

const check = { design: (d) => v.validateDesign(d), limits: (l) => v.validateLimits(l) };
/** The Compare table's resolution (web/src/explore/api.js COMPARE_OPTIONS). */
const COMPARE_OPTIONS = { workspace: {}, maxWork: 1e9 };

const longer = () => {
  const d = v.presetDesign("parallel-axes");
  d.legs[0].crankLength = 0.9;
  d.legs[1].rodLength = 1.05;
  return v.validateDesign(d);
};
const entry = (name, design = longer(), limits = v.defaultLimits()) => ({
  name,
  design,
  limits,
});

test("a stored list reads back as written", () => {
  const entries = [entry("long crank"), entry("proto", longer(), v.paperPrototypeLimits())];
  const got = parseStore(storeText(entries), check);
  assert.equal(got.problem, null);
  assert.deepEqual(got.entries, entries);
  assert.deepEqual(parseStore(null, check), { entries: [], problem: null });
});

test("hostile stored text gives no designs and one message line, never a throw", () => {
  const cases = [
    ["{not json", /not JSON/],
    ["x".repeat(MAX_STORE_CHARS + 1), /over 65536/],
    ["[]", /not \{version: 1/],
    ["null", /not \{version: 1/],
    ['{"version":2,"designs":[]}', /not \{version: 1/],
    ['{"version":1,"designs":{}}', /not \{version: 1/],
    ["[".repeat(60000), /not JSON/],
    [42, /not text/],
  ];
  for (const [text, why] of cases) {
    const got = parseStore(text, check);
    assert.deepEqual(got.entries, [], String(text).slice(0, 20));
    assert.match(got.problem, why);
    assert.ok(!got.problem.includes("\n") && got.problem.length <= 240);
  }
});

test("bad entries are dropped by name of their field, the good ones kept", () => {
  const good = entry("fine");
  const broken = structuredClone(good);
  broken.design.legs[0].crankLength = -1;
  const doc = {
    version: 1,
    designs: [
      good,
      { ...good, name: "no legs", design: { legs: 5 } },
      { ...broken, name: "negative crank" },
      { ...good, name: "bad limits", limits: { coneLimit: "wide" } },
      { ...good, name: "extra", evil: true },
      { ...good, name: 7 },
      { ...good, name: "parallel-axes" },
      { ...good, name: "\u0000\u001b \t" },
      good,
      "a string",
      null,
    ],
  };
  const got = parseStore(JSON.stringify(doc), check);
  assert.deepEqual(
    got.entries.map((e) => e.name),
    ["fine"],
  );
  assert.match(got.problem, /ignored 10 stored entries \(entry 2: design\.legs: invalid type/);
  const printable = (t) => [...t].every((c) => c.charCodeAt(0) >= 0x20);
  assert.ok(printable(got.problem));
  // The errors name the field as the core does.
  const one = (d) => parseStore(JSON.stringify({ version: 1, designs: [good, d] }), check).problem;
  assert.match(one({ ...broken, name: "b" }), /entry 2: .*legs\[0\]\.crankLength/);
  assert.match(one({ ...good, name: "b", limits: { coneLimit: "wide" } }), /limits\.coneLimit/);
  assert.match(one({ ...good, name: "fine" }), /repeated/);
  // A hostile key is shown escaped, on one line.
  const evil = one({ ...good, name: "k", "evil\n\u001b[2J": 1 });
  assert.match(evil, /unknown key evil\\n\\u\{1b\}\[2J/);
  assert.ok(printable(evil));
});

test("at most MAX_SAVED entries are kept; names are cleaned and bounded", () => {
  const many = Array.from({ length: MAX_SAVED + 3 }, (_, k) => entry(`d${k}`));
  const got = parseStore(JSON.stringify({ version: 1, designs: many }), check);
  assert.equal(got.entries.length, MAX_SAVED);
  assert.match(got.problem, /after the 12th/);
  assert.equal(cleanName("  a\n\tb  "), "a b");
  assert.throws(() => cleanName("   "), /must not be empty/);
  assert.throws(() => cleanName("x".repeat(61)), /at most 60/);
  assert.throws(() => cleanName("Custom (current)"), /row of the table/);
  assert.equal(fileName("my design: v2/../x"), "my-design-v2-..-x.json");
  assert.equal(fileName("///"), "design.json");
});

test("a design file reads back to the same design; bad ones are refused naming the field", () => {
  const d = longer();
  assert.deepEqual(parseDesignFile(designFileText(d), check), d);
  assert.throws(() => parseDesignFile("{", check), /design file: not valid JSON/);
  assert.throws(() => parseDesignFile("[1]", check), /must be a JSON object/);
  assert.throws(
    () => parseDesignFile(JSON.stringify({ ...d, limits: {} }), check),
    /design file .*limits/,
  );
});

test("the page's design file and flags give `vertebra compare` the page's numbers", () => {
  const dir = mkdtempSync(join(tmpdir(), "vertebra-saved-"));
  try {
    for (const limits of [v.defaultLimits(), v.paperPrototypeLimits()]) {
      const design = longer();
      const file = join(dir, fileName("long crank"));
      writeFileSync(file, designFileText(design));
      const out = cliJson(cliArgs(file, limits));
      assert.equal(out.rows.length, 1);
      const page = v.designMetrics(design, limits, COMPARE_OPTIONS);
      const cli = out.rows[0];
      const close = (a, b, what) =>
        assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a)), `${what}: ${a} ≠ ${b}`);
      close(cli.volume_deg3, page.volumeDeg3, "volume");
      close(cli.so3_fraction, page.so3Fraction, "so3");
      close(cli.mean_dexterity, page.meanDexterity, "mean 1/κ");
      close(cli.min_dexterity, page.minDexterity, "min 1/κ");
      close(cli.min_abs_det_a, page.minAbsDetA, "min |det A|");
      for (const [k, x] of cli.torsion_range.entries()) close(x, page.torsionRange[k], "torsion");
      for (const [k, x] of cli.joint_ranges.flat().entries())
        close(x, page.jointRanges.flat()[k], "joints");
      assert.equal(cli.slices, page.slices);
      assert.equal(cli.samples, page.samples);
      assert.deepEqual(
        cli.bound_by.map((b) => b.constraint),
        page.boundBy.map((b) => b.constraint),
      );
      for (const [k, b] of cli.bound_by.entries())
        close(b.share, page.boundBy[k].share, "bound_by");
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
