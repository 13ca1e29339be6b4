// The full workspace (worker), the 3D workspace and joint space, downloads, design and limits.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { openPage, pause, setNumber, setup, shoot } from "./harness.mjs";
import { reference } from "./reference.mjs";

const DEG = 180 / Math.PI;
let env;
let ref;
before(async () => {
  env = await setup();
  ref = await reference();
});
after(async () => {
  await env?.close();
});

const done = (page) => page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });

/** A lil-gui controller's input by its label. */
const guiInput = (page, label, kind = "input") =>
  page
    .locator(".lil-gui .lil-controller", { has: page.locator(".lil-name", { hasText: label }) })
    .locator(kind);

test("the workspace is computed in the worker and its ranges equal the core's", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await done(page);
  assert.equal(await page.$eval("#workspace-progress", (p) => p.value), 1);
  const ranges = JSON.parse(await page.getAttribute("#joint-ranges", "data-ranges"));
  const w = ref.computeWorkspace(ref.presetDesign("parallel-actuators"), ref.defaultLimits());
  for (let i = 0; i < 3; i++) {
    for (let k = 0; k < 2; k++)
      assert.ok(Math.abs(ranges.joints[i][k] - w.jointRanges[i][k] * DEG) < 1e-9);
  }
  assert.ok(Math.abs(ranges.torsion[1] - w.torsionRange[1] * DEG) < 1e-9);
  const text = await page.textContent("#joint-ranges");
  assert.ok(text.includes(`${(w.jointRanges[0][0] * DEG).toFixed(1)}°`), text);
  await page.click("#tab-workspace");
  await page.waitForTimeout(300);
  const shot = await shoot(page, "#space-canvas", "workspace-3d");
  assert.ok(shot.std > 8, "the workspace view is blank");
  await page.click("#tab-joints");
  await page.waitForTimeout(300);
  await shoot(page, "#space-canvas", "joint-space");
  // The joint-space marker is the current joints minus home.
  const point = (await page.getAttribute("#space-canvas", "data-point")).split(",").map(Number);
  const theta = (await page.getAttribute("#readouts", "data-theta")).split(",").map(Number);
  for (let i = 0; i < 3; i++)
    assert.ok(Math.abs(point[i] - (theta[i] - w.homeJoints[i] * DEG)) < 1e-3);
  assert.deepEqual(problems, []);
  await context.close();
});

test("STL, OBJ, CSV and JSON downloads parse and match the core", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await done(page);
  await page.click("#tab-workspace");
  const grab = async (id) => {
    const [d] = await Promise.all([page.waitForEvent("download"), page.click(id)]);
    return { name: d.suggestedFilename(), text: readFileSync(await d.path(), "utf8") };
  };
  const handle = new ref.Workspace(ref.presetDesign("parallel-actuators"), ref.defaultLimits());
  handle.result();
  const mesh = handle.mesh("workspace");
  const stl = await grab("#export-stl");
  assert.match(stl.name, /\.stl$/);
  assert.match(stl.text, /^solid \S+/);
  assert.equal((stl.text.match(/^\s*facet normal/gm) ?? []).length, mesh.indices.length / 3);
  assert.match(stl.text.trimEnd(), /endsolid \S+$/);
  const obj = await grab("#export-obj");
  const v = obj.text.split("\n").filter((l) => l.startsWith("v "));
  const f = obj.text.split("\n").filter((l) => l.startsWith("f "));
  assert.equal(v.length, mesh.positions.length / 3);
  assert.equal(f.length, mesh.indices.length / 3);
  for (const line of f) {
    for (const idx of line.slice(2).trim().split(/\s+/)) {
      const k = Number(idx.split("/")[0]);
      assert.ok(k >= 1 && k <= v.length);
    }
  }
  const result = handle.result();
  const csv = await grab("#export-csv");
  const rows = csv.text.trim().split("\n");
  assert.ok(rows[0].startsWith("# vertebra workspace"));
  const header = rows[1].split(",");
  assert.equal(header[0], "torsion_deg");
  const data = rows.slice(2).map((r) => r.split(","));
  const rays = result.slices.reduce((n, s) => n + s.x.length, 0);
  assert.equal(data.length, rays);
  assert.ok(data.every((r) => r.length === header.length));
  const json = JSON.parse((await grab("#export-json")).text);
  assert.equal(json.slices.length, result.slices.length);
  assert.equal(json.parameters.design, "parallel-actuators");
  assert.ok(Math.abs(json.slices[0].tilt[7] - result.slices[0].tilt[7] * DEG) < 1e-9);
  handle.free();
  assert.deepEqual(problems, []);
  await context.close();
});

test("limits and design are editable: live slice, worker recompute, broken parts red", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await done(page);
  await page.click("#tab-design");
  const revision = async () => Number(await page.getAttribute("#polar-svg", "data-revision"));
  const r0 = await revision();
  const meshId = () =>
    page.$eval("#space-canvas", (c) => JSON.parse(c.dataset.mesh ?? '{"id":0}').id);
  const m0 = await meshId();
  const cone = guiInput(page, "cone half-angle");
  // Typing is a drag of the value: the 3D view above the sliders follows at once (a preview,
  // then the paper's resolution), the cross-section when its tab is shown.
  await cone.fill("30");
  await page.waitForFunction(
    (m0) => JSON.parse(document.getElementById("space-canvas").dataset.mesh).id > m0,
    m0,
  );
  await page.click("#tab-polar");
  assert.ok((await revision()) > r0);
  await page.click("#tab-design");
  // Enter finishes the change: the worker recomputes the full workspace, the page stays live.
  await cone.press("Enter");
  const gaps = await page.evaluate(
    () =>
      new Promise((ok) => {
        let last = performance.now();
        let worst = 0;
        const step = (t) => {
          worst = Math.max(worst, t - last);
          last = t;
          if (document.body.dataset.workspace === "done") ok(worst);
          else requestAnimationFrame(step);
        };
        requestAnimationFrame(step);
      }),
  );
  console.log(
    `# longest main-thread frame gap during the worker's recompute: ${gaps.toFixed(0)} ms`,
  );
  const ranges = JSON.parse(await page.getAttribute("#joint-ranges", "data-ranges"));
  const limits = { ...ref.defaultLimits(), coneLimit: 30 / DEG };
  const w = ref.computeWorkspace(ref.presetDesign("parallel-actuators"), limits);
  assert.ok(Math.abs(ranges.torsion[1] - w.torsionRange[1] * DEG) < 1e-9);
  // A very small cone breaks a tilted pose: the readout names the cones, the view shows red.
  await page.click("#home-pose");
  await setNumber(page, "pitch", "10");
  assert.equal(await page.getAttribute("#violations", "data-names"), "");
  await cone.fill("6");
  await cone.press("Enter");
  const broken = await page.getAttribute("#violations", "data-names");
  assert.match(broken, /cone_/);
  await page.locator("#vertebra-canvas").scrollIntoViewIfNeeded();
  await shoot(page, "#vertebra-canvas", "broken-cones");
  // A preset: the orthogonal-axes design (Fig. 9) at its home pose.
  await guiInput(page, "design", "select").selectOption("orthogonal-axes");
  await done(page);
  const theta = (await page.getAttribute("#readouts", "data-theta")).split(",").map(Number);
  const o = ref.presetDesign("orthogonal-axes");
  const home = ref.homeOrientation(o);
  const inv = ref.inverseKinematics(o, { ...limits, coneLimit: 6 / DEG }, home)[0];
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(theta[i] - inv.theta[i] * DEG) < 1e-9);
  // A custom number the core rejects is reported and not used.
  await page.click(".lil-gui .lil-title:has-text('Custom design')");
  // A custom number: a longer rod 1 is a usable design (the pose follows, the workspace too).
  await guiInput(page, "ρ1 rod").fill("1.1");
  await guiInput(page, "ρ1 rod").press("Enter");
  assert.equal(await page.textContent("#design-error"), "");
  assert.equal(await page.$eval(".lil-gui select", (s) => s.value), "custom");
  await done(page);
  // i1 = (0, 0, 0) is not an axis: rejected, naming the field, and the design is kept.
  await guiInput(page, "i1.x").fill("0");
  await guiInput(page, "i1.x").press("Enter");
  const before = await page.getAttribute("#readouts", "data-theta");
  await guiInput(page, "i1.y").fill("0");
  await guiInput(page, "i1.y").press("Enter");
  assert.match(await page.textContent("#design-error"), /legs\[0\]\.axis/);
  assert.equal(await page.getAttribute("#readouts", "data-theta"), before);
  await page.locator("#pane-design").screenshot({ path: "tests/e2e/screenshots/design-panel.png" });
  assert.deepEqual(problems, []);
  await context.close();
});
