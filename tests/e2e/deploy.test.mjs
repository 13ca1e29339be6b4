// The static build from a sub-path of another server, under a strict Content-Security-Policy
// (no inline script, no eval; wasm allowed): loads, computes in the worker, exports, no error.
import assert from "node:assert/strict";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { openPage, pause, repo, setup } from "./harness.mjs";
import { serve } from "./server.mjs";

const CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; object-src 'none'; base-uri 'self'";
let env;
let server;
before(async () => {
  env = await setup();
  server = await serve(join(repo, "web", "dist"), {
    prefix: "/course/notes/vertebra/",
    headers: { "content-security-policy": CSP },
  });
});
after(async () => {
  await server?.close();
  await env?.close();
});

test("served from a sub-path under a strict CSP it works without a violation", async () => {
  const { page, problems, context } = await openPage({ ...env, url: server.url });
  const violations = [];
  await page.exposeFunction("__cspViolation", (v) => violations.push(v));
  await page.evaluate(() =>
    document.addEventListener("securitypolicyviolation", (e) =>
      window.__cspViolation(`${e.violatedDirective} ${e.blockedURI}`),
    ),
  );
  await pause(page);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  const [png] = await Promise.all([page.waitForEvent("download"), page.click("#export-png")]);
  assert.match(png.suggestedFilename(), /\.png$/);
  assert.ok(page.url().startsWith(server.url));
  assert.deepEqual(violations, []);
  assert.deepEqual(problems, []);
  await context.close();
});
