// The sweep's base design (issue 14 item 3): the sweep panel sweeps around the current design,
// a preset (under the current limits) or a saved design (under its own limits). Around a saved
// design, the ringed step at the saved value is that design: its numbers are the saved design
// measured at the sweep's resolution (the wasm package in node), a click on it loads it, and
// then the Compare table's current row is the saved design's row; the choice follows the saved
// designs (deleted: back to the current design).
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { STORAGE_KEY, storeText } from "../../web/src/explore/saved-store.js";
import { vertebra as v } from "../node/helpers.mjs";
import { screenshots, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const RAD = Math.PI / 180;
/** A saved design unlike the current one: parallel-axes, a longer crank, 40° cones. */
function saved() {
  const d = v.presetDesign("parallel-axes");
  d.legs[0].crankLength = 0.85;
  return {
    name: "axes, crank 0.85, cone 40",
    design: v.validateDesign(d),
    limits: v.validateLimits({ ...v.defaultLimits(), coneLimit: 40 * RAD, baseClearance: 0.25 }),
  };
}

const close = (a, b, what) =>
  assert.ok(Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(a)), `${what}: ${a} ≠ ${b}`);
/** Two metrics objects equal to 1e-9 relative, every number. */
function sameMetrics(got, want, what) {
  close(got.volumeDeg3, want.volumeDeg3, `${what} volume`);
  close(got.so3Fraction, want.so3Fraction, `${what} so3`);
  close(got.meanDexterity, want.meanDexterity, `${what} mean 1/κ`);
  close(got.minDexterity, want.minDexterity, `${what} min 1/κ`);
  close(got.minAbsDetA, want.minAbsDetA, `${what} min |det A|`);
  close(got.envelope.margin, want.envelope.margin, `${what} envelope`);
  for (const [k, x] of got.torsionRange.entries())
    close(x, want.torsionRange[k], `${what} torsion`);
  for (const [k, x] of got.jointRanges.flat().entries())
    close(x, want.jointRanges.flat()[k], `${what} joints`);
  assert.deepEqual(
    got.boundBy.map((b) => b.constraint),
    want.boundBy.map((b) => b.constraint),
  );
  assert.equal(got.slices, want.slices);
}

const swept = (page) => page.waitForSelector("body[data-sweep='done']", { timeout: 120000 });
const compared = (page) => page.waitForSelector("body[data-compare='done']", { timeout: 120000 });

test("a saved design as the sweep's base: its step is that design, loading it gives its Compare row", async () => {
  const entry = saved();
  const context = await env.browser.newContext({ viewport: { width: 1366, height: 900 } });
  await context.addInitScript(
    ([k, t]) => {
      if (localStorage.getItem(k) === null) localStorage.setItem(k, t);
    },
    [STORAGE_KEY, storeText([entry])],
  );
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(`console: ${m.text()}`));
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(`${env.url}?play=0&tab=compare`);
  await compared(page);
  // The choices: the current design, the three presets, the saved design.
  const bases = await page.$$eval("#sweep-base option", (os) => os.map((o) => o.value));
  assert.deepEqual(bases, [
    "current",
    "preset:parallel-actuators",
    "preset:parallel-axes",
    "preset:orthogonal-axes",
    `saved:${entry.name}`,
  ]);
  assert.equal(await page.inputValue("#sweep-base"), "current");
  await page.selectOption("#sweep-param", "coneLimit");
  // The current design's cone (45°) centres the range; the saved design's (40°) once chosen.
  const range = async () => [
    Number(await page.inputValue("#sweep-from")),
    Number(await page.inputValue("#sweep-to")),
  ];
  assert.deepEqual(await range(), [25, 65]);
  await page.selectOption("#sweep-base", `saved:${entry.name}`);
  assert.deepEqual(await range(), [20, 60]);
  await page.fill("#sweep-from", "30");
  await page.fill("#sweep-to", "50");
  await page.fill("#sweep-steps", "5");
  await page.selectOption("#sweep-metric", "volume");
  await page.click("#sweep-run");
  await swept(page);
  // The base value is the saved design's 40°: marked, and its step (the third) ringed.
  assert.equal(Number(await page.getAttribute("#sweep-chart [data-base]", "data-base")), 40);
  assert.equal(await page.getAttribute("#sweep-chart", "data-base-step"), "2");
  // Its name on the chart (cut to 28 characters; whole in the tooltip).
  assert.match(await page.textContent("#sweep-chart"), /base: axes, crank 0\.85, cone 40/);
  const marked = page.locator("#sweep-chart .sweep-base");
  assert.equal(await marked.count(), 1);
  assert.equal(await marked.getAttribute("data-index"), "2");
  const metrics = JSON.parse(await marked.getAttribute("data-metrics"));
  // That step is the saved design under its own limits, at the sweep's resolution...
  sameMetrics(metrics, v.designMetrics(entry.design, entry.limits, {}), "saved design");
  // ... and not the current design with a 40° cone.
  const current = v.designMetrics(
    v.presetDesign("parallel-actuators"),
    { ...v.defaultLimits(), coneLimit: 40 * RAD },
    {},
  );
  assert.ok(Math.abs(current.volumeDeg3 - metrics.volumeDeg3) > 1, "the current design swept");
  await page.locator("#sweep-chart").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(screenshots, "sweep-base-saved.png"), scale: "css" });

  // A click on it loads it: the table's current row is then the saved design's row.
  await page.evaluate(() => {
    document.body.dataset.compare = "waiting";
  });
  await marked.click();
  await page.waitForFunction(() => document.body.dataset.sweepLoaded === "2");
  await page.click("#compare-run");
  await compared(page);
  const rows = await page.$$eval("#compare-table tbody tr", (rs) =>
    rs.map((r) => ({ name: r.dataset.design, metrics: JSON.parse(r.dataset.metrics) })),
  );
  const row = (name) => rows.find((r) => r.name === name).metrics;
  // (The step's cone is 40° as the sweep computes it, within an ulp of the saved one's.)
  sameMetrics(row("custom (current)"), row(entry.name), "loaded step");

  // A preset as the base: its value under the current limits (now the saved design's).
  await page.selectOption("#sweep-base", "preset:orthogonal-axes");
  await page.selectOption("#sweep-param", "crankLength");
  await page.fill("#sweep-steps", "3");
  await page.click("#sweep-run");
  await swept(page);
  const plan = v.sweepPlan(v.presetDesign("orthogonal-axes"), entry.limits, {
    param: "crankLength",
    from: 0,
    to: 0,
    steps: 1,
  });
  close(
    Number(await page.getAttribute("#sweep-chart [data-base]", "data-base")),
    plan.baseValue,
    "orthogonal-axes crank",
  );
  assert.match(await page.textContent("#sweep-chart"), /base: orthogonal-axes/);

  // The saved design deleted: no longer a choice; a choice of it falls back to the current.
  await page.selectOption("#sweep-base", `saved:${entry.name}`);
  await page.click(`#saved-list li[data-saved='${entry.name}'] button[data-action='delete']`);
  assert.deepEqual(
    await page.$$eval("#sweep-base option", (os) => os.map((o) => o.value)),
    bases.slice(0, 4),
  );
  assert.equal(await page.inputValue("#sweep-base"), "current");
  // Around the current design again: "current" marks its value.
  await page.click("#sweep-run");
  await swept(page);
  assert.match(await page.textContent("#sweep-chart"), /current/);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the base choice on a phone: a 60-character saved name keeps the page narrower than the screen", async () => {
  const entry = { ...saved(), name: `a saved design with a long name ${"x".repeat(28)}` };
  assert.equal([...entry.name].length, 60);
  const context = await env.browser.newContext({
    viewport: { width: 390, height: 844 },
    isMobile: true,
    hasTouch: true,
  });
  await context.addInitScript(
    ([k, t]) => localStorage.setItem(k, t),
    [STORAGE_KEY, storeText([entry])],
  );
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  await page.goto(`${env.url}?play=0&tab=compare`);
  await compared(page);
  await page.selectOption("#sweep-base", `saved:${entry.name}`);
  await page.selectOption("#sweep-param", "coneLimit");
  await page.fill("#sweep-steps", "3");
  await page.click("#sweep-run");
  await swept(page);
  const wide = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(wide <= 390, `the page is ${wide} px wide`);
  // The base's tag on the chart stays inside it.
  const inside = await page.evaluate(() => {
    const svg = document.getElementById("sweep-chart").getBoundingClientRect();
    const tag = [...document.querySelectorAll("#sweep-chart text")].find((t) =>
      t.textContent.startsWith("base: "),
    );
    const r = tag.getBoundingClientRect();
    return {
      text: tag.firstChild.textContent,
      left: r.left >= svg.left,
      right: r.right <= svg.right,
    };
  });
  assert.deepEqual(inside, { text: "base: a saved design with a long …", left: true, right: true });
  // The range [20°, 60°] in 3 steps holds the saved 40°: its step is ringed.
  assert.equal(await page.getAttribute("#sweep-chart", "data-base-step"), "1");
  await page.locator("#sweep-base").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(screenshots, "sweep-base-phone.png"), scale: "css" });
  assert.deepEqual(problems, []);
  await context.close();
});
