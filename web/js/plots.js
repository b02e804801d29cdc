// Live plots of yaw rate and lateral acceleration over a sliding window of simulated time (uPlot),
// one trace per vehicle (compare mode overlays up to four, in the vehicles' colours).
//
// The data live in preallocated, fixed-length Float64Arrays used as shift registers: each frame the
// new samples are appended at the end and the rest shifted left once. Slots not yet filled repeat
// the oldest point, so they draw nothing. uPlot gets the same array objects every time (no copy).
//
// Per frame at most one of the two plots is redrawn, only when something changed: while the run
// plays they take turns, each at 30 fps at 60 fps (half the per-frame work). A trace is built by
// decimatedPath below: about one vertex per device-pixel column (2001 samples over a few hundred
// columns), keeping every extreme that would stand out of the drawn line by half a pixel.

import { G, DEG_PER_RAD } from './format.js';

const STAGE = 1024; // samples one frame may bring (0.25 s at 1 sample per 1 ms substep is 250)

/** Nice 1-2-5 number at or above x. */
function niceUp(x) {
  const e = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / e;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 2.5 ? 2.5 : m <= 5 ? 5 : 10) * e;
}

/** Symmetric range about 0, at least ±floor, in nice steps (so the axis rarely jumps). */
function symmetricRange(floor) {
  return (u, min, max) => {
    const m = Math.max(Math.abs(min || 0), Math.abs(max || 0), floor);
    const top = niceUp(m * 1.12);
    return [-top, top];
  };
}

export class PlotBuffer {
  /**
   * @param windowS the window, s; @param sampleDtS the sample period, s;
   * @param vehicles series per quantity (one per vehicle slot)
   */
  constructor(windowS, sampleDtS, vehicles = 1) {
    this.windowS = windowS;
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
    this.clear();
  }

  clear() {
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
    const yaw = Number.isFinite(rRadS) ? rRadS * DEG_PER_RAD : this._lastYaw[v];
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

  get xMax() {
    return Math.max(this.tNow, this.windowS);
  }

  get xMin() {
    return this.xMax - this.windowS;
  }
}

const BAND_CLIP_FILL = 1; // uPlot's flag for a plain line (as its own linear() path builder returns)
const TOLERANCE_PX = 0.5; // an extreme closer than this to the chord drawn is not a vertex of its own

/**
 * uPlot path builder (series.paths): the line through the samples idx0…idx1, decimated to one vertex
 * per device-pixel column (the column's last sample) plus, in order, the column's lowest and highest
 * sample wherever they lie more than TOLERANCE_PX outside the segment from the last vertex to it, so
 * that peaks and steps look as with every sample drawn. Linear scales, x horizontal (this page's).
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

const CHAR_PX = 6.5; // one tick-label character, 11px system-ui digits

/**
 * An axis's width: wide enough for its longest tick label (at least 44 px, so both plots usually
 * line up), narrowing only when two characters could go. Each change of width makes uPlot resize
 * its canvases, a layout of the whole page; while a slider is dragged the labels come and go.
 */
function axisSizer() {
  let size = 0;
  return (u, values) => {
    let n = 0;
    if (values) for (const v of values) n = Math.max(n, String(v).length);
    const fit = Math.max(44, 14 + 16 + n * CHAR_PX);
    if (fit > size || fit <= size - 2 * CHAR_PX) size = fit;
    return size;
  };
}

const AXIS_STYLE = {
  stroke: '#9aa8ba',
  grid: { stroke: '#253041', width: 1 },
  ticks: { stroke: '#33415a', width: 1, size: 4 },
  font: '11px system-ui, sans-serif',
  labelFont: '12px system-ui, sans-serif',
};

function makePlot(uPlot, el, buffer, { yLabel, stroke, floor, seriesLabel, second, data }) {
  const axes = [
    { ...AXIS_STYLE, label: 'simulated time (s)', labelSize: 14, size: 30, space: 40 },
    { ...AXIS_STYLE, label: yLabel, labelSize: 14, size: axisSizer(), space: 22 },
  ];
  if (second) {
    // A second axis on the right: the same scale in other units (g, rad/s), with ticks at round values.
    const f = second.perUnit; // plotted units per second-axis unit
    axes.push({
      ...AXIS_STYLE,
      scale: 'y',
      side: 1,
      label: second.label,
      labelSize: 14,
      size: axisSizer(),
      space: 22,
      grid: { show: false },
      splits: (u, i, min, max) => {
        const lo = min / f, hi = max / f;
        const step = niceUp((hi - lo) / 4);
        const out = [];
        for (let k = Math.ceil(lo / step - 1e-9); k * step <= hi + 1e-12; k++) out.push(k * step * f);
        return out;
      },
      values: (u, splits) => {
        const span = (u.scales.y.max - u.scales.y.min) / f;
        const digits = span < 0.02 ? 3 : span < 0.2 ? 2 : span < 2 ? 1 : 0;
        return splits.map((v) => (v / f).toFixed(digits).replace('-', '−'));
      },
    });
  }
  axes[1].values = (u, splits) => splits.map((v) => String(+v.toFixed(6)).replace('-', '−'));
  axes[0].values = (u, splits) => splits.map((v) => String(+v.toFixed(3)));

  const opts = {
    width: Math.max(200, el.clientWidth),
    height: Math.max(100, el.clientHeight),
    pxAlign: 0,
    legend: { show: false },
    cursor: { drag: { x: false, y: false }, points: { size: 6 } },
    scales: {
      x: { time: false, range: () => [buffer.xMin, buffer.xMax] },
      y: { range: symmetricRange(floor) },
    },
    series: [{ label: 'time, s' }],
    axes,
  };
  for (let v = 1; v < data.length; v++) {
    opts.series.push({ label: seriesLabel + ' ' + v, stroke, width: 2, points: { show: false }, show: v === 1, paths: decimatedPath });
  }
  return new uPlot(opts, data, el);
}

export class Plots {
  /**
   * @param colours {yaw, ay}: the single-vehicle trace colours; compare mode uses the vehicles'.
   */
  constructor(uPlot, yawEl, ayEl, buffer, colours) {
    this.buffer = buffer;
    this.els = [yawEl, ayEl];
    this.single = colours;
    this.vehicleColours = colours.vehicles || [];
    this.yawColours = [colours.yaw];
    this.ayColours = [colours.ay];
    this.shown = [true];
    this.yawData = [buffer.t, ...buffer.yaw];
    this.ayData = [buffer.t, ...buffer.ay];
    this.yaw = makePlot(uPlot, yawEl, buffer, {
      yLabel: 'deg/s',
      stroke: (u, si) => this.yawColours[si - 1] || '#fff',
      floor: 2,
      seriesLabel: 'yaw rate, deg/s, vehicle',
      second: { label: 'rad/s', perUnit: DEG_PER_RAD },
      data: this.yawData,
    });
    this.ay = makePlot(uPlot, ayEl, buffer, {
      yLabel: 'm/s²',
      stroke: (u, si) => this.ayColours[si - 1] || '#fff',
      floor: 0.5,
      seriesLabel: 'lateral acceleration, m/s², vehicle',
      second: { label: 'g', perUnit: G },
      data: this.ayData,
    });
    this._lastCount = -1;
    this._pending = [false, false]; // yaw, ay: data changed since the plot was last drawn
    this._next = 0; // the plot whose turn it is
    this._resize = new ResizeObserver(() => this._onResize());
    this._resize.observe(yawEl);
    this._resize.observe(ayEl);
  }

  /** The canvases uPlot draws on (yaw, ay), for the PNG export. */
  get canvases() {
    return [this.yaw.ctx.canvas, this.ay.ctx.canvas];
  }

  /**
   * Which traces to draw (rare path: mode changes, legend checkboxes). `shown[v]` for the
   * vehicle slots; `compare` picks the vehicles' colours instead of the single trace colours.
   */
  configure(shown, compare) {
    const n = this.yawData.length - 1;
    for (let v = 0; v < n; v++) {
      this.yawColours[v] = compare ? this.vehicleColours[v] : this.single.yaw;
      this.ayColours[v] = compare ? this.vehicleColours[v] : this.single.ay;
    }
    for (const plot of [this.yaw, this.ay]) {
      plot.batch(() => {
        for (let v = 0; v < n; v++) {
          const on = !!shown[v];
          if (plot.series[v + 1].show !== on) plot.setSeries(v + 1, { show: on });
        }
      });
      plot.redraw(false, true);
    }
    const visible = shown.slice(0, n).map((x) => (x ? '1' : '0')).join(',');
    for (const el of this.els) el.dataset.shown = visible;
  }

  _onResize() {
    for (const [plot, el] of [[this.yaw, this.els[0]], [this.ay, this.els[1]]]) {
      const w = Math.max(200, Math.floor(el.clientWidth));
      const h = Math.max(100, Math.floor(el.clientHeight));
      if (plot.width !== w || plot.height !== h) plot.setSize({ width: w, height: h });
    }
  }

  /**
   * Redraws a plot whose data changed (call once per frame): at most one per call, the two in turn,
   * so that while the run plays each is redrawn every other frame. The point counters follow the
   * buffer at once.
   */
  render() {
    const b = this.buffer;
    if (b.changed) {
      b.changed = false;
      this._pending[0] = this._pending[1] = true;
      if (b.count !== this._lastCount) {
        this._lastCount = b.count;
        const s = String(b.count);
        this.els[0].dataset.points = s;
        this.els[1].dataset.points = s;
      }
      const total = String(b.total);
      this.els[0].dataset.pointsTotal = total;
      this.els[1].dataset.pointsTotal = total;
    }
    let k = this._next;
    if (!this._pending[k]) k ^= 1;
    if (!this._pending[k]) return;
    this._draw(k);
    this._next = k ^ 1;
  }

  /** Redraws both plots now if their data changed (before a PNG export). */
  flush() {
    this.render();
    for (let k = 0; k < 2; k++) if (this._pending[k]) this._draw(k);
  }

  _draw(k) {
    this._pending[k] = false;
    if (k === 0) this.yaw.setData(this.yawData);
    else this.ay.setData(this.ayData);
  }
}
