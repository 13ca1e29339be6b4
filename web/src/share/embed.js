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

/** The "open the full page" link of embed mode (same state, without embed/view). */
export function addFullPageLink(hrefOf) {
  const bar = document.createElement("p");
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
  document.body.append(bar);
  return refresh;
}
