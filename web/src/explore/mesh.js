// @ts-check
// Mesh helpers for the live workspace: vertex normals computed in the worker (so the page does
// not run three.js's computeVertexNormals on the main thread) and a mesh's summary for tests.

/**
 * Area-weighted vertex normals of an indexed triangle mesh (the same sums as three.js's
 * BufferGeometry.computeVertexNormals): each triangle's cross product added to its three
 * vertices, then normalised.
 */
export function vertexNormals(positions, indices) {
  const n = new Float32Array(positions.length);
  for (let t = 0; t < indices.length; t += 3) {
    const a = 3 * indices[t];
    const b = 3 * indices[t + 1];
    const c = 3 * indices[t + 2];
    const ux = positions[b] - positions[a];
    const uy = positions[b + 1] - positions[a + 1];
    const uz = positions[b + 2] - positions[a + 2];
    const vx = positions[c] - positions[a];
    const vy = positions[c + 1] - positions[a + 1];
    const vz = positions[c + 2] - positions[a + 2];
    const x = uy * vz - uz * vy;
    const y = uz * vx - ux * vz;
    const z = ux * vy - uy * vx;
    // Unrolled (a loop over [a, b, c] allocates an array per triangle).
    n[a] += x;
    n[a + 1] += y;
    n[a + 2] += z;
    n[b] += x;
    n[b + 1] += y;
    n[b + 2] += z;
    n[c] += x;
    n[c + 1] += y;
    n[c + 2] += z;
  }
  for (let k = 0; k < n.length; k += 3) {
    const l = Math.hypot(n[k], n[k + 1], n[k + 2]) || 1;
    n[k] /= l;
    n[k + 1] /= l;
    n[k + 2] /= l;
  }
  return n;
}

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

/** A mesh's size and box (degrees, 4 decimals), for the page's test hook `data-mesh`. */
export function meshSummary(mesh) {
  const { min, max } = bounds(mesh.positions);
  const r = (v) => Math.round(v * 1e4) / 1e4;
  return {
    vertices: mesh.positions.length / 3,
    triangles: mesh.indices.length / 3,
    min: min.map(r),
    max: max.map(r),
  };
}
