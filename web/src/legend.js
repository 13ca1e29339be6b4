// @ts-check
// The cross-section's legend: one registry of what can be drawn, each entry saying from the
// drawn state (`ctx`) which items it shows. The same items are written as HTML under the plot
// and as SVG into the exported figures, so the two never disagree. A new mark needs one call:
//
//   registerLegend({ id: "detB", order: 75, items: (ctx) => ctx.loci?.detB ? [{ label, swatch }] : [] });
//
// A swatch is {line: {color, width, dash, opacity}}, {ramp: [css colours]}, {fill: colour},
// {cross: colour} or {dot: {fill, stroke}}; `absent: true` greys an item that names a mark not
// present in this view (e.g. "det A = 0: none in this plane").

import { CONSTRAINT_STYLE, constraintLabel } from "./palette.js";
import { diverging, viridis } from "./ramps.js";

const NS = "http://www.w3.org/2000/svg";
const entries = [];

/** Registers a legend entry {id, order, items(ctx) → [{label, swatch, absent?, key?}]}. */
export function registerLegend(entry) {
  const k = entries.findIndex((e) => e.id === entry.id);
  if (k >= 0) entries.splice(k, 1);
  entries.push(entry);
  entries.sort((a, b) => a.order - b.order);
}

/** The items for a drawn state, in order; each carries its entry's id (data-legend). */
export function legendItems(ctx) {
  return entries.flatMap((e) => e.items(ctx).map((item) => ({ id: e.id, ...item })));
}

/** The mirrored −ψ outline's style: a wide soft grey band, drawn under the boundary. */
export const MIRROR_STYLE = { color: "#5b5b60", width: 7, opacity: 0.25 };
/** Where no leg reaches (the overlay's empty cells). */
export const UNREACHABLE_FILL = "#cfc9be";

const constraintSwatch = (name) => {
  const style = CONSTRAINT_STYLE[name] ?? CONSTRAINT_STYLE.none;
  return { line: { color: style.color, width: 3.6, dash: style.dash } };
};

registerLegend({
  id: "boundary",
  order: 10,
  items: (ctx) =>
    [...(ctx.bounds ?? [])].sort().map((name) => ({
      key: name,
      label: `boundary: ${constraintLabel(name === "none" ? null : name)}`,
      swatch: constraintSwatch(name),
    })),
});

registerLegend({
  id: "mirror",
  order: 20,
  items: (ctx) =>
    ctx.mirror
      ? [
          {
            label: "the −ψ slice mirrored (azimuth → 180° − azimuth), under the boundary",
            swatch: { line: MIRROR_STYLE },
          },
        ]
      : [],
});

registerLegend({
  id: "centre",
  order: 30,
  items: (ctx) =>
    ctx.slice
      ? [{ label: "slice centre (the rays start here)", swatch: { cross: "#5b5b60" } }]
      : [],
});

registerLegend({
  id: "pose",
  order: 40,
  items: (ctx) =>
    ctx.pose
      ? [{ label: "current pose", swatch: { dot: { fill: "#d55e00", stroke: "#ffffff" } } }]
      : [],
});

registerLegend({
  id: "overlay",
  order: 50,
  items: (ctx) => {
    if (!ctx.overlay || ctx.overlay === "none") return [];
    return [
      ctx.overlay === "detA"
        ? {
            label: "det A: negative … 0 … positive (brighter inside the boundary)",
            swatch: { ramp: [diverging(-1), diverging(0), diverging(1)] },
          }
        : {
            label: "dexterity 1/κ(J⁻¹): 0 singular … 1 isotropic (brighter inside the boundary)",
            swatch: { ramp: [0, 0.25, 0.5, 0.75, 1].map(viridis) },
          },
    ];
  },
});

registerLegend({
  id: "unreachable",
  order: 60,
  items: (ctx) =>
    ctx.unreachable
      ? [{ label: "no assembly reaches these orientations", swatch: { fill: UNREACHABLE_FILL } }]
      : [],
});

registerLegend({
  id: "detA",
  order: 70,
  items: (ctx) =>
    ctx.loci?.detA
      ? [
          {
            label: "det A = 0: parallel singularity (Fig. 7)",
            swatch: { line: { color: "#1d1d1f", width: 1.6 } },
          },
        ]
      : [
          {
            label: "det A = 0 (parallel singularity): none in this plane",
            swatch: { line: { color: "#1d1d1f", width: 1.6 } },
            absent: true,
          },
        ],
});

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) if (v !== undefined) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

/** Draws a swatch into an SVG group, in a w × h box at (x, y). */
export function drawSwatch(g, swatch, x, y, w = 30, h = 14) {
  const cy = y + h / 2;
  if (swatch.line) {
    const l = swatch.line;
    el(
      "line",
      {
        x1: x + 1,
        x2: x + w - 1,
        y1: cy,
        y2: cy,
        stroke: l.color,
        "stroke-width": Math.min(l.width ?? 2, h - 2),
        "stroke-dasharray": l.dash,
        "stroke-opacity": l.opacity,
        "stroke-linecap": "round",
      },
      g,
    );
  } else if (swatch.ramp) {
    const id = `ramp-${Math.random().toString(36).slice(2, 9)}`;
    const grad = el("linearGradient", { id }, el("defs", {}, g));
    swatch.ramp.forEach((c, k) => {
      el("stop", { offset: k / (swatch.ramp.length - 1), "stop-color": c }, grad);
    });
    el("rect", { x, y: y + 2, width: w, height: h - 4, fill: `url(#${id})` }, g);
  } else if (swatch.fill) {
    el("rect", { x, y: y + 1, width: w, height: h - 2, fill: swatch.fill, stroke: "#b5b0a6" }, g);
  } else if (swatch.cross) {
    const cx = x + w / 2;
    el(
      "path",
      { d: `M${cx - 6} ${cy}h12M${cx} ${cy - 6}v12`, stroke: swatch.cross, "stroke-width": 1.5 },
      g,
    );
  } else if (swatch.dot) {
    el(
      "circle",
      {
        cx: x + w / 2,
        cy,
        r: 5.5,
        fill: swatch.dot.fill,
        stroke: swatch.dot.stroke,
        "stroke-width": 1.5,
      },
      g,
    );
  }
}

/** The items as HTML (spans with an inline SVG swatch) into `container`. */
export function renderLegendHtml(container, items) {
  container.replaceChildren(
    ...items.map((item) => {
      const span = document.createElement("span");
      span.dataset.legend = item.id;
      if (item.key) span.dataset.key = item.key;
      if (item.absent) span.classList.add("absent");
      const svg = el("svg", { viewBox: "0 0 30 14", class: "swatch-svg", "aria-hidden": "true" });
      drawSwatch(svg, item.swatch, 0, 0);
      span.append(svg, item.label);
      return span;
    }),
  );
}

/**
 * The items as an SVG group of `columns` columns, `width` wide, from y = 0; returns
 * {group, height}.
 */
export function legendSvg(items, width, { columns = 2, fontSize = 13 } = {}) {
  const g = el("g", { class: "legend" });
  const row = fontSize + 9;
  const colWidth = width / columns;
  items.forEach((item, k) => {
    const x = (k % columns) * colWidth;
    const y = Math.floor(k / columns) * row;
    const cell = el("g", { "data-legend": item.id }, g);
    drawSwatch(cell, item.swatch, x, y + (row - 14) / 2 - 2);
    const t = el(
      "text",
      {
        x: x + 36,
        y: y + row / 2 + fontSize / 2 - 3,
        "font-size": fontSize,
        fill: item.absent ? "#6b6b70" : "#1d1d1f",
        "font-style": item.absent ? "italic" : undefined,
      },
      cell,
    );
    t.textContent = fitText(item.label, (colWidth - 40) / (0.52 * fontSize));
  });
  return { group: g, height: Math.ceil(items.length / columns) * row };
}

/** At most `n` characters (an ellipsis when cut), so a legend cell stays in its column. */
const fitText = (s, n) => (s.length > n ? `${s.slice(0, Math.max(1, Math.floor(n) - 1))}…` : s);
