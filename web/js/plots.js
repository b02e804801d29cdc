// Live plots of yaw rate and lateral acceleration over a sliding window of simulated time, one
// trace per vehicle (compare mode overlays up to four, in the vehicles' colours).
//
// The data live in preallocated, fixed-length Float64Arrays used as shift registers (PlotBuffer):
// each frame the new samples are appended at the end and the rest shifted left once. Slots not yet
// filled repeat the oldest point, so they draw nothing.
//
// PlotCanvas draws one plot, without DOM, so that it runs in the plots' worker (plots-worker.js,
// fed a copy of the buffer by plots-host.js) or on the page alike. A trace is built by
// decimatedPath: about one vertex per device-pixel column (2001 samples over a few hundred
// columns), keeping every extreme that would stand out of the drawn line by half a pixel.

import { G, DEG_PER_RAD } from './format.js';
import { applySize, mustResend, unsentCount } from './offscreen.js';

/** The two plots: what each shows and how its axes read. */
export const PLOT_SPECS = [
  { series: 'yaw', yLabel: 'deg/s', floor: 2, unit: 'deg/s', second: { label: 'rad/s', perUnit: DEG_PER_RAD } },
  { series: 'ay', yLabel: 'm/s²', floor: 0.5, unit: 'm/s²', second: { label: 'g', perUnit: G } },
];

const STAGE = 1024; // samples one frame may bring (0.25 s at 1 sample per 1 ms substep is 250)

/** Nice 1-2-5 number at or above x. */
function niceUp(x) {
  const e = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / e;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 2.5 ? 2.5 : m <= 5 ? 5 : 10) * e;
}

export class PlotBuffer {
  /**
   * @param windowS the window, s; @param sampleDtS the sample period, s;
   * @param vehicles series per quantity (one per vehicle slot)
   */
  constructor(windowS, sampleDtS, vehicles = 1) {
    this.windowS = windowS;
    this.sampleDtS = sampleDtS;
    this.vehicles = vehicles;
    this.capacity = Math.ceil(windowS / sampleDtS) + 1;
    this.t = new Float64Array(this.capacity);
    this.yaw = []; // per vehicle, deg/s
    this.ay = []; // per vehicle, m/s²
    this._sy = [];
    this._sa = [];
    this._lastYaw = new Float64Array(vehicles);
    this._lastAy = new Float64Array(vehicles);
    for (let v = 0; v < vehicles; v++) {
      this.yaw.push(new Float64Array(this.capacity));
      this.ay.push(new Float64Array(this.capacity));
      this._sy.push(new Float64Array(STAGE));
      this._sa.push(new Float64Array(STAGE));
    }
    this._st = new Float64Array(STAGE);
    this._staged = 0;
    this.epoch = 0; // clear() count, so that a copy of the buffer (plots-host.js) knows to start again
    this.clear();
  }

  clear() {
    this.epoch++;
    this.total = 0; // points appended since the last clear
    this.count = 0; // points in the buffer (≤ capacity)
    this.tNow = 0;
    this.t.fill(0);
    for (let v = 0; v < this.vehicles; v++) {
      this.yaw[v].fill(0);
      this.ay[v].fill(0);
      this._lastYaw[v] = 0;
      this._lastAy[v] = 0;
    }
    this._staged = 0;
    this.changed = true;
  }

  /** Starts a sample at time `t` s; returns its staging index, or −1 (non-finite time: skipped). */
  begin(t) {
    if (!Number.isFinite(t)) return -1;
    if (this._staged === STAGE) this.flush();
    const k = this._staged++;
    this._st[k] = t;
    return k;
  }

  /** Vehicle `v`'s values of staged sample `k`: yaw rate rad/s, lateral acceleration m/s². */
  put(k, v, rRadS, ayMS2) {
    // A non-finite value repeats the vehicle's last one (never a NaN in the plot).
    this.putPlotted(k, v, Number.isFinite(rRadS) ? rRadS * DEG_PER_RAD : NaN, ayMS2);
  }

  /** The same in the plotted units (yaw rate in deg/s): how the plots' worker fills its copy. */
  putPlotted(k, v, yawDegS, ayMS2) {
    const yaw = Number.isFinite(yawDegS) ? yawDegS : this._lastYaw[v];
    const ay = Number.isFinite(ayMS2) ? ayMS2 : this._lastAy[v];
    this._lastYaw[v] = yaw;
    this._lastAy[v] = ay;
    this._sy[v][k] = yaw;
    this._sa[v][k] = ay;
  }

  /** One sample of vehicle 0 (the single-vehicle form). */
  push(t, rRadS, ayMS2) {
    const k = this.begin(t);
    if (k >= 0) this.put(k, 0, rRadS, ayMS2);
  }

  /** Moves the staged samples into the window (once per frame). */
  flush() {
    const n = this._staged;
    if (n === 0) return;
    this._staged = 0;
    const cap = this.capacity;
    const m = Math.min(n, cap);
    const from = n - m; // if more arrived than fit, keep the newest
    if (this.count === 0) this.t.fill(this._st[0]); // first point: every slot repeats it
    this.t.copyWithin(0, m);
    for (let k = 0; k < m; k++) this.t[cap - m + k] = this._st[from + k];
    for (let v = 0; v < this.vehicles; v++) {
      const yaw = this.yaw[v], ay = this.ay[v], sy = this._sy[v], sa = this._sa[v];
      if (this.count === 0) {
        yaw.fill(sy[0]);
        ay.fill(sa[0]);
      }
      yaw.copyWithin(0, m);
      ay.copyWithin(0, m);
      for (let k = 0; k < m; k++) {
        yaw[cap - m + k] = sy[from + k];
        ay[cap - m + k] = sa[from + k];
      }
    }
    this.total += n;
    this.count = Math.min(cap, this.count + n);
    this.tNow = this.t[cap - 1];
    this.changed = true;
  }

  /** Numbers writeNew() needs: 2, then per sample its time and each vehicle's two values. */
  newLength(mark) {
    return 2 + unsentCount(mark, this.epoch, this.total, this.count) * (1 + 2 * this.vehicles);
  }

  /**
   * Writes into `out` what a copy made by readNew() lacks since `mark` ({epoch, total}, updated):
   * [restart (1/0), n, n × (t, yaw of each vehicle, ay of each vehicle)], the newest n samples.
   */
  writeNew(out, mark) {
    const n = unsentCount(mark, this.epoch, this.total, this.count);
    out[0] = mustResend(mark, this.epoch, this.total, this.count) ? 1 : 0;
    out[1] = n;
    let k = 2;
    for (let i = this.capacity - n; i < this.capacity; i++) {
      out[k++] = this.t[i];
      for (let v = 0; v < this.vehicles; v++) out[k++] = this.yaw[v][i];
      for (let v = 0; v < this.vehicles; v++) out[k++] = this.ay[v][i];
    }
    mark.epoch = this.epoch;
    mark.total = this.total;
    return k;
  }

  /** Appends what writeNew() wrote (clearing first if it says so); true if anything changed. */
  readNew(src) {
    const n = src[1];
    if (src[0]) this.clear();
    let k = 2;
    for (let j = 0; j < n; j++) {
      const s = this.begin(src[k++]);
      for (let v = 0; v < this.vehicles; v++) if (s >= 0) this.putPlotted(s, v, src[k + v], src[k + this.vehicles + v]);
      k += 2 * this.vehicles;
    }
    this.flush();
    return src[0] !== 0 || n > 0;
  }

  get xMax() {
    return Math.max(this.tNow, this.windowS);
  }

  get xMin() {
    return this.xMax - this.windowS;
  }
}

const BAND_CLIP_FILL = 1; // uPlot's flag for a plain line (the result keeps the shape of its path builders')
const TOLERANCE_PX = 0.5; // an extreme closer than this to the chord drawn is not a vertex of its own

/**
 * The line through the samples idx0…idx1, decimated to one vertex per device-pixel column (the
 * column's last sample) plus, in order, the column's lowest and highest sample wherever they lie
 * more than TOLERANCE_PX outside the segment from the last vertex to it, so that peaks and steps
 * look as with every sample drawn. `u` in the shape of a uPlot instance: data [xs, …, ys], scales
 * x and y {min, max}, bbox {left, top, width, height} in device px. Linear scales, x horizontal.
 */
export function decimatedPath(u, si, idx0, idx1) {
  const stroke = new Path2D();
  const paths = { stroke, fill: null, clip: null, band: null, gaps: null, flags: BAND_CLIP_FILL };
  const xs = u.data[0], ys = u.data[si];
  const sx = u.scales.x, sy = u.scales.y, bb = u.bbox;
  if (!(idx1 >= idx0) || !(sx.max > sx.min) || !(sy.max > sy.min)) return paths;
  const kx = bb.width / (sx.max - sx.min), ox = bb.left - sx.min * kx;
  const ky = -bb.height / (sy.max - sy.min), oy = bb.top + bb.height - sy.min * ky;
  let ex = xs[idx0] * kx + ox, ey = ys[idx0] * ky + oy; // the last vertex
  stroke.moveTo(ex, ey);
  let col = Math.floor(ex), n = 0;
  let lastX = 0, lastY = 0, loX = 0, loY = 0, loI = 0, hiX = 0, hiY = 0, hiI = 0;
  for (let i = idx0 + 1; i <= idx1 + 1; i++) {
    let x = 0, y = 0, c = col;
    if (i <= idx1) {
      x = xs[i] * kx + ox;
      y = ys[i] * ky + oy;
      c = Math.floor(x);
    }
    if (n > 0 && (c !== col || i > idx1)) {
      // The column is complete: its extremes that stand out of the chord, then its last sample.
      const a = (ey < lastY ? ey : lastY) - TOLERANCE_PX, b = (ey > lastY ? ey : lastY) + TOLERANCE_PX;
      const lo = loY < a && loI !== i - 1, hi = hiY > b && hiI !== i - 1;
      if (lo && hi && hiI < loI) {
        stroke.lineTo(hiX, hiY);
        stroke.lineTo(loX, loY);
      } else {
        if (lo) stroke.lineTo(loX, loY);
        if (hi) stroke.lineTo(hiX, hiY);
      }
      stroke.lineTo(lastX, lastY);
      ex = lastX;
      ey = lastY;
      n = 0;
    }
    if (i > idx1) break;
    col = c;
    if (n === 0 || y < loY) {
      loX = x; loY = y; loI = i;
    }
    if (n === 0 || y > hiY) {
      hiX = x; hiY = y; hiI = i;
    }
    lastX = x;
    lastY = y;
    n++;
  }
  return paths;
}


/**
 * The two plots' turns: while new data keep coming, one plot is drawn a frame, each in turn (half
 * the drawing for the same look); the other follows the next time. `pending[k]`: plot k has data
 * it does not show yet.
 */
export class Turns {
  constructor() {
    this.pending = [true, true];
    this._turn = 0;
  }

  markAll() {
    this.pending[0] = this.pending[1] = true;
  }

  mark(k) {
    this.pending[k] = true;
  }

  /** The plot to draw now (its pending flag is the caller's to clear), or −1 when neither waits. */
  next() {
    let k = this._turn;
    if (!this.pending[k]) k ^= 1;
    if (!this.pending[k]) return -1;
    this._turn = k ^ 1;
    return k;
  }

  get any() {
    return this.pending[0] || this.pending[1];
  }
}

// ---------- drawing (no DOM: on the page's canvas or, in plots-worker.js, an OffscreenCanvas) ----------

const X_SPACE_PX = 40; // at least this far apart: the time axis's ticks
const Y_SPACE_PX = 22; // and the value axes'
const TICK_PX = 4;
const AXIS_LABEL_PX = 14; // the band of an axis's own label ("deg/s", "simulated time (s)")
const X_AXIS_PX = 30; // the time axis's ticks and values, below the plot
const MIN_Y_AXIS_PX = 44; // a value axis's ticks and values, at least (so both plots usually line up)
const TOP_PX = 8;
const INCREMENTS = [1, 2, 2.5, 5];

/** Smallest 1-2-2.5-5 step that puts ticks at least `minPx` apart at `pxPerUnit`. */
function tickStep(pxPerUnit, minPx) {
  const want = minPx / pxPerUnit;
  let e = Math.pow(10, Math.floor(Math.log10(want)));
  for (;;) {
    for (const m of INCREMENTS) if (m * e >= want * (1 - 1e-12)) return m * e;
    e *= 10;
  }
}

/** The multiples of `step` in [lo, hi] (written into `out`, which is returned). */
function splits(lo, hi, step, out) {
  out.length = 0;
  for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k++) out.push(k * step);
  return out;
}

const minus = (text) => text.replace('-', '−');

/**
 * One live plot: a quantity of every shown vehicle against the window's time, with a value axis on
 * the left, the same scale in other units on the right, grid, and a cursor line with the values
 * under the pointer. Sizes in CSS px, drawn at `dpr` device pixels each.
 *
 * spec: {yLabel, floor (the range is at least ±floor), series ('yaw' | 'ay': the PlotBuffer's),
 *        second: {label, perUnit (plotted units per right-axis unit)}, unit (the cursor's value text)}
 * style: {background, axis, grid, tick, cursor} colours and {font, labelFont} CSS fonts (plots-host.js plotStyle)
 */
/** Makes the plots `list` draw their value axes at one width (each the widest of them). */
export function linkPlots(list) {
  list.forEach((p, k) => { p.peer = list[(k + 1) % list.length]; });
  return list;
}

export class PlotCanvas {
  constructor(canvas, spec, style) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.spec = spec;
    this.style = style;
    this.cssW = 1;
    this.cssH = 1;
    this.dpr = 1;
    this.cursor = null; // {x, y} in CSS px, or null
    this.colours = [];
    this.shown = [true];
    this._leftPx = MIN_Y_AXIS_PX;
    this._rightPx = MIN_Y_AXIS_PX;
    this.peer = null; // the other plot, whose axis widths this one matches (linkPlots)
    this._xs = [];
    this._ys = [];
    this._ys2 = [];
    this._labels = [];
    this._u = { data: [null, null], scales: { x: { min: 0, max: 1 }, y: { min: -1, max: 1 } }, bbox: { left: 0, top: 0, width: 1, height: 1 } };
  }

  resize(cssW, cssH, dpr, w, h) {
    applySize(this, cssW, cssH, dpr, w, h);
  }

  /** The y range: symmetric about 0, at least ±floor, in nice steps (so the axis rarely jumps). */
  _range(buffer) {
    const series = buffer[this.spec.series];
    let m = this.spec.floor;
    for (let v = 0; v < series.length; v++) {
      if (!this.shown[v]) continue;
      const ys = series[v];
      for (let i = buffer.capacity - buffer.count; i < buffer.capacity; i++) {
        const a = Math.abs(ys[i]);
        if (a > m) m = a;
      }
    }
    return niceUp(m * 1.12);
  }

  /** An axis's width for its widest value text: grows at once, shrinks only by two characters or more. */
  _axisPx(current, texts, ctx) {
    let w = 0;
    for (const t of texts) w = Math.max(w, ctx.measureText(t).width);
    const fit = Math.max(MIN_Y_AXIS_PX, TICK_PX + 6 + Math.ceil(w) + 4);
    const char = ctx.measureText('0').width;
    return fit > current || fit <= current - 2 * char ? fit : current;
  }

  draw(buffer) {
    const ctx = this.ctx, st = this.style, spec = this.spec, dpr = this.dpr;
    const W = this.cssW, H = this.cssH;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = st.background;
    ctx.fillRect(0, 0, W, H);
    const top = this._range(buffer);
    const yMin = -top, yMax = top;
    const xMin = buffer.xMin, xMax = buffer.xMax;

    // Ticks first (the axes' widths depend on their texts).
    ctx.font = st.font;
    const plotH = Math.max(10, H - TOP_PX - X_AXIS_PX - AXIS_LABEL_PX);
    const ys = splits(yMin, yMax, tickStep(plotH / (yMax - yMin), Y_SPACE_PX), this._ys);
    const yTexts = this._labels;
    yTexts.length = 0;
    for (const v of ys) yTexts.push(minus(String(+v.toFixed(6))));
    this._leftPx = this._axisPx(this._leftPx, yTexts, ctx);
    const f = spec.second.perUnit;
    const lo2 = yMin / f, hi2 = yMax / f;
    const ys2 = splits(lo2, hi2, niceUp((hi2 - lo2) / 4), this._ys2);
    const span2 = hi2 - lo2;
    const digits = span2 < 0.02 ? 3 : span2 < 0.2 ? 2 : span2 < 2 ? 1 : 0;
    const y2Texts = ys2.map((v) => minus(v.toFixed(digits)));
    this._rightPx = this._axisPx(this._rightPx, y2Texts, ctx);

    // The other plot's axes too (as it last drew them): both time axes then span the same pixels,
    // so a peak of r and one of ay can be read against each other.
    const peer = this.peer;
    const leftPx = peer ? Math.max(this._leftPx, peer._leftPx) : this._leftPx;
    const rightPx = peer ? Math.max(this._rightPx, peer._rightPx) : this._rightPx;
    const left = AXIS_LABEL_PX + leftPx, right = W - AXIS_LABEL_PX - rightPx;
    const plotW = Math.max(10, right - left);
    const bottom = TOP_PX + plotH;
    const kx = plotW / (xMax - xMin), ky = plotH / (yMax - yMin);
    const X = (t) => left + (t - xMin) * kx;
    const Y = (v) => bottom - (v - yMin) * ky;
    const xs = splits(xMin, xMax, tickStep(kx, X_SPACE_PX), this._xs);

    // Grid and ticks, at half pixels so that 1 px lines are sharp.
    const half = 0.5 / dpr;
    ctx.lineWidth = 1 / dpr;
    ctx.strokeStyle = st.grid;
    ctx.beginPath();
    for (const t of xs) {
      const x = Math.round(X(t) * dpr) / dpr + half;
      ctx.moveTo(x, TOP_PX);
      ctx.lineTo(x, bottom);
    }
    for (const v of ys) {
      const y = Math.round(Y(v) * dpr) / dpr + half;
      ctx.moveTo(left, y);
      ctx.lineTo(left + plotW, y);
    }
    ctx.stroke();
    ctx.strokeStyle = st.tick;
    ctx.beginPath();
    for (const t of xs) {
      const x = Math.round(X(t) * dpr) / dpr + half;
      ctx.moveTo(x, bottom);
      ctx.lineTo(x, bottom + TICK_PX);
    }
    for (const v of ys) {
      const y = Math.round(Y(v) * dpr) / dpr + half;
      ctx.moveTo(left - TICK_PX, y);
      ctx.lineTo(left, y);
    }
    for (const v of ys2) {
      const y = Math.round(Y(v * f) * dpr) / dpr + half;
      ctx.moveTo(left + plotW, y);
      ctx.lineTo(left + plotW + TICK_PX, y);
    }
    ctx.stroke();

    // Values and labels.
    ctx.fillStyle = st.axis;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'right';
    ys.forEach((v, i) => ctx.fillText(yTexts[i], left - TICK_PX - 4, Y(v)));
    ctx.textAlign = 'left';
    ys2.forEach((v, i) => ctx.fillText(y2Texts[i], left + plotW + TICK_PX + 4, Y(v * f)));
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (const t of xs) ctx.fillText(String(+t.toFixed(3)), X(t), bottom + TICK_PX + 3);
    ctx.font = st.labelFont;
    ctx.textBaseline = 'bottom';
    ctx.fillText('simulated time (s)', left + plotW / 2, H - 1);
    ctx.save();
    ctx.translate(AXIS_LABEL_PX - 2, TOP_PX + plotH / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.fillText(spec.yLabel, 0, 0);
    ctx.restore();
    ctx.save();
    ctx.translate(W - AXIS_LABEL_PX + 2, TOP_PX + plotH / 2);
    ctx.rotate(Math.PI / 2);
    ctx.fillText(spec.second.label, 0, 0);
    ctx.restore();

    // The traces, clipped to the plot area, decimated to about one vertex per device-pixel column
    // (decimatedPath works in device pixels: draw them without the dpr transform).
    const u = this._u, series = buffer[spec.series];
    u.data[0] = buffer.t;
    u.scales.x.min = xMin;
    u.scales.x.max = xMax;
    u.scales.y.min = yMin;
    u.scales.y.max = yMax;
    u.bbox.left = left * dpr;
    u.bbox.top = TOP_PX * dpr;
    u.bbox.width = plotW * dpr;
    u.bbox.height = plotH * dpr;
    const first = buffer.count > 0 ? buffer.capacity - buffer.count : buffer.capacity;
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, TOP_PX, plotW, plotH);
    ctx.clip();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.lineWidth = 2 * dpr;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    for (let v = 0; v < series.length; v++) {
      if (!this.shown[v] || first >= buffer.capacity) continue;
      u.data[1] = series[v];
      ctx.strokeStyle = this.colours[v] || st.axis;
      ctx.stroke(decimatedPath(u, 1, first, buffer.capacity - 1).stroke);
    }
    ctx.restore();
    this._drawCursor(buffer, series, left, plotW, bottom, X, Y, first);
  }

  /** The pointer's time: a line, a dot on each trace, and the values (nearest sample). */
  _drawCursor(buffer, series, left, plotW, bottom, X, Y, first) {
    const c = this.cursor;
    if (!c || first >= buffer.capacity || c.x < left || c.x > left + plotW || c.y < TOP_PX || c.y > bottom) return;
    const ctx = this.ctx, st = this.style, t = buffer.t;
    const want = buffer.xMin + (c.x - left) / plotW * (buffer.xMax - buffer.xMin);
    // The nearest sample: t ascends.
    let lo = first, hi = buffer.capacity - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] < want) lo = mid;
      else hi = mid;
    }
    const i = Math.abs(t[lo] - want) <= Math.abs(t[hi] - want) ? lo : hi;
    if (Math.abs(t[i] - want) > 2 * buffer.sampleDtS) return; // beyond the data drawn so far
    const x = X(t[i]);
    ctx.strokeStyle = st.cursor;
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(x, TOP_PX);
    ctx.lineTo(x, bottom);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.font = st.font;
    ctx.textBaseline = 'top';
    const right = x > left + plotW / 2; // the values on the side away from the line's half
    ctx.textAlign = right ? 'right' : 'left';
    const tx = right ? x - 6 : x + 6;
    let ty = TOP_PX + 2;
    ctx.fillStyle = st.axis;
    ctx.fillText('t ' + t[i].toFixed(2) + ' s', tx, ty);
    for (let v = 0; v < series.length; v++) {
      if (!this.shown[v]) continue;
      const y = series[v][i];
      const colour = this.colours[v] || st.axis;
      ctx.fillStyle = colour;
      ctx.beginPath();
      ctx.arc(x, Y(y), 3, 0, Math.PI * 2);
      ctx.fill();
      ty += 13;
      ctx.fillText(minus(y.toFixed(2)) + ' ' + this.spec.unit, tx, ty);
    }
  }
}
