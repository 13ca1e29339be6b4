// @ts-check
// The whole eel in three.js (the paper's Figs. 1–2, 6): ten vertebrae, each drawn as the actual
// wrist (base and mobile elliptic plates, cranks and rods of legs 1 and 2, leg 3's centre), a
// rigid spacer between successive wrists, the head and the tail. Poses come from the core's
// `swimFrame` (Swimmer.frame); a vertebra outside its workspace turns red.

import {
  ConeGeometry,
  GridHelper,
  Group,
  Matrix4,
  Mesh,
  SphereGeometry,
  TorusGeometry,
  Vector3,
} from "three";
import { ball, bar, ellipticPlate, partMaterial, placeBar, setBroken } from "../parts.js";
import { createViewport, fitToBox } from "../scene.js";
import { rotationAt, toVector3, vector3At } from "../three-adapters.js";

// One design unit (ρ = p = 1) is 50 mm: the prototype's 150 × 100 mm section (Fig. 6) has
// semi-axes 1.5 and 1.0 units, its major axis along the actuators' x (scene.js does the same).
const UNIT = 0.05;
const SEMI_MAJOR = 1.5;
const SEMI_MINOR = 1.0;
const PLATE = 0.08;
const LEG_COLORS = [0x0072b2, 0xcc79a7];
const PLATE_COLOR = 0xb9b2a5;
const SKIN = 0x8c7a5b;
const CHOSEN = 0xe69f00;

/** The eel's body frame (z along the body, x the actuators' axis) in the Z-up scene: x → up,
 * y → y, z → −x (the eel lies along −x with its head at the origin, swimming toward +x). */
const BODY_TO_SCENE = new Matrix4().set(0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1);

/** One wrist: its parts in the vertebra's own fixed frame (design units). */
class VertebraParts {
  constructor(k, pivots, baseZ) {
    this.group = new Group();
    this.group.matrixAutoUpdate = false;
    this.materials = {
      base: partMaterial(PLATE_COLOR, { transparent: true, opacity: 0.9 }),
      platform: partMaterial(0xd8cfbf, { transparent: true, opacity: 0.85 }),
      legs: LEG_COLORS.map((c) => partMaterial(c)),
      spacer: partMaterial(SKIN, { transparent: true, opacity: 0.35, depthWrite: false }),
    };
    const name = `vertebra ${k + 1}`;
    this.base = ellipticPlate(SEMI_MAJOR, SEMI_MINOR, PLATE, this.materials.base, name);
    this.base.position.z = baseZ - PLATE;
    this.platform = new Group();
    this.platform.matrixAutoUpdate = false;
    const plate = ellipticPlate(
      SEMI_MAJOR,
      SEMI_MINOR,
      PLATE,
      this.materials.platform,
      name,
      -Math.PI / 4, // the actuators' x is (x_m − y_m)/√2 in the mobile frame at home
    );
    this.platform.add(plate);
    this.pivots = pivots;
    this.cranks = this.materials.legs.map((m) => bar(m, 0.07, name));
    this.rods = this.materials.legs.map((m) => bar(m, 0.05, name));
    this.knees = this.materials.legs.map((m) => ball(m, 0.09, name));
    this.center = ball(this.materials.base, 0.14, name);
    this.post = bar(this.materials.base, 0.06, name);
    placeBar(this.post, new Vector3(0, 0, baseZ), new Vector3(0, 0, 0));
    this.group.add(this.base, this.platform, this.center, this.post);
    this.group.add(...this.cranks, ...this.rods, ...this.knees);
    // The rigid link from this platform (z = 0) to the next vertebra's base, on the platform
    // side: drawn in the segment's frame, which is the platform's frame up to R_home.
    this.spacer = ellipticPlate(SEMI_MAJOR, SEMI_MINOR, 1, this.materials.spacer, name);
    this.spacer.matrixAutoUpdate = false;
    this.ring = new Mesh(
      new TorusGeometry(1, 0.05, 8, 48),
      partMaterial(CHOSEN, { emissive: 0x3a2800 }),
    );
    this.ring.scale.set(SEMI_MAJOR + 0.25, SEMI_MINOR + 0.25, 1);
    this.ring.position.z = baseZ - PLATE / 2;
    this.ring.visible = false;
    this.group.add(this.ring);
  }

  /** Poses the wrist from frame `f` of Swimmer.frame, vertebra `k`. */
  update(f, k) {
    this.platform.matrix.copy(rotationAt(f.fixedFromMobile, 9 * k));
    const reach = !Number.isNaN(f.knees[6 * k]);
    for (const i of [0, 1]) {
      const knee = reach ? vector3At(f.knees, 6 * k + 3 * i) : null;
      const tip = vector3At(f.tips, 6 * k + 3 * i);
      this.cranks[i].visible = reach;
      this.rods[i].visible = reach;
      this.knees[i].visible = reach;
      if (!reach) continue;
      placeBar(this.cranks[i], this.pivots[i], knee);
      placeBar(this.rods[i], knee, tip);
      this.knees[i].position.copy(knee);
    }
    const broken = f.valid[k] === 0;
    const m = this.materials;
    for (const material of [m.base, m.platform, ...m.legs]) setBroken(material, broken);
  }
}

export class EelView {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    const viewport = createViewport(canvas, {
      background: 0xeef3f5,
      camera: [35, 0.01, 50],
      lights: { ground: 0x7d8a90, hemisphere: 1.5, ambient: 0.4, sun: 1.8, sunAt: [1, -2, 4] },
    });
    this.renderer = viewport.renderer;
    this.scene = viewport.scene;
    this.camera = viewport.camera;
    this.controls = viewport.controls;
    this.resetView();
    const grid = new GridHelper(3, 30, 0xb8c4c8, 0xd6dee0);
    grid.rotation.x = Math.PI / 2; // into the scene's xy plane, below the eel
    grid.position.set(-0.5, 0, -0.12);
    this.scene.add(grid);
    this.eel = new Group();
    this.eel.matrixAutoUpdate = false;
    this.eel.matrix.copy(BODY_TO_SCENE);
    this.scene.add(this.eel);
    this.vertebrae = [];
    this.chosen = -1; // the tail vertebra once built
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  resetView() {
    // From above and a little to the side: the lateral wave shows, and so do the legs.
    this.camera.position.set(-0.5, -0.56, 0.7);
    this.controls.target.set(-0.5, 0, 0);
    this.controls.update();
  }

  /**
   * (Re)builds the vertebrae for a design: `pivots` A_1, A_2 (the core's arrays, design units).
   * @param {number} n @param {import("vertebra-wasm").Vec3[]} pivotArrays
   * @param {import("vertebra-wasm").Body} body
   */
  build(n, pivotArrays, body) {
    const pivots = pivotArrays.map(toVector3);
    for (const v of this.vertebrae) this.eel.remove(v.group, v.spacer);
    if (this.head) this.eel.remove(this.head, this.tail);
    const baseZ = Math.min(pivots[0].z, pivots[1].z);
    this.vertebrae = Array.from({ length: n }, (_, k) => new VertebraParts(k, pivots, baseZ));
    for (const v of this.vertebrae) this.eel.add(v.group, v.spacer);
    const skin = partMaterial(SKIN, { roughness: 0.7 });
    // Head: half an ellipsoid from the first base plate to the snout (the head's frame is the
    // world's); tail: a laterally flattened cone from the last platform to the tip.
    const headLength = body.headLength + baseZ * UNIT;
    this.head = new Mesh(new SphereGeometry(1, 32, 16, 0, 2 * Math.PI, 0, Math.PI / 2), skin);
    this.head.rotation.x = -Math.PI / 2; // the hemisphere's +y toward −z
    this.head.scale.set(SEMI_MAJOR * UNIT, headLength, SEMI_MINOR * UNIT);
    this.head.position.z = (baseZ - PLATE) * UNIT;
    this.head.userData.name = "head";
    const cone = new ConeGeometry(1, 1, 32);
    cone.translate(0, 0.5, 0);
    cone.rotateX(Math.PI / 2); // along +z from its base at z = 0
    this.tail = new Mesh(cone, skin);
    this.tail.matrixAutoUpdate = false;
    this.tailLength = body.tailLength;
    this.eel.add(this.head, this.tail);
    this.choose(Math.min(Math.max(this.chosen, 0), n - 1));
  }

  choose(k) {
    this.chosen = k;
    this.vertebrae.forEach((v, i) => {
      v.ring.visible = i === k;
    });
  }

  /** Draws frame `f` of Swimmer.frame. */
  update(f) {
    if (f.n !== this.vertebrae.length) return;
    const scale = new Matrix4().makeScale(UNIT, UNIT, UNIT);
    let before = new Matrix4(); // the world frame of the segment before wrist k
    for (let k = 0; k < f.n; k++) {
      const at = new Matrix4().setPosition(vector3At(f.positions, 3 * k));
      const v = this.vertebrae[k];
      v.group.matrix.copy(at).multiply(before).multiply(scale);
      v.update(f, k);
      const after = rotationAt(f.rotations, 9 * k);
      // The spacer ends at the next base plate, one spacing minus the wrist below O.
      const spacerLength = f.spacing / UNIT + Math.min(this.vertebrae[k].base.position.z, 0);
      const stretch = new Matrix4().makeScale(UNIT, UNIT, spacerLength * UNIT);
      v.spacer.matrix.copy(at).multiply(after).multiply(stretch);
      v.spacer.visible = k + 1 < f.n;
      if (k + 1 === f.n) {
        const tail = new Matrix4().makeScale(0.9 * SEMI_MAJOR * UNIT, 0.35 * UNIT, this.tailLength);
        this.tail.matrix.copy(at).multiply(after).multiply(tail);
      }
      before = after;
    }
    this.renderer.render(this.scene, this.camera);
  }

  resize() {
    fitToBox(this);
    this.renderer.render(this.scene, this.camera);
  }
}
