// @ts-check
// The swim view's two SVG plots: the chosen vertebra's joint angles over one cycle against the
// joint ranges, and its current orientation on the tilt-and-torsion cross-section of the
// workspace at its torsion (the polar plane of the paper's Figs. 4, 19, 20).

import { toRad } from "../kinematics/units.js";

const NS = "http://www.w3.org/2000/svg";
const JOINT_COLORS = ["#0072b2", "#cc79a7", "#009e73"];
const RED = "#e0182d";

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

const f1 = (x) => x.toFixed(1);

/** θ1, θ2, θ3 of one vertebra over a cycle, with the joint ranges as bands. */
export class JointPlot {
  constructor(container) {
    this.w = 560;
    this.h = 260;
    this.pad = { l: 46, r: 12, t: 24, b: 30 };
    this.svg = el("svg", {
      viewBox: `0 0 ${this.w} ${this.h}`,
      role: "img",
      id: "swim-joints",
      "aria-label": "Joint angles of the chosen vertebra over one cycle",
    });
    container.append(this.svg);
    this.content = el("g", {}, this.svg);
    this.cursor = el(
      "line",
      { stroke: "#1d1d1f", "stroke-width": 1, "stroke-dasharray": "3 3" },
      this.svg,
    );
  }

  /**
   * `cycle` from Swimmer.cycle, vertebra `k`; `ranges` [[min, max] × 3] in degrees (the
   * workspace's joint ranges), or null; `home` the home joints in degrees.
   */
  draw(cycle, k, ranges, home) {
    // The plot is drawn at its size on screen (1 unit = 1 CSS px), so its text is 12 px.
    const shown = this.svg.parentElement?.clientWidth || 0;
    if (shown > 0) {
      this.w = Math.round(Math.min(Math.max(shown, 240), 1000));
      this.svg.setAttribute("viewBox", `0 0 ${this.w} ${this.h}`);
    }
    const g = this.content;
    g.replaceChildren();
    const { n, times, theta, valid, period } = cycle;
    const series = [0, 1, 2].map((j) =>
      Array.from(times, (_, i) => theta[(i * n + k) * 3 + j] - home[j]),
    );
    const bands = ranges?.map((r, j) => [r[0] - home[j], r[1] - home[j]]) ?? null;
    const all = series.flat().filter(Number.isFinite);
    if (bands) all.push(...bands.flat());
    const lo = Math.min(-5, ...all);
    const hi = Math.max(5, ...all);
    const span = hi - lo;
    this.y = (v) =>
      this.pad.t + ((hi + 0.05 * span - v) / (1.1 * span)) * (this.h - this.pad.t - this.pad.b);
    this.x = (t) => this.pad.l + (t / period) * (this.w - this.pad.l - this.pad.r);
    // Axes and grid.
    const step = span > 120 ? 30 : span > 50 ? 15 : span > 20 ? 5 : 2;
    for (let v = Math.ceil((lo - 0.05 * span) / step) * step; v <= hi + 0.05 * span; v += step) {
      el(
        "line",
        {
          x1: this.pad.l,
          x2: this.w - this.pad.r,
          y1: f1(this.y(v)),
          y2: f1(this.y(v)),
          stroke: v === 0 ? "#b5b0a6" : "#ebe8e1",
        },
        g,
      );
      el(
        "text",
        {
          x: this.pad.l - 4,
          y: f1(this.y(v) + 4),
          "font-size": 12,
          "text-anchor": "end",
          fill: "#6b6b70",
        },
        g,
      ).textContent = `${v}°`;
    }
    for (const q of [0, 0.25, 0.5, 0.75, 1]) {
      el(
        "text",
        {
          x: f1(this.x(q * period)),
          y: this.h - 10,
          "font-size": 12,
          "text-anchor": "middle",
          fill: "#6b6b70",
        },
        g,
      ).textContent = `${(q * period).toFixed(2)} s`;
      // The last label ends at the plot's edge instead of being cut by it.
      if (q === 1) g.lastChild.setAttribute("text-anchor", "end");
      if (q === 0) g.lastChild.setAttribute("text-anchor", "start");
    }
    el("text", { x: this.pad.l, y: 15, "font-size": 12, fill: "#1d1d1f" }, g).textContent =
      `vertebra ${k + 1}: θ − θ_home over one cycle`;
    // Joint-range bands (whole workspace) as translucent strips with dashed edges.
    bands?.forEach(([a, b], j) => {
      el(
        "rect",
        {
          x: this.pad.l,
          width: this.w - this.pad.l - this.pad.r,
          y: f1(this.y(b)),
          height: f1(this.y(a) - this.y(b)),
          fill: JOINT_COLORS[j],
          opacity: 0.06,
        },
        g,
      );
      for (const v of [a, b]) {
        el(
          "line",
          {
            x1: this.pad.l,
            x2: this.w - this.pad.r,
            y1: f1(this.y(v)),
            y2: f1(this.y(v)),
            stroke: JOINT_COLORS[j],
            "stroke-dasharray": "6 4",
            "stroke-width": 1,
          },
          g,
        );
      }
    });
    // Invalid instants shaded red.
    const dt = times.length > 1 ? times[1] - times[0] : period;
    times.forEach((t, i) => {
      if (valid[i * n + k]) return;
      el(
        "rect",
        {
          x: f1(this.x(t - dt / 2)),
          width: f1(this.x(dt) - this.x(0)),
          y: this.pad.t,
          height: this.h - this.pad.t - this.pad.b,
          fill: RED,
          opacity: 0.15,
          "data-invalid": i,
        },
        g,
      );
    });
    series.forEach((s, j) => {
      const d = s
        .map((v, i) =>
          Number.isFinite(v)
            ? `${i && Number.isFinite(s[i - 1]) ? "L" : "M"}${f1(this.x(times[i]))} ${f1(this.y(v))}`
            : "",
        )
        .join("");
      const path = el(
        "path",
        {
          d,
          fill: "none",
          stroke: JOINT_COLORS[j],
          // θ1 and θ2 coincide for pure eel yaw on a symmetric design: θ1 wide and light, θ2
          // dashed on top, so both show where they overlap.
          "stroke-width": j === 0 ? 5 : 2.2,
          "stroke-opacity": j === 0 ? 0.55 : 1,
          "stroke-dasharray": j === 1 ? "7 4" : "none",
          "data-joint": j + 1,
        },
        g,
      );
      el("title", {}, path).textContent = `θ${j + 1} − θ${j + 1},home`;
    });
    const legend = el("g", { transform: `translate(${this.w - this.pad.r - 180}, 10)` }, g);
    ["θ₁", "θ₂", "θ₃ (yaw)"].forEach((name, j) => {
      el(
        "line",
        {
          x1: j * 56,
          x2: j * 56 + 14,
          y1: 0,
          y2: 0,
          stroke: JOINT_COLORS[j],
          "stroke-width": j === 0 ? 5 : 2.2,
          "stroke-opacity": j === 0 ? 0.55 : 1,
          "stroke-dasharray": j === 1 ? "4 2" : "none",
        },
        legend,
      );
      el("text", { x: j * 56 + 17, y: 4, "font-size": 12, fill: "#1d1d1f" }, legend).textContent =
        name;
    });
    this.period = period;
  }

  /** Moves the time cursor to t (seconds, folded into the cycle). */
  mark(t) {
    if (!this.x) return;
    const x = f1(this.x(((t % this.period) + this.period) % this.period));
    this.cursor.setAttribute("x1", x);
    this.cursor.setAttribute("x2", x);
    this.cursor.setAttribute("y1", this.pad.t);
    this.cursor.setAttribute("y2", this.h - this.pad.b);
  }
}

/** The slice boundary at the chosen vertebra's torsion and its orientation as a dot. */
export class SectionPlot {
  constructor(container) {
    this.size = 300;
    this.svg = el("svg", {
      viewBox: `0 0 ${this.size} ${this.size}`,
      role: "img",
      id: "swim-section",
      "aria-label": "The chosen vertebra's orientation on its tilt-and-torsion cross-section",
    });
    container.append(this.svg);
    this.radius = 60;
    this.static = el("g", {}, this.svg);
    this.boundary = el(
      "polygon",
      { fill: "#009e7322", stroke: "#009e73", "stroke-width": 2 },
      this.svg,
    );
    this.dot = el(
      "circle",
      { r: 6, fill: "#d55e00", stroke: "#fff", "stroke-width": 2, id: "swim-section-dot" },
      this.svg,
    );
    this.title = el("text", { x: 6, y: 16, "font-size": 12, fill: "#1d1d1f" }, this.svg);
    this.drawGrid();
    new ResizeObserver(() => {
      const shown = this.svg.getBoundingClientRect().width;
      const font = 12 * Math.min(Math.max(shown > 0 ? this.size / shown : 1, 1), 3);
      if (Math.abs(font - this.font) > 0.3) this.drawGrid();
    }).observe(this.svg);
  }

  px(x, y) {
    const s = (this.size / 2 - 18) / this.radius;
    return [this.size / 2 + x * s, this.size / 2 - y * s];
  }

  drawGrid() {
    const g = this.static;
    g.replaceChildren();
    const c = this.size / 2;
    const s = (this.size / 2 - 18) / this.radius;
    const step = this.radius > 60 ? 20 : 10;
    // Labels of 12 CSS px however small the plot is shown.
    const shown = this.svg.getBoundingClientRect().width;
    this.font = 12 * Math.min(Math.max(shown > 0 ? this.size / shown : 1, 1), 3);
    this.title?.setAttribute("font-size", this.font.toFixed(1));
    this.title?.setAttribute("y", (this.font + 4).toFixed(1));
    for (let r = step; r <= this.radius + 1e-9; r += step) {
      el("circle", { cx: c, cy: c, r: f1(r * s), fill: "none", stroke: "#ddd9d0" }, g);
      if (r > this.radius - step / 2) continue; // no label on the outer ring (clipped)
      el(
        "text",
        { x: f1(c + r * s + 2), y: c - 3, "font-size": f1(this.font), fill: "#6b6b70" },
        g,
      ).textContent = `${r}°`;
    }
    el("line", { x1: 10, x2: this.size - 10, y1: c, y2: c, stroke: "#ebe8e1" }, g);
    el("line", { y1: 10, y2: this.size - 10, x1: c, x2: c, stroke: "#ebe8e1" }, g);
  }

  /** A slice from the facade (degrees, points {x, y}) or null. */
  setSlice(slice, torsion) {
    const far = Math.max(30, ...(slice?.points ?? []).map((p) => Math.hypot(p.x, p.y)));
    const radius = Math.ceil((far * 1.05) / 10) * 10;
    if (radius !== this.radius) {
      this.radius = radius;
      this.drawGrid();
    }
    this.boundary.setAttribute(
      "points",
      (slice?.points ?? []).map((p) => this.px(p.x, p.y).map(f1).join(",")).join(" "),
    );
    this.torsion = torsion;
    this.svg.dataset.torsion = torsion.toFixed(2);
  }

  /** The vertebra's orientation: T&T degrees; valid or not. */
  mark(tt, valid, k) {
    const a = toRad(tt.azimuth);
    const [x, y] = this.px(tt.tilt * Math.cos(a), tt.tilt * Math.sin(a));
    this.dot.setAttribute("cx", f1(x));
    this.dot.setAttribute("cy", f1(y));
    this.dot.setAttribute("fill", valid ? "#d55e00" : RED);
    this.title.textContent = `vertebra ${k + 1}: tilt ${tt.tilt.toFixed(1)}°, torsion ${tt.torsion.toFixed(1)}°${valid ? "" : " — outside"}`;
    this.svg.dataset.tilt = tt.tilt.toFixed(3);
  }
}
