// The Compare tab's search (issue 14 item 4): a search over one limit finds a design at least as
// good as the current one, shows it and loads it; cancelled, it stops and the page says so
// (body[data-optimize] is "cancelled", never left "running").
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { openPage, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

test("Compare: a search finds, shows and loads a design; a cancelled one stops", async () => {
  const { page, problems, context } = await openPage(env, {
    query: "?play=0&tab=compare",
    viewport: { width: 1366, height: 768 },
  });
  await page.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  // A second parameter chosen gets a first range around its current value (the sweep's).
  await page.selectOption("#opt-param-1", "rodLength");
  const [lo, hi] = [
    Number(await page.inputValue("#opt-min-1")),
    Number(await page.inputValue("#opt-max-1")),
  ];
  assert.ok(lo < 1 && 1 < hi, `${lo} … ${hi} around the rods' length 1`);
  await page.selectOption("#opt-param-1", "");
  await page.selectOption("#opt-param-0", "coneLimit");
  await page.fill("#opt-min-0", "40");
  await page.fill("#opt-max-0", "50");
  await page.selectOption("#opt-goal", "torsionRange");
  await page.fill("#opt-evals", "6");
  // Cancelled in the same task as it starts: it stops, and the page is not left running.
  await page.evaluate(() => {
    document.getElementById("opt-run").click();
    document.getElementById("opt-cancel").click();
  });
  assert.equal(await page.textContent("#opt-status"), "cancelled");
  assert.equal(await page.getAttribute("body", "data-optimize"), "cancelled");
  assert.equal(await page.isDisabled("#opt-cancel"), true);
  // Run to the end: the result names the parameter, the goal and how it was found.
  await page.click("#opt-run");
  await page.waitForSelector("body[data-optimize='done']", { timeout: 120000 });
  const result = await page.textContent("#opt-result");
  assert.match(result, /coneLimit \(°\)/);
  assert.match(result, /designs measured/);
  const found = Number(
    await page.locator("#opt-result dt:has-text('coneLimit') + dd").textContent(),
  );
  assert.ok(found >= 40 && found <= 50, String(found));
  // Loading it sets the limit (the cone widest within the bounds gives the most torsion).
  assert.equal(await page.isVisible("#opt-load"), true);
  await page.click("#opt-load");
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  assert.deepEqual(problems, []);
  await context.close();
});
