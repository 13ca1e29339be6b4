// @ts-check
// An accessible tab list (arrow keys move between tabs, as in the WAI-ARIA tabs pattern).

const listeners = [];

/** Calls fn(tabId) whenever a tab is selected. */
export function onTab(fn) {
  listeners.push(fn);
}

export function selectTab(tab) {
  const tabs = [...tab.parentElement.querySelectorAll('[role="tab"]')];
  for (const t of tabs) {
    const on = t === tab;
    t.setAttribute("aria-selected", String(on));
    t.tabIndex = on ? 0 : -1;
  }
  const panes = new Set(tabs.map((t) => t.getAttribute("aria-controls")));
  for (const id of panes)
    document.getElementById(id).hidden = id !== tab.getAttribute("aria-controls");
  document
    .getElementById(tab.getAttribute("aria-controls"))
    .setAttribute("aria-labelledby", tab.id);
  for (const fn of listeners) fn(tab.id);
}

export function setupTabs() {
  const tabs = [
    .../** @type {NodeListOf<HTMLElement>} */ (document.querySelectorAll('.tabs [role="tab"]')),
  ];
  tabs.forEach((tab, k) => {
    tab.addEventListener("click", () => selectTab(tab));
    tab.addEventListener("keydown", (/** @type {KeyboardEvent} */ e) => {
      const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
      if (!step) return;
      const next = tabs[(k + step + tabs.length) % tabs.length];
      next.focus();
      selectTab(next);
    });
  });
}
