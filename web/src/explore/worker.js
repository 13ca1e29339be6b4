// @ts-check
// The explorations' worker: one design per call (a row of the comparison, a step of a sweep),
// each posted at once; the search whole, its progress posted after every iteration. The page
// cancels a job by terminating the worker (pool.js). Messages in: {type: "metrics", id,
// designs: [{name, design, limits?}], limits (for a design without its own), options},
// {type: "sweep", id, design, limits, param, steps: [[index, value]], options},
// {type: "optimize", id, design, limits, spec, options};
// out: row, point, step, found, done, error.

import * as api from "./api.js";

self.onmessage = async ({ data }) => {
  const { id } = data;
  try {
    await api.load();
    if (data.type === "metrics") {
      data.designs.forEach(({ name, design, limits }, index) => {
        const metrics = api.designMetrics(design, limits ?? data.limits, data.options);
        postMessage({ type: "row", id, index, name, metrics });
      });
    } else if (data.type === "sweep") {
      for (const [index, value] of data.steps) {
        const point = api.sweepPoint(data.design, data.limits, data.param, value, data.options);
        postMessage({ type: "point", id, index, point });
      }
    } else if (data.type === "optimize") {
      const onStep = (step) => {
        postMessage({ type: "step", id, step });
      };
      const found = api.optimizeDesign(data.design, data.limits, data.spec, data.options, onStep);
      postMessage({ type: "found", id, found });
    }
    postMessage({ type: "done", id });
  } catch (error) {
    postMessage({ type: "error", id, message: String(error?.message ?? error) });
  }
};
