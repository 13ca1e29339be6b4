// Every kinematics export of the package, as a user calls it, against the shared vectors
// (native-computed numbers) to 1e-12 and the paper's worked examples.
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertClose, vertebra as v, vectors } from "./helpers.mjs";

const limits = v.defaultLimits();
const design = v.presetDesign("parallel-actuators");

// Degenerate direct solutions (pitch = ±π/2) have leg 1 serially singular: B_11 is 0 up to
// rounding, so their working-mode flag depends on the libm (see /tmp/coord/wasm-notes.md).
function withoutNoise(direct) {
  return direct?.map((s) => (s.degenerate ? { ...s, valid: null, violations: null } : s));
}

test("poses.json: inverse, Jacobians and direct kinematics equal native to 1e-12", () => {
  const p = vectors("poses.json");
  assert.equal(p.cases.length, 72);
  for (const [k, c] of p.cases.entries()) {
    const d = v.presetDesign(c.design);
    const inverse = v.inverseKinematics(d, p.limits, c.orientation);
    assertClose(inverse, c.inverse, 1e-12, `cases[${k}].inverse`);
    const tt = v.yprToTiltTorsion(d, c.orientation);
    assertClose(tt, c.tiltTorsion, 1e-9, `cases[${k}].tiltTorsion`);
    if (inverse.length === 0) continue;
    const theta = inverse[0].theta;
    assertClose(
      v.jacobians(d, p.limits, c.orientation, theta),
      c.jacobians,
      1e-12,
      `cases[${k}].jacobians`,
    );
    assertClose(
      withoutNoise(v.directKinematics(d, p.limits, theta)),
      withoutNoise(c.direct),
      1e-12,
      `cases[${k}].direct`,
    );
  }
});

test("paper.json: the paper's Figs. 13 and 14 and the presets' home poses", () => {
  const p = vectors("paper.json");
  for (const c of p.inverse) {
    const d = v.presetDesign(c.design);
    const s = v.inverseKinematics(d, limits, c.orientation);
    assert.equal(s.length, 4);
    assert.deepEqual(s[0].workingMode, [1, 1]);
    assertClose(s[0].theta, c.homeMode, p.tolerance);
    assertClose([s[0].theta[0], s[2].theta[0]], c.theta1, p.tolerance);
    assertClose([s[0].theta[1], s[1].theta[1]], c.theta2, p.tolerance);
  }
  for (const c of p.direct) {
    const s = v.directKinematics(v.presetDesign(c.design), limits, c.theta);
    assert.equal(s.length, c.solutions.length);
    for (const w of c.solutions) {
      const tol = w.looseTolerance ?? p.tolerance;
      const hit = s.find(
        (g) =>
          Math.abs(g.orientation.pitch - w.pitch) <= tol &&
          Math.abs(g.orientation.roll - w.roll) <= tol,
      );
      assert.ok(hit, `no direct solution at pitch ${w.pitch}, roll ${w.roll}`);
      assert.equal(hit.degenerate, w.degenerate);
      if (w.assemblyMode !== undefined) assert.equal(hit.assemblyMode, w.assemblyMode);
      if (!w.degenerate) assert.equal(hit.valid, w.valid);
    }
  }
  for (const c of p.home) {
    const d = v.presetDesign(c.design);
    const home = v.homeOrientation(d);
    const j = v.jacobians(d, limits, home, c.theta);
    assertClose(j.condA, c.condA, 1e-12);
    assertClose(j.detA, c.detA, 1e-12);
    assertClose([j.b[0][0], j.b[1][1], j.b[2][2]], c.bDiagonal, 1e-12);
    assert.deepEqual(v.checkPose(d, limits, home, c.theta), { valid: true, violations: [] });
  }
});

test("presets, limits and constraint names", () => {
  assert.deepEqual(v.presetNames(), ["parallel-actuators", "parallel-axes", "orthogonal-axes"]);
  for (const name of v.presetNames()) {
    const d = v.presetDesign(name);
    assert.equal(d.legs.length, 2);
    assert.deepEqual(v.validateDesign(d), d);
    assert.deepEqual(new v.Design(d).spec(), d);
    assert.deepEqual(v.Design.preset(name).spec(), d);
  }
  assert.deepEqual(limits, {
    coneLimit: Math.PI / 4,
    baseClearance: 0.2,
    rodClearance: 0.1,
    singularityMargin: 0.05,
    kneeConeRotation: 0,
  });
  const paper = v.paperPrototypeLimits();
  assert.equal(paper.coneLimit, (37.3 * Math.PI) / 180);
  assert.equal(paper.kneeConeRotation, (14.3 * Math.PI) / 180);
  assert.deepEqual(v.validateDesign(design), design);
  // The paper's prototype limits reproduce its θ1, θ2 ∈ [−17°, 38°] (docs/design.md, Workspace).
  const deg = (x) => (x * 180) / Math.PI;
  const ranges = v.computeWorkspace(design, paper).jointRangesFromHome;
  for (const i of [0, 1]) {
    assertClose(deg(ranges[i][0]), -17, 0.05 / 17);
    assertClose(deg(ranges[i][1]), 38, 0.5 / 38);
  }
  // …and θ3 − home ∈ [−35°, 35°] (docs/prototype.md).
  assertClose(deg(ranges[2][0]), -35, 0.5 / 35);
  assertClose(deg(ranges[2][1]), 35, 0.5 / 35);
  const names = v.constraintNames();
  assert.equal(names.length, 13);
  assert.equal(names[0], "unreachable_leg1");
  assert.equal(names[12], "rod_rod");
  // A design with a missing home gets the default one; axes are re-normalised.
  const { home, ...noHome } = design;
  assert.deepEqual(v.validateDesign(noHome).home, home);
  const sloppy = structuredClone(design);
  sloppy.legs[0].axis = [1.00001, 0, 0];
  assert.deepEqual(v.validateDesign(sloppy).legs[0].axis, [1, 0, 0]);
});

test("orientation conversions round-trip", () => {
  const ypr = { yaw: 0.7, pitch: -0.3, roll: 0.2 };
  for (const name of v.presetNames()) {
    const d = v.presetDesign(name);
    const tt = v.yprToTiltTorsion(d, ypr);
    assertClose(v.tiltTorsionToYpr(d, tt), ypr, 1e-12);
    const h = new v.Design(d);
    assertClose(h.tiltTorsionToYpr(h.yprToTiltTorsion(ypr)), ypr, 1e-12);
    assert.equal(v.yprToTiltTorsion(d, v.homeOrientation(d)).tilt, 0);
    assert.deepEqual(h.homeOrientation(), v.homeOrientation(d));
  }
  const q = v.yprToQuaternion(ypr);
  assertClose(Math.hypot(q.w, q.x, q.y, q.z), 1, 1e-15);
  assertClose(v.quaternionToYpr(q), ypr, 1e-12);
  assertClose(v.quaternionToYpr({ w: 2, x: 0, y: 0, z: 0 }), { yaw: 0, pitch: 0, roll: 0 }, 0);
  assertClose(
    v.yprToQuaternion({ yaw: Math.PI / 2, pitch: 0, roll: 0 }),
    {
      w: Math.SQRT1_2,
      x: 0,
      y: 0,
      z: Math.SQRT1_2,
    },
    1e-15,
  );
});

test("inverse then direct kinematics closes the loop; the handle agrees", () => {
  const h = new v.Design(design);
  for (let k = 0; k < 200; k++) {
    const tt = {
      azimuth: ((k * 0.731) % 6.28) - 3.14,
      tilt: (k % 7) * 0.05,
      torsion: ((k % 5) - 2) * 0.05,
    };
    const ypr = v.tiltTorsionToYpr(design, tt);
    const inverse = v.inverseKinematics(design, limits, ypr);
    assert.deepEqual(h.inverseKinematics(limits, ypr), inverse);
    for (const s of inverse) {
      const direct = v.directKinematics(design, limits, s.theta);
      assert.deepEqual(h.directKinematics(limits, s.theta), direct);
      const back = direct.some(
        (o) =>
          Math.abs(o.orientation.pitch - ypr.pitch) < 1e-9 &&
          Math.abs(o.orientation.roll - ypr.roll) < 1e-9,
      );
      assert.ok(back, `direct kinematics of ${s.theta} misses ${JSON.stringify(ypr)}`);
      const check = v.checkPose(design, limits, ypr, s.theta);
      assert.deepEqual(check, { valid: s.valid, violations: s.violations });
      assert.deepEqual(h.checkPose(limits, ypr, s.theta), check);
    }
  }
});

test("Jacobians: home is isotropic for A; singular poses give nulls, not Infinity", () => {
  const home = v.homeOrientation(design);
  const j = v.jacobians(design, limits, home, [0, 0, Math.PI / 4]);
  assertClose(j.condA, 1, 1e-12);
  assert.equal(j.singular, null);
  assert.equal(j.jInv.length, 3);
  const lock = { yaw: 0.3, pitch: Math.PI / 2, roll: 0 };
  const s = v.jacobians(design, limits, lock, [0, 0, 0.3]);
  assert.equal(s.jInv, null);
  assert.equal(s.condJInv, null);
  assert.ok(["serial", "parallel_and_serial"].includes(s.singular));
  assert.equal(JSON.stringify(JSON.parse(JSON.stringify(s))), JSON.stringify(s));
  assert.deepEqual(new v.Design(design).jacobians(limits, lock, [0, 0, 0.3]), s);
});

test("pose geometry: rods and cranks have their lengths", () => {
  const theta = [0.1, -0.05, 0.8];
  const s = v.directKinematics(design, limits, theta)[0];
  const g = v.poseGeometry(design, s.orientation, theta);
  assert.deepEqual(new v.Design(design).poseGeometry(s.orientation, theta), g);
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  for (const i of [0, 1]) {
    assertClose(dist(g.tips[i], g.knees[i]), design.legs[i].rodLength, 1e-12);
    assertClose(dist(g.knees[i], g.pivots[i]), design.legs[i].crankLength, 1e-12);
    assertClose(dist(g.tips[i], [0, 0, 0]), design.legs[i].platformRadius, 1e-12);
  }
  assert.deepEqual(Object.keys(g).sort(), [
    "axes",
    "fixedFromMobile",
    "kneeConeAxes",
    "knees",
    "leg3Axes",
    "pivots",
    "platformNormal",
    "tips",
  ]);
  assertClose(
    g.platformNormal,
    g.fixedFromMobile.map((row) => row[2]),
    0,
  );
});
