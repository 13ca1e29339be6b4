// @ts-check
// Saved designs as data (issue 14 item 2), without the page: the stored text parsed like any
// outside input (bounded, every entry validated by the core's design and limits validation,
// the bad ones dropped with one message), its serialisation, and a design file (the JSON that
// `vertebra compare --design-file` reads: the design with its limits and resolution,
// docs/design-file.md) written and read. The validators are passed in, so
// the node tests run this module against the nodejs package (tests/node/saved-store.test.mjs).

import { DEG } from "../kinematics/units.js";
import { BIDI_FORMATTING, visible } from "../text.js";

/** @typedef {import("vertebra-wasm").DesignSpec} DesignSpec */
/** @typedef {import("vertebra-wasm").Limits} Limits */
/** @typedef {{ name: string, design: DesignSpec, limits: Limits }} Saved */
/**
 * The core's validation: each returns the validated, complete value or throws an Error
 * naming the field (`validateDesign`, `validateLimits` of the wasm package).
 * @typedef {{ design: (d: unknown) => DesignSpec, limits: (l: unknown) => Limits }} Validators
 */

/** The localStorage key of the saved designs. */
export const STORAGE_KEY = "vertebra.savedDesigns";
/** The most designs kept. */
export const MAX_SAVED = 12;
/** The longest stored text read or written (12 designs take about 10 000). */
export const MAX_STORE_CHARS = 64 * 1024;
/** The longest name, in characters. */
export const MAX_NAME = 60;
/** The largest design file read, as the CLI's `--design-file` (1 MiB). */
export const MAX_FILE_BYTES = 1 << 20;
/** The longest message about bad input. */
const MAX_MESSAGE = 240;
/** The Compare table's other rows' names, which a saved design may not take. */
const RESERVED = ["parallel-actuators", "parallel-axes", "orthogonal-axes", "custom (current)"];

/** One line of at most MAX_MESSAGE characters, what cannot be seen written out (text.js). @param {unknown} text */
export function oneLine(text) {
  let s;
  try {
    s = String(text);
  } catch {
    s = "(unreadable)";
  }
  s = visible(s);
  return s.length > MAX_MESSAGE ? `${s.slice(0, MAX_MESSAGE - 1)}…` : s;
}

/**
 * A name as kept: control characters and runs of blanks made one space, trimmed, at most
 * MAX_NAME characters; an Error when nothing is left or it is a preset's or the custom row's.
 * @param {unknown} raw
 */
export function cleanName(raw) {
  if (typeof raw !== "string") throw new Error("name: must be text");
  // Bounded before any work on it: more than this cannot clean down to MAX_NAME characters
  // but as runs of blanks, which a name does not need.
  if (raw.length > 16 * MAX_NAME) throw new Error(`name: at most ${MAX_NAME} characters`);
  // Bidirectional formatting removed (a U+202E would reverse the words after it wherever the
  // name is shown), control characters and blanks made one space.
  const name = raw
    .replace(BIDI_FORMATTING, "")
    // biome-ignore lint/suspicious/noControlCharactersInRegex: they are removed from names.
    .replace(/[\u0000-\u001f\u007f-\u009f\s]+/g, " ")
    .trim();
  if (!name) throw new Error("name: must not be empty");
  if ([...name].length > MAX_NAME) throw new Error(`name: at most ${MAX_NAME} characters`);
  if (RESERVED.includes(name.toLowerCase()))
    throw new Error(`name: “${name}” is a row of the table already`);
  return name;
}

/**
 * A name not taken yet: `stem`, else `stem 2`, `stem 3`…, the stem cut so that each stays within
 * MAX_NAME characters (what cleanName keeps).
 * @param {string} stem @param {(name: string) => boolean} taken
 */
export function unusedName(stem, taken) {
  let name = stem;
  for (let k = 2; taken(name); k++) {
    const suffix = ` ${k}`;
    name = `${[...stem]
      .slice(0, MAX_NAME - suffix.length)
      .join("")
      .trimEnd()}${suffix}`;
  }
  return name;
}

/**
 * JSON.parse with every object's prototype null: a key the text lacks reads as undefined even
 * where Object.prototype has been given one (outside input never reads a polluted prototype;
 * a `__proto__` key stays an own key, refused as unknown).
 * @param {string} text
 */
const parseJson = (text) =>
  JSON.parse(text, (_, v) =>
    v && typeof v === "object" && !Array.isArray(v) ? Object.assign(Object.create(null), v) : v,
  );

/** An Error's message. @param {unknown} e */
const why = (e) => oneLine(/** @type {any} */ (e)?.message ?? e);

/**
 * One stored entry, validated: a plain object with a name, a design and limits, the design
 * and limits as the core validates them (its normalised copies). Throws an Error naming the
 * field.
 * @param {unknown} raw @param {Validators} check @returns {Saved}
 */
export function checkEntry(raw, check) {
  if (!raw || typeof raw !== "object" || Array.isArray(raw))
    throw new Error("must be an object {name, design, limits}");
  const { name, design, limits, ...rest } = /** @type {Record<string, unknown>} */ (raw);
  const extra = Object.keys(rest);
  if (extra.length) throw new Error(`unknown key ${oneLine(extra[0].slice(0, 40))}`);
  if (!design || typeof design !== "object") throw new Error("design: missing");
  if (!limits || typeof limits !== "object") throw new Error("limits: missing");
  return { name: cleanName(name), design: check.design(design), limits: check.limits(limits) };
}

/**
 * The saved designs in the stored text (null: none stored). Outside input: too long, not
 * JSON or not {version: 1, designs: [...]} gives no designs; entries that are not valid,
 * repeat a name or come after MAX_SAVED are dropped. `problem` is one line saying what was
 * ignored, or null.
 * @param {unknown} text @param {Validators} check
 * @returns {{ entries: Saved[], problem: string | null }}
 */
export function parseStore(text, check) {
  const none = (what) => ({ entries: [], problem: `Saved designs ignored: ${what}.` });
  if (text === null || text === undefined) return { entries: [], problem: null };
  if (typeof text !== "string") return none("the stored value is not text");
  if (text.length > MAX_STORE_CHARS)
    return none(`the stored text has ${text.length} characters, over ${MAX_STORE_CHARS}`);
  let doc;
  try {
    doc = parseJson(text);
  } catch {
    return none("the stored text is not JSON");
  }
  if (!doc || typeof doc !== "object" || doc.version !== 1 || !Array.isArray(doc.designs))
    return none("the stored value is not {version: 1, designs: [...]}");
  /** @type {Saved[]} */
  const entries = [];
  const bad = [];
  for (const [k, raw] of doc.designs.entries()) {
    if (entries.length === MAX_SAVED) {
      bad.push(`entries after the ${MAX_SAVED}th`);
      break;
    }
    try {
      const e = checkEntry(raw, check);
      if (entries.some((s) => s.name === e.name)) throw new Error(`name: “${e.name}” repeated`);
      entries.push(e);
    } catch (e) {
      bad.push(`entry ${k + 1}: ${why(e)}`);
    }
  }
  if (!bad.length) return { entries, problem: null };
  const n = bad.length;
  return {
    entries,
    problem: oneLine(
      `Saved designs: ignored ${n} stored ${n === 1 ? "entry" : "entries"} (${bad[0]}).`,
    ),
  };
}

/** The stored text of the saved designs; an Error if over MAX_STORE_CHARS. @param {Saved[]} entries */
export function storeText(entries) {
  const text = JSON.stringify({ version: 1, designs: entries });
  if (text.length > MAX_STORE_CHARS)
    throw new Error(`saved designs: ${text.length} characters, over the ${MAX_STORE_CHARS} kept`);
  return text;
}

/** The `format` of a design file that carries its limits (docs/design-file.md). */
export const FORMAT = "vertebra-design/1";
/**
 * The Compare table's resolution as a design file writes it (radians, the core's
 * `WorkspaceOptions` fields but its budget): the core's workspace defaults, which the table
 * uses (explore/api.js COMPARE_OPTIONS: 360 rays, 1° slices, 0.01°, the star-shape scan at
 * 2° up to 10° beyond the boundary, torsion up to 180°).
 */
export const PAGE_RESOLUTION = Object.freeze({
  torsionStep: 1 * DEG,
  rays: 360,
  tolerance: 0.01 * DEG,
  starScanStep: 2 * DEG,
  starScanExtent: 10 * DEG,
  maxTorsion: Math.PI,
});
const WRAPPER_KEYS = ["format", "name", "design", "limits", "workspace"];
const RESOLUTION_KEYS = Object.keys(PAGE_RESOLUTION);

/**
 * A saved design's design file: the design with its name, its own limits and the table's
 * resolution, as `vertebra compare --design-file` reads it (so the command needs no limit
 * or resolution flag: cliArgs).
 * @param {Saved} entry
 */
export const designFileText = (entry) =>
  `${JSON.stringify(
    {
      format: FORMAT,
      name: entry.name,
      design: entry.design,
      limits: entry.limits,
      workspace: PAGE_RESOLUTION,
    },
    null,
    2,
  )}\n`;

/** `key` of an object as one escaped, short line. @param {string} key */
const keyName = (key) => oneLine(key.slice(0, 40));

/**
 * A design file's text read as the CLI reads it (outside input: bounded, strict): either the
 * bare design (DesignSpec) or the FORMAT wrapper, whose version is checked first and whose
 * unknown keys are refused. The design and limits come back as the core validates them;
 * `name`, `limits` and `workspace` are null when the file has none. An Error naming the field.
 * @param {unknown} text @param {Validators} check
 * @returns {{ name: string | null, design: DesignSpec, limits: Limits | null, workspace: Record<string, number> | null }}
 */
export function parseDesignFile(text, check) {
  if (typeof text !== "string") throw new Error("design file: not text");
  if (text.length > MAX_FILE_BYTES) throw new Error("design file: over 1 MiB");
  let doc;
  try {
    doc = parseJson(text);
  } catch (e) {
    throw new Error(`design file: not valid JSON (${why(e)})`);
  }
  if (!doc || typeof doc !== "object" || Array.isArray(doc))
    throw new Error("design file: must be a JSON object (a design, or {format, design, …})");
  // The core's messages name `design.<field>` or `limits.<field>`: the wrapper's own paths.
  const inside = (f, bare = false) => {
    try {
      return f();
    } catch (e) {
      const m = why(e);
      throw new Error(`design file ${bare ? m.replace(/^design\./, "") : m}`);
    }
  };
  if (!("format" in doc)) {
    if (WRAPPER_KEYS.some((k) => k in doc))
      throw new Error(
        `design file format: missing: a file with "design" starts with "format": "${FORMAT}"`,
      );
    return {
      name: null,
      design: inside(() => check.design(doc), true),
      limits: null,
      workspace: null,
    };
  }
  if (doc.format !== FORMAT)
    throw new Error(
      typeof doc.format === "string"
        ? `design file format: unsupported version “${keyName(doc.format)}”, this page reads “${FORMAT}” (or a bare design)`
        : `design file format: must be the text “${FORMAT}”`,
    );
  const extra = Object.keys(doc).filter((k) => !WRAPPER_KEYS.includes(k));
  if (extra.length) throw new Error(`design file ${keyName(extra[0])}: unknown key`);
  if (doc.name !== undefined && typeof doc.name !== "string")
    throw new Error("design file name: must be text");
  if (!doc.design || typeof doc.design !== "object") throw new Error("design file design: missing");
  const design = inside(() => check.design(doc.design));
  let limits = null;
  if (doc.limits !== undefined) {
    if (!doc.limits || typeof doc.limits !== "object" || Array.isArray(doc.limits))
      throw new Error("design file limits: must be an object");
    limits = inside(() => check.limits(doc.limits));
  }
  let workspace = null;
  if (doc.workspace !== undefined) {
    const w = doc.workspace;
    if (!w || typeof w !== "object" || Array.isArray(w))
      throw new Error("design file workspace: must be an object");
    for (const [k, v] of Object.entries(w)) {
      if (!RESOLUTION_KEYS.includes(k))
        throw new Error(`design file workspace.${keyName(k)}: unknown key`);
      if (typeof v !== "number" || !Number.isFinite(v) || (k === "rays" && !Number.isInteger(v)))
        throw new Error(`design file workspace.${k}: must be a finite number`);
    }
    workspace = { ...w };
  }
  return { name: doc.name ?? null, design, limits, workspace };
}

/** True when a file's resolution is the table's (what the page measures at). @param {Record<string, number> | null} w */
export const isPageResolution = (w) =>
  !w || RESOLUTION_KEYS.every((k) => !(k in w) || w[k] === PAGE_RESOLUTION[k]);

/** A file name for a saved design's design file: its name, letters, digits, `.`, `-`, `_` kept. @param {string} name */
export const fileName = (name) =>
  `${
    name
      .slice(0, 4 * MAX_NAME)
      .replace(/[^\p{L}\p{N}._-]+/gu, "-")
      .replace(/^[-.]+|-+$/g, "") || "design"
  }.json`;

/** A file name's design name (the extension dropped). @param {string} file */
export const nameOfFile = (file) =>
  [...file.slice(0, 4 * MAX_NAME).replace(/\.json$/i, "")].slice(0, MAX_NAME).join("");

/**
 * The `vertebra compare` command that measures a saved design's design file as the Compare
 * table does: the file carries the limits and the resolution, so only the budget the table
 * gives itself (explore/api.js COMPARE_OPTIONS) is a flag.
 * @param {string} file @returns {string[]}
 */
export function cliArgs(file) {
  // `--flag=value`: a file name starting with `-` is never taken for a flag.
  return ["compare", "--no-presets", `--design-file=${file}`, "--max-work=1e9"];
}

/** cliArgs as one shell line (the file name quoted). @param {string} file */
export const cliCommand = (file) =>
  ["vertebra", ...cliArgs(file)]
    .map((a) => (/^[\w.=+-]+$/.test(a) ? a : `'${a.replaceAll("'", "'\\''")}'`))
    .join(" ");
