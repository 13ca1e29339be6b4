// The MuJoCo downloads (issue 15): "Download MJCF" in the Design & limits tab and "Download eel
// MJCF" / "Actuator CSV" in the Swim tab give well-formed XML (parsed by the browser) with the
// actuators, and the parameters in the leading comment.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { after, before, test } from "node:test";
import { setup } from "./harness.mjs";
import { open, serveDist } from "./share-helpers.mjs";

let env;
let server;
before(async () => {
  env = await setup();
  server = await serveDist();
});
after(async () => {
  await server?.close();
  await env?.close();
});

async function grab(page, selector) {
  const [d] = await Promise.all([page.waitForEvent("download"), page.click(selector)]);
  return { name: d.suggestedFilename(), text: readFileSync(await d.path(), "utf8") };
}

/** The browser's reading of an MJCF text: parse error, actuator names, bodies, leading comment. */
const parse = (page, text) =>
  page.evaluate((t) => {
    const doc = new DOMParser().parseFromString(t, "application/xml");
    const first = doc.firstChild;
    return {
      error: doc.querySelector("parsererror")?.textContent ?? null,
      root: doc.documentElement.nodeName,
      actuators: [...doc.querySelectorAll("actuator > position")].map((p) =>
        p.getAttribute("name"),
      ),
      bodies: [...doc.querySelectorAll("body")].map((b) => b.getAttribute("name")),
      comment: first?.nodeType === Node.COMMENT_NODE ? first.textContent : null,
    };
  }, text);

test("the Design tab downloads the vertebra as MJCF with its actuators", async () => {
  const { page, context, problems } = await open(
    env.browser,
    `${server.url}?tab=design&design=parallel-axes`,
  );
  await page.waitForSelector("#design-export-mjcf");
  const file = await grab(page, "#design-export-mjcf");
  assert.equal(file.name, "vertebra-parallel-axes.xml");
  const m = await parse(page, file.text);
  assert.equal(m.error, null);
  assert.equal(m.root, "mujoco");
  assert.deepEqual(m.actuators, ["theta1", "theta2", "theta3"]);
  assert.ok(m.bodies.includes("platform"));
  assert.match(m.comment, /design parallel-axes/);
  assert.match(m.comment, /limits: coneLimit/);
  assert.deepEqual(problems, []);
  await context.close();
});

test("the Swim tab downloads the eel as MJCF and its actuator targets", async () => {
  const q = "?tab=swim&swim-direction=backward&play=0";
  const { page, context, problems } = await open(env.browser, server.url + q);
  await page.waitForSelector("#swim-export-mjcf");
  const file = await grab(page, "#swim-export-mjcf");
  const m = await parse(page, file.text);
  assert.equal(m.error, null);
  assert.equal(m.actuators.length, 30);
  assert.equal(m.actuators[0], "v1_theta1");
  assert.equal(m.actuators[29], "v10_theta3");
  assert.ok(m.bodies.includes("head") && m.bodies.includes("tail"));
  assert.match(m.comment, /direction backward/);
  const csv = (await grab(page, "#swim-export-ctrl")).text.trim().split("\n");
  const rows = csv.filter((l) => !l.startsWith("#"));
  assert.deepEqual(rows[0].split(","), ["time", ...m.actuators]);
  assert.equal(rows.length, 1 + 301); // three 1 Hz cycles at 100 Hz
  assert.ok(rows[1].split(",").every((x) => Number.isFinite(Number(x)) && x !== ""));
  assert.deepEqual(problems, []);
  await context.close();
});
