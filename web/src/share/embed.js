// @ts-check
// Embed mode (?embed=1: minimal chrome for an iframe in course notes) and single views
// (?view=vertebra | polar | workspace | joints: one view filling its box). Layout lives in
// share.css (a stylesheet file: no inline styles, for a strict CSP); this module sets the classes,
// adds the "open the full page" link and keeps the 3D views from trapping the host page's scroll.

/** Classes on <html>, set before the views are built so they size to the final layout. */
export function applyEmbedClasses(values) {
  const root = document.documentElement;
  root.classList.toggle("embed", values.embed);
  for (const v of ["vertebra", "polar", "workspace", "joints"]) {
    root.classList.toggle(`view-${v}`, values.view === v);
  }
  root.classList.toggle("single-view", values.view !== "all");
  // Embed mode and single views fit their frame with no scrolling (share.css, `.fit`).
  root.classList.toggle("fit", values.embed || values.view !== "all");
  // Where the whole page is not shown, say so in the title (read by screen readers in an iframe).
  if (values.view !== "all") document.title = `${document.title} — ${values.view} view`;
}

/**
 * In embed mode the 3D views zoom on Ctrl/⌘ + wheel only: a plain wheel scrolls the course page
 * instead of being swallowed by the iframe (OrbitControls would preventDefault it). The listener
 * runs in the capture phase on the canvas' box, before OrbitControls' listener on the canvas.
 */
export function releaseWheel(box) {
  box.addEventListener(
    "wheel",
    (e) => {
      if (!e.ctrlKey && !e.metaKey) e.stopPropagation();
    },
    { capture: true },
  );
  box.title = "Drag to orbit; Ctrl + scroll to zoom";
}

/**
 * The compact bar's extra controls where the page fits a frame: a "Pose" toggle that opens the
 * sliders in a strip over the views, and a full-screen button.
 */
export function addFitControls() {
  const actions = document.querySelector(".top-actions");
  if (!actions) return;
  const pose = Object.assign(document.createElement("button"), {
    type: "button",
    id: "pose-strip",
    textContent: "Pose ▾",
    title: "Show or hide the pose sliders",
  });
  pose.setAttribute("aria-expanded", "false");
  pose.setAttribute("aria-controls", "drive-panel");
  pose.addEventListener("click", () => {
    const open = document.documentElement.classList.toggle("pose-open");
    pose.setAttribute("aria-expanded", String(open));
    pose.textContent = open ? "Pose ▴" : "Pose ▾";
  });
  actions.append(pose);
  actions.append(fullScreenButton());
}

/** A button that puts the page in full screen (and back); hidden where that is not allowed. */
export function fullScreenButton() {
  const b = Object.assign(document.createElement("button"), {
    type: "button",
    id: "full-screen",
    textContent: "Full screen",
    title: "Show the page in full screen (again to leave)",
  });
  b.setAttribute("aria-label", "Full screen");
  b.hidden = !document.fullscreenEnabled;
  b.addEventListener("click", async () => {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else await document.documentElement.requestFullscreen();
    } catch {
      b.title = "Full screen is not allowed here";
    }
  });
  return b;
}

/** The "open the full page" link of embed mode (same state, without embed/view), in the bar. */
export function addFullPageLink(hrefOf) {
  const bar = document.createElement("span");
  bar.className = "embed-bar";
  const a = document.createElement("a");
  a.id = "open-full";
  a.target = "_blank";
  a.rel = "noopener";
  a.textContent = "Open the full page ↗";
  const refresh = () => {
    a.href = hrefOf();
  };
  a.addEventListener("focus", refresh);
  a.addEventListener("pointerenter", refresh);
  refresh();
  bar.append(a);
  (document.querySelector(".top") ?? document.body).append(bar);
  return refresh;
}
