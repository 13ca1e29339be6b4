// Reference numbers for the browser tests: the very wasm binary the page runs (binding/pkg-web,
// built by scripts/build-wasm.sh), instantiated in node. Using pkg-node instead would compare two
// builds, which can be from different sources while the core is being edited.
import { existsSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { repo } from "./harness.mjs";

const dir = join(repo, "binding", "pkg-web");
let loaded = null;

export async function reference() {
  if (!existsSync(join(dir, "vertebra.js"))) {
    throw new Error(`${dir}/vertebra.js is missing: run scripts/build-wasm.sh`);
  }
  loaded ??= import(pathToFileURL(join(dir, "vertebra.js")).href).then((v) => {
    v.initSync({ module: readFileSync(join(dir, "vertebra_bg.wasm")) });
    return v;
  });
  return loaded;
}
