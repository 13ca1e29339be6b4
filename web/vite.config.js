import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

// The wasm package is built by scripts/build-wasm.sh into binding/pkg-web (wasm-pack --target web).
// It is imported through this alias, not an npm dependency: `npm ci` runs before it exists.
// VERTEBRA_WASM_PKG overrides the folder (a package built elsewhere).
const wasmDir =
  process.env.VERTEBRA_WASM_PKG ?? fileURLToPath(new URL("../binding/pkg-web", import.meta.url));
const wasmPackage = `${wasmDir}/vertebra.js`;

// lil-gui's stylesheet embeds an icon font as a data: URL, which a strict Content-Security-Policy
// (no data: fonts) blocks with a console error. Drop it: style.css draws the three icons from the
// system fonts instead.
const dropLilGuiFont = {
  name: "drop-lil-gui-font",
  transform(code, id) {
    if (!id.endsWith("lil-gui.css")) return null;
    return { code: code.replace(/@font-face\s*{[^}]*}/g, ""), map: null };
  },
};

// Starts fetching the wasm with the HTML instead of after the JS has run (time to interactive).
const preloadWasm = {
  name: "preload-wasm",
  transformIndexHtml: {
    order: "post",
    handler(_html, ctx) {
      const wasm = Object.keys(ctx.bundle ?? {}).find((f) => f.endsWith(".wasm"));
      if (!wasm) return [];
      const attrs = { rel: "preload", href: `./${wasm}`, as: "fetch", crossorigin: "" };
      return [{ tag: "link", attrs: { ...attrs, type: "application/wasm" }, injectTo: "head" }];
    },
  },
};

export default defineConfig({
  plugins: [dropLilGuiFont, preloadWasm],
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
