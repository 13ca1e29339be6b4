// The page's displayed surfaces (web/src/explore/mesh.js, built in the worker from the slices)
// are the core's meshes (crate/src/workspace/mesh.rs) when they keep every ray, and with fewer
// samples stay closed, outward and on the same volume within a few percent.
import assert from "node:assert/strict";
import { createRequire } from "node:module";
import { test } from "node:test";
import { DISPLAY_SAMPLES, displayMeshes, signedVolume } from "../../web/src/explore/mesh.js";

const v = createRequire(import.meta.url)("../../binding/pkg-node/vertebra.js");
const DEG = 180 / Math.PI;
const deg = (a) => Float64Array.from(a, (x) => x * DEG);

/** A workspace of the core, its result as the worker sends it (compact slices, degrees). */
function workspace(preset, options = {}) {
  const handle = new v.Workspace(v.presetDesign(preset), v.defaultLimits(), options);
  const r = handle.result();
  const result = {
    homeJoints: Array.from(r.homeJoints, (x) => x * DEG),
    slices: r.slices.map((s) => ({
      torsion: s.torsion * DEG,
      center: Array.from(s.center, (x) => x * DEG),
      centerJoints: Array.from(s.centerJoints, (x) => x * DEG),
      x: deg(s.x),
      y: deg(s.y),
      joints: deg(s.joints),
    })),
  };
  const core = (surface) => {
    const m = handle.mesh(surface);
    return { positions: deg(m.positions), indices: Uint32Array.from(m.indices) };
  };
  const meshes = { workspace: core("workspace"), joints: core("joints") };
  handle.free();
  return { result, core: meshes, rays: r.slices[0].x.length };
}

/** Each undirected edge is used by exactly two triangles, once in each direction. */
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

for (const preset of ["parallel-actuators", "orthogonal-axes"]) {
  test(`${preset}: every ray kept, the display meshes are the core's`, () => {
    const { result, core, rays } = workspace(preset, { rays: 90 });
    const shown = displayMeshes(result, rays);
    for (const surface of ["workspace", "joints"]) {
      const a = shown[surface];
      const b = core[surface];
      assert.deepEqual(Array.from(a.indices), Array.from(b.indices), surface);
      assert.equal(a.positions.length, b.positions.length);
      let worst = 0;
      for (let i = 0; i < a.positions.length; i++)
        worst = Math.max(worst, Math.abs(a.positions[i] - b.positions[i]));
      // Float32 positions in degrees: a few 1e-5 degrees.
      assert.ok(worst < 1e-4, `${surface}: ${worst}°`);
      assert.equal(a.normals.length, a.positions.length);
    }
  });
}

test("the paper's resolution shown at DISPLAY_SAMPLES points: closed, outward, the same volume", () => {
  const { result, core } = workspace("parallel-actuators");
  const shown = displayMeshes(result);
  const slices = result.slices.length;
  for (const surface of ["workspace", "joints"]) {
    const m = shown[surface];
    assert.equal(m.positions.length / 3, DISPLAY_SAMPLES * slices + 2);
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

test("no slices: empty meshes", () => {
  const m = displayMeshes({ slices: [], homeJoints: [0, 0, 0] });
  assert.equal(m.workspace.positions.length, 0);
  assert.equal(m.joints.indices.length, 0);
});
