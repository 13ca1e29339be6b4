// @ts-check
// MuJoCo downloads (issue 15): the vertebra's MJCF in the Design & limits tab, the eel's MJCF and
// its actuator targets (CSV) in the Swim tab. The core writes the files (through the facade);
// the parameters and the page link are in their leading comment.

import { download } from "../controls.js";

const button = (id, text, title, onClick) => {
  const b = Object.assign(document.createElement("button"), {
    type: "button",
    id,
    textContent: text,
    title,
  });
  b.addEventListener("click", onClick);
  return b;
};

/**
 * Adds "Download MJCF" under the design panel and the eel downloads to the Swim tab's controls.
 * @param {import("../main.js").App} app
 */
export function addMjcfExports(app) {
  const note = (what) => `${what}; design ${app.kin.presetName}; page ${app.shareLink?.() ?? ""}`;
  const designPane = document.getElementById("design-gui");
  if (designPane && !document.getElementById("design-export-mjcf")) {
    const row = Object.assign(document.createElement("div"), { className: "plot-controls" });
    row.append(
      button(
        "design-export-mjcf",
        "Download MJCF",
        "This vertebra as a MuJoCo model: closed loops, actuators theta1..3, home as qpos0",
        () =>
          download(
            `vertebra-${app.kin.presetName}.xml`,
            app.kin.mjcf(note("vertebra page")),
            "application/xml",
          ),
      ),
    );
    designPane.after(row);
  }
  const swimRow = document.querySelector("#swim-root .plot-controls");
  if (swimRow && !document.getElementById("swim-export-mjcf")) {
    const gait = () => ({ ...app.swim.gait });
    swimRow.append(
      button(
        "swim-export-mjcf",
        "Download eel MJCF",
        "The whole eel as a MuJoCo model in water: actuators v{k}_theta{i}",
        () =>
          download(
            "vertebra-eel.xml",
            app.swim.swimmer.mjcf(gait(), note("vertebra page, eel")),
            "application/xml",
          ),
      ),
      button(
        "swim-export-ctrl",
        "Actuator CSV",
        "The eel model's actuator targets over three cycles of this gait (radians)",
        () =>
          download(
            `vertebra-eel-ctrl-f${app.swim.gait.frequency}.csv`,
            app.swim.swimmer.ctrlCsv(gait(), note("vertebra page, eel actuator targets")),
            "text/csv",
          ),
      ),
    );
  }
}
