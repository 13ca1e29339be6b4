// @ts-check
// Bootstraps the page: loads the wasm core, builds the views, wires the controls.

import { setupDesignPanel } from "./design.js";
import { setupExplore } from "./explore/index.js";
import { setupFigures } from "./figures.js";
import { loadKinematics } from "./kinematics.js";
import { Player } from "./player.js";
import { setupPlots } from "./plots.js";
import { PoseController } from "./pose.js";
import { VertebraView } from "./scene.js";
import { startShare } from "./share/index.js";
import { setupSwim } from "./swim/index.js";
import { WorkspacePanel } from "./workspace.js";
import "./layout.css";

/**
 * What the page's modules share: main.js builds it, the panels add their hooks.
 * @typedef {object} App
 * @property {import("./kinematics.js").Kinematics} kin
 * @property {VertebraView} view
 * @property {PoseController} pose
 * @property {Player} player
 * @property {ReturnType<typeof setupSwim>} [swim]
 * @property {ReturnType<import("./kinematics.js").WorkspaceJob["result"]> | null} [workspaceResult]
 *   the worker's last full workspace
 * @property {(result: ReturnType<import("./kinematics.js").WorkspaceJob["result"]>) => void} [onWorkspace]
 * @property {() => (import("./kinematics/workspace.js").SliceUi | null)} [liveSlice]
 * @property {import("./polar.js").PolarPlot} [polar]
 * @property {(frame: object) => void} [onSection] the current cross-section, for the design pane
 * @property {(name: string) => void} [setLimitsPreset]
 * @property {() => string} [shareLink]
 * @property {() => object} [shareState]
 * @property {(designSpec: import("vertebra-wasm").DesignSpec, coreLimits: import("vertebra-wasm").Limits) => void} [loadDesign]
 *   loads a design and limits from elsewhere (a sweep point, the search's result)
 * @property {(name?: string) => string} [saveDesign]
 *   saves the design and limits under `name` (a free one when none), returns the status line
 */

const $ = (id) => document.getElementById(id);

async function start() {
  const status = $("status");
  const kin = await loadKinematics();
  // Design and limits from the URL first: the views and the design panel read them from kin.
  const share = startShare(kin);
  document.body.dataset.wasmMs = performance.now().toFixed(0);
  const view = new VertebraView(
    /** @type {HTMLCanvasElement} */ ($("vertebra-canvas")),
    $("hover-label"),
  );
  view.setDesign(kin.geometry(kin.homeYpr(), [0, 0, kin.homeYpr().yaw]));
  const pose = new PoseController(kin, view, {
    sliders: $("sliders"),
    driveExplain: $("drive-explain"),
    solutionList: $("solution-list"),
    solutionsLegend: $("solutions-legend"),
    readouts: $("readouts"),
    violations: $("violations"),
    singularBanner: $("singular-banner"),
  });
  pose.setDrive("ypr");

  const drives = /** @type {NodeListOf<HTMLInputElement>} */ (
    document.querySelectorAll('input[name="drive"]')
  );
  for (const radio of drives) {
    radio.addEventListener("change", () => pose.setDrive(radio.value));
  }
  $("reset-view").addEventListener("click", () => view.resetView());
  $("home-pose").addEventListener("click", () => {
    player.stop();
    pose.home();
  });

  const player = new Player(kin, pose, $("play"));
  pose.onUserInput = () => player.stop();

  /** @type {App} */
  const app = { kin, view, pose, player };
  const plots = setupPlots(app);
  const workspace = new WorkspacePanel(app);
  setupDesignPanel(app, {
    // While a value is dragged: the pose, the current slice (≈ 1 ms) and the workspace follow.
    onLive(kind) {
      // The 3D workspace and joint space follow: a coarse preview, then the paper's resolution
      // (first, so the worker computes while the page does the rest).
      workspace.compute({ live: true });
      // The vertebra is drawn into a reduced buffer until the value rests (render-loop.js).
      view.loop.draft(true);
      if (kind === "design") {
        app.workspaceResult = null;
        view.setDesign(kin.geometry(kin.homeYpr(), [0, 0, kin.homeYpr().yaw]));
        pose.home();
      } else {
        pose.refresh();
      }
      plots.update(true);
    },
    // When the change is finished: the full workspace, unless already requested for it.
    onFinish: () => {
      view.loop.draft(false);
      workspace.compute();
    },
  });
  workspace.compute();
  app.swim = setupSwim(app);
  // One animation at a time: Play pauses the eel, the eel's Play (or its tab) pauses Play.
  player.onStart.push(() => app.swim?.pause());
  app.swim.onStart = () => player.stop();
  setupFigures(app, $("figures"));
  // The Compare tab: the designs side by side, a sweep, the search (web/src/explore/).
  await setupExplore(app);
  // The rest of the URL state: pose, solution, tab, plot options; "Copy link".
  share.attach(app);

  status.textContent = "Ready.";
  status.dataset.ready = "true";
  document.body.dataset.ready = "true";
  // Time from navigation start to interactive, for the e2e measurement.
  document.body.dataset.readyMs = performance.now().toFixed(0);
  // Move on open unless the visitor prefers reduced motion or the link gives a pose.
  // (Not under the Swim tab: the eel swims there, one animation at a time.)
  if (share.autoplay() && !app.swim?.state.visible) player.start();
  return app;
}

start().catch((error) => {
  const status = $("status");
  status.textContent = `The page could not start: ${error.message ?? error}`;
  status.classList.add("bad");
  throw error;
});
