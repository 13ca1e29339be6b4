// @ts-check
// The comparison (issue 14 item 2): the paper's three designs, the current design when it is
// a custom one (both under the current limits) and the saved designs (each under its own
// limits, saved.js), measured in two workers (a row each as soon as it is done), as a table;
// and their cross-sections at a chosen torsion drawn over each other.

import { SliderRow } from "../controls.js";
import { constraintLabel } from "../palette.js";
import * as api from "./api.js";
import { num, SERIES, svgEl } from "./chart.js";
import { SavedPanel, SavedStore } from "./saved.js";

/**
 * The k-th design's line: the series colours, solid and dashed in turn, and past the eighth
 * design the same colours dotted and dash-dotted, so no two of the 16 rows look the same.
 */
export function seriesStyle(k) {
  const round = Math.floor(k / SERIES.length) % 2;
  const dash = [
    ["none", "6 3"],
    ["2 3", "10 3 2 3"],
  ][round][k % 2];
  return { color: SERIES[k % SERIES.length], dash };
}

/** A short line in the k-th design's style (the legend's and the table's key). */
function swatch(k) {
  const { color, dash } = seriesStyle(k);
  const svg = svgEl("svg", { class: "series-line", viewBox: "0 0 24 10", "aria-hidden": "true" });
  svgEl(
    "line",
    { x1: 0, y1: 5, x2: 24, y2: 5, stroke: color, "stroke-width": 3, "stroke-dasharray": dash },
    svg,
  );
  return svg;
}

const sameLimits = (a, b) => Object.keys(a).every((k) => Math.abs(a[k] - b[k]) < 1e-12);

const span = (r) => (r ? `[${num(r[0])}°, ${num(r[1])}°]` : "—");

const COLUMNS = [
  ["design", "design"],
  ["torsion", "torsion ψ"],
  ["volume", "volume (deg³)"],
  ["so3", "of SO(3)"],
  ["theta1", "θ₁"],
  ["theta2", "θ₂"],
  ["theta3", "θ₃ − home"],
  ["mean", "mean 1/κ(J⁻¹)"],
  ["min", "min 1/κ(J⁻¹)"],
  ["detA", "min |det A|"],
  ["bound", "bound by"],
];

function cells(name, m) {
  const r = m.jointRanges?.map(api.rangeDeg);
  const fromHome = m.jointRangesFromHome?.map(api.rangeDeg);
  const bound = m.boundBy
    .slice(0, 2)
    .map(
      (b) =>
        `${b.constraint ? constraintLabel(b.constraint) : "none"} ${(100 * b.share).toFixed(0)} %`,
    )
    .join("; ");
  return {
    design: name,
    torsion: span(api.rangeDeg(m.torsionRange)),
    volume: num(m.volumeDeg3),
    so3: `${num(100 * m.so3Fraction)} %`,
    theta1: span(r?.[0]),
    theta2: span(r?.[1]),
    theta3: span(fromHome?.[2]),
    mean: num(m.meanDexterity),
    min: num(m.minDexterity),
    detA: num(m.minAbsDetA),
    bound,
  };
}

export class ComparePanel {
  constructor(app, root, pool) {
    this.app = app;
    this.pool = pool;
    root.insertAdjacentHTML(
      "beforeend",
      `<section class="explore-block" aria-labelledby="compare-title">
        <h3 id="compare-title">The designs side by side</h3>
        <div class="explore-row">
          <button type="button" id="compare-run">Compare</button>
          <progress id="compare-progress" max="1" value="0"></progress>
          <span id="compare-status" role="status"></span>
        </div>
        <div class="table-scroll"><table id="compare-table" class="compare-table">
          <thead><tr>${COLUMNS.map(([, t]) => `<th scope="col">${t}</th>`).join("")}</tr></thead>
          <tbody></tbody>
        </table></div>
        <p class="explain">The presets and the custom design under the limits set in Design
          &amp; limits, each saved design under its own (marked when they differ); at the 3D
          workspace's resolution (360 rays, 1° between slices): torsion and joint ranges as the
          3D workspace and joint space show them; the volume of the workspace in the
          (tilt cos φ, tilt sin φ, ψ) space of Fig. 18 and its share of SO(3) (Haar measure);
          1/κ(J⁻¹) over the workspace (1: isotropic); the least |det A| (distance to a parallel
          singularity); which constraints stop how much of the boundary. A saved design's name
          loads it.</p>
      </section>`,
    );
    this.store = new SavedStore();
    this.saved = new SavedPanel(app, root, this.store);
    app.saveDesign = (name) => this.saved.saveCurrent(name);
    // A saved design added, renamed or deleted: the table follows when in sight.
    this.store.onChange = () => {
      if (root.closest("[hidden]") === null) this.refresh(true);
    };
    root.insertAdjacentHTML(
      "beforeend",
      `<section class="explore-block" aria-labelledby="overlay-title">
        <h3 id="overlay-title">Their cross-sections at one torsion</h3>
        <div class="explore-row" id="overlay-controls"></div>
        <svg id="compare-overlay" class="compare-overlay" viewBox="0 0 360 360" role="img"
          aria-label="The compared designs' cross-sections drawn over each other"></svg>
        <p id="overlay-legend" class="legend"></p>
      </section>`,
    );
    this.table = root.querySelector("#compare-table tbody");
    this.torsion = new SliderRow(root.querySelector("#overlay-controls"), {
      id: "overlay-torsion",
      label: "torsion ψ",
      min: -60,
      max: 60,
      step: 0.5,
    });
    this.torsionDeg = 0;
    this.torsion.set(0);
    this.torsion.onInput = (value) => {
      this.torsionDeg = value;
      this.drawOverlay();
    };
    root.querySelector("#compare-run").addEventListener("click", () => this.run());
  }

  /**
   * The designs compared: the three presets, the current design if it is custom, then the
   * saved ones with their limits.
   */
  designs() {
    const { kin } = this.app;
    /** @type {{name: string, design: any, limits?: any, saved?: boolean}[]} */
    const list = kin.presetNames.map((name) => ({ name, design: presetSpec(name) }));
    if (kin.presetName === "custom") list.push({ name: "custom (current)", design: kin.design });
    for (const e of this.store.entries)
      list.push({ name: e.name, design: e.design, limits: e.limits, saved: true });
    return list;
  }

  /** Compares again if the designs or limits changed since the last run (or when `force`d). */
  refresh(force = false) {
    if (force || this.keyNow() !== this.key) this.run();
  }

  /** What the table depends on: the limits, the custom design, the saved designs. */
  keyNow() {
    const { kin } = this.app;
    return JSON.stringify([
      kin.limits,
      kin.presetName === "custom" && kin.design,
      this.store.entries,
    ]);
  }

  run() {
    const { kin } = this.app;
    const designs = this.designs();
    this.compared = designs;
    this.rows = [];
    this.table.replaceChildren();
    const status = document.getElementById("compare-status");
    const progress = /** @type {HTMLProgressElement} */ (
      document.getElementById("compare-progress")
    );
    this.key = this.keyNow();
    status.textContent = `measuring ${designs.length} designs…`;
    progress.value = 0;
    document.body.dataset.compare = "running";
    this.drawOverlay();
    // One design per worker call, the designs shared between the two workers.
    const messages = [0, 1]
      .map((w) => designs.filter((_, k) => k % 2 === w))
      .filter((h) => h.length)
      .map((h) => ({
        type: "metrics",
        designs: h.map(({ name, design, limits }) => ({ name, design, limits })),
        limits: kin.limits,
        options: api.COMPARE_OPTIONS,
      }));
    const started = performance.now();
    this.pool.run(messages, (data) => {
      if (data.type === "row") {
        this.rows[designs.findIndex((d) => d.name === data.name)] = data.metrics;
        this.fill(designs);
        const n = this.rows.filter(Boolean).length;
        progress.value = n / designs.length;
        status.textContent = `${n} of ${designs.length} designs`;
      } else if (data.type === "error") {
        status.textContent = `failed: ${data.message}`;
        document.body.dataset.compare = "failed";
      } else if (data.finished) {
        const s = ((performance.now() - started) / 1000).toFixed(1);
        status.textContent = `${designs.length} designs in ${s} s`;
        document.body.dataset.compare = "done";
      }
    });
  }

  fill(designs) {
    this.table.replaceChildren();
    designs.forEach((d, k) => {
      const m = this.rows[k];
      if (!m) return;
      const tr = document.createElement("tr");
      tr.dataset.design = d.name;
      // Every number, for the tests that hold the page to the CLI (tests/e2e/saved.test.mjs).
      tr.dataset.metrics = JSON.stringify(m);
      tr.dataset.torsion = JSON.stringify(api.rangeDeg(m.torsionRange));
      tr.dataset.joints = JSON.stringify(m.jointRanges?.map(api.rangeDeg) ?? null);
      const c = cells(d.name, m);
      for (const [key] of COLUMNS) {
        const td = document.createElement(key === "design" ? "th" : "td");
        if (key === "design") {
          td.scope = "row";
          td.append(swatch(k));
        }
        if (key === "design" && d.saved) {
          tr.dataset.saved = "true";
          tr.classList.add("saved-row");
          const b = document.createElement("button");
          b.type = "button";
          b.className = "link-button";
          b.textContent = d.name;
          b.title = "load this saved design and its limits";
          b.addEventListener("click", () => this.loadSaved(d.name));
          td.append(b);
          if (!sameLimits(d.limits, this.app.kin.limits)) {
            const own = document.createElement("span");
            own.className = "own-limits";
            own.textContent = " (own limits)";
            td.append(own);
          }
        } else td.append(c[key]);
        tr.append(td);
      }
      if (d.saved)
        tr.addEventListener("click", (e) => {
          if (!(/** @type {Element} */ (e.target).closest("button"))) this.loadSaved(d.name);
        });
      this.table.append(tr);
    });
  }

  /** Loads a saved design (its row clicked), then compares again: it is the custom row now. */
  loadSaved(name) {
    this.saved.load(name);
    this.refresh();
  }

  /** The compared designs' slices at the chosen torsion, over each other (≈ 1 ms each). */
  drawOverlay() {
    const svg = document.getElementById("compare-overlay");
    const legend = document.getElementById("overlay-legend");
    svg.replaceChildren();
    legend.replaceChildren();
    const designs = this.compared ?? this.designs();
    const torsion = this.torsionDeg;
    const sections = designs.map((d) =>
      api.section(d.design, d.limits ?? this.app.kin.limits, torsion),
    );
    const extent = Math.max(
      20,
      ...sections.flatMap((s) => (s ?? []).map(([x, y]) => Math.hypot(x, y))),
    );
    const r = Math.ceil(extent / 10) * 10;
    const s = 160 / r;
    const px = ([x, y]) => `${(180 + x * s).toFixed(1)},${(180 - y * s).toFixed(1)}`;
    const every = r > 60 ? 30 : 10;
    for (let ring = every; ring <= r; ring += every)
      svgEl("circle", { cx: 180, cy: 180, r: ring * s, fill: "none", stroke: "#dedad2" }, svg);
    svgEl("path", { d: "M20 180H340M180 20V340", stroke: "#b9b2a5" }, svg);
    // Labels of at least 12 px on screen, however small the drawing.
    const k = Math.max(1, 360 / (svg.getBoundingClientRect().width || 360));
    const label = (x, y, anchor, text) => {
      svgEl("text", { x, y, "font-size": 12 * k, "text-anchor": anchor }, svg).textContent = text;
    };
    label(344, 176, "end", `${r}°`);
    label(180, 4 + 12 * k, "middle", `torsion ψ = ${num(torsion)}°`);
    sections.forEach((points, k) => {
      const { color, dash } = seriesStyle(k);
      const item = document.createElement("span");
      item.dataset.legend = designs[k].name;
      item.append(swatch(k), points ? designs[k].name : `${designs[k].name}: no valid orientation`);
      legend.append(item);
      if (!points) return;
      svgEl(
        "polygon",
        {
          points: points.map(px).join(" "),
          fill: "none",
          stroke: color,
          "stroke-width": 2,
          "stroke-dasharray": dash,
          "data-design": designs[k].name,
        },
        svg,
      );
    });
    svg.dataset.torsion = String(torsion);
  }
}

/** A preset's spec without switching the page to it. */
const specs = {};
function presetSpec(name) {
  specs[name] ??= api.presetDesign(name);
  return specs[name];
}
