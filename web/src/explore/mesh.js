// @ts-check
// Mesh helpers for the live workspace: the display meshes of both surfaces built in the worker
// in one pass from the slices (displayMeshes), their vertex normals (so the page does not run
// three.js's computeVertexNormals on the main thread) and a mesh's summary for tests.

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
    const l = Math.sqrt(n[k] * n[k] + n[k + 1] * n[k + 1] + n[k + 2] * n[k + 2]) || 1;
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

/**
 * How many points of each slice's boundary the displayed surfaces join (issue 14 item 1): the
 * paper's 360 rays are one every pixel or two on the largest view, and a software WebGL's
 * frame cost grows with the triangles; a third of them keeps the outline smooth (120 points,
 * 3° of azimuth apart) at a third of the cost. The downloads keep every ray (the core's mesh).
 */
export const DISPLAY_SAMPLES = 120;

/**
 * `n` samples of the closed polygon (xs[k], ys[k]), evenly spaced in arc length from the
 * outermost crossing of the +x ray from its area centroid (the rightmost vertex if none):
 * pairs (k, s), the point (1 − s)·p_k + s·p_{k+1}, flat [k0, s0, k1, s1, …]. The same rule as
 * the core's surfaces (crate/src/workspace/mesh.rs, `arc_samples`), so the rings of
 * neighbouring slices correspond along the boundary whatever their centres.
 * @param {ArrayLike<number>} xs @param {ArrayLike<number>} ys @param {number} n
 */
export function arcSamples(xs, ys, n) {
  const m = xs.length;
  const out = new Float64Array(2 * n);
  if (m === 0 || n === 0) return out;
  // The area centroid (shoelace); the vertex mean when the area is zero.
  let a2 = 0;
  let cx = 0;
  let cy = 0;
  for (let k = 0; k < m; k++) {
    const q = (k + 1) % m;
    const cross = xs[k] * ys[q] - xs[q] * ys[k];
    a2 += cross;
    cx += (xs[k] + xs[q]) * cross;
    cy += (ys[k] + ys[q]) * cross;
  }
  if (Math.abs(a2) > 1e-300) {
    cx /= 3 * a2;
    cy /= 3 * a2;
  } else {
    cx = 0;
    cy = 0;
    for (let k = 0; k < m; k++) {
      cx += xs[k] / m;
      cy += ys[k] / m;
    }
  }
  let k0 = -1;
  let s0 = 0;
  let best = -Infinity;
  for (let k = 0; k < m; k++) {
    const q = (k + 1) % m;
    const dy0 = ys[k] - cy;
    const dy1 = ys[q] - cy;
    if (dy0 < 0 === dy1 < 0 || dy0 === dy1) continue;
    const s = dy0 / (dy0 - dy1);
    const t = xs[k] + s * (xs[q] - xs[k]) - cx;
    if (t >= 0 && (k0 < 0 || t > best)) {
      k0 = k;
      s0 = s;
      best = t;
    }
  }
  if (k0 < 0) {
    k0 = 0;
    for (let k = 1; k < m; k++) if (xs[k] > xs[k0]) k0 = k;
    s0 = 0;
  }
  const len = (/** @type {number} */ k) => {
    const p = k % m;
    const q = (k + 1) % m;
    const dx = xs[q] - xs[p];
    const dy = ys[q] - ys[p];
    return Math.sqrt(dx * dx + dy * dy); // (Math.hypot is several times slower in V8)
  };
  let total = 0;
  for (let k = 0; k < m; k++) total += len(k);
  if (!(total > 0)) {
    for (let i = 0; i < n; i++) out[2 * i] = Math.floor((i * m) / n);
    return out;
  }
  let edge = k0;
  let along = s0 * len(k0);
  let walked = 0;
  let remaining = len(k0) - along;
  for (let i = 0; i < n; i++) {
    const target = (total * i) / n;
    while (walked + remaining < target && edge < k0 + m) {
      walked += remaining;
      edge += 1;
      along = 0;
      remaining = len(edge);
    }
    const l = len(edge);
    const a = along + (target - walked);
    out[2 * i] = edge % m;
    out[2 * i + 1] = l > 0 ? Math.min(Math.max(a / l, 0), 1) : 0;
  }
  return out;
}

/** Degrees wrapped to (−180°, 180°] (the core's `wrap`, in degrees). */
const wrapDeg = (/** @type {number} */ d) => {
  const w = d - 360 * Math.floor((d + 180) / 360);
  return w === -180 ? 180 : w;
};

/**
 * The displayed 3D workspace (Fig. 18: x = tilt cos φ, y = tilt sin φ, z = ψ) and joint space
 * (Fig. 21: θ − home, wrapped) of a workspace result (compact slices, degrees), in one pass:
 * each slice's boundary resampled at `samples` points (at most its rays) evenly in arc length,
 * each ring's start turned to match the previous ring's best in least squares, rings joined
 * point to point and closed by fans from the end slices' centres — the core's triangulation
 * (crate/src/workspace/mesh.rs) at fewer points. Positions Float32 (degrees), Uint32 indices,
 * vertex normals; the joint space is turned outward (positive volume).
 * @param {{ slices: { torsion: number, center: number[], centerJoints: number[], x: ArrayLike<number>, y: ArrayLike<number>, joints: ArrayLike<number> }[], homeJoints: number[] }} result
 * @param {number} [samples]
 */
export function displayMeshes(result, samples = DISPLAY_SAMPLES) {
  const slices = result.slices;
  const m = slices.length;
  const empty = () => ({
    positions: new Float32Array(0),
    indices: new Uint32Array(0),
    normals: new Float32Array(0),
  });
  if (m === 0) return { workspace: empty(), joints: empty() };
  const n = Math.min(samples, ...slices.map((s) => s.x.length));
  const home = result.homeJoints;
  const count = m * n + 2;
  const ws = new Float32Array(3 * count);
  const js = new Float32Array(3 * count);
  // The previous ring's points, for the least-squares turn of the next ring's start.
  const prevX = new Float64Array(n);
  const prevY = new Float64Array(n);
  const ringX = new Float64Array(n);
  const ringY = new Float64Array(n);
  let hasPrev = false;
  slices.forEach((s, j) => {
    const { x, y, joints } = s;
    const r = x.length;
    const at = arcSamples(x, y, n);
    for (let i = 0; i < n; i++) {
      const k = at[2 * i];
      const f = at[2 * i + 1];
      const q = (k + 1) % r;
      ringX[i] = x[k] + f * (x[q] - x[k]);
      ringY[i] = y[k] + f * (y[q] - y[k]);
    }
    let shift = 0;
    if (hasPrev) {
      // Every cyclic shift's cost Σ |prev_i − ring_(i+t) mod n|², the least (of equal ones the
      // smallest t, as the core's `min_by` in order). Neighbouring slices are alike, so the
      // shifts are tried from 0 outwards (0, 1, n − 1, 2, …): the best comes first and the
      // other sums stop as soon as they pass it.
      let best = Infinity;
      for (let u = 0; u < n; u++) {
        const t = u % 2 === 1 ? (u + 1) / 2 : (n - u / 2) % n;
        let cost = 0;
        for (let i = 0, p = t; i < n && cost <= best; i++, p++) {
          if (p === n) p = 0;
          const dx = prevX[i] - ringX[p];
          const dy = prevY[i] - ringY[p];
          cost += dx * dx + dy * dy;
        }
        if (cost < best || (cost === best && t < shift)) {
          best = cost;
          shift = t;
        }
      }
    }
    for (let i = 0; i < n; i++) {
      const p = (i + shift) % n;
      const v = 3 * (j * n + i);
      ws[v] = ringX[p];
      ws[v + 1] = ringY[p];
      ws[v + 2] = s.torsion;
      // The joints (θ − home, wrapped), interpolated between the boundary points like x, y.
      const k = at[2 * p];
      const f = at[2 * p + 1];
      const q = (k + 1) % r;
      for (let a = 0; a < 3; a++) {
        const lo = wrapDeg(joints[3 * k + a] - home[a]);
        const hi = wrapDeg(joints[3 * q + a] - home[a]);
        js[v + a] = lo + f * (hi - lo);
      }
    }
    // (copied before the next slice overwrites ringX, ringY)
    for (let i = 0; i < n; i++) {
      prevX[i] = ringX[(i + shift) % n];
      prevY[i] = ringY[(i + shift) % n];
    }
    hasPrev = true;
  });
  const lo = slices[0];
  const hi = slices[m - 1];
  ws.set(
    [lo.center[0], lo.center[1], lo.torsion, hi.center[0], hi.center[1], hi.torsion],
    3 * m * n,
  );
  const rel = (/** @type {number[]} */ t) => t.map((v, a) => wrapDeg(v - home[a]));
  js.set([...rel(lo.centerJoints), ...rel(hi.centerJoints)], 3 * m * n);
  const indices = tubeIndices(m, n);
  // Its own index buffer (both are transferred), turned outward if the map reversed it.
  const joints = { positions: js, indices: indices.slice(), normals: new Float32Array(0) };
  if (signedVolume(js, joints.indices) < 0) {
    for (let t = 0; t < joints.indices.length; t += 3) {
      const b = joints.indices[t + 1];
      joints.indices[t + 1] = joints.indices[t + 2];
      joints.indices[t + 2] = b;
    }
  }
  joints.normals = vertexNormals(js, joints.indices);
  return {
    workspace: { positions: ws, indices, normals: vertexNormals(ws, indices) },
    joints,
  };
}

/**
 * A closed tube's triangles: `m` rings of `n` points (ring j's point k is vertex j·n + k),
 * quads between rings, fans from the bottom (m·n) and top (m·n + 1) caps; counter-clockwise
 * seen from outside for rings counter-clockwise seen from the top (the core's `tube`).
 * @param {number} m @param {number} n
 */
function tubeIndices(m, n) {
  const out = new Uint32Array(6 * n * (m - 1) + 6 * n);
  const id = (/** @type {number} */ j, /** @type {number} */ k) => j * n + (k % n);
  let t = 0;
  for (let j = 0; j + 1 < m; j++) {
    for (let k = 0; k < n; k++) {
      const a = id(j, k);
      const b = id(j, k + 1);
      const c = id(j + 1, k + 1);
      const d = id(j + 1, k);
      out.set([a, b, c, a, c, d], t);
      t += 6;
    }
  }
  const bottom = m * n;
  const top = m * n + 1;
  for (let k = 0; k < n; k++) {
    out.set([bottom, id(0, k + 1), id(0, k), top, id(m - 1, k), id(m - 1, k + 1)], t);
    t += 6;
  }
  return out;
}

/** Σ v0·(v1 × v2)/6 over the triangles (positive when the normals point outward). */
export function signedVolume(
  /** @type {ArrayLike<number>} */ p,
  /** @type {ArrayLike<number>} */ idx,
) {
  let v = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const a = 3 * idx[t];
    const b = 3 * idx[t + 1];
    const c = 3 * idx[t + 2];
    v +=
      p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) -
      p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
      p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
  }
  return v / 6;
}
