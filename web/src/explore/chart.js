// @ts-check
// Small SVG drawing helpers for the Compare tab: elements, a nice tick step, number text.

const NS = "http://www.w3.org/2000/svg";

/** An SVG element with attributes, appended to `parent` when given. */
export function svgEl(name, attrs = {}, parent = null) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

/** Ticks from 1, 2, 5 × 10ⁿ covering [lo, hi], about five of them. */
export function ticks(lo, hi) {
  const span = hi - lo || Math.abs(hi) || 1;
  const raw = span / 5;
  const p = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * p).find((m) => m >= raw) ?? 10 * p;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    out.push(Math.round(v / step) * step);
  return out;
}

/**
 * The labels of an axis's ticks (from {@link ticks}): every one with the decimals the step
 * between them needs, so that an axis reads 0, 50000, 100000 or -1.4, -1.2, -1.0, not a mix of
 * 0.00, 50000, -1.40 and -0.800.
 */
export function tickLabels(values) {
  const step = values.length > 1 ? Math.abs(values[1] - values[0]) : Math.abs(values[0] ?? 0) || 1;
  let decimals = Math.min(10, Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
  // A step such as 0.25 needs more than its leading digit's place.
  const off = (d) => Math.abs(step * 10 ** d - Math.round(step * 10 ** d));
  while (decimals < 10 && off(decimals) > 1e-6 * step * 10 ** decimals) decimals += 1;
  return values.map((v) => v.toFixed(decimals));
}

/** A number with about four significant digits (no exponent for the page's magnitudes). */
export function num(v) {
  if (v === null || v === undefined || Number.isNaN(v)) return "—";
  const a = Math.abs(v);
  if (a >= 1000) return v.toFixed(0);
  if (a >= 100) return v.toFixed(1);
  if (a >= 1) return v.toFixed(2);
  return v.toPrecision(3);
}

/** Eight colours told apart by people with any colour vision (Okabe–Ito, darker yellow). */
export const SERIES = [
  "#0072b2",
  "#d55e00",
  "#009e73",
  "#cc79a7",
  "#8a6d00",
  "#56b4e9",
  "#e69f00",
  "#000000",
];
