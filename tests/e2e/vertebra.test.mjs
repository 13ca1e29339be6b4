// The 3D vertebra: loads clean, draws, readouts equal the wasm core, solutions switch, Play moves.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { openPage, pause, repo, setNumber, setup, shoot, thumbDistance } from "./harness.mjs";
import { reference } from "./reference.mjs";

const paper = JSON.parse(readFileSync(join(repo, "tests", "vectors", "paper.json"), "utf8"));
const DEG = 180 / Math.PI;
let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const dataNumbers = async (page, key) =>
  (await page.getAttribute("#readouts", `data-${key}`)).split(",").map(Number);

test("loads with no console or page error, interactive quickly, canvas not blank", async () => {
  const { page, problems, readyMs, context } = await openPage(env);
  const inPage = Number(await page.getAttribute("body", "data-ready-ms"));
  console.log(
    `# time to interactive: ${inPage} ms from navigation start (${readyMs} ms seen by the test)`,
  );
  await page.waitForTimeout(500);
  const shot = await shoot(page, "#vertebra-canvas", "vertebra-open");
  assert.ok(shot.std > 8, `canvas looks blank (luminance std ${shot.std.toFixed(2)})`);
  await page.screenshot({
    path: join(repo, "tests/e2e/screenshots/page-open.png"),
    fullPage: true,
  });
  assert.deepEqual(problems, []);
  await context.close();
});

test("hovering a part names it", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.click("#home-pose");
  // Sweep the canvas until the label names leg 3 (the green column under the centre O).
  const box = await page.locator("#vertebra-canvas").boundingBox();
  const names = new Set();
  for (let fx = 0.3; fx <= 0.7; fx += 0.04) {
    for (let fy = 0.3; fy <= 0.8; fy += 0.05) {
      await page.mouse.move(box.x + fx * box.width, box.y + fy * box.height);
      if (await page.isVisible("#hover-label")) names.add(await page.textContent("#hover-label"));
    }
  }
  assert.ok(
    [...names].some((n) => n.startsWith("leg 3")),
    [...names].join(" | "),
  );
  assert.ok(
    [...names].some((n) => n.includes("leg 1") || n.includes("leg 2")),
    [...names].join(" | "),
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test("the Fig. 14 pose set through the UI shows the core's joints and Jacobians", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  const example = paper.inverse[0];
  const o = example.orientation;
  await setNumber(page, "yaw", (o.yaw * DEG).toFixed(6));
  await setNumber(page, "pitch", (o.pitch * DEG).toFixed(6));
  await setNumber(page, "roll", (o.roll * DEG).toFixed(6));
  const theta = await dataNumbers(page, "theta");
  // The paper's numbers (radians, 6 digits).
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(theta[i] / DEG - example.homeMode[i]) < 2e-6);
  // The core's numbers, from the wasm package built for node, for the pose the UI holds.
  const ref = await reference();
  const ypr = (await dataNumbers(page, "ypr")).map((x) => x / DEG);
  const orientation = { yaw: ypr[0], pitch: ypr[1], roll: ypr[2] };
  const design = ref.presetDesign("parallel-actuators");
  const limits = ref.defaultLimits();
  const inv = ref.inverseKinematics(design, limits, orientation)[0];
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(theta[i] / DEG - inv.theta[i]) < 1e-12);
  const jac = ref.jacobians(design, limits, orientation, inv.theta);
  assert.ok(
    Math.abs(Number(await page.getAttribute("#readouts", "data-det-a")) - jac.detA) < 1e-12,
  );
  assert.ok(
    Math.abs(Number(await page.getAttribute("#readouts", "data-det-b")) - jac.detB) < 1e-12,
  );
  const cond = await dataNumbers(page, "cond");
  assert.ok(Math.abs(cond[0] - jac.condA) < 1e-9);
  assert.ok(Math.abs(cond[2] - jac.condJInv) < 1e-9);
  // The visible text is the same numbers, rounded.
  const text = await page.textContent("#readouts");
  assert.ok(text.includes(`${(inv.theta[0] * DEG).toFixed(2)}°`), text);
  assert.ok(text.includes(jac.detA.toFixed(4)), text);
  // With default limits the home mode of this pose breaks only base_b1 (tests/vectors notes).
  const broken = ref.checkPose(design, limits, orientation, inv.theta).violations;
  assert.equal(await page.getAttribute("#violations", "data-names"), broken.join(","));
  await shoot(page, "#vertebra-canvas", "vertebra-fig14");
  assert.deepEqual(problems, []);
  await context.close();
});

test("tilt-and-torsion input gives the core's orientation and joints", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.check('input[name="drive"][value="tt"]');
  await setNumber(page, "azimuth", "120");
  await setNumber(page, "tilt", "12");
  await setNumber(page, "torsion", "-8");
  const ref = await reference();
  const design = ref.presetDesign("parallel-actuators");
  const ypr = ref.tiltTorsionToYpr(design, {
    azimuth: 120 / DEG,
    tilt: 12 / DEG,
    torsion: -8 / DEG,
  });
  const shown = (await dataNumbers(page, "ypr")).map((x) => x / DEG);
  assert.ok(Math.abs(shown[0] - ypr.yaw) < 1e-12);
  assert.ok(Math.abs(shown[1] - ypr.pitch) < 1e-12);
  assert.ok(Math.abs(shown[2] - ypr.roll) < 1e-12);
  const inv = ref.inverseKinematics(design, ref.defaultLimits(), ypr)[0];
  const theta = (await dataNumbers(page, "theta")).map((x) => x / DEG);
  for (let i = 0; i < 3; i++) assert.ok(Math.abs(theta[i] - inv.theta[i]) < 1e-12);
  // The yaw/pitch/roll sliders follow the other representation.
  assert.ok(Math.abs(Number(await page.inputValue("#yaw")) - ypr.yaw * DEG) < 0.01);
  assert.deepEqual(problems, []);
  await context.close();
});

test("out-of-range or unreachable input is clamped or reported, never an error", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.check('input[name="drive"][value="tt"]');
  await setNumber(page, "azimuth", "90");
  await setNumber(page, "tilt", "500");
  await setNumber(page, "torsion", "-1e9");
  assert.equal(await page.inputValue("#tilt"), "90");
  assert.equal(await page.inputValue("#torsion"), "-90");
  assert.match(await page.getAttribute("#violations", "data-names"), /unreachable/);
  assert.match(await page.textContent("#solution-list"), /No assembly reaches this pose/);
  await page.click("#home-pose");
  assert.equal(await page.getAttribute("#violations", "data-names"), "");
  assert.deepEqual(problems, []);
  await context.close();
});

test("direct kinematics lists the four solutions of Fig. 13 and switching redraws the pose", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  await page.check('input[name="drive"][value="joints"]');
  const example = paper.direct[0];
  await setNumber(page, "theta1", (example.theta[0] * DEG).toFixed(8));
  await setNumber(page, "theta2", (example.theta[1] * DEG).toFixed(8));
  await setNumber(page, "theta3", (example.theta[2] * DEG).toFixed(8));
  const items = page.locator("#solution-list .solution");
  assert.equal(await items.count(), 4);
  assert.equal(await page.locator("#solution-list .solution.degenerate").count(), 2);
  // Continuity picks the solution nearest the previous pose: the physical one.
  const ypr = (await dataNumbers(page, "ypr")).map((x) => x / DEG);
  assert.ok(Math.abs(ypr[1] - example.solutions[0].pitch) < 1e-5);
  assert.ok(Math.abs(ypr[2] - example.solutions[0].roll) < 1e-5);
  assert.equal(await page.isVisible("#singular-banner"), false);
  const before = await shoot(page, "#vertebra-canvas", "direct-solution-1");
  const poseBefore = await page.getAttribute("#vertebra-canvas", "data-pose");
  // Pick the assembly-mode twin (roll ≈ −1.568).
  const twin = await page
    .locator("#solution-list .solution")
    .evaluateAll((labels) =>
      labels.findIndex(
        (l) => l.textContent.includes("assembly −") && !l.textContent.includes("degenerate"),
      ),
    );
  assert.ok(twin >= 0);
  await page.check(`#solution-${twin}`);
  const poseAfter = await page.getAttribute("#vertebra-canvas", "data-pose");
  assert.notEqual(poseAfter, poseBefore);
  const roll = JSON.parse(poseAfter).ypr.roll / DEG;
  assert.ok(Math.abs(roll - example.solutions[1].roll) < 1e-5);
  // The twin sits next to a serial singularity (det B ≈ 0): announced.
  assert.equal(await page.isVisible("#singular-banner"), true);
  assert.match(await page.textContent("#singular-banner"), /singularity/);
  const after = await shoot(page, "#vertebra-canvas", "direct-solution-twin");
  assert.ok(thumbDistance(before, after) > 0.5, "the drawing did not change");
  assert.deepEqual(problems, []);
  await context.close();
});

test("inverse kinematics: four working modes, switching changes the joints and the drawing", async () => {
  const { page, problems, context } = await openPage(env);
  await pause(page);
  const o = paper.inverse[0].orientation;
  await setNumber(page, "yaw", (o.yaw * DEG).toFixed(6));
  await setNumber(page, "pitch", (o.pitch * DEG).toFixed(6));
  await setNumber(page, "roll", (o.roll * DEG).toFixed(6));
  assert.equal(await page.locator("#solution-list .solution").count(), 4);
  const before = await shoot(page, "#vertebra-canvas", "inverse-mode-1");
  const both = await page
    .locator("#solution-list .solution")
    .evaluateAll((labels) => labels.findIndex((l) => l.textContent.includes("modes −−")));
  await page.check(`#solution-${both}`);
  const theta = (await dataNumbers(page, "theta")).map((x) => x / DEG);
  assert.ok(Math.abs(theta[0] - paper.inverse[0].theta1[1]) < 2e-6);
  assert.ok(Math.abs(theta[1] - paper.inverse[0].theta2[1]) < 2e-6);
  const after = await shoot(page, "#vertebra-canvas", "inverse-mode-4");
  assert.ok(thumbDistance(before, after) > 0.5);
  // The chosen working mode is followed while the orientation moves.
  await setNumber(page, "roll", "14");
  assert.equal(await page.isChecked(`#solution-${both}`), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test("Play animates at display rate inside the workspace", async () => {
  const { page, problems, context } = await openPage(env);
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "true");
  const first = await page.getAttribute("#vertebra-canvas", "data-pose");
  await page.waitForTimeout(1500);
  const fps = await page.evaluate(
    () =>
      new Promise((ok) => {
        let n = 0;
        const t0 = performance.now();
        const step = (t) => (++n < 60 ? requestAnimationFrame(step) : ok((n * 1000) / (t - t0)));
        requestAnimationFrame(step);
      }),
  );
  const stepMs = await page.getAttribute("#play", "data-step-ms");
  console.log(
    `# animation: ${fps.toFixed(1)} frames/s; JS per step ${stepMs} ms (the rest is drawing)`,
  );
  assert.notEqual(await page.getAttribute("#vertebra-canvas", "data-pose"), first);
  assert.equal(await page.getAttribute("#violations", "data-names"), "");
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- The per-frame path (issue 11 item 4): Play and a dragged slider go through the flat
// Design methods only, and what they show is still the object API's numbers. ----

/** The wasm calls made so far, by name (the facade's test hook, kinematics/wasm.js). */
const calls = (page) => page.evaluate(() => ({ ...globalThis.__vertebraCalls }));
const delta = (a, b) =>
  Object.fromEntries(
    Object.keys(b)
      .filter((k) => b[k] !== a[k])
      .map((k) => [k, b[k] - a[k]]),
  );
/** The object-returning kinematics, free and on the Design handle (the API kept for people). */
const KINEMATICS = [
  "inverseKinematics",
  "directKinematics",
  "jacobians",
  "checkPose",
  "poseGeometry",
  "kneeConeAxes",
  "yprToTiltTorsion",
  "tiltTorsionToYpr",
  "nearestInverse",
  "nearestDirect",
  "homeOrientation",
];
const OBJECT_KINEMATICS = KINEMATICS.flatMap((m) => [`Design.${m}`, `wasm.${m}`]);
const objectCalls = (d) => OBJECT_KINEMATICS.filter((k) => d[k]);

/** Opens the page with the call counter on (set before the page's scripts run). */
async function openCounted(query = "") {
  const opened = await openPage(env, { query });
  await opened.context.addInitScript(() => {
    globalThis.__vertebraCountCalls = true;
  });
  // The same address again (the first visit may have written its pose into the address bar).
  await opened.page.goto(env.url + query);
  await opened.page.waitForSelector("body[data-ready='true']", { timeout: 15000 });
  assert.ok(await calls(opened.page), "the call counter is on");
  return opened;
}

/** Everything the pose view shows, read in one task (no frame in between). */
const shown = (page) =>
  page.evaluate(() => {
    const r = document.getElementById("readouts").dataset;
    const numbers = (s) => s.split(",").map(Number);
    return {
      theta: numbers(r.theta),
      ypr: numbers(r.ypr),
      tt: numbers(r.tt),
      detA: Number(r.detA),
      detB: Number(r.detB),
      cond: numbers(r.cond),
      broken: document.getElementById("violations").dataset.names,
      pose: JSON.parse(document.getElementById("vertebra-canvas").dataset.pose),
    };
  });

/** The object API's numbers (the page's wasm binary in node) for a shown pose. */
async function expected(s, { fromTt }) {
  const ref = await reference();
  const design = ref.presetDesign("parallel-actuators");
  const limits = ref.defaultLimits();
  const rad = (x) => x * (Math.PI / 180);
  const deg = (x) => x / (Math.PI / 180);
  let ypr = s.ypr;
  if (fromTt) {
    const o = ref.tiltTorsionToYpr(design, {
      azimuth: rad(s.tt[0]),
      tilt: rad(s.tt[1]),
      torsion: rad(s.tt[2]),
    });
    ypr = [o.yaw, o.pitch, o.roll].map(deg);
  }
  const o = { yaw: rad(ypr[0]), pitch: rad(ypr[1]), roll: rad(ypr[2]) };
  const home = ref
    .inverseKinematics(design, limits, o)
    .find((x) => x.workingMode[0] === 1 && x.workingMode[1] === 1);
  const theta = [deg(home.theta[0]), deg(home.theta[1]), ypr[0]];
  const t = theta.map(rad);
  const j = ref.jacobians(design, limits, o, t);
  const tt = ref.yprToTiltTorsion(design, o);
  return {
    theta,
    ypr,
    tt: fromTt ? s.tt : [tt.azimuth, tt.tilt, tt.torsion].map(deg),
    detA: j.detA,
    detB: j.detB,
    cond: [j.condA, j.condB, j.condJInv].map((x) => x ?? Number.POSITIVE_INFINITY),
    broken: ref.checkPose(design, limits, o, t).violations.join(","),
  };
}

/** The object API's numbers for a pose shown by the joints drive (one of its direct solutions). */
async function expectedJoints(s) {
  const ref = await reference();
  const design = ref.presetDesign("parallel-actuators");
  const limits = ref.defaultLimits();
  const rad = (x) => x * (Math.PI / 180);
  const deg = (x) => x / (Math.PI / 180);
  const t = s.theta.map(rad);
  const solutions = ref
    .directKinematics(design, limits, t)
    .map((x) => [x.orientation.yaw, x.orientation.pitch, x.orientation.roll].map(deg));
  const ypr = solutions.find((y) => y.every((v, k) => v === s.ypr[k]));
  assert.ok(ypr, `${s.ypr} is none of the direct solutions ${JSON.stringify(solutions)}`);
  const o = { yaw: rad(ypr[0]), pitch: rad(ypr[1]), roll: rad(ypr[2]) };
  const j = ref.jacobians(design, limits, o, t);
  const tt = ref.yprToTiltTorsion(design, o);
  return {
    ypr,
    tt: [tt.azimuth, tt.tilt, tt.torsion].map(deg),
    detA: j.detA,
    detB: j.detB,
    cond: [j.condA, j.condB, j.condJInv].map((x) => x ?? Number.POSITIVE_INFINITY),
    broken: ref.checkPose(design, limits, o, t).violations.join(","),
  };
}

test("Play makes no object-API kinematics call per frame, and shows the object API's numbers", async () => {
  const { page, problems, context } = await openCounted();
  assert.equal(await page.getAttribute("#play", "aria-pressed"), "true");
  await page.waitForTimeout(500);
  const before = await calls(page);
  const frames = await page.evaluate(
    () =>
      new Promise((ok) => {
        let n = 0;
        const step = () => (++n < 40 ? requestAnimationFrame(step) : ok(n));
        requestAnimationFrame(step);
      }),
  );
  const d = delta(before, await calls(page));
  console.log(`# Play, ${frames} frames: wasm calls ${JSON.stringify(d)}`);
  assert.deepEqual(objectCalls(d), [], JSON.stringify(d));
  // Each frame: the tilt-and-torsion path point, the inverse kinematics, one check, one
  // geometry and one readouts call, all flat.
  for (const m of [
    "tiltTorsionToYprInto",
    "inverseKinematicsInto",
    "checkPoseFlat",
    "poseGeometryInto",
    "poseReadoutsInto",
  ]) {
    assert.ok(d[`Design.${m}`] >= frames / 2, `${m}: ${d[`Design.${m}`]} in ${frames} frames`);
  }
  // What five frames of the animation show is what the object API computes for them.
  for (let k = 0; k < 5; k++) {
    const s = await shown(page);
    const want = await expected(s, { fromTt: true });
    for (const key of Object.keys(want)) assert.deepEqual(s[key], want[key], `frame ${k}: ${key}`);
    assert.deepEqual(s.pose.theta, want.theta);
    await page.waitForTimeout(120);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test("dragging a pose slider makes no object-API kinematics call per input", async () => {
  const { page, problems, context } = await openCounted();
  await pause(page);
  for (const [drive, slider, fromTt] of [
    ["ypr", "pitch", false],
    ["tt", "tilt", true],
    ["joints", "theta1", false],
  ]) {
    await page.check(`input[name="drive"][value="${drive}"]`);
    const inputs = await page.evaluate((id) => {
      const range = document.getElementById(`${id}-range`);
      let n = 0;
      range.addEventListener("input", () => n++);
      globalThis.__inputs = () => n;
      return n;
    }, slider);
    const box = await page.locator(`#${slider}-range`).boundingBox();
    const y = box.y + box.height / 2;
    const before = await calls(page);
    await page.mouse.move(box.x + box.width * 0.5, y);
    await page.mouse.down();
    for (let i = 1; i <= 12; i++) await page.mouse.move(box.x + box.width * (0.5 + i / 60), y);
    await page.mouse.up();
    const n = (await page.evaluate(() => globalThis.__inputs())) - inputs;
    const d = delta(before, await calls(page));
    console.log(`# ${drive} drive, ${n} slider inputs: wasm calls ${JSON.stringify(d)}`);
    assert.ok(n >= 6, `only ${n} input events`);
    // No object call at all: the joints drive picks its direct solution with the flat
    // nearestDirectFlat, once per input.
    assert.deepEqual(objectCalls(d), [], JSON.stringify(d));
    const solver = drive === "joints" ? "directKinematicsInto" : "inverseKinematicsInto";
    assert.ok(d[`Design.${solver}`] >= n, JSON.stringify(d));
    if (drive === "joints") assert.ok(d["Design.nearestDirectFlat"] >= n, JSON.stringify(d));
    const s = await shown(page);
    const want = await (drive === "joints" ? expectedJoints(s) : expected(s, { fromTt }));
    for (const key of Object.keys(want)) assert.deepEqual(s[key], want[key], `${drive}: ${key}`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test("dragging a limits slider: the pose follows through the flat path", async () => {
  const { page, problems, context } = await openCounted("?play=0&tab=design");
  const s = page
    .locator(".lil-gui .lil-controller", {
      has: page.locator(".lil-name", { hasText: "cone half-angle" }),
    })
    .locator(".lil-slider");
  await s.scrollIntoViewIfNeeded();
  const box = await s.boundingBox();
  const y = box.y + box.height / 2;
  const before = await calls(page);
  await page.mouse.move(box.x + box.width * 0.6, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + box.width * (0.6 - i / 50), y);
  await page.mouse.up();
  const d = delta(before, await calls(page));
  console.log(`# cone half-angle dragged (10 moves): wasm calls ${JSON.stringify(d)}`);
  // Each input validates the limits once (the object API: that is the check of the input),
  // then the pose is redrawn on the flat path.
  const inputs = d["Design.validateLimits"];
  assert.ok(inputs >= 5, JSON.stringify(d));
  assert.deepEqual(objectCalls(d), [], JSON.stringify(d));
  assert.ok(d["Design.inverseKinematicsInto"] >= inputs, JSON.stringify(d));
  assert.ok(d["Design.poseReadoutsInto"] >= inputs, JSON.stringify(d));
  for (const k of ["wasm.defaultLimits", "wasm.paperPrototypeLimits", "wasm.limitsToArray"])
    assert.equal(d[k] ?? 0, 0, `${k}: ${JSON.stringify(d)}`);
  // The readouts are the object API's at the new limits (the cone half-angle shown in the panel).
  const ref = await reference();
  const coneDeg = Number(
    await page
      .locator(".lil-gui .lil-controller", {
        has: page.locator(".lil-name", { hasText: "cone half-angle" }),
      })
      .locator("input")
      .first()
      .inputValue(),
  );
  const shownPose = await shown(page);
  const design = ref.presetDesign("parallel-actuators");
  const limits = { ...ref.defaultLimits(), coneLimit: coneDeg * (Math.PI / 180) };
  const rad = (x) => x * (Math.PI / 180);
  const o = {
    yaw: rad(shownPose.ypr[0]),
    pitch: rad(shownPose.ypr[1]),
    roll: rad(shownPose.ypr[2]),
  };
  const broken = ref.checkPose(design, limits, o, shownPose.theta.map(rad)).violations.join(",");
  assert.equal(shownPose.broken, broken);
  assert.deepEqual(problems, []);
  await context.close();
});
