// The Swim tab (issue 6): the eel animates (two screenshots differ), the report is in words,
// a huge tail amplitude makes vertebrae red and the report infeasible, the animation stops in
// other tabs, no console error. Also measures the per-frame cost of swimFrame from JS.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { openPage, setNumber, setup, shoot, thumbDistance } from "./harness.mjs";
import { reference } from "./reference.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const frames = (page) => page.getAttribute("#swim-canvas", "data-frames").then(Number);

test("the eel swims, its report reads, a huge amplitude turns vertebrae red", async () => {
  const { page, problems, context } = await openPage(env);
  assert.equal(await page.isVisible("#pane-swim"), false);
  await page.click("#tab-swim");
  await page.waitForSelector("#swim-report[data-feasible]", { timeout: 10000 });
  await page.waitForFunction(
    () => Number(document.querySelector("#swim-canvas").dataset.frames) > 10,
  );

  // It animates: the picture changes between two instants. (Shots are ~1 s apart on a slow
  // machine and the gait is 1 Hz, so two shots may catch the same phase: try a few instants.)
  const a = await shoot(page, "#swim-canvas", "swim-a");
  const t0 = Number(await page.getAttribute("#swim-canvas", "data-t"));
  assert.ok(a.std > 8, "the eel view is blank");
  let moved = 0;
  for (let k = 0; k < 6 && moved <= 0.05; k++) {
    await page.waitForTimeout(150 + 70 * k);
    moved = Math.max(moved, thumbDistance(a, await shoot(page, "#swim-canvas", "swim-b")));
  }
  assert.ok(moved > 0.05, `the eel does not move (${moved})`);
  assert.ok(Number(await page.getAttribute("#swim-canvas", "data-t")) > t0, "time stands still");

  // The default gait (20° tail) is feasible on the paper's design; the report says so in words.
  const text = await page.textContent("#swim-report");
  assert.match(text, /Feasible: all 10 vertebrae stay inside/);
  assert.match(text, /Largest feasible tail amplitude for this gait: \d+\.\d\d°/);
  assert.match(text, /paper's (per-vertebra )?envelope \(±30° yaw, ±15° pitch, ±4° roll\)/);
  assert.equal(await page.getAttribute("#swim-report", "data-feasible"), "true");
  const max = Number(await page.getAttribute("#swim-report", "data-max-tail-amplitude"));
  assert.ok(max > 20 && max < 60, `max tail amplitude ${max}`);
  await shoot(page, "#pane-swim", "swim-pane");

  // The joint plot has its three series and the section its dot.
  assert.equal(await page.locator("#swim-joints path[data-joint]").count(), 3);
  assert.ok(await page.isVisible("#swim-section-dot"));

  // 55° at the tail: infeasible, the tail vertebrae are red some of the time.
  await setNumber(page, "swim-tailAmplitudeDeg", 55);
  await page.waitForSelector("#swim-report[data-feasible='false']", { timeout: 5000 });
  const bad = await page.textContent("#swim-report");
  assert.match(bad, /Not feasible: \d+ of 10 vertebrae leave their workspace/);
  assert.match(bad, /the current 55\.0° is too much/);
  const leaving = (await page.getAttribute("#swim-report", "data-leaving")).split(",").map(Number);
  assert.ok(leaving.includes(10), `leaving: ${leaving}`);
  await page.selectOption("#swim-vertebra", "9");
  await page.waitForFunction(
    () => Number(document.querySelector("#swim-canvas").dataset.invalid) > 0,
    null,
    {
      timeout: 5000,
    },
  );
  assert.ok((await page.locator("#swim-joints rect[data-invalid]").count()) > 0);
  await shoot(page, "#swim-canvas", "swim-red");
  await shoot(page, "#pane-swim", "swim-pane-red");

  // Measurement: swimFrame from JS and the whole frame update, running means.
  const us = Number(await page.getAttribute("#swim-canvas", "data-swim-frame-us"));
  const ms = Number(await page.getAttribute("#swim-canvas", "data-frame-ms"));
  console.log(
    `swimFrame ${us.toFixed(1)} µs per call from JS; frame update (swimFrame + three.js + plots) ${ms.toFixed(2)} ms`,
  );
  assert.ok(us > 0 && ms > 0);

  // Another tab: the animation stops (no frames while hidden).
  await page.click("#tab-polar");
  await page.waitForTimeout(100);
  const stopped = await frames(page);
  await page.waitForTimeout(500);
  assert.equal(await frames(page), stopped, "the eel animates in another tab");
  // Back: it resumes.
  await page.click("#tab-swim");
  await page.waitForFunction(
    (n) => Number(document.querySelector("#swim-canvas").dataset.frames) > n + 5,
    stopped,
  );

  assert.deepEqual(problems, []);
  await context.close();
});

test("a gait set before the tab is first opened (a shared link) is used, without errors", async () => {
  const { page, problems, context } = await openPage(env);
  await page.evaluate(() => {
    const box = document.getElementById("swim-tailAmplitudeDeg");
    box.value = "45";
    box.dispatchEvent(new Event("change"));
  });
  await page.waitForSelector("#swim-report[data-feasible='false']", {
    state: "attached",
    timeout: 5000,
  });
  assert.equal(await page.isVisible("#swim-canvas"), false);
  await page.click("#tab-swim");
  await page.waitForFunction(
    () => Number(document.querySelector("#swim-canvas").dataset.frames) > 3,
  );
  assert.match(await page.textContent("#swim-report"), /the current 45\.0° is too much/);
  assert.deepEqual(problems, []);
  await context.close();
});

// ---- The per-frame path (issue 11 item 4): the eel's frames come from Eel.frameInto, never
// from the object-returning Eel.frame / swimFrame, and what is drawn is their numbers. ----

test("the swimming eel makes no object-API frame call, and draws the object API's frames", async () => {
  const { page, problems, context } = await openPage(env);
  await context.addInitScript(() => {
    globalThis.__vertebraCountCalls = true;
  });
  await page.goto(env.url);
  await page.waitForSelector("body[data-ready='true']", { timeout: 15000 });
  await page.click("#tab-swim");
  await page.waitForFunction(
    () => Number(document.querySelector("#swim-canvas").dataset.frames) > 10,
  );
  const ref = await reference();
  const DEG = Math.PI / 180;
  const deg = (x) => x / DEG;
  // The page's gait: the default one through the sliders' degrees (gaitToUi / gaitFromUi).
  const gait0 = ref.defaultGait();
  const pageGait = (tailDeg) => ({
    ...gait0,
    tailAmplitude: (tailDeg ?? deg(gait0.tailAmplitude)) * DEG,
    divePitch: deg(gait0.divePitch) * DEG,
  });
  for (const tail of [null, 55]) {
    if (tail !== null) {
      await setNumber(page, "swim-tailAmplitudeDeg", tail);
      await page.waitForSelector("#swim-report[data-feasible='false']", { timeout: 5000 });
    }
    // The calls and the frame count read together (no frame in between).
    const counts = () =>
      page.evaluate(() => ({
        calls: { ...globalThis.__vertebraCalls },
        frames: Number(document.getElementById("swim-canvas").dataset.frames),
      }));
    const { calls: before, frames: f0 } = await counts();
    await page.waitForTimeout(800);
    const { calls: after, frames: f1 } = await counts();
    const n = f1 - f0;
    const d = Object.fromEntries(
      Object.keys(after)
        .filter((k) => after[k] !== before[k])
        .map((k) => [k, after[k] - before[k]]),
    );
    console.log(`# swim (tail ${tail ?? "default"}), ${n} frames: wasm calls ${JSON.stringify(d)}`);
    assert.ok(n >= 5, `${n} frames`);
    assert.equal(d["Eel.frame"] ?? 0, 0, JSON.stringify(d));
    assert.equal(d["wasm.swimFrame"] ?? 0, 0, JSON.stringify(d));
    for (const k of ["Design.inverseKinematics", "Design.poseGeometry", "wasm.inverseKinematics"])
      assert.equal(d[k] ?? 0, 0, `${k}: ${JSON.stringify(d)}`);
    assert.ok(d["Eel.frameInto"] >= n, JSON.stringify(d));
    // Drawn frames against the object API at their exact times: every vertebra's validity (red
    // or not) and the chosen vertebra's tilt on its cross-section; at 55° until one frame has a
    // red vertebra (the tail leaves its workspace part of the cycle).
    const eel = new ref.Eel(
      ref.presetDesign("parallel-actuators"),
      ref.defaultLimits(),
      pageGait(tail),
      ref.defaultBody(),
    );
    let red = 0;
    for (let k = 0; k < 3 || (tail !== null && red === 0 && k < 40); k++) {
      const s = await page.evaluate(() => ({
        time: Number(document.getElementById("swim-canvas").dataset.time),
        valid: document.getElementById("swim-canvas").dataset.valid,
        tilt: document.getElementById("swim-section").dataset.tilt,
        chosen: Number(document.getElementById("swim-vertebra").value),
      }));
      const f = eel.frame(s.time);
      assert.equal(s.valid, Array.from(f.valid).join(""), `t = ${s.time}`);
      assert.equal(s.tilt, deg(f.tiltTorsion[3 * s.chosen + 1]).toFixed(3), `t = ${s.time}`);
      if (s.valid.includes("0")) red++;
      await page.waitForTimeout(150);
    }
    if (tail !== null) assert.ok(red > 0, "no red vertebra drawn at 55°");
    eel.free();
  }
  assert.deepEqual(problems, []);
  await context.close();
});
