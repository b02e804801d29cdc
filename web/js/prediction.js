// Live prediction: where each car will go over the next few seconds if the inputs stay as they
// are, drawn as a faint dashed path ahead of it in the car's colour. Recomputed every frame while
// the steering, Kl or speed slider is being moved (and, with "Always", all the time), by one call
// into wasm: Simulator.predict(horizon, dt) steps copies of the states with the inputs frozen
// (crates/fourws-wasm/src/live.rs; it sub-steps slow cars for stability) and writes the points to a
// buffer read through the same Float64Array view of wasm memory as the samples (no allocation).
//
// The toolbar buttons (built here, in the top view's tool group): "Predict" (data-testid="predict",
// aria-pressed; on by default) switches the prediction on and off; "Always" (data-testid=
// "predict-always", aria-pressed; off by default) keeps it on while nothing is being moved.
// For tests and the benchmark: snapshot() (window.fourws.prediction()) and setMode().

import { dashPolyline } from './dashes.js';

export const HORIZON_S = 5;
// 51 points over 5 s: 200 evaluations a car, within 1 mm of the 1 ms path from 5 m/s up (the
// adapter sub-steps slower cars); a polyline of 2 m chords at 20 m/s.
export const DT_S = 0.1;
const LINGER_MS = 700; // a keyboard change keeps the prediction up this long
const DASH_PX = 7; // dashes and gaps, CSS px (cut by dashes.js, not setLineDash)
const GAP_PX = 6;
const NO_DASH = [];

export class Prediction {
  /**
   * @param bridge the SimBridge (sim-bridge.js)
   * @param view the TopView: its colours, visible cars and redraw flag
   * @param tools the top view's camera tool group: the two toggle buttons go in a group of their own after it
   * @param inputs the element whose range inputs count as "being moved" (the sliders)
   */
  constructor(bridge, view, tools, inputs) {
    this.bridge = bridge;
    this.view = view;
    this.enabled = true;
    this.always = false;
    this.horizon = HORIZON_S;
    this.dt = DT_S;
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
    const on = make('predict', 'Predict',
      'Draw where each car goes over the next ' + this.horizon + ' s if the inputs stay as they are (while a slider moves)');
    const always = make('predict-always', 'Always', 'Keep the predicted path on, not only while a slider moves');
    on.addEventListener('click', () => this.setMode(this.enabled ? 'off' : this.always ? 'always' : 'drag'));
    always.addEventListener('click', () => this.setMode(this.always ? 'drag' : 'always'));
    const b = { on, always };
    this._showButtons(b);
    return b;
  }

  _showButtons(b = this.buttons) {
    if (!b) return;
    b.on.setAttribute('aria-pressed', String(this.enabled));
    b.always.setAttribute('aria-pressed', String(this.enabled && this.always));
    b.always.disabled = !this.enabled;
  }

  /** 'off', 'drag' (while a slider moves: the default) or 'always'. */
  setMode(mode) {
    this.enabled = mode !== 'off';
    if (mode === 'always') this.always = true;
    else if (mode === 'drag') this.always = false;
    this._showButtons();
    this.view.dirty = true;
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
    }
    if (!active) return;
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

  /** Draws the paths in the top view's world transform (called by TopView.draw before the cars). */
  draw(ctx, view) {
    let drawn = 0;
    if (this._wasActive && this.points > 1) {
      const mem = this.bridge.mem;
      const px = 1 / view.camera.scale;
      ctx.save();
      ctx.lineWidth = 2 * px;
      ctx.lineJoin = 'round';
      ctx.lineCap = 'butt';
      ctx.setLineDash(NO_DASH);
      ctx.globalAlpha = 0.6;
      for (let v = 0; v < view.nveh; v++) {
        if (!view.isShown(v)) continue;
        const base = this._at + v * this._stride;
        const colour = view.trailColour(v);
        ctx.strokeStyle = colour;
        ctx.beginPath();
        dashPolyline(ctx, mem, base, this.points, DASH_PX * px, GAP_PX * px, view.viewRect(4 * px));
        ctx.stroke();
        // A ring where the car will be at the end of the horizon.
        const e = base + 2 * (this.points - 1);
        ctx.fillStyle = colour;
        ctx.beginPath();
        ctx.arc(mem[e], mem[e + 1], 3.5 * px, 0, Math.PI * 2);
        ctx.fill();
        drawn++;
      }
      ctx.restore();
    }
    if (drawn !== this.drawn) {
      this.drawn = drawn;
      view.canvas.dataset.predictionPaths = String(drawn);
    }
  }

  /** The last prediction as plain arrays, for tests (rare path: allocates). */
  snapshot() {
    const mem = this.bridge.mem;
    const cars = [];
    for (let v = 0; v < this.bridge.nveh; v++) {
      const pts = [];
      const base = this._at + v * this._stride;
      for (let k = 0; k < this.points; k++) pts.push([mem[base + 2 * k], mem[base + 2 * k + 1]]);
      cars.push(pts);
    }
    return { mode: this.mode, active: this._wasActive, drawn: this.drawn, horizonS: this.horizon, dtS: this.dt, points: this.points, cars };
  }
}
