// Every export records its parameters (issue 7), and those parameters regenerate it: the files
// made for a non-default state (a preset, a cone limit, a pose) are recomputed in node by the very
// wasm binary the page runs, from the parameters read back out of each file, and compared; the
// recorded link reopens the page in the state the file came from.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { STLLoader } from "../../web/node_modules/three/examples/jsm/loaders/STLLoader.js";
import { pngTexts } from "../../web/src/share/export.js";
import { setup } from "./harness.mjs";
import { reference } from "./reference.mjs";
import { open, serveDist, visibleState } from "./share-helpers.mjs";

const RAD = Math.PI / 180;
const deg = (x) => x / RAD; // as the page converts (kinematics.js toDeg)
let env;
let server;
let ref;
before(async () => {
  env = await setup();
  server = await serveDist();
  ref = await reference();
});
after(async () => {
  await server?.close();
  await env?.close();
});

const noLink = ({ link, ...rest }) => rest;
const STATE =
  "?design=parallel-axes&cone-limit-deg=40&rod-clearance=0.05&drive=tt&azimuth=20&tilt=8&torsion=6&overlay=detA";

async function grab(page, selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  return { name: d.suggestedFilename(), bytes: readFileSync(await d.path()) };
}

/** The core's limits from the page's recorded UI limits (degrees → radians as the page does). */
const limitsOf = (ui) => ({
  coneLimit: ui.coneLimitDeg * RAD,
  baseClearance: ui.baseClearance,
  rodClearance: ui.rodClearance,
  singularityMargin: ui.singularityMargin,
});

test("SVG and PNG record the plot's parameters; they regenerate the slice and reopen the page", async () => {
  const { page, context, problems } = await open(env.browser, server.url + STATE);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  const svg = await grab(page, "#export-svg");
  assert.equal(svg.name, "vertebra-section-psi6.0.svg");
  const text = svg.bytes.toString("utf8");
  // It is well-formed XML (parsed by the browser), and its <desc> is the parameters.
  const parsed = await page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, "image/svg+xml");
    return {
      error: doc.querySelector("parsererror")?.textContent ?? null,
      desc: doc.querySelector("desc")?.textContent,
      points: [...doc.querySelectorAll(".layer-boundary polyline")].map((l) =>
        l.getAttribute("points"),
      ),
    };
  }, text);
  assert.equal(parsed.error, null);
  const meta = JSON.parse(parsed.desc);
  assert.equal(meta.design, "parallel-axes");
  assert.equal(meta.torsionDeg, 6);
  assert.equal(meta.limits.coneLimitDeg, 40);
  assert.equal(meta.overlay, "detA");
  assert.deepEqual(meta.designSpec, ref.presetDesign("parallel-axes"));
  // The recorded parameters regenerate the drawn boundary: the core's slice from the plot centre.
  const center = (await page.getAttribute("#polar-svg", "data-center"))
    .split(",")
    .map((v) => Number(v) * RAD);
  const radius = Number(await page.getAttribute("#polar-svg", "data-radius"));
  const slice = ref.workspaceSlice(
    meta.designSpec,
    limitsOf(meta.limits),
    meta.torsionDeg * RAD,
    center,
    {
      rays: meta.rays,
      tolerance: 0.02 * RAD,
    },
  );
  const drawn = parsed.points.flatMap((p) => p.split(" ").map((xy) => xy.split(",").map(Number)));
  // The plot's margin (it grows with the text when the plot is shown small, issue 10).
  const pad = Number(await page.getAttribute("#polar-svg", "data-pad"));
  const s = (300 - pad) / radius;
  for (let k = 0; k < slice.x.length; k++) {
    const [ex, ey] = [300 + deg(slice.x[k]) * s, 300 - deg(slice.y[k]) * s];
    const d = Math.min(...drawn.map(([x, y]) => Math.hypot(x - ex, y - ey)));
    assert.ok(d < 0.01, `ray ${k} not in the exported SVG (${d} px)`);
  }
  // PNG: a real PNG (decoded by the browser) carrying the same parameters in an iTXt chunk.
  const png = await grab(page, "#export-png");
  assert.deepEqual(
    [...png.bytes.subarray(1, 4)].map((c) => String.fromCharCode(c)).join(""),
    "PNG",
  );
  const size = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    return [img.naturalWidth, img.naturalHeight];
  }, png.bytes.toString("base64"));
  // 2× the figure: the plot with its title and legend below (issue 10).
  assert.equal(size[0], 1200);
  assert.ok(size[1] > 1200, `${size}`);
  const pngMeta = JSON.parse(pngTexts(new Uint8Array(png.bytes)).vertebra);
  assert.deepEqual(pngMeta, meta);
  // The recorded link reopens the same state.
  const state = await visibleState(page);
  assert.deepEqual(problems, []);
  await context.close();
  const again = await open(env.browser, meta.link);
  const reopened = await visibleState(again.page);
  assert.deepEqual(reopened, state);
  await again.context.close();
});

test("CSV, JSON, STL and OBJ record their parameters and equal the core's from them", async () => {
  const { page, context, problems } = await open(env.browser, server.url + STATE);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  await page.click("#tab-workspace");
  const json = JSON.parse((await grab(page, "#export-json")).bytes.toString("utf8"));
  const p = json.parameters;
  assert.equal(p.design, "parallel-axes");
  assert.equal(p.limits.coneLimitDeg, 40);
  assert.equal(new URL(p.link).searchParams.get("cone-limit-deg"), "40");
  // Regenerate from the file's own parameters.
  const handle = new ref.Workspace(p.designSpec, limitsOf(p.limits), {});
  const result = handle.result();
  assert.equal(json.slices.length, result.slices.length);
  result.slices.forEach((s, i) => {
    const js = json.slices[i];
    assert.equal(js.torsion, deg(s.torsion));
    assert.deepEqual(js.azimuth, Array.from(s.azimuth, deg));
    assert.deepEqual(js.tilt, Array.from(s.tilt, deg));
    assert.deepEqual(js.joints, Array.from(s.joints, deg));
  });
  assert.deepEqual(json.torsionRange, result.torsionRange.map(deg));

  const csv = (await grab(page, "#export-csv")).bytes.toString("utf8").trim().split("\n");
  const header = JSON.parse(csv[0].slice(csv[0].indexOf("parameters: ") + 12));
  assert.deepEqual(header, p);
  const rows = csv.slice(2).map((r) => r.split(","));
  let k = 0;
  const round = (x) => +x.toFixed(6);
  // === (not Object.is): the CSV writes −0 as 0.
  const same = (cell, x) => assert.ok(Number(cell) === round(x), `${cell} vs ${x}`);
  for (const s of result.slices) {
    for (let r = 0; r < s.x.length; r++, k++) {
      const row = rows[k];
      same(row[0], deg(s.torsion));
      same(row[2], deg(s.azimuth[r]));
      same(row[3], deg(s.tilt[r]));
      same(row[7], deg(s.joints[3 * r]));
    }
  }
  assert.equal(k, rows.length);

  for (const surface of ["workspace", "joints"]) {
    if (surface === "joints") await page.click("#tab-joints");
    const stl = (await grab(page, "#export-stl")).bytes.toString("utf8");
    const [first, ...rest] = stl.split("\n");
    const name = `vertebra_${surface}`;
    assert.ok(first.startsWith(`solid ${name} {`), first.slice(0, 60));
    const recorded = JSON.parse(first.slice(`solid ${name} `.length));
    const { units, ...params } = recorded;
    assert.match(units, /^units: degrees/);
    assert.deepEqual(noLink(params), noLink(p));
    // The link is the state at export time: it opens the tab of the surface exported.
    assert.equal(new URL(recorded.link).searchParams.get("tab"), surface);
    // The facets are the core's mesh in degrees (issue 10: one unit across the downloads); a
    // standard reader (three.js) parses the file.
    const mesh = handle.mesh(surface);
    const facetVertices = rest.filter((l) => l.trim().startsWith("vertex "));
    assert.equal(facetVertices.length, mesh.indices.length);
    facetVertices.forEach((line, k) => {
      const xyz = line.trim().split(/\s+/).slice(1).map(Number);
      const i = mesh.indices[k];
      for (let c = 0; c < 3; c++)
        assert.ok(Math.abs(xyz[c] - (mesh.positions[3 * i + c] * 180) / Math.PI) < 1e-9);
    });
    const geometry = new STLLoader().parse(new TextEncoder().encode(stl).buffer);
    assert.equal(geometry.attributes.position.count, mesh.indices.length);
    const obj = (await grab(page, "#export-obj")).bytes.toString("utf8");
    const [comment, ...body] = obj.split("\n");
    assert.deepEqual(JSON.parse(comment.slice(comment.indexOf("parameters: ") + 12)), recorded);
    const core = handle.obj(surface).split("\n");
    assert.equal(body.length, core.length);
    body.forEach((line, k) => {
      if (!line.startsWith("v ")) {
        assert.equal(line, core[k]);
        return;
      }
      const ours = line.slice(2).split(" ").map(Number);
      const theirs = core[k].slice(2).split(" ").map(Number);
      for (let c = 0; c < 3; c++)
        assert.ok(Math.abs(ours[c] - (theirs[c] * 180) / Math.PI) < 1e-9, `${line} vs ${core[k]}`);
    });
  }
  handle.free();
  assert.deepEqual(problems, []);
  await context.close();
});

test("the swim CSV records its parameters and equals the core's swim run from them", async () => {
  const q =
    "?tab=swim&swim-frequency=1.5&swim-tail-amplitude-deg=25&swim-direction=backward&play=0";
  const { page, context, problems } = await open(env.browser, server.url + q);
  await page.waitForSelector("#swim-export-csv");
  const csv = (await grab(page, "#swim-export-csv")).bytes.toString("utf8").trim().split("\n");
  const p = JSON.parse(csv[0].slice(csv[0].indexOf("parameters: ") + 12));
  assert.equal(p.gait.frequency, 1.5);
  assert.equal(p.gait.tailAmplitudeDeg, 25);
  assert.equal(p.gait.direction, "backward");
  assert.equal(new URL(p.link).searchParams.get("swim-frequency"), "1.5");
  assert.equal(
    csv[1],
    "time_s,vertebra,theta1_deg,theta2_deg,theta3_deg,valid,boundary_distance_deg",
  );
  const g = p.gait;
  const run = ref.swim(
    p.designSpec,
    limitsOf(p.limits),
    {
      frequency: g.frequency,
      wavelength: g.wavelength,
      tailAmplitude: g.tailAmplitudeDeg * RAD,
      envelopeGrowth: g.envelopeGrowth,
      direction: g.direction,
      divePitch: g.divePitchDeg * RAD,
      rollCompensation: g.rollCompensation,
    },
    p.body,
    { duration: p.period_s, rate: p.samples / p.period_s },
  );
  const rows = csv.slice(2).map((r) => r.split(","));
  assert.equal(rows.length, run.times.length * run.vertebrae);
  const num = (c) => (c === "" ? Number.NaN : Number(c));
  rows.forEach((r, m) => {
    const i = Math.floor(m / run.vertebrae);
    const k = m % run.vertebrae;
    assert.equal(Number(r[0]), run.times[i]);
    assert.equal(Number(r[1]), k + 1);
    for (let j = 0; j < 3; j++)
      assert.ok(Object.is(num(r[2 + j]), deg(run.theta[3 * m + j])), `row ${m}`);
    assert.equal(Number(r[5]), run.valid[m]);
    assert.ok(Object.is(num(r[6]), deg(run.boundaryDistance[m])), `row ${m} distance`);
  });
  assert.deepEqual(problems, []);
  await context.close();
});
