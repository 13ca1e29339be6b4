// The singularity loci on the cross-section (issue 13): det B = 0 drawn besides det A = 0, both
// named in the legend, and a note where a kind does not cross the plot; the knee-cone rotation
// comes in through its link parameter.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { openPage, pause, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const loci = (page) =>
  page.evaluate(() => ({
    paths: [...document.querySelectorAll("#polar-svg [data-locus]")].map((e) => ({
      kind: e.getAttribute("data-locus"),
      dash: e.getAttribute("stroke-dasharray"),
      length: e.getAttribute("d").length,
    })),
    legend: [
      ...document.querySelectorAll(
        "#polar-legend [data-legend='detA'], #polar-legend [data-legend='detB']",
      ),
    ].map((e) => e.textContent),
  }));

test("det B = 0 is drawn and named; the absent det A = 0 is said to be absent", async () => {
  const { page, problems } = await openPage(env);
  await pause(page);
  await page.waitForSelector("#polar-svg [data-locus='B11']", { timeout: 10000 });
  const l = await loci(page);
  const b = l.paths.filter((p) => p.kind === "B11" || p.kind === "B22");
  assert.equal(b.length, 2);
  assert.ok(b.every((p) => p.dash !== "none" && p.length > 100));
  // At the home slice of the default design no det A = 0 crosses the disc: a note, no curve.
  assert.deepEqual(
    l.paths.filter((p) => p.kind === "detA"),
    [],
  );
  assert.deepEqual(l.legend, [
    "det A = 0 (parallel singularity): none in this plane",
    "det B = 0: serial singularity (Fig. 8)",
  ]);
  assert.deepEqual(problems, []);
});

test("the knee-cone rotation link parameter reaches the limits panel", async () => {
  const { page, problems } = await openPage(env, {
    query: "?tab=design&cone-limit-deg=37.3&knee-cone-rotation-deg=14.3",
  });
  await pause(page);
  const value = await page.evaluate(() => {
    const rows = [...document.querySelectorAll("#design-gui .lil-controller")];
    const row = rows.find((r) => r.textContent.includes("knee-cone rotation"));
    return row?.querySelector("input")?.value;
  });
  assert.equal(Number(value), 14.3);
  assert.deepEqual(problems, []);
});
