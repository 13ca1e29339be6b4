// The page's wasm package (binding/pkg-web) for the tests that import web/src modules in node:
// "vertebra-wasm" resolves to it as web/vite.config.js aliases it, and it is instantiated
// synchronously, so a module's own `init()` finds it ready.
import { existsSync, readFileSync } from "node:fs";
import { register } from "node:module";

export const repo = new URL("../../", import.meta.url);
const pkg = new URL("binding/pkg-web/vertebra.js", repo);
if (!existsSync(pkg)) throw new Error(`${pkg.pathname} is missing: run scripts/build-wasm.sh`);
register(
  `data:text/javascript,${encodeURIComponent(`
    export async function resolve(specifier, context, next) {
      if (specifier === "vertebra-wasm") return { url: ${JSON.stringify(pkg.href)}, shortCircuit: true };
      return next(specifier, context);
    }`)}`,
);
/** The package, instantiated. */
export const v = await import(pkg.href);
v.initSync({ module: readFileSync(new URL("binding/pkg-web/vertebra_bg.wasm", repo)) });
