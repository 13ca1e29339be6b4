// @ts-check
// Labelled slider + number pairs (keyboard operable; the number box accepts typed values).

/** x with `digits` decimals; never "-0.00" (a value that rounds to zero is written 0.00). */
const fmt = (x, digits = 1) => {
  if (!Number.isFinite(x)) return "—";
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
};

export class SliderRow {
  constructor(parent, { id, label, min, max, step, unit = "°", title = "" }) {
    this.min = min;
    this.max = max;
    this.digits = 2;
    const row = document.createElement("div");
    row.className = "slider-row";
    const name = document.createElement("label");
    name.htmlFor = `${id}-range`;
    name.textContent = label;
    if (title) name.title = title;
    this.range = Object.assign(document.createElement("input"), {
      type: "range",
      id: `${id}-range`,
      min,
      max,
      step,
    });
    this.number = Object.assign(document.createElement("input"), {
      type: "number",
      id,
      min,
      max,
      step,
    });
    this.number.setAttribute("aria-label", `${label} (${unit.trim() || "value"})`);
    const u = document.createElement("span");
    u.className = "unit";
    u.textContent = unit;
    row.append(name, this.range, this.number, u);
    parent.append(row);
    this.row = row;
    /** Called with the new value and where it came from ("range" or "number"). @type {(value: number, source: string) => void} */
    this.onInput = () => {};
    this.range.addEventListener("input", () => {
      this.number.value = this.range.value;
      this.onInput(Number(this.range.value), "range");
    });
    this.number.addEventListener("change", () => {
      const typed = Number(this.number.value);
      if (this.number.value.trim() === "" || !Number.isFinite(typed)) return;
      // Typed values may leave the slider's range: keep them inside it.
      const v = Math.min(this.max, Math.max(this.min, typed));
      if (v !== typed) this.number.value = String(v);
      this.range.value = String(v);
      this.onInput(v, "number");
    });
  }

  set(value, digits = 2) {
    if (!Number.isFinite(value)) return;
    this.digits = digits;
    this.range.value = String(value);
    // Not under the visitor's fingers: a box being typed in keeps what is typed (Play or the
    // plot would otherwise overwrite it mid-number).
    if (document.activeElement !== this.number || this.number.value === "")
      this.number.value = fmt(value, digits);
  }

  get value() {
    return Number(this.number.value);
  }

  set hidden(h) {
    this.row.hidden = h;
  }
}

/** Fills a <dl> with [term, value, optional class] rows. */
export function fillList(dl, rows) {
  if (dl.children.length === 2 * rows.length) {
    rows.forEach(([term, value, cls], k) => {
      dl.children[2 * k].textContent = term;
      const dd = dl.children[2 * k + 1];
      dd.textContent = value;
      dd.className = cls ?? "";
    });
    return;
  }
  dl.replaceChildren(
    ...rows.flatMap(([term, value, cls]) => {
      const dt = document.createElement("dt");
      dt.textContent = term;
      const dd = document.createElement("dd");
      dd.textContent = value;
      if (cls) dd.className = cls;
      return [dt, dd];
    }),
  );
}

export { fmt };

/** Triggers a download of `content` (string or Blob) named `filename`. */
export function download(filename, content, type = "text/plain") {
  const blob = content instanceof Blob ? content : new Blob([content], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement("a");
  a.href = url;
  a.download = filename;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
