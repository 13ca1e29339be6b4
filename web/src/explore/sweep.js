// @ts-check
// The sweep (issue 14 item 3): one design or limit parameter across a range around a base
// design (the current design, a preset under the current limits, or a saved design under its
// own limits), every step's design measured in one of two workers; the chosen metric as a
// curve, the base design's value marked (and its step, when the range holds it), steps whose
// design cannot be built shown as gaps with their reason; a click on a point loads that
// step's design and limits.

import { tickLabels, ticks } from "../ticks.js";
import * as api from "./api.js";
import { num, svgEl } from "./chart.js";

const H = 300;
const PAD = { left: 64, right: 16, top: 16, bottom: 44 };

/** A first range for a parameter around its current value (page units). */
function defaultRange(param, v) {
  if (param.name === "coneLimit") return [Math.max(5, v - 20), Math.min(90, v + 20)];
  if (param.name === "kneeConeRotation") return [-30, 30];
  if (param.name === "singularityMargin") return [0, 0.2];
  if (param.name === "rodClearance") return [0, 0.3];
  if (param.limit) return [v - 0.3, v + 0.3];
  if (/(^|\.)[abc]$/.test(param.name)) return [v - 0.5, v + 0.5];
  return [v * 0.7, v * 1.3];
}

const round = (v) => Number(v.toPrecision(4));

/**
 * A first [from, to] for parameter `p` around its value in `design` under `limits` (page
 * units, 4 digits): a sweep's range, and a search's bounds.
 */
export function firstRange(design, limits, p) {
  const plan = api.sweepPlan(design, limits, { param: p.name, from: 0, to: 0, steps: 1 });
  return defaultRange(p, api.paramToUi(p, plan.baseValue)).map(round);
}

/** The base-design choice's value of the current design. */
const CURRENT = "current";

/** The step of `values` at the base value (within 1e-9 relative), or -1. @param {number[]} values @param {number} base */
export function baseStep(values, base) {
  const tol = 1e-9 * Math.max(1, Math.abs(base));
  let best = -1;
  values.forEach((v, k) => {
    if (
      Math.abs(v - base) <= tol &&
      (best < 0 || Math.abs(v - base) < Math.abs(values[best] - base))
    )
      best = k;
  });
  return best;
}

export class SweepPanel {
  /**
   * @param {any} app the page (kin, loadDesign)
   * @param {any} root where the block is appended
   * @param {any} pool
   * @param {any} catalog
   * @param {{ entries: import("./saved-store.js").Saved[] }} [saved] the saved designs
   */
  constructor(app, root, pool, catalog, saved = { entries: [] }) {
    this.app = app;
    this.pool = pool;
    this.params = catalog.params;
    this.saved = saved;
    const options = (list) => list.map(([v, t]) => `<option value="${v}">${t}</option>`).join("");
    root.insertAdjacentHTML(
      "beforeend",
      `<section class="explore-block" aria-labelledby="sweep-title">
        <h3 id="sweep-title">Sweep a parameter</h3>
        <div class="explore-row">
          <label>around <select id="sweep-base"></select></label>
          <label>parameter <select id="sweep-param">${options(
            this.params.map((p) => [p.name, p.angle ? `${p.name} (°)` : p.name]),
          )}</select></label>
          <label>from <input id="sweep-from" type="number" step="any" /></label>
          <label>to <input id="sweep-to" type="number" step="any" /></label>
          <label>steps <input id="sweep-steps" type="number" min="2" max="101" step="1" value="11" /></label>
        </div>
        <div class="explore-row">
          <label>curve <select id="sweep-metric">${options(
            Object.entries(api.METRICS).map(([k, m]) => [k, m.label]),
          )}</select></label>
          <button type="button" id="sweep-run">Sweep</button>
          <button type="button" id="sweep-cancel" disabled>Cancel</button>
          <progress id="sweep-progress" max="1" value="0"></progress>
          <span id="sweep-status" role="status"></span>
        </div>
        <svg id="sweep-chart" class="sweep-chart" viewBox="0 0 640 ${H}" role="img"
          aria-label="The chosen metric against the swept parameter"></svg>
        <ul id="sweep-gaps" class="sweep-gaps"></ul>
        <p class="explain">Each step is the base design and its limits with one parameter
          changed (a, b, c move both pivots as Eq. 1 places them; leg1.… one leg), measured as
          <code>vertebra sweep</code> does (90 rays, 2° slices). The base is the current design,
          a preset under the current limits (<code>--design NAME</code>), or a saved design
          under its own limits (<code>--design-file</code> its exported file, with
          <code>--rays 90 --torsion-step-deg 2 --star-scan-step-deg 0</code>: the file carries
          the table's resolution). The dashed line is the base design's value, its step ringed
          when the range holds it; a cross on the axis is a step whose design cannot be built,
          with its reason. Click or press Enter on a point to load its design.</p>
      </section>`,
    );
    const $ = (id) => root.querySelector(`#${id}`);
    this.el = {
      base: $("sweep-base"),
      param: $("sweep-param"),
      from: $("sweep-from"),
      to: $("sweep-to"),
      steps: $("sweep-steps"),
      metric: $("sweep-metric"),
      run: $("sweep-run"),
      cancel: $("sweep-cancel"),
      progress: $("sweep-progress"),
      status: $("sweep-status"),
      chart: $("sweep-chart"),
      gaps: $("sweep-gaps"),
    };
    this.el.param.value = "c";
    this.el.param.addEventListener("change", () => this.resetRange());
    this.refreshBases();
    this.el.base.addEventListener("change", () => this.resetRange());
    this.el.metric.value = "volume";
    this.el.metric.addEventListener("change", () => this.draw());
    this.el.run.addEventListener("click", () => this.run());
    this.el.cancel.addEventListener("click", () => this.cancel("cancelled"));
  }

  param() {
    return this.params.find((p) => p.name === this.el.param.value);
  }

  /** The choices of base design: the current one, each preset, each saved design (kept when still there). */
  refreshBases() {
    const select = this.el.base;
    const was = select.value || CURRENT;
    const option = (value, text) => {
      const o = document.createElement("option");
      o.value = value;
      o.textContent = text;
      return o;
    };
    const saved = this.saved.entries.map((e) => option(`saved:${e.name}`, `saved: ${e.name}`));
    select.replaceChildren(
      option(CURRENT, "the current design"),
      ...this.app.kin.presetNames.map((n) => option(`preset:${n}`, `${n} (current limits)`)),
      ...saved,
    );
    const still = [...select.options].some((o) => o.value === was);
    select.value = still ? was : CURRENT;
    if (!still && was !== CURRENT && this.el.from) this.resetRange();
  }

  /**
   * The base design and limits chosen, with its name on the chart.
   * @returns {{ design: any, limits: any, label: string }}
   */
  base() {
    const { kin } = this.app;
    const v = this.el.base.value;
    if (v.startsWith("preset:")) {
      const name = v.slice("preset:".length);
      return { design: api.presetDesign(name), limits: kin.limits, label: name };
    }
    if (v.startsWith("saved:")) {
      const e = this.saved.entries.find((s) => `saved:${s.name}` === v);
      if (e) return { design: e.design, limits: e.limits, label: e.name };
    }
    return { design: kin.design, limits: kin.limits, label: "current" };
  }

  resetRange() {
    const { design, limits } = this.base();
    const [lo, hi] = firstRange(design, limits, this.param());
    this.el.from.value = String(lo);
    this.el.to.value = String(hi);
  }

  cancel(why) {
    this.pool.cancel();
    document.body.dataset.sweep = "cancelled";
    this.el.cancel.disabled = true;
    this.el.status.textContent = why;
  }

  run() {
    const base = this.base();
    const p = this.param();
    if (this.el.from.value === "") this.resetRange();
    const spec = {
      param: p.name,
      from: api.paramFromUi(p, Number(this.el.from.value)),
      to: api.paramFromUi(p, Number(this.el.to.value)),
      steps: Number(this.el.steps.value),
    };
    let plan;
    try {
      if (spec.steps > 101) throw new Error("steps: at most 101 on this page");
      plan = api.sweepPlan(base.design, base.limits, spec);
    } catch (error) {
      this.el.status.textContent = `Rejected: ${error.message ?? error}`;
      return;
    }
    this.sweep = {
      param: p,
      plan,
      points: [],
      base: api.paramToUi(p, plan.baseValue),
      baseStep: baseStep(plan.values, plan.baseValue),
      label: base.label,
    };
    const n = plan.values.length;
    const steps = plan.values.map((v, k) => [k, v]);
    const messages = [0, 1]
      .map((w) => steps.filter(([k]) => k % 2 === w))
      .filter((s) => s.length)
      .map((s) => ({
        type: "sweep",
        design: base.design,
        limits: base.limits,
        param: p.name,
        steps: s,
        options: api.SWEEP_OPTIONS,
      }));
    this.el.cancel.disabled = false;
    this.el.status.textContent = `0 of ${n} steps`;
    this.el.progress.value = 0;
    document.body.dataset.sweep = "running";
    const started = performance.now();
    this.draw();
    this.pool.run(messages, (data) => {
      if (data.type === "point") {
        this.sweep.points[data.index] = data.point;
        const done = this.sweep.points.filter(Boolean).length;
        this.el.progress.value = done / n;
        this.el.status.textContent = `${done} of ${n} steps`;
        this.draw();
      } else if (data.type === "error") {
        this.cancel(`failed: ${data.message}`);
        document.body.dataset.sweep = "failed";
      } else if (data.finished) {
        this.el.cancel.disabled = true;
        const s = ((performance.now() - started) / 1000).toFixed(1);
        this.el.status.textContent = `${n} steps in ${s} s (two workers)`;
        document.body.dataset.sweep = "done";
      }
    });
  }

  /** The curve of the chosen metric over the steps done so far. */
  draw() {
    const svg = this.el.chart;
    svg.replaceChildren();
    // As wide as drawn (so its 13-unit labels are 13 px on every screen).
    const W = Math.max(320, Math.round(svg.getBoundingClientRect().width) || 640);
    svg.setAttribute("viewBox", `0 0 ${W} ${H}`);
    this.el.gaps.replaceChildren();
    if (!this.sweep) return;
    const { param, plan, points, base, label } = this.sweep;
    const metric = api.METRICS[this.el.metric.value];
    const xs = plan.values.map((v) => api.paramToUi(param, v));
    const ys = points.map((p) => (p?.metrics ? metric.value(p.metrics) : null));
    const known = ys.filter((y) => y !== null && Number.isFinite(y));
    let [x0, x1] = [Math.min(...xs, base), Math.max(...xs, base)];
    if (x0 === x1) [x0, x1] = [x0 - 1, x1 + 1];
    let [y0, y1] = known.length ? [Math.min(...known), Math.max(...known)] : [0, 1];
    if (y0 === y1) [y0, y1] = [y0 - 1, y1 + 1];
    const pad = (y1 - y0) * 0.08;
    [y0, y1] = [y0 - pad, y1 + pad];
    const X = (x) => PAD.left + ((x - x0) / (x1 - x0)) * (W - PAD.left - PAD.right);
    const Y = (y) => H - PAD.bottom - ((y - y0) / (y1 - y0)) * (H - PAD.top - PAD.bottom);
    const axis = { stroke: "#5b5b60", "stroke-width": 1 };
    svgEl(
      "path",
      { d: `M${PAD.left} ${PAD.top}V${H - PAD.bottom}H${W - PAD.right}`, fill: "none", ...axis },
      svg,
    );
    // One axis's ticks: a mark and its label at each, `place` saying where for tick value t.
    const drawTicks = (values, cls, place) =>
      tickLabels(values).forEach((label, i) => {
        const { mark, x, y, anchor } = place(values[i]);
        svgEl("path", { d: mark, ...axis }, svg);
        const text = { class: cls, x, y, "font-size": 13, "text-anchor": anchor };
        svgEl("text", text, svg).textContent = label;
      });
    drawTicks(ticks(x0, x1), "tick-x", (t) => ({
      mark: `M${X(t)} ${H - PAD.bottom}v5`,
      x: X(t),
      y: H - PAD.bottom + 18,
      anchor: "middle",
    }));
    drawTicks(ticks(y0, y1), "tick-y", (t) => ({
      mark: `M${PAD.left - 5} ${Y(t)}h5`,
      x: PAD.left - 8,
      y: Y(t) + 4,
      anchor: "end",
    }));
    svgEl(
      "text",
      { x: (PAD.left + W - PAD.right) / 2, y: H - 6, "font-size": 13, "text-anchor": "middle" },
      svg,
    ).textContent = param.angle ? `${param.name} (°)` : param.name;
    svgEl("text", { x: PAD.left + 4, y: PAD.top + 12, "font-size": 13 }, svg).textContent =
      metric.label;
    // A value marked by a vertical line and its tag, right of the line, or left of it when it
    // has no room there, and never past the chart's edges (measured once drawn; 0 in a hidden
    // tab).
    const marker = (x, text, title, line) => {
      svgEl("path", { d: `M${X(x)} ${PAD.top}V${H - PAD.bottom}`, ...line }, svg);
      const tag = svgEl(
        "text",
        { x: X(x) + 4, y: H - PAD.bottom - 6, "font-size": 12, fill: "#a04000" },
        svg,
      );
      tag.textContent = text;
      const len = tag.getComputedTextLength();
      if (X(x) + 4 + len > W - 2) {
        const left = X(x) - 4 - len;
        tag.setAttribute("x", String(left >= 2 ? left : Math.max(2, W - 2 - len)));
      }
      svgEl("title", {}, tag).textContent = title;
    };
    // The base design's value; once a point is loaded, the current design is that point.
    const loaded = points[this.sweep.loaded ?? -1]?.design ? this.sweep.loaded : undefined;
    const dashed = { stroke: "#d55e00", "stroke-dasharray": "5 4", "data-base": base };
    // The base's name cut to 28 characters.
    const name = [...label].length > 28 ? `${[...label].slice(0, 27).join("")}…` : label;
    if (label !== "current") marker(base, `base: ${name}`, label, dashed);
    else if (loaded === undefined) marker(base, "current", "the current design", dashed);
    else marker(base, "base", "the sweep's base: the design current when it ran", dashed);
    if (loaded !== undefined)
      marker(xs[loaded], "current", "the current design (loaded from this sweep)", {
        stroke: "#d55e00",
        "stroke-width": 2,
        "data-current": xs[loaded],
      });
    // The curve, broken at every gap or undefined value.
    let run = [];
    const flush = () => {
      if (run.length > 1)
        svgEl(
          "polyline",
          { points: run.join(" "), fill: "none", stroke: "#0072b2", "stroke-width": 2 },
          svg,
        );
      run = [];
    };
    xs.forEach((x, k) => {
      const y = ys[k];
      if (y === null || !Number.isFinite(y)) flush();
      else run.push(`${X(x).toFixed(1)},${Y(y).toFixed(1)}`);
    });
    flush();
    let drawn = 0;
    let gaps = 0;
    xs.forEach((x, k) => {
      const p = points[k];
      if (!p) return;
      if (p.gap) {
        gaps += 1;
        const g = svgEl(
          "path",
          {
            d: `M${X(x) - 5} ${H - PAD.bottom - 5}l10 10m0 -10l-10 10`,
            stroke: "#c0152a",
            "stroke-width": 2,
            "data-gap": k,
          },
          svg,
        );
        svgEl("title", {}, g).textContent = `${param.name} = ${num(x)}: ${p.gap.reason}`;
        const li = document.createElement("li");
        li.textContent = `gap at ${param.name} = ${num(x)}: ${p.gap.reason}`;
        this.el.gaps.append(li);
        return;
      }
      const y = ys[k];
      if (y === null || !Number.isFinite(y)) return;
      drawn += 1;
      const isBase = k === this.sweep.baseStep;
      const isCurrent = k === loaded;
      const c = svgEl(
        "circle",
        {
          cx: X(x),
          cy: Y(y),
          r: isBase || isCurrent ? 8 : 6,
          fill: "#0072b2",
          tabindex: 0,
          role: "button",
          class: `sweep-point${isBase ? " sweep-base" : ""}${isCurrent ? " sweep-current" : ""}`,
          "data-index": k,
          "aria-label": `load the design at ${param.name} = ${num(x)} (${metric.label} ${num(y)})${isBase ? ", the base design" : ""}`,
        },
        svg,
      );
      // The base step's numbers, for a reader (and the tests) to compare with its row.
      if (isBase) c.dataset.metrics = JSON.stringify(p.metrics);
      svgEl("title", {}, c).textContent =
        `${param.name} = ${num(x)}: ${metric.label} ${num(y)} — click to load`;
      const load = () => this.load(k);
      c.addEventListener("click", load);
      c.addEventListener("keydown", (e) => {
        if (e.key === "Enter" || e.key === " ") load();
      });
    });
    svg.dataset.points = String(drawn);
    svg.dataset.baseStep = String(this.sweep.baseStep);
    svg.dataset.current = loaded === undefined ? "" : String(loaded);
    svg.dataset.gaps = String(gaps);
  }

  load(k) {
    const p = this.sweep.points[k];
    if (!p?.design) return;
    this.app.loadDesign(p.design, p.limits);
    this.sweep.loaded = k;
    this.draw();
    this.el.status.textContent = `loaded the design at ${this.sweep.param.name} = ${num(api.paramToUi(this.sweep.param, p.value))}`;
    document.body.dataset.sweepLoaded = String(k);
  }
}
