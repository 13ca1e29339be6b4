// The workers' import graphs (workspace, exploration) hold no three.js: the bundler (rolldown, the one Vite
// builds with) resolves web/src/worker.js and every module it reaches, each bare import left
// external, and the externals it meets are only the wasm package. The page's own graph does
// import three (a check that the test sees externals at all).
import assert from "node:assert/strict";
import { test } from "node:test";

const web = new URL("../../web/", import.meta.url);
const { rolldown } = await import(new URL("node_modules/rolldown/dist/index.mjs", web).href);

/** The bare imports and the local modules reached from `entry` (a path under web/src). */
async function graph(entry) {
  const bare = new Set();
  const bundle = await rolldown({
    input: new URL(`src/${entry}`, web).pathname,
    logLevel: "silent",
    external: (id) => {
      if (id.endsWith(".css")) return true; // stylesheets: Vite's business, not the graph's
      const isBare = !id.startsWith(".") && !id.startsWith("/") && !id.startsWith("\0");
      if (isBare) bare.add(id);
      return isBare;
    },
  });
  const { output } = await bundle.generate({ format: "es" });
  await bundle.close();
  const modules = output.flatMap((chunk) => chunk.moduleIds ?? []);
  return { bare: [...bare].sort(), modules };
}

const local = (modules) =>
  modules.map((m) => m.slice(m.indexOf("/web/src/") + "/web/src/".length)).sort();

test("the worker's import graph has no three.js, only the wasm package", async () => {
  const { bare, modules } = await graph("worker.js");
  assert.deepEqual(bare, ["vertebra-wasm"]);
  const files = local(modules);
  for (const file of ["worker.js", "kinematics.js", "kinematics/wasm.js"]) {
    assert.ok(files.includes(file), `${file} in ${files}`);
  }
  const drawing = ["three-adapters.js", "scene.js", "parts.js", "space.js", "swim/eel.js"];
  assert.deepEqual(
    files.filter((f) => drawing.includes(f)),
    [],
  );
});

test("the exploration worker's import graph has no three.js either", async () => {
  const { bare, modules } = await graph("explore/worker.js");
  assert.deepEqual(bare, ["vertebra-wasm"]);
  assert.ok(local(modules).includes("explore/worker.js"));
});

test("the page's import graph does reach three.js (the check sees bare imports)", async () => {
  const { bare } = await graph("main.js");
  assert.ok(bare.includes("three"), String(bare));
  assert.ok(bare.includes("vertebra-wasm"), String(bare));
});
