// @ts-check
// "Play": a smooth closed path through the workspace, so the page moves when it opens.
//
// The path is a rosette in the tilt-and-torsion angles around the home pose. Its amplitude is
// shrunk until every sample of the loop is a valid pose (home working mode, every constraint of
// Figs. 15–17 holding), so the animation never leaves the workspace.

import { toDeg } from "./kinematics/units.js";

const PERIOD_S = 14;
const SAMPLES = 180;

function pathPoint(u, scale) {
  const a = 2 * Math.PI * u;
  return {
    azimuth: toDeg(a),
    tilt: scale.tilt * (0.65 + 0.35 * Math.sin(3 * a)),
    torsion: scale.torsion * Math.sin(2 * a),
  };
}

export class Player {
  /**
   * @param {import("./kinematics.js").Kinematics} kin
   * @param {import("./pose.js").PoseController} pose
   * @param {HTMLElement} button
   */
  constructor(kin, pose, button) {
    this.kin = kin;
    this.pose = pose;
    this.button = button;
    this.playing = false;
    /** Called after start() and stop() (only one animation runs at a time; plots resync). */
    this.onStart = [];
    this.onStop = [];
    button.addEventListener("click", () => (this.playing ? this.stop() : this.start()));
  }

  /** The largest rosette (tilt ≤ 30°, torsion ≤ 15°) whose samples are all valid. */
  fitScale() {
    for (let f = 1; f > 0.05; f *= 0.8) {
      const scale = { tilt: 30 * f, torsion: 15 * f };
      let ok = true;
      for (let k = 0; k < SAMPLES && ok; k++) {
        const ypr = this.kin.ttToYpr(pathPoint(k / SAMPLES, scale));
        ok = this.kin.inverse(ypr).some((s) => s.valid && s.workingMode.every((m) => m > 0));
      }
      if (ok) return scale;
    }
    return { tilt: 0, torsion: 0 };
  }

  start() {
    this.scale = this.fitScale();
    this.playing = true;
    this.pose.workingMode = [1, 1];
    this.started = performance.now();
    this.frameTimes = [];
    this.button.textContent = "Pause";
    this.button.setAttribute("aria-pressed", "true");
    // The readouts change every frame while playing: announcing them would flood a screen
    // reader, so their live regions are silenced until the animation stops.
    setLiveReadouts(false);
    const tick = (now) => {
      if (!this.playing) return;
      const u = ((now - this.started) / 1000 / PERIOD_S) % 1;
      const t0 = performance.now();
      this.pose.setTiltTorsion(pathPoint(u, this.scale));
      // JS cost of one animation step (kinematics, readouts, slice and plot), for measurements.
      this.stepMs = 0.9 * (this.stepMs ?? 0) + 0.1 * (performance.now() - t0);
      this.button.dataset.stepMs = this.stepMs.toFixed(2);
      this.frameTimes.push(now);
      if (this.frameTimes.length > 120) this.frameTimes.shift();
      this.raf = requestAnimationFrame(tick);
    };
    this.raf = requestAnimationFrame(tick);
    for (const fn of this.onStart) fn();
  }

  stop() {
    if (!this.playing) return;
    this.playing = false;
    cancelAnimationFrame(this.raf);
    this.button.textContent = "Play";
    this.button.setAttribute("aria-pressed", "false");
    setLiveReadouts(true);
    for (const fn of this.onStop) fn();
  }

  /** Frames per second over the last recorded frames. */
  fps() {
    const t = this.frameTimes ?? [];
    return t.length < 2 ? 0 : ((t.length - 1) * 1000) / (t[t.length - 1] - t[0]);
  }
}

/** Turns the readouts' live regions on (polite) or off. */
function setLiveReadouts(on) {
  for (const id of ["readouts", "violations"]) {
    document.getElementById(id)?.setAttribute("aria-live", on ? "polite" : "off");
  }
}
