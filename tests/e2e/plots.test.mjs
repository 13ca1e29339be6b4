// The T&T cross-section: the torsion slider redraws it with the core's slice, a click moves the
// platform, the −ψ mirror matches (Fig. 19), SVG and PNG exports parse.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { openPage, pause, setNumber, setup } from "./harness.mjs";
import { reference } from "./reference.mjs";

const DEG = 180 / Math.PI;
const HALF = 300;
let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

/** The drawn boundary: every vertex of the coloured polylines, in SVG pixels. */
const vertices = (page, layer) =>
  page.$$eval(`#polar-svg .layer-${layer} polyline`, (lines) =>
    lines.flatMap((l) =>
      l
        .getAttribute("points")
        .split(" ")
        .map((p) => p.split(",").map(Number)),
    ),
  );

async function plotState(page) {
  return page.$eval("#polar-svg", (svg) => ({ ...svg.dataset }));
}

test("the torsion slider redraws the slice the core computes", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  const before = await plotState(page);
  const beforePts = await vertices(page, "boundary");
  await setNumber(page, "plot-torsion", "12");
  const after = await plotState(page);
  assert.equal(after.torsion, "12.000");
  assert.ok(Number(after.revision) > Number(before.revision));
  const pts = await vertices(page, "boundary");
  assert.notDeepEqual(pts, beforePts);
  // The platform follows: torsion 12°, azimuth and tilt kept.
  const tt = (await page.getAttribute("#readouts", "data-tt")).split(",").map(Number);
  assert.ok(Math.abs(tt[2] - 12) < 1e-9);
  // The core's slice from the same centre, as the page draws it.
  const ref = await reference();
  const design = ref.presetDesign("parallel-actuators");
  const center = after.center.split(",").map((v) => Number(v) / DEG);
  const slice = ref.workspaceSlice(design, ref.defaultLimits(), 12 / DEG, center, {
    rays: 180,
    tolerance: 0.02 / DEG,
  });
  // The plot's margin grows with its text when it is drawn small (issue 10): read it.
  const s = (HALF - Number(after.pad)) / Number(after.radius);
  const expected = Array.from(slice.x, (x, k) => [HALF + x * DEG * s, HALF - slice.y[k] * DEG * s]);
  for (const [ex, ey] of expected) {
    const d = Math.min(...pts.map(([x, y]) => Math.hypot(x - ex, y - ey)));
    assert.ok(d < 0.01, `ray vertex (${ex}, ${ey}) not drawn (nearest ${d} px)`);
  }
  // Live update cost while the slider is dragged: the handler recomputes two slices and redraws.
  const ms = await page.evaluate(() => {
    const r = document.getElementById("plot-torsion-range");
    const t0 = performance.now();
    for (let k = 0; k < 40; k++) {
      r.value = String(k * 0.25);
      r.dispatchEvent(new Event("input"));
    }
    return (performance.now() - t0) / 40;
  });
  const sliceMs = Number(await page.getAttribute("#polar-svg", "data-slice-ms"));
  console.log(
    `# live update (2 slices + pose + SVG): ${ms.toFixed(2)} ms; slices alone ${sliceMs.toFixed(2)} ms`,
  );
  await page.locator("#polar-svg").screenshot({ path: "tests/e2e/screenshots/polar-12.png" });
  assert.deepEqual(problems, []);
  await context.close();
});

test("a click on the plot moves the platform there", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await setNumber(page, "plot-torsion", "0");
  await page.locator("#polar-svg").scrollIntoViewIfNeeded();
  // The plot's text scale (and so its margin) follows its size on screen: let it settle.
  await page.waitForTimeout(300);
  const state = await plotState(page);
  const box = await page.locator("#polar-svg").boundingBox();
  const s = (HALF - Number(state.pad)) / Number(state.radius);
  const band = Number(state.band); // the title's band above the plot
  const target = { x: -8, y: 6 }; // degrees in the polar plane
  const poseBefore = await page.getAttribute("#vertebra-canvas", "data-pose");
  await page.mouse.click(
    box.x + ((HALF + target.x * s) / 600) * box.width,
    box.y + ((band + HALF - target.y * s) / (600 + band)) * box.height,
  );
  const tt = (await page.getAttribute("#readouts", "data-tt")).split(",").map(Number);
  const tol = (600 / box.width / s) * 1.5; // a pixel and a half, in degrees
  assert.ok(Math.abs(tt[1] * Math.cos(tt[0] / DEG) - target.x) < tol, `x ${tt}`);
  assert.ok(Math.abs(tt[1] * Math.sin(tt[0] / DEG) - target.y) < tol, `y ${tt}`);
  assert.ok(Math.abs(tt[2]) < 1e-9);
  assert.notEqual(await page.getAttribute("#vertebra-canvas", "data-pose"), poseBefore);
  const marker = await page.$eval("#polar-pose", (c) => [
    Number(c.getAttribute("cx")),
    Number(c.getAttribute("cy")),
  ]);
  assert.ok(Math.hypot(marker[0] - (HALF + target.x * s), marker[1] - (HALF - target.y * s)) < 2);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the −ψ slice mirrored lies on the +ψ slice (Fig. 19 symmetry)", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  await setNumber(page, "plot-torsion", "18");
  const boundary = await vertices(page, "boundary");
  const mirror = await vertices(page, "mirror");
  assert.ok(mirror.length > 100);
  // Distance from each mirrored vertex to the +ψ polygon's edges.
  const segDist = ([px, py], [ax, ay], [bx, by]) => {
    const dx = bx - ax;
    const dy = by - ay;
    const t = Math.max(
      0,
      Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy || 1)),
    );
    return Math.hypot(px - ax - t * dx, py - ay - t * dy);
  };
  let worst = 0;
  for (const p of mirror) {
    let d = Number.POSITIVE_INFINITY;
    for (let k = 0; k + 1 < boundary.length; k++)
      d = Math.min(d, segDist(p, boundary[k], boundary[k + 1]));
    worst = Math.max(worst, d);
  }
  assert.ok(worst < 1.0, `mirror off by ${worst} px`);
  await page
    .locator("#polar-svg")
    .screenshot({ path: "tests/e2e/screenshots/polar-18-mirror.png" });
  assert.deepEqual(problems, []);
  await context.close();
});

test("SVG and PNG exports produce files that parse", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await setNumber(page, "plot-torsion", "5");
  const [svgDownload] = await Promise.all([
    page.waitForEvent("download"),
    page.click("#export-svg"),
  ]);
  assert.match(svgDownload.suggestedFilename(), /\.svg$/);
  const svgText = readFileSync(await svgDownload.path(), "utf8");
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    return {
      error: doc.querySelector("parsererror")?.textContent ?? null,
      root: doc.documentElement.nodeName,
      lines: doc.querySelectorAll("polyline").length,
      meta: JSON.parse(doc.querySelector("desc").textContent),
    };
  }, svgText);
  assert.equal(parsed.error, null);
  assert.equal(parsed.root, "svg");
  assert.ok(parsed.lines > 0);
  assert.equal(parsed.meta.torsionDeg, 5);
  assert.equal(parsed.meta.design, "parallel-actuators");

  const [pngDownload] = await Promise.all([
    page.waitForEvent("download"),
    page.click("#export-png"),
  ]);
  const png = readFileSync(await pngDownload.path());
  assert.deepEqual([...png.subarray(0, 8)], [137, 80, 78, 71, 13, 10, 26, 10]);
  assert.equal(png.readUInt32BE(16), 1200); // IHDR width
  // IHDR height: the plot, its title and its legend (issue 10).
  assert.ok(png.readUInt32BE(20) > 1200);
  const decoded = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement("canvas");
    c.width = 60;
    c.height = 60;
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0, 60, 60);
    const d = g.getImageData(0, 0, 60, 60).data;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4)
      colours.add(`${d[i] >> 4},${d[i + 1] >> 4},${d[i + 2] >> 4}`);
    return colours.size;
  }, png.toString("base64"));
  assert.ok(decoded > 10, "the PNG is nearly uniform");
  assert.deepEqual(problems, []);
  await context.close();
});
