// Links hold the state (issue 7): change the page through its UI, copy the link, reopen it and
// find the same readouts; hostile parameters leave the page working and are listed; the main
// controls work from the keyboard alone and every control has an accessible name.
import assert from "node:assert/strict";
import { after, before, test } from "node:test";
import { BY_NAME } from "../../web/src/share/state.js";
import { setup } from "./harness.mjs";
import { open, serveDist, visibleState } from "./share-helpers.mjs";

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

const setNumber = async (page, id, value) => {
  await page.fill(`#${id}`, String(value));
  await page.press(`#${id}`, "Enter");
};

/** Sets a lil-gui number (Design & limits tab) by its name, as a user types it. */
async function setGui(page, name, value) {
  const input = page
    .locator("#design-gui .lil-controller", { hasText: name })
    .locator("input")
    .first();
  await input.fill(String(value));
  await input.press("Enter");
}

async function copyLink(page) {
  await page.click("#copy-link");
  await page.waitForFunction(() => document.getElementById("share-link").value !== "");
  const field = await page.inputValue("#share-link");
  const clip = await page.evaluate(() => navigator.clipboard.readText());
  assert.equal(clip, field, "the clipboard holds the link shown");
  assert.equal(page.url(), field, "the address bar holds the link too");
  return field;
}

test("a link round-trips the state: design, limits, pose, working mode, tab, plot options", async () => {
  const perms = ["clipboard-read", "clipboard-write"];
  const { page, context, problems } = await open(env.browser, server.url, { permissions: perms });
  if ((await page.getAttribute("#play", "aria-pressed")) === "true") await page.click("#play");
  // Design and limits through the Design & limits tab (lil-gui).
  await page.click("#tab-design");
  await page.locator("#design-gui select").first().selectOption("parallel-axes");
  await setGui(page, "cone half-angle", 40);
  await setGui(page, "rod–rod clearance", 0.05);
  // The pose in tilt and torsion, then the second working mode.
  await page.check('input[name="drive"][value="tt"]');
  await setNumber(page, "azimuth", 25.5);
  await setNumber(page, "tilt", 12.25);
  await setNumber(page, "torsion", -7.75);
  await page.check("#solution-1");
  await page.click("#tab-polar");
  await page.selectOption("#overlay", "detA");
  await page.uncheck("#mirror");
  const state = await visibleState(page);
  assert.equal(state.drive, "tt");
  assert.equal(state.chosen, "1");
  const link = await copyLink(page);
  const q = new URL(link).searchParams;
  assert.equal(q.get("design"), "parallel-axes");
  assert.equal(q.get("cone-limit-deg"), "40");
  assert.equal(q.get("torsion"), "-7.75");
  assert.equal(q.get("mode2"), "-1");
  assert.deepEqual(problems, []);
  await context.close();

  const again = await open(env.browser, link);
  const reopened = await visibleState(again.page);
  assert.deepEqual(reopened, state);
  assert.equal(
    await again.page.getAttribute("#play", "aria-pressed"),
    "false",
    "a pose link does not animate",
  );
  assert.equal(await again.page.isHidden("#share-notice"), true);
  assert.deepEqual(again.problems, []);
  await again.context.close();
});

test("a joints link round-trips the direct solution picked, and a yaw/pitch/roll link too", async () => {
  const perms = ["clipboard-read", "clipboard-write"];
  for (const drive of ["joints", "ypr"]) {
    const { page, context, problems } = await open(env.browser, `${server.url}?play=0`, {
      permissions: perms,
    });
    await page.check(`input[name="drive"][value="${drive}"]`);
    if (drive === "joints") {
      await setNumber(page, "theta1", -5);
      await setNumber(page, "theta2", 12.5);
      await setNumber(page, "theta3", 40);
      const n = await page.locator('input[name="solution"]').count();
      assert.ok(n >= 2, `${n} direct solutions`);
      await page.check(`#solution-${n - 1}`);
    } else {
      await setNumber(page, "yaw", 33.3);
      await setNumber(page, "pitch", -8.1);
      await setNumber(page, "roll", 4.4);
      // A click on the cross-section moves the platform (in tilt and torsion).
      const box = await page.locator("#polar-svg").boundingBox();
      await page.mouse.click(box.x + box.width * 0.55, box.y + box.height * 0.45);
    }
    const state = await visibleState(page);
    const link = await copyLink(page);
    assert.deepEqual(problems, []);
    await context.close();
    const again = await open(env.browser, link);
    assert.deepEqual(await visibleState(again.page), state, link);
    await again.context.close();
  }
});

/** Hostile values: each is rejected by name and the page still works. */
const HOSTILE = [
  ["tab", '<img src=x onerror="window.__pwned=1">'],
  ['"><script>window.__pwned=2</script>', "1"],
  ["yaw", "NaN"],
  ["pitch", "1e308"],
  ["roll", "-Infinity"],
  ["cone-limit-deg", "1e-320"],
  ["base-clearance", "99999999999999999999"],
  ["design", "../../etc/passwd"],
  ["legs", "1,2,3"],
  ["view", "javascript:alert(1)"],
  ["embed", "<b>1</b>"],
  ["singularity-margin", "0x1"],
  ["overlay", "x".repeat(5000)],
  ["__proto__", "polluted"],
];

test("hostile parameters: rejected by name, shown as text, the page keeps working", async () => {
  const q = new URLSearchParams([...HOSTILE, ["tilt", "10"], ["drive", "tt"]]);
  const { page, context, problems } = await open(env.browser, `${server.url}?${q}`);
  const rejected = (await page.getAttribute("#share-notice", "data-rejected")).split(",");
  for (const [name] of HOSTILE) {
    assert.ok(
      rejected.some((r) => name.startsWith(r.replace(/…$/, ""))),
      `${name} not reported`,
    );
  }
  assert.equal(await page.isVisible("#share-notice"), true);
  const notice = await page.textContent("#share-notice");
  assert.match(notice, /yaw=NaN — not a finite decimal number/);
  assert.match(notice, /<img src=x onerror/, "the payload is shown as text");
  // Nothing ran, nothing was parsed as markup, nothing polluted.
  assert.equal(await page.evaluate(() => window.__pwned), undefined);
  assert.equal(
    await page.locator("#share-notice img, #share-notice script, #share-notice b").count(),
    0,
  );
  assert.equal(await page.evaluate(() => ({}).polluted), undefined);
  // The valid parameters were used, the others have their defaults.
  const tt = (await page.getAttribute("#readouts", "data-tt")).split(",").map(Number);
  assert.equal(tt[1], 10);
  assert.equal(await page.inputValue("#overlay"), "inverseCondition");
  assert.equal(await page.getAttribute("#tab-polar", "aria-selected"), "true");
  // And the page still works: a slider moves the pose, the workspace completes.
  await setNumber(page, "azimuth", 40);
  assert.equal(Number((await page.getAttribute("#readouts", "data-tt")).split(",")[0]), 40);
  await page.waitForSelector("body[data-workspace='done']", { timeout: 60000 });
  await page
    .locator("#share-notice")
    .screenshot({ path: "tests/e2e/screenshots/share-rejected.png" });
  // Dismissable.
  await page.click("#share-notice button");
  assert.equal(await page.isHidden("#share-notice"), true);
  assert.deepEqual(problems, []);
  await context.close();
});

test("each hostile parameter alone leaves the page ready with its default", async () => {
  const context = await env.browser.newContext();
  const page = await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  for (const [name, value] of [
    ...HOSTILE,
    ["legs", Array(24).fill("0").join(",")],
    ["solution", "4"],
  ]) {
    const q = new URLSearchParams([
      [name, value],
      ["play", "0"],
    ]);
    if (name === "legs") q.set("design", "custom");
    // θ = (80°, 80°, 0°) has 2 direct solutions: #4 does not exist.
    if (name === "solution")
      for (const [t, v] of [
        ["theta1", 80],
        ["theta2", 80],
        ["theta3", 0],
      ])
        q.set(t, v);
    await page.goto(`${server.url}?${q}`);
    await page.waitForSelector("body[data-ready='true']", { timeout: 20000 });
    const shown = await page.getAttribute("#share-notice", "data-rejected");
    assert.ok(shown.length > 0, `${name}=${value.slice(0, 30)} not reported`);
    assert.match(await page.textContent("#status"), /Ready/);
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("keyboard only: drive mode, sliders, solutions, tabs and copy link", async () => {
  const perms = ["clipboard-read", "clipboard-write"];
  const { page, context, problems } = await open(env.browser, `${server.url}?play=0`, {
    permissions: perms,
  });
  const focused = () => page.evaluate(() => document.activeElement?.id || "");
  const focusedName = () => page.evaluate(() => document.activeElement?.name || "");
  const tabTo = async (want) => {
    for (let k = 0; k < 80; k++) {
      if ((await focused()) === want || (await focusedName()) === want) return;
      await page.keyboard.press("Tab");
    }
    throw new Error(`Tab never reached ${want}`);
  };
  const data = async (key) =>
    (await page.getAttribute("#readouts", `data-${key}`)).split(",").map(Number);
  // The drive radios: arrow keys move the choice.
  await tabTo("drive");
  await page.keyboard.press("ArrowRight");
  assert.equal(
    await page.evaluate(() => document.querySelector('input[name="drive"]:checked').value),
    "tt",
  );
  // A slider: arrows step it by 0.1°.
  await tabTo("tilt-range");
  for (let k = 0; k < 50; k++) await page.keyboard.press("ArrowRight");
  assert.ok(Math.abs((await data("tt"))[1] - 5) < 1e-9, `tilt ${(await data("tt"))[1]}`);
  // Its number box: type a value.
  await page.keyboard.press("Tab");
  assert.equal(await focused(), "tilt");
  await page.keyboard.press("Control+A");
  await page.keyboard.type("12");
  await page.keyboard.press("Enter");
  assert.equal((await data("tt"))[1], 12);
  // The solutions: arrows pick another working mode.
  const theta = await data("theta");
  await tabTo("solution");
  await page.keyboard.press("ArrowDown");
  assert.notDeepEqual(await data("theta"), theta);
  // The tabs: arrows switch the plot.
  await tabTo("tab-polar");
  await page.keyboard.press("ArrowRight");
  assert.equal(await page.getAttribute("#tab-workspace", "aria-selected"), "true");
  assert.equal(await page.isVisible("#space-canvas"), true);
  // Play and copy link from the keyboard.
  await page.keyboard.press("Shift+Tab");
  const link = await (async () => {
    await tabTo("copy-link");
    await page.keyboard.press("Enter");
    await page.waitForFunction(() => document.getElementById("share-link").value !== "");
    return page.inputValue("#share-link");
  })();
  assert.match(link, /tilt=12/);
  assert.equal(new URL(link).searchParams.get("tab"), "workspace");
  // A visible focus ring on the focused control.
  const outline = await page.evaluate(() => getComputedStyle(document.activeElement).outlineStyle);
  assert.notEqual(outline, "none");
  assert.deepEqual(problems, []);
  await context.close();
});

test("every control has an accessible name; readouts are live regions", async () => {
  const { page, context } = await open(env.browser, `${server.url}?play=0`);
  await page.click("#tab-design");
  const unnamed = await page.evaluate(() => {
    const nameOf = (el) => {
      if (el.getAttribute("aria-label")) return el.getAttribute("aria-label");
      const by = el.getAttribute("aria-labelledby");
      if (by)
        return by
          .split(" ")
          .map((id) => document.getElementById(id)?.textContent ?? "")
          .join(" ");
      if (el.labels?.length) return [...el.labels].map((l) => l.textContent).join(" ");
      if (el.title) return el.title;
      return el.textContent;
    };
    const controls = [
      ...document.querySelectorAll("button, input, select, textarea, [tabindex], a[href]"),
    ];
    return controls
      .filter((el) => el.offsetParent !== null && !el.hidden)
      .filter((el) => !nameOf(el)?.trim())
      .map((el) => el.outerHTML.slice(0, 120));
  });
  assert.deepEqual(unnamed, []);
  assert.equal(await page.getAttribute("#readouts", "aria-live"), "polite");
  // Playing silences the per-frame readouts for screen readers, stopping restores them.
  await page.click("#play");
  assert.equal(await page.getAttribute("#readouts", "aria-live"), "off");
  await page.click("#play");
  assert.equal(await page.getAttribute("#readouts", "aria-live"), "polite");
  assert.equal(await page.getAttribute("#status", "role"), "status");
  await context.close();
});

test("the Swim tab's gait round-trips, and the schema's ranges are the tab's sliders", async () => {
  const perms = ["clipboard-read", "clipboard-write"];
  const { page, context, problems } = await open(env.browser, `${server.url}?play=0&tab=swim`, {
    permissions: perms,
  });
  const ranges = await page.$$eval("#swim-gait input[type=range]", (rs) =>
    rs.map((r) => [r.id.replace(/^swim-|-range$/g, ""), Number(r.min), Number(r.max)]),
  );
  const kebab = (k) => k.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`);
  for (const [key, min, max] of ranges) {
    const p = BY_NAME.get(`swim-${kebab(key)}`);
    assert.ok(p, `no URL parameter for the swim slider ${key}`);
    assert.deepEqual([p.min, p.max], [min, max], key);
  }
  assert.equal(ranges.length, 5);
  await setNumber(page, "swim-frequency", 0.75);
  await setNumber(page, "swim-tailAmplitudeDeg", 31.5);
  await page.selectOption("#swim-direction", "backward");
  await page.uncheck("#swim-roll");
  const gait = (pg = page) =>
    pg.evaluate(() =>
      ["frequency", "tailAmplitudeDeg", "wavelength"].map(
        (k) => document.getElementById(`swim-${k}`).value,
      ),
    );
  const before = await gait();
  // The report of this gait: the inputs' recompute waits for them to rest (under load the
  // default gait's report was read here, and the link's page never showed it).
  await page.waitForSelector("#swim-report[data-feasible][aria-busy=false]");
  const report = await page.textContent("#swim-report");
  const link = await copyLink(page);
  assert.equal(
    new URL(link).searchParams.get("swim-wavelength"),
    null,
    "untouched values stay out",
  );
  assert.deepEqual(problems, []);
  await context.close();
  const again = await open(env.browser, link);
  assert.equal(await again.page.getAttribute("#tab-swim", "aria-selected"), "true");
  assert.deepEqual(await gait(again.page), before);
  assert.equal(await again.page.inputValue("#swim-direction"), "backward");
  assert.equal(await again.page.isChecked("#swim-roll"), false);
  await again.page.waitForFunction(
    (r) => document.getElementById("swim-report").textContent === r,
    report,
  );
  await again.context.close();
});
