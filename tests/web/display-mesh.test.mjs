// The page's displayed surfaces (the worker's `Workspace.displayMeshesDeg`, the core's
// `sampled_surfaces`) are the core's meshes (`Workspace.mesh`) when they keep every ray, and at
// the page's DISPLAY_SAMPLES points per slice stay closed, outward and on the same volume.
import assert from "node:assert/strict";
import { createRequire } from "node:module";
import { test } from "node:test";
import { DISPLAY_SAMPLES } from "../../web/src/explore/mesh.js";

const v = createRequire(import.meta.url)("../../binding/pkg-node/vertebra.js");
const DEG = 180 / Math.PI;

/** A finished workspace job of a preset, with the core's full meshes in degrees. */
function workspace(preset, options = {}) {
  const handle = new v.Workspace(v.presetDesign(preset), v.defaultLimits(), options);
  const r = handle.result();
  const core = (surface) => {
    const m = handle.mesh(surface);
    return {
      positions: Float64Array.from(m.positions, (x) => x * DEG),
      normals: m.normals,
      indices: m.indices,
    };
  };
  return {
    handle,
    core: { workspace: core("workspace"), joints: core("joints") },
    rays: r.slices[0].x.length,
    slices: r.slices.length,
  };
}

/** Each directed edge is used once, and its reverse once: closed and consistently oriented. */
function closedAndOriented(indices) {
  const edges = new Map();
  for (let t = 0; t < indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const key = `${indices[t + e]},${indices[t + ((e + 1) % 3)]}`;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  for (const [key, n] of edges) {
    const [a, b] = key.split(",");
    if (n !== 1 || edges.get(`${b},${a}`) !== 1) return false;
  }
  return true;
}

/** Σ v0·(v1 × v2)/6 over the triangles (positive when the normals point outward). */
function signedVolume(p, idx) {
  let vol = 0;
  for (let t = 0; t < idx.length; t += 3) {
    const [a, b, c] = [3 * idx[t], 3 * idx[t + 1], 3 * idx[t + 2]];
    vol +=
      p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) -
      p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
      p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
  }
  return vol / 6;
}

for (const preset of ["parallel-actuators", "orthogonal-axes"]) {
  test(`${preset}: every ray kept, the display meshes are the core's`, () => {
    const { handle, core, rays } = workspace(preset, { rays: 90 });
    for (const samples of [rays, 1000]) {
      const shown = handle.displayMeshesDeg(samples);
      for (const surface of ["workspace", "joints"]) {
        const a = shown[surface];
        const b = core[surface];
        assert.ok(a.positions instanceof Float32Array && a.normals instanceof Float32Array);
        assert.ok(a.indices instanceof Uint32Array);
        assert.deepEqual(Array.from(a.indices), Array.from(b.indices), surface);
        assert.equal(a.positions.length, b.positions.length);
        let worst = 0;
        let worstNormal = 0;
        for (let i = 0; i < a.positions.length; i++) {
          worst = Math.max(worst, Math.abs(a.positions[i] - b.positions[i]));
          worstNormal = Math.max(worstNormal, Math.abs(a.normals[i] - b.normals[i]));
        }
        // Float32 positions in degrees: a few 1e-5 degrees; the normals the core's (scaling
        // keeps their directions) to Float32.
        assert.ok(worst < 1e-4, `${surface}: ${worst}°`);
        assert.ok(worstNormal < 1e-6, `${surface} normals: ${worstNormal}`);
      }
    }
    handle.free();
  });
}

test("the paper's resolution shown at DISPLAY_SAMPLES points: closed, outward, the same volume", () => {
  const { handle, core, slices } = workspace("parallel-actuators");
  const shown = handle.displayMeshesDeg(DISPLAY_SAMPLES);
  handle.free();
  for (const surface of ["workspace", "joints"]) {
    const m = shown[surface];
    assert.equal(m.positions.length / 3, DISPLAY_SAMPLES * slices + 2);
    assert.equal(m.indices.length / 3, 2 * DISPLAY_SAMPLES * slices);
    assert.ok(closedAndOriented(m.indices), surface);
    const ours = signedVolume(m.positions, m.indices);
    const theirs = signedVolume(core[surface].positions, core[surface].indices);
    assert.ok(ours > 0 && Math.abs(ours / theirs - 1) < 0.01, `${surface}: ${ours} vs ${theirs}`);
    for (let k = 0; k < m.normals.length; k += 3) {
      const l = Math.hypot(m.normals[k], m.normals[k + 1], m.normals[k + 2]);
      assert.ok(Math.abs(l - 1) < 1e-5);
    }
  }
});

test("samples: a whole number from 3 to 100000, else one error naming it", () => {
  const handle = new v.Workspace(v.presetDesign("parallel-actuators"), v.defaultLimits(), {
    rays: 12,
    torsionStep: 0.5,
  });
  for (const bad of [2, 2.5, -1, 1e6, Number.NaN, Infinity, "120", null, undefined, {}]) {
    assert.throws(() => handle.displayMeshesDeg(bad), /^Error: samples: /, String(bad));
  }
  // Still usable afterwards; 3 points per slice is the least.
  const m = handle.displayMeshesDeg(3).workspace;
  assert.equal(m.positions.length / 3, 3 * handle.result().slices.length + 2);
  handle.free();
});
