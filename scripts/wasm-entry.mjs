#!/usr/bin/env node
// Writes the JS entry of a wasm package built by wasm-pack (run by scripts/build-wasm.sh after
// each build): the generated glue moves to vertebra_glue.js and vertebra.js becomes the entry of
// binding/src/entry/brand.js, which re-exports the glue's functions and wraps its classes with
// brand checks (a method called on a foreign `this` or after free() throws an Error naming the
// class). vertebra.d.ts keeps the generated declarations (the entry has exactly the glue's
// exports), its docs without their Rust examples.
//
//   node scripts/wasm-entry.mjs binding/pkg-web web
//   node scripts/wasm-entry.mjs binding/pkg-node nodejs
import { existsSync, readdirSync, readFileSync, renameSync, writeFileSync } from "node:fs";
import { join } from "node:path";

const [dir, target] = process.argv.slice(2);
if (!dir || !["web", "nodejs"].includes(target)) {
  console.error("usage: wasm-entry.mjs <package dir> <web|nodejs>");
  process.exit(2);
}
const root = new URL("../", import.meta.url).pathname;
const brand = readFileSync(join(root, "binding/src/entry/brand.js"), "utf8");
const entry = join(dir, "vertebra.js");
const glue = join(dir, "vertebra_glue.js");
const generated = readFileSync(entry, "utf8");
if (generated.includes("function wrapModule(glue)")) {
  console.error(`${entry} is already the entry (run wasm-pack first)`);
  process.exit(1);
}
renameSync(entry, glue);

let text;
if (target === "web") {
  // The glue's named exports: classes, functions and `export { initSync, __wbg_init as default }`.
  const names = new Set();
  for (const m of generated.matchAll(/^export (?:class|function|const|let) (\w+)/gm)) names.add(m[1]);
  for (const m of generated.matchAll(/^export \{([^}]*)\}/gm)) {
    for (const part of m[1].split(",")) {
      const name = part.trim().split(/\s+as\s+/).at(-1);
      if (name) names.add(name);
    }
  }
  names.delete("default");
  text = [
    "// The package's entry: the glue (vertebra_glue.js) with brand-checked classes.",
    'import * as glue from "./vertebra_glue.js";',
    "",
    brand,
    "const wrapped = wrapModule(glue);",
    "export default glue.default;",
    `export const { ${[...names].sort().join(", ")} } = wrapped;`,
    "",
  ].join("\n");
} else {
  // Node's ESM loader takes a CommonJS module's named exports from the assignments it can
  // see, never from a computed object: the annotation (never run) names them, so that
  // `import { presetDesign } from "vertebra-wasm"` works as the .d.ts says.
  const names = [...generated.matchAll(/^exports\.(\w+) =/gm)].map((m) => m[1]).sort();
  text = [
    "// The package's entry: the glue (vertebra_glue.js) with brand-checked classes.",
    '"use strict";',
    "",
    brand,
    'module.exports = wrapModule(require("./vertebra_glue.js"));',
    `0 && (module.exports = { ${names.join(", ")} });`,
    "",
  ].join("\n");
  // The glue require()s the binding's inline JS, which wasm-bindgen writes as ES modules:
  // rewritten as CommonJS, so the package loads on a node without require(esm) too.
  const snippets = join(dir, "snippets");
  for (const file of existsSync(snippets) ? readdirSync(snippets, { recursive: true }) : []) {
    if (!String(file).endsWith(".js")) continue;
    const path = join(snippets, String(file));
    const js = readFileSync(path, "utf8");
    const exported = [...js.matchAll(/^export function (\w+)/gm)].map((m) => m[1]);
    if (/^export (?!function )/m.test(js)) {
      console.error(`${path}: only \`export function\` can be rewritten as CommonJS`);
      process.exit(1);
    }
    const cjs = js.replace(/^export function /gm, "function ");
    writeFileSync(path, `"use strict";\n${cjs}\nmodule.exports = { ${exported.join(", ")} };\n`);
  }
}
writeFileSync(entry, text);

// The declarations' docs come from the Rust docs: their Rust examples (doc tests, fenced) are
// dropped and Rust's `None` is written as the `null` a JS caller receives.
const dtsPath = join(dir, "vertebra.d.ts");
if (existsSync(dtsPath)) {
  const dts = readFileSync(dtsPath, "utf8")
    .replace(/^(\s*)\* ```[^\n]*\n(?:\1\*(?: [^\n]*)?\n)*?\1\* ```\n/gm, "")
    .replace(/^(\s*)\*\n\1\*\//gm, "$1*/")
    .replace(/`None`/g, "`null`");
  writeFileSync(dtsPath, dts);
}

const pkgPath = join(dir, "package.json");
if (existsSync(pkgPath)) {
  const pkg = JSON.parse(readFileSync(pkgPath, "utf8"));
  pkg.files = [...new Set([...(pkg.files ?? []), "vertebra.js", "vertebra_glue.js", "vertebra.d.ts"])];
  pkg.main = "vertebra.js";
  if (target === "web") pkg.module = "vertebra.js";
  // Node 20 and later (the package's own tests run on 20): older releases are past their end
  // of life.
  if (target === "nodejs") pkg.engines = { node: ">=20" };
  pkg.types = "vertebra.d.ts";
  writeFileSync(pkgPath, `${JSON.stringify(pkg, null, 2)}\n`);
}
console.error(`[wasm-entry] ${entry}: brand-checked entry over vertebra_glue.js`);
