// The page on every screen (issue 10): a phone with touch, a tablet, a laptop, a projector and
// a 640 × 520 iframe. No horizontal overflow on any tab, text and targets large enough, touch
// scrolls the page over the 3D view, the cross-section above the fold, the embed fits.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { screenshots, setup } from "./harness.mjs";
import { serve } from "./server.mjs";
import { FIXTURES } from "./share-helpers.mjs";

export const VIEWPORTS = {
  phone: {
    viewport: { width: 390, height: 844 },
    isMobile: true,
    hasTouch: true,
    deviceScaleFactor: 2,
  },
  tablet: { viewport: { width: 820, height: 1180 } },
  laptop: { viewport: { width: 1366, height: 768 } },
  projector: { viewport: { width: 1920, height: 1080 } },
};
const TABS = ["polar", "workspace", "joints", "design", "swim", "compare"];
const numbers = (s) => s.split(",").map(Number);

let env;
let course;
before(async () => {
  env = await setup();
  course = await serve(FIXTURES);
});
after(async () => {
  await course?.close();
  await env?.close();
});

/** A context with the viewport's options; every console error or page error is recorded. */
export async function openAt(name, query = "?play=0") {
  const context = await env.browser.newContext({ ...VIEWPORTS[name], acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  await page.goto(env.url + query);
  await page.waitForSelector("body[data-ready='true']", { timeout: 30000 });
  return { page, context, problems };
}

const workspaceDone = (page) =>
  page.waitForSelector("body[data-workspace='done']", { timeout: 90000 });

/** Layout facts of the visible page: overflow, small text, small targets. */
function measure(page, { coarse }) {
  return page.evaluate((coarse) => {
    const visible = (e) => {
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) return false;
      const s = getComputedStyle(e);
      return s.visibility !== "hidden" && s.display !== "none";
    };
    const name = (e) => e.id || e.getAttribute("aria-label") || e.textContent.trim().slice(0, 30);
    // Text: every visible element with its own text, HTML at its computed size, SVG text at
    // its size on screen (font-size × the SVG's scale).
    const small = [];
    for (const e of document.querySelectorAll("body *")) {
      if (!visible(e)) continue;
      const own = [...e.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
      if (!own) continue;
      let px = Number.parseFloat(getComputedStyle(e).fontSize);
      if (e instanceof SVGElement) {
        const m = e.getScreenCTM();
        px = Number.parseFloat(e.getAttribute("font-size") ?? px) * Math.hypot(m.a, m.b);
      }
      // Sub- and superscripts (Aᵢ in running text) are smaller by design.
      if (e.closest("sub, sup")) continue;
      if (px < 11.5) small.push(`${name(e)}: ${px.toFixed(1)} px`);
    }
    // Targets: everything ≥ 24 × 24; on touch, the primary controls ≥ 44 × 44.
    const tiny = [];
    const controls = "button, select, input, [role='tab'], summary";
    for (const e of document.querySelectorAll(controls)) {
      if (!visible(e) || e.closest(".lil-gui")) continue;
      const r = e.getBoundingClientRect();
      if (r.width < 23.5 || r.height < 23.5)
        tiny.push(`${name(e)}: ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
    }
    const primary = [
      "#play",
      ".tabs [role='tab']",
      ".drive-mode label",
      ".solutions .solution",
      "input[type='range']",
      "#figure-menu",
      // A check box's or a radio button's label is its target.
      "label:has(> input[type='checkbox'])",
      "label:has(> input[type='radio'])",
    ];
    const smallPrimary = [];
    if (coarse) {
      for (const e of document.querySelectorAll(primary.join(","))) {
        if (!visible(e)) continue;
        const r = e.getBoundingClientRect();
        // A range's thumb is its height (44 px) by 44 px (layout.css).
        const w = e.matches("input[type='range']") ? 44 : r.width;
        if (w < 43.5 || r.height < 43.5)
          smallPrimary.push(`${name(e)}: ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
      }
    }
    const d = document.documentElement;
    return {
      scrollWidth: d.scrollWidth,
      small,
      tiny,
      smallPrimary,
      coarse: matchMedia("(pointer: coarse)").matches,
    };
  }, coarse);
}

for (const name of Object.keys(VIEWPORTS)) {
  test(`${name}: every tab fits the screen width, text ≥ 12 px, targets large enough`, async () => {
    const { page, context, problems } = await openAt(name);
    const width = VIEWPORTS[name].viewport.width;
    const touch = Boolean(VIEWPORTS[name].hasTouch);
    await workspaceDone(page);
    for (const tab of TABS) {
      await page.click(`#tab-${tab}`);
      await page.waitForTimeout(250);
      const m = await measure(page, { coarse: touch });
      assert.equal(m.coarse, touch);
      // Against the device width (innerWidth grows with an overflowing page on mobile).
      assert.ok(m.scrollWidth <= width, `${tab}: the page is ${m.scrollWidth} px wide on ${width}`);
      assert.deepEqual(m.small, [], `${tab}: text under 12 px`);
      assert.deepEqual(m.tiny, [], `${tab}: targets under 24 × 24`);
      assert.deepEqual(m.smallPrimary, [], `${tab}: touch targets under 44 × 44`);
    }
    // The 3D views carry axis names and numbers a reader (and this test) can read.
    for (const [tab, names] of [
      ["workspace", ["tilt·cos φ (°)", "tilt·sin φ (°)", "torsion ψ (°)"]],
      ["joints", ["θ₁ − home (°)", "θ₂ − home (°)", "θ₃ − home (°)"]],
    ]) {
      await page.click(`#tab-${tab}`);
      await page.waitForTimeout(300);
      const labels = await page.$$eval("#space-box .axis-label.name", (ls) =>
        ls.map((l) => l.textContent),
      );
      assert.deepEqual(labels, names);
      const axes = JSON.parse(await page.getAttribute("#space-canvas", "data-axes"));
      for (const a of axes) assert.ok(a.ticks.includes(0) && a.ticks.length >= 3, a.name);
      const ticks = await page.$$eval("#space-box .axis-label.tick", (ls) => ls.length);
      assert.ok(ticks >= 9, `only ${ticks} tick numbers`);
      // The standard views.
      for (const v of ["top", "front", "side", "iso"]) {
        await page.click(`[data-space-view='${v}']`);
        assert.equal(await page.getAttribute("#space-canvas", "data-view"), v);
      }
    }
    // The screenshots a student would see (copied to docs/, quantised): the page as it opens and, on
    // the phone, the cross-section further down.
    await page.click("#tab-polar");
    if (name === "phone") {
      await page.locator("#polar-svg").scrollIntoViewIfNeeded();
      await page.waitForTimeout(400);
      await page.screenshot({ path: join(screenshots, "screen-phone-section.png"), scale: "css" });
    }
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(400);
    await page.screenshot({ path: join(screenshots, `screen-${name}.png`), scale: "css" });
    assert.deepEqual(problems, []);
    await context.close();
  });
}

test("laptop 1366 × 768: the mechanism and the cross-section are both above the fold", async () => {
  const { page, context, problems } = await openAt("laptop");
  const rect = (sel) =>
    page.$eval(sel, (e) => {
      const r = e.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, w: r.width };
    });
  const polar = await rect("#polar-svg");
  const view = await rect("#vertebra-canvas");
  assert.ok(polar.top >= 0 && polar.bottom <= 768, `cross-section at ${JSON.stringify(polar)}`);
  assert.ok(view.top >= 0 && view.bottom <= 768, `mechanism at ${JSON.stringify(view)}`);
  assert.ok(polar.w > 420, `the plot is ${polar.w} px wide`);
  // At 1920 × 1080 the plot uses the space (more than the old 640 px).
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.waitForTimeout(400);
  const big = await rect("#polar-svg");
  assert.ok(big.w > 680 && big.bottom <= 1080, `projector plot ${JSON.stringify(big)}`);
  assert.deepEqual(problems, []);
  await context.close();
});

test("phone: one finger scrolls the page over the 3D view, two fingers pinch-zoom, a tap names a part", async () => {
  const { page, context, problems } = await openAt("phone");
  const cdp = await context.newCDPSession(page);
  const box = await page.locator("#vertebra-canvas").boundingBox();
  const camera = await page.getAttribute("#vertebra-canvas", "data-camera");
  const y0 = await page.evaluate(() => window.scrollY);
  // One finger drags up 300 px over the canvas (real touch events through the input pipeline).
  const x = Math.round(box.x + box.width / 2);
  const y = Math.round(Math.min(box.y + box.height * 0.7, 800));
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: [{ x, y }] });
  for (let k = 1; k <= 12; k++) {
    await cdp.send("Input.dispatchTouchEvent", {
      type: "touchMove",
      touchPoints: [{ x, y: y - 25 * k }],
    });
    await page.waitForTimeout(16);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await page.waitForFunction((y) => window.scrollY > y + 100, y0, { timeout: 5000 });
  // The swipe scrolled, it did not orbit.
  assert.equal(await page.getAttribute("#vertebra-canvas", "data-camera"), camera);
  await page.evaluate(() => window.scrollTo(0, 0));
  // Two fingers pinching apart zoom the view (the camera comes closer to its target).
  const p = await page.locator("#vertebra-canvas").boundingBox();
  const [cx, cy] = [Math.round(p.x + p.width / 2), Math.round(p.y + p.height / 2)];
  const fingers = (d) => [
    { x: cx - d, y: cy, id: 0 },
    { x: cx + d, y: cy, id: 1 },
  ];
  const distance = async () => {
    const c = numbers(await page.getAttribute("#vertebra-canvas", "data-camera"));
    return Math.hypot(c[0] - c[3], c[1] - c[4], c[2] - c[5]);
  };
  await page.click("#reset-view");
  const far = await distance();
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: fingers(30) });
  for (let k = 1; k <= 10; k++) {
    await cdp.send("Input.dispatchTouchEvent", {
      type: "touchMove",
      touchPoints: fingers(30 + 8 * k),
    });
    await page.waitForTimeout(16);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  const near = await distance();
  assert.ok(near < 0.9 * far, `pinch: camera distance ${far} → ${near}`);
  await page.click("#reset-view");
  // A tap on the wrist centre names it.
  const b = await page.locator("#vertebra-canvas").boundingBox();
  const hit = await page.evaluate(() => {
    const c = document.getElementById("vertebra-canvas");
    const r = c.getBoundingClientRect();
    return { w: r.width, h: r.height };
  });
  let named = "";
  for (const [fx, fy] of [
    [0.5, 0.45],
    [0.5, 0.55],
    [0.5, 0.65],
    [0.45, 0.5],
  ]) {
    await page.touchscreen.tap(b.x + hit.w * fx, b.y + hit.h * fy);
    await page.waitForTimeout(100);
    named = (await page.getAttribute("#hover-label", "data-part")) ?? "";
    if (named && (await page.isVisible("#hover-label"))) break;
  }
  assert.ok(named.length > 3, "a tap named no part");
  assert.deepEqual(problems, []);
  await context.close();
});

test("a 640 × 520 iframe: embed=1 fits with no inner scroll; single views keep their controls", async () => {
  const context = await env.browser.newContext({ viewport: { width: 1400, height: 1700 } });
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  page.on("pageerror", (e) => problems.push(e.message));
  await page.goto(`${course.url}embed640.html?page=${encodeURIComponent(env.url)}`);
  const frame = async (id) => {
    const f = await (await page.$(`#${id}`)).contentFrame();
    await f.waitForSelector("body[data-ready='true']", { timeout: 30000 });
    return f;
  };
  const fits = (f) =>
    f.evaluate(() => {
      const d = document.documentElement;
      return {
        sh: d.scrollHeight,
        ch: d.clientHeight,
        sw: d.scrollWidth,
        cw: d.clientWidth,
        bodySh: document.body.scrollHeight,
      };
    });
  const whole = await frame("whole");
  await whole.waitForSelector("body[data-workspace='done']", { timeout: 90000 });
  let m = await fits(whole);
  assert.ok(
    m.sh <= m.ch && m.sw <= m.cw && m.bodySh <= m.ch,
    `embed=1 scrolls: ${JSON.stringify(m)}`,
  );
  // The mechanism and the cross-section side by side, both visible in the frame.
  for (const sel of ["#vertebra-canvas", "#polar-svg"]) {
    const r = await whole.$eval(sel, (e) => e.getBoundingClientRect().toJSON());
    assert.ok(r.width > 150 && r.height > 150 && r.bottom <= 520 && r.right <= 640, sel);
  }
  // Plot labels ≥ 11 px at this size.
  const labelPx = await whole.$$eval("#polar-svg text", (ts) =>
    Math.min(
      ...ts
        .filter((t) => t.textContent.trim())
        .map((t) => {
          const c = t.getScreenCTM();
          return Number(t.getAttribute("font-size")) * Math.hypot(c.a, c.b);
        }),
    ),
  );
  assert.ok(labelPx >= 11, `plot labels of ${labelPx.toFixed(1)} px`);
  // The pose strip opens over the views and still nothing scrolls.
  assert.equal(await whole.isVisible("#yaw"), false);
  await whole.click("#pose-strip");
  assert.equal(await whole.isVisible("#yaw"), true);
  m = await fits(whole);
  assert.ok(m.sh <= m.ch, `the pose strip made the frame scroll: ${JSON.stringify(m)}`);
  assert.equal(await whole.isVisible("#full-screen"), false); // the frame does not allow it
  await page.locator("#whole").screenshot({ path: join(screenshots, "screen-embed-640x520.png") });
  // Single views: no inner scroll, and Play, Reset and the pose strip.
  for (const id of ["polar", "vertebra"]) {
    const f = await frame(id);
    m = await fits(f);
    assert.ok(m.sh <= m.ch && m.sw <= m.cw, `view=${id} scrolls: ${JSON.stringify(m)}`);
    for (const sel of ["#play", "#home-pose", "#pose-strip"])
      assert.ok(await f.isVisible(sel), `view=${id} has no ${sel}`);
    if (id === "vertebra") assert.ok(await f.isVisible("#reset-view"));
    await f.click("#pose-strip");
    await f.fill("#yaw", "50");
    await f.press("#yaw", "Enter");
    assert.equal((await f.getAttribute("#readouts", "data-ypr")).split(",")[0], "50");
  }
  assert.deepEqual(problems, []);
  await context.close();
});

test("phone with 4× CPU throttling: time to interactive (reported, not asserted)", async (t) => {
  const context = await env.browser.newContext(VIEWPORTS.phone);
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: 4 });
  const runs = [];
  for (let k = 0; k < 3; k++) {
    await page.goto(`${env.url}?play=0`, { waitUntil: "commit" });
    await page.waitForSelector("body[data-ready='true']", { timeout: 60000 });
    runs.push(Number(await page.getAttribute("body", "data-ready-ms")));
  }
  await cdp.send("Emulation.setCPUThrottlingRate", { rate: 1 });
  t.diagnostic(`time to interactive, phone, 4× CPU: ${runs.join(", ")} ms`);
  console.log(`[tti] phone 390×844, 4× CPU throttling: ${runs.join(", ")} ms`);
  assert.ok(runs.every((ms) => ms > 0));
  await context.close();
});
