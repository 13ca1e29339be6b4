// The page in course material (issue 7): embedded in iframes on another origin (embed mode,
// single views, no scroll trap), served from a sub-path, working offline once loaded, and running
// under a strict Content-Security-Policy without a single violation.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { screenshots, setup } from "./harness.mjs";
import { serve } from "./server.mjs";
import {
  CSP_REQUIRED,
  CSP_STRICT,
  cspViolations,
  FIXTURES,
  open,
  serveDist,
  visibleState,
} from "./share-helpers.mjs";

let env;
let page0; // the vertebra page, origin A
let course; // the course notes, origin B (another port)
before(async () => {
  env = await setup();
  page0 = await serveDist({ headers: { "content-security-policy": CSP_STRICT } });
  course = await serve(FIXTURES);
});
after(async () => {
  await page0?.close();
  await course?.close();
  await env?.close();
});

const frameOf = async (page, id) => (await page.$(`#${id}`)).contentFrame();

test("embedded in iframes on another origin: embed mode, single views, no scroll trap", async () => {
  const a = new URL(page0.url).origin;
  const b = new URL(course.url).origin;
  assert.notEqual(a, b);
  const url = `${course.url}course.html?page=${encodeURIComponent(page0.url)}`;
  const { page, context, problems } = await open(env.browser, url, { origins: [a], ready: false });
  const frames = {};
  for (const id of ["whole", "polar", "vertebra"]) {
    frames[id] = await frameOf(page, id);
    await frames[id].waitForSelector("body[data-ready='true']", { timeout: 30000 });
    assert.equal(new URL(frames[id].url()).origin, a);
  }
  // Embed mode: no title or footer, an "open the full page" link without embed/view.
  const whole = frames.whole;
  assert.equal(await whole.isHidden("h1"), true);
  assert.equal(await whole.isHidden("footer"), true);
  const full = new URL(await whole.getAttribute("#open-full", "href"));
  assert.equal(full.searchParams.get("embed"), null);
  assert.equal(await whole.getAttribute("#open-full", "target"), "_blank");
  // The single views: only their own view, filling the frame, nothing to scroll.
  const polar = frames.polar;
  assert.equal(await polar.isHidden("#vertebra-view"), true);
  assert.equal(await polar.isHidden("#drive-panel"), true);
  const fit = (f, sel) =>
    f.evaluate((s) => {
      const r = document.querySelector(s).getBoundingClientRect();
      const d = document.documentElement;
      return { w: r.width, h: r.height, vw: d.clientWidth, vh: d.clientHeight, sh: d.scrollHeight };
    }, sel);
  const p = await fit(polar, "#polar-svg");
  assert.ok(p.sh <= p.vh, `the polar view scrolls: ${JSON.stringify(p)}`);
  assert.ok(
    Math.min(p.w, p.h) > 0.6 * Math.min(p.vw, p.vh),
    `the plot is small: ${JSON.stringify(p)}`,
  );
  // The polar link's pose is applied (tilt-and-torsion), the plot is at its torsion.
  const state = await visibleState(polar);
  assert.equal(state.data.tt, "30,15,10");
  assert.equal(state.torsion, "10.000");
  const v = await fit(frames.vertebra, "#vertebra-canvas");
  assert.ok(
    v.sh <= v.vh && v.h > 0.8 * v.vh && v.w > 0.9 * v.vw,
    `the 3D view does not fill: ${JSON.stringify(v)}`,
  );
  assert.equal((await visibleState(frames.vertebra)).data.ypr, "60,10,-5");
  // The page works inside the frame: a click on the cross-section moves the platform.
  const before = (await visibleState(polar)).data.tt;
  const svg = await polar.$("#polar-svg");
  const box = await svg.boundingBox();
  await svg.click({ position: { x: box.width * 0.6, y: box.height * 0.4 } });
  await polar.waitForFunction((t) => document.getElementById("readouts").dataset.tt !== t, before);
  // No scroll trap: a wheel over the embedded 3D view scrolls the course page.
  await (await page.$("#vertebra")).scrollIntoViewIfNeeded();
  const canvas = await (await frames.vertebra.$("#vertebra-canvas")).boundingBox();
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  const y0 = await page.evaluate(() => window.scrollY);
  await page.mouse.wheel(0, 300);
  await page.waitForFunction((y) => window.scrollY > y, y0, { timeout: 5000 });
  // The embedded whole page computes its workspace in its worker.
  await whole.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  // Each frame as the course page shows it (element shots: a full-page shot misses WebGL frames).
  for (const id of ["whole", "polar", "vertebra"]) {
    await page.locator(`#${id}`).screenshot({ path: join(screenshots, `share-embed-${id}.png`) });
  }
  assert.deepEqual(await cspViolations(page), []);
  assert.deepEqual(problems, []);
  await context.close();
});

test("served from a sub-path it loads, and keeps working offline once loaded", async () => {
  const sub = await serveDist({ prefix: "/courses/robotics/2026/vertebra/" });
  try {
    const { page, context, problems } = await open(env.browser, `${sub.url}?play=0`);
    await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
    const urls = await page.evaluate(() =>
      performance.getEntriesByType("resource").map((e) => e.name),
    );
    assert.ok(urls.length > 0 && urls.every((u) => u.startsWith(sub.url)), urls.join("\n"));
    // Offline: the pose, the live slice, a new design's workspace (worker) and the exports.
    // (Only the favicon, which Chrome fetches again when the address changes, may fail.)
    await context.setOffline(true);
    await page.fill("#yaw", "50");
    await page.press("#yaw", "Enter");
    assert.equal((await page.getAttribute("#readouts", "data-ypr")).split(",")[0], "50");
    await page.click("#tab-design");
    await page.locator("#design-gui select").first().selectOption("orthogonal-axes");
    await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
    await page.click("#tab-polar");
    const download = page.waitForEvent("download");
    await page.click("#export-svg");
    assert.match((await download).suggestedFilename(), /\.svg$/);
    assert.deepEqual(
      problems.filter((p) => !p.includes("favicon.svg")),
      [],
    );
    await context.close();
  } finally {
    await sub.close();
  }
});

for (const [name, policy] of [
  ["the required", CSP_REQUIRED],
  ["a strict", CSP_STRICT],
]) {
  test(`${name} Content-Security-Policy: no violation anywhere on the page`, async () => {
    const srv = await serveDist({ headers: { "content-security-policy": policy } });
    try {
      const { page, context, problems } = await open(env.browser, srv.url);
      const sent = await page.evaluate(async () => {
        const r = await fetch(location.href);
        await r.text();
        return r.headers.get("content-security-policy");
      });
      assert.equal(sent, policy);
      // Visit every tab, drive every mode, export, so every code path loads.
      await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
      for (const tab of ["workspace", "joints", "design", "polar"]) await page.click(`#tab-${tab}`);
      for (const drive of ["tt", "joints", "ypr"])
        await page.check(`input[name="drive"][value="${drive}"]`);
      const download = page.waitForEvent("download");
      await page.click("#export-png");
      assert.match((await download).suggestedFilename(), /\.png$/);
      await page.click("#copy-link");
      await page.goto(`${srv.url}?embed=1&view=vertebra`);
      await page.waitForSelector("body[data-ready='true']");
      assert.deepEqual(await cspViolations(page), []);
      // The policy is in force: an inline script and a string timer (eval) are blocked.
      await page.addScriptTag({ content: "window.__inlineRan = true;" }).catch(() => {});
      await page.evaluate(() => setTimeout("window.__timerRan = true", 0));
      await page.waitForTimeout(200);
      assert.deepEqual(await page.evaluate(() => [window.__inlineRan, window.__timerRan]), [
        undefined,
        undefined,
      ]);
      const blocked = await cspViolations(page);
      assert.ok(
        blocked.length >= 2 && blocked.every((v) => v.startsWith("script-src")),
        blocked.join("; "),
      );
      // Only the two probes above may have complained.
      assert.deepEqual(
        problems.filter((p) => !/inline script|unsafe-eval|Evaluating a string/i.test(p)),
        [],
      );
      await context.close();
    } finally {
      await srv.close();
    }
  });
}
