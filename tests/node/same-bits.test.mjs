// The native core and its wasm build compute the same bits (issue 14: "the page and the CLI
// agree to the last digit"). The paper-resolution workspace of each preset under both limit
// sets, from `vertebra workspace` and from the wasm `Workspace`, is compared number by number
// with ===: every slice's torsion, centre and area, every boundary point (x, y, azimuth, tilt,
// the constraint that stops it) and its joints, the ranges. It failed before the core took its
// sines, cosines and arc functions from one library on every target (crate/src/math.rs): the
// platforms' functions differ in the last bit, and slice 1 of the parallel-axes design already
// had a boundary point 8e-5 rad away, the next slices' centres following it.
import assert from "node:assert/strict";
import { test } from "node:test";
import { cliJson, vertebra as v } from "./helpers.mjs";

const PRESETS = ["parallel-actuators", "parallel-axes", "orthogonal-axes"];
const LIMITS = {
  default: () => v.defaultLimits(),
  "paper-prototype": () => v.paperPrototypeLimits(),
};

/** `a === b`, or the path of the first difference. */
function same(a, b, path) {
  assert.ok(a === b, `${path}: native ${a} ≠ wasm ${b}`);
}

for (const [limitsName, limits] of Object.entries(LIMITS)) {
  test(`the paper-resolution workspace is the same bits natively and in wasm (${limitsName} limits)`, () => {
    for (const preset of PRESETS) {
      const native = cliJson(["workspace", "--design", preset, "--limits", limitsName]);
      const job = new v.Workspace(v.presetDesign(preset), limits(), undefined);
      const wasm = job.result();
      job.free();
      const at = `${preset}`;
      assert.equal(wasm.slices.length, native.slices.length, `${at}: slices`);
      assert.ok(wasm.slices.length > 10, `${at}: ${wasm.slices.length} slices`);
      const byTorsion = (s) => [...s].sort((a, b) => a.torsion - b.torsion);
      const [ns, ws] = [byTorsion(native.slices), byTorsion(wasm.slices)];
      const names = v.constraintNames();
      for (const [i, n] of ns.entries()) {
        const w = ws[i];
        const s = `${at} slice ${i}`;
        same(n.torsion, w.torsion, `${s} torsion`);
        same(n.center[0], w.center[0], `${s} centre x`);
        same(n.center[1], w.center[1], `${s} centre y`);
        same(n.area, w.area, `${s} area`);
        same(n.star_shaped, w.starShaped, `${s} star-shaped`);
        assert.equal(w.x.length, n.boundary.length, `${s} rays`);
        for (const [k, p] of n.boundary.entries()) {
          const r = `${s} ray ${k}`;
          same(p.x, w.x[k], `${r} x`);
          same(p.y, w.y[k], `${r} y`);
          same(p.azimuth, w.azimuth[k], `${r} azimuth`);
          same(p.tilt, w.tilt[k], `${r} tilt`);
          same(p.bound_by ?? null, names[w.boundBy[k]] ?? null, `${r} bound by`);
          for (let j = 0; j < 3; j++) same(n.joints[k][j], w.joints[3 * k + j], `${r} θ${j + 1}`);
        }
      }
      for (let e = 0; e < 2; e++)
        same(native.torsion_range[e], wasm.torsionRange[e], `${at} torsion range`);
      for (let j = 0; j < 3; j++)
        for (let e = 0; e < 2; e++)
          same(native.joint_ranges[j][e], wasm.jointRanges[j][e], `${at} joint range θ${j + 1}`);
    }
  });
}
