// @ts-check
// The Swim tab's time series as CSV (issue 7): one row per sample and vertebra over one gait
// cycle, as the tab computes it (Swimmer.cycle), with the parameters that regenerate it in a
// leading comment (design, limits, gait, body, samples and the page link).

import { download } from "../controls.js";

const HEADER = "time_s,vertebra,theta1_deg,theta2_deg,theta3_deg,valid,boundary_distance_deg";

/** The CSV text of a cycle ({n, times, theta, valid, boundaryDistance}) with its parameters. */
export function swimCsv(cycle, params) {
  const lines = [
    `# vertebra swim time series, one gait cycle (Chablat 2008, Figs. 1-2); joints in the home working mode, degrees (empty: a leg cannot reach); parameters: ${JSON.stringify(params)}`,
    HEADER,
  ];
  const cell = (x) => (Number.isFinite(x) ? String(x) : "");
  cycle.times.forEach((t, i) => {
    for (let k = 0; k < cycle.n; k++) {
      const j = 3 * (i * cycle.n + k);
      lines.push(
        [
          String(t),
          String(k + 1),
          cell(cycle.theta[j]),
          cell(cycle.theta[j + 1]),
          cell(cycle.theta[j + 2]),
          String(cycle.valid[i * cycle.n + k]),
          cell(cycle.boundaryDistance[i * cycle.n + k]),
        ].join(","),
      );
    }
  });
  return `${lines.join("\n")}\n`;
}

/**
 * Adds "Export CSV" to the Swim tab's first control row.
 * @param {import("../main.js").App} app
 */
export function addSwimExport(app) {
  const row = document.querySelector("#swim-root .plot-controls");
  if (!row || document.getElementById("swim-export-csv")) return;
  const button = Object.assign(document.createElement("button"), {
    type: "button",
    id: "swim-export-csv",
    textContent: "Export CSV",
    title: "One gait cycle: every vertebra's joints, validity and distance to the boundary",
  });
  button.addEventListener("click", () => {
    const { kin, swim } = app;
    const samples = 60;
    // Computed now for the current gait (the tab recomputes its own cycle 120 ms after a change).
    const cycle = swim.swimmer.cycle({ ...swim.gait }, samples);
    const params = {
      design: kin.presetName,
      designSpec: kin.design,
      limits: kin.limitsUi(),
      gait: { ...swim.gait },
      body: swim.swimmer.body,
      samples,
      period_s: cycle.period,
      link: app.shareLink?.(),
    };
    download(`vertebra-swim-f${swim.gait.frequency}.csv`, swimCsv(cycle, params), "text/csv");
  });
  row.append(button);
}
