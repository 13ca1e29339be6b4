// @ts-check
// The Compare tab (issue 14 items 2–4): the designs side by side with their cross-sections,
// a sweep of one parameter, and the search for a better design. Its jobs run in workers
// (two for the comparison and the sweep), cancellable, with progress.

import "./explore.css";
import { onTab } from "../tabs.js";
import * as api from "./api.js";
import { ComparePanel } from "./compare.js";
import { OptimizePanel } from "./optimize.js";
import { Pool } from "./pool.js";
import { SweepPanel } from "./sweep.js";

export async function setupExplore(app) {
  const root = document.getElementById("compare-root");
  const catalog = await api.load();
  const compare = new ComparePanel(app, root, new Pool(2));
  const sweep = new SweepPanel(app, root, new Pool(2), catalog, compare.store);
  // The saved designs are bases of the sweep too: its choice follows them.
  const onSaved = compare.store.onChange;
  compare.store.onChange = () => {
    onSaved();
    sweep.refreshBases();
  };
  new OptimizePanel(app, root, new Pool(1), catalog);
  // Opening the tab compares the designs (again when the limits, the custom design or the
  // saved designs changed).
  onTab((id) => {
    if (id !== "tab-compare") return;
    compare.refresh();
    if (sweep.el.from.value === "") sweep.resetRange();
  });
  return { compare, sweep };
}
