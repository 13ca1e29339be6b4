// The page and the CLI agree to the last digit (issue 14 item 2): `designMetrics` through
// wasm, on the `Design` handle or free, gives every number `vertebra compare` prints for the
// same designs, limits and resolution, bit for bit. The core takes its sines, cosines and arc
// functions from one library on every target (crate/src/math.rs), so the native and the wasm
// builds compute the same bits; with the platform's own functions they differed in the last
// bit, and a ray search could turn that into a boundary point moved within the tolerance
// (volumes then differed by ~1e-8).
import assert from "node:assert/strict";
import { test } from "node:test";
import { cliJson, vertebra as v } from "./helpers.mjs";

const DEG = Math.PI / 180;
const PRESETS = ["parallel-actuators", "parallel-axes", "orthogonal-axes"];

const cli = cliJson;

const camel = (key) => key.replace(/_([a-z0-9])/g, (_, c) => c.toUpperCase());
const renames = { volumeRad3: "volume" };

/** Every leaf of the CLI's row equals the wasm's, numbers bit for bit. */
function assertSame(cliValue, wasmValue, path) {
  if (typeof cliValue === "number") {
    assert.equal(typeof wasmValue, "number", path);
    assert.ok(cliValue === wasmValue, `${path}: ${cliValue} ≠ ${wasmValue}`);
  } else if (Array.isArray(cliValue)) {
    assert.equal(wasmValue.length, cliValue.length, path);
    for (const [k, x] of cliValue.entries()) assertSame(x, wasmValue[k], `${path}[${k}]`);
  } else if (cliValue && typeof cliValue === "object") {
    for (const [key, x] of Object.entries(cliValue)) {
      const name = renames[camel(key)] ?? camel(key);
      assert.ok(name in wasmValue, `${path}.${name} missing in the wasm result`);
      assertSame(x, wasmValue[name], `${path}.${name}`);
    }
  } else {
    assert.equal(wasmValue, cliValue, path);
  }
}

for (const limitsName of ["default", "paper-prototype"]) {
  test(`vertebra compare --limits ${limitsName} equals designMetrics for the three presets`, () => {
    const out = cli(["compare", "--limits", limitsName, "--rays", "24", "--torsion-step-deg", "5"]);
    assert.equal(out.angle_unit, "rad");
    const limits = limitsName === "paper-prototype" ? v.paperPrototypeLimits() : v.defaultLimits();
    assertSame(out.limits, limits, "limits");
    const options = structuredClone(v.exploreCatalog().options);
    options.workspace.rays = 24;
    options.workspace.torsionStep = 5 * DEG;
    assert.deepEqual(
      out.rows.map((r) => r.name),
      PRESETS,
    );
    for (const row of out.rows) {
      const handle = v.Design.preset(row.name);
      const viaHandle = handle.designMetrics(limits, options);
      const free = v.designMetrics(v.presetDesign(row.name), limits, options);
      handle.free();
      assert.deepEqual(viaHandle, free, `${row.name}: the handle and the free function`);
      // Each row says the limits it was measured under (here the command's, for every row).
      const { name, limits: measuredUnder, ...numbers } = row;
      assertSame(measuredUnder, limits, `${row.name}.limits`);
      assertSame(numbers, free, row.name);
    }
  });
}
