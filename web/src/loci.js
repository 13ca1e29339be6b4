// @ts-check
// The singularity loci on the cross-section (the paper's Figs. 7 and 8): det A = 0 (parallel)
// and det B = 0 (serial: B₁₁ = 0, B₂₂ = 0, and leg 3's cos pitch = 0), as the core traces them
// (Kinematics.singularLoci: grid crossings refined by bisection, chained into polylines, in
// degrees of the polar plane). Where no locus crosses the plotted disc its legend entry says so.

import { registerLegend } from "./legend.js";

const NS = "http://www.w3.org/2000/svg";

export const LOCUS_STYLE = {
  detA: { color: "#1d1d1f", width: 1.4, dash: null, label: "det A = 0 (parallel singularity)" },
  detB: { color: "#a0522d", width: 2, dash: "2 3", label: "det B = 0 (serial singularity)" },
};

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent.append(e);
  return e;
}

const f2 = (x) => x.toFixed(2);

/** Which loci cross the disc of `radius` degrees: {detA, detB} booleans. */
export function lociPresent(loci, radius) {
  const inside = (p) => Math.hypot(p[0], p[1]) <= radius;
  const any = (lines) => lines.some((line) => line.some(inside));
  if (!loci) return { detA: false, detB: false };
  return {
    detA: any(loci.detA),
    detB: any(loci.detB[0]) || any(loci.detB[1]) || loci.cosPitch.some(inside),
  };
}

/**
 * Draws `loci` into the SVG group `layer` with `toPx(x, y)` (degrees to pixels). A kind that does
 * not cross the plotted disc is said to be absent by its legend entry ("none in this plane"),
 * which the exported figures carry too: a note on the disc itself ran into the spoke labels.
 */
export function drawLoci(layer, loci, toPx) {
  if (!loci) return;
  const path = (lines, kind, field) => {
    const d = lines
      .filter((line) => line.length > 1)
      .map((line) => `M${line.map((p) => toPx(p[0], p[1]).map(f2).join(" ")).join("L")}`)
      .join("");
    if (!d) return;
    const s = LOCUS_STYLE[kind];
    const e = el(
      "path",
      {
        d,
        stroke: s.color,
        "stroke-width": s.width,
        "stroke-dasharray": s.dash ?? "none",
        fill: "none",
        "data-locus": field,
      },
      layer,
    );
    el("title", {}, e).textContent = `${s.label}${field === "detA" ? "" : `: ${field}`}`;
  };
  path(loci.detA, "detA", "detA");
  path(loci.detB[0], "detB", "B11");
  path(loci.detB[1], "detB", "B22");
  for (const p of loci.cosPitch) {
    const [x, y] = toPx(p[0], p[1]);
    const s = LOCUS_STYLE.detB;
    const e = el(
      "path",
      {
        d: `M${f2(x - 5)} ${f2(y - 5)}L${f2(x + 5)} ${f2(y + 5)}M${f2(x - 5)} ${f2(y + 5)}L${f2(x + 5)} ${f2(y - 5)}`,
        stroke: s.color,
        "stroke-width": 2,
        "data-locus": "cosPitch",
      },
      layer,
    );
    el("title", {}, e).textContent = `${s.label}: cos pitch = 0`;
  }
}

// The serial singularity's legend entry (legend.js reads `ctx.loci` = lociPresent(...)).
registerLegend({
  id: "detB",
  order: 75,
  items: (ctx) => {
    const s = LOCUS_STYLE.detB;
    const swatch = { line: { color: s.color, width: s.width, dash: s.dash } };
    return ctx.loci?.detB
      ? [{ label: "det B = 0: serial singularity (Fig. 8)", swatch }]
      : [{ label: "det B = 0 (serial singularity): none in this plane", swatch, absent: true }];
  },
});
