// Colour ramps of the overlay and the zero contour of a grid field (singularity loci).

/** Marching squares: the segments where a grid field crosses zero (singularity loci). */
export function zeroContour(map, field) {
  const { nx, ny, x0, y0, dx, dy } = map;
  const v = map[field];
  const segs = [];
  const at = (i, j) => v[j * nx + i];
  const lerp = (a, b, fa, fb) => a + ((b - a) * fa) / (fa - fb);
  for (let j = 0; j + 1 < ny; j++) {
    for (let i = 0; i + 1 < nx; i++) {
      const c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
      if (c.some((x) => !Number.isFinite(x))) continue;
      const px = [x0 + i * dx, x0 + (i + 1) * dx, x0 + (i + 1) * dx, x0 + i * dx];
      const py = [y0 + j * dy, y0 + j * dy, y0 + (j + 1) * dy, y0 + (j + 1) * dy];
      const cuts = [];
      for (let e = 0; e < 4; e++) {
        const a = e;
        const b = (e + 1) % 4;
        if (c[a] < 0 !== c[b] < 0) {
          cuts.push([lerp(px[a], px[b], c[a], c[b]), lerp(py[a], py[b], c[a], c[b])]);
        }
      }
      if (cuts.length >= 2) segs.push([cuts[0], cuts[1]]);
      if (cuts.length === 4) segs.push([cuts[2], cuts[3]]);
    }
  }
  return segs;
}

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
