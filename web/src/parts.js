// @ts-check
// Small three.js building blocks for the vertebra: bars between two points, cones, arrows, plates.

import {
  ConeGeometry,
  CylinderGeometry,
  DoubleSide,
  EllipseCurve,
  ExtrudeGeometry,
  Group,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  Shape,
  SphereGeometry,
  Vector3,
} from "three";

const UP = new Vector3(0, 1, 0); // three.js cylinders and cones are built along +y
const unitCylinder = new CylinderGeometry(1, 1, 1, 20);
const unitSphere = new SphereGeometry(1, 20, 14);

export const BROKEN = 0xe0182d;

/** A named material whose colour can be switched to "broken" red and back. */
export function partMaterial(color, options = {}) {
  const m = new MeshStandardMaterial({ color, roughness: 0.55, metalness: 0.1, ...options });
  m.userData.baseColor = color;
  return m;
}

export function setBroken(material, broken) {
  material.color.setHex(broken ? BROKEN : material.userData.baseColor);
  material.emissive.setHex(broken ? 0x400000 : 0x000000);
  // A broken cone is drawn more opaque so the red reads even when the cone is narrow.
  if (material.userData.baseOpacity !== undefined) {
    material.opacity = broken ? 0.6 : material.userData.baseOpacity;
  }
}

function named(mesh, name) {
  mesh.userData.name = name;
  return mesh;
}

/** A cylinder of radius r that `place` stretches between two points. */
export function bar(material, radius, name) {
  const mesh = named(new Mesh(unitCylinder, material), name);
  mesh.userData.radius = radius;
  return mesh;
}

export function placeBar(mesh, from, to) {
  const d = new Vector3().subVectors(to, from);
  const length = d.length();
  mesh.position.copy(from).addScaledVector(d, 0.5);
  if (length > 1e-12) mesh.quaternion.setFromUnitVectors(UP, d.divideScalar(length));
  const r = mesh.userData.radius;
  mesh.scale.set(r, Math.max(length, 1e-6), r);
}

export function ball(material, radius, name) {
  const mesh = named(new Mesh(unitSphere, material), name);
  mesh.scale.setScalar(radius);
  return mesh;
}

/** A translucent cone with its apex at the origin opening along +y, half-angle set by `shapeCone`. */
export function limitCone(color, name) {
  const geometry = new ConeGeometry(1, 1, 40, 1, true);
  geometry.translate(0, -0.5, 0); // apex at the origin, base at y = −1
  geometry.rotateX(Math.PI); // opening along +y
  const material = partMaterial(color, {
    transparent: true,
    opacity: 0.22,
    side: DoubleSide,
    depthWrite: false,
  });
  material.userData.baseOpacity = 0.22;
  return named(new Mesh(geometry, material), name);
}

/** Puts a cone's apex at `apex`, its axis along `axis`, with half-angle `halfAngle` and slant `length`. */
export function shapeCone(mesh, apex, axis, halfAngle, length) {
  mesh.position.copy(apex);
  mesh.quaternion.copy(new Quaternion().setFromUnitVectors(UP, axis.clone().normalize()));
  const h = Math.min(halfAngle, Math.PI / 2 - 0.02);
  const height = length * Math.cos(h);
  mesh.scale.set(length * Math.sin(h), height, length * Math.sin(h));
}

/** An arrow from the origin along +y of the given length; orient it with `pointArrow`. */
export function arrow(color, length, radius, name) {
  const group = new Group();
  const material = partMaterial(color);
  const shaft = named(new Mesh(unitCylinder, material), name);
  shaft.scale.set(radius, length * 0.82, radius);
  shaft.position.y = length * 0.41;
  const head = named(new Mesh(new ConeGeometry(radius * 2.6, length * 0.18, 16), material), name);
  head.position.y = length * 0.91;
  group.add(shaft, head);
  group.userData.name = name;
  return group;
}

export function pointArrow(group, origin, direction) {
  group.position.copy(origin);
  group.quaternion.setFromUnitVectors(UP, direction.clone().normalize());
}

/**
 * An elliptic plate (the prototype's 150 × 100 mm section, Fig. 6) in its own xy plane, major axis
 * along `major` (a unit vector in that plane), thickness along +z from z = 0.
 */
export function ellipticPlate(semiMajor, semiMinor, thickness, material, name, angle = 0) {
  const curve = new EllipseCurve(0, 0, semiMajor, semiMinor, 0, 2 * Math.PI, false, angle);
  const shape = new Shape(curve.getPoints(96));
  const geometry = new ExtrudeGeometry(shape, { depth: thickness, bevelEnabled: false });
  return named(new Mesh(geometry, material), name);
}
