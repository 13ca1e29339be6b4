// @ts-check
// Axis ticks shared by the page's charts and 3D views: steps of 1, 2, 5 × 10ⁿ and labels with
// one number of decimals per axis.

/** The smallest of 1, 2, 5 × 10ⁿ (or 10 × 10ⁿ) that is at least `raw` (> 0). */
export function niceStep(raw) {
  const p = 10 ** Math.floor(Math.log10(raw));
  return [1, 2, 5, 10].map((m) => m * p).find((m) => m >= raw) ?? 10 * p;
}

/** Ticks from 1, 2, 5 × 10ⁿ covering [lo, hi], about five of them. */
export function ticks(lo, hi) {
  const span = hi - lo || Math.abs(hi) || 1;
  const step = niceStep(span / 5);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step)
    out.push(Math.round(v / step) * step);
  return out;
}

/**
 * The labels of an axis's ticks (equally spaced, as from {@link ticks}): every one with the
 * decimals the step between them needs, so that an axis reads 0, 50000, 100000 or -1.4, -1.2,
 * -1.0, not a mix of 0.00, 50000, -1.40 and -0.800 (or 0.6000000000000001).
 */
export function tickLabels(values) {
  const step = values.length > 1 ? Math.abs(values[1] - values[0]) : Math.abs(values[0] ?? 0) || 1;
  let decimals = Math.min(10, Math.max(0, -Math.floor(Math.log10(step) + 1e-9)));
  // A step such as 0.25 needs more than its leading digit's place.
  const off = (d) => Math.abs(step * 10 ** d - Math.round(step * 10 ** d));
  while (decimals < 10 && off(decimals) > 1e-6 * step * 10 ** decimals) decimals += 1;
  return values.map((v) => v.toFixed(decimals));
}
