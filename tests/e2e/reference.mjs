// Reference numbers for the browser tests: the same core compiled for node (crate/pkg-node,
// built by scripts/build-wasm.sh).
import { existsSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import { repo } from "./harness.mjs";

const pkg = join(repo, "crate", "pkg-node", "vertebra.js");

export async function reference() {
  if (!existsSync(pkg)) throw new Error(`${pkg} is missing: run scripts/build-wasm.sh`);
  return createRequire(import.meta.url)(pkg);
}
