// @ts-check
// Saved designs in the page (issue 14 item 2): the current design and limits kept under a name
// in this browser's localStorage (bounded: saved-store.js), listed in the Compare tab, loaded,
// renamed, deleted, exported as the design file `vertebra compare --design-file` reads (the
// design with its limits and resolution, and the command that measures it as the table does)
// and imported from one (that form, or a bare design). The stored text is
// outside input: read through the core's validation, what is not valid ignored with one
// message, the page never broken by it.

import { download } from "../controls.js";
import * as api from "./api.js";
import {
  cleanName,
  cliCommand,
  designFileText,
  fileName,
  isPageResolution,
  MAX_FILE_BYTES,
  MAX_SAVED,
  nameOfFile,
  oneLine,
  parseDesignFile,
  parseStore,
  STORAGE_KEY,
  storeText,
  unusedName,
} from "./saved-store.js";

/** @typedef {import("./saved-store.js").Saved} Saved */

/** The saved designs, in memory and in localStorage; `onChange` runs after every change. */
export class SavedStore {
  constructor(check = api.CHECK) {
    this.check = check;
    /** @type {Saved[]} */
    this.entries = [];
    /** What was ignored when the storage was read, or null. */
    this.problem = null;
    /** @type {() => void} */
    this.onChange = () => {};
  }

  /** Reads the stored designs (a storage that throws, as a blocked one does, holds none). */
  read() {
    let text = null;
    try {
      text = localStorage.getItem(STORAGE_KEY);
    } catch (e) {
      this.entries = [];
      this.problem = oneLine(
        `Saved designs: this browser's storage cannot be read (${e?.name ?? e}).`,
      );
      return;
    }
    ({ entries: this.entries, problem: this.problem } = parseStore(text, this.check));
  }

  /** @param {string} name */
  find(name) {
    return this.entries.find((e) => e.name === name);
  }

  /** Writes `next` and makes it the list; an Error (nothing changed) when it cannot be kept. @param {Saved[]} next */
  commit(next) {
    const text = storeText(next);
    try {
      localStorage.setItem(STORAGE_KEY, text);
    } catch (e) {
      throw new Error(`saved designs: cannot be stored in this browser (${oneLine(e?.name ?? e)})`);
    }
    this.entries = next;
    this.problem = null;
    this.onChange();
  }

  /**
   * Saves a design and limits under a name (replacing the design of that name). Returns the
   * name kept; an Error naming the problem.
   * @param {unknown} name @param {unknown} design @param {unknown} limits
   */
  save(name, design, limits) {
    const entry = {
      name: cleanName(name),
      design: this.check.design(design),
      limits: this.check.limits(limits),
    };
    const at = this.entries.findIndex((e) => e.name === entry.name);
    if (at < 0 && this.entries.length >= MAX_SAVED)
      throw new Error(`saved designs: at most ${MAX_SAVED}; delete one first`);
    const next = [...this.entries];
    if (at < 0) next.push(entry);
    else next[at] = entry;
    this.commit(next);
    return entry.name;
  }

  /** @param {string} from @param {unknown} to */
  rename(from, to) {
    const name = cleanName(to);
    if (name === from) return name;
    if (this.find(name)) throw new Error(`name: “${name}” is saved already`);
    this.commit(this.entries.map((e) => (e.name === from ? { ...e, name } : e)));
    return name;
  }

  /** @param {string} name */
  remove(name) {
    this.commit(this.entries.filter((e) => e.name !== name));
  }

  /** A name not used yet (saved-store.js unusedName). @param {string} stem */
  freeName(stem) {
    return unusedName(stem, (name) => Boolean(this.find(name)));
  }
}

/** The "Saved designs" block of the Compare tab. */
export class SavedPanel {
  /**
   * @param {any} app the page (kin, loadDesign)
   * @param {Element} root where the block is appended
   * @param {SavedStore} store
   */
  constructor(app, root, store) {
    this.app = app;
    this.store = store;
    root.insertAdjacentHTML(
      "beforeend",
      `<section class="explore-block saved-block" aria-labelledby="saved-title">
        <h3 id="saved-title">Saved designs</h3>
        <div class="explore-row">
          <label>name <input type="text" id="saved-name" maxlength="60" autocomplete="off"
            spellcheck="false"></label>
          <button type="button" id="saved-save">Save the current design</button>
          <label class="file-button">Import a design file…<input type="file" id="saved-import"
            accept=".json,application/json"></label>
        </div>
        <p id="saved-status" class="saved-status" role="status"></p>
        <ul id="saved-list" class="saved-list"></ul>
        <p class="explain">The current design and limits, kept in this browser (at most
          ${MAX_SAVED}); each is a row of the table above, measured under its own limits. Export
          writes the design file that <code>vertebra compare --design-file</code> reads: the
          design with its name, its limits and the table's resolution (the command is shown
          after an export). Import reads such a file, or a bare design, which takes the current
          limits.</p>
      </section>`,
    );
    const $ = (id) => /** @type {HTMLInputElement} */ (root.querySelector(`#${id}`));
    this.nameBox = $("saved-name");
    this.status = $("saved-status");
    this.list = root.querySelector("#saved-list");
    $("saved-save").addEventListener("click", () => this.saveCurrent(this.nameBox.value));
    this.nameBox.addEventListener("keydown", (e) => {
      if (e.key === "Enter") this.saveCurrent(this.nameBox.value);
    });
    const file = $("saved-import");
    file.addEventListener("change", () => {
      const f = file.files?.[0];
      file.value = "";
      if (f) this.importFile(f);
    });
    this.store.read();
    this.say(this.store.problem ?? "");
    this.render();
    addEventListener("storage", (e) => {
      if (e.key !== STORAGE_KEY && e.key !== null) return;
      this.store.read();
      this.say(this.store.problem ?? "");
      this.render();
      this.store.onChange();
    });
  }

  /** One line in the status, or a line and a command to copy. @param {string} text @param {string} [code] */
  say(text, code) {
    this.status.replaceChildren(text);
    if (code) {
      const c = document.createElement("code");
      c.textContent = code;
      this.status.append(" ", c);
    }
  }

  /** Runs `f`, reporting its Error in the status; the store is unchanged when it throws. */
  attempt(f) {
    try {
      return f();
    } catch (e) {
      this.say(`Not done: ${oneLine(e?.message ?? e)}`);
      return null;
    }
  }

  /** Saves the page's design and limits under `name` (a free one when blank); returns the status line. @param {string} [name] */
  saveCurrent(name = "") {
    const { kin } = this.app;
    const stem = kin.presetName === "custom" ? "my design" : `${kin.presetName} variant`;
    const given = name.trim() ? name : this.store.freeName(stem);
    const kept = this.attempt(() => this.store.save(given, kin.design, kin.limits));
    if (kept !== null) {
      this.nameBox.value = "";
      this.say(`Saved “${kept}”.`);
      this.render();
    }
    return this.status.textContent;
  }

  /** @param {File} f */
  async importFile(f) {
    if (f.size > MAX_FILE_BYTES) {
      this.say("Not done: design file: over 1 MiB");
      return;
    }
    let text;
    try {
      text = await f.text();
    } catch (e) {
      this.say(`Not done: design file: cannot be read (${oneLine(e?.name ?? e)})`);
      return;
    }
    let file = null;
    const kept = this.attempt(() => {
      file = parseDesignFile(text, this.store.check);
      // The file's name when it makes a good one, else the file name's.
      let stem;
      try {
        stem = cleanName(file.name);
      } catch {
        stem = cleanName(nameOfFile(f.name) || "imported");
      }
      return this.store.save(
        this.store.freeName(stem),
        file.design,
        file.limits ?? this.app.kin.limits,
      );
    });
    if (kept !== null && file) {
      const limits = file.limits ? "with its own limits" : "with the current limits";
      const resolution = isPageResolution(file.workspace)
        ? ""
        : "; its resolution is not the table's, which measures it at 360 rays and 1° slices";
      this.say(`Imported “${kept}” (${limits}${resolution}).`);
      this.render();
    }
  }

  /** Loads a saved design and its limits into the page. @param {string} name */
  load(name) {
    const e = this.store.find(name);
    if (!e) return;
    const done = this.attempt(() => {
      this.app.loadDesign(e.design, e.limits);
      return true;
    });
    if (done) this.say(`Loaded “${name}”.`);
  }

  /** Downloads a saved design's design file; the status shows the CLI command. @param {string} name */
  export(name) {
    const e = this.store.find(name);
    if (!e) return;
    const file = fileName(name);
    download(file, designFileText(e), "application/json");
    this.say(
      `Exported ${file} (the design, its limits and the table's resolution); measure it as the table does with`,
      cliCommand(file),
    );
  }

  render() {
    const items = this.store.entries.map((e, k) => {
      const li = document.createElement("li");
      li.dataset.saved = e.name;
      const name = document.createElement("input");
      name.type = "text";
      name.value = e.name;
      name.maxLength = 60;
      name.spellcheck = false;
      name.setAttribute("aria-label", `name of saved design ${k + 1}`);
      name.addEventListener("change", () => {
        const kept = this.attempt(() => this.store.rename(e.name, name.value));
        if (kept === null) name.value = e.name;
        else {
          this.say(`Renamed to “${kept}”.`);
          this.render();
        }
      });
      const button = (text, label, f) => {
        const b = document.createElement("button");
        b.type = "button";
        b.textContent = text;
        b.dataset.action = text.toLowerCase();
        b.setAttribute("aria-label", `${label} “${e.name}”`);
        b.addEventListener("click", f);
        return b;
      };
      li.append(
        name,
        button("Load", "load", () => this.load(e.name)),
        button("Export", "export the design file of", () => this.export(e.name)),
        button("Delete", "delete", () => {
          const removed = this.attempt(() => {
            this.store.remove(e.name);
            return true;
          });
          if (removed) {
            this.say(`Deleted “${e.name}”.`);
            this.render();
          }
        }),
      );
      return li;
    });
    this.list.replaceChildren(...items);
  }
}
