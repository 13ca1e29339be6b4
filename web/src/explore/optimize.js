// @ts-check
// The search (issue 14 item 4): the design within bounds the reader sets that maximises a
// goal (the core's start points then compass search, `vertebra optimize`), in a worker with
// its progress after every iteration, cancellable; the design found, its metric, how it was
// found, and a button that loads it.

import * as api from "./api.js";
import { num } from "./chart.js";
import { firstRange } from "./sweep.js";

const GOALS = ["torsionRange", "volume", "meanDexterity", "envelopeMargin", "minAbsDetA"];

export class OptimizePanel {
  constructor(app, root, pool, catalog) {
    this.app = app;
    this.pool = pool;
    this.params = catalog.params;
    const opts = (list) => list.map(([v, t]) => `<option value="${v}">${t}</option>`).join("");
    const params = opts(this.params.map((p) => [p.name, p.angle ? `${p.name} (°)` : p.name]));
    const bound = (k) => `<div class="explore-row">
        <label>parameter ${k + 1} <select id="opt-param-${k}">${k ? '<option value="">none</option>' : ""}${params}</select></label>
        <label>min <input id="opt-min-${k}" type="number" step="any" /></label>
        <label>max <input id="opt-max-${k}" type="number" step="any" /></label>
      </div>`;
    root.insertAdjacentHTML(
      "beforeend",
      `<section class="explore-block" aria-labelledby="opt-title">
        <h3 id="opt-title">Find a better design</h3>
        <div class="explore-row">
          <label>maximise <select id="opt-goal">${opts(GOALS.map((g) => [g, api.METRICS[g].label]))}</select></label>
          <label>designs at most <input id="opt-evals" type="number" min="3" max="200" step="1" value="40" /></label>
        </div>
        ${bound(0)}${bound(1)}
        <div class="explore-row">
          <button type="button" id="opt-run">Search</button>
          <button type="button" id="opt-cancel" disabled>Cancel</button>
          <span id="opt-status" role="status"></span>
        </div>
        <dl id="opt-result" class="ranges"></dl>
        <button type="button" id="opt-load" hidden>Load this design</button>
        <p class="explain">From the current design and limits: start points (the current values
          and 5 values across each bound), then a compass search that polls ± a step along each
          parameter and halves the step when nothing improves (as <code>vertebra optimize</code>);
          the result is at least as good as every start point. The swimming-envelope margin is
          how much the paper's ±30° yaw, ±15° pitch, ±4° roll box could grow (0: it just fits).</p>
      </section>`,
    );
    const $ = (id) => root.querySelector(`#${id}`);
    this.el = {
      goal: $("opt-goal"),
      evals: $("opt-evals"),
      run: $("opt-run"),
      cancel: $("opt-cancel"),
      status: $("opt-status"),
      result: $("opt-result"),
      load: $("opt-load"),
      bounds: [0, 1].map((k) => ({
        param: $(`opt-param-${k}`),
        min: $(`opt-min-${k}`),
        max: $(`opt-max-${k}`),
      })),
    };
    this.el.bounds[0].param.value = "coneLimit";
    this.el.bounds[0].min.value = "30";
    this.el.bounds[0].max.value = "60";
    for (const b of this.el.bounds) b.param.addEventListener("change", () => this.firstRange(b));
    this.el.run.addEventListener("click", () => this.run());
    this.el.cancel.addEventListener("click", () => this.stop("cancelled"));
    this.el.load.addEventListener("click", () => {
      const f = this.found;
      if (f?.design) this.app.loadDesign(f.design, f.limits);
    });
  }

  /** A newly chosen parameter's bounds: a first range around its current value (as a sweep's). */
  firstRange(b) {
    const p = this.params.find((q) => q.name === b.param.value);
    if (!p) return;
    const { kin } = this.app;
    const [lo, hi] = firstRange(kin.design, kin.limits, p);
    b.min.value = String(lo);
    b.max.value = String(hi);
  }

  stop(why) {
    this.pool.cancel();
    this.el.cancel.disabled = true;
    this.el.status.textContent = why;
    // No longer running (an error marks it failed after this).
    document.body.dataset.optimize = "cancelled";
  }

  run() {
    const { kin } = this.app;
    const goal = this.el.goal.value;
    const bounds = [];
    for (const b of this.el.bounds) {
      const p = this.params.find((q) => q.name === b.param.value);
      if (!p) continue;
      bounds.push({
        param: p.name,
        min: api.paramFromUi(p, Number(b.min.value)),
        max: api.paramFromUi(p, Number(b.max.value)),
      });
    }
    const spec = { bounds, goal, maxEvaluations: Number(this.el.evals.value) };
    this.found = null;
    this.el.load.hidden = true;
    this.el.result.replaceChildren();
    this.el.cancel.disabled = false;
    this.el.status.textContent = "measuring the start points…";
    document.body.dataset.optimize = "running";
    const message = {
      type: "optimize",
      design: kin.design,
      limits: kin.limits,
      spec,
      options: api.OPTIMIZE_OPTIONS,
    };
    this.pool.run([message], (data) => {
      if (data.type === "step") {
        const s = data.step;
        this.el.status.textContent = `${s.iteration ? `iteration ${s.iteration}` : "start points"}: ${s.evaluations} designs, best ${api.METRICS[goal].label} ${num(api.goalToUi(goal, s.metric))}`;
      } else if (data.type === "found") {
        this.show(goal, bounds, data.found);
      } else if (data.type === "error") {
        this.stop(`Rejected: ${data.message}`);
        document.body.dataset.optimize = "failed";
      } else if (data.finished) {
        this.el.cancel.disabled = true;
        document.body.dataset.optimize = "done";
      }
    });
  }

  show(goal, bounds, f) {
    this.found = f;
    const rows = bounds.map((b, k) => {
      const p = this.params.find((q) => q.name === b.param);
      return [p.angle ? `${p.name} (°)` : p.name, num(api.paramToUi(p, f.values[k]))];
    });
    rows.push([api.METRICS[goal].label, num(api.goalToUi(goal, f.metric))]);
    rows.push([
      "designs measured",
      `${f.evaluations} (${f.iterations} iterations, stopped by ${f.stoppedBy})`,
    ]);
    rows.push(["how", f.method]);
    for (const [k, v] of rows) {
      const dt = document.createElement("dt");
      dt.textContent = k;
      const dd = document.createElement("dd");
      dd.textContent = v;
      this.el.result.append(dt, dd);
    }
    this.el.result.dataset.metric = String(api.goalToUi(goal, f.metric));
    this.el.load.hidden = !f.design;
    this.el.status.textContent = "done";
  }
}
