// @ts-check
// Wires the cross-section plot to the pose: the slice at the platform's torsion, its −ψ mirror,
// the 1/κ or det A overlay, clicks that move the platform, SVG/PNG export.

import { download, SliderRow } from "./controls.js";
import { toRad } from "./kinematics/units.js";
import { formatDeg, PolarPlot } from "./polar.js";
import { pngBlobWithParams } from "./share/export.js";
import { onTab, setupTabs } from "./tabs.js";

const $ = (id) => document.getElementById(id);

/** @param {import("./main.js").App} app */
export function setupPlots(app) {
  const { kin, pose, player } = app;
  const plot = new PolarPlot($("polar-box"), $("polar-legend"));
  // Fig. 19: the −ψ slice beside the +ψ one (the "side by side" checkbox, `compare=1`).
  const minus = new PolarPlot($("compare-minus"), null, { id: "polar-minus" });
  const controls = document.querySelector("#pane-polar .plot-controls");
  const torsionRow = new SliderRow(controls, {
    id: "plot-torsion",
    label: "torsion ψ",
    min: -90,
    max: 90,
    step: 0.1,
  });
  controls.prepend(torsionRow.row);

  const state = { torsion: null, slice: null, mirror: null, map: null, tracedAt: 0 };
  let mapTimer = 0;

  // Hidden (another tab, e.g. "Design & limits" while a slider is dragged): the slices are
  // kept current (the 3D view draws the current one) and the drawing waits until it is shown.
  const hidden = () => $("pane-polar").hidden;
  const recomputeMap = () => {
    if (hidden()) {
      state.stale = true;
      return;
    }
    const overlay = /** @type {HTMLSelectElement} */ ($("overlay")).value;
    state.map = kin.torsionMap(state.torsion, plot.radius);
    state.mapRadius = plot.radius;
    plot.draw({ ...frame(), map: state.map, overlay });
    drawMinus(true);
  };

  /** The −ψ plot of the side-by-side view (its own slice, the same overlay kind). */
  const drawMinus = (withMap = false) => {
    const on = /** @type {HTMLInputElement} */ ($("compare")).checked;
    $("compare-box").hidden = !on;
    document.documentElement.classList.toggle("comparing", on);
    if (!on || state.torsion === null) return;
    const torsion = -state.torsion;
    const slice = kin.slice(torsion, centerFor(app.workspaceResult, torsion));
    const overlay = /** @type {HTMLSelectElement} */ ($("overlay")).value;
    const map = withMap || !minus.overlayState ? kin.torsionMap(torsion, plot.radius) : undefined;
    minus.draw({ slice, mirror: null, torsion, pose: null, map, overlay });
  };

  const frame = () => ({
    slice: state.slice,
    mirror: /** @type {HTMLInputElement} */ ($("mirror")).checked ? state.mirror : null,
    torsion: state.torsion,
    pose: {
      x: pose.tt.tilt * Math.cos(toRad(pose.tt.azimuth)),
      y: pose.tt.tilt * Math.sin(toRad(pose.tt.azimuth)),
    },
    overlay: /** @type {HTMLSelectElement} */ ($("overlay")).value,
  });

  /** Recomputes the slices for a torsion (≈ 1 ms each) and redraws; the map follows when idle. */
  // The slice, its title and the torsion box always show the same number: the torsion
  // rounded to the box's two decimals. The slice is traced at exactly that torsion.
  const update = (force = false) => {
    const torsion = Number(formatDeg(pose.tt.torsion));
    const t0 = performance.now();
    // While Play runs the torsion changes every frame: retrace the slices ten times a second
    // and move only the pose marker in between (the 3D view keeps the display rate); the box
    // keeps the drawn slice's torsion until then.
    if (!force && torsion !== state.torsion && player.playing && t0 - state.tracedAt < 100) {
      plot.drawMarks(state.slice, frame().pose);
      return;
    }
    if (force || torsion !== state.torsion) {
      state.torsion = torsion;
      state.tracedAt = t0;
      state.slice = kin.slice(torsion, centerFor(app.workspaceResult, torsion));
      const m = centerFor(app.workspaceResult, -torsion);
      state.mirror = mirrorSlice(kin.slice(-torsion, m));
      state.sliceMs = performance.now() - t0;
      plot.svg.dataset.sliceMs = state.sliceMs.toFixed(3);
      clearTimeout(mapTimer);
      if (hidden()) {
        state.stale = true;
      } else {
        // The overlay map costs more than a slice: recompute it once the torsion holds still.
        mapTimer = setTimeout(recomputeMap, player.playing ? 400 : 60);
        if (/** @type {HTMLInputElement} */ ($("compare")).checked) drawMinus();
      }
    }
    torsionRow.set(state.torsion);
    app.onSection?.(frame()); // the design pane's live cross-section (explore/live.js)
    if (hidden()) {
      state.stale = true;
      return;
    }
    plot.draw(frame());
    if (plot.radius !== state.mapRadius && state.mapRadius !== undefined) {
      clearTimeout(mapTimer);
      mapTimer = setTimeout(recomputeMap, 60);
    }
  };

  pose.subscribe(() => update());
  // After Pause, the last pose's slice (the throttle above may have skipped it).
  player.onStop.push(() => update());
  torsionRow.onInput = (torsion) => {
    player.stop();
    // Not from the drive's own sliders: every slider follows (false).
    pose.setTiltTorsion({ ...pose.tt, torsion }, false);
  };
  plot.onPick = ({ azimuth, tilt }) => {
    player.stop();
    pose.setTiltTorsion({ azimuth, tilt, torsion: pose.tt.torsion }, false);
  };
  $("overlay").addEventListener("change", recomputeMap);
  $("mirror").addEventListener("change", () => plot.draw(frame()));
  $("compare").addEventListener("change", () => drawMinus(true));

  const meta = () => ({
    figure: "tilt-and-torsion cross-section (Chablat 2008, Figs. 19-20)",
    generator: "vertebra web page",
    design: kin.presetName,
    designSpec: kin.design,
    limits: kin.limitsUi(),
    torsionDeg: state.torsion,
    overlay: /** @type {HTMLSelectElement} */ ($("overlay")).value,
    rays: state.slice?.points.length ?? 0,
    link: app.shareLink?.(),
  });
  const name = () => `vertebra-section-psi${state.torsion.toFixed(1)}`;
  const heading = () =>
    `Workspace cross-section at torsion ψ = ${formatDeg(state.torsion)}° — ${kin.presetName} design, ${kin.limitsPresetName()} limits`;
  $("export-svg").addEventListener("click", () =>
    download(`${name()}.svg`, plot.toSvgText(meta(), heading()), "image/svg+xml"),
  );
  $("export-png").addEventListener("click", async () => {
    const m = meta();
    download(`${name()}.png`, await pngBlobWithParams(await plot.toPngBlob(m, heading()), m));
  });

  app.liveSlice = () => state.slice;
  app.polar = plot; // for modules that draw on the cross-section (its loci layer, legend.js)
  app.onWorkspace = (result) => {
    app.workspaceResult = result;
    update(true);
    drawMinus();
    app.swim?.refresh?.(); // the Swim plot's joint-range lines
  };
  onTab((id) => {
    if (id === "tab-polar" && state.stale) {
      state.stale = false;
      update(true);
    }
  });
  setupTabs();
  update(true);
  recomputeMap();
  return { plot, update };
}

/**
 * Where a live slice's rays start: the centre the full workspace used at the nearest torsion
 * (the paper's algorithm propagates centroids from ψ = 0), else the home pose.
 */
function centerFor(result, torsion) {
  if (!result || result.slices.length === 0) return [0, 0];
  let best = result.slices[0];
  for (const s of result.slices) {
    if (Math.abs(s.torsion - torsion) < Math.abs(best.torsion - torsion)) best = s;
  }
  return best.center;
}

/** The −ψ slice reflected by x → −x (azimuth → 180° − azimuth), to compare with +ψ (Fig. 19). */
function mirrorSlice(slice) {
  if (!slice) return null;
  return {
    ...slice,
    center: [-slice.center[0], slice.center[1]],
    points: slice.points.map((p) => ({ ...p, x: -p.x })),
  };
}
