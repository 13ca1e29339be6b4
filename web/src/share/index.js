// @ts-check
// The page's state in its URL: read at start (design and limits before the views are built, the
// pose, tab and plot options once they are), kept in the address bar while the visitor works,
// and copied by "Copy link". Rejected parameters are listed in a notice, as text only.

import { selectTab } from "../tabs.js";
import { addFitControls, addFullPageLink, applyEmbedClasses, releaseWheel } from "./embed.js";
import "./share.css";
import { addMjcfExports } from "./mjcf-export.js";
import {
  LIMIT_KEYS,
  listsFromSpec,
  noticeLines,
  PARAMS,
  POSE_GROUPS,
  parseState,
  SWIM_KEYS,
  serializeState,
  specFromLists,
} from "./state.js";
import { addSwimExport } from "./swim-export.js";

const $ = (id) => document.getElementById(id);

/** Rounds numbers that went through a unit conversion (limits, a custom home) to 12 digits. */
const tidy = (x) => Number(x.toPrecision(12));

const sameNumbers = (a, b, keys) => keys.every((k) => Object.is(a[k], b[k]));

/**
 * Reads the URL and applies what must be known before the views are built: embed classes, the
 * design and the limits. Returns the share controller; call `attach(app)` once the page is built.
 * @param {import("../kinematics.js").Kinematics} kin @param {string} [search]
 */
export function startShare(kin, search = location.search) {
  const { values, given, rejected } = parseState(search);
  applyEmbedClasses(values);
  const reject = (name, value, reason) => {
    rejected.push({ name, value: String(value), reason });
    given.delete(name);
  };

  if (values.design === "custom") {
    try {
      kin.useDesign(specFromLists(values.legs, values.home));
    } catch (error) {
      reject("legs", "(custom design)", `rejected by the core: ${error.message ?? error}`);
    }
  } else if (values.design !== kin.presetName) {
    try {
      kin.usePreset(values.design);
    } catch (error) {
      reject("design", values.design, String(error.message ?? error));
    }
  }
  // The limits preset first, then the limits one at a time, so a value the core refuses names
  // its own parameter.
  if (given.has("limits")) {
    try {
      kin.useLimits(kin.limitsPresetUi(values.limits));
    } catch (error) {
      reject("limits", values.limits, `rejected by the core: ${error.message ?? error}`);
    }
  }
  const ui = kin.limitsUi();
  for (const [name, key] of Object.entries(LIMIT_KEYS)) {
    if (!given.has(name)) continue;
    try {
      kin.useLimits({ ...ui, [key]: values[name] });
      ui[key] = values[name];
    } catch (error) {
      reject(name, values[name], `rejected by the core: ${error.message ?? error}`);
    }
  }
  return new Share(kin, values, given, rejected);
}

class Share {
  constructor(kin, values, given, rejected) {
    this.kin = kin;
    this.initial = values;
    this.given = given;
    this.rejected = rejected;
    this.timer = 0;
  }

  /** Applies the pose, tab and plot options, then wires copy link and the address bar. */
  attach(app) {
    this.app = app;
    const { kin, pose } = app;
    const v = this.initial;
    const radio = /** @type {HTMLInputElement | null} */ (
      document.querySelector(`input[name="drive"][value="${v.drive}"]`)
    );
    if (radio) radio.checked = true;
    pose.setDrive(v.drive);
    pose.workingMode = [Number(v.mode1), Number(v.mode2)];
    if (v.pose === "ypr") {
      const home = kin.homeYpr();
      pose.setOrientation({
        yaw: v.yaw ?? home.yaw,
        pitch: v.pitch ?? home.pitch,
        roll: v.roll ?? home.roll,
      });
    } else if (v.pose === "tt") {
      pose.setTiltTorsion({ azimuth: v.azimuth ?? 0, tilt: v.tilt ?? 0, torsion: v.torsion ?? 0 });
    } else if (v.pose === "joints") {
      const home = pose.theta;
      pose.setJoints([v.theta1 ?? home[0], v.theta2 ?? home[1], v.theta3 ?? home[2]]);
      if (v.solution !== null) {
        const n = pose.directSolutions?.length ?? 0;
        if (v.solution <= n) pose.chooseSolution(v.solution - 1);
        else this.reject("solution", v.solution, `this pose has ${n} direct solution(s)`);
      }
    } else if (this.given.has("mode1") || this.given.has("mode2")) {
      pose.refresh();
    }
    if (v.pose !== "joints" && (this.given.has("mode1") || this.given.has("mode2"))) {
      const mode = pose.inverseSolutions?.[pose.chosen]?.workingMode;
      if (!mode || mode[0] !== Number(v.mode1) || mode[1] !== Number(v.mode2))
        this.reject("mode1", `${v.mode1},${v.mode2}`, "this working mode does not reach the pose");
    }

    // The tab: a single view shows its own.
    const tab =
      { vertebra: v.tab, polar: "polar", workspace: "workspace", joints: "joints" }[v.view] ??
      v.tab;
    const tabEl = $(`tab-${tab}`);
    if (tabEl) {
      if (tabEl.getAttribute("aria-selected") !== "true") selectTab(tabEl);
    } else this.reject("tab", tab, "this page has no such tab");
    this.setControl("overlay", "value", v.overlay);
    this.setControl("mirror", "checked", v.mirror);
    this.setControl("compare", "checked", v.compare);
    if (v.camera) app.view.setCamera(v.camera);
    this.applySwim(v);

    this.addControls();
    if (document.documentElement.classList.contains("fit")) addFitControls();
    if (v.embed) {
      for (const box of [$("vertebra-box"), $("space-box"), $("swim-box")])
        if (box) releaseWheel(box);
      addFullPageLink(() => this.href({ embed: false, view: "all" }));
    }
    this.showRejected();

    // Keep the address bar in step: 300 ms after the last change; while Play runs (a change
    // every frame), at most once a second, with the pose on screen and without play=1, so an
    // address copied from the bar reopens that pose.
    const schedule = () => {
      if (app.player.playing) {
        if (!this.timer) this.timer = setTimeout(() => this.syncAddress(), 1000);
        return;
      }
      clearTimeout(this.timer);
      this.timer = setTimeout(() => this.syncAddress(), 300);
    };
    pose.subscribe(schedule);
    app.player.onStop.push(schedule);
    app.view.controls.addEventListener("end", schedule);
    for (const id of ["overlay", "mirror", "compare"]) $(id)?.addEventListener("change", schedule);
    $("design-gui")?.addEventListener("change", schedule);
    for (const type of ["change", "input"]) $("swim-root")?.addEventListener(type, schedule);
    for (const t of document.querySelectorAll('.tabs [role="tab"]'))
      t.addEventListener("click", schedule);
    document.querySelector(".tabs")?.addEventListener("keydown", schedule);
    app.shareLink = () => this.href();
    app.shareState = () => this.values();
    document.body.dataset.share = "ready";
  }

  /** The Swim tab's gait, through its own controls (so its sliders and plots follow). */
  applySwim(v) {
    const swim = this.app.swim;
    if (!swim) {
      for (const name of Object.keys(SWIM_KEYS))
        if (v[name] !== null) this.reject(name, v[name], "this page has no Swim tab");
      return;
    }
    this.swimInitial = { ...swim.gait };
    addSwimExport(this.app);
    addMjcfExports(this.app);
    for (const [name, key] of Object.entries(SWIM_KEYS)) {
      const x = v[name];
      if (x === null) continue;
      if (key === "direction") this.setControl("swim-direction", "value", x);
      else if (key === "rollCompensation") this.setControl("swim-roll", "checked", x);
      else this.setControl(`swim-${key}`, "value", String(x));
      if (swim.gait[key] !== x) this.reject(name, x, "the Swim tab did not take this value");
    }
  }

  setControl(id, prop, value) {
    const el = $(id);
    if (!el || el[prop] === value) return;
    el[prop] = value;
    el.dispatchEvent(new Event("change"));
  }

  reject(name, value, reason) {
    this.rejected.push({ name, value: String(value), reason });
    this.given.delete(name);
  }

  /** Whether the page should start the animation. */
  autoplay() {
    if (this.initial.play !== null) return this.initial.play;
    const poseGiven =
      this.initial.pose !== null || this.given.has("mode1") || this.given.has("mode2");
    return !poseGiven && !window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  }

  /** The current state as schema values. */
  values(overrides = {}) {
    const { kin, pose, player } = this.app;
    const v = Object.fromEntries(PARAMS.map((p) => [p.name, structuredClone(p.default)]));
    v.embed = this.initial.embed;
    v.view = this.initial.view;
    const tab = document.querySelector('.tabs [role="tab"][aria-selected="true"]');
    if (tab) v.tab = tab.id.replace(/^tab-/, "");
    v.design = kin.presetName;
    if (kin.presetName === "custom") {
      const { legs, home } = listsFromSpec(kin.design);
      v.legs = legs;
      v.home = home.map(tidy);
    }
    const limits = kin.limitsUi();
    for (const [name, key] of Object.entries(LIMIT_KEYS)) v[name] = tidy(limits[key]);
    // The limits relative to the nearest preset: the paper's when they are exactly it.
    if (kin.limitsPresetName() === "paper-prototype") {
      v.limits = "paper-prototype";
      const base = kin.limitsPresetUi("paper-prototype");
      v.limitsBase = Object.fromEntries(
        Object.entries(LIMIT_KEYS).map(([name, key]) => [name, tidy(base[key])]),
      );
    }
    v.drive = pose.drive;
    v.pose = this.poseGroup();
    const source = { ypr: pose.ypr, tt: pose.tt, joints: null }[v.pose];
    for (const [k, name] of POSE_GROUPS[v.pose].entries()) {
      v[name] = source ? source[name] : pose.theta[k];
    }
    v.mode1 = String(pose.workingMode[0]);
    v.mode2 = String(pose.workingMode[1]);
    if (v.pose === "joints" && pose.chosen >= 0) v.solution = pose.chosen + 1;
    v.overlay = /** @type {HTMLSelectElement | null} */ ($("overlay"))?.value ?? v.overlay;
    v.mirror = /** @type {HTMLInputElement | null} */ ($("mirror"))?.checked ?? v.mirror;
    v.compare = /** @type {HTMLInputElement | null} */ ($("compare"))?.checked ?? v.compare;
    const camera = this.app.view.cameraState().map((x) => Number(x.toPrecision(12)));
    v.camera = this.app.view.cameraAtHome() || camera.some((x) => Math.abs(x) > 50) ? null : camera;
    v.play = player.playing ? true : null;
    const gait = this.app.swim?.gait;
    for (const [name, key] of Object.entries(SWIM_KEYS)) {
      v[name] = gait && !Object.is(gait[key], this.swimInitial[key]) ? gait[key] : null;
    }
    return { ...v, ...overrides };
  }

  /**
   * Which pose group reproduces the current pose exactly: the joints after direct kinematics;
   * otherwise yaw/pitch/roll or tilt-and-torsion, whichever converts back to the other bit for
   * bit (the one the pose was set with), the drive's own first.
   */
  poseGroup() {
    const { kin, pose } = this.app;
    if (pose.directSolutions) return "joints";
    const yprExact = () =>
      sameNumbers(kin.yprToTt(pose.ypr), pose.tt, ["azimuth", "tilt", "torsion"]);
    const ttExact = () => sameNumbers(kin.ttToYpr(pose.tt), pose.ypr, ["yaw", "pitch", "roll"]);
    if (pose.drive === "tt") return ttExact() || !yprExact() ? "tt" : "ypr";
    return yprExact() || !ttExact() ? "ypr" : "tt";
  }

  href(overrides = {}) {
    const url = new URL(location.href);
    url.search = serializeState(this.values(overrides));
    url.hash = "";
    return url.href;
  }

  syncAddress() {
    this.timer = 0;
    // The pose on screen, paused: reopening the address shows what was seen.
    const href = this.href({ play: null });
    if (href !== location.href) history.replaceState(null, "", href);
  }

  /** The "Copy link" button and the field that shows the link (for when the clipboard is denied). */
  addControls() {
    const actions = document.querySelector(".top-actions");
    if (!actions) return;
    const button = Object.assign(document.createElement("button"), {
      type: "button",
      id: "copy-link",
      textContent: "Copy link",
      title: "Copy a link that reopens this exact state (design, limits, pose, view)",
    });
    const field = Object.assign(document.createElement("input"), {
      type: "text",
      id: "share-link",
      readOnly: true,
      className: "share-link",
      hidden: true,
    });
    field.setAttribute("aria-label", "Link to this state");
    const said = Object.assign(document.createElement("span"), { className: "visually-hidden" });
    said.setAttribute("role", "status");
    button.addEventListener("click", async () => {
      // The link holds the pose on screen: the animation pauses (the link then has no play=1).
      this.app.player.stop();
      const href = this.href();
      field.value = href;
      field.hidden = false;
      history.replaceState(null, "", href);
      try {
        await navigator.clipboard.writeText(href);
        button.textContent = "Link copied";
        said.textContent = "Link copied to the clipboard.";
      } catch {
        // No clipboard (an iframe without permission, an insecure origin): select the text.
        field.focus();
        field.select();
        button.textContent = "Copy the selected link";
        said.textContent = "The link is selected; press Ctrl+C to copy it.";
      }
      setTimeout(() => {
        button.textContent = "Copy link";
      }, 2000);
    });
    actions.append(button, field, said);
  }

  /** Lists the rejected parameters (text nodes only: a parameter never becomes markup). */
  showRejected() {
    const box = document.createElement("div");
    box.id = "share-notice";
    box.className = "share-notice";
    box.setAttribute("role", "alert");
    box.dataset.rejected = this.rejected.map((r) => r.name).join(",");
    box.hidden = this.rejected.length === 0;
    const lines = noticeLines(this.rejected);
    const title = document.createElement("p");
    title.textContent = lines.title;
    const list = document.createElement("ul");
    for (const r of lines.items) {
      const li = document.createElement("li");
      const code = document.createElement("code");
      code.textContent = r.code;
      li.append(code, document.createTextNode(` — ${r.reason}`));
      list.append(li);
    }
    if (lines.more) {
      const li = document.createElement("li");
      li.textContent = `and ${lines.more} more`;
      list.append(li);
    }
    const close = Object.assign(document.createElement("button"), {
      type: "button",
      textContent: "Dismiss",
    });
    close.addEventListener("click", () => {
      box.hidden = true;
    });
    box.append(title, list, close);
    $("status").after(box);
  }
}
