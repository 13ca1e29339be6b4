// The eel exports (issue 6) as a user calls them: `swim` equals the native CLI `vertebra swim`
// number for number, `swimFrame` equals `swim` at the same instant and has the properties of
// the gait (the wave travels, zero amplitude is home, the chain closes), bad input throws an
// Error naming the field, garbage never traps.
import assert from "node:assert/strict";
import { test } from "node:test";
import { assertClose, cliJson, declarations, thrown, vertebra as v } from "./helpers.mjs";

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const names = v.constraintNames();
const DEG = Math.PI / 180;

/** `vertebra swim` (radians, JSON). */
const cli = (args) => cliJson(["swim", "--format", "json", ...args]);

const decode = (bits) => names.filter((_, c) => bits & (1 << c));
const orNull = (x) => (Number.isNaN(x) ? null : x);

test("swim equals the native CLI sample for sample, report included", () => {
  const cases = [
    [
      { tailAmplitude: 40 * DEG },
      { duration: 0.5, rate: 20 },
      ["--tail-amplitude", String(40 * DEG), "--duration", "0.5", "--rate", "20"],
    ],
    [
      { direction: "backward", divePitch: 10 * DEG, wavelength: 0.8, envelopeGrowth: 1 },
      { duration: 1, rate: 10 },
      [
        "--backward",
        "--dive-pitch",
        String(10 * DEG),
        "--wavelength",
        "0.8",
        "--envelope-growth",
        "1",
        "--duration",
        "1",
        "--rate",
        "10",
      ],
    ],
  ];
  for (const [gait, options, args] of cases) {
    const want = cli(args);
    const run = v.swim(design, limits, gait, {}, options);
    const n = run.vertebrae;
    assert.equal(n, 10);
    assert.equal(run.times.length, want.samples.length);
    want.samples.forEach((row, i) => {
      assertClose(run.times[i], row.t, 1e-15, `times[${i}]`);
      row.vertebrae.forEach((w, k) => {
        const at = i * n + k;
        const got = {
          eel_yaw: run.eelYaw[at],
          eel_pitch: run.eelPitch[at],
          eel_roll: run.eelRoll[at],
          theta: Number.isNaN(run.theta[3 * at])
            ? null
            : Array.from(run.theta.subarray(3 * at, 3 * at + 3)),
          theta_dot: Number.isNaN(run.thetaDot[3 * at])
            ? null
            : Array.from(run.thetaDot.subarray(3 * at, 3 * at + 3)),
          valid: run.valid[at] === 1,
          violations: decode(run.violations[at]),
          boundary_distance: orNull(run.boundaryDistance[at]),
        };
        assertClose(got, w, 1e-9, `samples[${i}][${k}]`);
      });
    });
    const r = run.report;
    const w = want.report;
    assert.equal(r.feasible, w.feasible);
    assertClose(r.maxTailAmplitude, w.max_tail_amplitude, 1e-12, "maxTailAmplitude");
    const e = r.paperEnvelope;
    assertClose(
      [
        e.halfWidths,
        e.fits,
        e.validFraction,
        e.firstInvalid && [e.firstInvalid.bend, e.firstInvalid.violations],
        e.scale,
        e.binding && [e.binding.bend, e.binding.violations],
        e.yawRange,
        e.yawBoundBy,
      ],
      [
        w.paper_envelope.half_widths,
        w.paper_envelope.fits,
        w.paper_envelope.valid_fraction,
        w.paper_envelope.first_invalid,
        w.paper_envelope.scale,
        w.paper_envelope.binding,
        w.paper_envelope.yaw_range,
        w.paper_envelope.yaw_bound_by,
      ],
      1e-12,
      "paperEnvelope",
    );
    r.vertebrae.forEach((g, k) => {
      const x = w.vertebrae[k];
      assertClose(
        [
          g.index,
          g.position,
          g.leavesWorkspace,
          g.invalidIntervals,
          g.invalidFraction,
          g.worstDistance,
          g.broken,
          g.jointRanges,
        ],
        [
          x.index,
          x.position,
          x.leaves_workspace,
          x.invalid_intervals,
          x.invalid_fraction,
          x.worst_distance,
          x.broken,
          x.joint_ranges,
        ],
        1e-9,
        `report.vertebrae[${k}]`,
      );
    });
  }
});

test("the report: a 40° tail leaves the workspace, the vertebrae it names are invalid, the paper box is checked", () => {
  const run = v.swim(design, limits, { tailAmplitude: 40 * DEG }, null, { duration: 1, rate: 50 });
  const n = run.vertebrae;
  assert.equal(run.report.feasible, false);
  const leaving = run.report.vertebrae.filter((x) => x.leavesWorkspace).map((x) => x.index);
  assert.ok(leaving.includes(9), `the tail vertebra leaves: ${leaving}`);
  for (const x of run.report.vertebrae) {
    const invalid = run.times.filter((_, i) => run.valid[i * n + x.index] === 0).length;
    assert.equal(invalid / run.times.length, x.invalidFraction);
    if (x.leavesWorkspace) assert.ok(x.worstDistance < 0 && x.broken.length > 0);
  }
  // The largest feasible tail amplitude is below 40° and is feasible itself.
  const max = run.report.maxTailAmplitude;
  assert.ok(max > 10 * DEG && max < 40 * DEG, `max ${max / DEG}°`);
  assert.equal(
    v.swim(design, limits, { tailAmplitude: max }, null, { duration: 1, rate: 50 }).report.feasible,
    true,
  );
  assert.equal(
    v.swim(design, limits, { tailAmplitude: max + 0.5 * DEG }, null, { duration: 1, rate: 50 })
      .report.feasible,
    false,
  );
  const e = run.report.paperEnvelope;
  assertClose(e.halfWidths, [30 * DEG, 15 * DEG, 4 * DEG], 1e-15);
  assert.equal(e.fits, e.validFraction === 1);
});

test("swimFrame equals swim at the sample times and closes the chain", () => {
  const gait = { tailAmplitude: 35 * DEG, divePitch: 8 * DEG };
  const run = v.swim(design, limits, gait, null, { duration: 0.2, rate: 10 });
  const n = run.vertebrae;
  run.times.forEach((t, i) => {
    const f = v.swimFrame(design, limits, gait, null, t);
    assert.equal(f.vertebrae, n);
    for (let k = 0; k < n; k++) {
      const at = i * n + k;
      assertClose(
        Array.from(f.bends.subarray(3 * k, 3 * k + 3)),
        [run.eelYaw[at], run.eelPitch[at], run.eelRoll[at]],
        0,
      );
      assert.equal(f.valid[k], run.valid[at]);
      assert.equal(f.violations[k], run.violations[at]);
      for (let j = 0; j < 3; j++) {
        assert.ok(
          Object.is(f.theta[3 * k + j], run.theta[3 * at + j]) ||
            f.theta[3 * k + j] === run.theta[3 * at + j],
        );
      }
    }
  });
  // Wrist k+1 sits one spacing (0.1 m) along segment k's z from wrist k; rotations are orthonormal.
  const f = v.swimFrame(design, limits, gait, null, 0.37);
  for (let k = 0; k < n; k++) {
    const R = f.rotations.subarray(9 * k, 9 * k + 9);
    for (let a = 0; a < 3; a++) {
      for (let b = 0; b < 3; b++) {
        const dot = R[a] * R[b] + R[3 + a] * R[3 + b] + R[6 + a] * R[6 + b];
        assertClose(dot, a === b ? 1 : 0, 1e-12);
      }
    }
    if (k + 1 < n) {
      const step = [0, 1, 2].map((j) => f.positions[3 * (k + 1) + j] - f.positions[3 * k + j]);
      assertClose(step, [0.1 * R[2], 0.1 * R[5], 0.1 * R[8]], 1e-12);
    }
    // The rod ends are a rod length from the knees where the legs reach (ρ = 1).
    if (f.valid[k]) {
      for (const i of [0, 1]) {
        const d = [0, 1, 2].map((j) => f.tips[6 * k + 3 * i + j] - f.knees[6 * k + 3 * i + j]);
        assertClose(Math.hypot(...d), 1, 1e-9);
      }
    }
  }
});

test("the Eel handle frames equal swimFrame and it validates once, naming the field", () => {
  const gait = { tailAmplitude: 45 * DEG, direction: "backward", divePitch: -5 * DEG };
  const body = { vertebrae: 7, spacing: 0.12 };
  const eel = new v.Eel(design, limits, gait, body);
  for (const t of [0, 0.13, 0.5, 2.71, -1]) {
    const a = eel.frame(t);
    const b = v.swimFrame(design, limits, gait, body, t);
    assert.equal(a.vertebrae, 7);
    for (const key of Object.keys(b)) {
      const x = a[key];
      const y = b[key];
      if (typeof y === "number") assert.equal(x, y, key);
      else assert.deepEqual(Array.from(x), Array.from(y), key);
    }
  }
  assert.match(thrown(() => eel.frame("x")).message, /^t: /);
  assert.match(thrown(() => eel.frame(1e300)).message, /^t: /);
  assert.match(
    thrown(() => new v.Eel(design, limits, { frequency: 1e9 })).message,
    /^gait\.frequency: /,
  );
  assert.match(
    thrown(() => new v.Eel(design, limits, {}, { vertebrae: -3 })).message,
    /^body\.vertebrae: /,
  );
  eel.free();
});

test("the wave travels tail-ward forward and head-ward backward; zero amplitude is home", () => {
  const yawAt = (direction, t) =>
    v.swimFrame(design, limits, { direction, envelopeGrowth: 0 }, null, t).bends;
  // With a uniform envelope the wave's crest at time t is where sin(2π(t − σ s/λ)) = 1; a small
  // time step moves the bend pattern by +σ: vertebra k+1 at t + Δ equals vertebra k at t for
  // Δ = σ·(spacing/length)/(f λ) = σ·(0.1/1.5)/0.6.
  const dt = 0.1 / 1.5 / 0.6;
  const f0 = yawAt("forward", 0.2);
  const f1 = yawAt("forward", 0.2 + dt);
  const b0 = yawAt("backward", 0.2);
  const b1 = yawAt("backward", 0.2 - dt);
  for (let k = 0; k + 1 < 10; k++) {
    assertClose(f1[3 * (k + 1)], f0[3 * k], 1e-12, `forward ${k}`);
    assertClose(b1[3 * (k + 1)], b0[3 * k], 1e-12, `backward ${k}`);
  }
  const home = v.swimFrame(design, limits, { tailAmplitude: 0 }, null, 0.42);
  const homeTheta = v.inverseKinematics(design, limits, v.homeOrientation(design))[0].theta;
  for (let k = 0; k < 10; k++) {
    assertClose(Array.from(home.theta.subarray(3 * k, 3 * k + 3)), homeTheta, 1e-12);
    assertClose(Array.from(home.tiltTorsion.subarray(3 * k + 1, 3 * k + 3)), [0, 0], 1e-12);
    assertClose(Array.from(home.positions.subarray(3 * k, 3 * k + 3)), [0, 0, 0.1 * k], 1e-12);
  }
  assert.ok(home.valid.every((x) => x === 1));
});

test("joint speeds match finite differences of the joint series", () => {
  const rate = 2000;
  const run = v.swim(design, limits, { tailAmplitude: 25 * DEG }, null, { duration: 0.01, rate });
  const n = run.vertebrae;
  for (let k = 0; k < n; k++) {
    for (let j = 0; j < 3; j++) {
      const at = (i) => run.theta[(i * n + k) * 3 + j];
      const fd = (at(2) - at(0)) * (rate / 2);
      assertClose(run.thetaDot[(n + k) * 3 + j], fd, 1e-4, `vertebra ${k} joint ${j}`);
    }
  }
});

test("defaults round-trip and the types are declared", () => {
  const g = v.defaultGait();
  assertClose(
    g,
    {
      frequency: 1,
      wavelength: 0.6,
      tailAmplitude: 20 * DEG,
      envelopeGrowth: 2,
      direction: "forward",
      divePitch: 0,
      rollCompensation: true,
    },
    1e-15,
  );
  assert.deepEqual(v.defaultBody(), {
    vertebrae: 10,
    spacing: 0.1,
    headLength: 0.25,
    tailLength: 0.35,
  });
  const a = v.swim(design, limits, g, v.defaultBody(), { duration: 0.1 });
  const b = v.swim(design, limits, undefined, undefined, { duration: 0.1 });
  assert.deepEqual(Array.from(a.theta), Array.from(b.theta));
  // The accepted fields (named by the unknown-field error) are exactly the defaults' keys.
  const accepted = (f) => thrown(f).message.split("expected one of ")[1].split(", ").sort();
  assert.deepEqual(
    accepted(() => v.swim(design, limits, { nope: 1 })),
    Object.keys(g).sort(),
  );
  assert.deepEqual(
    accepted(() => v.swim(design, limits, {}, { nope: 1 })),
    Object.keys(v.defaultBody()).sort(),
  );
  assert.deepEqual(
    accepted(() => v.swim(design, limits, {}, {}, { nope: 1 })),
    ["duration", "maxWork", "rate"],
  );
  const d = declarations();
  for (const s of [
    "export function swim(",
    "export function swimFrame(",
    "export function defaultGait(): Required<Gait>",
    "export interface SwimFrame",
    "export interface FeasibilityReport",
    'export type SwimDirection = "forward" | "backward"',
  ]) {
    assert.ok(d.includes(s), s);
  }
});

test("bad input throws an Error naming the field", () => {
  const cases = [
    [() => v.swim(design, limits, { frequency: -1 }), /^gait\.frequency: /],
    [() => v.swim(design, limits, { wavelength: 0 }), /^gait\.wavelength: /],
    [() => v.swim(design, limits, { tailAmplitude: "x" }), /^gait\.tailAmplitude: /],
    [() => v.swim(design, limits, { tailAmplitude: Number.NaN }), /^gait\.tailAmplitude: /],
    [() => v.swim(design, limits, { tailAmplitude: null }), /^gait\.tailAmplitude: /],
    [() => v.swim(design, limits, { direction: "up" }), /^gait\.direction: /],
    [() => v.swim(design, limits, { rollCompensation: 1 }), /^gait\.rollCompensation: /],
    [() => v.swim(design, limits, { tailAmplitud: 1 }), /^gait\.tailAmplitud: unknown field/],
    [() => v.swim(design, limits, [1, 2]), /^gait: /],
    [() => v.swim(design, limits, 5), /^gait: /],
    [() => v.swim(design, limits, {}, { vertebrae: 2.5 }), /^body\.vertebrae: /],
    [() => v.swim(design, limits, {}, { vertebrae: 0 }), /^body\.vertebrae: /],
    [() => v.swim(design, limits, {}, { spacing: -1 }), /^body\.spacing: /],
    [() => v.swim(design, limits, {}, {}, { rate: 0 }), /^options\.rate: /],
    [() => v.swim(design, limits, {}, {}, { duration: 1e4 }), /^options\.duration: /],
    [() => v.swim(design, limits, { frequency: 1e-9 }), /^gait\.frequency: /],
    [() => v.swim(design, { coneLimit: -1 }), /^limits\.coneLimit: /],
    [() => v.swim({ legs: [] }, limits), /^design\.legs/],
    [() => v.swimFrame(design, limits, null, null, Number.NaN), /^t: /],
    [() => v.swimFrame(design, limits, null, null), /^t: /],
    [() => v.swimFrame(design, limits, null, { headLength: 0 }, 0), /^body\.headLength: /],
  ];
  for (const [f, re] of cases) {
    const e = thrown(f);
    assert.ok(e instanceof Error, String(e));
    assert.match(e.message, re);
  }
});

test("garbage never traps: every call either returns or throws an Error, and the module still works", () => {
  const junk = [
    undefined,
    null,
    0,
    -1,
    1e308,
    Number.NaN,
    Number.POSITIVE_INFINITY,
    Number.MIN_VALUE,
    "forward",
    true,
    [],
    [1, 2, 3],
    {},
    { frequency: 1e308 },
    { tailAmplitude: 1e308 },
    { wavelength: Number.MIN_VALUE },
    { vertebrae: 1000, spacing: 1e308 },
    { envelopeGrowth: 1e308 },
    { divePitch: -1e300 },
    { duration: Number.MIN_VALUE, rate: 1e6 },
    () => 1,
    Symbol("x"),
    10n,
  ];
  let calls = 0;
  for (const g of junk) {
    for (const b of junk.slice(0, 8).concat([{ vertebrae: 1000 }])) {
      for (const f of [
        () => v.swim(design, limits, g, b, { duration: 0.02, rate: 50 }),
        () => v.swim(design, limits, {}, {}, g),
        () => v.swimFrame(design, limits, g, b, 0.1),
        () => v.swimFrame(design, limits, {}, b, g),
      ]) {
        try {
          f();
        } catch (e) {
          assert.ok(e instanceof Error, `threw ${String(e)}`);
          assert.ok(!(e instanceof WebAssembly.RuntimeError), e.message);
        }
        calls++;
      }
    }
  }
  assert.ok(calls > 800);
  // Still alive.
  assert.equal(v.swimFrame(design, limits, null, null, 0).vertebrae, 10);
});
