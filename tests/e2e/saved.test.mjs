// Saved designs (issue 14 item 2): the page keeps designs and their limits under a name in
// localStorage, across a reload; they are rows of the Compare table (after the presets and the
// custom design) and outlines of the overlay, measured as loading them and comparing them as
// the custom design is; deleted, renamed; hostile stored content is ignored with one message
// and no console error; a design exported by the page (with its limits and the table's
// resolution) is read by the native CLI, whose `vertebra compare` gives the page's row bit for bit
// without a limit flag, and imported back with its limits.
import assert from "node:assert/strict";
import { mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { after, before, test } from "node:test";
import {
  cliArgs,
  FORMAT,
  MAX_STORE_CHARS,
  PAGE_RESOLUTION,
  STORAGE_KEY,
  storeText,
} from "../../web/src/explore/saved-store.js";
import { cliJson, vertebra as v } from "../node/helpers.mjs";
import { openPage, pause, screenshots, setup } from "./harness.mjs";

let env;
before(async () => {
  env = await setup();
});
after(async () => {
  await env?.close();
});

const PRESETS = ["parallel-actuators", "parallel-axes", "orthogonal-axes"];
const compared = (page) => page.waitForSelector("body[data-compare='done']", { timeout: 120000 });
/** Waits for a comparison started from now on, to its end. */
async function recompared(page, start) {
  await page.evaluate(() => {
    document.body.dataset.compare = "waiting";
  });
  await start();
  await compared(page);
}
/** The table's rows: name, saved or not, every number. */
const rows = (page) =>
  page.$$eval("#compare-table tbody tr", (rs) =>
    rs.map((r) => ({
      name: r.dataset.design,
      saved: r.dataset.saved === "true",
      metrics: JSON.parse(r.dataset.metrics),
    })),
  );
const savedNames = (page) =>
  page.$$eval("#saved-list li", (ls) => ls.map((l) => /** @type {any} */ (l).dataset.saved));

/** A lil-gui number box by its label, set and committed (Enter). */
async function setGui(page, label, value) {
  const input = page
    .locator(".lil-gui .lil-controller", { has: page.locator(".lil-name", { hasText: label }) })
    .locator("input")
    .first();
  await input.fill(String(value));
  await input.press("Enter");
}

/** The same number, bit for bit (the core computes the same bits native and in wasm). */
const close = (a, b, what) => assert.ok(a === b, `${what}: ${a} ≠ ${b}`);

/** Two designs as the page would store them (for the hostile-storage and screenshot tests). */
function twoSaved() {
  const d = v.presetDesign("parallel-axes");
  d.legs[0].crankLength = 0.85;
  const e = v.presetDesign("orthogonal-axes");
  e.legs[1].rodLength = 1.1;
  return [
    { name: "long crank 0.85", design: v.validateDesign(d), limits: v.defaultLimits() },
    { name: "ortho, rod 1.1", design: v.validateDesign(e), limits: v.paperPrototypeLimits() },
  ];
}

/**
 * The page (as harness.mjs openPage, every problem recorded) with `text` as the stored saved
 * designs (or `init` run) before any of its scripts runs.
 */
async function openSeeded(text, init = ([k, t]) => localStorage.setItem(k, t)) {
  const context = await env.browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(init, [STORAGE_KEY, text]);
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(`console: ${m.text()}`));
  page.on("pageerror", (e) => problems.push(`pageerror: ${e.message}`));
  page.on("requestfailed", (r) => problems.push(`requestfailed: ${r.url()}`));
  await page.goto(`${env.url}?play=0&tab=compare`);
  await page.waitForSelector("body[data-ready='true']", { timeout: 15000 });
  return { page, problems, context };
}

test("two saved designs survive a reload, are rows named as saved, equal to loading them as custom; one deleted", async () => {
  const { page, problems, context } = await openPage(env, {
    query: "?play=0",
    viewport: { width: 1366, height: 768 },
  });
  await pause(page);
  await page.click("#tab-design");
  await page.click(".lil-gui .lil-title:has-text('Custom design')");
  await setGui(page, "L1 crank", 0.9);
  // Saved through the Compare tab under a typed name.
  await page.click("#tab-compare");
  await compared(page);
  await page.fill("#saved-name", "crank 0.9");
  await recompared(page, () => page.click("#saved-save"));
  assert.match(await page.textContent("#saved-status"), /Saved “crank 0\.9”/);
  // The second through the design panel's button (a free name), then renamed in the list.
  await page.click("#tab-design");
  await setGui(page, "ρ2 rod", 1.05);
  await setGui(page, "cone half-angle", 40);
  await page
    .locator(".lil-gui .lil-controller", { hasText: "save this design and limits" })
    .locator("button")
    .click();
  assert.deepEqual(await savedNames(page), ["crank 0.9", "my design"]);
  await page.click("#tab-compare");
  await compared(page);
  await recompared(page, async () => {
    await page.fill("#saved-list li[data-saved='my design'] input", "rod 1.05, cone 40°");
    await page.press("#saved-list li[data-saved='my design'] input", "Enter");
  });
  assert.deepEqual(await savedNames(page), ["crank 0.9", "rod 1.05, cone 40°"]);

  await page.reload();
  await page.waitForSelector("body[data-ready='true']");
  await page.click("#tab-compare");
  await compared(page);
  assert.deepEqual(await savedNames(page), ["crank 0.9", "rod 1.05, cone 40°"]);
  let table = await rows(page);
  assert.deepEqual(
    table.map((r) => [r.name, r.saved]),
    [
      ...PRESETS.map((n) => [n, false]),
      ["custom (current)", false],
      ["crank 0.9", true],
      ["rod 1.05, cone 40°", true],
    ],
  );
  // The current design is the second (the URL kept it): the same numbers as its saved row.
  assert.deepEqual(table[5].metrics, table[3].metrics);
  assert.notDeepEqual(table[4].metrics, table[3].metrics);
  // The overlay: an outline and a legend entry per row, the saved ones by name.
  assert.equal(await page.locator("#compare-overlay polygon").count(), 6);
  assert.deepEqual(
    await page.$$eval("#overlay-legend [data-legend]", (s) => s.map((x) => x.dataset.legend)),
    table.map((r) => r.name),
  );
  const strokes = await page.$$eval("#compare-overlay polygon", (ps) =>
    ps.map((p) => `${p.getAttribute("stroke")} ${p.getAttribute("stroke-dasharray")}`),
  );
  assert.equal(new Set(strokes).size, 6, strokes.join("; "));
  // A saved row's name loads it: then it is the custom row, with the saved row's numbers.
  await recompared(page, () => page.click("#compare-table tr[data-design='crank 0.9'] th button"));
  assert.match(await page.textContent("#saved-status"), /Loaded “crank 0\.9”/);
  table = await rows(page);
  assert.equal(table[3].name, "custom (current)");
  assert.deepEqual(table[3].metrics, table[4].metrics);
  // The first was saved under the default limits, the page's again now.
  assert.equal(await page.locator(".own-limits").count(), 1);

  await recompared(page, () =>
    page.click("#saved-list li[data-saved='rod 1.05, cone 40°'] button[data-action='delete']"),
  );
  assert.deepEqual(await savedNames(page), ["crank 0.9"]);
  assert.deepEqual(
    (await rows(page)).map((r) => r.name),
    [...PRESETS, "custom (current)", "crank 0.9"],
  );
  await page.reload();
  await page.waitForSelector("body[data-ready='true']");
  assert.deepEqual(await savedNames(page), ["crank 0.9"]);
  assert.deepEqual(problems, []);
  await context.close();
});

test("hostile stored content: ignored with one message, the page works, no console error", async () => {
  const good = twoSaved()[0];
  const cases = [
    ["{not json", /not JSON/, []],
    ["x".repeat(2_000_000), /2000000 characters, over 65536/, []],
    ["[1,2,3]", /not \{version: 1/, []],
    [
      JSON.stringify({
        version: 1,
        designs: [
          { name: "broken", design: { legs: 5 }, limits: {} },
          5,
          null,
          { ...good, name: "<img src=x onerror=alert(1)>" },
          { ...good, name: "limits", limits: { coneLimit: -1 } },
        ],
      }),
      /ignored 4 stored entries \(entry 1: design\.legs/,
      ["<img src=x onerror=alert(1)>"],
    ],
    ["[".repeat(MAX_STORE_CHARS - 1), /not JSON/, []],
  ];
  for (const [text, why, kept] of cases) {
    const { page, problems, context } = await openSeeded(text);
    await compared(page);
    const status = await page.textContent("#saved-status");
    assert.match(status, why);
    assert.ok(status.length <= 240, status);
    assert.deepEqual(await savedNames(page), kept);
    assert.deepEqual(
      (await rows(page)).map((r) => r.name),
      [...PRESETS, ...kept],
    );
    assert.equal(await page.locator("#compare-table img").count(), 0);
    // Saving still works, and overwrites what was there.
    await page.fill("#saved-name", "after");
    await recompared(page, () => page.click("#saved-save"));
    assert.deepEqual(await savedNames(page), [...kept, "after"]);
    assert.deepEqual(problems, [], String(text).slice(0, 40));
    await context.close();
  }
  // A storage that throws when read (a blocked one): no saved designs, one message.
  const { page, problems, context } = await openSeeded("", () => {
    Storage.prototype.getItem = () => {
      throw new DOMException("blocked", "SecurityError");
    };
  });
  await compared(page);
  assert.match(await page.textContent("#saved-status"), /storage cannot be read \(SecurityError\)/);
  assert.equal((await rows(page)).length, 3);
  assert.deepEqual(problems, []);
  await context.close();
});

test("export → native CLI (no limit flag) gives the page's row bit for bit; import brings it back with its limits; a bad file is refused", async () => {
  const [entry, proto] = twoSaved();
  // The page's limits are the default ones, the second saved design's the prototype's.
  const { page, problems, context } = await openSeeded(storeText([entry, proto]));
  await compared(page);
  const dir = mkdtempSync(join(tmpdir(), "vertebra-saved-e2e-"));
  after(() => rmSync(dir, { recursive: true, force: true }));
  const exported = async (e) => {
    const [download] = await Promise.all([
      page.waitForEvent("download"),
      page.click(`#saved-list li[data-saved='${e.name}'] button[data-action='export']`),
    ]);
    const file = join(dir, download.suggestedFilename());
    await download.saveAs(file);
    return { file, name: download.suggestedFilename() };
  };
  for (const e of [entry, proto]) {
    const { file, name } = await exported(e);
    // The design with its name, its own limits and the table's resolution.
    assert.deepEqual(JSON.parse(readFileSync(file, "utf8")), {
      format: FORMAT,
      name: e.name,
      design: e.design,
      limits: e.limits,
      workspace: PAGE_RESOLUTION,
    });
    const command = await page.textContent("#saved-status code");
    assert.equal(command, `vertebra compare --no-presets --design-file=${name} --max-work=1e9`);
    const out = cliJson(cliArgs(file));
    const page0 = (await rows(page)).find((r) => r.name === e.name).metrics;
    const cli = out.rows[0];
    assert.equal(cli.name, e.name);
    assert.deepEqual(cli.limits, e.limits);
    close(cli.volume_deg3, page0.volumeDeg3, "volume");
    close(cli.so3_fraction, page0.so3Fraction, "so3");
    close(cli.mean_dexterity, page0.meanDexterity, "mean 1/κ");
    close(cli.min_dexterity, page0.minDexterity, "min 1/κ");
    close(cli.min_abs_det_a, page0.minAbsDetA, "min |det A|");
    close(cli.envelope.margin, page0.envelope.margin, "envelope");
    for (const [k, x] of cli.torsion_range.entries()) close(x, page0.torsionRange[k], "torsion");
    for (const [k, x] of cli.joint_ranges.flat().entries())
      close(x, page0.jointRanges.flat()[k], "joints");
    cli.bound_by.forEach((b, k) => {
      assert.equal(b.constraint, page0.boundBy[k].constraint);
      close(b.share, page0.boundBy[k].share, "bound_by");
    });
    assert.equal(cli.slices, page0.slices);
  }
  const { file } = await exported(proto);

  // Imported back: under its file's name (a free one) and its own limits, not the page's.
  await recompared(page, () => page.setInputFiles("#saved-import", file));
  assert.match(
    await page.textContent("#saved-status"),
    /Imported “ortho, rod 1\.1 2” \(with its own limits\)/,
  );
  let table = await rows(page);
  assert.deepEqual(
    table.map((r) => r.name),
    [...PRESETS, entry.name, proto.name, "ortho, rod 1.1 2"],
  );
  assert.deepEqual(table[5].metrics, table[4].metrics);
  const stored = await page.evaluate((k) => JSON.parse(localStorage.getItem(k)), STORAGE_KEY);
  assert.deepEqual(stored.designs[2].limits, proto.limits);
  // A bare design (the older export) takes the current limits and its file's name.
  await recompared(page, () =>
    page.setInputFiles("#saved-import", {
      name: "bare crank.json",
      mimeType: "application/json",
      buffer: Buffer.from(JSON.stringify(entry.design)),
    }),
  );
  assert.match(
    await page.textContent("#saved-status"),
    /Imported “bare crank” \(with the current limits\)/,
  );
  table = await rows(page);
  assert.deepEqual(table.at(-1).metrics, table[3].metrics);

  // Files that are not design files: refused naming the field, nothing added.
  const refused = async (doc, why) => {
    await page.setInputFiles("#saved-import", {
      name: "bad.json",
      mimeType: "application/json",
      buffer: Buffer.from(JSON.stringify(doc)),
    });
    await page.waitForFunction(() =>
      /Not done/.test(document.getElementById("saved-status").textContent),
    );
    assert.match(await page.textContent("#saved-status"), why);
    assert.equal((await savedNames(page)).length, 4);
    await page.evaluate(() => {
      document.getElementById("saved-status").textContent = "";
    });
  };
  const wrapped = JSON.parse(readFileSync(file, "utf8"));
  await refused({ ...entry.design, limits: {} }, /design file format: missing/);
  await refused({ ...wrapped, format: "vertebra-design/9" }, /unsupported version/);
  await refused({ ...wrapped, colour: "red" }, /design file colour: unknown key/);
  await refused(
    { ...wrapped, limits: { ...wrapped.limits, coneLimit: -1 } },
    /design file limits\.coneLimit/,
  );
  assert.deepEqual(problems, []);
  await context.close();
});

test("screenshots: the Compare tab with saved rows at 1366×768, 390×844 touch and in a 640×520 iframe", async () => {
  const text = storeText(twoSaved());
  const seed = ([k, t]) => {
    if (localStorage.getItem(k) === null) localStorage.setItem(k, t);
  };
  const sizes = {
    laptop: { viewport: { width: 1366, height: 768 } },
    phone: { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true },
  };
  for (const [name, options] of Object.entries(sizes)) {
    const context = await env.browser.newContext(options);
    await context.addInitScript(seed, [STORAGE_KEY, text]);
    const page = await context.newPage();
    const problems = [];
    page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
    await page.goto(`${env.url}?play=0&tab=compare`);
    await compared(page);
    assert.equal((await rows(page)).length, 5);
    const wide = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(wide <= options.viewport.width, `${name}: the page is ${wide} px wide`);
    await page.locator("#compare-table").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(screenshots, `saved-compare-${name}.png`), scale: "css" });
    await page.locator("#compare-overlay").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(screenshots, `saved-overlay-${name}.png`), scale: "css" });
    // The saved block after an export (its command shown): text ≥ 12 px (11.5 as
    // screens.test.mjs), targets ≥ 24 px, on touch ≥ 44 px.
    await Promise.all([
      page.waitForEvent("download"),
      page.click("#saved-list li:first-child button[data-action='export']"),
    ]);
    await page.locator("#saved-list").scrollIntoViewIfNeeded();
    await page.screenshot({ path: join(screenshots, `saved-list-${name}.png`), scale: "css" });
    const least = options.hasTouch ? 43.5 : 23.5;
    const measure = (selector) =>
      page.$$eval(selector, (es) =>
        es.map((e) => ({
          what: e.id || e.getAttribute("aria-label") || e.textContent.trim().slice(0, 30),
          height: e.getBoundingClientRect().height,
          font: Number.parseFloat(getComputedStyle(e).fontSize),
        })),
      );
    const targets = await measure(
      ".saved-block button, .saved-block input[type='text'], .file-button, #compare-table .link-button",
    );
    const texts = await measure(".own-limits, #saved-status code, .saved-block .explain code");
    // Save, the name box, Import; per saved design its name, Load, Export, Delete; 2 row names.
    assert.equal(targets.length, 3 + 2 * 4 + 2, JSON.stringify(targets));
    assert.equal(texts.length, 3, JSON.stringify(texts));
    for (const { what, height } of targets)
      assert.ok(height >= least, `${name}: ${what} is ${height} px high`);
    for (const { what, font } of [...targets, ...texts])
      assert.ok(font >= 11.5, `${name}: ${what} text is ${font} px`);
    assert.deepEqual(problems, []);
    await context.close();
  }
  // In a 640×520 iframe of a page of the same site (an iframe of another site has no
  // storage in Chromium: there the page says so, below).
  const context = await env.browser.newContext({ viewport: { width: 700, height: 560 } });
  await context.addInitScript(seed, [STORAGE_KEY, text]);
  const page = await context.newPage();
  const problems = [];
  page.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  const frameTag = `<iframe id="f" src="${env.url}?embed=1&tab=compare&play=0" width="640" height="520"></iframe>`;
  const host = new URL("embedding-page.html", env.url).href;
  await page.route(host, (r) => r.fulfill({ contentType: "text/html", body: frameTag }));
  await page.goto(host);
  let frame = await (await page.$("#f")).contentFrame();
  await frame.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  assert.equal((await rows(frame)).length, 5);
  const m = await frame.evaluate(() => ({
    sw: document.documentElement.scrollWidth,
    cw: document.documentElement.clientWidth,
  }));
  assert.ok(m.sw <= m.cw, `the frame scrolls sideways: ${JSON.stringify(m)}`);
  await frame.locator("#compare-table").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(screenshots, "saved-compare-iframe.png") });
  await frame.locator("#saved-list").scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(screenshots, "saved-list-iframe.png") });
  // Another site's iframe: localStorage throws; one message, the presets compared, saving
  // refused in words.
  await context.close();
  const other = await env.browser.newContext({ viewport: { width: 700, height: 560 } });
  const blank = await other.newPage();
  blank.on("console", (m) => m.type() === "error" && problems.push(m.text()));
  blank.on("pageerror", (e) => problems.push(e.message));
  await blank.setContent(frameTag);
  frame = await (await blank.$("#f")).contentFrame();
  await frame.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  assert.match(await frame.textContent("#saved-status"), /storage cannot be read/);
  assert.equal((await rows(frame)).length, 3);
  await frame.click("#saved-save");
  assert.match(
    await frame.textContent("#saved-status"),
    /Not done: saved designs: cannot be stored/,
  );
  assert.deepEqual(problems, []);
  await other.close();
});

test("a design saved in another tab of the page appears in this one's list and table", async () => {
  const { page, problems, context } = await openSeeded(storeText([twoSaved()[0]]));
  await compared(page);
  const other = await context.newPage();
  await other.goto(`${env.url}?play=0&tab=compare`);
  await other.waitForSelector("body[data-compare='done']", { timeout: 120000 });
  // The seed runs in every new document: the other tab starts from the same one entry.
  await other.fill("#saved-name", "from the other tab");
  await recompared(page, () => other.click("#saved-save"));
  assert.deepEqual(await savedNames(page), ["long crank 0.85", "from the other tab"]);
  assert.deepEqual(
    (await rows(page)).map((r) => r.name),
    [...PRESETS, "long crank 0.85", "from the other tab"],
  );
  assert.deepEqual(problems, []);
  await context.close();
});
