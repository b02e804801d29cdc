// Main-thread time of the frame loop's own work, measured with performance.now() around it: the
// physics (the one wasm call and reading its samples), the prediction, the top view (handing its
// frame to the worker that draws it, or drawing it where there is none), the plots (the same) and
// the rest (readouts).
// Kept in ring buffers (no allocation per frame) and read by `npm run bench` (bench/wasm-bench.mjs)
// through window.fourws.frameStats(), which returns {frames, medianMs, p99Ms, maxMs, meanMs,
// parts: {physics, prediction, view, plots, other} (each {medianMs, p99Ms}), samplesMs}.
// window.fourws.frameStats({reset: true}) clears them first.

const CAPACITY = 4096; // about 68 s at 60 fps
export const PARTS = ['physics', 'prediction', 'view', 'plots', 'other'];

export class FrameStats {
  constructor(capacity = CAPACITY) {
    this.capacity = capacity;
    this.total = new Float64Array(capacity);
    this.parts = PARTS.map(() => new Float64Array(capacity));
    this.count = 0; // frames recorded (may exceed capacity: the ring keeps the last ones)
    this._t0 = 0;
    this._last = 0;
    this._acc = new Float64Array(PARTS.length);
    this._on = false;
  }

  /** Starts timing a frame. */
  begin() {
    this._on = true;
    this._acc.fill(0);
    this._t0 = this._last = performance.now();
  }

  /** Charges the time since the last mark to part `i` (an index into PARTS); no-op outside a frame. */
  lap(i) {
    if (!this._on) return;
    const t = performance.now();
    this._acc[i] += t - this._last;
    this._last = t;
  }

  /** Ends the frame: the rest is charged to 'other'. */
  end() {
    if (!this._on) return;
    this.lap(PARTS.length - 1);
    this._on = false;
    const k = this.count % this.capacity;
    this.total[k] = this._last - this._t0;
    for (let i = 0; i < PARTS.length; i++) this.parts[i][k] = this._acc[i];
    this.count++;
  }

  reset() {
    this.count = 0;
  }

  /** Summary of the frames kept (rare path: allocates). */
  summary() {
    const n = Math.min(this.count, this.capacity);
    const parts = {};
    PARTS.forEach((name, i) => {
      parts[name] = summarize(this.parts[i].subarray(0, n));
    });
    return { frames: n, ...summarize(this.total.subarray(0, n)), parts, samplesMs: Array.from(this.total.subarray(0, n)) };
  }
}

/**
 * Median, 99th percentile (the sample below which 99 % of them lie), largest and mean of frame
 * times in ms; NaN for none. Also used by the benchmark for Chrome's traced frames
 * (bench/wasm-bench.mjs), so both tables mean the same by p99.
 */
export function summarize(values) {
  const v = Array.from(values).sort((a, b) => a - b);
  const n = v.length;
  const q = (p) => (n ? v[Math.min(n - 1, Math.floor(p * n))] : NaN);
  return { medianMs: q(0.5), p99Ms: q(0.99), maxMs: n ? v[n - 1] : NaN, meanMs: n ? v.reduce((a, b) => a + b, 0) / n : NaN };
}
