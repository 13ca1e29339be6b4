// The page as a teaching instrument (issue 10): links that hold what is on screen, the plot
// always the slice in the box, a complete legend in the exported figure, the paper's limits and
// figures one click away, plain words, and the smaller items (swim ranges, one animation).
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { openPage, pause, setNumber, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const done = (page) => page.waitForSelector("body[data-workspace='done']", { timeout: 90000 });
const numbers = (s) => s.split(",").map(Number);

/** The cross-section's title, its drawn torsion and the torsion box, read together. */
const plotState = (page) =>
  page.evaluate(() => ({
    title: document.getElementById("polar-title").textContent,
    drawn: document.getElementById("polar-svg").dataset.torsion,
    box: document.getElementById("plot-torsion").value,
  }));

const agree = (s) => {
  // The title's number is the box's (a typed "-2.7" and a shown "-2.70" are the same number).
  const titled = s.title.match(/^torsion ψ = (-?[\d.]+)°/);
  assert.ok(titled && Number(titled[1]) === Number(s.box), JSON.stringify(s));
  assert.equal(Number(s.drawn), Number(s.box), JSON.stringify(s));
};

test("a link copied while playing reopens the pose on screen (1e-9), with the camera", async () => {
  const { page, context, problems } = await openPage(env, { query: "?play=1" });
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "true");
  await page.waitForTimeout(1200);
  await page.click("#copy-link");
  // Copying paused the animation: the pose on screen is the pose in the link.
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "false");
  const shown = numbers(await page.getAttribute("#readouts", "data-tt"));
  const link = await page.inputValue("#share-link");
  const url = new URL(link);
  assert.notEqual(url.searchParams.get("play"), "1");
  const again = await context.newPage();
  await again.goto(link);
  await again.waitForSelector("body[data-ready='true']");
  assert.equal(await again.getAttribute("#play", "aria-pressed"), "false");
  const reopened = numbers(await again.getAttribute("#readouts", "data-tt"));
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(reopened[i] - shown[i]) < 1e-9, `${i}`);
  await again.close();

  // The address bar follows the state (debounced replaceState), the camera included.
  await setNumber(page, "yaw", 52.5);
  await page.waitForFunction(() => new URL(location.href).searchParams.get("yaw") === "52.5");
  const box = await page.locator("#vertebra-canvas").boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 8 });
  await page.mouse.up();
  await page.waitForFunction(() => new URL(location.href).searchParams.has("camera"));
  const camera = numbers(await page.getAttribute("#vertebra-canvas", "data-camera"));
  const address = await page.evaluate(() => location.href);
  const third = await context.newPage();
  await third.goto(address);
  await third.waitForSelector("body[data-ready='true']");
  const restored = numbers(await third.getAttribute("#vertebra-canvas", "data-camera"));
  for (let i = 0; i < 6; i++) assert.ok(Math.abs(restored[i] - camera[i]) < 1e-9, `camera ${i}`);
  assert.equal(numbers(await third.getAttribute("#readouts", "data-ypr"))[0], 52.5);
  // A camera on its target is refused by name.
  await third.goto(`${env.url}?camera=1,1,1,1,1,1`);
  await third.waitForSelector("body[data-ready='true']");
  assert.equal(await third.getAttribute("#share-notice", "data-rejected"), "camera");
  assert.deepEqual(problems, []);
  await context.close();
});

test("the plot is always the slice in the box: during Play, after Pause, after typing", async () => {
  const { page, context, problems } = await openPage(env, { query: "?play=1" });
  for (let k = 0; k < 6; k++) {
    await page.waitForTimeout(170);
    agree(await plotState(page));
  }
  for (let k = 0; k < 4; k++) {
    await page.click("#play"); // pause
    agree(await plotState(page));
    const s = await plotState(page);
    // …and the slice is at the pose's torsion (two decimals, as the box).
    const tt = numbers(await page.getAttribute("#readouts", "data-tt"));
    assert.equal(s.box, (Math.round(tt[2] * 100) / 100).toFixed(2).replace(/^-0\.00$/, "0.00"));
    await page.click("#play"); // play again
    await page.waitForTimeout(150 + 60 * k);
  }
  await pause(page);
  for (const typed of ["5.13", "-2.7", "4.06"]) {
    await setNumber(page, "plot-torsion", typed);
    const s = await plotState(page);
    agree(s);
    assert.equal(Number(s.box), Number(typed));
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test("the exported SVG has a title and the legend of every mark drawn", async () => {
  const { page, context, problems } = await openPage(env, { query: "?play=0" });
  await done(page);
  const legend = await page.$$eval("#polar-legend [data-legend]", (s) =>
    s.map((e) => e.dataset.legend),
  );
  for (const id of ["boundary", "mirror", "centre", "pose", "overlay", "detA"])
    assert.ok(legend.includes(id), `the page's legend lacks ${id}`);
  // The mirror is drawn under the boundary, in its own style (no dash).
  const order = await page.$$eval("#polar-svg .plot > g", (gs) => gs.map((g) => g.classList[0]));
  assert.ok(order.indexOf("layer-mirror") < order.indexOf("layer-boundary"), order.join());
  const mirrorDash = await page.$$eval("#polar-svg .layer-mirror polyline", (ls) =>
    ls.map((l) => l.getAttribute("stroke-dasharray")),
  );
  assert.ok(mirrorDash.length > 0 && mirrorDash.every((d) => d === "none"));
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#export-svg")]);
  const svg = readFileSync(await download.path(), "utf8");
  assert.match(svg, /class="figure-title"[^>]*>Workspace cross-section at torsion ψ = 0\.00°/);
  for (const id of ["boundary", "mirror", "centre", "pose", "overlay", "detA"])
    assert.ok(svg.includes(`data-legend="${id}"`), `the SVG's legend lacks ${id}`);
  assert.ok(svg.includes("crank 1 hits the base (Fig. 17)"));
  // The overlay is smooth: upsampled, not one pixel per cell.
  const doc = await page.evaluate((text) => {
    const d = new DOMParser().parseFromString(text, "image/svg+xml");
    const img = d.querySelector("image[data-overlay]");
    return new Promise((ok) => {
      const i = new Image();
      i.onload = () => ok({ w: i.naturalWidth });
      i.src = img.getAttribute("href");
    });
  }, svg);
  assert.ok(doc.w >= 4 * 48, `overlay image ${doc.w} px wide`);
  assert.deepEqual(problems, []);
  await context.close();
});

test("limits=paper-prototype is accepted and gives the paper's joint ranges", async () => {
  const { page, context, problems } = await openPage(env, {
    query: "?limits=paper-prototype&play=0",
  });
  assert.equal(await page.getAttribute("#share-notice", "data-rejected"), "");
  await done(page);
  const paper = JSON.parse(await page.getAttribute("#joint-ranges", "data-ranges"));
  // θ1 ∈ [−17°, 38°] as in the paper's prototype (Limits::paper_prototype), torsion ±30°.
  assert.ok(Math.abs(paper.joints[0][0] + 17) < 0.5 && Math.abs(paper.joints[0][1] - 38) < 0.5);
  await page.click("#tab-design");
  const preset = page
    .locator(".lil-gui .lil-controller", {
      has: page.locator(".lil-name", { hasText: "limits preset" }),
    })
    .locator("select");
  assert.equal(await preset.inputValue(), "paper-prototype");
  // Back to the default limits from the selector: the ranges widen.
  await preset.selectOption("default");
  await page.waitForFunction(
    (old) => document.getElementById("joint-ranges").dataset.ranges !== old,
    JSON.stringify(paper),
    { timeout: 90000 },
  );
  await done(page);
  const def = JSON.parse(await page.getAttribute("#joint-ranges", "data-ranges"));
  assert.ok(def.joints[0][1] > 45, `default θ1 max ${def.joints[0][1]}`);
  // A link reopens the preset (written as limits=…, not as four numbers).
  await preset.selectOption("paper-prototype");
  await page.click("#copy-link");
  const link = new URL(await page.inputValue("#share-link"));
  assert.equal(link.searchParams.get("limits"), "paper-prototype");
  assert.equal(link.searchParams.get("cone-limit-deg"), null);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the paper's figures one click away, in plain words", async () => {
  const { page, context, problems } = await openPage(env, { query: "?play=0" });
  await page.click("#fig-13");
  assert.match(await page.textContent("#solutions-legend"), /Direct kinematics: 4 solutions/);
  await page.click("#fig-14");
  assert.match(await page.textContent("#solutions-legend"), /4 working modes/);
  // Each solution says which constraints it breaks, in the legend's words.
  const rows = await page.$$eval("#solution-list .solution span", (s) =>
    s.map((e) => e.textContent),
  );
  assert.equal(rows.length, 4);
  for (const r of rows.filter((r) => r.includes("✗"))) assert.match(r, /✗ breaks: [a-z]/, r);
  assert.ok(
    rows.every((r) => !/_/.test(r)),
    "a constraint code leaked",
  );
  const words = await page.textContent("#violations");
  assert.ok(!/_/.test(words) && !/-0\.00/.test(await page.textContent("#readouts")));
  await page.click("#fig-19");
  await done(page);
  assert.equal(await page.isVisible("#polar-minus-svg"), true);
  assert.equal(await page.getAttribute("#polar-svg", "data-torsion"), "18.000");
  assert.equal(await page.getAttribute("#polar-minus-svg", "data-torsion"), "-18.000");
  await page.click("#fig-20");
  assert.equal(await page.getAttribute("#polar-svg", "data-torsion"), "0.000");
  assert.equal(await page.isVisible("#polar-minus-svg"), false);
  await page.click("#fig-21");
  assert.equal(await page.getAttribute("#tab-joints", "aria-selected"), "true");
  assert.deepEqual(problems, []);
  await context.close();
});

test("smaller items: tab=swim draws the ranges, θ2 is visible, one animation at a time", async () => {
  const { page, context, problems } = await openPage(env, { query: "?tab=swim" });
  await done(page);
  // The joint-range lines arrive with the workspace (dashed, two per joint).
  await page.waitForFunction(
    () => document.querySelectorAll("#swim-joints line[stroke-dasharray='6 4']").length >= 6,
  );
  // θ2 is dashed over a wide, light θ1 (they coincide for pure eel yaw).
  const style = await page.$$eval("#swim-joints path[data-joint]", (ps) =>
    ps.map((p) => [p.dataset.joint, p.getAttribute("stroke-dasharray")]),
  );
  assert.deepEqual(style, [
    ["1", "none"],
    ["2", "7 4"],
    ["3", "none"],
  ]);
  // The last time label ends inside the plot.
  const clipped = await page.evaluate(() => {
    const svg = document.getElementById("swim-joints");
    const s = svg.getBoundingClientRect();
    return [...svg.querySelectorAll("text")]
      .filter((t) => / s$/.test(t.textContent))
      .some((t) => t.getBoundingClientRect().right > s.right + 0.5);
  });
  assert.equal(clipped, false);
  // The eel swims here, so the page's Play is paused; Play pauses the eel.
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "false");
  assert.equal(await page.getAttribute("#swim-play", "aria-pressed"), "true");
  await page.click("#play");
  assert.equal(await page.getAttribute("#swim-play", "aria-pressed"), "false");
  await page.click("#swim-play");
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "false");
  assert.deepEqual(problems, []);
  await context.close();
});

test("view=workspace and view=joints keep the ranges and the axes visible", async () => {
  for (const view of ["workspace", "joints"]) {
    const { page, context, problems } = await openPage(env, {
      query: `?view=${view}&play=0`,
      viewport: { width: 640, height: 520 },
    });
    await done(page);
    assert.equal(await page.isVisible("#joint-ranges"), true);
    assert.match(await page.textContent("#joint-ranges"), /θ₁.*\[/s);
    await page.waitForSelector("#space-box .axis-label.name");
    assert.equal(await page.locator("#space-box .axis-label.name").count(), 3);
    const d = await page.evaluate(() => [
      document.documentElement.scrollHeight,
      document.documentElement.clientHeight,
    ]);
    assert.ok(d[0] <= d[1], `view=${view} scrolls: ${d}`);
    assert.deepEqual(problems, []);
    await context.close();
  }
});
