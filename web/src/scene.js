// @ts-check
// The vertebra in three.js (Figs. 5, 11, 15, 16): plates, legs 1 and 2, leg 3's axes, the limit
// cones, the fixed and mobile frames. World frame = the paper's fixed frame, Z up.

import {
  AmbientLight,
  Color,
  DirectionalLight,
  Group,
  HemisphereLight,
  PerspectiveCamera,
  Raycaster,
  Scene,
  TOUCH,
  Vector2,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { toDeg, toRad } from "./kinematics/wasm.js";
import {
  arrow,
  ball,
  bar,
  ellipticPlate,
  limitCone,
  partMaterial,
  placeBar,
  pointArrow,
  setBroken,
  shapeCone,
} from "./parts.js";
import { RenderLoop, SOFTWARE_GL } from "./render-loop.js";
import { poseToThree } from "./three-adapters.js";

/** @typedef {import("vertebra-wasm").PoseGeometry} PoseGeometry */

// Okabe–Ito colours (colour-blind safe); broken parts turn red (parts.js BROKEN).
const LEG_COLORS = [0x0072b2, 0xcc79a7];
const LEG3 = 0x009e73;
const PLATE = 0xb9b2a5;
// The prototype's section is 150 × 100 mm (Fig. 6); the unit mechanism has ρ = p = 1, so one unit is
// 50 mm and the plates' semi-axes are 1.5 and 1.0, the major axis along the actuators' x.
const SEMI_MAJOR = 1.5;
const SEMI_MINOR = 1.0;
const PLATE_THICKNESS = 0.08;
const CAMERA_HOME = new Vector3(2.4, -3.0, 1.2);

/** Which drawn parts a broken constraint colours red. */
const BROKEN_PARTS = {
  unreachable_leg1: ["crank0", "rod0"],
  unreachable_leg2: ["crank1", "rod1"],
  working_mode_leg1: ["crank0", "rod0"],
  working_mode_leg2: ["crank1", "rod1"],
  leg3_singular: ["leg3"],
  det_a_sign: ["platform"],
  cone_b1: ["coneB0", "rod0"],
  cone_b2: ["coneB1", "rod1"],
  cone_c1: ["coneC0", "rod0"],
  cone_c2: ["coneC1", "rod1"],
  base_b1: ["crank0"],
  base_b2: ["crank1"],
  rod_rod: ["rod0", "rod1"],
};

/** True when WebGL runs on the CPU (SwiftShader, llvmpipe): drawing is then fill-rate bound. */
export function softwareRenderer() {
  const gl = document.createElement("canvas").getContext("webgl2");
  if (!gl) return true;
  const ext = gl.getExtension("WEBGL_debug_renderer_info");
  const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  gl.getExtension("WEBGL_lose_context")?.loseContext();
  return SOFTWARE_GL.test(name);
}

/**
 * A three.js viewport in the paper's frame (z up) on `canvas`: renderer (no multisampling on a
 * software renderer, where drawing is fill-rate bound; `softwareRatio` pixels rendered per pixel
 * shown there), scene, perspective camera (`camera` = [fov, near, far]), orbit controls and a
 * hemisphere, an ambient and a directional light. Shared by the vertebra, workspace and eel views.
 * @param {HTMLCanvasElement} canvas
 * @param {{
 *   background: number,
 *   camera: [number, number, number],
 *   lights: {
 *     ground: number, hemisphere: number, ambient?: number, sun: number,
 *     sunAt: [number, number, number],
 *   },
 *   softwareRatio?: number,
 * }} options
 */
export function createViewport(
  canvas,
  { background, camera: [fov, near, far], lights, softwareRatio },
) {
  const software = softwareRenderer();
  const renderer = new WebGLRenderer({ canvas, antialias: !software });
  const ratio = Math.min(window.devicePixelRatio, 2);
  renderer.setPixelRatio(software && softwareRatio ? softwareRatio : ratio);
  const scene = new Scene();
  scene.background = new Color(background);
  const view = new PerspectiveCamera(fov, 1, near, far);
  view.up.set(0, 0, 1); // the paper's z is up
  const controls = new OrbitControls(view, canvas);
  // Touch: one finger scrolls the page (OrbitControls set touch-action: none; pan-y gives the
  // vertical swipe back to the browser), two fingers rotate and pinch to zoom.
  canvas.style.touchAction = "pan-y";
  controls.touches = { ONE: null, TWO: TOUCH.DOLLY_ROTATE };
  scene.add(new HemisphereLight(0xffffff, lights.ground, lights.hemisphere));
  if (lights.ambient) scene.add(new AmbientLight(0xffffff, lights.ambient));
  const sun = new DirectionalLight(0xffffff, lights.sun);
  sun.position.set(...lights.sunAt);
  scene.add(sun);
  return { renderer, scene, camera: view, controls };
}

/** Sizes a view's renderer and camera to its canvas's parent box. */
export function fitToBox({ canvas, renderer, camera }) {
  const box = canvas.parentElement;
  const w = Math.max(box.clientWidth, 1);
  const h = Math.max(box.clientHeight, 1);
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}

export class VertebraView {
  /** @param {HTMLCanvasElement} canvas @param {HTMLElement} hoverLabel */
  constructor(canvas, hoverLabel) {
    this.canvas = canvas;
    this.hoverLabel = hoverLabel;
    // On a software renderer (SwiftShader) drawing is fill-rate bound: three pixels rendered
    // for four shown.
    const viewport = createViewport(canvas, {
      background: 0xf4f2ee,
      camera: [40, 0.05, 100],
      lights: { ground: 0x8a8070, hemisphere: 1.6, ambient: 0.4, sun: 1.8, sunAt: [3, -2, 6] },
      softwareRatio: 0.75,
    });
    this.renderer = viewport.renderer;
    this.scene = viewport.scene;
    this.camera = viewport.camera;
    this.controls = viewport.controls;
    this.loop = new RenderLoop(this.renderer, canvas, () => {
      this.renderer.render(this.scene, this.camera);
      this.frames = (this.frames ?? 0) + 1;
    });
    this.controls.target.set(0, 0, -0.4);
    this.controls.maxDistance = 30; // a link holds the camera within ±50 units
    this.controls.addEventListener("change", () => {
      this.canvas.dataset.camera = this.cameraState().join(",");
      this.requestRender();
    });
    this.resetView();

    this.materials = {};
    this.buildParts();
    this.raycaster = new Raycaster();
    this.pointer = new Vector2();
    canvas.addEventListener("pointermove", (e) => this.hover(e));
    canvas.addEventListener("pointerleave", (e) => {
      if (e.pointerType === "mouse") this.hoverLabel.hidden = true;
    });
    // A tap (touch, no hover) names the part under the finger for a few seconds.
    canvas.addEventListener("pointerdown", (e) => {
      this.down = { x: e.clientX, y: e.clientY, t: performance.now() };
    });
    canvas.addEventListener("pointerup", (e) => {
      const d = this.down;
      if (!d || e.pointerType === "mouse") return;
      if (Math.hypot(e.clientX - d.x, e.clientY - d.y) > 10 || performance.now() - d.t > 600)
        return;
      this.hover(e);
      clearTimeout(this.tapTimer);
      this.tapTimer = setTimeout(() => {
        this.hoverLabel.hidden = true;
      }, 4000);
    });
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  material(key, color, options) {
    this.materials[key] = partMaterial(color, options);
    return this.materials[key];
  }

  buildParts() {
    const s = this.scene;
    this.baseMaterial = this.material("base", PLATE, { transparent: true, opacity: 0.85 });
    this.base = ellipticPlate(
      SEMI_MAJOR,
      SEMI_MINOR,
      PLATE_THICKNESS,
      this.baseMaterial,
      "base plate (fixed, elliptic section 150 × 100 mm, Fig. 6)",
    );
    s.add(this.base);

    this.platform = new Group();
    this.platform.matrixAutoUpdate = false;
    const plate = ellipticPlate(
      SEMI_MAJOR,
      SEMI_MINOR,
      PLATE_THICKNESS,
      this.material("platform", 0xd8cfbf, { transparent: true, opacity: 0.55 }),
      "mobile platform (through C₁, C₂ and O)",
      -Math.PI / 4, // in the mobile frame the actuators' x is (x_m − y_m)/√2 at home
    );
    this.platform.add(plate);
    this.mobileFrame = [0xd55e00, 0x009e73, 0x0072b2].map((c, k) =>
      arrow(c, 0.9, 0.018, `mobile frame ${"xyz"[k]}_m (R_mobile)`),
    );
    this.mobileFrame.forEach((a, k) => {
      pointArrow(a, new Vector3(), new Vector3(Number(k === 0), Number(k === 1), Number(k === 2)));
      this.platform.add(a);
    });
    s.add(this.platform);

    this.fixedFrame = [0xd55e00, 0x009e73, 0x0072b2].map((c, k) =>
      arrow(c, 0.55, 0.03, `fixed frame ${"xyz"[k]} (R_fixed, x from A₂ to A₁)`),
    );
    this.fixedFrame.forEach((a, k) => {
      pointArrow(a, new Vector3(), new Vector3(Number(k === 0), Number(k === 1), Number(k === 2)));
      s.add(a);
    });

    this.legs = [0, 1].map((i) => {
      const n = i + 1;
      const crankMat = this.material(`crank${i}`, LEG_COLORS[i]);
      const rodMat = this.material(`rod${i}`, LEG_COLORS[i], { roughness: 0.3 });
      const leg = {
        motor: bar(
          this.material(`motor${i}`, 0x555555),
          0.07,
          `actuator of leg ${n}: revolute joint at A${n}, axis i${n}, angle θ${n}`,
        ),
        crank: bar(crankMat, 0.035, `crank A${n}B${n} of leg ${n} (length L${n})`),
        rod: bar(rodMat, 0.025, `rod B${n}C${n} of leg ${n} (length ρ${n})`),
        knee: ball(crankMat, 0.055, `joint B${n} (spherical on the prototype)`),
        tip: ball(rodMat, 0.05, `joint C${n} on the platform`),
        pivot: ball(crankMat, 0.05, `actuated joint A${n}`),
        coneB: limitCone(0x56b4e9, `joint-limit cone at B${n} (Fig. 16)`),
        coneC: limitCone(0xe69f00, `joint-limit cone at C${n} (Fig. 16)`),
      };
      this.materials[`coneB${i}`] = leg.coneB.material;
      this.materials[`coneC${i}`] = leg.coneC.material;
      for (const m of Object.values(leg)) s.add(m);
      return leg;
    });

    const leg3Mat = this.material("leg3", LEG3);
    this.leg3 = {
      post: bar(leg3Mat, 0.06, "leg 3: first revolute joint, axis z, angle θ₃ = yaw (actuated)"),
      yoke: bar(leg3Mat, 0.035, "leg 3: second revolute joint, axis y′ (pitch)"),
      roll: bar(leg3Mat, 0.03, "leg 3: third revolute joint, axis x″ (roll)"),
      centre: ball(leg3Mat, 0.07, "wrist centre O (the three axes of leg 3 meet here)"),
    };
    for (const m of Object.values(this.leg3)) s.add(m);
  }

  /**
   * Rebuilds what depends on the design only (the base plate height).
   * @param {PoseGeometry} homeGeometry the home pose's geometry (Kinematics.geometry)
   */
  setDesign(homeGeometry) {
    const zs = [...homeGeometry.pivots, ...homeGeometry.knees].map((p) => p[2]);
    this.baseZ = Math.min(-1, ...zs) - 0.14;
    this.base.position.set(0, 0, this.baseZ - PLATE_THICKNESS);
  }

  /**
   * Draws one pose. `geometry` comes from Kinematics.geometry, `coneLimit` in radians, `broken`
   * the names of broken constraints.
   * @param {PoseGeometry} geometry
   * @param {number} coneLimit
   * @param {string[]} broken
   * @param {object} pose what is drawn, in degrees (for tests and screen readers)
   */
  update(geometry, coneLimit, broken, pose) {
    const g = poseToThree(geometry);
    this.platform.matrix.copy(g.rotation);
    this.platform.matrixWorldNeedsUpdate = true;
    this.legs.forEach((leg, i) => {
      const A = g.pivots[i];
      const axis = g.axes[i];
      placeBar(
        leg.motor,
        A.clone().addScaledVector(axis, -0.16),
        A.clone().addScaledVector(axis, 0.16),
      );
      leg.pivot.position.copy(A);
      placeBar(leg.crank, A, g.knees[i]);
      placeBar(leg.rod, g.knees[i], g.tips[i]);
      leg.knee.position.copy(g.knees[i]);
      leg.tip.position.copy(g.tips[i]);
      shapeCone(leg.coneB, g.knees[i], g.kneeConeAxes[i], coneLimit, 0.42);
      shapeCone(leg.coneC, g.tips[i], g.platformNormal.clone().negate(), coneLimit, 0.42);
    });
    placeBar(this.leg3.post, new Vector3(0, 0, this.baseZ ?? -1.14), new Vector3(0, 0, 0));
    placeBar(
      this.leg3.yoke,
      g.leg3Axes[1].clone().multiplyScalar(-0.28),
      g.leg3Axes[1].clone().multiplyScalar(0.28),
    );
    placeBar(
      this.leg3.roll,
      g.leg3Axes[2].clone().multiplyScalar(-0.2),
      g.leg3Axes[2].clone().multiplyScalar(0.2),
    );

    const red = new Set(broken.flatMap((name) => BROKEN_PARTS[name] ?? []));
    for (const [key, m] of Object.entries(this.materials)) setBroken(m, red.has(key));
    // What is drawn, for tests and screen readers: the pose in degrees.
    this.canvas.dataset.pose = JSON.stringify(pose);
    this.requestRender();
  }

  resetView() {
    this.setCamera([...CAMERA_HOME.toArray(), 0, 0, -0.4]);
  }

  /** The camera as [position x, y, z, target x, y, z] (design units, the paper's frame). */
  cameraState() {
    return [...this.camera.position.toArray(), ...this.controls.target.toArray()];
  }

  /** True when the camera is at its home (no need to write it in a link). */
  cameraAtHome() {
    const c = this.cameraState();
    const home = [...CAMERA_HOME.toArray(), 0, 0, -0.4];
    return c.every((x, k) => Math.abs(x - home[k]) < 1e-9);
  }

  setCamera(c) {
    this.camera.position.set(c[0], c[1], c[2]);
    this.controls.target.set(c[3], c[4], c[5]);
    this.controls.update();
    this.requestRender();
  }

  resize() {
    fitToBox(this);
    // A tall narrow box (a phone, a column): widen the vertical field of view so the plates'
    // width still fits (40° for boxes at least 1.2 times as wide as tall).
    const a = this.camera.aspect;
    const half = Math.atan(Math.tan(toRad(20)) * Math.max(1, 1.2 / a));
    this.camera.fov = toDeg(2 * half);
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  /** One frame at the next display refresh, if the canvas is on screen (render-loop.js). */
  requestRender() {
    this.loop.request();
  }

  hover(event) {
    const rect = this.canvas.getBoundingClientRect();
    this.pointer.set(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
    this.raycaster.setFromCamera(this.pointer, this.camera);
    const hit = this.raycaster
      .intersectObjects(this.scene.children, true)
      .find((h) => h.object.userData.name);
    if (!hit) {
      this.hoverLabel.hidden = true;
      this.hoverLabel.dataset.part = "";
      return;
    }
    this.hoverLabel.textContent = hit.object.userData.name;
    this.hoverLabel.dataset.part = hit.object.userData.name;
    // Kept inside the box (a label near the right edge would overflow a phone's screen).
    const x = Math.min(event.clientX - rect.left + 14, Math.max(rect.width - 240, 4));
    this.hoverLabel.style.left = `${x}px`;
    this.hoverLabel.style.top = `${event.clientY - rect.top + 10}px`;
    this.hoverLabel.hidden = false;
  }
}
