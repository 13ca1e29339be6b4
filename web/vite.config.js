import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

// The wasm package is built by scripts/build-wasm.sh into crate/pkg-web (wasm-pack --target web).
// It is imported through this alias, not an npm dependency: `npm ci` runs before it exists.
// VERTEBRA_WASM_PKG overrides the folder (a package built elsewhere).
const wasmDir =
  process.env.VERTEBRA_WASM_PKG ?? fileURLToPath(new URL("../crate/pkg-web", import.meta.url));
const wasmPackage = `${wasmDir}/vertebra.js`;

export default defineConfig({
  // Relative asset URLs: the build works from any sub-path (a course site's folder).
  base: "./",
  resolve: {
    alias: {
      "vertebra-wasm": wasmPackage,
      // lil-gui's stylesheet as a file (not injected at run time), for a strict CSP.
      "lil-gui.css": fileURLToPath(
        new URL("./node_modules/lil-gui/dist/lil-gui.css", import.meta.url),
      ),
    },
  },
  server: { fs: { allow: [".", wasmDir] } },
  worker: { format: "es" },
  build: {
    target: "es2022",
    chunkSizeWarningLimit: 1200,
    assetsInlineLimit: 0,
  },
});
