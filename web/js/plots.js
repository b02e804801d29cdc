// Live plots of yaw rate and lateral acceleration over a sliding window of simulated time (uPlot).
//
// The data live in preallocated, fixed-length Float64Arrays used as shift registers: each frame the
// new samples are appended at the end and the rest shifted left once. Slots not yet filled repeat
// the oldest point, so they draw nothing. uPlot gets the same array objects every time, and is
// redrawn at most once per frame, only when something changed.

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
  /** @param windowS the window, s; @param sampleDtS the sample period, s */
  constructor(windowS, sampleDtS) {
    this.windowS = windowS;
    this.capacity = Math.ceil(windowS / sampleDtS) + 1;
    this.t = new Float64Array(this.capacity);
    this.yaw = new Float64Array(this.capacity); // deg/s
    this.ay = new Float64Array(this.capacity); // m/s²
    this._st = new Float64Array(STAGE);
    this._sy = new Float64Array(STAGE);
    this._sa = new Float64Array(STAGE);
    this._staged = 0;
    this.clear();
  }

  clear() {
    this.total = 0; // points appended since the last clear
    this.count = 0; // points in the buffer (≤ capacity)
    this.tNow = 0;
    this.t.fill(0);
    this.yaw.fill(0);
    this.ay.fill(0);
    this._staged = 0;
    this.changed = true;
  }

  /** One sample: time s, yaw rate rad/s, lateral acceleration m/s². Non-finite values are skipped. */
  push(t, rRadS, ayMS2) {
    if (!Number.isFinite(t) || !Number.isFinite(rRadS) || !Number.isFinite(ayMS2)) return;
    if (this._staged === STAGE) this.flush();
    const k = this._staged++;
    this._st[k] = t;
    this._sy[k] = rRadS * DEG_PER_RAD;
    this._sa[k] = ayMS2;
  }

  /** Moves the staged samples into the window (once per frame). */
  flush() {
    const n = this._staged;
    if (n === 0) return;
    this._staged = 0;
    const cap = this.capacity;
    if (this.count === 0) {
      // First point: every slot repeats it.
      this.t.fill(this._st[0]);
      this.yaw.fill(this._sy[0]);
      this.ay.fill(this._sa[0]);
    }
    const m = Math.min(n, cap);
    const from = n - m; // if more arrived than fit, keep the newest
    this.t.copyWithin(0, m);
    this.yaw.copyWithin(0, m);
    this.ay.copyWithin(0, m);
    for (let k = 0; k < m; k++) {
      const i = cap - m + k;
      this.t[i] = this._st[from + k];
      this.yaw[i] = this._sy[from + k];
      this.ay[i] = this._sa[from + k];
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

/** Axis width that fits its longest tick label (at least 44 px, so both plots usually line up). */
function axisSize(u, values) {
  let n = 0;
  if (values) for (const v of values) n = Math.max(n, String(v).length);
  return Math.max(44, 14 + 16 + n * 6.5);
}

const AXIS_STYLE = {
  stroke: '#9aa8ba',
  grid: { stroke: '#253041', width: 1 },
  ticks: { stroke: '#33415a', width: 1, size: 4 },
  font: '11px system-ui, sans-serif',
  labelFont: '12px system-ui, sans-serif',
};

function makePlot(uPlot, el, buffer, { yLabel, colour, floor, seriesLabel, second, data }) {
  const axes = [
    { ...AXIS_STYLE, label: 'simulated time (s)', labelSize: 14, size: 30, space: 40 },
    { ...AXIS_STYLE, label: yLabel, labelSize: 14, size: axisSize, space: 22 },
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
      size: axisSize,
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
    series: [{ label: 'time, s' }, { label: seriesLabel, stroke: colour, width: 2, points: { show: false } }],
    axes,
  };
  return new uPlot(opts, data, el);
}

export class Plots {
  constructor(uPlot, yawEl, ayEl, buffer, colours) {
    this.buffer = buffer;
    this.els = [yawEl, ayEl];
    this.yawData = [buffer.t, buffer.yaw];
    this.ayData = [buffer.t, buffer.ay];
    this.yaw = makePlot(uPlot, yawEl, buffer, {
      yLabel: 'deg/s',
      colour: colours.yaw,
      floor: 2,
      seriesLabel: 'yaw rate, deg/s',
      second: { label: 'rad/s', perUnit: DEG_PER_RAD },
      data: this.yawData,
    });
    this.ay = makePlot(uPlot, ayEl, buffer, {
      yLabel: 'm/s²',
      colour: colours.ay,
      floor: 0.5,
      seriesLabel: 'lateral acceleration, m/s²',
      second: { label: 'g', perUnit: G },
      data: this.ayData,
    });
    this._lastCount = -1;
    this._resize = new ResizeObserver(() => this._onResize());
    this._resize.observe(yawEl);
    this._resize.observe(ayEl);
  }

  _onResize() {
    for (const [plot, el] of [[this.yaw, this.els[0]], [this.ay, this.els[1]]]) {
      const w = Math.max(200, Math.floor(el.clientWidth));
      const h = Math.max(100, Math.floor(el.clientHeight));
      if (plot.width !== w || plot.height !== h) plot.setSize({ width: w, height: h });
    }
  }

  /** Redraws both plots if the data changed (call once per frame). */
  render() {
    const b = this.buffer;
    if (!b.changed) return;
    b.changed = false;
    this.yaw.setData(this.yawData);
    this.ay.setData(this.ayData);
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
}
