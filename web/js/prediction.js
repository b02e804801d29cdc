// Live prediction: where each car will go over the next few seconds if the inputs stay as they
// are, drawn as a faint dashed path ahead of it in the car's colour. Recomputed every frame while
// the steering, Kl or speed slider is being moved (and, with "Always", all the time), by one call
// into wasm: Simulator.predict(horizon, dt) steps copies of the states with the inputs frozen
// (crates/fourws-wasm/src/live.rs; it sub-steps slow cars for stability) and writes the points to a
// buffer read through the same Float64Array view of wasm memory as the samples (no allocation).
//
// The toolbar controls (built here, in the top view's tool group): "Predict" (data-testid="predict",
// aria-pressed; on by default) switches the prediction on and off; "Always" (data-testid=
// "predict-always", aria-pressed; off by default) keeps it on while nothing is being moved; the
// horizon (data-testid="predict-horizon", a select of HORIZON_CHOICES_S, with the address's own
// value added when it is not one of them) sets how far ahead the path looks.
// For tests and the benchmark: snapshot() (window.fourws.prediction()) and setMode().
//
// Off the main thread: the paths are computed in a module worker (prediction-worker.js) with its
// own Simulator of the same parameters. Each frame the page writes the live state into the
// adapter's seed buffer (Simulator.writePredictionSeed: no allocation) and posts a copy of it (the
// worker keeps nothing of it to send back); the worker's points come back in one of two buffers
// that go back and forth (transferred, not copied), and are drawn from the next frame on (a frame
// later: at 20 m/s the path's start is a third of a metre behind the car, under its body). One
// request is in flight at a time; a frame that finds it busy asks again when the answer arrives.
// Without a worker (or if it fails) the page computes the paths itself, as before, in the frame.

import { dashPolyline } from './dashes.js';
import { MAX_CARS } from './top-view-frame.js';
import { numText } from './vehicles.js';

export const HORIZON_S = 5;
// The horizons the address may ask for (horizon=, url-state.js), s: the adapter predicts up to 20 s.
export const HORIZON_MIN_S = 1;
export const HORIZON_MAX_S = 20;
// The horizons the page offers, s (the address may ask for any other in range).
export const HORIZON_CHOICES_S = [2, 3, 5, 8, 10, 15, 20];
// 51 points over 5 s: 200 evaluations a car, within 1 mm of the 1 ms path from 5 m/s up (the
// adapter sub-steps slower cars); a polyline of 2 m chords at 20 m/s.
export const DT_S = 0.1;
const LINGER_MS = 700; // a keyboard change keeps the prediction up this long
const DASH_PX = 7; // dashes and gaps, CSS px (cut by dashes.js, not setLineDash)
const GAP_PX = 6;
const NO_DASH = [];

/**
 * Strokes the predicted paths of the cars `view` shows, dashed, with a ring where each ends: `src`
 * {mem, at, stride, cars} holds [vehicle][point][x, y] from mem[at], `stride` numbers a vehicle,
 * `points` points each (null: none). Returns the number of paths drawn. Used on the page and in
 * the top view's worker alike.
 */
export function drawPaths(ctx, view, src, points) {
  if (!src || points < 2) return 0;
  const { mem, at, stride, cars } = src;
  let drawn = 0;
  const px = 1 / view.camera.scale;
  ctx.save();
  ctx.lineWidth = 2 * px;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'butt';
  ctx.setLineDash(NO_DASH);
  ctx.globalAlpha = 0.6;
  for (let v = 0; v < Math.min(view.nveh, cars); v++) {
    if (!view.isShown(v)) continue;
    const base = at + v * stride;
    const colour = view.trailColour(v);
    ctx.strokeStyle = colour;
    ctx.beginPath();
    dashPolyline(ctx, mem, base, points, DASH_PX * px, GAP_PX * px, view.viewRect(4 * px));
    ctx.stroke();
    // A ring where the car will be at the end of the horizon.
    const e = base + 2 * (points - 1);
    ctx.fillStyle = colour;
    ctx.beginPath();
    ctx.arc(mem[e], mem[e + 1], 3.5 * px, 0, Math.PI * 2);
    ctx.fill();
    drawn++;
  }
  ctx.restore();
  return drawn;
}

export class Prediction {
  /**
   * @param bridge the SimBridge (sim-bridge.js)
   * @param view the top view (TopViewHost, top-view-host.js): its redraw flag
   * @param tools the top view's camera tool group: the two toggle buttons and the horizon's select go in a group of their own after it
   * @param inputs the element whose range inputs count as "being moved" (the sliders)
   * @param options.useWorker compute the paths in a worker (default: where workers exist)
   * @param options.onChange called when the mode or the horizon changes (the address keeps them)
   */
  constructor(bridge, view, tools, inputs, { useWorker = typeof Worker === 'function', onChange = null } = {}) {
    this.bridge = bridge;
    this.view = view;
    this.enabled = true;
    this.always = false;
    this.horizon = HORIZON_S;
    this.dt = DT_S;
    this.onChange = onChange;
    this.points = 0; // per vehicle, from the last predict()
    this.drawn = 0; // paths drawn by the last draw()
    this.dragging = false;
    this.lastInput = -Infinity;
    this._sim = null;
    this._at = 0; // f64 index of the prediction buffer
    this._stride = 0; // f64s per vehicle slot
    this._wasActive = false;
    this.buttons = tools ? this._buildButtons(tools) : null;
    if (inputs) this._watch(inputs);
    // The worker (see the header); `_local` until it says it is ready, and for good if it fails.
    this._local = true;
    this._worker = null;
    this._busy = false; // a request is in flight
    this._again = false; // a frame came while it was: ask again on the answer
    this._seq = 0;
    this._since = 0; // answers to requests before this one are stale (the path was switched off)
    this._seed = null; // Float64Array, sized on the first request; posted as a copy, kept here
    this._cars = 0; // vehicles in the worker's last answer
    // Sized for the longest horizon: setHorizon() needs no new buffers (one is in the worker's hands).
    const pts = MAX_CARS * 2 * (Math.floor(HORIZON_MAX_S / this.dt + 1e-9) + 1);
    this._shown = new Float64Array(pts); // the points drawn now, [vehicle][point][x, y] packed
    this._spare = new Float64Array(pts); // the other buffer, sent to be filled
    this._sentParams = null;
    // Settles once the worker is up or the page predicts itself (tests wait for it: see TopViewHost.ready).
    this.ready = new Promise((resolve) => (this._ready = resolve));
    this._src = { mem: null, at: 0, stride: 0, cars: 0 }; // what _source() returns (no allocation a frame)
    if (useWorker) this._startWorker();
    if (!this._worker) this._ready();
  }

  _startWorker() {
    let w;
    try {
      w = new Worker(new URL('./prediction-worker.js', import.meta.url), { type: 'module', name: 'fourws-prediction' });
    } catch (e) {
      console.warn('fourws: no prediction worker, predicting in the page:', e);
      return;
    }
    const fail = (why) => {
      if (this._worker !== w) return;
      console.warn('fourws: the prediction worker failed, predicting in the page:', why);
      this._worker = null;
      this._local = true;
      this._busy = false;
      this.points = 0; // the page's own next prediction fills the adapter's buffer
      w.terminate();
      this._ready();
    };
    w.onerror = (e) => fail(e.message || e);
    w.onmessageerror = () => fail('a message could not be read');
    w.onmessage = (ev) => {
      const m = ev.data;
      if (m.type === 'ready') {
        this._ready();
        this._local = false;
        this._awaitFresh(); // the page's own paths are in another buffer
      } else if (m.type === 'init-error') {
        fail(m.message);
      } else if (m.type === 'points' || m.type === 'error') {
        this._answer(m);
        if (m.type === 'error') fail(m.message);
      }
    };
    this._worker = w;
  }

  /** Posts the live state to the worker (at most one request in flight). */
  _request() {
    if (this._busy) {
      this._again = true;
      return;
    }
    const bridge = this.bridge;
    if (bridge.params !== this._sentParams) {
      this._sentParams = bridge.params;
      this._worker.postMessage({ type: 'params', params: bridge.params });
    }
    const sim = bridge.sim;
    const len = sim.writePredictionSeed();
    if (!this._seed || this._seed.length !== len) this._seed = new Float64Array(len);
    const seed = this._seed, mem = bridge.mem, at = sim.predictionSeedPtr() >>> 3;
    for (let i = 0; i < len; i++) seed[i] = mem[at + i]; // no subarray view a frame
    const out = this._spare;
    this._spare = null; // goes to the worker and comes back with the answer
    this._busy = true;
    this._again = false;
    // The seed as a copy (a few hundred bytes): nothing to send back. `out` transferred.
    this._worker.postMessage({ type: 'predict', seq: ++this._seq, seed, out, horizonS: this.horizon, dtS: this.dt },
      [out.buffer]);
  }

  _answer(m) {
    this._busy = false;
    if (m.type === 'points' && m.seq >= this._since) {
      this._spare = this._shown;
      this._shown = m.out;
      this.points = m.points;
      this._cars = m.vehicles;
      this.view.dirty = true;
    } else {
      this._spare = m.out;
    }
    if (this._again && this.active && !this._local) this._request();
  }

  _buildButtons(camera) {
    const tools = document.createElement('div');
    tools.className = camera.className || 'view-tools';
    tools.setAttribute('role', 'group');
    tools.setAttribute('aria-label', 'Predicted path');
    camera.after(tools);
    const make = (testid, text, title) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'btn btn-small';
      b.dataset.testid = testid;
      b.textContent = text;
      b.title = title;
      tools.append(b);
      return b;
    };
    const on = make('predict', 'Predict', this._predictTitle());
    const always = make('predict-always', 'Always', 'Keep the predicted path on, not only while a slider moves');
    const horizon = document.createElement('select');
    horizon.autocomplete = 'off';
    horizon.dataset.testid = 'predict-horizon';
    horizon.setAttribute('aria-label', "Predicted path's horizon, s");
    horizon.title = 'How far ahead the predicted path looks';
    tools.append(horizon);
    on.addEventListener('click', () => this.setMode(this.enabled ? 'off' : this.always ? 'always' : 'drag'));
    always.addEventListener('click', () => this.setMode(this.always ? 'drag' : 'always'));
    horizon.addEventListener('change', () => this.setHorizon(Number(horizon.value)));
    const b = { on, always, horizon };
    this._showButtons(b);
    return b;
  }

  _predictTitle() {
    return 'Draw where each car goes over the next ' + this.horizon + ' s if the inputs stay as they are (while a slider moves)';
  }

  _showButtons(b = this.buttons) {
    if (!b) return;
    b.on.title = this._predictTitle();
    b.on.setAttribute('aria-pressed', String(this.enabled));
    b.always.setAttribute('aria-pressed', String(this.enabled && this.always));
    b.always.disabled = !this.enabled;
    b.horizon.disabled = !this.enabled;
    // The choices, and the horizon in force among them where it is not one (from the address).
    const choices = HORIZON_CHOICES_S.includes(this.horizon) ? HORIZON_CHOICES_S
      : [...HORIZON_CHOICES_S, this.horizon].sort((x, y) => x - y);
    if (b.horizon.options.length !== choices.length || choices.some((h, i) => Number(b.horizon.options[i].value) !== h)) {
      b.horizon.replaceChildren(...choices.map((h) => new Option(numText(h) + ' s', String(h))));
    }
    b.horizon.value = String(this.horizon);
  }

  /** 'off', 'drag' (while a slider moves: the default) or 'always'. */
  setMode(mode) {
    const before = this.mode;
    this.enabled = mode !== 'off';
    if (mode === 'always') this.always = true;
    else if (mode === 'drag') this.always = false;
    this._showButtons();
    this.view.dirty = true;
    if (this.mode !== before && this.onChange) this.onChange();
  }

  /** How far ahead the paths go, s, in [HORIZON_MIN_S, HORIZON_MAX_S] (a value outside is clamped). */
  setHorizon(seconds) {
    const h = Math.min(HORIZON_MAX_S, Math.max(HORIZON_MIN_S, Number(seconds) || HORIZON_S));
    if (h === this.horizon) return;
    this.horizon = h;
    this._showButtons();
    // Paths of the old length are not shown again: the next answer is of the new one.
    if (!this._local) this._awaitFresh();
    this.view.dirty = true;
    if (this.onChange) this.onChange();
  }

  get mode() {
    return !this.enabled ? 'off' : this.always ? 'always' : 'drag';
  }

  _watch(root) {
    const isRange = (e) => e.target && e.target.type === 'range';
    root.addEventListener('pointerdown', (e) => {
      if (isRange(e)) this.dragging = true;
    });
    const up = () => {
      if (this.dragging) {
        this.dragging = false;
        this.lastInput = performance.now();
      }
    };
    window.addEventListener('pointerup', up);
    window.addEventListener('pointercancel', up);
    root.addEventListener('input', (e) => {
      if (isRange(e)) this.lastInput = performance.now();
    });
  }

  /** Whether the path is shown now. */
  get active() {
    if (!this.enabled) return false;
    return this.always || this.dragging || performance.now() - this.lastInput < LINGER_MS;
  }

  /** Recomputes the prediction if it is shown (once per frame, after the simulation step). */
  update() {
    const active = this.active;
    if (active !== this._wasActive) {
      this._wasActive = active;
      this.view.dirty = true;
      if (active && !this._local) this._awaitFresh(); // switched on: the state now, not the last shown
    }
    if (!active) return;
    if (!this._local) {
      this._request();
      return;
    }
    const bridge = this.bridge;
    const sim = bridge.sim;
    try {
      this.points = sim.predict(this.horizon, this.dt);
    } catch (e) {
      console.warn('fourws: prediction failed:', e);
      this.points = 0;
      return;
    }
    if (sim !== this._sim) {
      // Fixed for a Simulator's lifetime (API.md); a rebuilt one has its own.
      this._sim = sim;
      this._at = sim.predictionPtr() >>> 3;
      this._stride = sim.predictionStride * 2;
    }
    this.view.dirty = true;
  }

  /**
   * What draw() would draw: {mem, at, stride, cars} (see _source) with `points` points a car, or
   * null when no path is shown. The page's top-view host sends it to the top view's worker.
   */
  shownPaths() {
    return this._wasActive && this.points > 1 ? this._source() : null;
  }

  /** Draws the paths in the top view's world transform (TopView.draw, before the cars); returns how many. */
  draw(ctx, view) {
    this.drawn = drawPaths(ctx, view, this.shownPaths(), this.points);
    return this.drawn;
  }

  /** The last prediction as plain arrays, for tests (rare path: allocates). */
  snapshot() {
    const { mem, at, stride, cars: n } = this._source();
    const cars = [];
    for (let v = 0; v < Math.min(this.bridge.nveh, n); v++) {
      const pts = [];
      const base = at + v * stride;
      for (let k = 0; k < this.points; k++) pts.push([mem[base + 2 * k], mem[base + 2 * k + 1]]);
      cars.push(pts);
    }
    return {
      mode: this.mode, active: this._wasActive, drawn: this.drawn, horizonS: this.horizon, dtS: this.dt, points: this.points, cars,
      worker: !this._local,
    };
  }

  /** Where the last paths are: the worker's answer, or the adapter's buffer in wasm memory. */
  _source() {
    const src = this._src;
    if (!this._local) {
      src.mem = this._shown;
      src.at = 0;
      src.stride = 2 * this.points;
      src.cars = this._cars;
    } else {
      src.mem = this.bridge.mem;
      src.at = this._at;
      src.stride = this._stride;
      src.cars = this.bridge.nveh;
    }
    return src;
  }

  /** Draws nothing until the worker answers a request made from now on (its earlier answers are stale). */
  _awaitFresh() {
    this.points = 0;
    this._since = this._seq + 1;
  }
}
