// What a strict TypeScript user writes against the node package: defaults and validated
// objects have every field (no `| undefined`), empty result fields are null, catalogues are
// the unions they name. Type-checked only (scripts/typecheck.sh), never run.
import type * as V from "../../binding/pkg-node/vertebra.js";

declare const v: typeof V;

const design = v.presetDesign("parallel-actuators");
const limits = v.defaultLimits();
const cone: number = limits.coneLimit + v.validateLimits({}).baseClearance;
const prototype: number = v.paperPrototypeLimits().kneeConeRotation;
const rays: number = v.defaultWorkspaceOptions().rays;
const frequency: number = v.defaultGait().frequency + v.defaultBody().vertebrae;
const ws = v.computeWorkspace(design, limits, { rays: 24 });
const step: number = ws.options.torsionStep;
const progress = new v.Workspace(design, limits).progress();
const torsion: number | null = progress.torsion;
const metric: V.Metric = v.exploreCatalog().metrics[0];
const ranges = v.designMetrics(design, limits).jointRanges;
const theta3: [number, number] | undefined = ranges?.[2];
const tail: number | null = v.swim(design, limits).report.maxTailAmplitude;
const cond: number | null = v.jacobians(
  design,
  limits,
  { yaw: 0.8, pitch: 0, roll: 0 },
  [0, 0, 0.8],
).condA;
{
  using handle = v.Design.preset("parallel-axes");
  handle.spec();
}
export const used = [cone, prototype, rays, frequency, step, torsion, metric, theta3, tail, cond];
