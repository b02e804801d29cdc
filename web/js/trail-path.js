// The path driven as the top view strokes it: the trail's points (trail.js) thinned to the few
// vertices that keep every point within a quarter of a device pixel of the drawn line.
//
// Why: in a browser without GPU raster the canvas rasterises its strokes on the main thread at the
// frame's commit, at a cost that grows with the number of vertices; a trail stored every 4 cm has
// hundreds of points per screen pixel of a gentle curve. The thinning is the streaming "sleeve"
// of Zhao & Saalfeld (1997): from the last vertex A, each later point P narrows a cone of
// directions (P's direction ± asin(tol/|AP|)); the first point outside it, or one that comes back
// towards A, makes the point before it a vertex. Every skipped point is then within tol of the
// line A–V and no more than tol past V, so within √2·tol of the segment drawn.
// It runs once per new point (a few per frame), and again over the whole trail only when the
// zoom needs a finer tolerance than the one the vertices were made with (or a far coarser one).

/** Largest distance, in device pixels, of a stored point from the drawn line (before the √2). */
export const TOL_DEVICE_PX = 0.25;

export class TrailPath {
  /** @param capacity at least the trail's capacity (one vertex per point at worst) */
  constructor(capacity) {
    this.capacity = capacity;
    this.vx = new Float64Array(capacity);
    this.vy = new Float64Array(capacity);
    this.vseq = new Float64Array(capacity); // the trail point each vertex is (its push count)
    this.tol = NaN; // metres
    this.epoch = -1; // the trail's clear() count these vertices were made from
    this._reset();
  }

  _reset() {
    this.v0 = 0; // ring index of the oldest vertex
    this.nv = 0;
    this.done = 0; // trail points processed (by push count)
    this.open = false; // whether the cone from the anchor has been started
    this.ax = this.ay = 0; // anchor: the last vertex
    this.aseq = -1; // its trail point
    this.lx = this.ly = 0; // the last point processed
    this.lseq = -1;
    this.ref = 0; // direction of the cone's first point, rad
    this.lo = 0; // cone, rad relative to ref
    this.hi = 0;
    this.maxD = 0; // farthest accepted point from the anchor, m
  }

  /**
   * Brings the vertices up to date with trail `t` for a view of `deviceScale` device px per metre:
   * processes the points pushed since the last call, forgets vertices that left the trail.
   */
  sync(t, deviceScale) {
    const need = TOL_DEVICE_PX / deviceScale; // metres the view can tolerate
    // A finer tolerance than needed is fine (only more vertices): keep the vertices until the view
    // needs finer ones, or could do with four times coarser; tolerances are powers of √2 so a
    // slow zoom does not rebuild every frame.
    if (t.epoch !== this.epoch || !(this.tol <= need) || this.tol * 4 < need) {
      this.epoch = t.epoch;
      this.tol = Math.pow(2, Math.floor(2 * Math.log2(need)) / 2);
      this._reset();
    }
    const oldest = t.pushed - t.length;
    if (this.done < oldest) this.done = oldest; // points that left the ring before being seen
    for (let s = this.done; s < t.pushed; s++) {
      const i = t.index(s - oldest);
      this._add(t.x[i], t.y[i], s);
    }
    this.done = t.pushed;
    while (this.nv > 0 && this.vseq[this.v0] < oldest) this._dropOldest();
  }

  _dropOldest() {
    this.v0 = this.v0 + 1 === this.capacity ? 0 : this.v0 + 1;
    this.nv--;
  }

  _emit(x, y, seq) {
    // Cannot happen while capacity ≥ the trail's; keep the newest rather than fail.
    if (this.nv === this.capacity) this._dropOldest();
    let k = this.v0 + this.nv;
    if (k >= this.capacity) k -= this.capacity;
    this.vx[k] = x;
    this.vy[k] = y;
    this.vseq[k] = seq;
    this.nv++;
    this.ax = x;
    this.ay = y;
    this.aseq = seq;
    this.open = false;
  }

  _add(x, y, seq) {
    const e = this.tol;
    if (this.lseq < 0) {
      this._emit(x, y, seq);
    } else {
      for (;;) {
        const dx = x - this.ax, dy = y - this.ay;
        const d = Math.hypot(dx, dy);
        if (!this.open) {
          if (d > e) {
            this.open = true;
            this.ref = Math.atan2(dy, dx);
            const w = Math.asin(e / d);
            this.lo = -w;
            this.hi = w;
            this.maxD = d;
          }
          break;
        }
        let th = Math.atan2(dy, dx) - this.ref;
        if (th > Math.PI) th -= 2 * Math.PI;
        else if (th < -Math.PI) th += 2 * Math.PI;
        if (d >= this.maxD - e && th >= this.lo && th <= this.hi) {
          if (d > e) {
            const w = Math.asin(e / d);
            if (th - w > this.lo) this.lo = th - w;
            if (th + w < this.hi) this.hi = th + w;
          }
          if (d > this.maxD) this.maxD = d;
          break;
        }
        // Out of the cone, or back towards the anchor: the last point becomes a vertex and this
        // one is looked at again from there (the cone is then closed, so the loop ends next time).
        this._emit(this.lx, this.ly, this.lseq);
      }
    }
    this.lx = x;
    this.ly = y;
    this.lseq = seq;
  }

  /**
   * Adds the path to `ctx`'s current path (world coordinates): the trail's oldest point, the
   * vertices, the newest point.
   */
  trace(ctx, t) {
    if (t.length === 0) return;
    const oldest = t.pushed - t.length;
    const first = t.index(0);
    ctx.moveTo(t.x[first], t.y[first]);
    for (let j = 0, k = this.v0; j < this.nv; j++, k = k + 1 === this.capacity ? 0 : k + 1) {
      if (this.vseq[k] > oldest) ctx.lineTo(this.vx[k], this.vy[k]);
    }
    // The newest point, unless it is the last vertex.
    if (this.lseq > oldest && this.lseq !== this.aseq) ctx.lineTo(this.lx, this.ly);
  }
}
