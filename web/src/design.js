// @ts-check
// The "Design & limits" panel (lil-gui): a preset or custom numbers (Eq. 1 and the legs), and the
// mechanical limits (Figs. 15–17). Limits apply live while dragged; the full workspace is
// recomputed in the worker when a change is finished.

import GUI from "lil-gui";
import "lil-gui.css";
import { LIMITS_PRESETS, limitsToUi } from "./kinematics.js";

const AXES = ["x", "y", "z"];

const norm = (v) => Math.hypot(v[0], v[1], v[2]);

/**
 * Editing one component at a time cannot keep i_i a unit vector and u_i ⊥ i_i (docs/design.md, "A
 * design"), so the panel normalises i_i and projects u_i off i_i (Gram–Schmidt) after each
 * edit. A zero axis or a crank along its axis is left as is, for the core to reject by name.
 */
function orthonormalise(spec) {
  for (const leg of spec.legs) {
    const n = norm(leg.axis);
    if (n < 1e-9) continue;
    leg.axis = leg.axis.map((x) => x / n);
    const d = leg.crank.reduce((sum, x, k) => sum + x * leg.axis[k], 0);
    const u = leg.crank.map((x, k) => x - d * leg.axis[k]);
    const m = norm(u);
    if (m < 1e-9) continue;
    leg.crank = u.map((x) => x / m);
  }
}

/**
 * @param {import("./main.js").App} app
 * @param {{ onLive: (kind: string) => void, onFinish: (kind: string) => void }} hooks
 */
export function setupDesignPanel(app, { onLive, onFinish }) {
  const { kin } = app;
  const errorBox = document.getElementById("design-error");
  const gui = new GUI({
    container: document.getElementById("design-gui"),
    title: "Design and limits",
    injectStyles: false,
    width: 460,
  });

  const choice = { preset: kin.presetName };
  const limits = kin.limitsUi();
  let spec = structuredClone(kin.design);
  const report = (error) => {
    errorBox.textContent = error ? `Rejected: ${error.message ?? error}` : "";
  };

  const presetCtl = gui
    .add(choice, "preset", [...kin.presetNames, "custom"])
    .name("design")
    .onChange((name) => {
      if (name === "custom") return;
      kin.usePreset(name);
      spec = structuredClone(kin.design);
      refreshLegs();
      report(null);
      onLive("design");
      onFinish("design");
    });

  // Keeps the design and limits as shown under a free name (listed in the Compare tab, which
  // sets app.saveDesign: explore/saved.js); the button says what happened for a while.
  const SAVE = "save this design and limits";
  let saveShown = 0;
  const save = () => {
    saveCtl.name(app.saveDesign?.() ?? "not ready yet");
    clearTimeout(saveShown);
    saveShown = window.setTimeout(() => saveCtl.name(SAVE), 4000);
  };
  const saveCtl = gui.add({ save }, "save").name(SAVE);

  const lim = gui.addFolder("Limits");
  // The named limit sets (the CLI's --limits): the paper's prototype is one choice away.
  const preset = { limits: kin.limitsPresetName() };
  const presetLimits = lim
    .add(preset, "limits", [...LIMITS_PRESETS, "custom"])
    .name("limits preset")
    .onChange((name) => {
      if (name !== "custom") resetLimits(kin.limitsPresetUi(name));
    });
  const applyLimits = (finish) => () => {
    try {
      kin.useLimits(limits);
      preset.limits = kin.limitsPresetName();
      presetLimits.updateDisplay();
      report(null);
      onLive("limits");
      if (finish) onFinish("limits");
    } catch (error) {
      report(error);
    }
  };
  const addLimit = (key, name, min, max, step) =>
    lim
      .add(limits, key, min, max, step)
      .name(name)
      .onChange(applyLimits(false))
      .onFinishChange(applyLimits(true));
  addLimit("coneLimitDeg", "cone half-angle (°)", 5, 90, 0.5);
  addLimit("baseClearance", "knee below actuator (lim d)", -0.5, 1, 0.01);
  addLimit("rodClearance", "rod–rod clearance", 0, 0.5, 0.01);
  addLimit("singularityMargin", "singularity margin", 0, 0.5, 0.005);
  addLimit("kneeConeRotationDeg", "knee-cone rotation (°, + towards x = 0)", -90, 90, 0.1);
  const resetLimits = (values) => {
    Object.assign(limits, values);
    lim.controllersRecursive().forEach((c) => {
      c.updateDisplay();
    });
    applyLimits(true)();
  };
  lim.add({ reset: () => resetLimits(kin.defaultLimitsUi()) }, "reset").name("default limits");
  /** Sets a limits preset from elsewhere (the figures menu), as if chosen here. */
  app.setLimitsPreset = (name) => {
    if (kin.limitsPresetName() === name) return false;
    preset.limits = name;
    presetLimits.updateDisplay();
    resetLimits(kin.limitsPresetUi(name));
    return true;
  };

  const legsFolder = gui.addFolder("Custom design (unit mechanism)").close();
  const applyDesign = (finish) => () => {
    try {
      orthonormalise(spec);
      refreshLegs();
      kin.useDesign(spec);
      choice.preset = "custom";
      presetCtl.updateDisplay();
      report(null);
      onLive("design");
      if (finish) onFinish("design");
    } catch (error) {
      report(error);
    }
  };
  const legControllers = [];
  spec.legs.forEach((_, i) => {
    const f = legsFolder.addFolder(`Leg ${i + 1}`);
    const add = (obj, key, name, min, max) => {
      const c = f
        .add(obj, key, min, max, 0.01)
        .name(name)
        .onChange(applyDesign(false))
        .onFinishChange(applyDesign(true));
      legControllers.push(c);
    };
    const leg = () => spec.legs[i];
    for (const [key, label] of [
      ["pivot", `A${i + 1}`],
      ["axis", `i${i + 1}`],
      ["crank", `u${i + 1}`],
    ]) {
      AXES.forEach((a, k) => {
        const proxy = {
          get v() {
            return leg()[key][k];
          },
          set v(x) {
            leg()[key][k] = x;
          },
        };
        add(proxy, "v", `${label}.${a}`, -2, 2);
      });
    }
    for (const [key, label] of [
      ["crankLength", `L${i + 1} crank`],
      ["rodLength", `ρ${i + 1} rod`],
      ["platformRadius", `p${i + 1} platform`],
    ]) {
      const proxy = {
        get v() {
          return leg()[key];
        },
        set v(x) {
          leg()[key] = x;
        },
      };
      add(proxy, "v", label, 0.05, 3);
    }
  });
  const refreshLegs = () => {
    for (const c of legControllers) c.updateDisplay();
  };
  /**
   * Loads a design and limits from elsewhere (a sweep point, the search's result: the core's
   * shapes, radians) as if set here: the panel shows them, the page follows.
   */
  app.loadDesign = (designSpec, coreLimits) => {
    kin.useDesign(designSpec);
    spec = structuredClone(kin.design);
    choice.preset = "custom";
    presetCtl.updateDisplay();
    refreshLegs();
    if (coreLimits) {
      Object.assign(limits, limitsToUi(coreLimits));
      kin.useLimits(limits);
      for (const c of lim.controllersRecursive()) c.updateDisplay();
      preset.limits = kin.limitsPresetName();
      presetLimits.updateDisplay();
    }
    report(null);
    onLive("design");
    onFinish("design");
  };
  return gui;
}
