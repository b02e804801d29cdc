// The page's side of the two live plots (plots.js PlotCanvas). Where the browser can, both canvases
// go to a worker (plots-worker.js) that keeps a copy of the PlotBuffer: each frame with new samples
// the page posts them in one buffer, copied (PlotBuffer.writeNew; offscreen.js PostBuffer), and
// the drawing and its rasterisation leave the page's main thread. Elsewhere, or if the worker
// fails (the canvases are then replaced by fresh ones), the plots are drawn on the page, taking
// turns frame by frame.
// Either way this class sizes the canvases, forwards the pointer (the cursor line) and keeps the
// plot elements' counters: data-points (in the window), data-points-total, data-shown.

import { PlotCanvas, linkPlots, PLOT_SPECS, Turns } from './plots.js';
import {
  PostBuffer, canDrawInWorker, cssVar, endWorker, measureCanvas, observeSize, replaceCanvas, Snapshots, startCanvasWorker,
} from './offscreen.js';

/** The plots' colours and fonts, from the page's CSS (main thread only). */
function plotStyle() {
  const s = getComputedStyle(document.documentElement);
  const font = cssVar(s, '--font', 'system-ui, sans-serif');
  return {
    background: cssVar(s, '--panel', '#161e2a'),
    axis: cssVar(s, '--text-dim', '#9aa8ba'),
    cursor: cssVar(s, '--text-dim', '#9aa8ba'),
    grid: '#253041',
    tick: '#33415a',
    font: '11px ' + font,
    labelFont: '12px ' + font,
  };
}

export class PlotsHost {
  /**
   * @param yawEl, ayEl the plots' elements (a canvas goes in each); @param buffer the PlotBuffer
   * @param colours {yaw, ay}: the single-vehicle trace colours; `vehicles`: compare mode's
   * @param options.useWorker draw in a worker (default: where the browser can)
   */
  constructor(yawEl, ayEl, buffer, colours, { useWorker = canDrawInWorker() } = {}) {
    this.els = [yawEl, ayEl];
    this.buffer = buffer;
    this.single = colours;
    this.vehicleColours = colours.vehicles || [];
    this.style = plotStyle();
    this.canvases = this.els.map((el) => {
      const c = document.createElement('canvas');
      c.className = 'plot-canvas';
      el.append(c);
      return c;
    });
    this.sizes = this.canvases.map((c) => measureCanvas(c, null));
    this.shown = new Array(buffer.vehicles).fill(false);
    this.shown[0] = true;
    this.colours = { yaw: [], ay: [] };
    this._setColours(false);
    this._local = null; // the PlotCanvases when drawing on the page
    this._worker = null;
    this._out = new PostBuffer(1024);
    this._mark = { epoch: -1, total: 0 };
    this._snapshots = new Snapshots();
    this._lastCount = -1;
    this._turns = new Turns(); // local drawing: which plot has new data, whose turn it is
    this.ready = new Promise((resolve) => (this._ready = resolve)); // as TopViewHost's
    this._resize = new ResizeObserver((entries) => {
      for (const e of entries) this._onResize(this.canvases.indexOf(e.target), e);
    });
    for (const c of this.canvases) observeSize(this._resize, c);
    if (useWorker) this._startWorker();
    if (!this._worker) this._startLocal();
    this._attachCursor();
  }

  /** Whether the plots are drawn in the worker. */
  get inWorker() {
    return this._worker !== null;
  }

  /** Device pixels per CSS pixel of the plots. */
  get dpr() {
    return this.sizes[0].dpr;
  }

  _startLocal() {
    this._local = linkPlots(this.canvases.map((c, k) => {
      const p = new PlotCanvas(c, PLOT_SPECS[k], this.style);
      const s = this.sizes[k];
      p.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      p.shown = this.shown;
      p.colours = this.colours[p.spec.series];
      return p;
    }));
    this._turns.markAll();
    this._ready();
  }

  _startWorker() {
    const b = this.buffer;
    this._worker = startCanvasWorker(new URL('./plots-worker.js', import.meta.url), 'fourws-plots', this.canvases,
      (canvases) => ({ canvases, windowS: b.windowS, sampleDtS: b.sampleDtS, vehicles: b.vehicles, style: this.style, sizes: this.sizes }),
      {
        what: 'plots', snapshots: this._snapshots, onReady: () => this._ready(),
        onMessage: () => {}, onFail: (why) => this._fallBack(why),
      });
    if (this._worker) this._configureWorker();
  }

  /** The worker failed: fresh canvases in place of the transferred ones, drawn on the page from now on. */
  _fallBack(why) {
    const w = this._worker;
    if (!w) return;
    endWorker(w, 'plots', why);
    this._worker = null;
    this.canvases = this.canvases.map((c) => replaceCanvas(c, this._resize));
    this._startLocal();
    this._attachCursor();
    this.flush();
    this._snapshots.redirect((k) => this.snapshot(k));
  }

  /** The pointer over a plot: its cursor line and values. */
  _attachCursor() {
    this.canvases.forEach((c, k) => {
      const move = (e) => this._cursor(k, e.offsetX, e.offsetY);
      c.addEventListener('pointermove', move);
      c.addEventListener('pointerdown', move);
      c.addEventListener('pointerleave', () => this._cursor(k, null, null));
    });
  }

  _cursor(k, x, y) {
    if (this._local) {
      this._local[k].cursor = x === null ? null : { x, y };
      this._turns.mark(k);
    } else if (this._worker) {
      this._worker.postMessage({ type: 'cursor', k, x, y });
    }
  }

  _onResize(k, entry) {
    if (k < 0) return;
    const s = (this.sizes[k] = measureCanvas(this.canvases[k], entry));
    if (this._local) {
      this._local[k].resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      this._draw(k); // at once: never a stretched or blank frame
    } else if (this._worker) {
      this._worker.postMessage({ type: 'resize', k, size: s });
    }
  }

  _setColours(compare) {
    for (let v = 0; v < this.buffer.vehicles; v++) {
      this.colours.yaw[v] = compare ? this.vehicleColours[v] : this.single.yaw;
      this.colours.ay[v] = compare ? this.vehicleColours[v] : this.single.ay;
    }
  }

  _configureWorker() {
    this._worker.postMessage({ type: 'configure', shown: this.shown, colours: this.colours });
  }

  /**
   * Which traces to draw (rare path: mode changes, legend checkboxes). `shown[v]` for the
   * vehicle slots; `compare` picks the vehicles' colours instead of the single trace colours.
   */
  configure(shown, compare) {
    const n = this.buffer.vehicles;
    for (let v = 0; v < n; v++) this.shown[v] = !!shown[v];
    this._setColours(compare);
    if (this._worker) this._configureWorker();
    else this._turns.markAll();
    const visible = this.shown.map((x) => (x ? '1' : '0')).join(',');
    for (const el of this.els) el.dataset.shown = visible;
  }

  /**
   * Once per frame: the counters follow the buffer; the new samples go to the worker, or, drawing
   * on the page, one plot whose data changed is redrawn (the two in turn: each every other frame).
   */
  render() {
    const b = this.buffer;
    if (b.changed) {
      b.changed = false;
      this._turns.markAll();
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
    if (this._worker) {
      this._post();
      return;
    }
    const k = this._turns.next();
    if (k >= 0) this._draw(k);
  }

  /** Sends the worker the samples it does not have yet, if any. */
  _post() {
    const b = this.buffer;
    if (b.epoch === this._mark.epoch && b.total === this._mark.total) return;
    const len = b.newLength(this._mark);
    const buf = this._out.take(len);
    b.writeNew(buf, this._mark);
    this._worker.postMessage({ type: 'samples', buf }); // a copy: see PostBuffer
  }

  /** Draws both plots now if their data changed. */
  flush() {
    this.render();
    if (this._local) for (let k = 0; k < 2; k++) if (this._turns.pending[k]) this._draw(k);
  }

  _draw(k) {
    this._turns.pending[k] = false;
    this._local[k].draw(this.buffer);
  }

  /** Plot `k` (0 yaw rate, 1 lateral acceleration) as drawn with every sample so far: a Promise of an ImageBitmap. */
  snapshot(k) {
    this.flush();
    if (this._local) return createImageBitmap(this.canvases[k]);
    const [id, promise] = this._snapshots.ask(k);
    this._worker.postMessage({ type: 'snapshot', id, k });
    return promise;
  }
}
