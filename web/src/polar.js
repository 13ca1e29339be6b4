// The tilt-and-torsion cross-section as SVG (the paper's Figs. 4, 19, 20): the polar plane
// (x, y) = (tilt cos azimuth, tilt sin azimuth) for one torsion, in degrees.

import { drawLoci, lociLegendItems, lociLegendKey, lociNotes } from "./loci.js";
import { CONSTRAINT_STYLE, constraintLabel } from "./palette.js";
import { diverging, viridis } from "./ramps.js";

const NS = "http://www.w3.org/2000/svg";
const SIZE = 600;
const HALF = SIZE / 2;
const PAD = 34;

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

const f2 = (x) => x.toFixed(2);

export class PolarPlot {
  constructor(container, legend) {
    this.legend = legend;
    this.svg = el("svg", {
      xmlns: NS,
      viewBox: `0 0 ${SIZE} ${SIZE}`,
      role: "img",
      "aria-label": "Tilt-and-torsion cross-section of the workspace",
      id: "polar-svg",
    });
    container.append(this.svg);
    this.radius = 60;
    this.layers = {};
    const defs = el("defs", {}, this.svg);
    const clip = el("clipPath", { id: "polar-clip" }, defs);
    this.clipCircle = el("circle", { cx: HALF, cy: HALF, r: HALF - PAD }, clip);
    for (const name of ["background", "overlay", "grid", "loci", "boundary", "mirror", "marks"]) {
      this.layers[name] = el("g", { class: `layer-${name}` }, this.svg);
    }
    this.layers.overlay.setAttribute("clip-path", "url(#polar-clip)");
    this.layers.overlay.setAttribute("opacity", "0.55");
    this.layers.loci.setAttribute("clip-path", "url(#polar-clip)");
    this.svg.addEventListener("click", (e) => this.click(e));
    this.onPick = () => {};
    this.drawGrid();
  }

  scale() {
    return (HALF - PAD) / this.radius;
  }

  /** Polar-plane degrees to SVG pixels (y up). */
  toPx(x, y) {
    const s = this.scale();
    return [HALF + x * s, HALF - y * s];
  }

  drawGrid() {
    const g = this.layers.grid;
    g.replaceChildren();
    el("rect", { x: 0, y: 0, width: SIZE, height: SIZE, fill: "#ffffff" }, this.layers.background);
    const s = this.scale();
    const step = this.radius > 60 ? 20 : 10;
    for (let r = step; r <= this.radius + 1e-9; r += step) {
      el("circle", { cx: HALF, cy: HALF, r: f2(r * s), fill: "none", stroke: "#d9d5cc" }, g);
      if (r > this.radius - step / 2) continue; // the outer ring meets the spoke labels
      // Ring labels along the 15° direction, clear of the spoke labels.
      const t = el(
        "text",
        {
          x: f2(HALF + r * s * Math.cos(0.26) + 2),
          y: f2(HALF - r * s * Math.sin(0.26) - 2),
          "font-size": 11,
          fill: "#6b6b70",
        },
        g,
      );
      t.textContent = `${r}°`;
    }
    for (let a = 0; a < 360; a += 30) {
      const c = Math.cos((a * Math.PI) / 180);
      const sn = Math.sin((a * Math.PI) / 180);
      const R = this.radius * s;
      el(
        "line",
        {
          x1: HALF,
          y1: HALF,
          x2: f2(HALF + R * c),
          y2: f2(HALF - R * sn),
          stroke: "#ebe8e1",
        },
        g,
      );
      const t = el(
        "text",
        {
          x: f2(HALF + (R + 16) * c),
          y: f2(HALF - (R + 16) * sn + 4),
          "font-size": 11,
          "text-anchor": "middle",
          fill: "#6b6b70",
        },
        g,
      );
      t.textContent = `${a}°`;
    }
    const title = el("text", { x: 10, y: 20, "font-size": 14, fill: "#1d1d1f" }, g);
    title.setAttribute("id", "polar-title");
    this.title = title;
  }

  /** Sets the plot radius (degrees of tilt) so the slices fit. */
  fit(maxTilt) {
    const r = Math.max(30, Math.ceil((maxTilt * 1.1) / 10) * 10);
    if (r === this.radius) return false;
    this.radius = r;
    this.clipCircle.setAttribute("r", HALF - PAD);
    this.drawGrid();
    return true;
  }

  /** A slice's boundary: consecutive rays with the same stopping constraint share a polyline. */
  drawBoundary(slice, layer, { dashed = false, mono = null } = {}) {
    layer.replaceChildren();
    if (!slice || slice.points.length < 2) return;
    const pts = slice.points;
    const n = pts.length;
    let k = 0;
    while (k < n) {
      const bound = pts[k].bound;
      const run = [pts[k]];
      let m = k + 1;
      while (m < n && pts[m].bound === bound) run.push(pts[m++]);
      run.push(pts[m % n]);
      const style = CONSTRAINT_STYLE[bound] ?? CONSTRAINT_STYLE.none;
      const line = el(
        "polyline",
        {
          points: run.map((p) => this.toPx(p.x, p.y).map(f2).join(",")).join(" "),
          fill: "none",
          stroke: mono ?? style.color,
          "stroke-width": dashed ? 1.3 : 3.6,
          "stroke-linejoin": "round",
          "stroke-dasharray": dashed ? "6 4" : (style.dash ?? "none"),
          "data-constraint": bound ?? "none",
        },
        layer,
      );
      el("title", {}, line).textContent = dashed
        ? `mirror of the −ψ slice (azimuth → 180° − azimuth)`
        : `boundary set by ${constraintLabel(bound)}`;
      k = m;
    }
  }

  drawOverlay(map, kind) {
    const g = this.layers.overlay;
    g.replaceChildren();
    const loci = this.layers.loci;
    loci.replaceChildren();
    lociNotes(this.svg).replaceChildren();
    if (!map) return;
    if (kind !== "none") {
      // One raster image of nx × ny cells (cheaper to repaint than thousands of rects; the
      // exported SVG embeds it as a PNG data URL).
      const values = map[kind];
      let maxAbs = 0;
      if (kind === "detA") {
        for (const v of values) if (Number.isFinite(v)) maxAbs = Math.max(maxAbs, Math.abs(v));
      }
      const canvas = document.createElement("canvas");
      canvas.width = map.nx;
      canvas.height = map.ny;
      const ctx = canvas.getContext("2d");
      for (let j = 0; j < map.ny; j++) {
        for (let i = 0; i < map.nx; i++) {
          const v = values[j * map.nx + i];
          if (!Number.isFinite(v)) continue;
          ctx.fillStyle = kind === "detA" ? diverging(v / (maxAbs || 1)) : viridis(v);
          ctx.fillRect(i, map.ny - 1 - j, 1, 1); // row j grows with y, image rows grow down
        }
      }
      const [left, top] = this.toPx(map.x0 - map.dx / 2, map.y0 + (map.ny - 0.5) * map.dy);
      const [right, bottom] = this.toPx(map.x0 + (map.nx - 0.5) * map.dx, map.y0 - map.dy / 2);
      el(
        "image",
        {
          href: canvas.toDataURL("image/png"),
          x: f2(left),
          y: f2(top),
          width: f2(right - left),
          height: f2(bottom - top),
          preserveAspectRatio: "none",
          "data-overlay": kind,
        },
        g,
      );
    }
    // det A = 0 and det B = 0 as the core traces them (web/src/loci.js).
    drawLoci(loci, lociNotes(this.svg), map.loci, (x, y) => this.toPx(x, y), this.radius);
  }

  /**
   * Redraws. `slice` and `mirror` are {torsion, center, points: [{x, y, bound}]} in degrees;
   * `pose` is the current {x, y} (degrees) or null.
   */
  draw({ slice, mirror, map, overlay, pose, torsion }) {
    const all = [...(slice?.points ?? []), ...(mirror?.points ?? [])];
    const refit = this.fit(
      Math.max(0, ...all.map((p) => Math.hypot(p.x, p.y)), pose ? Math.hypot(pose.x, pose.y) : 0),
    );
    if (map !== undefined) this.overlayState = { map, overlay };
    // A new radius moves every cell: redraw the last map at the new scale.
    if (map !== undefined || refit) {
      this.drawOverlay(this.overlayState?.map, this.overlayState?.overlay);
    }
    this.drawBoundary(slice, this.layers.boundary);
    this.drawBoundary(mirror, this.layers.mirror, { dashed: true, mono: "#1d1d1f" });
    this.title.textContent = slice
      ? `torsion ψ = ${torsion.toFixed(1)}°${slice.starShaped ? "" : " (not star-shaped from its centre)"}`
      : `torsion ψ = ${torsion.toFixed(1)}°: no valid orientation at this torsion`;
    this.drawMarks(slice, pose);
    this.svg.dataset.torsion = torsion.toFixed(3);
    this.svg.dataset.radius = String(this.radius);
    this.svg.dataset.center = slice ? slice.center.join(",") : "";
    this.svg.dataset.revision = String((Number(this.svg.dataset.revision) || 0) + 1);
    this.drawLegend(slice);
  }

  drawMarks(slice, pose) {
    const g = this.layers.marks;
    g.replaceChildren();
    if (slice) {
      const [cx, cy] = this.toPx(slice.center[0], slice.center[1]);
      el(
        "path",
        {
          d: `M${f2(cx - 6)} ${f2(cy)}h12M${f2(cx)} ${f2(cy - 6)}v12`,
          stroke: "#5b5b60",
          "stroke-width": 1.5,
        },
        g,
      );
    }
    if (pose) {
      const [px, py] = this.toPx(pose.x, pose.y);
      const c = el(
        "circle",
        {
          cx: f2(px),
          cy: f2(py),
          r: 7,
          fill: "#d55e00",
          stroke: "#ffffff",
          "stroke-width": 2,
          id: "polar-pose",
        },
        g,
      );
      el("title", {}, c).textContent = "current pose";
    }
  }

  drawLegend(slice) {
    const present = new Set((slice?.points ?? []).map((p) => p.bound ?? "none"));
    // Rebuilt only when what it lists changes.
    const loci = this.overlayState?.map?.loci;
    const key = `${[...present].sort().join()}|${this.overlayState?.overlay}|${lociLegendKey(loci, this.radius)}`;
    if (key === this.legendKey) return;
    this.legendKey = key;
    const items = [...present].sort().map((name) => {
      const style = CONSTRAINT_STYLE[name === "none" ? null : name] ?? CONSTRAINT_STYLE.none;
      const span = document.createElement("span");
      span.title = constraintLabel(name === "none" ? null : name);
      const sw = document.createElement("span");
      sw.className = "swatch";
      // The swatch repeats the line's own dash pattern ("on off" in px).
      const [on, off] = (style.dash ?? "").split(" ").map(Number);
      sw.style.background = style.dash
        ? `repeating-linear-gradient(90deg, ${style.color} 0 ${on}px, transparent ${on}px ${on + off}px)`
        : style.color;
      span.append(sw, constraintLabel(name === "none" ? null : name));
      return span;
    });
    const overlay = this.overlayState?.overlay;
    if (overlay && overlay !== "none") {
      const span = document.createElement("span");
      const sw = document.createElement("span");
      sw.className = "swatch";
      sw.style.background =
        overlay === "detA"
          ? `linear-gradient(90deg, ${diverging(-1)}, ${diverging(0)}, ${diverging(1)})`
          : `linear-gradient(90deg, ${[0, 0.25, 0.5, 0.75, 1].map(viridis).join(", ")})`;
      span.append(
        sw,
        overlay === "detA"
          ? "det A: negative … 0 … positive"
          : "1/κ(J⁻¹): 0 singular … 1 isotropic",
      );
      items.push(span);
    }
    items.push(...lociLegendItems(loci, this.radius));
    this.legend.replaceChildren(...items);
  }

  pointFromEvent(e) {
    const rect = this.svg.getBoundingClientRect();
    const sx = ((e.clientX - rect.left) / rect.width) * SIZE;
    const sy = ((e.clientY - rect.top) / rect.height) * SIZE;
    const s = this.scale();
    return { x: (sx - HALF) / s, y: (HALF - sy) / s };
  }

  click(e) {
    const { x, y } = this.pointFromEvent(e);
    this.onPick({ azimuth: (Math.atan2(y, x) * 180) / Math.PI, tilt: Math.hypot(x, y) });
  }

  /** The plot as a standalone SVG document. */
  toSvgText(meta) {
    const clone = this.svg.cloneNode(true);
    clone.setAttribute("width", SIZE);
    clone.setAttribute("height", SIZE);
    const desc = document.createElementNS(NS, "desc");
    desc.textContent = JSON.stringify(meta);
    clone.prepend(desc);
    return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(clone)}`;
  }

  /** The plot rasterised to a PNG blob (2× resolution). */
  async toPngBlob(meta) {
    const url = URL.createObjectURL(new Blob([this.toSvgText(meta)], { type: "image/svg+xml" }));
    try {
      const img = new Image();
      img.src = url;
      await img.decode();
      const canvas = document.createElement("canvas");
      canvas.width = SIZE * 2;
      canvas.height = SIZE * 2;
      canvas.getContext("2d").drawImage(img, 0, 0, canvas.width, canvas.height);
      return await new Promise((ok) => canvas.toBlob(ok, "image/png"));
    } finally {
      URL.revokeObjectURL(url);
    }
  }
}
