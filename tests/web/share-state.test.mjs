// The URL state schema (web/src/share/state.js): parse → serialize round trips, per-parameter
// rejection of hostile values, the README's parameter table, and the PNG/STL parameter records.
// UPDATE_README=1 node --test tests/web/ rewrites the README table from the schema.
import assert from "node:assert/strict";
import { readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { test } from "node:test";
import { fileURLToPath } from "node:url";
import { crc32 as zlibCrc32 } from "node:zlib";
import { crc32, pngTexts, pngWithText, stlWithParams } from "../../web/src/share/export.js";
import {
  BY_NAME,
  listsFromSpec,
  NOTICE_ITEMS,
  noticeLines,
  PARAMS,
  parseNumber,
  parseState,
  serializeState,
  specFromLists,
} from "../../web/src/share/state.js";

const repo = join(fileURLToPath(import.meta.url), "..", "..", "..");

test("numbers: only finite decimals", () => {
  assert.equal(parseNumber("12.5"), 12.5);
  assert.equal(parseNumber("-1e-3"), -0.001);
  assert.equal(parseNumber(".5"), 0.5);
  for (const bad of [
    "NaN",
    "Infinity",
    "-Infinity",
    "1e999",
    "0x10",
    " 1",
    "1 ",
    "",
    "1,2",
    "1e",
    "--1",
    "½",
  ]) {
    assert.equal(parseNumber(bad), null, bad);
  }
});

test("defaults when the URL is empty", () => {
  const { values, given, rejected } = parseState("");
  assert.deepEqual(rejected, []);
  assert.equal(given.size, 0);
  for (const p of PARAMS) assert.deepEqual(values[p.name], p.always ? null : p.default, p.name);
  assert.equal(values.pose, null);
});

test("a full state round-trips through serialize and parse, bit for bit", () => {
  const values = parseState("").values;
  Object.assign(values, {
    embed: true,
    view: "polar",
    tab: "design",
    design: "custom",
    legs: [
      0.7,
      0.1,
      -1,
      1,
      0,
      0,
      0,
      1,
      0,
      Math.SQRT1_2,
      1.1,
      0.9,
      -0.7,
      0,
      -1,
      1,
      0,
      0,
      0,
      1,
      0,
      0.6,
      1,
      1,
    ],
    home: [45, 1e-7, -3.25],
    "cone-limit-deg": 37.5,
    "base-clearance": -0.125,
    "rod-clearance": 0,
    "singularity-margin": 0.1,
    drive: "joints",
    pose: "tt",
    azimuth: 0.1 + 0.2,
    tilt: 12.345678901234567,
    torsion: -1 / 3,
    mode1: "-1",
    mode2: "1",
    overlay: "detA",
    mirror: false,
    play: false,
    "swim-frequency": 1.25,
    "swim-tail-amplitude-deg": 20,
    "swim-direction": "backward",
    "swim-roll": false,
  });
  const search = serializeState(values);
  const back = parseState(search);
  assert.deepEqual(back.rejected, []);
  for (const p of PARAMS) {
    if (["yaw", "pitch", "roll", "theta1", "theta2", "theta3", "solution"].includes(p.name))
      continue;
    assert.deepEqual(back.values[p.name], values[p.name], p.name);
  }
  assert.equal(back.values.pose, "tt");
  assert.ok(Object.is(back.values.torsion, -1 / 3));
  assert.equal(serializeState(back.values), search);
});

test("defaults are left out of a link; the pose and its modes are kept", () => {
  const { values } = parseState("?yaw=10&pitch=0&roll=0");
  assert.equal(serializeState(values), "?drive=ypr&yaw=10&pitch=0&roll=0&mode1=1&mode2=1");
  const j = parseState("?theta1=1&theta2=2&theta3=3&solution=2").values;
  assert.equal(serializeState(j), "?drive=joints&theta1=1&theta2=2&theta3=3&solution=2");
});

test("hostile and invalid parameters are rejected one by one, the rest is used", () => {
  const hostile = [
    ["tab", "<script>alert(1)</script>"],
    ["<img src=x onerror=alert(1)>", "1"],
    ["yaw", "NaN"],
    ["pitch", "1e308"],
    ["roll", "Infinity"],
    ["cone-limit-deg", "-45"],
    ["base-clearance", "0x10"],
    ["embed", "yes"],
    ["legs", "1,2,3"],
    ["solution", "2.5"],
    ["mirror", "x".repeat(10000)],
    ["__proto__", "{}"],
    ["constructor", "1"],
  ];
  const q = new URLSearchParams([...hostile, ["tilt", "5"], ["rod-clearance", "0.2"]]);
  const { values, given, rejected } = parseState(`?${q}`);
  const names = rejected.map((r) => r.name);
  for (const [name] of hostile.slice(0, 11))
    assert.ok(
      names.some((n) => name.startsWith(n.replace("…", ""))),
      name,
    );
  assert.ok(names.includes("__proto__") && names.includes("constructor"));
  // Rejected values fall back to the defaults; valid ones are used.
  assert.equal(values.tab, "polar");
  assert.equal(values.yaw, null);
  assert.equal(values["cone-limit-deg"], 45);
  assert.equal(values["rod-clearance"], 0.2);
  assert.equal(values.tilt, 5);
  assert.equal(values.pose, "tt");
  assert.ok(given.has("tilt") && !given.has("yaw"));
  assert.equal(Object.getPrototypeOf(values), Object.prototype);
  // Reported values are cut short (a notice, not a copy of the attack).
  assert.ok(rejected.every((r) => r.value.length <= 41 && r.name.length <= 41));
  assert.match(rejected.find((r) => r.name === "mirror").reason, /longer than/);
});

test("cross-parameter rules: one pose group, solution with joints, custom needs legs", () => {
  let r = parseState("?tilt=10&yaw=20&theta1=3");
  assert.equal(r.values.pose, "tt");
  assert.equal(r.values.drive, "tt");
  assert.deepEqual(r.rejected.map((x) => x.name).sort(), ["theta1", "yaw"]);
  r = parseState("?yaw=20&tilt=10");
  assert.equal(r.values.pose, "ypr");
  r = parseState("?drive=joints&yaw=20");
  assert.equal(r.values.drive, "joints");
  assert.equal(r.values.pose, "ypr");
  r = parseState("?solution=2");
  assert.deepEqual(
    r.rejected.map((x) => x.name),
    ["solution"],
  );
  r = parseState("?design=custom");
  assert.equal(r.values.design, "parallel-actuators");
  assert.deepEqual(
    r.rejected.map((x) => x.name),
    ["design"],
  );
  r = parseState("?home=1,2,3");
  assert.deepEqual(
    r.rejected.map((x) => x.name),
    ["home"],
  );
  r = parseState("?yaw=1&yaw=2");
  assert.equal(r.values.yaw, 1);
  assert.match(r.rejected[0].reason, /twice/);
  r = parseState(`?${Array.from({ length: 80 }, (_, k) => `p${k}=1`).join("&")}`);
  assert.equal(r.rejected.length, 80);
});

test("a design spec survives the legs/home lists", () => {
  const spec = {
    legs: [
      {
        pivot: [0.5, 0, -1],
        axis: [1, 0, 0],
        crank: [0, 1, 0],
        crankLength: 0.7,
        rodLength: 1,
        platformRadius: 1,
      },
      {
        pivot: [-0.5, 0, -1],
        axis: [1, 0, 0],
        crank: [0, 0.6, 0.8],
        crankLength: 0.6,
        rodLength: 1.2,
        platformRadius: 0.9,
      },
    ],
    home: { yaw: Math.PI / 4, pitch: 0, roll: 0.1 },
  };
  const { legs, home } = listsFromSpec(spec);
  assert.equal(legs.length, BY_NAME.get("legs").length);
  const back = specFromLists(legs, home);
  assert.deepEqual(back.legs, spec.legs);
  assert.ok(Math.abs(back.home.roll - 0.1) < 1e-15 && back.home.yaw === Math.PI / 4);
});

/** The README table of the URL parameters, generated from the schema. */
function table() {
  const range = (p) => {
    if (p.type === "bool") return "0 or 1";
    if (p.type === "enum") return p.values.map((v) => `\`${v}\``).join(", ");
    if (p.type === "list") return `${p.length} numbers in [${p.min}, ${p.max}]`;
    return `${p.type === "int" ? "integer" : "number"} in [${p.min}, ${p.max}]`;
  };
  const def = (p) => {
    if (p.default === null)
      return { play: "see meaning", legs: "—", solution: "nearest" }[p.name] ?? "home pose";
    if (p.type === "bool") return p.default ? "1" : "0";
    return `\`${Array.isArray(p.default) ? p.default.join(",") : p.default}\``;
  };
  const rows = PARAMS.map(
    (p) => `| \`${p.name}\` | ${range(p)} | ${def(p)} | ${p.doc.replaceAll("|", "\\|")} |`,
  );
  return ["| parameter | values | default | meaning |", "|---|---|---|---|", ...rows].join("\n");
}

test("the README lists exactly the schema's parameters", () => {
  const path = join(repo, "README.md");
  const readme = readFileSync(path, "utf8");
  const start =
    "<!-- url-parameters:start (generated from web/src/share/state.js by tests/web/share-state.test.mjs) -->";
  const end = "<!-- url-parameters:end -->";
  const a = readme.indexOf(start);
  const b = readme.indexOf(end);
  assert.ok(a >= 0 && b > a, "README has no URL parameter table markers");
  const expected = `${start}\n${table()}\n${end}`;
  if (process.env.UPDATE_README === "1") {
    writeFileSync(path, readme.slice(0, a) + expected + readme.slice(b + end.length));
    return;
  }
  assert.equal(
    readme.slice(a, b + end.length),
    expected,
    "run UPDATE_README=1 node --test tests/web/",
  );
});

test("the README's iframe snippet is a valid link", () => {
  const readme = readFileSync(join(repo, "README.md"), "utf8");
  const src = readme.match(/<iframe src="([^"]+)"/)[1];
  const { rejected, values } = parseState(new URL(src).search);
  assert.deepEqual(rejected, []);
  assert.equal(values.embed, true);
});

test("PNG text chunk: inserted after IHDR with a valid CRC, read back", () => {
  // A 1 × 1 PNG (signature, IHDR, IDAT, IEND).
  const png = Buffer.from(
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==",
    "base64",
  );
  assert.equal(crc32(Buffer.from("IEND")), zlibCrc32("IEND"));
  const meta = JSON.stringify({ torsionDeg: 12, link: "http://x/?a=1&ψ=2" });
  const out = pngWithText(new Uint8Array(png), "vertebra", meta);
  assert.equal(pngTexts(out).vertebra, meta);
  // Every chunk's CRC holds (what image readers check).
  const view = new DataView(out.buffer);
  const types = [];
  for (let at = 8; at < out.length; ) {
    const n = view.getUint32(at);
    types.push(Buffer.from(out.subarray(at + 4, at + 8)).toString());
    assert.equal(view.getUint32(at + 8 + n), zlibCrc32(out.subarray(at + 4, at + 8 + n)));
    at += 12 + n;
  }
  assert.deepEqual(types, ["IHDR", "iTXt", "IDAT", "IEND"]);
});

test("STL: the parameters on the solid line, the facets untouched", () => {
  const stl =
    "solid vertebra_workspace\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid vertebra_workspace\n";
  const out = stlWithParams(stl, { design: "parallel-axes", limits: { coneLimitDeg: 40 } });
  const [first, ...rest] = out.split("\n");
  assert.equal(
    first,
    'solid vertebra_workspace {"design":"parallel-axes","limits":{"coneLimitDeg":40}}',
  );
  assert.equal(rest.join("\n"), stl.split("\n").slice(1).join("\n"));
});

test("the notice of rejected parameters: bidi and control characters visible, a bounded list", () => {
  const { rejected } = parseState("?tab=%E2%80%AEcompare&%E2%80%AEyaw=1&roll=%1B%5B2J");
  const lines = noticeLines(rejected);
  const text = [lines.title, ...lines.items.flatMap((i) => [i.code, i.reason])].join("\n");
  const hidden = [...text].filter(
    (c) => /[\u202a-\u202e\u2066-\u2069]/.test(c) || (c.charCodeAt(0) < 0x20 && c !== "\n"),
  );
  assert.deepEqual(hidden, []);
  assert.ok(text.includes("\\u{202e}compare"), text);
  // Thousands of unknown parameters: the first few listed, the rest counted.
  const many = parseState(`?${Array.from({ length: 2000 }, (_, k) => `p${k}=${k}`).join("&")}`);
  const m = noticeLines(many.rejected);
  assert.equal(m.items.length, NOTICE_ITEMS);
  assert.equal(m.more + NOTICE_ITEMS, many.rejected.length);
  assert.match(m.title, /^\d+ link parameters were not used/);
  // Long names and values are cut.
  const long = noticeLines([
    { name: "n".repeat(1000), value: "v".repeat(1000), reason: "r".repeat(1000) },
  ]);
  assert.ok(long.items[0].code.length < 100 && long.items[0].reason.length < 310);
});
