// @ts-check
// The page's one facade over the wasm core, split by concern (no three.js anywhere in it, so
// the workspace worker imports it whole):
// - kinematics/wasm.js: loading the wasm, and units (degrees ↔ radians, limits and gait in UI units);
// - kinematics/poses.js: the design and its poses (`Kinematics`), the nearest-solution choice;
// - kinematics/workspace.js: slices, torsion maps, loci, the full sweep (`WorkspaceJob`);
// - kinematics/swim.js: the swimming eel (`Swimmer`).
// The three.js adapters (core arrays → Vector3 / Matrix4) are three-adapters.js, beside scene.js.

export { Kinematics, LIMITS_PRESETS, loadKinematics } from "./kinematics/poses.js";
export { Swimmer } from "./kinematics/swim.js";
export {
  gaitFromUi,
  gaitToUi,
  limitsFromUi,
  limitsToUi,
  toDeg,
  toRad,
} from "./kinematics/wasm.js";
export { LIVE_SLICE_OPTIONS, sliceBuffers, WorkspaceJob } from "./kinematics/workspace.js";
