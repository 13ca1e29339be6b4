#!/usr/bin/env node
// Run by web/package.json before `vite build` and `vite` (npm's prebuild / predev): the page
// imports the wasm package from binding/pkg-web (or $VERTEBRA_WASM_PKG), which npm does not
// build. When it is missing, say in one line which command builds it, instead of the bundler's
// raw "No such file or directory".
import { existsSync } from "node:fs";
import { fileURLToPath } from "node:url";

const dir =
  process.env.VERTEBRA_WASM_PKG ?? fileURLToPath(new URL("../binding/pkg-web", import.meta.url));
const missing = ["vertebra.js", "vertebra_bg.wasm"].filter((f) => !existsSync(`${dir}/${f}`));
if (missing.length > 0) {
  console.error(
    `vertebra: the wasm package ${dir} is not built: run scripts/build-wasm.sh from the repository root first`,
  );
  process.exit(1);
}
