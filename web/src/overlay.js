// @ts-check
// The cross-section's overlay as a raster image: one cell per map cell (1/κ(J⁻¹) on viridis,
// det A on a diverging ramp, cells no leg reaches in the "unreachable" fill), upsampled with
// bilinear smoothing so no blocky cell edges show.

import { UNREACHABLE_FILL } from "./legend.js";
import { diverging, viridis } from "./ramps.js";

/** How many times the cells are upsampled (bilinear) before they are drawn. */
export const UPSAMPLE = 8;

/**
 * A PNG data URL of `map`'s field `kind` ("inverseCondition" or "detA"), rows flipped so y
 * grows upward, and whether a cell within `radius` degrees of the origin is unreachable.
 */
export function overlayImage(map, kind, radius) {
  const values = map[kind];
  let maxAbs = 0;
  if (kind === "detA") {
    for (const v of values) if (Number.isFinite(v)) maxAbs = Math.max(maxAbs, Math.abs(v));
  }
  const cells = document.createElement("canvas");
  cells.width = map.nx;
  cells.height = map.ny;
  const ctx = cells.getContext("2d");
  let unreachable = false;
  for (let j = 0; j < map.ny; j++) {
    for (let i = 0; i < map.nx; i++) {
      const v = values[j * map.nx + i];
      if (Number.isFinite(v)) {
        ctx.fillStyle = kind === "detA" ? diverging(v / (maxAbs || 1)) : viridis(v);
      } else {
        ctx.fillStyle = UNREACHABLE_FILL;
        if (Math.hypot(map.x0 + i * map.dx, map.y0 + j * map.dy) < radius) unreachable = true;
      }
      ctx.fillRect(i, map.ny - 1 - j, 1, 1); // row j grows with y, image rows grow down
    }
  }
  const smooth = document.createElement("canvas");
  smooth.width = map.nx * UPSAMPLE;
  smooth.height = map.ny * UPSAMPLE;
  const sctx = smooth.getContext("2d");
  sctx.imageSmoothingEnabled = true;
  sctx.imageSmoothingQuality = "high";
  sctx.drawImage(cells, 0, 0, smooth.width, smooth.height);
  return { href: smooth.toDataURL("image/png"), unreachable };
}
