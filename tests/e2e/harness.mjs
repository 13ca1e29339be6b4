// Shared test harness: one served build, one Chromium, pages that fail on any console error.
import { mkdirSync } from "node:fs";
import { createRequire } from "node:module";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";
import { serve } from "./server.mjs";

const here = dirname(fileURLToPath(import.meta.url));
export const repo = join(here, "..", "..");
export const screenshots = join(here, "screenshots");
mkdirSync(screenshots, { recursive: true });
// playwright-core is a dependency of web/ (pinned in web/package.json).
const { chromium } = createRequire(join(repo, "web", "package.json"))("playwright-core");

const ARGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
];

/** Starts (or reuses, via BASE_URL from scripts/test-e2e.sh) the server and a browser. */
export async function setup() {
  let server = null;
  let url = process.env.BASE_URL;
  if (!url) {
    server = await serve(join(repo, "web", "dist"));
    url = server.url;
  }
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    // launch() gives the browser a fresh temporary profile (its own --user-data-dir).
    args: ARGS,
  });
  return {
    url,
    browser,
    async close() {
      await browser.close();
      await server?.close();
    },
  };
}

/**
 * Opens the page and records every console error, page error, failed request and request that
 * leaves the origin into `problems` (tests assert it stays empty).
 */
export async function openPage(env, { query = "", viewport = { width: 1280, height: 1000 } } = {}) {
  const context = await env.browser.newContext({ viewport, acceptDownloads: true });
  const page = await context.newPage();
  const problems = [];
  const origin = new URL(env.url).origin;
  page.on("console", (m) => {
    if (m.type() === "error") problems.push(`console: ${m.text()}`);
  });
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`requestfailed: ${r.url()}`));
  page.on("request", (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith("blob:") && !u.startsWith("data:"))
      problems.push(`left the origin: ${u}`);
  });
  const started = Date.now();
  await page.goto(env.url + query);
  await page.waitForSelector("body[data-ready='true']", { timeout: 15000 });
  const readyMs = Date.now() - started;
  return { page, context, problems, readyMs };
}

/** Stops the animation so the pose holds still. */
export async function pause(page) {
  if ((await page.getAttribute("#play", "aria-pressed")) === "true") await page.click("#play");
}

/** Sets a number box through the UI (type + Enter fires `change`). */
export async function setNumber(page, id, value) {
  await page.fill(`#${id}`, String(value));
  await page.press(`#${id}`, "Enter");
}

/**
 * Screenshots an element (saved as screenshots/NAME.png) and returns the standard deviation of
 * its luminance and a coarse 16 × 12 luminance thumbnail (to compare two drawings).
 */
export async function shoot(page, selector, name) {
  const png = await page.locator(selector).screenshot({ path: join(screenshots, `${name}.png`) });
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement("canvas");
    c.width = 160;
    c.height = 120;
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0, c.width, c.height);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let s = 0;
    let s2 = 0;
    const n = d.length / 4;
    const thumb = new Array(16 * 12).fill(0);
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      s += y;
      s2 += y * y;
      const p = i / 4;
      thumb[Math.floor(p / c.width / 10) * 16 + Math.floor((p % c.width) / 10)] += y / 100;
    }
    return { std: Math.sqrt(s2 / n - (s / n) ** 2), thumb };
  }, png.toString("base64"));
}

/** Mean absolute difference between two thumbnails from `shoot`. */
export const thumbDistance = (a, b) =>
  a.thumb.reduce((sum, v, k) => sum + Math.abs(v - b.thumb[k]), 0) / a.thumb.length;
