// @ts-check
// The full workspace (Fig. 18) in a module worker, one slice at a time, so the page never
// freezes. Messages in: {type: "compute", id, design, limits, options} and
// {type: "export", id, surface, format}; out: progress, done (with meshes), export, error.

import { loadKinematics, sliceBuffers } from "./kinematics.js";
import { objText, stlText } from "./meshtext.js";

let job = null;
let current = 0;

const yieldToMessages = () => new Promise((resolve) => setTimeout(resolve, 0));

async function compute({ id, design, limits, options }) {
  current = id;
  const kin = await loadKinematics();
  kin.useDesign(design);
  kin.limits = limits;
  job?.free();
  job = kin.workspaceJob(options);
  const started = performance.now();
  while (job.step()) {
    postMessage({ type: "progress", id, ...job.progress() });
    await yieldToMessages();
    if (current !== id) return; // a newer request replaced this one
  }
  const result = job.result();
  const surfaces = { workspace: job.mesh("workspace"), joints: job.mesh("joints") };
  postMessage({ type: "done", id, result, surfaces, ms: performance.now() - started }, [
    ...Object.values(surfaces).flatMap((m) => [m.positions.buffer, m.indices.buffer]),
    ...sliceBuffers(result.slices),
  ]);
}

self.onmessage = async ({ data }) => {
  try {
    if (data.type === "compute") await compute(data);
    else if (data.type === "export") {
      // In degrees, like the page, the CSV and the JSON.
      const mesh = job.meshDeg(data.surface);
      const text =
        data.format === "stl" ? stlText(mesh, `vertebra_${data.surface}`) : objText(mesh);
      postMessage({ type: "export", id: data.id, text });
    }
  } catch (error) {
    postMessage({ type: "error", id: data.id, message: String(error?.message ?? error) });
  }
};
