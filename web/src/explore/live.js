// @ts-check
// Live exploration (issue 14 item 1): what the worker computes for each change of the design
// or limits, and where the 3D view goes while the "Design & limits" tab is open.

import "./explore.css";

const DEG = Math.PI / 180;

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
 * The design pane's live view: a slot at its top (sticky, so it stays in sight while any
 * slider below is dragged) that holds the 3D view while the tab is open, with a choice of
 * surface. `choose(surface)` is called when the reader picks one.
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
  slot.append(bar);
  $("pane-design").prepend(slot);
  return {
    /** Marks the surface shown. */
    select(surface) {
      for (const b of buttons)
        b.setAttribute("aria-pressed", String(b.dataset.liveSurface === surface));
    },
  };
}

/** Puts the 3D view in the design pane for its tab, back in its own pane otherwise. */
export function placeSpaceView(tabId) {
  const box = $("space-box");
  if (tabId === "tab-design") {
    const slot = $("design-live");
    if (box.parentElement !== slot) slot.append(box);
  } else if (box.parentElement !== $("pane-space")) {
    $("pane-space").insertBefore(box, $("joint-ranges"));
  }
}
