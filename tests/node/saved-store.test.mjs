// Saved designs as data (web/src/explore/saved-store.js, issue 14 item 2): the stored text is
// outside input (bounded, each entry through the core's validation, the bad ones dropped with
// one message line), and a design file the page writes (the design with its limits and the
// table's resolution) is one the native CLI reads, measured by `vertebra compare` without a
// limit or resolution flag to the same numbers as the page's row, bit for bit (as
// tests/node/explore-cli.test.mjs); a bare design file is read too.
import assert from "node:assert/strict";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { test } from "node:test";
import {
  cleanName,
  cliArgs,
  designFileText,
  FORMAT,
  fileName,
  isPageResolution,
  MAX_SAVED,
  MAX_STORE_CHARS,
  PAGE_RESOLUTION,
  parseDesignFile,
  parseStore,
  storeText,
  unusedName,
} from "../../web/src/explore/saved-store.js";
import { cliJson, vertebra as v } from "./helpers.mjs";

const check = { design: (d) => v.validateDesign(d), limits: (l) => v.validateLimits(l) };
/** The Compare table's resolution (web/src/explore/api.js COMPARE_OPTIONS). */
const COMPARE_OPTIONS = { workspace: { ...PAGE_RESOLUTION }, maxWork: 1e9 };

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
  // Bidirectional formatting is dropped (a U+202E reversed the words shown after the name),
  // right-to-left letters kept.
  assert.equal(cleanName("evil\u202Egnp.exe"), "evilgnp.exe");
  assert.equal(cleanName("\u2067a\u2069 \u200Fb\u061C"), "a b");
  assert.equal(cleanName("\u05e9\u05dc\u05d5\u05dd"), "\u05e9\u05dc\u05d5\u05dd");
  assert.throws(() => cleanName("\u202E\u202C"), /must not be empty/);
  assert.throws(() => cleanName("   "), /must not be empty/);
  assert.throws(() => cleanName("x".repeat(61)), /at most 60/);
  assert.throws(() => cleanName("Custom (current)"), /row of the table/);
  assert.equal(fileName("my design: v2/../x"), "my-design-v2-..-x.json");
  assert.equal(fileName("///"), "design.json");
});

test("a design file reads back to the same design and limits; bad ones are refused naming the field", () => {
  const e = entry("long crank", longer(), v.paperPrototypeLimits());
  const text = designFileText(e);
  const doc = JSON.parse(text);
  assert.equal(doc.format, FORMAT);
  assert.deepEqual(Object.keys(doc), ["format", "name", "design", "limits", "workspace"]);
  assert.deepEqual(parseDesignFile(text, check), {
    name: "long crank",
    design: e.design,
    limits: e.limits,
    workspace: PAGE_RESOLUTION,
  });
  assert.ok(isPageResolution(doc.workspace));
  assert.ok(!isPageResolution({ rays: 90 }));
  // The bare design (what the page wrote before, and what `vertebra sweep` prints).
  assert.deepEqual(parseDesignFile(JSON.stringify(e.design), check), {
    name: null,
    design: e.design,
    limits: null,
    workspace: null,
  });
  const bad = (edit, why) => {
    const d = structuredClone(doc);
    edit(d);
    assert.throws(() => parseDesignFile(JSON.stringify(d), check), why);
  };
  assert.throws(() => parseDesignFile("{", check), /design file: not valid JSON/);
  assert.throws(() => parseDesignFile("[1]", check), /must be a JSON object/);
  assert.throws(
    () => parseDesignFile(JSON.stringify({ ...e.design, limits: {} }), check),
    /design file format: missing/,
  );
  bad((d) => {
    d.format = "vertebra-design/2";
    d.future = 1;
  }, /design file format: unsupported version “vertebra-design\/2”/);
  bad((d) => {
    d.format = 1;
  }, /design file format: must be the text/);
  bad((d) => {
    d["evil\n\u001b[2J"] = 1;
  }, /^Error: design file evil\\n\\u\{1b\}\[2J: unknown key$/);
  bad((d) => {
    d.limits.coneLimit = 7;
  }, /design file limits\.coneLimit/);
  bad((d) => {
    d.limits.cone = 1;
  }, /design file limits\.cone/);
  bad((d) => {
    d.design.legs[1].crankLength = -1;
  }, /design file design\.legs\[1\]\.crankLength/);
  bad((d) => {
    d.workspace.maxWork = 1e12;
  }, /design file workspace\.maxWork: unknown key/);
  bad((d) => {
    d.workspace.rays = 2.5;
  }, /design file workspace\.rays: must be a finite number/);
  bad((d) => {
    d.name = 5;
  }, /design file name: must be text/);
});

test("the table's resolution in the file is the one the table measures at, to the bit", () => {
  const d = longer();
  const l = v.defaultLimits();
  const table = v.designMetrics(d, l, COMPARE_OPTIONS);
  const file = v.designMetrics(d, l, { workspace: PAGE_RESOLUTION, maxWork: 1e9 });
  assert.deepEqual(file, table);
});

test("the page's design file gives `vertebra compare` the page's numbers, without a limit flag", () => {
  const dir = mkdtempSync(join(tmpdir(), "vertebra-saved-"));
  try {
    for (const limits of [v.defaultLimits(), v.paperPrototypeLimits()]) {
      const design = longer();
      const file = join(dir, fileName("long crank"));
      writeFileSync(file, designFileText(entry("long crank", design, limits)));
      const args = cliArgs(file);
      assert.ok(
        !args.some((a) => /limit|clearance|margin|rotation|rays|step/.test(a)),
        args.join(" "),
      );
      const out = cliJson(args);
      assert.equal(out.rows.length, 1);
      const page = v.designMetrics(design, limits, COMPARE_OPTIONS);
      const cli = out.rows[0];
      assert.equal(cli.name, "long crank");
      assert.deepEqual(cli.limits, limits);
      const close = (a, b, what) => assert.ok(a === b, `${what}: ${a} ≠ ${b}`);
      close(cli.volume_deg3, page.volumeDeg3, "volume");
      close(cli.so3_fraction, page.so3Fraction, "so3");
      close(cli.mean_dexterity, page.meanDexterity, "mean 1/κ");
      close(cli.min_dexterity, page.minDexterity, "min 1/κ");
      close(cli.min_abs_det_a, page.minAbsDetA, "min |det A|");
      close(cli.envelope.margin, page.envelope.margin, "envelope");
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

test("the sweep around a saved design is `vertebra sweep --design-file` its file at the sweep's resolution", () => {
  const dir = mkdtempSync(join(tmpdir(), "vertebra-saved-sweep-"));
  try {
    const design = longer();
    const limits = v.validateLimits({ ...v.defaultLimits(), coneLimit: (40 * Math.PI) / 180 });
    const file = join(dir, "base.json");
    writeFileSync(file, designFileText(entry("base", design, limits)));
    const spec = { param: "crankLength", from: 0.8, to: 0.9, steps: 3 };
    // web/src/explore/sweep.js: each step is sweepPoint of the base at api.SWEEP_OPTIONS ({}).
    const plan = v.sweepPlan(design, limits, spec);
    const out = cliJson([
      "sweep",
      `--design-file=${file}`,
      "--param=crankLength",
      "--from=0.8",
      "--to=0.9",
      "--steps=3",
      "--rays=90",
      "--torsion-step-deg=2",
      "--star-scan-step-deg=0",
    ]);
    assert.equal(out.base_value, plan.baseValue);
    for (const [k, value] of plan.values.entries()) {
      const page = v.sweepPoint(design, limits, spec.param, value, {}).metrics;
      const cli = out.points[k].metrics;
      assert.deepEqual(out.points[k].limits, limits);
      for (const [a, b] of [
        [cli.volume_deg3, page.volumeDeg3],
        [cli.mean_dexterity, page.meanDexterity],
        [cli.min_abs_det_a, page.minAbsDetA],
        [cli.torsion_span, page.torsionSpan],
      ])
        assert.ok(a === b, `step ${k}: ${a} ≠ ${b}`);
      assert.equal(cli.slices, page.slices);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test("a name made free keeps within MAX_NAME; long input is refused before work", () => {
  const long = "n".repeat(60);
  const taken = new Set([long]);
  const next = unusedName(long, (n) => taken.has(n));
  assert.equal(next, `${"n".repeat(58)} 2`);
  assert.equal(cleanName(next), next);
  for (let k = 2; k < 12; k++) taken.add(unusedName(long, (n) => taken.has(n)));
  assert.ok([...taken].every((n) => cleanName(n) === n && [...n].length <= 60));
  assert.equal(
    unusedName("free", () => false),
    "free",
  );
  const t = performance.now();
  assert.throws(() => cleanName("x".repeat(50_000_000)), /^Error: name: at most 60 characters$/);
  assert.ok(fileName("x".repeat(50_000_000)).length < 300);
  assert.ok(performance.now() - t < 2000, "bounded work");
  // A long run of blanks inside a short name still cleans.
  assert.equal(cleanName(`a${" ".repeat(500)}b`), "a b");
});

test("a polluted Object.prototype is never read as a stored list's or a file's key", () => {
  const bare = JSON.stringify(v.presetDesign("parallel-axes"));
  const keys = ["format", "version", "designs", "limits", "workspace", "name"];
  const values = {
    format: FORMAT,
    version: 1,
    designs: [],
    limits: { coneLimit: 9 },
    workspace: { rays: 3 },
    name: 7,
  };
  try {
    for (const k of keys) Object.prototype[k] = values[k];
    const f = parseDesignFile(bare, check);
    assert.deepEqual([f.name, f.limits, f.workspace], [null, null, null]);
    assert.deepEqual(parseStore("{}", check).entries, []);
    assert.match(parseStore("{}", check).problem, /not \{version: 1, designs/);
    const wrapped = JSON.stringify({ format: FORMAT, design: JSON.parse(bare) });
    const w = parseDesignFile(wrapped, check);
    assert.deepEqual([w.name, w.limits, w.workspace], [null, null, null]);
  } finally {
    for (const k of keys) delete Object.prototype[k];
  }
  assert.throws(
    () => parseDesignFile(`{"format":"${FORMAT}","design":${bare},"__proto__":{}}`, check),
    /^Error: design file __proto__: unknown key$/,
  );
});
