// Live exploration (issue 14 item 1): dragging a design or limit slider reshapes the 3D
// workspace as it moves (a coarse preview, then the paper's resolution when the input rests),
// the design panel and the 3D view in sight together, and the final state equal to a fresh
// load of the same design. Timings are measured and printed, never asserted.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { openPage, pause, screenshots, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const done = (page) => page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor((s.length - 1) / 2)] : Number.NaN;
};
const mesh = async (page) => JSON.parse(await page.getAttribute("#space-canvas", "data-mesh"));

/** A lil-gui slider by its label. */
const slider = (page, label) =>
  page
    .locator(".lil-gui .lil-controller", { has: page.locator(".lil-name", { hasText: label }) })
    .locator(".lil-slider");

/** Records input times, rendered meshes and long tasks in the page from now on. */
async function record(page) {
  await page.evaluate(() => {
    const r = { inputs: [], releases: [], meshes: [], long: [], sections: [] };
    window.__explore = r;
    // Every 3D view drawn (render-loop.js pushes {view, at, ms, draft} here when it exists).
    window.__vertebraDraws = [];
    addEventListener("mousemove", (e) => r.inputs.push(e.timeStamp), { capture: true });
    addEventListener("mouseup", (e) => r.releases.push(e.timeStamp), { capture: true });
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) r.long.push({ at: e.startTime, ms: e.duration });
    }).observe({ type: "longtask" });
    new MutationObserver(() =>
      r.meshes.push(document.getElementById("space-canvas").dataset.mesh),
    ).observe(document.getElementById("space-canvas"), { attributeFilter: ["data-mesh"] });
    // The design pane's live cross-section: its boundary each time it is drawn.
    const section = document.getElementById("design-polar-svg");
    new MutationObserver(() =>
      r.sections.push(
        [...section.querySelectorAll(".layer-boundary polyline")]
          .map((l) => l.getAttribute("points"))
          .join(" "),
      ),
    ).observe(section, { attributeFilter: ["data-revision"] });
  });
}

/**
 * Drags a slider from `from` to `to` (fractions of its width) in `moves` mouse moves a frame
 * apart, waits for the paper-resolution workspace of the last value, and returns the timings:
 * per move, from the input event to the first mesh on screen computed for it or a later move;
 * from the last move (the input at rest) to the paper-resolution mesh on screen; the longest
 * main-thread task in between.
 */
async function drag(page, label, from, to, moves = 16) {
  const s = slider(page, label);
  await s.scrollIntoViewIfNeeded();
  const box = await s.boundingBox();
  const y = box.y + box.height / 2;
  const x = (f) => box.x + box.width * f;
  await page.evaluate(() => {
    const r = window.__explore;
    r.inputs.length = 0;
    r.meshes.length = 0;
    r.long.length = 0;
    r.sections.length = 0;
    r.releases.length = 0;
    window.__vertebraDraws.length = 0;
    performance.clearMarks("vertebra:space-render");
    performance.clearMarks("vertebra:space-set");
  });
  await page.mouse.move(x(from), y);
  await page.mouse.down();
  for (let k = 1; k <= moves; k++) {
    await page.mouse.move(x(from + ((to - from) * k) / moves), y);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  await page.waitForFunction(() => {
    const m = JSON.parse(document.getElementById("space-canvas").dataset.mesh ?? "{}");
    const last = performance.getEntriesByName("vertebra:space-render").at(-1);
    return m.quality === "full" && last?.detail.quality === "full";
  });
  await done(page);
  // The frames right after (the view back at full resolution) count for the long tasks too.
  await page.waitForTimeout(500);
  return page.evaluate(() => {
    const r = window.__explore;
    const marks = performance.getEntriesByName("vertebra:space-render");
    const sets = performance.getEntriesByName("vertebra:space-set");
    const inputs = r.inputs;
    const after = (list) =>
      inputs
        .map((t) => list.find((m) => m.detail.requestedAt >= t))
        .map((m, k) => (m ? m.startTime - inputs[k] : null))
        .filter((v) => v !== null);
    const latency = after(marks);
    const setLatency = after(sets);
    const rest = inputs.at(-1);
    // The final value's paper-resolution mesh: the last one (the drag ends on it); when the
    // last move changed nothing and that mesh came before it, it was on screen at rest (0 ms).
    const fullOf = (list) => list.filter((m) => m.detail.quality === "full").at(-1);
    const full = fullOf(marks);
    const fullSet = fullOf(sets);
    const end = performance.now();
    const longTasks = r.long.filter((e) => e.at >= inputs[0] && e.at <= end);
    const long = longTasks.map((e) => e.ms);
    // What each task over 50 ms drew: the 3D views (a star: into the reduced buffer), and
    // whether it came before the button's release (while dragging) or after (at rest).
    const release = r.releases.at(-1) ?? end;
    const what = longTasks
      .filter((e) => e.ms > 50)
      .map((e) => {
        const drawn = window.__vertebraDraws
          .filter((d) => d.at >= e.at && d.at <= e.at + e.ms)
          .map((d) => `${d.view.replace("-canvas", "")}${d.draft ? "*" : ""}`);
        return `${e.ms.toFixed(0)} ms ${e.at < release ? "dragging" : "at rest"}: ${drawn.join("+") || "no view"}`;
      });
    return {
      inputs: inputs.length,
      previews: marks.filter((m) => m.detail.quality === "preview").length,
      // Meshes drawn: previews, and the paper's resolution wherever the pointer paused.
      drawn: marks.length,
      sectionsDrawn: r.sections.length,
      distinctSections: new Set(r.sections).size,
      distinctMeshes: new Set(r.meshes.map((m) => JSON.stringify({ ...JSON.parse(m), id: 0 })))
        .size,
      latency,
      setLatency,
      restToFull: full ? Math.max(0, full.startTime - rest) : null,
      restToFullSet: fullSet ? Math.max(0, fullSet.startTime - rest) : null,
      // From the button's release (the change finished) instead of the last move.
      releaseToFull:
        full && r.releases.length ? Math.max(0, full.startTime - r.releases.at(-1)) : null,
      workerPreview: sets
        .filter((m) => m.detail.quality === "preview")
        .map((m) => m.detail.workerMs),
      workerFull: fullSet?.detail.workerMs ?? null,
      gaps: inputs.slice(1).map((t, k) => t - inputs[k]),
      longest: Math.max(0, ...long),
      over50: long.filter((ms) => ms > 50).length,
      what,
    };
  });
}

test("dragging a limit or a design slider reshapes the 3D workspace live; the final state is a fresh load's", async () => {
  const { page, problems, context } = await openPage(env, {
    query: "?play=0",
    viewport: { width: 1366, height: 768 },
  });
  await pause(page);
  await done(page);
  await page.click("#tab-design");
  await page.waitForSelector("#design-live #space-canvas");
  const initial = await mesh(page);
  assert.equal(initial.quality, "full");
  await record(page);
  const runs = [];
  // A limit: the cone half-angle (the default limits' binding constraint), back and forth.
  for (const [from, to] of [
    [0.3, 0.45],
    [0.45, 0.3],
    [0.3, 0.5],
    [0.5, 0.35],
    [0.35, 0.42],
  ])
    runs.push(await drag(page, "cone half-angle", from, to));
  for (const r of runs) {
    // The mesh follows the drag: several different meshes reach the screen while it moves;
    // so does the cross-section beside it (a new boundary for several of the moves).
    assert.ok(r.drawn >= 3 && r.distinctMeshes >= 3, JSON.stringify(r));
    assert.ok(r.distinctSections >= 3, JSON.stringify(r));
    assert.ok(r.restToFull !== null);
  }
  const cone = await mesh(page);
  assert.notDeepEqual({ ...cone, id: 0 }, { ...initial, id: 0 });
  // A design number (leg 1's rod) in the custom design folder, further down the panel.
  await page.click(".lil-gui .lil-title:has-text('Custom design')");
  const design = await drag(page, "ρ1 rod", 0.33, 0.36);
  runs.push(design);
  assert.ok(design.drawn >= 2, JSON.stringify(design));
  // The slider being dragged and the 3D view are both on screen.
  const inView = async (locator) => {
    const r = await locator.boundingBox();
    return r.y >= 0 && r.y + r.height <= 768;
  };
  assert.equal(await inView(page.locator("#space-canvas")), true);
  assert.equal(await inView(page.locator("#design-polar-svg")), true);
  assert.ok(design.distinctSections >= 2, JSON.stringify(design));
  assert.equal(await inView(slider(page, "ρ1 rod")), true);
  assert.ok((await page.locator("#space-canvas").boundingBox()).height > 150);
  assert.equal(await page.$eval(".lil-gui select", (s) => s.value), "custom");
  const final = await mesh(page);
  const ranges = await page.getAttribute("#joint-ranges", "data-ranges");
  // The design pane's cross-section is the Cross-section tab's: the same torsion, the same
  // constraints along the boundary.
  const drawn = (id) =>
    page.$eval(id, (svg) => ({
      torsion: svg.dataset.torsion,
      bounds: [...svg.querySelectorAll(".layer-boundary polyline")].map(
        (l) => l.dataset.constraint,
      ),
    }));
  const compact = await drawn("#design-polar-svg");
  await page.click("#tab-polar");
  assert.deepEqual(await drawn("#polar-svg"), compact);
  assert.ok(compact.bounds.length >= 1);
  await page.click("#tab-design");

  // The three numbers of issue 14 item 1, each as a median over every input (or every drag)
  // with its range: "on screen" is the frame callback that drew the mesh, "handed over" the
  // moment three.js got it.
  const stat = (xs) => {
    const v = xs.filter((x) => x !== null);
    return `median ${median(v).toFixed(0)} ms (${Math.min(...v).toFixed(0)}–${Math.max(...v).toFixed(0)}, n = ${v.length})`;
  };
  const ms = (xs) => xs.map((x) => x.toFixed(0)).join(", ");
  console.log(
    `# live exploration at 1366×768, ${runs.length} drags of ${runs[0].inputs} moves:\n` +
      `#   input → preview on screen ${stat(runs.flatMap((r) => r.latency))}, ` +
      `handed to three.js ${stat(runs.flatMap((r) => r.setLatency))}\n` +
      `#   rest → paper resolution on screen ${stat(runs.map((r) => r.restToFull))} [${ms(runs.map((r) => r.restToFull))}], ` +
      `handed over ${stat(runs.map((r) => r.restToFullSet))}; from the release ${stat(runs.map((r) => r.releaseToFull))}\n` +
      `#   longest main-thread task per drag ${stat(runs.map((r) => r.longest))} [${ms(runs.map((r) => r.longest))}], ` +
      `tasks over 50 ms per drag [${runs.map((r) => r.over50).join(", ")}]` +
      `${runs.some((r) => r.what.length) ? `: ${runs.flatMap((r) => r.what).join("; ")}` : ""}\n` +
      `#   gaps between the moves ${stat(runs.flatMap((r) => r.gaps))}\n` +
      `#   in the worker: preview ${stat(runs.flatMap((r) => r.workerPreview))}, ` +
      `paper resolution with its meshes ${stat(runs.map((r) => r.workerFull))}`,
  );

  // The same design and limits opened fresh from the page's link: the same surface and ranges.
  await page.click("#copy-link");
  await page.waitForFunction(() => document.getElementById("share-link").value !== "");
  const link = await page.inputValue("#share-link");
  const fresh = await openPage(env, {
    query: new URL(link).search,
    viewport: { width: 1366, height: 768 },
  });
  await done(fresh.page);
  await fresh.page.click("#tab-design");
  await fresh.page.waitForSelector("#design-live #space-canvas");
  await fresh.page.waitForFunction(
    () =>
      JSON.parse(document.getElementById("space-canvas").dataset.mesh ?? "{}").quality === "full",
  );
  assert.deepEqual({ ...(await mesh(fresh.page)), id: 0 }, { ...final, id: 0 });
  assert.equal(await fresh.page.getAttribute("#joint-ranges", "data-ranges"), ranges);
  assert.deepEqual(fresh.problems, []);
  await fresh.context.close();
  assert.deepEqual(problems, []);
  await context.close();
});

test("1920×1080: the design panel and the 3D workspace are in sight together", async () => {
  const { page, problems, context } = await openPage(env, {
    query: "?play=0&tab=design",
    viewport: { width: 1920, height: 1080 },
  });
  await done(page);
  await page.waitForSelector("#design-live #space-canvas");
  const rect = (sel) =>
    page.$eval(sel, (e) => {
      const r = e.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, height: r.height };
    });
  const view = await rect("#space-canvas");
  const cone = await rect(".lil-controller:has(.lil-name:text-is('cone half-angle (°)'))");
  assert.ok(view.top >= 0 && view.bottom <= 1080 && view.height > 250, JSON.stringify(view));
  assert.ok(cone.top >= 0 && cone.bottom <= 1080, JSON.stringify(cone));
  // Back on the 3D workspace tab, the view is in its own pane again.
  await page.click("#tab-workspace");
  assert.equal(await page.$eval("#space-box", (b) => b.parentElement.id), "pane-space");
  assert.deepEqual(problems, []);
  await context.close();
});

test("Compare: three preset rows whose torsion ranges are the 3D workspace's; a sweep's curve, its gap, a click loads the point's design", async () => {
  const { page, problems, context } = await openPage(env, {
    query: "?play=0&tab=compare",
    viewport: { width: 1366, height: 768 },
  });
  await page.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  const rows = await page.$$eval("#compare-table tbody tr", (rs) =>
    rs.map((r) => ({ name: r.dataset.design, torsion: JSON.parse(r.dataset.torsion) })),
  );
  assert.deepEqual(
    rows.map((r) => r.name),
    ["parallel-actuators", "parallel-axes", "orthogonal-axes"],
  );
  // Each preset's range in the table is the one the workspace view shows for it.
  const guiSelect = page
    .locator(".lil-gui .lil-controller", { has: page.locator(".lil-name", { hasText: "design" }) })
    .locator("select")
    .first();
  for (const row of rows) {
    await page.click("#tab-design");
    if ((await guiSelect.inputValue()) !== row.name) {
      await guiSelect.selectOption(row.name);
      await page.waitForFunction(() => document.body.dataset.workspace !== "done");
    }
    await done(page);
    const shown = JSON.parse(await page.getAttribute("#joint-ranges", "data-ranges"));
    assert.deepEqual(shown.torsion, row.torsion, row.name);
  }
  await guiSelect.selectOption("parallel-actuators");
  await done(page);
  // The overlaid cross-sections: one outline per design.
  await page.click("#tab-compare");
  assert.equal(await page.locator("#compare-overlay polygon").count(), 3);
  // A sweep of the pivots' c from -1 to -3: a curve, and the last steps are gaps (legs that
  // cannot reach home), with their reason.
  await page.selectOption("#sweep-param", "c");
  await page.fill("#sweep-from", "-1");
  await page.fill("#sweep-to", "-3");
  await page.fill("#sweep-steps", "5");
  await page.selectOption("#sweep-metric", "torsionRange");
  await page.click("#sweep-run");
  await page.waitForSelector("body[data-sweep='done']", { timeout: 120000 });
  assert.ok(Number(await page.getAttribute("#sweep-chart", "data-points")) >= 2);
  assert.equal((await page.locator("#sweep-chart polyline").count()) >= 1, true);
  // Each axis's tick labels share one number of decimals (they read 0.00 beside 50000).
  for (const axis of ["x", "y"]) {
    const labels = await page.locator(`#sweep-chart text.tick-${axis}`).allTextContents();
    const decimals = new Set(labels.map((t) => (t.split(".")[1] ?? "").length));
    assert.ok(labels.length >= 2 && decimals.size === 1, `${axis} ticks: ${labels.join(", ")}`);
  }
  assert.ok(Number(await page.getAttribute("#sweep-chart", "data-gaps")) >= 1);
  assert.match(await page.textContent("#sweep-gaps"), /gap at c = -3(\.00)?: legs\[0\]/);
  const curve = await page.getAttribute("#sweep-chart", "data-points");
  // A long sweep stops at once when cancelled: no step arrives afterwards. Run and Cancel are
  // pressed in one task, so a fast machine cannot finish the sweep between the two clicks.
  await page.fill("#sweep-steps", "101");
  await page.evaluate(() => {
    document.getElementById("sweep-run").click();
    document.getElementById("sweep-cancel").click();
  });
  assert.equal(await page.textContent("#sweep-status"), "cancelled");
  const stopped = await page.getAttribute("#sweep-chart", "data-points");
  await page.waitForTimeout(600);
  assert.equal(await page.getAttribute("#sweep-chart", "data-points"), stopped);
  assert.ok(Number(stopped) < 101);
  await page.fill("#sweep-steps", "5");
  await page.click("#sweep-run");
  await page.waitForSelector("body[data-sweep='done']", { timeout: 120000 });
  assert.equal(await page.getAttribute("#sweep-chart", "data-points"), curve);
  // Clicking the second point (c = -1.5) loads that design: custom, both pivots at z = -1.5.
  await page.click("#sweep-chart .sweep-point[data-index='1']");
  await page.waitForFunction(() => document.body.dataset.sweepLoaded === "1");
  // The chart then marks the loaded point as the current design, the old one as the base.
  assert.equal(await page.getAttribute("#sweep-chart", "data-current"), "1");
  assert.equal(
    Number(await page.getAttribute("#sweep-chart [data-current]", "data-current")),
    -1.5,
  );
  assert.equal(await page.locator("#sweep-chart .sweep-current").count(), 1);
  // (Each tag's text, then its title's.)
  const tags = await page.locator("#sweep-chart text").allTextContents();
  const tagged = (t) => tags.some((s) => s.startsWith(`${t}the `));
  assert.ok(tagged("current") && tagged("base"), tags.join(" | "));
  await done(page);
  await page.click("#tab-design");
  assert.equal(await guiSelect.inputValue(), "custom");
  await page.click(".lil-gui .lil-title:has-text('Custom design')");
  const z = (leg) =>
    page
      .locator(".lil-gui .lil-controller", {
        has: page.locator(".lil-name", { hasText: `A${leg}.z` }),
      })
      .locator("input")
      .inputValue();
  assert.equal(Number(await z(1)), -1.5);
  assert.equal(Number(await z(2)), -1.5);
  assert.deepEqual(problems, []);
  await context.close();
});

test("Compare at every size: 390×844 touch, 1366×768, 1920×1080 and a 640×520 iframe", async () => {
  const sizes = {
    phone: { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true },
    laptop: { viewport: { width: 1366, height: 768 } },
    projector: { viewport: { width: 1920, height: 1080 } },
  };
  for (const [name, options] of Object.entries(sizes)) {
    const context = await env.browser.newContext(options);
    const page = await context.newPage();
    const problems = [];
    page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
    await page.goto(`${env.url}?play=0&tab=compare`);
    await page.waitForSelector("body[data-compare='done']", { timeout: 120000 });
    const wide = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(wide <= options.viewport.width, `${name}: the page is ${wide} px wide`);
    await page.locator("#pane-compare").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(screenshots, `explore-compare-${name}.png`), scale: "css" });
    assert.deepEqual(problems, []);
    await context.close();
  }
  const context = await env.browser.newContext({ viewport: { width: 700, height: 560 } });
  const page = await context.newPage();
  await page.setContent(
    `<iframe id="f" src="${env.url}?embed=1&tab=compare&play=0" width="640" height="520"></iframe>`,
  );
  const frame = await (await page.$("#f")).contentFrame();
  await frame.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  const m = await frame.evaluate(() => ({
    sw: document.documentElement.scrollWidth,
    cw: document.documentElement.clientWidth,
  }));
  assert.ok(m.sw <= m.cw, `the frame scrolls sideways: ${JSON.stringify(m)}`);
  await page.screenshot({ path: join(screenshots, "explore-compare-iframe.png") });
  await context.close();
});
