// @ts-check
// The full workspace (Fig. 18) in a module worker, so the page never freezes. A request runs
// its stages in order (a coarse preview, then the paper's resolution), each posted when done;
// slices are computed in batches of about 8 ms, and between batches the worker yields through a
// MessageChannel (no timer clamping), so a newer request cancels the running one within a batch.
// Messages in: {type: "compute", id, design, limits, stages: [{quality, options}], surfaces}
// (the surface on screen first) and {type: "export", id, surface, format}; out: progress (at
// most once per batch), done (one per stage: the result and the first surface's mesh with its
// normals), mesh (the other surface), export, error; bulk arrays are transferred, not copied.

import { vertexNormals } from "./explore/mesh.js";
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

const SURFACES = ["workspace", "joints"];

async function compute({ id, design, limits, stages, surfaces = SURFACES }) {
  current = id;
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
    // The paper's resolution: the result, each mesh and its normals take tens of ms each;
    // a newer request is looked at between them.
    const cancelled = async () => {
      if (quality !== "full") return false;
      await yieldToMessages();
      return current !== id;
    };
    if (await cancelled()) {
      job.free();
      return;
    }
    const result = job.result();
    // The surface on screen first (`surfaces[0]`), the other one in its own message.
    const [first, ...rest] = surfaces;
    const mesh = (name) => {
      const m = job.mesh(name);
      return { ...m, normals: vertexNormals(m.positions, m.indices) };
    };
    const meshBuffers = (m) => [m.positions.buffer, m.indices.buffer, m.normals.buffer];
    if (await cancelled()) {
      job.free();
      return;
    }
    const firstMesh = mesh(first);
    const ms = performance.now() - started;
    postMessage({ type: "done", id, quality, result, surfaces: { [first]: firstMesh }, ms }, [
      ...meshBuffers(firstMesh),
      ...sliceBuffers(result.slices),
    ]);
    for (const name of rest) {
      if (quality === "full") {
        await yieldToMessages();
        if (current !== id) break;
      }
      const m = mesh(name);
      postMessage({ type: "mesh", id, quality, surface: name, mesh: m }, meshBuffers(m));
    }
    if (quality === "full" && current === id) {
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
