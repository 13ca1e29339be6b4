// Helpers of the share/embed/export browser tests: servers with headers, sub-paths and a second
// origin; a page opener that records problems (console errors, page errors, failed requests,
// requests leaving the allowed origins, CSP violations); the page's visible state.
import { join } from "node:path";
import { repo } from "./harness.mjs";
import { serve } from "./server.mjs";

/** The built page the share tests serve themselves (SHARE_DIST overrides web/dist). */
export const DIST = process.env.SHARE_DIST ?? join(repo, "web", "dist");
export const FIXTURES = join(repo, "tests", "e2e", "fixtures");

/** The policy of issue 7, and a stricter one (every fetch directive locked to the origin). */
export const CSP_REQUIRED = "script-src 'self' 'wasm-unsafe-eval'";
export const CSP_STRICT =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; worker-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'";

export const serveDist = (options = {}) => serve(DIST, options);

/**
 * Opens `url` in a fresh context; `origins` are the origins requests may go to (default: the
 * URL's). Records every CSP violation of the document (securitypolicyviolation) and console
 * messages about the Content Security Policy (workers included).
 */
export async function open(
  browser,
  url,
  { origins = [], viewport, permissions = [], ready = true } = {},
) {
  const context = await browser.newContext({
    viewport: viewport ?? { width: 1280, height: 1000 },
    acceptDownloads: true,
  });
  if (permissions.length)
    await context.grantPermissions(permissions, { origin: new URL(url).origin });
  await context.addInitScript(() => {
    window.__csp = [];
    document.addEventListener("securitypolicyviolation", (e) =>
      window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
  const page = await context.newPage();
  const allowed = new Set([new URL(url).origin, ...origins]);
  const problems = [];
  page.on("console", (m) => {
    if (m.type() === "error" || /Content.Security.Policy/i.test(m.text()))
      problems.push(`console ${m.type()}: ${m.text()} (${m.location()?.url ?? ""})`);
  });
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  page.on("requestfailed", (r) => {
    const error = r.failure()?.errorText;
    // Chrome's own favicon fetch, cancelled by a navigation: not a request of the page.
    if (error === "net::ERR_ABORTED" && r.url().endsWith("/favicon.svg")) return;
    problems.push(`requestfailed: ${r.url()} ${error}`);
  });
  page.on("request", (r) => {
    const u = r.url();
    if (u.startsWith("blob:") || u.startsWith("data:")) return;
    if (!allowed.has(new URL(u).origin)) problems.push(`left the origin: ${u}`);
  });
  page.on("worker", (w) => {
    w.on("console", (m) => {
      if (m.type() === "error" || /Content.Security.Policy/i.test(m.text()))
        problems.push(`worker console: ${m.text()}`);
    });
  });
  await page.goto(url);
  if (ready) await page.waitForSelector("body[data-ready='true']", { timeout: 20000 });
  return { page, context, problems };
}

/** CSP violations seen by the top document and its frames. */
export async function cspViolations(page) {
  const all = [];
  for (const frame of page.frames()) {
    all.push(...((await frame.evaluate(() => window.__csp ?? []).catch(() => [])) ?? []));
  }
  return all;
}

/** Everything the page shows about its state: readouts, solutions, drive, tab, plot options. */
export function visibleState(frame) {
  return frame.evaluate(() => {
    const $ = (id) => document.getElementById(id);
    // Numbers, not their text: a typed "5" and a set "5.00" are the same state.
    const inputs = [...document.querySelectorAll("#sliders input[type=number]")].map((i) => [
      i.id,
      Number(i.value),
    ]);
    const gui = [...document.querySelectorAll("#design-gui .lil-controller")].map((c) => {
      const w = c.querySelector("input, select");
      return [c.querySelector(".lil-name")?.textContent, w?.value];
    });
    return {
      readouts: $("readouts").textContent,
      data: { ...$("readouts").dataset },
      violations: $("violations").dataset.names,
      solutions: $("solution-list").textContent,
      chosen: document.querySelector('input[name="solution"]:checked')?.value ?? null,
      drive: document.querySelector('input[name="drive"]:checked')?.value,
      tab: document.querySelector('.tabs [aria-selected="true"]')?.id,
      overlay: $("overlay").value,
      mirror: $("mirror").checked,
      torsion: $("polar-svg")?.dataset.torsion,
      inputs,
      gui,
    };
  });
}
