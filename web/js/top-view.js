// The to-scale top view: ground grid with a scale bar, the path driven, the car with its four wheels
// at their real steer angles, its velocity and turn centre, and a close-up of the car.
// In compare mode, up to four cars (each with its own path, in its vehicle colour) share the view;
// hidden vehicles are not drawn.
//
// Ground frame (MODEL.md §1): X along the initial heading, Y to its right, yaw ψ clockwise seen from
// above. The screen mapping is screen-x = X, screen-y = Y (downwards), a right-handed top view:
// the car starts heading to the right of the screen and a right turn (r > 0) curves downwards,
// i.e. clockwise on screen — as seen from above. Canvas rotations are clockwise for a positive
// angle, so the body is simply rotated by ψ and a wheel by its steer angle δ.
//
// No DOM here: the page's TopViewHost (top-view-host.js) measures the canvas, reads the colours
// (viewStyle) and mirrors the camera's state on the element, so that the same class draws on the
// page's canvas or, in a worker (top-view-worker.js), on the OffscreenCanvas it was handed.

import { Camera } from './camera.js';
import { TrailPath } from './trail-path.js';
import { clipSegment, dashSegment } from './dashes.js';
import { CAR_FIELDS, MAX_CARS } from './top-view-frame.js';
import { applySize, cssVar } from './offscreen.js';

const TAU = Math.PI * 2;
const NO_DASH = [];
const BODY_COLOUR = '#dfe7f1'; // the single car's body
const FRONT_OVERHANG_M = 0.85; // body ahead of the front axle (drawing only)
const REAR_OVERHANG_M = 0.9; // body behind the rear axle (drawing only)
const BODY_MARGIN_M = 0.16; // body half-width beyond half the track
const WHEEL_WIDTH_M = 0.21;
const INSET_W = 150; // close-up box, CSS px (one car)
const INSET_H = 214;
const INSET_COL_W = 66; // compare mode: width per car in the close-up
// The HTML hint over the bottom right corner ("Wheel or pinch to zoom, drag to pan", style.css
// .view-hint) has its own line: the close-up ends HINT_GAP above its top rather than run into the
// rear angle's label, and so does the scale bar where the two would meet (a narrow view). The host
// measures it (TopView.hint); without a measurement the close-up keeps EDGE from the bottom.
const HINT_GAP = 4;
const EDGE = 8; // CSS px between the scale bar's plate (or the close-up) and the canvas's edge
const SCALE_PLATE_H = 30; // the scale bar's plate: its label's line and the bar
const SCALE_PLATE_MAX_W = 225 + 16; // the longest bar and the plate's margins (its label is shorter)
const INSET_TEXT_H = 60; // CSS px of the close-up's height for its title, front and rear labels
// The wheels' guide lines: GUIDE_M either side of a wheel, or GUIDE_PX where that is longer on screen.
const GUIDE_M = 1.1;
const GUIDE_PX = 26;

/** How far, CSS px, a straight wheel's guide line reaches past the body `overhang_m` beyond its axle. */
function guideReach(pxPerM, overhang_m) {
  return Math.max(0, Math.max(GUIDE_M * pxPerM, GUIDE_PX) - overhang_m * pxPerM);
}

const HUD_PLATE = 'rgba(15, 20, 28, 0.75)'; // under the axes indicator and the scale bar

function newCar() {
  return { x: 0, y: 0, psi: 0, u: 0, v: 0, r: 0, deltaF: 0, deltaR: 0, kl: 0, speed: 0 };
}

/** The view's colours and fonts from the page's CSS custom properties (main thread only). */
export function viewStyle() {
  const style = getComputedStyle(document.documentElement);
  const font = cssVar(style, '--font', 'system-ui, sans-serif');
  return {
    colours: {
      ground: cssVar(style, '--ground', '#1a212c'),
      gridMinor: cssVar(style, '--grid-minor', '#232c39'),
      gridMajor: cssVar(style, '--grid-major', '#303c4d'),
      text: cssVar(style, '--text', '#e7edf5'),
      textDim: cssVar(style, '--text-dim', '#9aa8ba'),
      trail: cssVar(style, '--trail', '#ffb020'),
      front: cssVar(style, '--accent', '#ffd166'),
      neg: cssVar(style, '--neg', '#ff4f8b'),
      pos: cssVar(style, '--pos', '#2ec4f1'),
      neutral: cssVar(style, '--neutral', '#a7b3c2'),
      vel: cssVar(style, '--vel', '#7cf29c'),
      centre: cssVar(style, '--centre', '#c39bff'),
      panel: cssVar(style, '--panel', '#161e2a'),
      line: cssVar(style, '--line', '#2a3647'),
    },
    font: '12px ' + font,
    fontSmall: '11px ' + font,
  };
}

/** Nice 1-2-5 number at or above `x`. */
function niceUp(x) {
  const e = Math.pow(10, Math.floor(Math.log10(x)));
  const m = x / e;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * e;
}

export class TopView {
  /**
   * @param canvas the <canvas>
   * @param trails a Trail per vehicle slot (the first is the single car's)
   * @param geometry {a, b, track, wheelRadius} in metres
   * @param vehicleColours the slots' colours (compare mode)
   * @param style {colours, font, fontSmall} (viewStyle())
   */
  constructor(canvas, trails, geometry, vehicleColours, style) {
    this.canvas = canvas; // an HTMLCanvasElement or an OffscreenCanvas
    // The HTML over the canvas, in its CSS px (setOverlays): the legend (top right) ends at
    // legendBottom and starts at legendLeft (the close-up stays below it, the cars clear of it), the
    // hint over the bottom right corner is at hint {left, top} (null: none).
    this.legendBottom = 0;
    this.legendLeft = Infinity;
    this.hint = null;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.trails = trails;
    this._clip = new Float64Array(2);
    this._rect = new Float64Array(4);
    this.trailPaths = trails.map((t) => new TrailPath(t.capacity)); // what is stroked (trail-path.js)
    this.trail = trails[0];
    this.geometry = geometry;
    this.vehicleColours = vehicleColours;
    this.compare = false;
    this.nveh = 1;
    this.shown = [true, true, true, true];
    this.cssW = 1;
    this.cssH = 1;
    this.dpr = 1;
    this.dirty = true;
    this.cameraMoving = false; // the camera was still easing towards its target in the last draw()
    this.overlay = null; // {draw(ctx, view) → paths drawn} in world coordinates after the paths (prediction.js)
    this.overlayDrawn = 0; // what the overlay's last draw returned
    this.camera = new Camera(this);

    // The cars' current pose and motion, set by update(); `car` is the first.
    this.cars = [];
    for (let v = 0; v < MAX_CARS; v++) this.cars.push(newCar());
    this.car = this.cars[0];
    // Where the camera looks: the visible cars' centre and bounding box (see focus()).
    this._focus = { x: 0, y: 0, x0: 0, y0: 0, x1: 0, y1: 0, count: 0 };

    this.colours = style.colours;
    this.font = style.font;
    this.fontSmall = style.fontSmall;

    // The close-up, drawn into a canvas of its own and copied in: redrawn only when what it shows
    // changes (its size and place, the cars shown, their steer angles, Kl and colours), not every frame.
    this._inset = null; // {canvas, ctx}, made on first use
    this._insetKey = new Float64Array(8 + 4 * MAX_CARS).fill(NaN);
    this._insetGeometry = null;
    this._insetCompare = null;

    this._hudW = 0; // the axes indicator's plate, CSS px: measured on the first draw (the fonts are fixed)
    this._barMetres = NaN; // the scale bar's length, m, its label and the label's width, CSS px (measured when it changes)
    this._barLabel = '';
    this._barLabelW = 0;

    this._bounds = new Float64Array(4);
    this._fitBounds = new Float64Array(4);
    this._pad = { left: 24, right: 24, top: 40, bottom: 44 }; // see fitPadding (reused: no allocation per frame)
  }

  setGeometry(geometry) {
    this.geometry = geometry;
    this.dirty = true;
  }

  /** The canvas's size: CSS px, device pixels per CSS px, and its backing store in device px. */
  resize(cssW, cssH, dpr, w, h) {
    applySize(this, cssW, cssH, dpr, w, h);
    this.dirty = true;
  }

  /** Single car, or compare mode with `n` cars shown where `shown[v]` (rare path). */
  configure(compare, n, shown) {
    this.compare = compare;
    this.nveh = compare ? n : 1;
    for (let v = 0; v < MAX_CARS; v++) this.shown[v] = !compare || (v < n && !!shown[v]);
    this.dirty = true;
  }

  /** Whether vehicle `v` is drawn. */
  isShown(v) {
    return v < this.nveh && this.shown[v];
  }

  /** Copies the cars' state from the latest sample (called once per frame). */
  update(bridge) {
    const ch = bridge.ch;
    for (let v = 0; v < this.nveh; v++) {
      const c = this.cars[v];
      for (const f of CAR_FIELDS) c[f] = bridge.latest(ch[f], v);
    }
    this.dirty = true;
  }

  /**
   * The visible cars' centre and bounding box, m (the first car when none is visible).
   * Reuses one object: no allocation.
   */
  focus() {
    const f = this._focus;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, n = 0;
    for (let v = 0; v < this.nveh; v++) {
      const c = this.cars[v];
      if (!this.isShown(v) || !Number.isFinite(c.x) || !Number.isFinite(c.y)) continue;
      if (c.x < x0) x0 = c.x;
      if (c.x > x1) x1 = c.x;
      if (c.y < y0) y0 = c.y;
      if (c.y > y1) y1 = c.y;
      n++;
    }
    if (n === 0) {
      x0 = x1 = this.car.x;
      y0 = y1 = this.car.y;
    }
    f.x0 = x0; f.y0 = y0; f.x1 = x1; f.y1 = y1;
    f.x = (x0 + x1) / 2;
    f.y = (y0 + y1) / 2;
    f.count = n;
    return f;
  }

  /** Writes the visible paths' [minX, minY, maxX, maxY] into `out`; false when there is none. */
  pathBounds(out) {
    const b = this._bounds;
    let any = false;
    for (let v = 0; v < this.nveh; v++) {
      if (!this.isShown(v) || !this.trails[v].bounds(b)) continue;
      if (!any) {
        out[0] = b[0]; out[1] = b[1]; out[2] = b[2]; out[3] = b[3];
        any = true;
      } else {
        if (b[0] < out[0]) out[0] = b[0];
        if (b[1] < out[1]) out[1] = b[1];
        if (b[2] > out[2]) out[2] = b[2];
        if (b[3] > out[3]) out[3] = b[3];
      }
    }
    return any;
  }

  /** Number of cars in the close-up. */
  get insetCars() {
    if (!this.compare) return 1;
    let n = 0;
    for (let v = 0; v < this.nveh; v++) if (this.isShown(v)) n++;
    return n;
  }

  get insetW() {
    const n = this.insetCars;
    return n <= 1 ? INSET_W : Math.max(INSET_W, n * INSET_COL_W + 16);
  }

  /** Height of the close-up: up to INSET_H, no taller than its cars need, kept below the legend. */
  get insetH() {
    const need = INSET_TEXT_H + this._insetCarsH(this._insetScaleByWidth());
    return Math.min(INSET_H, Math.ceil(need), this._hintLine - (this.legendBottom + 8));
  }

  /** Where the HTML over the canvas is: {legendBottom, legendLeft, hint} as the host measured it (see the constructor). */
  setOverlays(o) {
    this.legendBottom = o.legendBottom;
    this.legendLeft = o.legendLeft;
    this.hint = o.hint;
    this.dirty = true;
  }

  /** CSS px from the top: the close-up ends above it, and so does the scale bar where it reaches the hint. */
  get _hintLine() {
    return this.hint ? this.hint.top - HINT_GAP : this.cssH - EDGE;
  }

  /** The close-up's scale, px per m, that fits a car and its wheels across its column. */
  _insetScaleByWidth() {
    return (this.insetCars <= 1 ? INSET_W - 40 : INSET_COL_W - 14) / (this.geometry.track + 1.2);
  }

  /** The drawn body's length, m, bumper to bumper. */
  get _bodyLengthM() {
    const g = this.geometry;
    return g.a + g.b + FRONT_OVERHANG_M + REAR_OVERHANG_M;
  }

  /** CSS px from the tip of the front wheels' guide lines to the tip of the rear ones, at `s` px per m. */
  _insetCarsH(s) {
    return this._bodyLengthM * s + guideReach(s, FRONT_OVERHANG_M) + guideReach(s, REAR_OVERHANG_M);
  }

  get insetShown() {
    return this.cssW >= 420 + (this.insetW - INSET_W) && this.cssH >= 300 && this.insetH >= 140 && this.insetCars > 0;
  }

  /** CSS px of the canvas kept free of the path by "fit path" (overlays sit there). */
  get fitPadding() {
    const p = this._pad;
    p.right = this.insetShown ? this.insetW + 56 : 24;
    p.top = 40;
    p.bottom = this.cssH - this._scaleBarBottom(EDGE + SCALE_PLATE_MAX_W) + SCALE_PLATE_H + 6;
    // The legend (top right): the cars keep left of it where that leaves half the width or more,
    // else below it (a phone, where it spans most of the width).
    const right = this.cssW - this.legendLeft + 8;
    if (this.legendBottom > 0 && right > p.right) {
      if (this.cssW - p.left - right >= 0.5 * this.cssW) p.right = right;
      else p.top = Math.max(p.top, this.legendBottom + 8);
    }
    return p;
  }

  /** Pixels per metre along the world axes, in device pixels. */
  get deviceScale() {
    return this.camera.scale * this.dpr;
  }

  /** Draws the whole view if anything changed (at most once per frame). */
  draw() {
    const animating = this.camera.tick();
    this.cameraMoving = animating;
    if (!this.dirty && !animating) return;
    this.dirty = false;

    const ctx = this.ctx;
    const W = this.canvas.width, H = this.canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = this.colours.ground;
    ctx.fillRect(0, 0, W, H);
    if (!this.carIsFinite()) {
      this._drawHud(ctx);
      return;
    }

    this._drawGrid(ctx, W, H);
    this._setWorldTransform(ctx);
    this._drawStart(ctx);
    const px = 1 / this.camera.scale;
    for (let v = 0; v < this.nveh; v++) {
      if (this.isShown(v)) this._drawTrail(ctx, v, this.cars[v], this.trailColour(v));
    }
    if (this.overlay) this.overlayDrawn = this.overlay.draw(ctx, this); // the predicted paths (prediction.js), under the cars
    for (let v = 0; v < this.nveh; v++) {
      if (this.isShown(v) && this.finite(this.cars[v])) this._drawTurnCentre(ctx, this.cars[v]);
    }
    for (let v = 0; v < this.nveh; v++) {
      const c = this.cars[v];
      if (this.isShown(v) && this.finite(c)) this._drawCar(ctx, c, c.x, c.y, c.psi, px, true, this.bodyColour(v));
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    for (let v = 0; v < this.nveh; v++) {
      if (this.isShown(v) && this.finite(this.cars[v])) this._drawCarFinder(ctx, this.cars[v], v);
    }
    this._drawHud(ctx);
    this._drawInset(ctx);
  }

  finite(c) {
    return Number.isFinite(c.x) && Number.isFinite(c.y) && Number.isFinite(c.psi);
  }

  /** Whether there is a car to draw (single: the car; compare: any vehicle, shown or not). */
  carIsFinite() {
    for (let v = 0; v < this.nveh; v++) if (this.finite(this.cars[v])) return true;
    return false;
  }

  trailColour(v) {
    return this.compare ? this.vehicleColours[v] : this.colours.trail;
  }

  bodyColour(v) {
    return this.compare ? this.vehicleColours[v] : BODY_COLOUR;
  }

  /** world (m) → device px */
  _toDeviceX(x) {
    return (this.cssW / 2 + (x - this.camera.cx) * this.camera.scale) * this.dpr;
  }

  _toDeviceY(y) {
    return (this.cssH / 2 + (y - this.camera.cy) * this.camera.scale) * this.dpr;
  }

  _setWorldTransform(ctx) {
    const s = this.deviceScale;
    ctx.setTransform(s, 0, 0, s, this._toDeviceX(0), this._toDeviceY(0));
  }

  _drawGrid(ctx, W, H) {
    const cam = this.camera;
    const major = niceUp(90 / cam.scale);
    const mant = Math.round(major / Math.pow(10, Math.floor(Math.log10(major) + 1e-9)));
    const minor = mant === 2 ? major / 4 : major / 5;
    const r = this.viewRect(0);
    const x0 = r[0], y0 = r[1], x1 = r[2], y1 = r[3];

    ctx.lineWidth = 1;
    for (let pass = 0; pass < 2; pass++) {
      const step = pass === 0 ? minor : major;
      ctx.strokeStyle = pass === 0 ? this.colours.gridMinor : this.colours.gridMajor;
      ctx.beginPath();
      for (let gx = Math.ceil(x0 / step) * step; gx <= x1; gx += step) {
        const px = Math.round(this._toDeviceX(gx)) + 0.5;
        ctx.moveTo(px, 0);
        ctx.lineTo(px, H);
      }
      for (let gy = Math.ceil(y0 / step) * step; gy <= y1; gy += step) {
        const py = Math.round(this._toDeviceY(gy)) + 0.5;
        ctx.moveTo(0, py);
        ctx.lineTo(W, py);
      }
      ctx.stroke();
    }
  }

  _drawStart(ctx) {
    const px = 1 / this.camera.scale; // one CSS pixel in metres
    const half = Math.max(this.geometry.track * 0.9, 10 * px);
    ctx.setLineDash(NO_DASH);
    ctx.lineWidth = 2 * px;
    ctx.strokeStyle = this.colours.text;
    ctx.globalAlpha = 0.6;
    ctx.beginPath();
    ctx.moveTo(0, -half);
    ctx.lineTo(0, half);
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  _drawTrail(ctx, v, car, colour) {
    const t = this.trails[v];
    if (t.length < 2) return;
    const path = this.trailPaths[v];
    path.sync(t, this.deviceScale);
    ctx.setLineDash(NO_DASH);
    ctx.lineWidth = 3 / this.camera.scale;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    ctx.strokeStyle = colour;
    ctx.beginPath();
    path.trace(ctx, t);
    // Join the newest point to the car, so the path ends under it.
    if (this.finite(car)) ctx.lineTo(car.x, car.y);
    ctx.stroke();
  }

  /** The view's rectangle in world metres, grown by `margin` m: [xmin, ymin, xmax, ymax] (reused). */
  viewRect(margin) {
    const cam = this.camera;
    const halfW = this.cssW / 2 / cam.scale + margin, halfH = this.cssH / 2 / cam.scale + margin;
    const r = this._rect;
    r[0] = cam.cx - halfW;
    r[1] = cam.cy - halfH;
    r[2] = cam.cx + halfW;
    r[3] = cam.cy + halfH;
    return r;
  }

  _drawTurnCentre(ctx, c) {
    if (!(Math.abs(c.r) > 1e-4) || !(c.speed > 0.3)) return;
    // Point of the body at rest: body coordinates (−v/r, u/r) (MODEL.md (20) with u_i = v_i = 0).
    const bx = -c.v / c.r, by = c.u / c.r;
    if (Math.hypot(bx, by) > 400) return;
    const cs = Math.cos(c.psi), sn = Math.sin(c.psi);
    const wx = c.x + bx * cs - by * sn, wy = c.y + bx * sn + by * cs;
    const px = 1 / this.camera.scale;
    ctx.strokeStyle = this.colours.centre;
    ctx.lineWidth = 1.25 * px;
    ctx.setLineDash(NO_DASH);
    ctx.globalAlpha = 0.8;
    ctx.beginPath();
    // Dashed only where it is in view (the centre can be hundreds of metres away).
    const clip = this._clip;
    if (clipSegment(clip, c.x, c.y, wx, wy, this.viewRect(4 * px))) dashSegment(ctx, c.x, c.y, wx, wy, 3 * px, 5 * px, clip[0], clip[1]);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = this.colours.centre;
    ctx.beginPath();
    ctx.arc(wx, wy, 4 * px, 0, TAU);
    ctx.fill();
  }

  rearColour(kl) {
    if (kl < -1e-9) return this.colours.neg;
    if (kl > 1e-9) return this.colours.pos;
    return this.colours.neutral;
  }

  /**
   * Car `c` at (x, y) heading psi, in the current world transform; `px` is one CSS pixel in
   * metres (for line widths); `full` also draws the heading line and the velocity arrow (not in
   * the close-up); `body` is its fill colour.
   */
  _drawCar(ctx, c, x, y, psi, px, full, body) {
    const g = this.geometry;
    const a = g.a, b = g.b, halfT = g.track / 2, R = g.wheelRadius;
    const front = a + FRONT_OVERHANG_M, rear = -(b + REAR_OVERHANG_M);
    const halfW = halfT + BODY_MARGIN_M;

    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(psi);
    ctx.setLineDash(NO_DASH);

    if (full) {
      // Heading line ahead of the car (compare with the velocity arrow: the angle is the sideslip;
      // not in the close-up, which has no velocity arrow and where it ran through the front label).
      ctx.strokeStyle = this.colours.text;
      ctx.globalAlpha = 0.35;
      ctx.lineWidth = 1 * px;
      ctx.beginPath();
      dashSegment(ctx, front, 0, front + Math.max(4, 60 * px), 0, 6 * px, 5 * px);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }

    // Body.
    ctx.fillStyle = body;
    ctx.globalAlpha = 0.92;
    roundRect(ctx, rear, -halfW, front - rear, 2 * halfW, 0.35);
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.strokeStyle = '#0f141c';
    ctx.lineWidth = 1.2 * px;
    ctx.stroke();
    // Windscreen and rear window, so the front is obvious.
    ctx.fillStyle = '#3b4b63';
    ctx.beginPath();
    ctx.moveTo(a - 0.05, -halfW + 0.16);
    ctx.lineTo(a + 0.35, -halfW + 0.26);
    ctx.lineTo(a + 0.35, halfW - 0.26);
    ctx.lineTo(a - 0.05, halfW - 0.16);
    ctx.closePath();
    ctx.fill();
    ctx.beginPath();
    ctx.moveTo(-b - 0.25, -halfW + 0.2);
    ctx.lineTo(-b - 0.5, -halfW + 0.28);
    ctx.lineTo(-b - 0.5, halfW - 0.28);
    ctx.lineTo(-b - 0.25, halfW - 0.2);
    ctx.closePath();
    ctx.fill();

    // Wheels at (a, ±d/2) and (−b, ±d/2), steered by δf and δr = Kl·δf, with a guide line along
    // each wheel's heading so that small angles stay visible.
    const rearCol = this.rearColour(c.kl);
    this._wheel(ctx, a, halfT, c.deltaF, R, this.colours.front, px);
    this._wheel(ctx, a, -halfT, c.deltaF, R, this.colours.front, px);
    this._wheel(ctx, -b, halfT, c.deltaR, R, rearCol, px);
    this._wheel(ctx, -b, -halfT, c.deltaR, R, rearCol, px);

    // Mass centre O.
    ctx.fillStyle = '#0f141c';
    ctx.beginPath();
    ctx.arc(0, 0, Math.max(0.12, 3 * px), 0, TAU);
    ctx.fill();

    if (full && c.speed > 0.05 && Number.isFinite(c.u) && Number.isFinite(c.v)) {
      // Velocity of O, in body axes (u, v): 0.15 s of travel, at least 24 px.
      const len = Math.max(c.speed * 0.15, 24 * px);
      const ux = c.u / c.speed, uy = c.v / c.speed;
      const ex = ux * len, ey = uy * len;
      ctx.strokeStyle = this.colours.vel;
      ctx.fillStyle = this.colours.vel;
      ctx.lineWidth = 2.2 * px;
      ctx.beginPath();
      ctx.moveTo(0, 0);
      ctx.lineTo(ex, ey);
      ctx.stroke();
      const head = 8 * px;
      ctx.beginPath();
      ctx.moveTo(ex + ux * head, ey + uy * head);
      ctx.lineTo(ex - uy * head * 0.6, ey + ux * head * 0.6);
      ctx.lineTo(ex + uy * head * 0.6, ey - ux * head * 0.6);
      ctx.closePath();
      ctx.fill();
    }
    ctx.restore();
  }

  _wheel(ctx, x, y, delta, R, colour, px) {
    const d = Number.isFinite(delta) ? delta : 0;
    // The wheel's frame, undone at the end (cheaper than save/restore: _drawCar sets every style it
    // uses after a wheel, and restores its own state once at the end).
    ctx.translate(x, y);
    ctx.rotate(d);
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.75;
    ctx.lineWidth = 1.2 * px;
    ctx.beginPath();
    const guide = Math.max(GUIDE_M, GUIDE_PX * px);
    ctx.moveTo(-guide, 0);
    ctx.lineTo(guide, 0);
    ctx.stroke();
    ctx.globalAlpha = 1;
    ctx.fillStyle = colour;
    roundRect(ctx, -R, -WHEEL_WIDTH_M / 2, 2 * R, WHEEL_WIDTH_M, 0.05);
    ctx.fill();
    ctx.strokeStyle = '#0f141c';
    ctx.lineWidth = 1 * px;
    ctx.stroke();
    ctx.rotate(-d);
    ctx.translate(-x, -y);
  }

  /** A ring around car `c` when it is drawn small, and an arrow at the edge when it is off screen. */
  _drawCarFinder(ctx, c, v) {
    const cam = this.camera, dpr = this.dpr;
    const lengthPx = (this.geometry.a + this.geometry.b + 1.75) * cam.scale;
    const sx = this.cssW / 2 + (c.x - cam.cx) * cam.scale;
    const sy = this.cssH / 2 + (c.y - cam.cy) * cam.scale;
    const inside = sx >= 0 && sy >= 0 && sx <= this.cssW && sy <= this.cssH;
    ctx.strokeStyle = this.compare ? this.vehicleColours[v] : this.colours.text;
    ctx.lineWidth = 1.5 * dpr;
    if (inside && lengthPx < 28) {
      ctx.globalAlpha = 0.7;
      ctx.beginPath();
      ctx.arc(sx * dpr, sy * dpr, 16 * dpr, 0, TAU);
      ctx.stroke();
      ctx.globalAlpha = 1;
    } else if (!inside) {
      const ex = Math.min(Math.max(sx, 18), this.cssW - 18);
      const ey = Math.min(Math.max(sy, 18), this.cssH - 18);
      const ang = Math.atan2(sy - ey, sx - ex);
      ctx.save();
      ctx.translate(ex * dpr, ey * dpr);
      ctx.rotate(ang);
      ctx.fillStyle = this.compare ? this.vehicleColours[v] : this.colours.front;
      ctx.beginPath();
      ctx.moveTo(12 * dpr, 0);
      ctx.lineTo(-6 * dpr, -7 * dpr);
      ctx.lineTo(-6 * dpr, 7 * dpr);
      ctx.closePath();
      ctx.fill();
      ctx.restore();
    }
  }

  /** CSS px: the axes indicator's plate, as wide as its labels in the view's fonts (measured once). */
  _hudPlateWidth(ctx, ox, L) {
    if (this._hudW === 0) {
      const font = ctx.font;
      ctx.font = this.font;
      const x = ox + L + 6 + ctx.measureText('X').width;
      ctx.font = this.fontSmall;
      const label = ox + 14 + ctx.measureText('ground frame').width;
      ctx.font = font;
      this._hudW = Math.ceil(Math.max(x, label)) + 8 - (ox - 10);
    }
    return this._hudW;
  }

  /** Axes indicator (top left) and scale bar (bottom left), in screen space. */
  _drawHud(ctx) {
    const dpr = this.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.font = this.font;
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = this.colours.textDim;
    // X to the right, Y downwards (to the right of the initial heading), on a plate like the scale
    // bar's, so that a path passing under them does not run through the letters.
    const ox = 18, oy = 18, L = 30;
    ctx.fillStyle = HUD_PLATE;
    ctx.fillRect(ox - 10, oy - 10, this._hudPlateWidth(ctx, ox, L), L + 30);
    ctx.fillStyle = this.colours.textDim;
    arrow(ctx, ox, oy, ox + L, oy);
    arrow(ctx, ox, oy, ox, oy + L);
    ctx.fillText('X', ox + L + 6, oy);
    ctx.fillText('Y', ox - 4, oy + L + 10);
    ctx.fillStyle = this.colours.textDim;
    ctx.font = this.fontSmall;
    ctx.fillText('ground frame', ox + 14, oy + 16);

    if (!this.carIsFinite()) {
      ctx.font = this.font;
      ctx.fillStyle = this.colours.text;
      ctx.textAlign = 'center';
      ctx.fillText('No position to draw: the state is not finite. Press Reset.', this.cssW / 2, this.cssH / 2);
      ctx.textAlign = 'start';
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      return;
    }

    this._drawScaleBar(ctx);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }

  /**
   * The scale bar (bottom left, screen space): one major grid square, a 1-2-5 length of 90–225 px,
   * under its label ("5 m = 1 grid square"). Its plate is at most SCALE_PLATE_MAX_W px wide, so it
   * stays left of the close-up (shown from 420 px of view up, insetW + 10 px from the right edge);
   * where it would reach the hint (a narrow view) it sits on the hint's line, above it.
   */
  _drawScaleBar(ctx) {
    const metres = niceUp(90 / this.camera.scale);
    const len = metres * this.camera.scale;
    ctx.font = this.font;
    if (metres !== this._barMetres) {
      this._barMetres = metres;
      this._barLabel = (metres >= 1000 ? metres / 1000 + ' km' : metres >= 1 ? metres + ' m' : Math.round(metres * 100) + ' cm') +
        ' = 1 grid square';
      this._barLabelW = Math.ceil(ctx.measureText(this._barLabel).width);
    }
    const plateW = Math.max(len, this._barLabelW) + 16;
    const plateBottom = this._scaleBarBottom(EDGE + plateW);
    const bx = EDGE + 8, by = plateBottom - 8;
    ctx.fillStyle = HUD_PLATE;
    ctx.fillRect(EDGE, plateBottom - SCALE_PLATE_H, plateW, SCALE_PLATE_H);
    ctx.strokeStyle = this.colours.text;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(bx, by - 5);
    ctx.lineTo(bx, by);
    ctx.lineTo(bx + len, by);
    ctx.lineTo(bx + len, by - 5);
    ctx.stroke();
    ctx.fillStyle = this.colours.text;
    ctx.textBaseline = 'alphabetic';
    ctx.fillText(this._barLabel, bx, by - 9);
    ctx.textBaseline = 'middle';
  }

  /** CSS px from the top where the scale bar's plate ends, for a plate reaching `right` px. */
  _scaleBarBottom(right) {
    const bottom = this.cssH - EDGE;
    return this.hint && right + 6 > this.hint.left ? Math.min(bottom, this._hintLine) : bottom;
  }

  /** The close-up (bottom right; see _paintInset), from its layer, repainted when it changed. */
  _drawInset(ctx) {
    if (!this.insetShown) return;
    const dpr = this.dpr;
    const W = this.insetW, IH = this.insetH;
    const x0 = this.cssW - W - 10, y0 = this._hintLine - IH;
    // The layer covers the box and a pixel around it, at whole device pixels: copied 1:1.
    const ox = Math.floor((x0 - 1) * dpr), oy = Math.floor((y0 - 1) * dpr);
    const lw = Math.ceil((x0 + W + 2) * dpr) - ox, lh = Math.ceil((y0 + IH + 2) * dpr) - oy;
    if (!this._inset) {
      const canvas = typeof document === 'object' ? document.createElement('canvas') : new OffscreenCanvas(1, 1);
      this._inset = { canvas, ctx: canvas.getContext('2d') };
    }
    const layer = this._inset;
    if (this._insetChanged(x0, y0, W, IH, dpr) || layer.canvas.width !== lw || layer.canvas.height !== lh) {
      if (layer.canvas.width !== lw || layer.canvas.height !== lh) {
        layer.canvas.width = lw;
        layer.canvas.height = lh;
      }
      const lc = layer.ctx;
      lc.setTransform(1, 0, 0, 1, 0, 0);
      lc.clearRect(0, 0, lw, lh);
      // The view's own line style when the close-up is drawn (set by the paths drawn before it).
      lc.lineJoin = 'round';
      lc.lineCap = 'round';
      this._paintInset(lc, x0, y0, W, IH, -ox, -oy);
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(layer.canvas, ox, oy);
  }

  /** Whether the close-up shows something else than in the layer (and records what it shows now). */
  _insetChanged(x0, y0, W, IH, dpr) {
    // Every key is stored (no short-circuit), so the next call compares with what is shown now.
    let changed = this._insetGeometry !== this.geometry || this._insetCompare !== this.compare ? 1 : 0;
    this._insetGeometry = this.geometry;
    this._insetCompare = this.compare;
    let mask = 0;
    for (let v = 0; v < this.nveh; v++) if (this.isShown(v)) mask |= 1 << v;
    changed |= this._key(0, x0) | this._key(1, y0) | this._key(2, W) | this._key(3, IH) | this._key(4, dpr) |
      this._key(5, this.nveh) | this._key(6, mask);
    for (let v = 0; v < MAX_CARS; v++) {
      const c = this.cars[v];
      const on = (mask >> v) & 1;
      const j = 8 + 4 * v;
      changed |= this._key(j, on) | this._key(j + 1, on ? c.deltaF : 0) | this._key(j + 2, on ? c.deltaR : 0) |
        this._key(j + 3, on ? c.kl : 0);
    }
    return changed !== 0;
  }

  /** Stores `value` at `_insetKey[j]`; 1 if it differs from the one stored (NaN: as a value of its own). */
  _key(j, value) {
    const x = Number.isNaN(value) ? -1e300 : value;
    if (this._insetKey[j] === x) return 0;
    this._insetKey[j] = x;
    return 1;
  }

  /**
   * Close-up of the car, heading up the box, its right to the right (bottom right); in compare
   * mode the visible cars side by side, each labelled with its rear angle in its colour.
   * Drawn at CSS (x0, y0) with the device origin shifted by (dx, dy) (the layer's place).
   */
  _paintInset(ctx, x0, y0, W, IH, dx, dy) {
    const dpr = this.dpr;
    const g = this.geometry;
    const n = this.insetCars;
    const colW = n <= 1 ? INSET_W : INSET_COL_W;
    // px per m: the cars and their wheels' guide lines fit between the labels, and across a column.
    let s = Math.min((IH - INSET_TEXT_H) / this._bodyLengthM, this._insetScaleByWidth());
    const carsH = this._insetCarsH(s);
    if (carsH > IH - INSET_TEXT_H) s *= (IH - INSET_TEXT_H) / carsH;
    ctx.setTransform(dpr, 0, 0, dpr, dx, dy);
    ctx.fillStyle = 'rgba(15, 20, 28, 0.82)';
    ctx.strokeStyle = this.colours.line;
    ctx.lineWidth = 1;
    roundRect(ctx, x0 + 0.5, y0 + 0.5, W, IH, 8);
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = this.colours.textDim;
    ctx.font = this.fontSmall;
    ctx.textBaseline = 'top';
    ctx.fillText(n <= 1 ? 'close-up (car points up)' : 'close-up (cars point up)', x0 + 8, y0 + 6);

    // Front label, cars (heading up: psi = −90° on screen), rear labels, top to bottom; the labels
    // clear of the wheels' guide lines.
    const labelY = y0 + 20 + 12; // the front label's baseline
    const carTop = labelY + 4 + guideReach(s, FRONT_OVERHANG_M);
    const cyp = carTop + (g.a + FRONT_OVERHANG_M) * s;
    const rearY = cyp + (g.b + REAR_OVERHANG_M) * s + guideReach(s, REAR_OVERHANG_M) + 14;
    let k = 0;
    for (let v = 0; v < this.nveh; v++) {
      if (!this.isShown(v)) continue;
      const c = this.cars[v];
      const cxp = n <= 1 ? x0 + W / 2 : x0 + 8 + colW * (k + 0.5);
      ctx.save();
      ctx.beginPath();
      ctx.rect(x0 + 1, y0 + 20, W - 2, IH - 22);
      ctx.clip();
      ctx.setTransform(s * dpr, 0, 0, s * dpr, cxp * dpr + dx, cyp * dpr + dy);
      this._drawCar(ctx, c, 0, 0, -Math.PI / 2, 1 / s, false, this.bodyColour(v));
      ctx.restore();
      ctx.setTransform(dpr, 0, 0, dpr, dx, dy);
      ctx.font = this.fontSmall;
      ctx.textBaseline = 'alphabetic';
      ctx.textAlign = 'center';
      if (n <= 1) {
        ctx.fillStyle = this.colours.front;
        ctx.fillText('front δf ' + degText(c.deltaF), cxp, labelY);
        ctx.fillStyle = this.rearColour(c.kl);
        ctx.fillText('rear δr ' + degText(c.deltaR), cxp, rearY);
      } else {
        ctx.fillStyle = this.vehicleColours[v];
        ctx.fillText('δr ' + degText(c.deltaR), cxp, rearY);
      }
      k++;
    }
    if (n > 1) {
      // One front angle for all: they share the steering.
      const c = this.cars[0];
      ctx.fillStyle = this.colours.front;
      ctx.textAlign = 'center';
      ctx.fillText('front δf ' + degText(c.deltaF) + ' (all cars)', x0 + W / 2, labelY);
    }
    ctx.textAlign = 'start';
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }
}

function degText(rad) {
  if (!Number.isFinite(rad)) return '—';
  const d = (rad * 180) / Math.PI;
  const s = Math.abs(d).toFixed(1);
  return (d < 0 && Number(s) !== 0 ? '−' : Number(s) !== 0 ? '+' : '') + s + '°';
}

function arrow(ctx, x0, y0, x1, y1) {
  const ang = Math.atan2(y1 - y0, x1 - x0);
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1 + 2 * Math.cos(ang), y1 + 2 * Math.sin(ang));
  ctx.lineTo(x1 - 6 * Math.cos(ang - 0.5), y1 - 6 * Math.sin(ang - 0.5));
  ctx.lineTo(x1 - 6 * Math.cos(ang + 0.5), y1 - 6 * Math.sin(ang + 0.5));
  ctx.closePath();
  ctx.fill();
}

function roundRect(ctx, x, y, w, h, r) {
  const rr = Math.min(r, w / 2, h / 2);
  ctx.beginPath();
  ctx.moveTo(x + rr, y);
  ctx.lineTo(x + w - rr, y);
  ctx.arcTo(x + w, y, x + w, y + rr, rr);
  ctx.lineTo(x + w, y + h - rr);
  ctx.arcTo(x + w, y + h, x + w - rr, y + h, rr);
  ctx.lineTo(x + rr, y + h);
  ctx.arcTo(x, y + h, x, y + h - rr, rr);
  ctx.lineTo(x, y + rr);
  ctx.arcTo(x, y, x + rr, y, rr);
  ctx.closePath();
}
