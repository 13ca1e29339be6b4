// @ts-check
// Colours for the constraint that bounds the workspace: the Okabe–Ito palette (distinguishable
// with the common colour-vision deficiencies), leg 2's variant dashed so colour is never the only cue.

export const CONSTRAINT_STYLE = {
  none: { color: "#999999", dash: "2 3", label: "nothing stops it up to 180° of tilt" },
  unreachable_leg1: {
    color: "#000000",
    label: "leg 1 cannot reach (its rod is too short or too long)",
  },
  unreachable_leg2: {
    color: "#000000",
    dash: "7 4",
    label: "leg 2 cannot reach (its rod is too short or too long)",
  },
  // Bluish green, not grey: grey sat within ΔE 12 of det A's purple for deuteranopes
  // (tests/web/palette.test.mjs simulates the deficiencies).
  working_mode_leg1: { color: "#009e73", label: "leg 1 would flip to its other working mode" },
  working_mode_leg2: {
    color: "#009e73",
    dash: "7 4",
    label: "leg 2 would flip to its other working mode",
  },
  leg3_singular: { color: "#f0e442", label: "leg 3 locks (pitch reaches ±90°)" },
  det_a_sign: {
    color: "#cc79a7",
    label: "too close to a parallel singularity (det A = 0, Fig. 7)",
  },
  cone_b1: { color: "#0072b2", label: "joint-limit cone at B₁ (Fig. 16)" },
  cone_b2: { color: "#0072b2", dash: "7 4", label: "joint-limit cone at B₂ (Fig. 16)" },
  cone_c1: { color: "#56b4e9", label: "joint-limit cone at C₁ (Fig. 16)" },
  cone_c2: { color: "#56b4e9", dash: "7 4", label: "joint-limit cone at C₂ (Fig. 16)" },
  base_b1: { color: "#e69f00", label: "crank 1 hits the base (Fig. 17)" },
  base_b2: { color: "#e69f00", dash: "7 4", label: "crank 2 hits the base (Fig. 17)" },
  rod_rod: { color: "#d55e00", label: "rods B₁C₁ and B₂C₂ collide (clearance)" },
};

/** The one text of a constraint, shared by the legend, the readouts and the solution list. */
export function constraintLabel(name) {
  return (CONSTRAINT_STYLE[name ?? "none"] ?? { label: String(name).replaceAll("_", " ") }).label;
}

/** A list of broken constraints in words ("a; b; c"). */
export function brokenText(names) {
  return names.map(constraintLabel).join("; ");
}
