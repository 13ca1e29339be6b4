// @ts-check
// Workers for the explorations: a job is split over `size` workers (two for sweeps), its
// messages go to one handler, and cancelling a job still running terminates its workers at
// once (a wasm call cannot be interrupted otherwise); fresh workers take the next job.

export class Pool {
  constructor(size) {
    this.size = size;
    this.workers = [];
    this.job = 0;
    /** Workers of the current job that have not finished. */
    this.open = 0;
  }

  /** Runs `messages` (one per worker, at most `size`); `onMessage(data)` gets every reply. */
  run(messages, onMessage) {
    this.cancel();
    this.job += 1;
    const job = this.job;
    this.open = messages.length;
    messages.forEach((m, k) => {
      this.workers[k] ??= new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
      const w = this.workers[k];
      w.onmessage = ({ data }) => {
        if (job !== this.job) return;
        if (data.type === "done" || data.type === "error") this.open -= 1;
        onMessage({ ...data, finished: this.open === 0 && data.type === "done" });
      };
      w.onerror = (e) => {
        if (job !== this.job) return;
        this.open = 0;
        onMessage({ type: "error", message: e.message ?? "the worker failed" });
      };
      w.postMessage({ ...m, id: job });
    });
    return job;
  }

  /** Stops the running job, if any (its replies are dropped). */
  cancel() {
    if (this.open === 0) return;
    for (const w of this.workers) w.terminate();
    this.workers = [];
    this.open = 0;
    this.job += 1;
  }
}
