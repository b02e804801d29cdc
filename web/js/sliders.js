// The three driver-input sliders, built from the adapter's inputSchema(): steering (degrees), the
// rear/front steer ratio Kl, and the target speed (m/s). Each input's value is in the unit it shows;
// arrow keys move by one step, Page Up/Down by a tenth of the range, Home/End to the ends.

import { fixed, signed, side, MINUS } from './format.js';
import { setLiveText } from './live-text.js';
import { guardSliderTouch } from './touch-guard.js';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/** Number of decimals a step needs (0.1 → 1, 0.05 → 2). */
function decimalsOf(step) {
  const s = String(step);
  const i = s.indexOf('.');
  return i < 0 ? 0 : s.length - i - 1;
}

class Slider {
  constructor(container, spec, cfg) {
    this.spec = spec;
    this.cfg = cfg;
    const id = 'slider-' + cfg.testid;
    this.root = el('div', 'slider ' + cfg.cls);
    const head = el('div', 'slider-head');
    const label = el('label', '', cfg.label);
    label.htmlFor = id;
    label.title = spec.doc || '';
    this.valueEl = el('span', 'slider-value');
    this.valueEl.setAttribute('aria-hidden', 'true');
    const live = el('span', 'live-text'); // laid out alone while dragged (style.css .live-text)
    this.mainEl = el('span', '');
    this.unitEl = el('span', 'unit', ' ' + cfg.unit);
    this.subEl = el('span', 'slider-sub', '');
    live.append(this.mainEl, this.unitEl, this.subEl);
    this.valueEl.append(live);
    head.append(label, this.valueEl);

    const input = el('input');
    input.type = 'range';
    input.autocomplete = 'off';
    input.id = id;
    input.dataset.testid = cfg.testid;
    input.min = String(cfg.min);
    input.max = String(cfg.max);
    input.step = String(cfg.step);
    input.value = String(cfg.initial);
    input.disabled = true;
    if (spec.doc) input.title = spec.doc;
    this.input = input;

    const ticks = el('div', 'slider-ticks');
    ticks.setAttribute('aria-hidden', 'true');
    for (const tick of cfg.ticks) ticks.append(setTick(el('span', tick[1] || ''), tick));
    this.ticksEl = ticks;
    this.noteEl = el('div', 'slider-note', '');
    this.noteEl.setAttribute('aria-live', 'polite');

    const track = el('div', 'slider-track'); // the moving thumb is laid out alone (style.css)
    track.append(input);
    this.root.append(head, track, ticks, this.noteEl);
    container.append(this.root);

    // Grabbing the slider (even before it moves) hands it to the user; a finger does so once it
    // shows it means the slider, not the page it may be scrolling (touch-guard.js).
    guardSliderTouch(input, cfg.onGrab);
    input.addEventListener('input', () => {
      const v = this.value;
      this._show(v);
      if (cfg.onInput) cfg.onInput(v);
    });
    input.addEventListener('dblclick', () => {
      this.set(cfg.initial);
      if (cfg.onInput) cfg.onInput(cfg.initial);
    });
    this._shown = NaN;
    this._show(this.value);
  }

  get value() {
    return Number(this.input.value);
  }

  /** Sets the slider from code (no input event); `shown` is displayed if given (may lie outside). */
  set(v, shown) {
    const s = String(v);
    if (this.input.value !== s) this.input.value = s;
    this._show(shown === undefined ? v : shown);
  }

  _show(v) {
    if (v === this._shown) return;
    this._shown = v;
    const text = this.cfg.format(v);
    // Only what changed: setting the same text still replaces its node, laid out and painted again.
    const sub = text.sub ? '  ' + text.sub : '';
    setLiveText(this.mainEl, text.main);
    setLiveText(this.subEl, sub);
    this.input.setAttribute('aria-valuetext', text.spoken);
    if (this.cfg.onShow) this.cfg.onShow(v, this);
  }

  enable(on) {
    this.input.disabled = !on;
  }

  /**
   * Changes the slider's range (the wide-range option, wide-range.js). A value outside the new
   * range is clamped by the browser; that change is passed on like a user's move (cfg.onInput).
   */
  setRange(min, max) {
    const before = this.value;
    this.cfg.min = min;
    this.cfg.max = max;
    this.input.min = String(min);
    this.input.max = String(max);
    if (this.cfg.ticksFor) {
      const spans = this.ticksEl.children;
      this.cfg.ticksFor(min, max).forEach((tick, i) => {
        if (spans[i]) setTick(spans[i], tick);
      });
    }
    const after = this.value;
    this._shown = NaN;
    this._show(after);
    if (after !== before && this.cfg.onInput) this.cfg.onInput(after);
  }

  note(text) {
    const el = this.noteEl;
    if (el.textContent === text) return;
    const h = text === '' ? el.getBoundingClientRect().height : 0;
    if (h > 0) {
      // Its height stays where the sliders share a row (style.css), so that nothing under them
      // moves while a slider is in hand; a resize lets go (buildSliders).
      el.style.setProperty('--kept-height', h + 'px');
      el.classList.add('is-kept');
    }
    el.textContent = text;
  }
}

/**
 * Writes tick [text, class, extra] into `span`: `extra` (" phase", " (72 km/h)") in a span of its
 * own, which a narrow slider leaves out (style.css .tick-extra) rather than run the ticks together.
 */
function setTick(span, [text, , extra]) {
  span.textContent = text;
  if (extra) span.append(el('span', 'tick-extra', extra));
  return span;
}

/** Builds the sliders; `on` has steer(deg), kl(kl), speed(mps) callbacks. */
export function buildSliders(container, bridge, on) {
  const spec = (name, fallback) => ({ ...fallback, ...(bridge.input(name) || {}) });

  const steerSpec = spec('steer_deg', { min: -10, max: 10, default: 0, step: 0.1, unit: 'deg', doc: '' });
  const steerStep = Math.min(steerSpec.step || 0.1, 0.1);
  const steerDigits = Math.max(1, decimalsOf(steerStep));
  const steerTicks = (min, max) => {
    const m = Math.max(Math.abs(min), Math.abs(max));
    const d = Number.isInteger(m) ? 0 : decimalsOf(+m.toFixed(6));
    return [[fixed(-m, d) + '° left'], ['straight'], [fixed(m, d) + '° right']];
  };
  const steer = new Slider(container, steerSpec, {
    testid: 'steer',
    cls: 'slider-steer',
    label: 'Steering δf (front wheels)',
    unit: '°',
    min: steerSpec.min,
    max: steerSpec.max,
    step: steerStep,
    initial: steerSpec.default,
    ticks: steerTicks(steerSpec.min, steerSpec.max),
    ticksFor: steerTicks,
    format: (v) => ({
      main: signed(v, steerDigits),
      sub: side(v, 1e-9, 'right', 'left', 'straight'),
      spoken: fixed(Math.abs(v), steerDigits) + ' degrees ' + side(v, 1e-9, 'right', 'left', 'straight'),
    }),
    onInput: on.steer,
    onGrab: on.steerGrab,
  });

  const klSpec = spec('kl', { min: -1, max: 1, default: 0, step: 0.05, unit: '-', doc: '' });
  klSpec.doc = 'Kl = δr / δf: the rear wheels steer Kl times the front angle. ' + (klSpec.doc || '');
  const klStep = klSpec.step && klSpec.step <= 0.05 ? klSpec.step : 0.05;
  const kl = new Slider(container, klSpec, {
    testid: 'kl',
    cls: 'slider-kl',
    label: 'Rear steer ratio Kl',
    unit: '',
    min: klSpec.min,
    max: klSpec.max,
    step: klStep,
    initial: klSpec.default,
    ticks: [
      [MINUS + fixed(Math.abs(klSpec.min), 0) + ' negative', 'tick-neg', ' phase'],
      ['0 · 2WS'],
      ['+' + fixed(klSpec.max, 0) + ' positive', 'tick-pos', ' phase'],
    ],
    format: (v) => {
      const phase = side(v, 1e-9, 'positive (same) phase', 'negative (opposite) phase', '2WS (front steer only)');
      return { main: signed(v, 2), sub: phase, spoken: fixed(v, 2) + ', ' + phase };
    },
    onShow: (v, s) => {
      s.root.classList.toggle('is-neg', v < -1e-9);
      s.root.classList.toggle('is-pos', v > 1e-9);
    },
    onInput: on.kl,
  });

  const speedSpec = spec('speed_target_m_s', { min: 0, max: 40, default: 20, step: 0.5, unit: 'm/s', doc: '' });
  const speedStep = speedSpec.step && speedSpec.step <= 1 ? speedSpec.step : 0.5;
  const speedDigits = Math.max(1, decimalsOf(speedStep));
  const kmh = (v) => fixed(v * 3.6, 0) + ' km/h';
  const speedTicks = (min, max) => {
    const mid = (min + max) / 2;
    return [
      [fixed(min, 0) + ' m/s'],
      [fixed(mid, 0) + ' m/s', '', ' (' + kmh(mid) + ')'],
      [fixed(max, 0) + ' m/s', '', ' (' + kmh(max) + ')'],
    ];
  };
  speedSpec.doc = speedSpec.doc || 'The speed the car drives to, through its own drive and brake torques (never set directly).';
  const speed = new Slider(container, speedSpec, {
    testid: 'speed-target',
    cls: 'slider-speed',
    label: 'Target speed',
    unit: 'm/s',
    min: speedSpec.min,
    max: speedSpec.max,
    step: speedStep,
    initial: speedSpec.default,
    ticks: speedTicks(speedSpec.min, speedSpec.max),
    ticksFor: speedTicks,
    format: (v) => ({
      main: fixed(v, speedDigits),
      sub: kmh(v),
      spoken: fixed(v, speedDigits) + ' metres per second, ' + kmh(v),
    }),
    onInput: on.speed,
  });

  // A new window size is a new layout: the kept note heights (Slider.note) go.
  addEventListener('resize', () => {
    for (const s of [steer, kl, speed]) s.noteEl.classList.remove('is-kept');
  });
  return { steer, kl, speed };
}
