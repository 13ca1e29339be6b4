// @ts-check
// The "Swim" tab (issue 6): the whole eel undulating in real time from the core's `swimFrame`,
// gait sliders, the chosen vertebra's joints over a cycle and its place on the T&T section,
// and the feasibility report in words. Animates only while the tab and the page are visible.

import { SliderRow } from "../controls.js";
import { Swimmer } from "../kinematics.js";
import { onTab } from "../tabs.js";
import { EelView } from "./eel.js";
import { JointPlot, SectionPlot } from "./plots.js";
import { describeReport } from "./report.js";
import "./swim.css";

const $ = (id) => document.getElementById(id);

/** Each gait slider: key, label, min, max, step, unit, title. @type {[string, string, number, number, number, string, string][]} */
const SLIDERS = [
  ["frequency", "frequency", 0, 3, 0.05, " Hz", "Tail-beat frequency f (eels cruise near 1 Hz)"],
  [
    "wavelength",
    "wavelength",
    0.2,
    2,
    0.05,
    " L",
    "Wavelength λ of the bending wave, in body lengths",
  ],
  [
    "tailAmplitudeDeg",
    "tail amplitude",
    0,
    60,
    0.5,
    "°",
    "Eel-yaw amplitude of the last vertebra's bend",
  ],
  [
    "envelopeGrowth",
    "envelope growth",
    0,
    5,
    0.1,
    "",
    "Amplitude A(s) = A_tail·e^(growth·(s − 1)) grows toward the tail",
  ],
  [
    "divePitchDeg",
    "dive pitch",
    -20,
    20,
    0.5,
    "°",
    "Constant pitch bend of every vertebra (diving)",
  ],
];

function element(tag, attrs, parent) {
  const e = Object.assign(document.createElement(tag), attrs);
  parent?.append(e);
  return e;
}

/** @param {import("../main.js").App} app */
export function setupSwim(app) {
  const { kin } = app;
  const swimmer = new Swimmer(kin);
  const gait = swimmer.defaultGaitUi();
  const root = $("swim-root");

  const controls = element("div", { className: "plot-controls" }, root);
  const play = element(
    "button",
    { type: "button", id: "swim-play", textContent: "Pause" },
    controls,
  );
  play.setAttribute("aria-pressed", "true");
  element("label", { htmlFor: "swim-vertebra", textContent: "Vertebra" }, controls);
  const chooser = element("select", { id: "swim-vertebra" }, controls);
  const box = element("div", { className: "canvas-box swim-box", id: "swim-box" }, root);
  const canvas = element("canvas", { id: "swim-canvas" }, box);
  canvas.setAttribute(
    "aria-label",
    "The eel swimming; vertebrae outside their workspace are red; drag to orbit",
  );

  const sliders = element("div", { className: "swim-gait", id: "swim-gait" }, root);
  const rows = {};
  for (const [key, label, min, max, step, unit, title] of SLIDERS) {
    rows[key] = new SliderRow(sliders, { id: `swim-${key}`, label, min, max, step, unit, title });
    rows[key].set(gait[key], 2);
    rows[key].onInput = (v) => {
      gait[key] = v;
      changed();
    };
  }
  const toggles = element("div", { className: "plot-controls" }, sliders);
  element("label", { htmlFor: "swim-direction", textContent: "direction" }, toggles);
  const direction = element("select", { id: "swim-direction" }, toggles);
  for (const d of ["forward", "backward"])
    element("option", { value: d, textContent: d }, direction);
  direction.value = gait.direction;
  direction.addEventListener("change", () => {
    gait.direction = direction.value;
    changed();
  });
  const rollLabel = element("label", {}, toggles);
  const roll = element(
    "input",
    { type: "checkbox", id: "swim-roll", checked: gait.rollCompensation },
    rollLabel,
  );
  rollLabel.append(" roll compensation (−yaw·pitch/2)");
  roll.addEventListener("change", () => {
    gait.rollCompensation = roll.checked;
    changed();
  });

  const plots = element("div", { className: "swim-plots" }, root);
  const joints = new JointPlot(element("div", { className: "swim-joints" }, plots));
  const section = new SectionPlot(element("div", { className: "swim-section" }, plots));
  const report = element("div", { id: "swim-report", className: "swim-report" }, root);
  report.setAttribute("aria-live", "polite");

  // The WebGL view is made on the first visit of the tab (no context at start-up).
  let view = null;
  const state = {
    t: 0,
    last: null,
    running: !window.matchMedia("(prefers-reduced-motion: reduce)").matches,
    visible: false,
    design: null,
    limits: null,
    cycle: null,
    sliceTorsion: null,
    sliceAt: 0,
    chosen: -1,
    frames: 0,
    frameUs: 0,
    updateMs: 0,
  };
  let timer = 0;

  /** The design's home joints and the vertebra chooser (no WebGL). */
  function prepare() {
    state.design = kin.design;
    state.limits = kin.limits;
    state.home = kin.inverse(kin.homeYpr()).find((s) => s.workingMode.every((m) => m === 1))
      ?.theta ?? [0, 0, 0];
    const n = swimmer.body.vertebrae;
    if (!(state.chosen >= 0 && state.chosen < n)) state.chosen = n - 1; // the tail's
    chooser.replaceChildren();
    for (let k = 0; k < n; k++) {
      const role = k === 0 ? " (head)" : k === n - 1 ? " (tail)" : "";
      element("option", { value: String(k), textContent: `${k + 1}${role}` }, chooser);
    }
    chooser.value = String(state.chosen);
    state.sliceTorsion = null;
  }

  /** Everything for the current design and limits, the WebGL view on the first call. */
  function rebuild() {
    prepare();
    const home = kin.geometry(kin.homeYpr(), [0, 0, kin.homeYpr().yaw]);
    view ??= new EelView(canvas);
    view.build(swimmer.body.vertebrae, home.pivots, swimmer.body);
    view.choose(state.chosen);
    view.design = kin.design;
    recompute();
  }

  const stale = () => !view || view.design !== kin.design || kin.limits !== state.limits;

  /** The report and the joint series of one cycle (≈ 40 ms): after the sliders rest. */
  function recompute() {
    report.setAttribute("aria-busy", "false");
    if (kin.design !== state.design || kin.limits !== state.limits) prepare();
    try {
      state.cycle = swimmer.cycle(gait);
    } catch (error) {
      report.replaceChildren(element("p", { className: "violations", textContent: error.message }));
      report.dataset.feasible = "error";
      return;
    }
    const r = state.cycle.report;
    report.replaceChildren(
      ...describeReport(r, gait, state.cycle.period).map((text) =>
        element("p", { textContent: text }),
      ),
    );
    report.dataset.feasible = String(r.feasible);
    report.dataset.leaving = r.vertebrae
      .filter((v) => v.leavesWorkspace)
      .map((v) => v.index + 1)
      .join(",");
    report.dataset.maxTailAmplitude =
      r.maxTailAmplitude === null ? "" : r.maxTailAmplitude.toFixed(3);
    for (const option of chooser.options) {
      const v = r.vertebrae[Number(option.value)];
      option.textContent = option.textContent.replace(/ ✗$/, "") + (v?.leavesWorkspace ? " ✗" : "");
    }
    drawJoints();
  }

  function drawJoints() {
    if (!state.cycle) return;
    joints.draw(state.cycle, state.chosen, app.workspaceResult?.jointRanges ?? null, state.home);
  }

  function changed() {
    clearTimeout(timer);
    // Until the sliders rest the report describes the previous gait (screen readers and
    // tests wait for it to be current).
    report.setAttribute("aria-busy", "true");
    timer = setTimeout(recompute, 120);
    if (!state.running && state.visible) frame(0);
  }

  function frame(dt) {
    if (stale()) rebuild();
    state.t += dt;
    const t0 = performance.now();
    let f;
    try {
      f = swimmer.frame(gait, state.t);
    } catch (error) {
      report.dataset.frameError = error.message;
      return;
    }
    const t1 = performance.now();
    view.update(f);
    const k = state.chosen;
    const tt = {
      azimuth: f.tiltTorsionDeg[3 * k],
      tilt: f.tiltTorsionDeg[3 * k + 1],
      torsion: f.tiltTorsionDeg[3 * k + 2],
    };
    // The slice follows the vertebra's torsion (≈ 1 ms), at most every 150 ms.
    if (
      state.sliceTorsion === null ||
      (Math.abs(tt.torsion - state.sliceTorsion) > 0.2 && t1 - state.sliceAt > 150)
    ) {
      const torsion = Math.round(tt.torsion * 10) / 10;
      section.setSlice(kin.slice(torsion), torsion);
      state.sliceTorsion = torsion;
      state.sliceAt = t1;
    }
    section.mark(tt, f.valid[k] === 1, k);
    joints.mark(state.t);
    const t2 = performance.now();
    // Running means (for the e2e measurement): swimFrame from JS, and the whole frame.
    state.frames++;
    const a = Math.max(1 / state.frames, 0.05);
    state.frameUs += a * ((t1 - t0) * 1000 - state.frameUs);
    state.updateMs += a * (t2 - t0 - state.updateMs);
    canvas.dataset.frames = String(state.frames);
    canvas.dataset.t = state.t.toFixed(3);
    // The frame drawn, exactly (for tests): its time and each vertebra's validity.
    canvas.dataset.time = String(state.t);
    canvas.dataset.valid = f.valid.join("");
    canvas.dataset.invalid = String(f.valid.reduce((s, v) => s + (v === 0 ? 1 : 0), 0));
    canvas.dataset.swimFrameUs = state.frameUs.toFixed(1);
    canvas.dataset.frameMs = state.updateMs.toFixed(2);
  }

  function loop(now) {
    state.raf = 0;
    if (!state.visible || !state.running || document.hidden) {
      state.last = null;
      return;
    }
    const dt = state.last === null ? 0 : Math.min((now - state.last) / 1000, 0.1);
    state.last = now;
    frame(dt);
    state.raf = requestAnimationFrame(loop);
  }

  function wake() {
    if (state.raf || !state.visible || !state.running || document.hidden) return;
    state.raf = requestAnimationFrame(loop);
  }

  const api = { swimmer, gait, state, refresh: () => drawJoints(), onStart: null };
  const setRunning = (on) => {
    state.running = on;
    play.textContent = on ? "Pause" : "Play";
    play.setAttribute("aria-pressed", String(on));
    // Only one animation at a time: the eel swimming pauses the page's Play.
    if (on && state.visible) api.onStart?.();
    wake();
  };
  /** Pauses the eel for the page's Play; the tab resumes it when it is shown again. */
  api.pause = () => {
    if (!state.running) return;
    state.pausedForPlay = true;
    setRunning(false);
  };
  play.addEventListener("click", () => {
    state.pausedForPlay = false;
    setRunning(!state.running);
  });
  play.textContent = state.running ? "Pause" : "Play";
  play.setAttribute("aria-pressed", String(state.running));
  chooser.addEventListener("change", () => {
    state.chosen = Number(chooser.value);
    view?.choose(state.chosen);
    state.sliceTorsion = null;
    drawJoints();
    if (!state.running && state.visible) frame(0);
  });
  onTab((id) => {
    state.visible = id === "tab-swim";
    if (!state.visible) return;
    if (state.pausedForPlay) {
      state.pausedForPlay = false;
      setRunning(true);
    } else if (state.running) api.onStart?.();
    if (stale()) rebuild();
    else drawJoints(); // the workspace's joint ranges may have arrived meanwhile
    view.resize();
    frame(0);
    wake();
  });
  document.addEventListener("visibilitychange", wake);
  return api;
}
