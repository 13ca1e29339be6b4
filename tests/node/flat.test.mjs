// The per-frame path without objects (issue 11 item 4): the flat Design methods and
// Eel.frameInto write exactly what the object-returning calls return, in the documented
// layouts (FlatLayouts in the .d.ts), at the shared vectors' poses; bad arrays throw an Error
// naming the argument.
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertClose, thrown, vertebra as v, vectors } from "./helpers.mjs";

const names = v.constraintNames();
const limits = v.defaultLimits();
const flatLimits = new Float64Array(v.limitsToArray(limits));
const { cases } = vectors("poses.json");
const L = v.flatLayouts();

const bitsOf = (violations) => violations.reduce((b, n) => b | (1 << names.indexOf(n)), 0);
const decode = (bits) => names.filter((_, k) => bits & (1 << k));

test("layouts and limits as an array", () => {
  assert.deepEqual(L, {
    limits: 5,
    ypr: 3,
    theta: 3,
    pose: 6,
    solution: 7,
    geometry: 51,
    eelVertebra: 47,
  });
  assert.deepEqual(Array.from(flatLimits), [
    limits.coneLimit,
    limits.baseClearance,
    limits.rodClearance,
    limits.singularityMargin,
    limits.kneeConeRotation,
  ]);
});

test("inverse, direct, pose check and geometry equal the object calls at the shared poses", () => {
  const out = new Float64Array(4 * L.solution);
  const geometry = new Float64Array(L.geometry);
  let solutions = 0;
  for (const [k, c] of cases.entries()) {
    const d = v.Design.preset(c.design);
    const o = c.orientation;
    const ypr = new Float64Array([o.yaw, o.pitch, o.roll]);
    const inverse = d.inverseKinematics(limits, o);
    const n = d.inverseKinematicsInto(flatLimits, ypr, out);
    assert.equal(n, inverse.length, `case ${k}`);
    inverse.forEach((s, i) => {
      const row = Array.from(out.subarray(i * L.solution, (i + 1) * L.solution));
      const want = [...s.theta, ...s.workingMode, s.valid ? 1 : 0, bitsOf(s.violations)];
      assert.deepEqual(row, want, `case ${k} inverse ${i}`);
      assert.deepEqual(decode(row[6]), s.violations);
      const pose = new Float64Array([o.yaw, o.pitch, o.roll, ...s.theta]);
      assert.equal(
        d.checkPoseFlat(flatLimits, pose),
        bitsOf(d.checkPose(limits, o, s.theta).violations),
      );
      d.poseGeometryInto(pose, geometry);
      const g = d.poseGeometry(o, s.theta);
      const wantGeometry = [
        g.pivots,
        g.axes,
        g.knees,
        g.tips,
        g.leg3Axes,
        g.kneeConeAxes,
        [g.platformNormal],
        g.fixedFromMobile,
      ].flat(2);
      assert.deepEqual(Array.from(geometry), wantGeometry, `case ${k} geometry ${i}`);
      solutions++;
    });
    if (inverse.length > 0) {
      const theta = inverse[0].theta;
      const direct = d.directKinematics(limits, theta);
      const m = d.directKinematicsInto(flatLimits, new Float64Array(theta), out);
      assert.equal(m, direct.length);
      direct.forEach((s, i) => {
        const row = Array.from(out.subarray(i * L.solution, (i + 1) * L.solution));
        const q = s.orientation;
        const want = [
          q.yaw,
          q.pitch,
          q.roll,
          s.degenerate ? 1 : 0,
          s.assemblyMode,
          s.valid ? 1 : 0,
          bitsOf(s.violations),
        ];
        assert.deepEqual(row, want, `case ${k} direct ${i}`);
      });
      assertClose(
        Array.from(out.subarray(0, 3)),
        [c.direct[0].orientation.yaw, c.direct[0].orientation.pitch, c.direct[0].orientation.roll],
        1e-12,
      );
    }
    d.free();
  }
  assert.ok(solutions > 100, `${solutions} solutions`);
});

test("Eel.frameInto holds Eel.frame's arrays, vertebra after vertebra", () => {
  const spec = v.presetDesign("parallel-actuators");
  const eel = new v.Eel(spec, limits);
  for (const t of [0, 0.37, 2.5]) {
    const f = eel.frame(t);
    const n = f.vertebrae;
    const out = new Float64Array(n * L.eelVertebra);
    assert.equal(eel.frameInto(t, out), n);
    for (let k = 0; k < n; k++) {
      const row = Array.from(out.subarray(k * L.eelVertebra, (k + 1) * L.eelVertebra));
      const part = (a, size) => Array.from(a.subarray(k * size, (k + 1) * size));
      const want = [
        ...part(f.bends, 3),
        ...part(f.positions, 3),
        ...part(f.rotations, 9),
        f.valid[k],
        f.violations[k],
        ...part(f.theta, 3),
        ...part(f.thetaDot, 3),
        ...part(f.tiltTorsion, 3),
        ...part(f.knees, 6),
        ...part(f.tips, 6),
        ...part(f.fixedFromMobile, 9),
      ];
      assert.deepEqual(row, want, `t ${t} vertebra ${k}`);
    }
  }
  assert.match(
    thrown(() => eel.frameInto(0, new Float64Array(3))).message,
    /^out: must be a Float64Array of 470 numbers$/,
  );
  eel.free();
});

test("bad flat arguments throw an Error naming the argument", () => {
  const d = v.Design.preset("parallel-actuators");
  const ypr = new Float64Array([0.8, 0.1, 0]);
  const out = new Float64Array(28);
  const pose = new Float64Array([0.8, 0.1, 0, 0, 0, 0.8]);
  for (const [f, message] of [
    [
      () => d.inverseKinematicsInto([0.7, 0.2, 0.1, 0.05, 0], ypr, out),
      /^limits: must be a Float64Array of 5 numbers$/,
    ],
    [
      () => d.inverseKinematicsInto(new Float64Array(4), ypr, out),
      /^limits: must be a Float64Array of 5 numbers$/,
    ],
    [
      () => d.inverseKinematicsInto(new Float64Array([-1, 0.2, 0.1, 0.05, 0]), ypr, out),
      /^limits\.coneLimit: /,
    ],
    [
      () => d.inverseKinematicsInto(flatLimits, new Float64Array([0, Number.NaN, 0]), out),
      /^ypr\[1\]: must be a finite number$/,
    ],
    [
      () => d.inverseKinematicsInto(flatLimits, null, out),
      /^ypr: must be a Float64Array of 3 numbers$/,
    ],
    [
      () => d.inverseKinematicsInto(flatLimits, ypr, new Float64Array(27)),
      /^out: must be a Float64Array of 28 numbers$/,
    ],
    [
      () => d.inverseKinematicsInto(flatLimits, ypr, new Float32Array(28)),
      /^out: must be a Float64Array of 28 numbers$/,
    ],
    [
      () => d.directKinematicsInto(flatLimits, new Float64Array(2), out),
      /^theta: must be a Float64Array of 3 numbers$/,
    ],
    [
      () => d.checkPoseFlat(flatLimits, new Float64Array(5)),
      /^pose: must be a Float64Array of 6 numbers$/,
    ],
    [
      () => d.poseGeometryInto(pose, new Float64Array(50)),
      /^out: must be a Float64Array of 51 numbers$/,
    ],
    [() => v.limitsToArray({ coneLimit: "x" }), /^limits\.coneLimit: /],
  ]) {
    const e = thrown(f);
    assert.ok(e instanceof Error, String(e));
    assert.match(e.message, message);
  }
  // A failed call leaves the caller's array as it was.
  out.fill(7);
  thrown(() => d.inverseKinematicsInto(flatLimits, new Float64Array([0, Number.NaN, 0]), out));
  assert.ok(out.every((x) => x === 7));
  d.free();
});
