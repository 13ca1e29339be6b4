// @ts-check
// Colour ramps of the overlay (the singularity loci are traced by the core: loci.js).

/** A sequential colour-blind-safe ramp (viridis, 5 stops) for t in [0, 1]. */
export function viridis(t) {
  const stops = [
    [68, 1, 84],
    [59, 82, 139],
    [33, 145, 140],
    [94, 201, 98],
    [253, 231, 37],
  ];
  const u = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const k = Math.min(Math.floor(u), stops.length - 2);
  const w = u - k;
  const c = stops[k].map((a, i) => Math.round(a + (stops[k + 1][i] - a) * w));
  return `rgb(${c.join(",")})`;
}

/** A diverging ramp (blue – white – orange) for t in [−1, 1]. */
export function diverging(t) {
  const u = Math.min(Math.max(t, -1), 1);
  const end = u < 0 ? [0, 114, 178] : [230, 159, 0];
  const w = Math.abs(u);
  const c = end.map((a) => Math.round(255 + (a - 255) * w));
  return `rgb(${c.join(",")})`;
}
