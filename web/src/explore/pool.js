// Workers for the explorations: a job is split over `size` workers (two for sweeps), its
// messages go to one handler, and cancelling terminates them at once (a wasm call cannot be
// interrupted otherwise); fresh workers are started for the next job.

export class Pool {
  constructor(size) {
    this.size = size;
    this.workers = [];
    this.job = 0;
  }

  /** Runs `messages` (one per worker, at most `size`); `onMessage(data)` gets every reply. */
  run(messages, onMessage) {
    this.cancel();
    this.job += 1;
    const job = this.job;
    let open = messages.length;
    messages.forEach((m, k) => {
      this.workers[k] ??= new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
      const w = this.workers[k];
      w.onmessage = ({ data }) => {
        if (job !== this.job) return;
        if (data.type === "done" || data.type === "error") open -= 1;
        onMessage({ ...data, finished: open === 0 && data.type === "done" });
      };
      w.onerror = (e) => onMessage({ type: "error", message: e.message ?? "the worker failed" });
      w.postMessage({ ...m, id: job });
    });
    return job;
  }

  /** Stops the running job, if any. */
  cancel() {
    if (!this.busy) return;
    for (const w of this.workers) w.terminate();
    this.workers = [];
  }

  /** Marks the job running (set by the views while they wait for replies). */
  set running(on) {
    this.busy = on;
  }
}
