// Shared helpers for the node suite: the package as a user loads it, the shared vectors, and a
// JSON-tree comparison with the same rule as the Rust tests (numbers to tol, relative above 1).
import { execFileSync } from "node:child_process";
import { existsSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const root = new URL("../../", import.meta.url);

/** The nodejs-target package built by scripts/build-wasm.sh. */
export const vertebra = require(new URL("binding/pkg-node/vertebra.js", root).pathname);

/** The native CLI's standard output for `args`: $VERTEBRA_CLI if set, else `cargo run` of the workspace. */
export function cliText(args) {
  const bin = process.env.VERTEBRA_CLI;
  const cmd =
    bin && existsSync(bin) ? [bin, []] : ["cargo", ["run", "-q", "-p", "vertebra-cli", "--"]];
  return execFileSync(cmd[0], [...cmd[1], ...args], {
    cwd: new URL("../../", import.meta.url).pathname,
    maxBuffer: 1 << 26,
    encoding: "utf8",
  });
}

/** The native CLI's JSON output for `args`, parsed. */
export const cliJson = (args) => JSON.parse(cliText(args));

/** A file of tests/vectors/, parsed. */
export function vectors(name) {
  return JSON.parse(readFileSync(new URL(`tests/vectors/${name}`, root), "utf8"));
}

/** The package's TypeScript declarations. */
export function declarations() {
  return readFileSync(new URL("binding/pkg-node/vertebra.d.ts", root), "utf8");
}

/** Throws unless `got` equals `want` with numbers within tol (relative above 1). */
export function assertClose(got, want, tol, path = "$") {
  if (typeof want === "number") {
    if (typeof got !== "number") throw new Error(`${path}: got ${got}, want ${want}`);
    if (!(Math.abs(got - want) <= tol * Math.max(Math.abs(want), 1))) {
      throw new Error(`${path}: got ${got}, want ${want} ± ${tol}`);
    }
  } else if (Array.isArray(want)) {
    if (!Array.isArray(got) || got.length !== want.length) {
      throw new Error(`${path}: got ${JSON.stringify(got)}, want ${JSON.stringify(want)}`);
    }
    want.forEach((w, i) => {
      assertClose(got[i], w, tol, `${path}[${i}]`);
    });
  } else if (want !== null && typeof want === "object") {
    if (got === null || typeof got !== "object") throw new Error(`${path}: got ${got}`);
    const keys = Object.keys(want).sort();
    const gotKeys = Object.keys(got).sort();
    if (keys.join() !== gotKeys.join()) {
      throw new Error(`${path}: keys ${gotKeys} vs ${keys}`);
    }
    for (const k of keys) assertClose(got[k], want[k], tol, `${path}.${k}`);
  } else if (got !== want) {
    throw new Error(`${path}: got ${JSON.stringify(got)}, want ${JSON.stringify(want)}`);
  }
}

/** The error a call throws; fails if it returns. */
export function thrown(f) {
  try {
    f();
  } catch (e) {
    return e;
  }
  throw new Error("expected an Error, the call returned");
}

/** Runs `f` with globalThis.performance replaced by `fake`. */
export function withPerformance(fake, f) {
  const saved = Object.getOwnPropertyDescriptor(globalThis, "performance");
  Object.defineProperty(globalThis, "performance", { value: fake, configurable: true });
  try {
    return f();
  } finally {
    Object.defineProperty(globalThis, "performance", saved);
  }
}
