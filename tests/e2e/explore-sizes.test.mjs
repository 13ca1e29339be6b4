// The design pane while a slider is dragged (issue 14 item 1), at every size: the 3D view and
// the live cross-section side by side above the sliders, the dragged slider below them, nothing
// scrolling sideways; a screenshot of each (tests/e2e/screenshots/explore-design-drag-*.png).
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { screenshots, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

/** A lil-gui slider by its label. */
const slider = (page, label) =>
  page
    .locator(".lil-gui .lil-controller", { has: page.locator(".lil-name", { hasText: label }) })
    .locator(".lil-slider");

/**
 * Where each shown axis name of the 3D view lies, in CSS px inside its canvas's edges (negative:
 * cut off), after the view has drawn its current surface.
 */
async function axisNames(frame) {
  return frame.evaluate(async () => {
    // The views take turns drawing (render-loop.js): a few frames for both to be current.
    for (let k = 0; k < 4; k++) await new Promise((r) => requestAnimationFrame(r));
    const c = document.getElementById("space-canvas").getBoundingClientRect();
    return [...document.querySelectorAll(".axis-labels .axis-label.name")]
      .filter((e) => e.isConnected && getComputedStyle(e).display !== "none")
      .map((e) => {
        const r = e.getBoundingClientRect();
        const f = (v) => Math.round(v * 10) / 10;
        return {
          text: e.textContent,
          left: f(r.left - c.left),
          right: f(c.right - r.right),
          top: f(r.top - c.top),
          bottom: f(c.bottom - r.bottom),
        };
      });
  });
}

/** Every shown axis name lies inside the canvas (none cut at its edge), at least two shown. */
function assertNamesInside(names, where) {
  const msg = `${where}: ${JSON.stringify(names)}`;
  assert.ok(names.length >= 2, msg);
  for (const n of names)
    assert.ok(Math.min(n.left, n.right, n.top, n.bottom) >= -0.5, `${n.text} cut off: ${msg}`);
}

test("the design panel while a slider is dragged at every size: 390×844 touch, 1366×768, 1920×1080, a 640×520 iframe", async () => {
  const sizes = {
    phone: { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true },
    laptop: { viewport: { width: 1366, height: 768 } },
    projector: { viewport: { width: 1920, height: 1080 } },
    iframe: { viewport: { width: 700, height: 560 } },
  };
  for (const [name, options] of Object.entries(sizes)) {
    const context = await env.browser.newContext(options);
    const page = await context.newPage();
    const problems = [];
    page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
    page.on("pageerror", (e) => problems.push(e.message));
    let frame = page;
    if (name === "iframe") {
      await page.setContent(
        `<iframe id="f" src="${env.url}?embed=1&tab=design&play=0" width="640" height="520"></iframe>`,
      );
      frame = await (await page.$("#f")).contentFrame();
    } else await page.goto(`${env.url}?play=0&tab=design`);
    await frame.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
    const s = slider(frame, "cone half-angle");
    await s.scrollIntoViewIfNeeded();
    // Below the sticky live views, not under them.
    await frame.evaluate(() => {
      const row = [...document.querySelectorAll(".lil-controller")].find((c) =>
        c.textContent.includes("cone half-angle"),
      );
      const slot = document.getElementById("design-live").getBoundingClientRect();
      const r = row.getBoundingClientRect();
      if (r.top >= slot.bottom) return;
      // The pane scrolls in embed mode (its own scroll box), the page elsewhere.
      const pane = row.closest(".pane");
      const scroller = getComputedStyle(pane).overflowY === "auto" ? pane : window;
      scroller.scrollBy(0, r.top - slot.bottom - 8);
    });
    const box = await s.boundingBox();
    const y = box.y + box.height / 2;
    const revision = () => frame.getAttribute("#design-polar-svg", "data-revision");
    const r0 = await revision();
    await page.mouse.move(box.x + box.width * 0.45, y);
    await page.mouse.down();
    for (let k = 1; k <= 6; k++) {
      await page.mouse.move(box.x + box.width * (0.45 - 0.02 * k), y);
      await page.waitForTimeout(30);
    }
    // Mid-drag: the cross-section has followed, the views and the slider are all in sight.
    await frame.waitForFunction((r0) => {
      return document.getElementById("design-polar-svg").dataset.revision !== r0;
    }, r0);
    const rects = await frame.evaluate(() => {
      const rect = (e) => {
        const r = e.getBoundingClientRect();
        return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, height: r.height };
      };
      const row = [...document.querySelectorAll(".lil-controller")].find((c) =>
        c.textContent.includes("cone half-angle"),
      );
      return {
        canvas: rect(document.getElementById("space-canvas")),
        section: rect(document.getElementById("design-polar-svg")),
        title: rect(document.getElementById("design-polar-title")),
        slot: rect(document.getElementById("design-live")),
        slider: rect(row.querySelector(".lil-slider")),
        width: document.documentElement.scrollWidth,
        client: document.documentElement.clientWidth,
        height: innerHeight,
      };
    });
    await page.screenshot({ path: join(screenshots, `explore-design-drag-${name}.png`) });
    await page.mouse.up();
    const msg = `${name}: ${JSON.stringify(rects)}`;
    assert.ok(rects.width <= rects.client, msg);
    for (const key of ["canvas", "section", "slider"]) {
      const r = rects[key];
      assert.ok(r.top >= 0 && r.bottom <= rects.height && r.height > 0, `${key} in view: ${msg}`);
    }
    assert.ok(rects.canvas.height >= 150 && rects.section.height >= 150, msg);
    // The cross-section's title is inside its drawing, not cut off at the right.
    assert.ok(rects.title.right <= rects.section.right + 0.5, `title inside: ${msg}`);
    assert.ok(rects.title.left >= rects.section.left - 0.5, `title inside: ${msg}`);
    // The views side by side, the slider below them (not hidden under the sticky slot).
    assert.ok(rects.canvas.right <= rects.section.left + 1, msg);
    assert.ok(rects.slider.top >= rects.slot.bottom - 1, msg);
    await frame.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
    // The 3D view's axis names are inside its canvas: the workspace and the joint space in the
    // design pane, and the workspace in its own tab.
    assertNamesInside(await axisNames(frame), `${name}, design pane, workspace`);
    await frame.click("[data-live-surface='joints']");
    await frame.waitForFunction(
      () => JSON.parse(document.getElementById("space-canvas").dataset.mesh).surface === "joints",
    );
    assertNamesInside(await axisNames(frame), `${name}, design pane, joint space`);
    await page.screenshot({ path: join(screenshots, `explore-design-joints-${name}.png`) });
    await frame.click("[data-live-surface='workspace']");
    await frame.click("#tab-workspace");
    assertNamesInside(await axisNames(frame), `${name}, 3D workspace tab`);
    await frame.locator("#space-canvas").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(screenshots, `explore-workspace-tab-${name}.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  }
});
