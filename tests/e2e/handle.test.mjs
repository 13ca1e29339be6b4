// The page is handle-first (issue 11 item 3), seen at run time: through a session of Play, a
// dragged joint slider, the 3D workspace, the swim and the comparison, the page's thread calls
// none of the package's free functions that take a design (each call of one would re-validate
// it); the same operations run as `Design` methods. (The workers' code is checked statically by
// tests/web/handle-first.test.mjs; the call counter is the facade's hook, kinematics/wasm.js.)
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { after, before, test } from "node:test";
import { openPage, pause, repo, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

/** The free functions whose first argument is a design, from the page's vertebra.d.ts. */
const declarations = readFileSync(join(repo, "binding", "pkg-web", "vertebra.d.ts"), "utf8");
const perDesign = [...declarations.matchAll(/^export function (\w+)\(design: DesignSpec\b/gm)].map(
  (m) => m[1],
);

const calls = (page) => page.evaluate(() => ({ ...globalThis.__vertebraCalls }));

test("a whole session calls no per-design free function, only Design methods", async () => {
  assert.ok(perDesign.includes("workspaceSlice") && perDesign.length >= 20, String(perDesign));
  const { page, problems, context } = await openPage(env);
  await context.addInitScript(() => {
    globalThis.__vertebraCountCalls = true;
  });
  await page.goto(env.url);
  await page.waitForSelector("body[data-ready='true']", { timeout: 15000 });
  assert.ok(await calls(page), "the call counter is on");
  // Play for a while (the live cross-section follows the pose), then drag a joint slider.
  await page.waitForTimeout(1500);
  await pause(page);
  await page.check('input[name="drive"][value="joints"]');
  const box = await page.locator("#theta1-range").boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.5, y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + box.width * (0.5 + i / 60), y);
  await page.mouse.up();
  // The 3D workspace, the swim (its eel and its cycle), the comparison (its overlay's slices).
  await page.click("#tab-workspace");
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  await page.click("#tab-swim");
  await page.waitForSelector("#swim-report[data-feasible]", { timeout: 10000 });
  await page.waitForFunction(
    () => Number(document.querySelector("#swim-canvas").dataset.frames) > 10,
  );
  await page.click("#tab-compare");
  await page.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  await page.waitForSelector("#compare-overlay polygon", { timeout: 10000 });
  const d = await calls(page);
  const used = Object.fromEntries(Object.entries(d).filter(([, n]) => n > 0));
  console.log(`# wasm calls of the session: ${JSON.stringify(used)}`);
  assert.deepEqual(
    perDesign.filter((name) => d[`wasm.${name}`] > 0),
    [],
    JSON.stringify(used),
  );
  // The session did run those operations, on the handle.
  for (const m of ["workspaceSlice", "swim", "eel", "directKinematicsInto", "nearestDirectFlat"]) {
    assert.ok(d[`Design.${m}`] > 0, `Design.${m}: ${JSON.stringify(used)}`);
  }
  assert.deepEqual(problems, []);
  await context.close();
});
