// @ts-check
// The full workspace (Fig. 18) in a module worker, so the page never freezes. A request runs
// its stages in order (a coarse preview, then the paper's resolution), each posted when done;
// slices are computed in batches of about 8 ms, and between batches the worker yields through a
// MessageChannel (no timer clamping), so a newer request cancels the running one within a batch.
// Messages in: {type: "compute", id, design, limits, stages: [{quality, options}], samples}
// (the points per slice of the displayed surfaces) and {type: "export", id, surface, format};
// out: progress (at most once per batch), done (one per stage: the result and both surfaces'
// display meshes with their normals), export, error; bulk arrays are transferred, not copied.
// The downloads (export) are the core's meshes at every ray of the last paper-resolution job.

import { DISPLAY_SAMPLES } from "./explore/mesh.js";
import { loadKinematics, sliceBuffers } from "./kinematics.js";
import { objText, stlText } from "./meshtext.js";

/** The last finished paper-resolution job (for the CAD exports). */
let finished = null;
/** The newest request: older loops stop at their next yield. */
let current = 0;

/** How long one batch of slices may run before the worker looks at its messages. */
const BATCH_MS = 8;

// A zero-delay yield: a message to ourselves is queued behind any request already posted.
const channel = new MessageChannel();
const waiting = [];
channel.port1.onmessage = () => waiting.shift()?.();
const yieldToMessages = () =>
  new Promise((resolve) => {
    waiting.push(resolve);
    channel.port2.postMessage(0);
  });

async function compute({ id, design, limits, stages, samples = DISPLAY_SAMPLES }) {
  current = id;
  // Requests posted in the same task as this one (a change finished right after its last
  // live value): only the newest runs.
  await yieldToMessages();
  if (current !== id) return;
  const kin = await loadKinematics();
  kin.useDesign(design);
  kin.limits = limits;
  for (const { quality, options } of stages) {
    const job = kin.workspaceJob(options);
    const started = performance.now();
    let batch = started;
    let more = true;
    while (more) {
      more = job.step();
      if (more && performance.now() - batch >= BATCH_MS) {
        postMessage({ type: "progress", id, quality, ...job.progress() });
        await yieldToMessages();
        if (current !== id) {
          job.free(); // a newer request replaced this one
          return;
        }
        batch = performance.now();
      }
    }
    // The result and both displayed surfaces, the core's meshes at `samples` points per slice
    // (degrees, Float32 positions and normals, ready for WebGL), posted together.
    const result = job.result();
    const surfaces = job.displayMeshes(samples);
    const ms = performance.now() - started;
    const buffers = Object.values(surfaces).flatMap((m) => [
      m.positions.buffer,
      m.indices.buffer,
      m.normals.buffer,
    ]);
    postMessage({ type: "done", id, quality, result, surfaces, ms }, [
      ...buffers,
      ...sliceBuffers(result.slices),
    ]);
    if (quality === "full") {
      finished?.free();
      finished = job;
    } else job.free();
    // Let a request posted meanwhile cancel the next stage before it starts.
    await yieldToMessages();
    if (current !== id) return;
  }
}

self.onmessage = async ({ data }) => {
  try {
    if (data.type === "compute") await compute(data);
    else if (data.type === "export") {
      if (!finished) throw new Error("no workspace computed yet");
      // In degrees, like the page, the CSV and the JSON.
      const mesh = finished.meshDeg(data.surface);
      const text =
        data.format === "stl" ? stlText(mesh, `vertebra_${data.surface}`) : objText(mesh);
      postMessage({ type: "export", id: data.id, text });
    }
  } catch (error) {
    postMessage({ type: "error", id: data.id, message: String(error?.message ?? error) });
  }
};
