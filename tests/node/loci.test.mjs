// The singularity loci and the knee-cone rotation through wasm (issue 13): `singularLoci`
// equals the native `vertebra map` loci point for point, `kneeConeAxes` turns the cones towards
// the mid-plane as mirror images, and bad input throws naming the field.
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertClose, cliJson, thrown, vertebra as v } from "./helpers.mjs";

const DEG = Math.PI / 180;
const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();

const cli = cliJson;

test("singularLoci equals vertebra map's loci", () => {
  const torsion = 10 * DEG;
  const grid = { resolution: 31, extent: 80 * DEG, center: [0, 0] };
  const got = v.singularLoci(design, limits, torsion, grid);
  const want = cli([
    "map",
    "--torsion",
    String(torsion),
    "--resolution",
    "31",
    "--extent-deg",
    "80",
  ]).loci;
  assert.ok(got.detA.length > 0 && got.detB[0].length > 0 && got.detB[1].length > 0);
  assertClose(
    [got.detA, got.detB[0], got.detB[1], got.cosPitch],
    [want.det_a, want.det_b_leg1, want.det_b_leg2, want.cos_pitch],
    1e-12,
  );
  // Near home nothing is singular: empty lists, not an error.
  const near = v.singularLoci(design, limits, 0, { resolution: 11, extent: 10 * DEG });
  assert.deepEqual([near.detA, near.detB, near.cosPitch], [[], [[], []], []]);
});

test("kneeConeAxes turns both cones towards x = 0, mirror images", () => {
  const home = v.homeOrientation(design);
  const theta = [0, 0, Math.PI / 4];
  const flat = v.kneeConeAxes(design, limits, home, theta);
  assertClose(
    flat,
    [
      [0, 0, 1],
      [0, 0, 1],
    ],
    1e-12,
  );
  const g = 14.3 * DEG;
  const turned = v.kneeConeAxes(design, { ...limits, kneeConeRotation: g }, home, theta);
  assertClose(
    turned,
    [
      [-Math.sin(g), 0, Math.cos(g)],
      [Math.sin(g), 0, Math.cos(g)],
    ],
    1e-12,
  );
});

test("bad input names the field", () => {
  assert.match(thrown(() => v.singularLoci(design, limits, Number.NaN)).message, /^torsion: /);
  assert.match(
    thrown(() => v.singularLoci(design, { kneeConeRotation: 4 }, 0)).message,
    /^limits\.kneeConeRotation: /,
  );
  assert.match(
    thrown(() => v.singularLoci(design, limits, 0, { resolution: 0 })).message,
    /resolution/,
  );
  assert.match(
    thrown(() => v.kneeConeAxes(design, limits, { yaw: 0, pitch: 0 }, [0, 0, 0])).message,
    /^ypr/,
  );
});
