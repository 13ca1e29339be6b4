// The page's facade on the flat per-frame path (web/src/kinematics/{poses,flat,swim}.js over
// the Design handle's *Into methods and Eel.frameInto) gives exactly what the object API gives
// at the shared vectors' poses, in the facade's degrees: inverse and direct kinematics, the pose
// check, the geometry (with the knee cones turned by the paper-prototype limits), the readouts
// (tilt-and-torsion, det A, det B, condition numbers, singular flag), the tilt-and-torsion
// drive's conversion, the nearest-solution choice and the eel's frames. The wasm binary is the
// page's (binding/pkg-web), resolved for "vertebra-wasm" as Vite does.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { test } from "node:test";
import { repo, v } from "./page-wasm.mjs";

const { loadKinematics } = await import("../../web/src/kinematics/poses.js");
const { Swimmer } = await import("../../web/src/kinematics/swim.js");
const { gaitFromUi, limitsToUi } = await import("../../web/src/kinematics/wasm.js");

const { cases } = JSON.parse(readFileSync(new URL("tests/vectors/poses.json", repo), "utf8"));
const DEG = Math.PI / 180;
const deg = (x) => x / DEG;
const yprDeg = (o) => ({ yaw: deg(o.yaw), pitch: deg(o.pitch), roll: deg(o.roll) });
const rad = (o) => ({ yaw: o.yaw * DEG, pitch: o.pitch * DEG, roll: o.roll * DEG });
const kin = await loadKinematics();

/** Every shared pose, under both named limit sets (paper-prototype turns the knee cones). */
function* poses() {
  for (const limitsName of ["default", "paper-prototype"]) {
    kin.useLimits(kin.limitsPresetUi(limitsName));
    for (const [k, c] of cases.entries()) {
      if (kin.presetName !== c.design) kin.usePreset(c.design);
      yield { label: `${limitsName} case ${k} (${c.design})`, c, d: kin.handle, l: kin.limits };
    }
  }
}

test("inverse and direct kinematics equal the object API, in degrees", () => {
  let inverse = 0;
  let direct = 0;
  for (const { label, c, d, l } of poses()) {
    // The facade takes degrees: the object API at the very radians it passes, deg·(π/180).
    const ypr = yprDeg(c.orientation);
    const want = d.inverseKinematics(l, rad(ypr)).map((s) => ({ ...s, theta: s.theta.map(deg) }));
    const got = kin.inverse(ypr);
    assert.deepStrictEqual(got, want, label);
    inverse += got.length;
    for (const s of want) {
      const wantDirect = d
        .directKinematics(
          l,
          s.theta.map((x) => x * DEG),
        )
        .map((o) => ({ ...o, orientation: yprDeg(o.orientation) }));
      const gotDirect = kin.direct(s.theta);
      assert.deepStrictEqual(gotDirect, wantDirect, `${label} direct of ${s.workingMode}`);
      direct += gotDirect.length;
    }
  }
  // Real work was compared (the vectors have reachable poses with four solutions).
  assert.ok(inverse > 400 && direct > 1000, `${inverse} inverse, ${direct} direct solutions`);
});

test("the inverse solutions match the native vectors (default limits)", () => {
  kin.useLimits(kin.defaultLimitsUi());
  for (const [k, c] of cases.entries()) {
    kin.usePreset(c.design);
    const got = kin.inverse(yprDeg(c.orientation));
    assert.equal(got.length, c.inverse.length, `case ${k}`);
    got.forEach((s, i) => {
      const w = c.inverse[i];
      for (let j = 0; j < 3; j++) assert.ok(Math.abs(s.theta[j] * DEG - w.theta[j]) < 1e-12);
      assert.deepEqual(s.workingMode, w.workingMode);
      assert.equal(s.valid, w.valid);
      assert.deepEqual(s.violations, w.violations);
    });
  }
});

test("the nearest-solution choice equals the object API's nearestInverse / nearestDirect", () => {
  let inverse = 0;
  let direct = 0;
  let notFirst = 0;
  for (const { label, c, d } of poses()) {
    const ypr = yprDeg(c.orientation);
    const solutions = kin.inverse(ypr);
    // Previous joints: each solution's own, nudged, and two away from all of them.
    const previous = [
      ...solutions.map((s) => s.theta.map((x, j) => x + 3 * (j + 1))),
      [0, 0, 0],
      [170, -170, 90],
    ];
    for (const p of previous) {
      const list = solutions.map((s) => ({ ...s, theta: s.theta.map((x) => x * DEG) }));
      const want = d.nearestInverse(
        list,
        p.map((x) => x * DEG),
      );
      const got = kin.nearestInverse(solutions, p);
      assert.equal(got, want ?? -1, `${label} inverse from ${p}`);
      inverse++;
      if (got > 0) notFirst++;
    }
    for (const s of solutions) {
      const candidates = kin.direct(s.theta);
      for (const p of [ypr, ...candidates.map((o) => o.orientation), kin.homeYpr()]) {
        const list = candidates.map((o) => ({ ...o, orientation: rad(o.orientation) }));
        const want = d.nearestDirect(list, rad(p));
        const got = kin.nearestDirect(candidates, p);
        assert.equal(got, want ?? -1, `${label} direct of ${s.theta} from ${JSON.stringify(p)}`);
        direct++;
        if (got > 0) notFirst++;
      }
    }
  }
  // Real choices were compared: many, and not always the first candidate.
  assert.ok(inverse > 400 && direct > 1000 && notFirst > 500, `${inverse} ${direct} ${notFirst}`);
  // None to choose from: -1 (the object API's null).
  assert.equal(kin.nearestInverse([], [0, 0, 0]), -1);
  assert.equal(kin.nearestDirect([], kin.homeYpr()), -1);
  // The flat forms' guards name the argument.
  const h = kin.handle;
  const rows = new Float64Array(28);
  const three = new Float64Array(3);
  assert.throws(() => h.nearestInverseFlat(rows, 5, three), /^Error: count: /);
  assert.throws(() => h.nearestDirectFlat(rows, 1.5, three), /^Error: count: /);
  assert.throws(() => h.nearestDirectFlat(new Float64Array(27), 1, three), /^Error: solutions: /);
  rows[2] = Number.NaN;
  assert.throws(() => h.nearestInverseFlat(rows, 1, three), /^Error: solutions\[2\]: /);
  assert.throws(
    () => h.nearestDirectFlat(new Float64Array(28), 1, [0, 0, 0]),
    /^Error: previous: /,
  );
});

test("pose check, geometry, readouts and one frame equal the object API", () => {
  let poseCount = 0;
  let turned = 0;
  for (const { label, c, d, l } of poses()) {
    const o = c.orientation;
    for (const s of d.inverseKinematics(l, o)) {
      const ypr = yprDeg(o);
      const theta = s.theta.map(deg);
      // The facade's radians are deg·(π/180) of its degrees: compare at those very numbers.
      const r = rad(ypr);
      const t = theta.map((x) => x * DEG);
      const check = d.checkPose(l, r, t);
      const geometry = d.poseGeometry(r, t);
      geometry.kneeConeAxes = d.kneeConeAxes(l, r, t);
      const j = d.jacobians(l, r, t);
      const readouts = {
        tt: (({ azimuth, tilt, torsion }) => ({
          azimuth: deg(azimuth),
          tilt: deg(tilt),
          torsion: deg(torsion),
        }))(d.yprToTiltTorsion(r)),
        detA: j.detA,
        detB: j.detB,
        condA: j.condA ?? Number.POSITIVE_INFINITY,
        condB: j.condB ?? Number.POSITIVE_INFINITY,
        condJInv: j.condJInv ?? Number.POSITIVE_INFINITY,
        singular: j.singular,
      };
      assert.deepStrictEqual(kin.checkPose(ypr, theta), check, label);
      assert.deepStrictEqual(kin.geometry(ypr, theta), geometry, label);
      assert.deepStrictEqual(kin.readouts(ypr, theta), readouts, label);
      const frame = kin.poseFrame(ypr, theta);
      assert.deepStrictEqual(frame, { check, readouts, geometry }, label);
      poseCount++;
      if (l.kneeConeRotation !== 0) turned++;
    }
  }
  assert.ok(poseCount > 400 && turned > 200, `${poseCount} poses, ${turned} with turned cones`);
});

test("the tilt-and-torsion conversions equal the object API", () => {
  kin.usePreset("parallel-actuators");
  for (const [k, c] of cases.entries()) {
    const tt = c.tiltTorsion;
    const ttDeg = { azimuth: deg(tt.azimuth), tilt: deg(tt.tilt), torsion: deg(tt.torsion) };
    const want = yprDeg(
      kin.handle.tiltTorsionToYpr({
        azimuth: ttDeg.azimuth * DEG,
        tilt: ttDeg.tilt * DEG,
        torsion: ttDeg.torsion * DEG,
      }),
    );
    assert.deepStrictEqual(kin.ttToYpr(ttDeg), want, `case ${k}`);
    const back = kin.handle.yprToTiltTorsion(rad(want));
    assert.deepStrictEqual(
      kin.yprToTt(want),
      { azimuth: deg(back.azimuth), tilt: deg(back.tilt), torsion: deg(back.torsion) },
      `case ${k} back`,
    );
  }
  assert.throws(() => kin.ttToYpr({ azimuth: 0, tilt: Number.NaN, torsion: 0 }), /tt\[1\]/);
});

test("the eel's frames equal Eel.frame, in the facade's units", () => {
  for (const [preset, limitsName, tail] of [
    ["parallel-actuators", "default", 20],
    ["orthogonal-axes", "paper-prototype", 55],
  ]) {
    kin.usePreset(preset);
    kin.useLimits(kin.limitsPresetUi(limitsName));
    const swimmer = new Swimmer(kin);
    const gaitUi = { ...swimmer.defaultGaitUi(), tailAmplitudeDeg: tail };
    const eel = new v.Eel(kin.design, kin.limits, gaitFromUi(gaitUi), swimmer.body);
    let invalid = 0;
    for (const t of [0, 0.13, 0.5, 0.77, 2.25]) {
      const f = eel.frame(t);
      const got = swimmer.frame(gaitUi, t);
      const want = {
        n: f.vertebrae,
        t,
        bendsDeg: Float64Array.from(f.bends, deg),
        positions: f.positions,
        rotations: f.rotations,
        valid: f.valid,
        violations: f.violations,
        thetaDeg: Float64Array.from(f.theta, deg),
        tiltTorsionDeg: Float64Array.from(f.tiltTorsion, deg),
        knees: f.knees,
        tips: f.tips,
        fixedFromMobile: f.fixedFromMobile,
        headLength: swimmer.body.headLength,
        tailLength: swimmer.body.tailLength,
        spacing: swimmer.body.spacing,
      };
      assert.deepStrictEqual({ ...got }, want, `${preset} t = ${t}`);
      invalid += f.valid.filter((x) => x === 0).length;
    }
    // The 55° tail leaves the workspace: the NaN joints and the invalid flags were compared.
    if (tail > 50) assert.ok(invalid > 0, "no invalid vertebra at 55°");
    eel.free();
  }
});

test("limits set directly (as the worker does) reach the flat path", () => {
  kin.usePreset("parallel-actuators");
  kin.useLimits(kin.defaultLimitsUi());
  const ypr = yprDeg(cases[0].orientation);
  const [s] = kin.inverse(ypr);
  const before = kin.geometry(ypr, s.theta).kneeConeAxes;
  kin.limits = v.paperPrototypeLimits();
  assert.deepEqual(limitsToUi(kin.limits), kin.limitsPresetUi("paper-prototype"));
  // The facade's flat limits are the binding's layout (limitsToArray).
  assert.deepStrictEqual(kin.flat.limits, v.limitsToArray(kin.limits));
  const after = kin.geometry(ypr, s.theta).kneeConeAxes;
  assert.notDeepEqual(after, before);
  const r = rad(ypr);
  assert.deepStrictEqual(
    after,
    kin.handle.kneeConeAxes(
      kin.limits,
      r,
      s.theta.map((x) => x * DEG),
    ),
  );
});

test("a plot zoomed out past the tilt cap (a pose tilted 180°) gets the whole plane's map, no error", () => {
  kin.usePreset("parallel-actuators");
  for (const extent of [190, 200, 360]) {
    const m = kin.torsionMap(0, extent);
    assert.equal(m.x0, -180 + m.dx / 2, `${extent}°`);
    assert.ok(m.detA.length === m.nx * m.ny && m.detA.some((x) => !Number.isNaN(x)));
  }
  assert.deepEqual(kin.torsionMap(0, 190).detA, kin.torsionMap(0, 180).detA);
});
