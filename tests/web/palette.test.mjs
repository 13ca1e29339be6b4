// The constraint legend survives colour-vision deficiencies: its colours are the Okabe–Ito
// palette (plus greys), no two entries share colour and dash, and two entries with the same dash
// stay apart (CIE76 ΔE ≥ 15) under simulated protanopia, deuteranopia and tritanopia (Machado,
// Oliveira & Fernandes 2009, severity 1, applied in linear RGB).
import assert from "node:assert/strict";
import { test } from "node:test";
import { CONSTRAINT_STYLE } from "../../web/src/palette.js";

const OKABE_ITO = [
  "#000000",
  "#e69f00",
  "#56b4e9",
  "#009e73",
  "#f0e442",
  "#0072b2",
  "#d55e00",
  "#cc79a7",
];
const GREYS = ["#999999", "#7f7f7f"];

const CVD = {
  normal: [1, 0, 0, 0, 1, 0, 0, 0, 1],
  protanopia: [
    0.152286, 1.052583, -0.204868, 0.114503, 0.786281, 0.099216, -0.003882, -0.048116, 1.051998,
  ],
  deuteranopia: [
    0.367322, 0.860646, -0.227968, 0.280085, 0.672501, 0.047413, -0.01182, 0.04294, 0.968881,
  ],
  tritanopia: [
    1.255528, -0.076749, -0.178779, -0.078411, 0.930809, 0.147602, 0.004733, 0.691367, 0.3039,
  ],
};

const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const rgb = (hex) => [1, 3, 5].map((k) => toLinear(Number.parseInt(hex.slice(k, k + 2), 16) / 255));
const mul = (m, v) =>
  [0, 1, 2].map((r) =>
    Math.min(1, Math.max(0, m[3 * r] * v[0] + m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2])),
  );

/** Linear sRGB → CIELAB (D65). */
function lab([r, g, b]) {
  const x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : ((24389 / 27) * t + 16) / 116);
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}
const deltaE = (a, b) => Math.hypot(...a.map((v, k) => v - b[k]));

test("the legend's colours are Okabe–Ito or grey", () => {
  for (const [name, s] of Object.entries(CONSTRAINT_STYLE)) {
    assert.ok([...OKABE_ITO, ...GREYS].includes(s.color.toLowerCase()), `${name}: ${s.color}`);
  }
});

test("no two legend entries look the same (colour and dash)", () => {
  const seen = new Map();
  for (const [name, s] of Object.entries(CONSTRAINT_STYLE)) {
    const key = `${s.color.toLowerCase()} ${s.dash ?? "solid"}`;
    assert.ok(!seen.has(key), `${name} looks like ${seen.get(key)}`);
    seen.set(key, name);
  }
});

test("entries with the same dash stay distinguishable under colour-vision deficiencies", () => {
  const entries = Object.entries(CONSTRAINT_STYLE);
  let worst = { d: Number.POSITIVE_INFINITY };
  for (const [kind, m] of Object.entries(CVD)) {
    for (let i = 0; i < entries.length; i++) {
      for (let j = i + 1; j < entries.length; j++) {
        const [a, sa] = entries[i];
        const [b, sb] = entries[j];
        if ((sa.dash ?? "") !== (sb.dash ?? "")) continue;
        const d = deltaE(lab(mul(m, rgb(sa.color))), lab(mul(m, rgb(sb.color))));
        if (d < worst.d) worst = { d, kind, a, b };
      }
    }
  }
  console.log(
    `# least ΔE between same-dash entries: ${worst.d.toFixed(1)} (${worst.a} / ${worst.b}, ${worst.kind})`,
  );
  assert.ok(
    worst.d >= 15,
    `${worst.a} and ${worst.b} under ${worst.kind}: ΔE ${worst.d.toFixed(1)}`,
  );
});

test("the simulation separates what it should not confuse and confuses what it should", () => {
  // Sanity of the matrices: red and green (#d55e00 vs #009e73 differ a lot normally) get much
  // closer for a deuteranope than for normal vision; the greys stay identical.
  const d = (m, a, b) => deltaE(lab(mul(m, rgb(a))), lab(mul(m, rgb(b))));
  assert.ok(d(CVD.deuteranopia, "#ff0000", "#00a000") < 0.5 * d(CVD.normal, "#ff0000", "#00a000"));
  assert.ok(d(CVD.tritanopia, "#999999", "#999999") === 0);
  assert.ok(Math.abs(lab(rgb("#ffffff"))[0] - 100) < 0.01);
});
