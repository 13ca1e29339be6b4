// @ts-check
// The paper's figures one click away: each button sets the page to the state of one figure
// (the paper-prototype limits, the pose, the drive, the tab; Fig. 19's two slices side by side).

import { toDeg } from "./kinematics/units.js";
import { selectTab } from "./tabs.js";

const $ = (id) => document.getElementById(id);

export const FIGURES = [
  {
    id: "13",
    title: "Fig. 13: the four direct kinematic solutions for θ = (0.1, 0.2, π/4) rad",
    drive: "joints",
    joints: [toDeg(0.1), toDeg(0.2), 45],
    tab: "polar",
  },
  {
    id: "14",
    title: "Fig. 14: the four inverse kinematic solutions for θ₃ = π/4, pitch = roll = π/12",
    drive: "ypr",
    ypr: { yaw: 45, pitch: 15, roll: 15 },
    tab: "polar",
  },
  { id: "18", title: "Fig. 18: the workspace without collisions", tab: "workspace" },
  {
    id: "19",
    title: "Fig. 19: cross-sections at ψ = −18° and ψ = 18°, side by side",
    drive: "tt",
    tt: { azimuth: 0, tilt: 0, torsion: 18 },
    compare: true,
    tab: "polar",
  },
  {
    id: "20",
    title: "Fig. 20: the cross-section at ψ = 0°",
    drive: "tt",
    tt: { azimuth: 0, tilt: 0, torsion: 0 },
    compare: false,
    tab: "polar",
  },
  { id: "21", title: "Fig. 21: the joint space", tab: "joints" },
];

/**
 * Sets the page to figure `fig` (one of FIGURES).
 * @param {import("./main.js").App} app @param {(typeof FIGURES)[number]} fig
 */
export function showFigure(app, fig) {
  const { pose, player } = app;
  player.stop();
  app.setLimitsPreset?.("paper-prototype");
  if (fig.drive) {
    const radio = /** @type {HTMLInputElement | null} */ (
      document.querySelector(`input[name="drive"][value="${fig.drive}"]`)
    );
    if (radio) radio.checked = true;
    pose.setDrive(fig.drive);
  }
  if (fig.joints) pose.setJoints(fig.joints);
  if (fig.ypr) {
    pose.workingMode = [1, 1];
    pose.setOrientation(fig.ypr);
  }
  if (fig.tt) {
    pose.workingMode = [1, 1];
    pose.setTiltTorsion(fig.tt);
  }
  const compare = /** @type {HTMLInputElement | null} */ ($("compare"));
  if (fig.compare !== undefined && compare && compare.checked !== fig.compare) {
    compare.checked = fig.compare;
    compare.dispatchEvent(new Event("change"));
  }
  const tab = $(`tab-${fig.tab}`);
  if (tab && tab.getAttribute("aria-selected") !== "true") selectTab(tab);
  else tab?.dispatchEvent(new Event("click"));
  document.body.dataset.figure = fig.id;
}

/** The row of figure buttons in `container`. */
/** @param {import("./main.js").App} app @param {HTMLElement} container */
export function setupFigures(app, container) {
  if (!container) return;
  const label = document.createElement("span");
  label.textContent = "The paper:";
  container.append(label);
  for (const fig of FIGURES) {
    const b = Object.assign(document.createElement("button"), {
      type: "button",
      id: `fig-${fig.id}`,
      textContent: `Fig. ${fig.id}`,
      title: `${fig.title} (paper-prototype limits)`,
    });
    b.addEventListener("click", () => showFigure(app, fig));
    container.append(b);
  }
  // On a phone the same choices as one menu (six 44 px buttons do not fit a row).
  const menu = Object.assign(document.createElement("select"), { id: "figure-menu" });
  menu.setAttribute("aria-label", "Set the page to one of the paper's figures");
  menu.append(new Option("Show a figure of the paper…", ""));
  for (const fig of FIGURES) menu.append(new Option(fig.title, fig.id));
  menu.addEventListener("change", () => {
    const fig = FIGURES.find((f) => f.id === menu.value);
    if (fig) showFigure(app, fig);
    menu.value = "";
  });
  container.append(menu);
}
