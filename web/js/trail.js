// The path driven, as a bounded ring buffer of ground positions (X, Y) in metres.
//
// A point is kept when the car has moved at least MIN_STEP_M since the last one, so a parked car
// does not fill the buffer; at 100 samples/s the capacity holds well over 60 s of driving.

const MIN_STEP_M = 0.04;

export class Trail {
  constructor(capacity = 16384) {
    this.capacity = capacity;
    this.x = new Float64Array(capacity);
    this.y = new Float64Array(capacity);
    this.epoch = 0; // clear() count, so that what is derived from the points (trail-path.js) knows
    this.clear();
  }

  clear() {
    this.epoch++;
    this.start = 0; // index of the oldest point
    this.length = 0;
    this.pushed = 0; // points kept since the clear (the newest point is number pushed − 1)
    this.lastX = NaN;
    this.lastY = NaN;
  }

  push(x, y) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    const dx = x - this.lastX;
    const dy = y - this.lastY;
    if (this.length > 0 && dx * dx + dy * dy < MIN_STEP_M * MIN_STEP_M) return;
    let i;
    if (this.length < this.capacity) {
      i = (this.start + this.length) % this.capacity;
      this.length++;
    } else {
      i = this.start;
      this.start = (this.start + 1) % this.capacity;
    }
    this.x[i] = x;
    this.y[i] = y;
    this.pushed++;
    this.lastX = x;
    this.lastY = y;
  }

  /** Ring index of the k-th oldest point. */
  index(k) {
    return (this.start + k) % this.capacity;
  }

  /** Writes [minX, minY, maxX, maxY] into `out`; returns false when empty. */
  bounds(out) {
    if (this.length === 0) return false;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const xs = this.x, ys = this.y;
    // The ring's (at most) two contiguous runs.
    const end = this.start + this.length;
    for (let run = 0; run < 2; run++) {
      const from = run === 0 ? this.start : 0;
      const to = run === 0 ? Math.min(end, this.capacity) : end - this.capacity;
      for (let i = from; i < to; i++) {
        const x = xs[i], y = ys[i];
        if (x < x0) x0 = x;
        if (x > x1) x1 = x;
        if (y < y0) y0 = y;
        if (y > y1) y1 = y;
      }
    }
    out[0] = x0; out[1] = y0; out[2] = x1; out[3] = y1;
    return true;
  }
}
