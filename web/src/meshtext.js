// @ts-check
// The workspace and joint-space meshes as CAD text in degrees, like the page, the CSV and the
// JSON (the core's writers, Mesh::to_stl / to_obj, write its radians). Same layout as the core's.

const unit = (n) => {
  const l = Math.hypot(n[0], n[1], n[2]);
  return l > 0 ? n.map((x) => x / l) : [0, 0, 0];
};

const vertex = (p, i) => [p[3 * i], p[3 * i + 1], p[3 * i + 2]];

/** Wavefront OBJ: `v x y z` lines (degrees) then `f a b c` (1-based). */
export function objText({ positions, indices }) {
  const lines = [];
  for (let i = 0; i < positions.length / 3; i++) lines.push(`v ${vertex(positions, i).join(" ")}`);
  for (let t = 0; t < indices.length; t += 3)
    lines.push(`f ${indices[t] + 1} ${indices[t + 1] + 1} ${indices[t + 2] + 1}`);
  return `${lines.join("\n")}\n`;
}

/** ASCII STL: one facet per triangle with its unit normal, vertices in degrees. */
export function stlText({ positions, indices }, name) {
  const out = [`solid ${name}`];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => vertex(positions, indices[t + k]));
    const u = [0, 1, 2].map((k) => b[k] - a[k]);
    const v = [0, 1, 2].map((k) => c[k] - a[k]);
    const n = unit([
      u[1] * v[2] - u[2] * v[1],
      u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0],
    ]);
    out.push(`  facet normal ${n.join(" ")}`, "    outer loop");
    for (const p of [a, b, c]) out.push(`      vertex ${p.join(" ")}`);
    out.push("    endloop", "  endfacet");
  }
  out.push(`endsolid ${name}`);
  return `${out.join("\n")}\n`;
}
