// @ts-check
// The cross-section as a figure to keep: a standalone SVG document (a title line, the plot,
// the same legend as on the page) and that SVG rasterised to PNG. The parameters go in <desc>.

import { legendItems, legendSvg } from "./legend.js";

const NS = "http://www.w3.org/2000/svg";
const SIZE = 600;
const TITLE = 34;

function el(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

/** The SVG document of `plot` (a PolarPlot) with `meta` in its <desc>; returns its text. */
export function plotSvgText(plot, meta, heading = "") {
  const clone = plot.svg.cloneNode(true);
  const { group, height } = legendSvg(legendItems(plot.legendContext()), SIZE - 20, {
    columns: 1,
  });
  const total = TITLE + SIZE + plot.band + height + 16;
  plot.exportHeight = total;
  const doc = el("svg", { xmlns: NS, viewBox: `0 0 ${SIZE} ${total}`, width: SIZE, height: total });
  el("rect", { x: 0, y: 0, width: SIZE, height: total, fill: "#ffffff" }, doc);
  el("desc", {}, doc).textContent = JSON.stringify(meta);
  const h = el("text", { x: 10, y: 22, "font-size": 15, "font-weight": 600 }, doc);
  h.setAttribute("fill", "#1d1d1f");
  h.setAttribute("class", "figure-title");
  h.textContent = heading || plot.title.textContent;
  const body = el("g", { transform: `translate(0, ${TITLE})` }, doc);
  for (const child of [...clone.childNodes]) body.append(child);
  group.setAttribute("transform", `translate(10, ${TITLE + SIZE + plot.band + 6})`);
  doc.append(group);
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(doc)}`;
}

/** The same figure rasterised to a PNG blob (2× resolution). */
export async function plotPngBlob(plot, meta, heading = "") {
  const svg = plotSvgText(plot, meta, heading);
  const url = URL.createObjectURL(new Blob([svg], { type: "image/svg+xml" }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement("canvas");
    canvas.width = SIZE * 2;
    canvas.height = plot.exportHeight * 2;
    canvas.getContext("2d").drawImage(img, 0, 0, canvas.width, canvas.height);
    return await new Promise((ok) => canvas.toBlob(ok, "image/png"));
  } finally {
    URL.revokeObjectURL(url);
  }
}
