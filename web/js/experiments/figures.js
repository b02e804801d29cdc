// One figure of the experiments page: title, a legend of the Kl series, the plot (uPlot; time
// series in its default mode, paths and phase portraits as x–y curves in its mode 2), a PNG
// export, and the catalog's note of what the paper reports and what the model shows.
//
// Every text from the catalog goes in through textContent. The figure element carries
// data-testid="fig-<id>", data-series (Kl series drawn), data-points (points per series) and
// data-reference (1 when the reference channel, e.g. the front steer, is drawn too).

const MINUS = '−';
const PLOT_HEIGHT = 270;

/** Colours of the plot sheet (light, like a printed figure, so the catalog's colours read well). */
export const SHEET = {
  bg: '#fbfbf8',
  text: '#1d2430',
  dim: '#5b6678',
  axis: '#3a4556',
  grid: '#e2e5ea',
  tick: '#9aa3b1',
};

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, sans-serif';

function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text != null) e.textContent = text;
  return e;
}

/** Decimals needed to print multiples of `incr` exactly. */
function decimalsOf(incr) {
  if (!(incr > 0) || !Number.isFinite(incr)) return 2;
  const s = String(+incr.toPrecision(6));
  if (s.includes('e-')) return Math.min(8, Number(s.split('e-')[1]) + (s.split('e')[0].split('.')[1] || '').length);
  const frac = s.split('.')[1];
  return frac ? Math.min(8, frac.length) : 0;
}

function tickValues(u, splits, axisIdx, space, incr) {
  const d = decimalsOf(incr);
  return splits.map((v) => {
    if (v == null) return '';
    const s = Math.abs(v) < 1e-12 ? (0).toFixed(d) : v.toFixed(d);
    return s.replace('-', MINUS);
  });
}

function niceStep(span, target = 5) {
  const raw = span / target;
  const e = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / e;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 2.5 ? 2.5 : m <= 5 ? 5 : 10) * e;
}

/** A padded range on round numbers around [min, max] (never empty). */
export function niceRange(min, max, keepZeroEdge = false) {
  if (!Number.isFinite(min) || !Number.isFinite(max)) return [-1, 1];
  if (max - min < 1e-9 * Math.max(1, Math.abs(min), Math.abs(max))) {
    const h = Math.max(Math.abs(min) * 0.1, 1e-3);
    min -= h;
    max += h;
  }
  const pad = (max - min) * 0.05;
  const step = niceStep(max - min + 2 * pad);
  let lo = Math.floor((min - pad) / step) * step;
  let hi = Math.ceil((max + pad) / step) * step;
  // A curve that starts at 0 (a path, a heading) starts at the axis, not half a step past it.
  if (keepZeroEdge && min >= 0 && lo < 0) lo = 0;
  if (keepZeroEdge && max <= 0 && hi > 0) hi = 0;
  return [+lo.toPrecision(12), +hi.toPrecision(12)];
}

function extent(arrays) {
  let lo = Infinity, hi = -Infinity;
  for (const a of arrays) {
    for (let i = 0; i < a.length; i++) {
      const v = a[i];
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  return [lo, hi];
}

/** Width of a y axis that fits its longest tick label. */
function yAxisSize(u, values) {
  let n = 0;
  if (values) for (const v of values) n = Math.max(n, String(v).length);
  return Math.max(40, 12 + n * 7);
}

/** uPlot path builder for an x–y curve (mode 2): a polyline through the points in order. */
function xyPath(u, seriesIdx) {
  const [xs, ys] = u.data[seriesIdx];
  const stroke = new Path2D();
  for (let i = 0; i < xs.length; i++) {
    const px = u.valToPos(xs[i], 'x', true);
    const py = u.valToPos(ys[i], 'y', true);
    if (i === 0) stroke.moveTo(px, py);
    else stroke.lineTo(px, py);
  }
  return { stroke, fill: null, clip: null, band: null, gaps: null, flags: 0 };
}

/** Draws a dot where each x–y curve ends (the state at the end of the run). */
function endDots(u) {
  const ctx = u.ctx;
  const r = 3.5 * (u.pxRatio || 1);
  ctx.save();
  for (let i = 1; i < u.series.length; i++) {
    const [xs, ys] = u.data[i];
    const n = xs.length;
    if (!n) continue;
    ctx.beginPath();
    ctx.fillStyle = u.series[i]._stroke || u.series[i].stroke;
    ctx.arc(u.valToPos(xs[n - 1], 'x', true), u.valToPos(ys[n - 1], 'y', true), r, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.restore();
}

function axisStyle(label, extra) {
  return {
    stroke: SHEET.axis,
    grid: { stroke: SHEET.grid, width: 1 },
    ticks: { stroke: SHEET.tick, width: 1, size: 4 },
    font: '11px ' + FONT,
    labelFont: '12px ' + FONT,
    label,
    labelSize: 18,
    values: tickValues,
    ...extra,
  };
}

export class FigureView {
  /**
   * @param uPlot the uPlot constructor, or null (then the figure says the plot is unavailable)
   * @param fig   one entry of experimentCatalog().figures
   * @param parent where the figure goes
   */
  constructor(uPlot, fig, parent) {
    this.uPlot = uPlot;
    this.fig = fig;
    this.xy = fig.x.channel !== 't';
    this.plot = null;
    this.series = [];
    this.reference = null;
    this.context = '';

    const root = (this.root = el('figure', 'exp-fig'));
    root.setAttribute('data-testid', 'fig-' + fig.id);
    root.dataset.series = '0';
    root.dataset.points = '0';
    root.dataset.reference = '0';
    const titleId = 'fig-title-' + fig.id;
    root.setAttribute('aria-labelledby', titleId);

    const head = el('div', 'exp-fig-head');
    const h = el('h3', 'exp-fig-title', fig.title);
    h.id = titleId;
    this.badge = el('span', 'exp-fig-badge small');
    const png = (this.pngButton = el('button', 'btn btn-small exp-png', 'PNG'));
    png.type = 'button';
    png.disabled = true;
    png.setAttribute('data-testid', 'png-' + fig.id);
    png.setAttribute('aria-label', 'Download the ' + fig.title.toLowerCase() + ' figure as a PNG image');
    png.title = 'Download this figure (title, plot and legend) as a PNG image';
    png.addEventListener('click', () => this.exportPng());
    head.append(h, this.badge, png);

    const sheet = (this.sheet = el('div', 'exp-sheet'));
    this.legend = el('ul', 'exp-legend');
    this.legend.setAttribute('aria-label', 'Legend of the ' + fig.title.toLowerCase() + ' figure');
    this.plotEl = el('div', 'exp-plot');
    this.plotEl.setAttribute('role', 'img');
    this.plotEl.setAttribute('data-testid', 'plot-' + fig.id);
    this.placeholder = el('p', 'exp-placeholder', uPlot ? 'computing…' : 'Plot unavailable: vendor/uPlot.esm.js did not load.');
    this.plotEl.append(this.placeholder);
    sheet.append(this.legend, this.plotEl);

    const cap = el('figcaption', 'exp-caption');
    this.paperP = el('p', 'exp-note exp-note-paper');
    this.paperLabel = el('strong', 'exp-note-label', 'Paper:');
    this.paperText = el('span', '', '');
    this.paperP.append(this.paperLabel, document.createTextNode(' '), this.paperText);
    this.modelP = el('p', 'exp-note exp-note-model');
    this.modelText = el('span', '', '');
    this.modelP.append(el('strong', 'exp-note-label', 'Model:'), document.createTextNode(' '), this.modelText);
    this.paperP.setAttribute('data-testid', 'note-paper-' + fig.id);
    this.modelP.setAttribute('data-testid', 'note-model-' + fig.id);
    cap.append(this.paperP, this.modelP);

    root.append(head, sheet, cap);
    parent.append(root);
  }

  /** The catalog note for the input at `inputIndex`. */
  setNote(inputIndex) {
    const n = this.fig.notes[inputIndex];
    if (!n) return;
    this.paperText.textContent = n.paper;
    this.modelText.textContent = n.model;
    this.badge.textContent = n.paperFigure != null ? 'paper Fig. ' + n.paperFigure : 'not in the paper';
    this.badge.classList.toggle('is-none', n.paperFigure == null);
  }

  /**
   * Draws `series` = [{kl, label, colour, x: Float64Array, y: Float64Array}] and optionally
   * `reference` = {label, colour, y} (time series only, drawn dashed). `context` describes the run
   * (for the aria-label and the PNG).
   */
  draw(series, reference, context, xRange) {
    this.series = series;
    this.reference = reference;
    this.context = context;
    this._legend(series, reference);
    const names = series.map((s) => s.label).join('; ');
    this.plotEl.setAttribute('aria-label',
      `${this.fig.title}: ${this.fig.y.label} against ${this.fig.x.label}, one curve per steer ratio (${names})` +
        (reference ? `, and ${reference.label}` : '') + `. ${context}.`);
    const points = series.length ? series[0].x.length : 0;
    this.root.dataset.series = String(series.length);
    this.root.dataset.points = String(points);
    this.root.dataset.reference = reference ? '1' : '0';
    if (!this.uPlot) return;
    if (this.placeholder) {
      this.placeholder.remove();
      this.placeholder = null;
    }
    if (this.plot) {
      this.plot.destroy();
      this.plot = null;
    }
    if (!series.length) return;
    this.plot = this.xy ? this._xyPlot(series) : this._timePlot(series, reference, xRange);
    this.pngButton.disabled = false;
  }

  _legend(series, reference) {
    const items = series.map((s) => ({ label: s.label, colour: s.colour, kind: 'line' }));
    if (reference) items.push({ label: reference.label, colour: reference.colour, kind: 'dash' });
    if (this.xy) items.push({ label: 'end of the run', colour: SHEET.dim, kind: 'dot' });
    this.legendItems = items;
    this.legend.replaceChildren(...items.map((it) => {
      const li = el('li', 'exp-legend-item');
      const sw = el('span', 'exp-swatch exp-swatch-' + it.kind);
      sw.setAttribute('aria-hidden', 'true');
      if (it.kind === 'dot') sw.style.backgroundColor = it.colour;
      else sw.style.borderTopColor = it.colour;
      li.append(sw, el('span', 'exp-legend-label', it.label));
      return li;
    }));
  }

  _size() {
    return { width: Math.max(240, Math.floor(this.plotEl.clientWidth)), height: PLOT_HEIGHT };
  }

  _timePlot(series, reference, xRange) {
    const t = series[0].x;
    const ys = series.map((s) => s.y);
    if (reference) ys.push(reference.y);
    const yRange = niceRange(...extent(ys));
    const data = [t, ...ys];
    const opts = {
      ...this._size(),
      pxAlign: 0,
      legend: { show: false },
      cursor: { drag: { x: false, y: false }, points: { size: 6 } },
      scales: {
        x: { time: false, range: () => xRange || [t[0], t[t.length - 1]] },
        y: { range: () => yRange },
      },
      series: [
        { label: this.fig.x.label },
        ...series.map((s) => ({ label: s.label, stroke: s.colour, width: 1.75, points: { show: false } })),
        ...(reference ? [{ label: reference.label, stroke: reference.colour, width: 2, dash: [6, 4], points: { show: false } }] : []),
      ],
      axes: [
        axisStyle(this.fig.x.label, { size: 32, space: 50 }),
        axisStyle(this.fig.y.label, { size: yAxisSize, space: 28 }),
      ],
    };
    return new this.uPlot(opts, data, this.plotEl);
  }

  _xyPlot(series) {
    const xRange = niceRange(...extent(series.map((s) => s.x)), true);
    const yRange = niceRange(...extent(series.map((s) => s.y)));
    const data = [null, ...series.map((s) => [s.x, s.y])];
    const opts = {
      ...this._size(),
      mode: 2,
      pxAlign: 0,
      legend: { show: false },
      cursor: { show: false },
      scales: {
        x: { time: false, auto: false, range: () => xRange },
        // The path's Y (right of the initial heading) grows downwards: seen from above, as in the
        // live top view, a right turn curves clockwise.
        y: { auto: false, range: () => yRange, dir: this.fig.y.downward ? -1 : 1 },
      },
      series: [
        {},
        ...series.map((s) => ({
          label: s.label,
          stroke: s.colour,
          width: 1.75,
          paths: xyPath,
          points: { show: false },
          facets: [{ scale: 'x', auto: false }, { scale: 'y', auto: false }],
        })),
      ],
      axes: [
        axisStyle(this.fig.x.label, { size: 32, space: 50 }),
        axisStyle(this.fig.y.label, { size: yAxisSize, space: 28 }),
      ],
      hooks: { draw: [endDots] },
    };
    return new this.uPlot(opts, data, this.plotEl);
  }

  /** Follows the width of the page. */
  resize() {
    if (!this.plot) return;
    const { width, height } = this._size();
    if (this.plot.width !== width || this.plot.height !== height) this.plot.setSize({ width, height });
  }

  /** Draws title, context, plot and legend into one canvas and downloads it as PNG. */
  exportPng(fileName) {
    if (!this.plot) return null;
    const src = this.plot.ctx.canvas;
    const k = src.width / this.plot.width; // device pixels per CSS pixel
    const pad = 14 * k;
    const measure = document.createElement('canvas').getContext('2d');
    const legendFont = `${12 * k}px ${FONT}`;
    measure.font = legendFont;
    // Legend rows: items wrapped to the plot's width.
    const rows = [[]];
    let rowW = 0;
    const itemW = (it) => 28 * k + measure.measureText(it.label).width + 18 * k;
    for (const it of this.legendItems) {
      const w = itemW(it);
      if (rowW + w > src.width && rows[rows.length - 1].length) {
        rows.push([]);
        rowW = 0;
      }
      rows[rows.length - 1].push(it);
      rowW += w;
    }
    const titleH = 22 * k, contextH = 18 * k, rowH = 18 * k;
    const W = src.width + 2 * pad;
    const H = pad + titleH + contextH + rows.length * rowH + 6 * k + src.height + pad;
    const c = document.createElement('canvas');
    c.width = Math.round(W);
    c.height = Math.round(H);
    const ctx = c.getContext('2d');
    ctx.fillStyle = SHEET.bg;
    ctx.fillRect(0, 0, c.width, c.height);
    ctx.textBaseline = 'middle';
    ctx.fillStyle = SHEET.text;
    ctx.font = `600 ${15 * k}px ${FONT}`;
    let y = pad + titleH / 2;
    ctx.fillText(this.fig.title + (this.badge.textContent ? ' (' + this.badge.textContent + ')' : ''), pad, y);
    y += titleH / 2 + contextH / 2;
    ctx.fillStyle = SHEET.dim;
    ctx.font = `${12 * k}px ${FONT}`;
    ctx.fillText(this.context, pad, y);
    y += contextH / 2;
    ctx.font = legendFont;
    for (const row of rows) {
      let x = pad;
      const cy = y + rowH / 2;
      for (const it of row) {
        ctx.strokeStyle = it.colour;
        ctx.fillStyle = it.colour;
        ctx.lineWidth = 2.5 * k;
        ctx.setLineDash(it.kind === 'dash' ? [6 * k, 4 * k] : []);
        if (it.kind === 'dot') {
          ctx.beginPath();
          ctx.arc(x + 11 * k, cy, 3.5 * k, 0, 2 * Math.PI);
          ctx.fill();
        } else {
          ctx.beginPath();
          ctx.moveTo(x, cy);
          ctx.lineTo(x + 22 * k, cy);
          ctx.stroke();
        }
        ctx.setLineDash([]);
        ctx.fillStyle = SHEET.text;
        ctx.fillText(it.label, x + 28 * k, cy);
        x += itemW(it);
      }
      y += rowH;
    }
    y += 6 * k;
    ctx.drawImage(src, pad, y);
    const name = fileName || this.fileName || 'fourws-' + this.fig.id + '.png';
    c.toBlob((blob) => {
      if (!blob) return;
      const url = URL.createObjectURL(blob);
      const a = document.createElement('a');
      a.href = url;
      a.download = name;
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10_000);
    }, 'image/png');
    return c;
  }
}
