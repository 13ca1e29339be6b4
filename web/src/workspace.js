// @ts-check
// The full workspace: computed in the worker (progress bar), shown as the 3D workspace (Fig. 18)
// and the joint space (Fig. 21), with the joint ranges and the downloads.

import { download, fillList, fmt } from "./controls.js";
import { placeSpaceView, STAGES, setupLiveSlot } from "./explore/live.js";
import { DISPLAY_SAMPLES, meshSummary } from "./explore/mesh.js";
import { toRad } from "./kinematics/wasm.js";
import { stlWithParams } from "./share/export.js";
import { SpaceView } from "./space.js";
import { onTab } from "./tabs.js";

const $ = (id) => document.getElementById(id);
/**
 * How long a dragged value must stay still (no input) to count as at rest (ms): three of the
 * recent gaps between its inputs (a pointer sends one a frame, 16 ms, while it moves), at least
 * 60 ms and at most 200 ms, so the paper's resolution starts soon after the pointer stops
 * without starting between the inputs of a slow or loaded machine's drag.
 */
const REST_MS = { min: 60, max: 200, gaps: 3 };
/** The progress bar (index.html). */
const progressBar = () => /** @type {HTMLProgressElement} */ ($("workspace-progress"));

const EXPLAIN = {
  workspace:
    "The workspace without collisions (Fig. 18): every torsion slice's boundary stacked at its torsion ψ, axes (tilt·cos φ, tilt·sin φ, ψ) in degrees through the origin (x red, y green, z blue). The dark ring is the current torsion's slice, the orange ball the current pose. Computed as in the paper's algorithm: from ψ = 0 up and down by 1°, each slice's rays cast from the previous slice's centroid.",
  joints:
    "The joint space (Fig. 21): the workspace boundary mapped through the inverse kinematics (home working mode), axes θ₁, θ₂, θ₃ − home in degrees. The orange ball is the current joints. The paper reports θ₁, θ₂ ∈ [−17°, 38°], θ₃ ∈ [−35°, 35°] for its prototype's (unpublished) limits; the ranges below are for the limits set here.",
};

export class WorkspacePanel {
  /** @param {import("./main.js").App} app */
  constructor(app) {
    this.app = app;
    this.view = new SpaceView(/** @type {HTMLCanvasElement} */ ($("space-canvas")));
    this.surface = "workspace";
    this.request = 0;
    /** The latest mesh of each surface: {mesh, quality, id}. */
    this.surfaces = {};
    this.pendingExports = new Map();
    this.worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
    this.worker.onmessage = ({ data }) => this.message(data);
    this.worker.onerror = (e) => this.fail(e.message ?? "the worker failed");
    // When a new mesh reaches the screen: a mark for the e2e timings (explore.test.mjs).
    this.view.onRender = () => {
      const s = this.shown;
      if (!s || s === this.rendered) return;
      this.rendered = s;
      const detail = { id: s.id, quality: s.quality, requestedAt: this.requestedAt[s.id] };
      performance.mark("vertebra:space-render", { detail });
    };
    this.requestedAt = {};
    /** The gaps between the last live inputs (ms) and the last one's time, for restDelay. */
    this.gaps = [];
    this.lastLive = undefined;
    this.liveSlot = setupLiveSlot((surface) => this.showSurface(surface));
    this.liveSlot.select(this.surface);
    // The cross-section beside it follows every live value (plots.js calls this per slice).
    app.onSection = (frame) => this.liveSlot.drawSection(frame);
    onTab((id) => {
      // The design tab shows the 3D view above its sliders (live.js), the surface last chosen.
      const space = id === "tab-workspace" || id === "tab-joints";
      placeSpaceView(id);
      this.view.show(space || id === "tab-design");
      if (space) this.showSurface(id === "tab-joints" ? "joints" : "workspace");
      else if (id === "tab-design") {
        this.showSurface(this.surface);
        this.liveSlot.shown();
      }
    });
    app.pose.subscribe(() => this.updatePoint());
    for (const format of ["stl", "obj"]) {
      $(`export-${format}`).addEventListener("click", () => this.exportMesh(format));
    }
    $("export-csv").addEventListener("click", () => this.exportCsv());
    const views = /** @type {NodeListOf<HTMLElement>} */ (
      document.querySelectorAll("[data-space-view]")
    );
    for (const b of views)
      b.addEventListener("click", () => this.view.standardView(b.dataset.spaceView));
    $("export-json").addEventListener("click", () => this.exportJson());
  }

  /**
   * Computes the workspace of the current design and limits in the worker (live.js); a running
   * request is cancelled. `live` marks a change still being dragged: only the coarse preview,
   * so the worker does not compete with the drawing for the CPU, and the paper's resolution
   * when the change is finished (onFinish) or the input rests (REST_MS). A finished change
   * whose full workspace is already requested is not recomputed; one whose preview is already
   * shown goes straight to the paper's resolution; a live value already requested (the last
   * one again, as when the change is let go) posts nothing.
   */
  compute({ live = false, resting = false } = {}) {
    const { kin } = this.app;
    const key = JSON.stringify([kin.design, kin.limits]);
    clearTimeout(this.restTimer);
    if (live) this.restTimer = setTimeout(() => this.compute({ resting: true }), this.restDelay());
    // While the value may still move (dragged, or held still), the 3D view draws into its
    // reduced buffer, whatever the mesh's quality: no buffer resized back and forth.
    // A finished change sharpens the view when its full workspace arrives, or now if that is
    // already on screen.
    this.interacting = live || resting;
    // From the first live input on (the 3D view may draw a new pose before a preview comes).
    if (this.interacting) this.view.loop.draft(true, 1500);
    if (!live && key === this.key && this.fullRequested) {
      if (!this.interacting) this.view.loop.draft(false);
      return;
    }
    if (live && key === this.key) return;
    const stages = live ? [STAGES[0]] : key === this.key ? [STAGES[1]] : STAGES;
    this.fullRequested = !live;
    this.key = key;
    this.request += 1;
    this.full = false;
    this.requestedAt = { [this.request]: performance.now() };
    this.params = { design: kin.presetName, designSpec: kin.design, limits: kin.limitsUi() };
    // The link that reopens the page in its state at export time (share/index.js).
    Object.defineProperty(this.params, "link", {
      enumerable: true,
      get: () => this.app.shareLink?.(),
    });
    progressBar().value = 0;
    $("workspace-progress-text").textContent = "computing…";
    document.body.dataset.workspace = "computing";
    this.worker.postMessage({
      type: "compute",
      id: this.request,
      design: kin.design,
      limits: kin.limits,
      stages,
      samples: DISPLAY_SAMPLES,
    });
  }

  /** The rest delay (REST_MS) from the gaps between the last live inputs. */
  restDelay() {
    const now = performance.now();
    const gaps = this.gaps;
    if (this.lastLive !== undefined && now - this.lastLive < REST_MS.max)
      gaps.push(now - this.lastLive);
    if (gaps.length > 8) gaps.shift();
    this.lastLive = now;
    const sorted = [...gaps].sort((a, b) => a - b);
    const gap = sorted[Math.floor(sorted.length / 2)] ?? 0;
    return Math.min(Math.max(REST_MS.gaps * gap, REST_MS.min), REST_MS.max);
  }

  message(data) {
    if (data.id !== this.request) return;
    if (data.type === "progress") {
      const f = Math.min(data.slices / Math.max(data.maxSlices, 1), 1);
      // The sweep stops early at the workspace's torsion limits; show slices done.
      progressBar().value = data.quality === "full" ? f : 0;
      $("workspace-progress-text").textContent =
        `${data.quality === "full" ? "" : "preview: "}${data.slices} slices${data.torsion === null ? "" : `, at ψ = ${fmt(data.torsion)}°`}`;
    } else if (data.type === "done") {
      const full = data.quality === "full";
      this.result = data.result;
      this.full = full;
      for (const [name, mesh] of Object.entries(data.surfaces))
        this.surfaces[name] = { mesh, quality: data.quality, id: data.id, ms: data.ms };
      const r = data.result.torsionRange;
      progressBar().value = full ? 1 : 0;
      $("workspace-progress-text").textContent =
        (full
          ? `${data.result.slices.length} slices in ${(data.ms / 1000).toFixed(2)} s`
          : `preview (${data.result.slices.length} slices), refining…`) +
        (r ? `, torsion ψ ∈ [${fmt(r[0])}°, ${fmt(r[1])}°]` : "");
      this.renderRanges();
      this.showSurface(this.surface);
      if (!full) {
        document.body.dataset.workspace = "preview";
        return;
      }
      // The rest of the page (the slices traced from the new centres, the Swim plot's ranges)
      // after the frame that draws the surface, not before it; "done" once all is current.
      requestAnimationFrame(() =>
        setTimeout(() => {
          if (data.id !== this.request) return; // a newer request brings its own
          this.app.onWorkspace?.(data.result);
          document.body.dataset.workspace = "done";
        }),
      );
    } else if (data.type === "export") {
      this.pendingExports.get(data.id)?.(data.text);
      this.pendingExports.delete(data.id);
    } else if (data.type === "error") {
      this.fail(data.message);
    }
  }

  fail(message) {
    $("workspace-progress-text").textContent = `failed: ${message}`;
    document.body.dataset.workspace = "failed";
  }

  showSurface(surface) {
    const changed = surface !== this.surface;
    this.surface = surface;
    this.liveSlot.select(surface);
    $("space-explain").textContent = EXPLAIN[surface];
    const shown = this.surfaces[surface];
    if (!shown || !this.view.visible) return;
    if (shown === this.shown && !changed) return;
    this.shown = shown;
    this.view.setMesh(shown.mesh, changed, surface, {
      live: shown.quality !== "full",
      draft: this.interacting,
    });
    this.view.canvas.dataset.mesh = JSON.stringify({
      surface,
      quality: shown.quality,
      id: shown.id,
      // The box three.js computed for the surface (no second pass over the positions).
      ...meshSummary(
        shown.mesh,
        this.view.surface.visible ? this.view.surface.geometry.boundingBox : null,
      ),
    });
    // The mesh handed to three.js (drawn at the next frame), for the e2e timings.
    performance.mark("vertebra:space-set", {
      detail: {
        id: shown.id,
        quality: shown.quality,
        requestedAt: this.requestedAt[shown.id],
        workerMs: shown.ms,
      },
    });
    this.updatePoint();
  }

  updatePoint() {
    const { pose } = this.app;
    if (!this.result || !this.view.visible) return;
    if (this.surface === "workspace") {
      const { azimuth, tilt, torsion } = pose.tt;
      const a = toRad(azimuth);
      const ring = this.app.liveSlice?.();
      this.view.setPoint(
        [tilt * Math.cos(a), tilt * Math.sin(a), torsion],
        ring ? ring.points.flatMap((p) => [p.x, p.y, ring.torsion]) : null,
      );
    } else {
      const h = this.result.homeJoints;
      this.view.setPoint(pose.theta.map((t, i) => wrapDeg(t - h[i])));
    }
  }

  renderRanges() {
    const r = this.result;
    const span = (p) => (p ? `[${fmt(p[0])}°, ${fmt(p[1])}°]` : "—");
    const rows = [["torsion ψ", span(r.torsionRange)]];
    if (r.jointRanges) {
      ["θ₁", "θ₂", "θ₃"].forEach((name, i) => {
        rows.push([name, span(r.jointRanges[i])]);
      });
      rows.push(["θ₃ − home", span(r.jointRangesFromHome?.[2])]);
    }
    fillList($("joint-ranges"), rows);
    $("joint-ranges").dataset.ranges = JSON.stringify({
      torsion: r.torsionRange,
      joints: r.jointRanges,
    });
  }

  async exportMesh(format) {
    if (!this.full) return;
    const id = this.request;
    const text = await new Promise((resolve) => {
      this.pendingExports.set(id, resolve);
      this.worker.postMessage({ type: "export", id, surface: this.surface, format });
    });
    // Every download says its unit: degrees, like the page, the CSV and the JSON.
    const params = { units: UNITS[this.surface], ...this.params };
    const header =
      format === "obj"
        ? `# vertebra ${this.surface} surface (units: degrees), parameters: ${JSON.stringify(params)}\n`
        : "";
    const body = format === "stl" ? stlWithParams(text, params) : text;
    download(`vertebra-${this.surface}.${format}`, header + body, `model/${format}`);
  }

  exportCsv() {
    if (!this.full) return;
    const lines = [
      `# vertebra workspace boundary (Chablat 2008, Figs. 18-21), degrees; parameters: ${JSON.stringify(this.params)}`,
      "torsion_deg,ray,azimuth_deg,tilt_deg,x_deg,y_deg,bound_by,theta1_deg,theta2_deg,theta3_deg",
    ];
    const names = this.result.constraintNames;
    for (const s of this.result.slices) {
      for (let k = 0; k < s.x.length; k++) {
        const bound = s.boundBy[k] === 255 ? "" : names[s.boundBy[k]];
        const row = [s.torsion, k, s.azimuth[k], s.tilt[k], s.x[k], s.y[k], bound];
        row.push(...s.joints.subarray(3 * k, 3 * k + 3));
        lines.push(row.map((v) => (typeof v === "number" ? +v.toFixed(6) : v)).join(","));
      }
    }
    download("vertebra-workspace.csv", `${lines.join("\n")}\n`, "text/csv");
  }

  exportJson() {
    if (!this.full) return;
    const { slices, constraintNames: names, ...summary } = this.result;
    const json = {
      about: "vertebra workspace boundary (Chablat 2008, Figs. 18-21); angles in degrees",
      parameters: this.params,
      ...summary,
      slices: slices.map((s) => ({
        torsion: s.torsion,
        center: s.center,
        starShaped: s.starShaped,
        azimuth: Array.from(s.azimuth),
        tilt: Array.from(s.tilt),
        boundBy: Array.from(s.boundBy, (c) => (c === 255 ? null : names[c])),
        joints: Array.from(s.joints),
      })),
    };
    download("vertebra-workspace.json", JSON.stringify(json), "application/json");
  }
}

/** The axes of each surface, written in the downloads (degrees everywhere). */
const UNITS = {
  workspace: "units: degrees; x = tilt·cos(azimuth), y = tilt·sin(azimuth), z = torsion",
  joints: "units: degrees; x = θ1 − home, y = θ2 − home, z = θ3 − home",
};

const wrapDeg = (d) => ((((d + 180) % 360) + 360) % 360) - 180;
