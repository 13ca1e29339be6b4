// @ts-check
// The pose controller: what drives the platform (orientation → inverse kinematics, or joints →
// direct kinematics), which solution is followed, and the readouts.

import { fillList, fmt, SliderRow } from "./controls.js";
import { brokenText } from "./palette.js";

const DRIVE_TEXT = {
  ypr: "Leg 3's angles: R = Rz(yaw) Ry′(pitch) Rx″(roll), yaw being the actuated θ₃. The inverse kinematics of legs 1 and 2 has two roots each (a cos θ + b sin θ = k), so four working-mode combinations (Fig. 14); the sign of (lᵢ × rᵢ)·iᵢ names each.",
  tt: "Tilt-and-torsion angles relative to the home pose: R = Rz(φ) Ry(θ) Rz(ψ − φ) · R_home, azimuth φ, tilt θ, torsion ψ (Fig. 3). The same inverse kinematics then gives the four working modes (Fig. 14).",
  joints:
    "The actuated joints θ₁, θ₂ (cranks) and θ₃ (yaw). Leg 1 fixes pitch, then leg 2 fixes roll: up to four direct solutions (Fig. 13). Pitch = ±90° is a root for every θ on the parallel-actuators design (the paper's Q = 1): those are degenerate. The assembly mode is the sign of det A.",
};

const SLIDERS = {
  ypr: [
    ["yaw", "yaw (θ₃)", -180, 180],
    ["pitch", "pitch", -90, 90],
    ["roll", "roll", -180, 180],
  ],
  tt: [
    ["azimuth", "azimuth φ", -180, 180],
    ["tilt", "tilt θ", 0, 90],
    ["torsion", "torsion ψ", -90, 90],
  ],
  joints: [
    ["theta1", "θ₁ (leg 1)", -180, 180],
    ["theta2", "θ₂ (leg 2)", -180, 180],
    ["theta3", "θ₃ (yaw)", -180, 180],
  ],
};

/** @typedef {import("./kinematics.js").Kinematics} Kinematics */
/** @typedef {import("./scene.js").VertebraView} VertebraView */

const modeLabel = (m) => m.map((s) => (s > 0 ? "+" : "−")).join("");

export class PoseController {
  /**
   * @param {Kinematics} kin
   * @param {VertebraView} view
   * @param {Record<"sliders" | "driveExplain" | "solutionList" | "solutionsLegend" | "readouts" | "violations" | "singularBanner", HTMLElement>} elements
   */
  constructor(kin, view, elements) {
    this.kin = kin;
    this.view = view;
    this.el = elements;
    /** Called when the visitor moves a slider (before the pose changes). @type {(() => void) | undefined} */
    this.onUserInput = undefined;
    this.drive = "ypr";
    this.workingMode = [1, 1];
    this.listeners = [];
    this.sliders = {};
    for (const [mode, rows] of Object.entries(SLIDERS)) {
      this.sliders[mode] = rows.map(([id, label, min, max]) => {
        const s = new SliderRow(elements.sliders, { id, label, min, max, step: 0.1 });
        s.onInput = () => {
          this.onUserInput?.();
          this.fromSliders();
        };
        return s;
      });
    }
    this.home();
  }

  /** Called after every pose change with the current pose. */
  subscribe(fn) {
    this.listeners.push(fn);
  }

  setDrive(mode) {
    this.drive = mode;
    for (const [m, rows] of Object.entries(this.sliders)) {
      for (const s of rows) s.hidden = m !== mode;
    }
    this.el.driveExplain.textContent = DRIVE_TEXT[mode];
    this.refresh();
  }

  /** Resets to the design's home pose in the home working mode. */
  home() {
    this.workingMode = [1, 1];
    this.directChoice = null;
    this.setOrientation(this.kin.homeYpr());
  }

  fromSliders() {
    const v = this.sliders[this.drive].map((s) => s.value);
    if (this.drive === "ypr") this.setOrientation({ yaw: v[0], pitch: v[1], roll: v[2] }, true);
    else if (this.drive === "tt")
      this.setTiltTorsion({ azimuth: v[0], tilt: v[1], torsion: v[2] }, true);
    else this.setJoints(v, true);
  }

  setTiltTorsion(tt, fromUser = false) {
    this.setOrientation(this.kin.ttToYpr(tt), fromUser, tt);
  }

  /** Orientation given: inverse kinematics, following the chosen working mode (else the nearest). */
  setOrientation(ypr, fromUser = false, tt = null) {
    const solutions = this.kin.inverse(ypr);
    let k = solutions.findIndex((s) => modeLabel(s.workingMode) === modeLabel(this.workingMode));
    if (k < 0 && this.theta && solutions.length > 0)
      k = this.kin.nearestInverse(solutions, this.theta);
    this.inverseSolutions = solutions;
    this.directSolutions = null;
    this.ypr = ypr;
    this.tt = tt; // null: publish takes it from the readouts
    if (k >= 0) this.theta = solutions[k].theta;
    else this.theta = this.theta ?? [0, 0, ypr.yaw];
    this.theta = [this.theta[0], this.theta[1], ypr.yaw];
    this.reachable = k >= 0;
    this.chosen = k;
    this.publish(fromUser);
  }

  /** Joints given: direct kinematics, following the nearest solution (or the one picked). */
  setJoints(theta, fromUser = false) {
    const solutions = this.kin.direct(theta);
    this.directSolutions = solutions;
    this.inverseSolutions = null;
    this.theta = theta;
    let k = -1;
    if (solutions.length > 0) k = this.kin.nearestDirect(solutions, this.ypr);
    this.chosen = k;
    this.reachable = k >= 0;
    if (k >= 0) {
      this.ypr = solutions[k].orientation;
      this.tt = null;
    }
    this.publish(fromUser);
  }

  chooseSolution(k) {
    if (this.directSolutions) {
      const s = this.directSolutions[k];
      this.chosen = k;
      this.ypr = s.orientation;
      this.tt = null;
    } else if (this.inverseSolutions) {
      const s = this.inverseSolutions[k];
      this.workingMode = s.workingMode;
      this.chosen = k;
      // θ₃ is the yaw itself, as in setOrientation (the core's θ₃ can differ by an ulp).
      this.theta = [s.theta[0], s.theta[1], this.ypr.yaw];
    }
    this.publish(true);
  }

  refresh() {
    if (this.drive === "joints") this.setJoints(this.theta);
    else this.setOrientation(this.ypr, false, this.tt);
  }

  publish(fromUser) {
    const { kin } = this;
    // One pass of the flat path (no object calls): the check, the readouts (tilt-and-torsion,
    // det A, det B, condition numbers) and the geometry to draw.
    const frame = kin.poseFrame(this.ypr, this.theta);
    this.jac = frame.readouts;
    this.check = frame.check;
    this.tt ??= frame.readouts.tt;
    const g = frame.geometry;
    const broken = this.reachable
      ? this.check.violations
      : ["unreachable_leg1", "unreachable_leg2"];
    this.view.update(g, kin.limits.coneLimit, broken, {
      theta: this.theta,
      ypr: this.ypr,
      tt: this.tt,
    });
    this.syncSliders(fromUser);
    this.renderSolutions();
    this.renderReadouts(broken);
    for (const fn of this.listeners) fn(this);
  }

  syncSliders(fromUser) {
    const values = {
      ypr: [this.ypr.yaw, this.ypr.pitch, this.ypr.roll],
      tt: [this.tt.azimuth, this.tt.tilt, this.tt.torsion],
      joints: this.theta,
    };
    for (const [mode, rows] of Object.entries(this.sliders)) {
      // Leave the sliders being dragged alone; update the other representations.
      if (fromUser && mode === this.drive) continue;
      rows.forEach((s, k) => {
        s.set(values[mode][k]);
      });
    }
  }

  renderSolutions() {
    const list = this.el.solutionList;
    const direct = this.directSolutions;
    const items = direct ?? this.inverseSolutions ?? [];
    this.el.solutionsLegend.textContent = direct
      ? `Direct kinematics: ${items.length} solution${items.length === 1 ? "" : "s"} (Fig. 13)`
      : `Inverse kinematics: ${items.length} working mode${items.length === 1 ? "" : "s"} (Fig. 14)`;
    const text = (s, k) =>
      (direct
        ? `#${k + 1} yaw ${fmt(s.orientation.yaw)}°, pitch ${fmt(s.orientation.pitch)}°, roll ${fmt(s.orientation.roll)}° · assembly ${s.assemblyMode > 0 ? "+" : "−"}${s.degenerate ? " · degenerate (Q = 1)" : ""}`
        : `#${k + 1} modes ${modeLabel(s.workingMode)} · θ₁ ${fmt(s.theta[0])}°, θ₂ ${fmt(s.theta[1])}°`) +
      (s.valid ? " · ✓ within the limits" : ` · ✗ breaks: ${brokenText(s.violations)}`);
    // Same kind and count as drawn: update in place (keeps keyboard focus on a radio, and is
    // cheap while Play runs).
    const shape = `${direct ? "direct" : "inverse"}:${items.length}`;
    if (items.length > 0 && list.dataset.shape === shape) {
      items.forEach((s, k) => {
        const label = list.children[k];
        label.querySelector("input").checked = k === this.chosen;
        label.querySelector("span").textContent = text(s, k);
        label.classList.toggle("degenerate", Boolean(s.degenerate));
        label.classList.toggle("invalid", !s.valid);
      });
      return;
    }
    list.dataset.shape = shape;
    /** @type {HTMLElement[]} */
    const rows = items.map((s, k) => {
      const label = document.createElement("label");
      label.className = "solution";
      const input = Object.assign(document.createElement("input"), {
        type: "radio",
        name: "solution",
        value: String(k),
        checked: k === this.chosen,
      });
      input.id = `solution-${k}`;
      input.addEventListener("change", () => this.chooseSolution(k));
      const span = document.createElement("span");
      span.textContent = text(s, k);
      if (s.degenerate) label.classList.add("degenerate");
      if (!s.valid) label.classList.add("invalid");
      label.append(input, span);
      return label;
    });
    if (rows.length === 0) {
      const p = document.createElement("p");
      p.textContent = "No assembly reaches this pose.";
      rows.push(p);
    }
    list.replaceChildren(...rows);
  }

  renderReadouts(broken) {
    const { theta, ypr, tt, jac } = this;
    const deg = (x) => `${fmt(x, 2)}°`;
    const num = (x) => (Math.abs(x) > 1e6 || !Number.isFinite(x) ? "∞" : fmt(x, 4));
    fillList(this.el.readouts, [
      ["θ₁, θ₂, θ₃", theta.map(deg).join(", ")],
      ["yaw, pitch, roll", [ypr.yaw, ypr.pitch, ypr.roll].map(deg).join(", ")],
      ["azimuth, tilt, torsion", [tt.azimuth, tt.tilt, tt.torsion].map(deg).join(", ")],
      ["det A (parallel, Fig. 7)", num(jac.detA)],
      ["det B (serial, Fig. 8)", num(jac.detB)],
      ["κ(A), κ(B), κ(J⁻¹)", [jac.condA, jac.condB, jac.condJInv].map(num).join(", ")],
    ]);
    for (const [key, value] of Object.entries({
      theta: theta.join(","),
      ypr: [ypr.yaw, ypr.pitch, ypr.roll].join(","),
      tt: [tt.azimuth, tt.tilt, tt.torsion].join(","),
      detA: jac.detA,
      detB: jac.detB,
      cond: [jac.condA, jac.condB, jac.condJInv].join(","),
    })) {
      this.el.readouts.dataset[key] = String(value);
    }
    this.el.violations.textContent =
      broken.length === 0 ? "All constraints hold." : `Broken: ${brokenText(broken)}.`;
    this.el.violations.classList.toggle("bad", broken.length > 0);
    this.el.violations.dataset.names = broken.join(",");
    const banner = this.el.singularBanner;
    const m = this.kin.limits.singularityMargin;
    const nearA = Math.abs(jac.detA) < Math.max(2 * m, 0.05);
    const nearB = Math.abs(jac.detB) < Math.max(2 * m, 0.05);
    banner.hidden = !(jac.singular || nearA || nearB);
    banner.textContent = nearA
      ? `Near a parallel singularity: det A = ${fmt(jac.detA, 3)} (B₁, B₂, C₁, C₂, O almost coplanar, Fig. 7)`
      : `Near a serial singularity: det B = ${fmt(jac.detB, 3)} (a leg stretched or folded, Fig. 8)`;
  }
}
