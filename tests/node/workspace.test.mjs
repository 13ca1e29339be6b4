// The workspace exports as the page uses them: typed arrays of the right sizes and types, the
// incremental handle equal to the one-shot computation, closed meshes and their STL/OBJ text,
// torsion maps, and the parallel-actuators mirror symmetry of docs/design.md (Fig. 19).
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertClose, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const options = { rays: 72, torsionStep: 0.05 };

test("a slice: one entry per ray in typed arrays, boundary points valid", () => {
  const s = v.workspaceSlice(design, limits, 0.1, [0, 0], options);
  for (const k of ["azimuth", "tilt", "x", "y"]) {
    assert.ok(s[k] instanceof Float64Array, k);
    assert.equal(s[k].length, 72);
  }
  assert.ok(s.boundBy instanceof Uint8Array && s.boundBy.length === 72);
  assert.ok(s.joints instanceof Float64Array && s.joints.length === 3 * 72);
  assert.ok(s.nonStarRays instanceof Uint32Array);
  const names = v.constraintNames();
  for (let k = 0; k < 72; k++) {
    assertClose(s.x[k], s.tilt[k] * Math.cos(s.azimuth[k]), 1e-12);
    assert.ok(s.boundBy[k] < names.length, `ray ${k} bound by ${s.boundBy[k]}`);
    // The boundary point is a valid pose with the returned joints.
    const tt = { azimuth: s.azimuth[k], tilt: s.tilt[k], torsion: 0.1 };
    const ypr = v.tiltTorsionToYpr(design, tt);
    const theta = Array.from(s.joints.subarray(3 * k, 3 * k + 3));
    assert.equal(v.checkPose(design, limits, ypr, theta).valid, true, `ray ${k}`);
  }
  assert.ok(s.area > 0);
  assert.equal(v.workspaceSlice(design, limits, 0, [2, 0], options), null);
});

test("Workspace: stepping with progress equals computeWorkspace", () => {
  const w = new v.Workspace(design, limits, options);
  const first = w.progress();
  assert.deepEqual(first, {
    slices: 0,
    maxSlices: 2 * Math.floor(Math.PI / 0.05) + 1,
    torsion: null,
    done: false,
  });
  const order = [];
  for (let s = w.step(); s !== null; s = w.step()) {
    order.push(s.torsion);
    assert.equal(w.progress().slices, order.length);
  }
  assert.equal(w.done(), true);
  assert.equal(order[0], 0);
  const whole = v.computeWorkspace(design, limits, options);
  const result = w.result();
  assert.equal(result.slices.length, order.length);
  assert.deepEqual(
    result.slices.map((s) => s.torsion),
    [...order].sort((a, b) => a - b),
  );
  assert.deepEqual(result.torsionRange, whole.torsionRange);
  assert.deepEqual(result.jointRangesFromHome, whole.jointRangesFromHome);
  assertClose(Array.from(result.slices[3].x), Array.from(whole.slices[3].x), 0);
  for (const [i, [lo, hi]] of result.jointRangesFromHome.entries()) {
    assert.ok(lo < 0 && hi > 0, `joint ${i}: home inside [${lo}, ${hi}]`);
  }
  assert.ok(["center_invalid", "torsion_limit"].includes(result.stopUp));
  const js = w.jointSpace();
  const points = result.slices.reduce((n, s) => n + s.x.length, 0);
  assert.equal(js.joints.length, 3 * points);
  assert.equal(js.torsion.length, points);
  assert.deepEqual(js.rangesFromHome, result.jointRangesFromHome);
  w.free();
});

test("meshes are closed, with STL and OBJ exports", () => {
  const w = new v.Workspace(design, limits, options);
  for (const surface of ["workspace", "joints"]) {
    const m = w.mesh(surface);
    assert.ok(m.positions instanceof Float64Array && m.indices instanceof Uint32Array);
    assert.equal(m.normals.length, m.positions.length);
    const vertices = m.positions.length / 3;
    assert.ok(m.indices.every((i) => i < vertices));
    // Closed: every undirected edge is shared by exactly two triangles.
    const edges = new Map();
    for (let t = 0; t < m.indices.length; t += 3) {
      for (const [a, b] of [
        [0, 1],
        [1, 2],
        [2, 0],
      ]) {
        const [p, q] = [m.indices[t + a], m.indices[t + b]];
        const key = p < q ? `${p},${q}` : `${q},${p}`;
        edges.set(key, (edges.get(key) ?? 0) + 1);
      }
    }
    assert.ok(
      [...edges.values()].every((n) => n === 2),
      `${surface} mesh is not closed`,
    );
    const stl = w.stl(surface, "vertebra");
    assert.ok(stl.startsWith("solid vertebra\n") && stl.endsWith("endsolid vertebra\n"));
    assert.equal(stl.match(/facet normal/g).length, m.indices.length / 3);
    const obj = w.obj(surface);
    assert.equal(obj.match(/^v /gm).length, vertices);
    assert.equal(obj.match(/^f /gm).length, m.indices.length / 3);
    const bin = w.stlBinary(surface);
    assert.ok(bin instanceof Uint8Array);
    assert.equal(bin.length, 84 + 50 * (m.indices.length / 3));
  }
  w.free();
});

test("torsion map: typed-array grids, valid at home", () => {
  const m = v.torsionMap(design, limits, 0, { resolution: 21, extent: 1 });
  assert.equal(m.resolution, 21);
  for (const k of ["valid", "firstBroken"])
    assert.ok(m[k] instanceof Uint8Array && m[k].length === 441);
  for (const k of ["detA", "inverseCondition"])
    assert.ok(m[k] instanceof Float64Array && m[k].length === 441);
  const centre = 10 * 21 + 10;
  assert.equal(m.valid[centre], 1);
  assert.equal(m.firstBroken[centre], 255);
  for (let i = 0; i < 441; i++) assert.equal(m.valid[i] === 1, m.firstBroken[i] === 255);
  assert.ok(m.valid.includes(0));
  assertClose(m.detA[centre], 1, 0.05);
});

test("parallel actuators: the slice at −ψ mirrors the slice at +ψ (azimuth → π − azimuth)", () => {
  const rays = 72;
  const up = v.workspaceSlice(design, limits, 0.15, [0, 0], { rays, starScanStep: 0 });
  const down = v.workspaceSlice(design, limits, -0.15, [0, 0], { rays, starScanStep: 0 });
  // Ray k at angle 2πk/rays maps to ray (rays/2 − k) mod rays under x → −x.
  for (let k = 0; k < rays; k++) {
    const m = (rays / 2 - k + rays) % rays;
    assertClose(down.tilt[m], up.tilt[k], 1e-3, `ray ${k}`);
  }
});
