// @ts-check
// The feasibility report of a swim in words: feasible or not, which vertebrae leave their
// workspace, when and by how much, the largest tail amplitude, the paper's envelope.

import { constraintLabel } from "../palette.js";

const deg = (x, digits = 1) => `${x.toFixed(digits)}°`;

function list(items) {
  if (items.length <= 1) return items.join("");
  return `${items.slice(0, -1).join(", ")} and ${items.at(-1)}`;
}

/** Paragraphs (strings) describing `report` (degrees) for the gait `gait` (UI units). */
export function describeReport(report, gait, period) {
  const out = [];
  const leaving = report.vertebrae.filter((v) => v.leavesWorkspace);
  if (report.feasible) {
    const worst = report.vertebrae.reduce((a, v) =>
      (v.worstDistance ?? Number.POSITIVE_INFINITY) < (a.worstDistance ?? Number.POSITIVE_INFINITY)
        ? v
        : a,
    );
    out.push(
      `Feasible: all ${report.vertebrae.length} vertebrae stay inside their workspace over the whole cycle. ` +
        `The closest to its boundary is vertebra ${worst.index + 1}, ${deg(worst.worstDistance ?? 0)} of tilt from it.`,
    );
  } else {
    const parts = leaving.map((v) => {
      const when = v.invalidIntervals
        .slice(0, 2)
        .map(([a, b]) => (a === b ? `at ${a.toFixed(2)} s` : `${a.toFixed(2)}–${b.toFixed(2)} s`))
        .join(", ");
      const by =
        v.worstDistance === null ? "unreachable" : `up to ${deg(-v.worstDistance)} outside`;
      return `vertebra ${v.index + 1} (${Math.round(v.invalidFraction * 100)}% of the cycle, ${by}, ${when}${v.invalidIntervals.length > 2 ? ", …" : ""})`;
    });
    const broken = [...new Set(leaving.flatMap((v) => v.broken))].map(constraintLabel);
    out.push(
      `Not feasible: ${leaving.length} of ${report.vertebrae.length} vertebrae leave their workspace — ${list(parts)}. ` +
        `Broken: ${list(broken)}.`,
    );
  }
  if (report.maxTailAmplitude === null) {
    out.push(
      "No tail amplitude is feasible: even the straight body with this dive pitch leaves the workspace.",
    );
  } else {
    const verdict =
      report.maxTailAmplitude >= Math.abs(gait.tailAmplitudeDeg)
        ? "the current amplitude is within it"
        : `the current ${deg(gait.tailAmplitudeDeg)} is too much`;
    out.push(
      `Largest feasible tail amplitude for this gait: ${deg(report.maxTailAmplitude, 2)} (${verdict}; cycle ${period.toFixed(2)} s).`,
    );
  }
  const e = report.paperEnvelope;
  const [y, p, r] = e.halfWidths.map((x) => Math.round(x));
  const side = (bound) => (bound ? ` (${constraintLabel(bound)})` : "");
  const yaw =
    `With pitch and roll at 0 the eel yaw may go from ${deg(e.yawRange[0])}${side(e.yawBoundBy[0])} ` +
    `to ${deg(e.yawRange[1])}${side(e.yawBoundBy[1])}.`;
  if (e.fits) {
    out.push(
      `The paper's per-vertebra envelope (±${y}° yaw, ±${p}° pitch, ±${r}° roll) fits inside the workspace of this design and limits. ${yaw}`,
    );
  } else {
    const f = e.firstInvalid;
    const where = f
      ? ` e.g. at yaw ${deg(f.bend[0])}, pitch ${deg(f.bend[1])}, roll ${deg(f.bend[2])} (${list(f.violations.map(constraintLabel))})`
      : "";
    const b = e.binding;
    const binding = b
      ? `; the binding constraint is ${list(b.violations.map(constraintLabel))}, first broken at yaw ${deg(b.bend[0])}, pitch ${deg(b.bend[1])}, roll ${deg(b.bend[2])}`
      : "";
    out.push(
      `The paper's envelope (±${y}° yaw, ±${p}° pitch, ±${r}° roll) does not fit: ${Math.round(e.validFraction * 100)}% of its ${13 * 7 * 5} grid poses are valid;${where}. ` +
        `The largest fraction of it that fits is ${(e.scale * 100).toFixed(1)}% (±${(y * e.scale).toFixed(1)}°, ±${(p * e.scale).toFixed(1)}°, ±${(r * e.scale).toFixed(1)}°)${binding}. ${yaw}`,
    );
  }
  return out;
}
