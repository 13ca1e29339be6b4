// The 3D workspace (Fig. 18: stacked slices (tilt cos φ, tilt sin φ, ψ)) and the joint space
// (Fig. 21: θ1, θ2, θ3) as surfaces, degrees on every axis, with the current pose as a ball.

import {
  AxesHelper,
  BufferAttribute,
  BufferGeometry,
  DoubleSide,
  GridHelper,
  LineBasicMaterial,
  LineLoop,
  Mesh,
  MeshStandardMaterial,
  SphereGeometry,
  Vector3,
} from "three";
import { createViewport, fitToBox } from "./scene.js";

export class SpaceView {
  constructor(canvas) {
    this.canvas = canvas;
    Object.assign(
      this,
      createViewport(canvas, {
        background: 0xf4f2ee,
        camera: [40, 0.5, 5000],
        lights: { ground: 0x8a8070, hemisphere: 1.5, sun: 1.6, sunAt: [1, -2, 3] },
      }),
    );
    this.controls.addEventListener("change", () => this.requestRender());
    this.material = new MeshStandardMaterial({
      color: 0x56b4e9,
      roughness: 0.6,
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
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.visible = false;
  }

  /** Shows a mesh {positions: Float64Array (degrees), indices: Uint32Array}; frames it on first show. */
  setMesh(mesh, reframe) {
    const g = new BufferGeometry();
    g.setAttribute("position", new BufferAttribute(Float32Array.from(mesh.positions), 3));
    g.setIndex(new BufferAttribute(Uint32Array.from(mesh.indices), 1));
    g.computeVertexNormals();
    g.computeBoundingSphere();
    this.surface.geometry.dispose();
    this.surface.geometry = g;
    const { center, radius } = g.boundingSphere;
    this.marker.scale.setScalar(Math.max(radius * 0.045, 0.5));
    for (const h of this.helpers) this.scene.remove(h);
    const size = Math.ceil((radius * 2.2) / 10) * 10;
    const grid = new GridHelper(size, size / 10, 0xb9b2a5, 0xdedad2);
    grid.rotation.x = Math.PI / 2; // into the xy plane (z up)
    grid.position.set(center.x, center.y, center.z - radius);
    const axes = new AxesHelper(radius * 1.2);
    axes.position.copy(center).setZ(center.z - radius);
    this.helpers = [grid, axes];
    this.scene.add(grid, axes);
    if (reframe || !this.framed) {
      this.controls.target.copy(center);
      this.camera.position.copy(center).add(new Vector3(1.6, -2.2, 1.2).multiplyScalar(radius));
      this.camera.near = radius / 100;
      this.camera.far = radius * 100;
      this.camera.updateProjectionMatrix();
      this.controls.update();
      this.framed = true;
    }
    this.requestRender();
  }

  /** The current pose (degrees) and, for the workspace, the current slice's boundary ring. */
  setPoint(p, ring = null) {
    this.marker.position.set(p[0], p[1], p[2]);
    if (ring) {
      const g = new BufferGeometry();
      g.setAttribute("position", new BufferAttribute(Float32Array.from(ring), 3));
      this.ring.geometry.dispose();
      this.ring.geometry = g;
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
    this.requestRender();
  }

  requestRender() {
    if (this.pending || !this.visible) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
    });
  }
}
