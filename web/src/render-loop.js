// @ts-check
// When the page's 3D views draw (issue 14 item 1: a drag must not wait on the compositor). On a
// software WebGL (SwiftShader, software compositing) the browser reads every canvas drawn in a
// frame back on the main thread while it commits the frame, waiting there for the GPU process
// to draw it: so the page draws at most one view per frame (the views take turns, frame()),
// none while its canvas is off screen or its pane hidden (it draws when it comes back), and
// into a drawing buffer of a quarter of the pixels while a value is dragged (the CSS size is
// kept: the browser scales it up), at full resolution again once the input rests.

/** The drawing buffer's scale (per side) while a value is dragged: a quarter of the pixels. */
export const DRAFT_SCALE = 0.5;

/** A WebGL renderer's name that says it runs on the CPU (SwiftShader, llvmpipe). */
export const SOFTWARE_GL = /swiftshader|llvmpipe|software/i;

/** The views waiting for a frame. */
/** @type {Set<RenderLoop>} */
const waiting = new Set();
let frameAsked = false;
/** A view draws on a software WebGL: one view per frame (on a GPU all draw in one frame). */
let onePerFrame = false;

/** Asks for the shared frame that draws `loop` (or another waiting view before it). */
function schedule(loop) {
  waiting.add(loop);
  if (frameAsked) return;
  frameAsked = true;
  requestAnimationFrame(frame);
}

/**
 * One animation frame: draws the waiting view drawn longest ago (the two views alternate while
 * both change, as while a design is dragged), the others at the next frames; a view asked
 * urgently (the paper-resolution workspace when the input rests) goes first. On a software
 * WebGL the browser reads every canvas drawn in a frame back to the CPU on the main thread
 * while it commits the frame (waiting for the GPU process to draw it), so two views in one frame
 * were one task of over 50 ms; one view per frame halves it. On a GPU (no read-back) every
 * waiting view draws in the frame.
 */
function frame() {
  frameAsked = false;
  if (!onePerFrame) {
    const all = [...waiting];
    waiting.clear();
    for (const loop of all) loop.run();
    return;
  }
  // A view whose canvas was resized since it last drew (its box changed) shows blank until it
  // draws: it draws in this frame, whatever the turn.
  const resized = [...waiting].filter((loop) => loop.resized());
  if (resized.length) {
    for (const loop of resized) {
      waiting.delete(loop);
      loop.run();
    }
    if (waiting.size) {
      frameAsked = true;
      requestAnimationFrame(frame);
    }
    return;
  }
  /** @type {RenderLoop | undefined} */
  let next;
  /** @param {RenderLoop} a @param {RenderLoop} b */
  const before = (a, b) => (a.urgent !== b.urgent ? a.urgent : a.drawnAt < b.drawnAt);
  for (const loop of waiting) if (!next || before(loop, next)) next = loop;
  if (!next) return;
  waiting.delete(next);
  // A view that could not draw (hidden meanwhile) gives its frame to the next one.
  if (!next.run()) return frame();
  if (waiting.size) {
    frameAsked = true;
    requestAnimationFrame(frame);
  }
}

export class RenderLoop {
  /**
   * @param {import("three").WebGLRenderer} renderer
   * @param {HTMLCanvasElement} canvas
   * @param {() => void} draw renders the scene (and what is drawn with it)
   * @param {() => boolean} [enabled] false while the view's pane is hidden
   */
  constructor(renderer, canvas, draw, enabled = () => true) {
    this.renderer = renderer;
    const gl = renderer.getContext();
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    if (
      SOFTWARE_GL.test(String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)))
    )
      onePerFrame = true;
    this.draw = draw;
    /** The canvas's id, for the e2e timings. */
    this.name = canvas.id;
    this.enabled = enabled;
    /** The pixel ratio at rest (createViewport's). */
    this.fullRatio = renderer.getPixelRatio();
    /** The pixel ratio of the next frame drawn (draft). */
    this.ratio = this.fullRatio;
    this.pending = false;
    /** Asked to draw before the other views (request). */
    this.urgent = false;
    /** @type {string | undefined} the drawing buffer's size when it last drew */
    this.drawnSize = undefined;
    /** When it last drew (performance.now()), to alternate the views. */
    this.drawnAt = -Infinity;
    /** A frame was asked for while the canvas could not be seen. */
    this.missed = false;
    this.onScreen = true;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.restTimer = undefined;
    new IntersectionObserver((entries) => {
      const entry = entries.at(-1);
      if (!entry) return;
      this.onScreen = entry.isIntersecting;
      if (this.onScreen && this.missed) this.request();
    }).observe(canvas);
  }

  /** The drawing buffer's size now, as "width×height". */
  size() {
    const c = this.renderer.domElement;
    return `${c.width}×${c.height}`;
  }

  /** True when the canvas was resized (and so cleared) since this view last drew. */
  resized() {
    return this.drawnSize !== undefined && this.size() !== this.drawnSize;
  }

  /** True while the drawing buffer is reduced (or will be at the next frame). */
  get drafting() {
    return this.ratio !== this.fullRatio;
  }

  /**
   * Asks for one frame (several calls before it are one frame); `urgent`: before the other
   * views waiting.
   */
  request(urgent = false) {
    if (urgent) this.urgent = true;
    if (this.pending) return;
    if (!this.onScreen || !this.enabled()) {
      this.missed = true;
      return;
    }
    this.pending = true;
    schedule(this);
  }

  /** Draws the frame asked for (called by the shared frame, at most one view per frame). */
  run() {
    this.pending = false;
    this.urgent = false;
    this.missed = false;
    // Hidden or scrolled away since it asked: drawn when it is back.
    if (!this.onScreen || !this.enabled()) {
      this.missed = true;
      return false;
    }
    // Only the drawing buffer: setPixelRatio keeps the canvas's CSS size.
    if (this.renderer.getPixelRatio() !== this.ratio) this.renderer.setPixelRatio(this.ratio);
    const at = performance.now();
    this.draw();
    this.drawnAt = at;
    this.drawnSize = this.size();
    // The e2e timings (explore.test.mjs) collect the draws when they define the array.
    /** @type {any} */ (globalThis).__vertebraDraws?.push({
      view: this.name,
      at,
      ms: performance.now() - at,
      draft: this.drafting,
      calls: this.renderer.info.render.calls,
      triangles: this.renderer.info.render.triangles,
      px: this.renderer.domElement.width * this.renderer.domElement.height,
    });
    return true;
  }

  /**
   * A reduced drawing buffer while `on` (an input is dragged), the full one otherwise; with
   * `on`, full resolution comes back by itself `restAfter` ms after the last call.
   */
  draft(on, restAfter = 300) {
    clearTimeout(this.restTimer);
    if (on) this.restTimer = setTimeout(() => this.draft(false), restAfter);
    this.ratio = on ? this.fullRatio * DRAFT_SCALE : this.fullRatio;
    // The buffer is resized when the view next draws (run), in the same frame: a canvas
    // resized and not drawn in that frame would show blank until its turn.
    if (this.renderer.getPixelRatio() !== this.ratio) this.request();
  }
}
