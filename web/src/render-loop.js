// @ts-check
// When the page's 3D views draw (issue 14 item 1: a drag must not wait on the compositor). On a
// software WebGL (SwiftShader) the cost of a frame is the compositor's copy of every canvas
// drawn, proportional to its pixels; so a view draws at most once per frame, not at all while
// its canvas is off screen or its pane hidden (it draws when it comes back), and into a drawing
// buffer of a quarter of the pixels while a value is dragged (the CSS size is kept: the browser
// scales it up), at full resolution again once the input rests.

/** The drawing buffer's scale (per side) while a value is dragged: a quarter of the pixels. */
export const DRAFT_SCALE = 0.5;

export class RenderLoop {
  /**
   * @param {import("three").WebGLRenderer} renderer
   * @param {HTMLCanvasElement} canvas
   * @param {() => void} draw renders the scene (and what is drawn with it)
   * @param {() => boolean} [enabled] false while the view's pane is hidden
   */
  constructor(renderer, canvas, draw, enabled = () => true) {
    this.renderer = renderer;
    this.draw = draw;
    this.enabled = enabled;
    /** The pixel ratio at rest (createViewport's). */
    this.fullRatio = renderer.getPixelRatio();
    this.pending = false;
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

  /** True while the drawing buffer is reduced. */
  get drafting() {
    return this.renderer.getPixelRatio() !== this.fullRatio;
  }

  /** Asks for one frame (several calls before it are one frame). */
  request() {
    if (this.pending) return;
    if (!this.onScreen || !this.enabled()) {
      this.missed = true;
      return;
    }
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.missed = false;
      this.draw();
    });
  }

  /**
   * A reduced drawing buffer while `on` (an input is dragged), the full one otherwise; with
   * `on`, full resolution comes back by itself `restAfter` ms after the last call.
   */
  draft(on, restAfter = 300) {
    clearTimeout(this.restTimer);
    if (on) this.restTimer = setTimeout(() => this.draft(false), restAfter);
    const ratio = on ? this.fullRatio * DRAFT_SCALE : this.fullRatio;
    if (this.renderer.getPixelRatio() === ratio) return;
    // Only the drawing buffer: setPixelRatio keeps the canvas's CSS size.
    this.renderer.setPixelRatio(ratio);
    this.request();
  }
}
