// @ts-check
// The tilt-and-torsion cross-section as SVG (the paper's Figs. 4, 19, 20): the polar plane
// (x, y) = (tilt cos azimuth, tilt sin azimuth) for one torsion, in degrees.

import { toDeg, toRad } from "./kinematics/units.js";
import { legendItems, MIRROR_STYLE, renderLegendHtml } from "./legend.js";
import { drawLoci, lociPresent } from "./loci.js";
import { overlayImage } from "./overlay.js";
import { CONSTRAINT_STYLE, constraintLabel } from "./palette.js";
import { plotPngBlob, plotSvgText } from "./polar-export.js";

const NS = "http://www.w3.org/2000/svg";
const SIZE = 600;
const HALF = SIZE / 2;
const PAD = 34;
/** The smallest text on screen, in CSS px (labels), and the title's. */
const LABEL_PX = 12;
const TITLE_PX = 14;

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

const f2 = (x) => x.toFixed(2);

/** Two decimals, as the torsion box shows them; never "-0.00". */
export function formatDeg(x) {
  const s = x.toFixed(2);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

export class PolarPlot {
  /**
   * `compact`: a small plot (the design pane's live cross-section) without the ring and spoke
   * labels, the ring spacing in its title instead, its text still ≥ 12 CSS px.
   */
  constructor(container, legend, { id = "polar", compact = false } = {}) {
    this.legend = legend;
    this.id = id;
    this.compact = compact;
    this.svg = el("svg", {
      xmlns: NS,
      viewBox: `0 0 ${SIZE} ${SIZE}`,
      role: "img",
      "aria-label": "Tilt-and-torsion cross-section of the workspace",
      id: `${id}-svg`,
    });
    container.append(this.svg);
    this.radius = 60;
    this.fontScale = 1;
    this.layers = {};
    const defs = el("defs", {}, this.svg);
    const clip = el("clipPath", { id: `${id}-clip` }, defs);
    this.clipCircle = el("circle", { cx: HALF, cy: HALF, r: HALF - PAD }, clip);
    this.insideClip = el("clipPath", { id: `${id}-inside` }, defs);
    this.insidePolygon = el("polygon", { points: "" }, this.insideClip);
    // The mirror under the boundary, so the boundary's colours always show.
    // The title in a band above the plot (it never runs into the 90° label), the plot below.
    this.plot = el("g", { class: "plot" }, this.svg);
    for (const name of ["background", "overlay", "grid", "loci", "mirror", "boundary", "marks"]) {
      this.layers[name] = el("g", { class: `layer-${name}` }, this.plot);
    }
    this.title = el("text", { x: 8, id: `${id}-title`, fill: "#1d1d1f" }, this.svg);
    this.layers.overlay.setAttribute("clip-path", `url(#${id}-clip)`);
    this.layers.loci.setAttribute("clip-path", `url(#${id}-clip)`);
    this.svg.addEventListener("click", (e) => this.click(e));
    /** Called with the clicked point (degrees). @type {(point: { azimuth: number, tilt: number }) => void} */
    this.onPick = () => {};
    this.drawGrid();
    // Text keeps its size on screen: the labels are ≥ 12 CSS px however small the plot is.
    new ResizeObserver(() => this.rescale()).observe(this.svg);
  }

  rescale() {
    const w = this.svg.getBoundingClientRect();
    const shown = Math.min(w.width, w.height);
    if (!(shown > 0)) return;
    const fs = Math.min(Math.max(SIZE / shown, 1), this.compact ? 6 : 3);
    if (Math.abs(fs - this.fontScale) < 0.02) return;
    this.fontScale = fs;
    this.clipCircle.setAttribute("r", HALF - this.pad());
    this.drawGrid();
    if (this.lastDraw) this.draw(this.lastDraw, true);
  }

  /**
   * Keeps the title inside the drawing: a title longer than the width (a small plot, or "not
   * star-shaped from its centre" on a phone) is narrowed to fit instead of being cut off; one
   * that fits is drawn as it is. Nothing is measured while the plot is not rendered.
   */
  fitTitle() {
    // Measuring the text forces a layout: only when the title or its size changed (not at
    // every live redraw while a value is dragged).
    const key = `${this.title.textContent}|${this.title.getAttribute("font-size")}`;
    if (key === this.fittedTitle) return;
    const room = SIZE - 16;
    this.title.removeAttribute("textLength");
    this.title.removeAttribute("lengthAdjust");
    const length = this.title.getComputedTextLength();
    // A plot not rendered measures 0: measured again at its next draw.
    this.fittedTitle = length > 0 ? key : undefined;
    if (length > room) {
      this.title.setAttribute("textLength", String(room));
      this.title.setAttribute("lengthAdjust", "spacingAndGlyphs");
    }
  }

  /** The margin around the disc: room for the spoke labels ("180°") at their size. */
  pad() {
    if (this.compact) return 12;
    return Math.max(PAD, 6 + 28.5 * this.fontScale);
  }

  scale() {
    return (HALF - this.pad()) / this.radius;
  }

  /** Polar-plane degrees to SVG pixels (y up). */
  toPx(x, y) {
    const s = this.scale();
    return [HALF + x * s, HALF - y * s];
  }

  drawGrid() {
    const g = this.layers.grid;
    g.replaceChildren();
    this.layers.background.replaceChildren();
    el(
      "rect",
      { x: 0, y: -100, width: SIZE, height: SIZE + 100, fill: "#ffffff" },
      this.layers.background,
    );
    const s = this.scale();
    const font = LABEL_PX * this.fontScale;
    // Rings at least ~3 label heights apart, so their labels never run into each other.
    const step = this.compact
      ? ([10, 20, 30, 45, 60].find((k) => k * s >= 40) ?? 90)
      : ([10, 20, 30, 45, 60].find((k) => k * s >= 3 * font) ?? 90);
    this.ringStep = step;
    for (let r = step; r <= this.radius + 1e-9; r += step) {
      el("circle", { cx: HALF, cy: HALF, r: f2(r * s), fill: "none", stroke: "#d9d5cc" }, g);
      if (this.compact || r > this.radius - step / 2) continue; // outer ring: spoke labels
      // Ring labels along the 15° direction (between the 0° and 30° spokes), on a light
      // backing so a spoke or a boundary never crosses their text.
      const x = HALF + r * s * Math.cos(0.26) + 2;
      const y = HALF - r * s * Math.sin(0.26) - 2;
      const label = `${r}°`;
      el(
        "rect",
        {
          x: f2(x - 1),
          y: f2(y - font * 0.85),
          width: f2(label.length * font * 0.6 + 2),
          height: f2(font),
          fill: "#ffffff",
          opacity: 0.75,
        },
        g,
      );
      const t = el("text", { x: f2(x), y: f2(y), "font-size": f2(font), fill: "#5b5b60" }, g);
      t.textContent = label;
    }
    for (let a = 0; a < 360; a += 30) {
      const c = Math.cos(toRad(a));
      const sn = Math.sin(toRad(a));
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
      if (this.compact) continue;
      const off = 6 + 1.1 * font;
      const t = el(
        "text",
        {
          x: f2(HALF + (R + off) * c),
          y: f2(HALF - (R + off) * sn + font * 0.35),
          "font-size": f2(font),
          "text-anchor": "middle",
          fill: "#5b5b60",
        },
        g,
      );
      t.textContent = `${a}°`;
    }
    const band = Math.ceil(TITLE_PX * this.fontScale + 10);
    this.title.setAttribute("font-size", f2(TITLE_PX * this.fontScale));
    this.title.setAttribute("y", f2(band - 7));
    this.plot.setAttribute("transform", `translate(0, ${band})`);
    this.svg.setAttribute("viewBox", `0 0 ${SIZE} ${SIZE + band}`);
    this.band = band;
  }

  /** Sets the plot radius (degrees of tilt) so the slices fit. */
  fit(maxTilt) {
    const r = Math.max(30, Math.ceil((maxTilt * 1.1) / 10) * 10);
    if (r === this.radius) return false;
    this.radius = r;
    this.clipCircle.setAttribute("r", HALF - this.pad());
    this.drawGrid();
    return true;
  }

  /** A slice's boundary: consecutive rays with the same stopping constraint share a polyline. */
  drawBoundary(slice, layer, { mirror = false } = {}) {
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
          stroke: mirror ? MIRROR_STYLE.color : style.color,
          "stroke-width": mirror ? MIRROR_STYLE.width : 3.6,
          "stroke-opacity": mirror ? MIRROR_STYLE.opacity : 1,
          "stroke-linejoin": "round",
          "stroke-linecap": "round",
          "stroke-dasharray": mirror ? "none" : (style.dash ?? "none"),
          "data-constraint": bound ?? "none",
        },
        layer,
      );
      el("title", {}, line).textContent = mirror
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
    this.lociCount = {};
    this.unreachable = false;
    if (!map) return;
    if (kind !== "none") {
      // One raster image of nx × ny cells, upsampled with bilinear smoothing (no blocky cell
      // edges); cells no leg reaches are drawn as the "unreachable" fill. Shown twice: faint
      // over the whole disc, brighter inside the slice's boundary (clip path).
      const { href, unreachable } = overlayImage(map, kind, this.radius);
      this.unreachable = unreachable;
      const [left, top] = this.toPx(map.x0 - map.dx / 2, map.y0 + (map.ny - 0.5) * map.dy);
      const [right, bottom] = this.toPx(map.x0 + (map.nx - 0.5) * map.dx, map.y0 - map.dy / 2);
      for (const [opacity, clip] of [
        [0.3, null],
        [0.7, `url(#${this.id}-inside)`],
      ]) {
        const img = el(
          "image",
          {
            href,
            x: f2(left),
            y: f2(top),
            width: f2(right - left),
            height: f2(bottom - top),
            preserveAspectRatio: "none",
            opacity,
            "data-overlay": kind,
          },
          g,
        );
        img.setAttribute("image-rendering", "optimizeQuality");
        if (clip) img.setAttribute("clip-path", clip);
      }
    }
    // det A = 0 and det B = 0 as the core traces them (web/src/loci.js); the legend says
    // which kinds cross this plot.
    drawLoci(loci, map.loci, (x, y) => this.toPx(x, y));
    this.lociCount = lociPresent(map.loci, this.radius);
  }

  /**
   * Redraws. `slice` and `mirror` are {torsion, center, points: [{x, y, bound}]} in degrees;
   * `pose` is the current {x, y} (degrees) or null.
   */
  draw(state, rescaled = false) {
    const { slice, mirror, map, pose, torsion } = state;
    this.lastDraw = { ...state, map: undefined };
    const all = [...(slice?.points ?? []), ...(mirror?.points ?? [])];
    const refit = this.fit(
      Math.max(0, ...all.map((p) => Math.hypot(p.x, p.y)), pose ? Math.hypot(pose.x, pose.y) : 0),
    );
    if (map !== undefined) this.overlayState = { map, overlay: state.overlay };
    // A new radius moves every cell: redraw the last map at the new scale.
    if (map !== undefined || refit || rescaled) {
      this.drawOverlay(this.overlayState?.map, this.overlayState?.overlay);
    }
    this.insidePolygon.setAttribute(
      "points",
      (slice?.points ?? []).map((p) => this.toPx(p.x, p.y).map(f2).join(",")).join(" "),
    );
    this.drawBoundary(mirror, this.layers.mirror, { mirror: true });
    this.drawBoundary(slice, this.layers.boundary);
    // The title gives the torsion exactly as the torsion box shows it (two decimals).
    const psi = formatDeg(torsion);
    this.title.textContent = this.compact
      ? `ψ = ${psi}°${slice ? "" : ": empty"}, rings ${this.ringStep}°`
      : slice
        ? `torsion ψ = ${psi}°${slice.starShaped ? "" : " (not star-shaped from its centre)"}`
        : `torsion ψ = ${psi}°: no valid orientation at this torsion`;
    this.fitTitle();
    this.drawMarks(slice, pose);
    this.svg.dataset.torsion = torsion.toFixed(3);
    this.svg.dataset.radius = String(this.radius);
    // The drawing's geometry (viewBox units), for tests: the plot's margin and the title band.
    this.svg.dataset.pad = String(this.pad());
    this.svg.dataset.band = String(this.band);
    this.svg.dataset.center = slice ? slice.center.join(",") : "";
    this.svg.dataset.revision = String((Number(this.svg.dataset.revision) || 0) + 1);
    this.drawLegend(slice, Boolean(mirror), Boolean(pose));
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
          id: `${this.id}-pose`,
        },
        g,
      );
      el("title", {}, c).textContent = "current pose";
    }
  }

  /** What the legend lists for what is drawn now (legend.js). */
  legendContext(
    slice = this.lastDraw?.slice,
    mirror = Boolean(this.lastDraw?.mirror),
    pose = true,
  ) {
    return {
      bounds: new Set((slice?.points ?? []).map((p) => p.bound ?? "none")),
      mirror,
      slice,
      pose,
      overlay: this.overlayState?.overlay,
      unreachable: this.unreachable && this.overlayState?.overlay !== "none",
      loci: this.lociCount ?? {},
    };
  }

  drawLegend(slice, mirror, pose) {
    if (!this.legend) return;
    const items = legendItems(this.legendContext(slice, mirror, pose));
    // Rebuilt only when what it lists changes.
    const key = items.map((i) => `${i.id}:${i.label}:${i.absent ?? ""}`).join("|");
    if (key === this.legendKey) return;
    this.legendKey = key;
    renderLegendHtml(this.legend, items);
  }

  pointFromEvent(e) {
    // Through the SVG's own transform: right however the plot is letterboxed in its box.
    const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(
      this.plot.getScreenCTM().inverse(),
    );
    const s = this.scale();
    return { x: (p.x - HALF) / s, y: (HALF - p.y) / s };
  }

  click(e) {
    const { x, y } = this.pointFromEvent(e);
    this.onPick({ azimuth: toDeg(Math.atan2(y, x)), tilt: Math.hypot(x, y) });
  }

  /** The plot as a standalone SVG document with a title and its legend (polar-export.js). */
  toSvgText(meta, heading = "") {
    return plotSvgText(this, meta, heading);
  }

  /** The plot rasterised to a PNG blob (2× resolution). */
  toPngBlob(meta, heading = "") {
    return plotPngBlob(this, meta, heading);
  }
}
