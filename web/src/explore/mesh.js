// @ts-check
// Mesh helpers for the live workspace: how many points per slice the displayed surfaces join
// (the worker gets them from the core, `Workspace.displayMeshesDeg`) and a mesh's summary for
// tests.

/** The axis-aligned box of flat xyz positions: {min: [x, y, z], max: [x, y, z]}. */
export function bounds(positions) {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < positions.length; k += 3) {
    for (let a = 0; a < 3; a++) {
      const v = positions[k + a];
      if (v < min[a]) min[a] = v;
      if (v > max[a]) max[a] = v;
    }
  }
  return { min, max };
}

/**
 * A mesh's size and box (degrees, 4 decimals), for the page's test hook `data-mesh`; `box`,
 * when given, is the positions' box already computed (the 3D view's, three.js Box3-like).
 * @param {{positions: ArrayLike<number>, indices: ArrayLike<number>}} mesh
 * @param {{min: {x: number, y: number, z: number}, max: {x: number, y: number, z: number}} | null} [box]
 */
export function meshSummary(mesh, box = null) {
  const { min, max } = box
    ? { min: [box.min.x, box.min.y, box.min.z], max: [box.max.x, box.max.y, box.max.z] }
    : bounds(mesh.positions);
  const r = (v) => Math.round(v * 1e4) / 1e4;
  return {
    vertices: mesh.positions.length / 3,
    triangles: mesh.indices.length / 3,
    min: min.map(r),
    max: max.map(r),
  };
}

/**
 * How many points of each slice's boundary the displayed surfaces join (issue 14 item 1): the
 * paper's 360 rays are one every pixel or two on the largest view, and a software WebGL's
 * frame cost grows with the triangles; a third of them keeps the outline smooth (120 points,
 * 3° of azimuth apart) at a third of the cost. The downloads keep every ray (the core's mesh).
 */
export const DISPLAY_SAMPLES = 120;
