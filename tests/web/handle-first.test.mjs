// The page is handle-first (issue 11 item 3): every operation on a design goes through a
// validated `Design` handle (the facade's `kin.handle`, explore/api.js's `withHandle`), so no call
// re-parses and re-validates the design. The package keeps its free functions that take a
// `DesignSpec` first (and the `Workspace` / `Eel` constructors that take one) for people; this
// test reads them from the generated vertebra.d.ts and fails if any file of web/src calls one
// (`wasm.workspaceSlice(`, `new wasm.Eel(`, a named import of one, …).
import assert from "node:assert/strict";
import { existsSync, readdirSync, readFileSync } from "node:fs";
import { test } from "node:test";

const repo = new URL("../../", import.meta.url);
const dts = new URL("binding/pkg-web/vertebra.d.ts", repo);
if (!existsSync(dts)) throw new Error(`${dts.pathname} is missing: run scripts/build-wasm.sh`);
const declarations = readFileSync(dts, "utf8");

/** The free functions whose first argument is a design. */
const perDesign = [...declarations.matchAll(/^export function (\w+)\(design: DesignSpec\b/gm)].map(
  (m) => m[1],
);
/** The classes whose constructor takes a design (each has a `Design` method building it). */
const perDesignClasses = [...declarations.matchAll(/^export class (\w+) \{\n((?:.*\n)*?)\}$/gm)]
  .filter((m) => m[1] !== "Design" && /^\s*constructor\(\w+: DesignSpec\b/m.test(m[2]))
  .map((m) => m[1]);

/** Every .js file under a directory. @param {URL} dir @returns {URL[]} */
function jsFiles(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    if (e.isDirectory()) return jsFiles(new URL(`${e.name}/`, dir));
    return e.name.endsWith(".js") ? [new URL(e.name, dir)] : [];
  });
}

/** The text of a file without its comment lines (a comment may name a free function). */
const code = (text) =>
  text
    .split("\n")
    .filter((line) => !/^\s*(\/\/|\/\*|\*)/.test(line))
    .join("\n");

/**
 * The calls of per-design free functions in a file's code: through the package's namespace
 * (`import * as X from "vertebra-wasm"`, and the facade's `wasm` table of kinematics/wasm.js)
 * or a named import from the package.
 * @param {string} text @returns {string[]}
 */
function freeCalls(text) {
  const src = code(text);
  const names = new Set(["wasm"]);
  for (const m of src.matchAll(/\*\s+as\s+(\w+)\s+from\s+"vertebra-wasm"/g)) names.add(m[1]);
  const found = [];
  for (const m of src.matchAll(/import\s*(?:\w+\s*,\s*)?\{([^}]*)\}\s*from\s*"vertebra-wasm"/g)) {
    for (const item of m[1].split(",")) {
      const name = item.trim().split(/\s+as\s+/)[0];
      if (perDesign.includes(name) || perDesignClasses.includes(name)) found.push(`import ${name}`);
    }
  }
  const receivers = [...names].join("|");
  const call = new RegExp(`\\b(${receivers})\\.(${perDesign.join("|")})\\s*\\(`, "g");
  for (const m of src.matchAll(call)) found.push(`${m[1]}.${m[2]}(`);
  const construct = new RegExp(
    `\\bnew\\s+(${receivers})\\.(${perDesignClasses.join("|")})\\b`,
    "g",
  );
  for (const m of src.matchAll(construct)) found.push(`new ${m[1]}.${m[2]}`);
  return found;
}

test("the per-design free functions are read from vertebra.d.ts", () => {
  // The ones the page used to call, among the package's two dozen.
  for (const name of ["workspaceSlice", "torsionMap", "singularLoci", "swim", "eelMjcf"]) {
    assert.ok(perDesign.includes(name), `${name} in ${perDesign}`);
  }
  for (const name of ["sweepPoint", "designMetrics", "optimizeDesign", "vertebraMjcf"]) {
    assert.ok(perDesign.includes(name), `${name} in ${perDesign}`);
  }
  assert.ok(perDesign.length >= 20, `${perDesign.length}: ${perDesign}`);
  assert.deepEqual(perDesignClasses.sort(), ["Eel", "Workspace"]);
  // Each has its Design method (the handle offers every operation).
  const design = declarations.slice(
    declarations.indexOf("export class Design {"),
    declarations.indexOf("\n}\n", declarations.indexOf("export class Design {")),
  );
  // (validateDesign's is the constructor with `spec()`, the normalised copy.)
  const method = (name) => (name === "validateDesign" ? "spec" : name);
  for (const name of [...perDesign.map(method), "eel", "workspace"]) {
    assert.match(design, new RegExp(`^\\s*${name}\\(`, "m"), `Design.${name}`);
  }
});

test("the scan finds a free call however it is written", () => {
  assert.deepEqual(freeCalls("const s = wasm.workspaceSlice(design, limits, 0, [0, 0]);"), [
    "wasm.workspaceSlice(",
  ]);
  assert.deepEqual(
    freeCalls(
      'import init, * as v from "vertebra-wasm";\nconst e = new v.Eel(d, l);\nv.swim (d, l);',
    ),
    ["v.swim(", "new v.Eel"],
  );
  assert.deepEqual(freeCalls('import { swim as run, presetNames } from "vertebra-wasm";'), [
    "import swim",
  ]);
  // Handle methods, free functions without a design and comments are not free calls.
  assert.deepEqual(
    freeCalls(
      [
        "kin.handle.workspaceSlice(limits, 0, [0, 0]);",
        "handleOf(design).sweepPoint(limits, p, v);",
        "wasm.presetNames(); wasm.validateLimits(l); new wasm.Design(spec);",
        "// wasm.swim(design, limits) is the free form",
      ].join("\n"),
    ),
    [],
  );
});

test("no file of web/src calls a per-design free function", () => {
  const files = jsFiles(new URL("web/src/", repo));
  assert.ok(files.length > 30, `${files.length} files`);
  const calls = files.flatMap((f) =>
    freeCalls(readFileSync(f, "utf8")).map((c) => `${f.pathname.split("/web/src/")[1]}: ${c}`),
  );
  assert.deepEqual(calls, []);
});
