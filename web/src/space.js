// @ts-check
// The 3D workspace (Fig. 18: stacked slices (tilt cos φ, tilt sin φ, ψ)) and the joint space
// (Fig. 21: θ1, θ2, θ3) as surfaces, degrees on every axis, with the current pose as a ball.

import {
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  GridHelper,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Mesh,
  MeshLambertMaterial,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
} from "three";
import { CSS2DObject, CSS2DRenderer } from "three/addons/renderers/CSS2DRenderer.js";
import { RenderLoop } from "./render-loop.js";
import { createViewport, fitToBox } from "./scene.js";
import { niceStep, tickLabels } from "./ticks.js";

/** The axes of each surface (degrees), x red, y green, z blue as on the page's other views. */
export const AXIS_NAMES = {
  workspace: ["tilt·cos φ (°)", "tilt·sin φ (°)", "torsion ψ (°)"],
  joints: ["θ₁ − home (°)", "θ₂ − home (°)", "θ₃ − home (°)"],
};
const AXIS_COLORS = [0xd55e00, 0x009e73, 0x0072b2];
/** The least room between an axis name and the view's edge (CSS px). */
const LABEL_MARGIN = 3;
/** Scratch vector for a label's projection. */
const LABEL_AT = new Vector3();
/** Views narrower than this (CSS px) show no tick numbers. */
const COMPACT_PX = 340;

/** The standard views: directions from the target to the camera (z up). */
export const STANDARD_VIEWS = {
  top: [0, -0.001, 1],
  front: [0, -1, 0],
  side: [1, 0, 0],
  iso: [1.6, -2.2, 1.2],
};

/** A tick step of about `span`/6 from 1, 2, 5 × 10ⁿ. */
const tickStep = (span) => niceStep(span / 6);

/** What the axes drawn for a box depend on: the kind and each axis' ticks. */
function axesKey(box, kind) {
  const lo = [box.min.x, box.min.y, box.min.z].map((v) => Math.min(v, 0));
  const hi = [box.max.x, box.max.y, box.max.z].map((v) => Math.max(v, 0));
  const span = Math.max(...hi.map((h, i) => h - lo[i]));
  const step = tickStep(span);
  const ticks = lo.map((l, a) => [Math.floor(l / step), Math.ceil(hi[a] / step)]);
  return JSON.stringify([kind, step, ticks, Math.ceil((span * 1.2) / step)]);
}

export class SpaceView {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    /** @type {(() => void) | undefined} called after each frame is drawn (tests, labels) */
    this.onRender = undefined;
    const viewport = createViewport(canvas, {
      background: 0xf4f2ee,
      camera: [40, 0.5, 5000],
      lights: { ground: 0x8a8070, hemisphere: 1.5, sun: 1.6, sunAt: [1, -2, 3] },
    });
    this.renderer = viewport.renderer;
    this.scene = viewport.scene;
    this.camera = viewport.camera;
    this.controls = viewport.controls;
    this.loop = new RenderLoop(
      this.renderer,
      canvas,
      () => {
        // A translucent two-sided surface is drawn in two passes (back faces, then front):
        // one pass while a value is dragged (the vertices are the cost on a software WebGL).
        this.material.forceSinglePass = this.loop.drafting;
        this.renderer.render(this.scene, this.camera);
        this.labels.render(this.scene, this.camera);
        this.onRender?.();
      },
      () => this.visible,
    );
    this.controls.addEventListener("change", () => this.requestRender());
    // Diffuse shading (Lambert): on a software WebGL a fifth cheaper per frame than the
    // physically based material, and a translucent surface shows no highlight anyway.
    this.material = new MeshLambertMaterial({
      color: 0x56b4e9,
      side: DoubleSide,
      transparent: true,
      opacity: 0.72,
      depthWrite: false,
    });
    this.surface = new Mesh(new BufferGeometry(), this.material);
    this.scene.add(this.surface);
    this.marker = new Mesh(
      new SphereGeometry(1, 20, 14),
      // Drawn over the translucent surface so the pose is never hidden inside it.
      // (transparent, so it is sorted after the surface and drawn last, by renderOrder).
      new MeshStandardMaterial({ color: 0xd55e00, depthTest: false, transparent: true }),
    );
    this.marker.renderOrder = 10;
    this.scene.add(this.marker);
    this.ring = new LineLoop(
      new BufferGeometry(),
      new LineBasicMaterial({ color: 0x1d1d1f, depthTest: false, transparent: true }),
    );
    this.ring.renderOrder = 9;
    this.scene.add(this.ring);
    this.helpers = [];
    // Axis names and tick numbers as DOM text over the canvas (readable, selectable, tested).
    this.labels = new CSS2DRenderer();
    this.labels.domElement.className = "axis-labels";
    this.labels.domElement.setAttribute("aria-hidden", "true");
    canvas.parentElement.append(this.labels.domElement);
    this.kind = "workspace";
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.visible = false;
  }

  /**
   * Shows a mesh {positions (degrees), indices: Uint32Array, normals?} of `kind` ("workspace"
   * or "joints"); frames it on first show. `live`: a preview while dragging (the axes' labels
   * are kept when their ticks are the same); `draft`: the value may still move (the reduced
   * drawing buffer, render-loop.js), `live` by default.
   */
  setMesh(mesh, reframe, kind = this.kind, { live = false, draft = live } = {}) {
    this.kind = kind;
    // An empty workspace (no valid orientation at all): nothing to draw or frame.
    this.surface.visible = mesh.positions.length > 0;
    if (!this.surface.visible) {
      this.requestRender();
      return;
    }
    // While a value is dragged: a quarter of the pixels; full resolution when it is let go
    // (or after 1.5 s without a new mesh, if that never comes).
    this.loop.draft(draft, 1500);
    const g = this.geometryFor(mesh);
    g.computeBoundingSphere();
    const { center, radius } = g.boundingSphere;
    this.marker.scale.setScalar(Math.max(radius * 0.045, 0.5));
    g.computeBoundingBox();
    this.drawAxes(g.boundingBox, live);
    this.bounds = { center: center.clone(), radius };
    // A surface that grew or shrank a lot while a design is dragged is framed again.
    const rescaled = this.framed && (radius > 1.6 * this.framed || radius < this.framed / 1.6);
    if (reframe || !this.framed || rescaled) {
      this.camera.near = radius / 100;
      this.camera.far = radius * 100;
      this.standardView(reframe || !this.framed ? "iso" : (this.canvas.dataset.view ?? "iso"));
      this.framed = radius;
    }
    // A final surface (not a preview) is drawn before the other view waiting.
    this.loop.request(!live);
  }

  /**
   * The surface's geometry holding `mesh`: the one on screen, its buffers overwritten in place,
   * when the sizes match (the same rays and slices, as while a value is dragged: no new GPU
   * buffers), a new one otherwise.
   */
  geometryFor(mesh) {
    // The worker's arrays as they came (transferred, Float32 positions and normals): no copy.
    const f32 = (a) => (a instanceof Float32Array ? a : Float32Array.from(a));
    const old = this.surface.geometry;
    const pos = old.getAttribute("position");
    const nor = old.getAttribute("normal");
    const index = old.getIndex();
    if (
      mesh.normals &&
      pos?.array.length === mesh.positions.length &&
      nor?.array.length === mesh.normals.length &&
      index?.array.length === mesh.indices.length
    ) {
      for (const [attr, data] of [
        [pos, mesh.positions],
        [nor, mesh.normals],
        [index, mesh.indices],
      ]) {
        attr.array.set(data);
        attr.needsUpdate = true;
      }
      return old;
    }
    const g = new BufferGeometry();
    g.setAttribute("position", new BufferAttribute(f32(mesh.positions), 3));
    g.setIndex(new BufferAttribute(mesh.indices, 1));
    if (mesh.normals) g.setAttribute("normal", new BufferAttribute(f32(mesh.normals), 3));
    else g.computeVertexNormals();
    old.dispose();
    this.surface.geometry = g;
    return g;
  }

  /**
   * Axes through the origin (ψ = 0, θ − home = 0) spanning the surface's box, with ticks and
   * numbers in degrees and the axis names at their ends; a grid under the surface.
   */
  drawAxes(box, live = false) {
    // While a design is dragged, the same ticks keep their labels (no DOM rebuild per frame);
    // the final surface redraws them exactly.
    const key = axesKey(box, this.kind);
    if (live && key === this.axesKey) return;
    this.axesKey = key;
    for (const h of this.helpers) {
      this.scene.remove(h);
      h.traverse?.((o) => o.element?.remove());
    }
    this.helpers = [];
    const lo = [box.min.x, box.min.y, box.min.z].map((v) => Math.min(v, 0));
    const hi = [box.max.x, box.max.y, box.max.z].map((v) => Math.max(v, 0));
    const span = Math.max(...hi.map((h, i) => h - lo[i]));
    const step = tickStep(span);
    const tick = span * 0.02;
    const names = AXIS_NAMES[this.kind];
    const data = [];
    this.axisLines = [];
    for (let a = 0; a < 3; a++) {
      const from = Math.floor(lo[a] / step) * step;
      const to = Math.ceil(hi[a] / step) * step;
      const pts = [];
      const at = (v, off = [0, 0, 0]) => {
        const p = [off[0], off[1], off[2]];
        p[a] += v;
        return p;
      };
      pts.push(...at(from), ...at(to + step * 0.6));
      // Ticks across the axis (along the next axis, or x for z).
      const across = [0, 0, 0];
      across[a === 2 ? 0 : (a + 1) % 2] = tick;
      const ticks = [];
      for (let v = from; v <= to + 1e-9; v += step) {
        const t = Math.round(v / step) * step;
        ticks.push(t);
        pts.push(
          ...at(
            t,
            across.map((c) => -c),
          ),
          ...at(t, across),
        );
      }
      const g = new BufferGeometry();
      g.setAttribute("position", new BufferAttribute(Float32Array.from(pts), 3));
      const line = new LineSegments(
        g,
        new LineBasicMaterial({ color: AXIS_COLORS[a], depthTest: false, transparent: true }),
      );
      line.renderOrder = 8;
      const labels = tickLabels(ticks);
      for (const [i, t] of ticks.entries()) {
        if (t === 0 && a > 0) continue; // one "0" at the origin
        line.add(
          this.label(
            labels[i],
            at(
              t,
              across.map((c) => 3 * c),
            ),
            "tick",
          ),
        );
      }
      const name = this.label(names[a], at(to + step * 0.75), "name");
      // The name wears its axis's colour, so names near each other still say which is which.
      name.element.style.borderLeftColor = `#${AXIS_COLORS[a].toString(16).padStart(6, "0")}`;
      line.add(name);
      this.scene.add(line);
      this.helpers.push(line);
      this.axisLines[a] = line;
      data.push({ name: names[a], from, to, step, ticks });
    }
    const size = Math.ceil((span * 1.2) / step) * step;
    const grid = new GridHelper(size, Math.round(size / step), 0xb9b2a5, 0xdedad2);
    grid.rotation.x = Math.PI / 2; // into the xy plane (z up)
    grid.position.set((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2]);
    this.scene.add(grid);
    this.helpers.push(grid);
    // What the axes say, for tests and screen readers.
    this.canvas.dataset.axes = JSON.stringify(data);
  }

  /** @param {string} text @param {number[]} position [x, y, z] @param {string} kind */
  label(text, position, kind) {
    const div = document.createElement("div");
    div.className = `axis-label ${kind}`;
    div.textContent = text;
    const o = new CSS2DObject(div);
    o.position.fromArray(position);
    // An axis name is never cut at the view's edge (a small view: the design pane's, a phone's,
    // an iframe's): moved towards the centre as far as it would overflow.
    if (kind === "name") o.onAfterRender = () => this.keepInside(o);
    return o;
  }

  /**
   * Places a label (CSS2DRenderer has just put its centre at its anchor's projection) so its
   * box lies inside the view with a margin: its centre clamped into the view shrunk by half the
   * box. The box is measured once per label (one layout when the axes are rebuilt), not per
   * frame; a label wider than the view is centred.
   * @param {CSS2DObject} o
   */
  keepInside(o) {
    const el = o.element;
    if (!o.userData.size) {
      const w = el.offsetWidth;
      const h = el.offsetHeight;
      if (!w || !h) return; // not laid out yet (a hidden pane): measured at a later frame
      o.userData.size = [w, h];
    }
    const [w, h] = o.userData.size;
    const { width, height } = this.labels.getSize();
    const at = LABEL_AT.setFromMatrixPosition(o.matrixWorld).project(this.camera);
    const inside = (v, half, room) =>
      2 * (half + LABEL_MARGIN) > room
        ? room / 2
        : Math.min(Math.max(v, half + LABEL_MARGIN), room - half - LABEL_MARGIN);
    const x = inside(((at.x + 1) / 2) * width, w / 2, width);
    const y = inside(((1 - at.y) / 2) * height, h / 2, height);
    el.style.transform = `translate(-50%, -50%) translate(${x}px, ${y}px)`;
  }

  /** Looks at the surface from a standard direction: "top", "front", "side" or "iso". */
  standardView(name) {
    const dir = STANDARD_VIEWS[name];
    if (!dir || !this.bounds) return;
    const { center, radius } = this.bounds;
    const d = new Vector3(...dir).normalize().multiplyScalar(radius * 3.8);
    this.controls.target.copy(center);
    this.camera.position.copy(center).add(d);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.canvas.dataset.view = name;
    // The axis pointing at the viewer would print its labels over the origin: hidden.
    const along = { top: 2, front: 1, side: 0 }[name];
    (this.axisLines ?? []).forEach((line, a) => {
      line.visible = a !== along;
    });
    this.requestRender();
  }

  /** The current pose (degrees) and, for the workspace, the current slice's boundary ring. */
  setPoint(p, ring = null) {
    this.marker.position.set(p[0], p[1], p[2]);
    if (ring) {
      // The slice's ring changes with every pose and live value: written into the buffer on
      // the GPU (its draw range the ring's points) while it fits, a larger buffer otherwise.
      const pos = this.ring.geometry.getAttribute("position");
      if (pos && pos.array.length >= ring.length) {
        pos.array.set(ring);
        pos.needsUpdate = true;
      } else {
        const g = new BufferGeometry();
        const room = new Float32Array(Math.max(ring.length, 3) * 2);
        room.set(ring);
        g.setAttribute("position", new BufferAttribute(room, 3));
        this.ring.geometry.dispose();
        this.ring.geometry = g;
      }
      this.ring.geometry.setDrawRange(0, ring.length / 3);
    }
    this.ring.visible = Boolean(ring);
    this.canvas.dataset.point = p.map((x) => x.toFixed(4)).join(",");
    this.requestRender();
  }

  show(visible) {
    this.visible = visible;
    if (visible) this.resize();
  }

  resize() {
    fitToBox(this);
    const box = this.canvas.parentElement;
    this.labels.setSize(Math.max(box.clientWidth, 1), Math.max(box.clientHeight, 1));
    // A small view (the design pane's, beside the cross-section) keeps the axis names and
    // drops the tick numbers, which would pile up over the surface (layout.css).
    this.labels.domElement.classList.toggle("compact", box.clientWidth < COMPACT_PX);
    this.requestRender();
  }

  /** One frame at the next display refresh, if the view is shown and on screen. */
  requestRender() {
    this.loop.request();
  }
}
