// @ts-check
// Live exploration (issue 14 item 1): what the worker computes for each change of the design
// or limits, and where the 3D view goes while the "Design & limits" tab is open.

import { DEG } from "../kinematics/wasm.js";
import { PolarPlot } from "../polar.js";
import "./explore.css";

/**
 * A coarse preview (60 rays, 2° torsion step, 0.05° tolerance, no star-shape scan: about a
 * tenth of the work) within a frame or two of the input, then the paper's resolution (the
 * core's defaults: 360 rays, 1°, 0.01°), which a newer input cancels.
 */
export const STAGES = [
  {
    quality: "preview",
    options: { rays: 60, torsionStep: 2 * DEG, tolerance: 0.05 * DEG, starScanStep: 0 },
  },
  { quality: "full", options: {} },
];

const $ = (id) => document.getElementById(id);

/**
 * The design pane's live views: a slot at its top (sticky, so it stays in sight while any
 * slider below is dragged) that holds the 3D view while the tab is open, with a choice of
 * surface, and beside it a compact cross-section at the current torsion (the same slice as the
 * Cross-section tab, its boundary coloured by constraint, the −ψ mirror and the pose; no
 * overlay; the ring spacing in its title), redrawn with every live value. `choose(surface)` is called when the reader picks a
 * surface.
 */
export function setupLiveSlot(choose) {
  const slot = document.createElement("div");
  slot.id = "design-live";
  slot.className = "design-live";
  const bar = document.createElement("div");
  bar.className = "design-live-bar";
  bar.setAttribute("role", "group");
  bar.setAttribute("aria-label", "Surface shown while the design changes");
  const buttons = [
    ["workspace", "3D workspace"],
    ["joints", "joint space"],
  ].map(([surface, text]) => {
    const b = document.createElement("button");
    b.type = "button";
    b.dataset.liveSurface = surface;
    b.textContent = text;
    b.addEventListener("click", () => choose(surface));
    bar.append(b);
    return b;
  });
  const views = document.createElement("div");
  views.id = "design-live-views";
  views.className = "design-live-views";
  const sectionBox = document.createElement("div");
  sectionBox.id = "design-section";
  sectionBox.className = "design-section";
  views.append(sectionBox);
  slot.append(bar, views);
  $("pane-design").prepend(slot);
  const section = new PolarPlot(sectionBox, null, { id: "design-polar", compact: true });
  section.svg.setAttribute(
    "aria-label",
    "Cross-section of the workspace at the current torsion, following the design and limits",
  );
  /** The last cross-section given while the pane was hidden (drawn when it shows). */
  let pending = null;
  return {
    /** Marks the surface shown. */
    select(surface) {
      for (const b of buttons)
        b.setAttribute("aria-pressed", String(b.dataset.liveSurface === surface));
    },
    /**
     * Draws the cross-section {slice, mirror, pose, torsion} (plots.js's frame) if the design
     * pane is shown, else keeps it for when it is.
     */
    drawSection(frame) {
      pending = frame;
      if ($("pane-design").hidden || !frame) return;
      pending = null;
      section.draw({ ...frame, map: undefined });
    },
    /** The design pane was shown: the cross-section kept meanwhile. */
    shown() {
      if (pending) this.drawSection(pending);
    },
  };
}

/** Puts the 3D view in the design pane for its tab, back in its own pane otherwise. */
export function placeSpaceView(tabId) {
  const box = $("space-box");
  if (tabId === "tab-design") {
    const views = $("design-live-views");
    if (box.parentElement !== views) views.prepend(box);
  } else if (box.parentElement !== $("pane-space")) {
    $("pane-space").insertBefore(box, $("joint-ranges"));
  }
}
