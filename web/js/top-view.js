// The to-scale top view: ground grid with a scale bar, the path driven, the car with its four wheels
// at their real steer angles, its velocity and turn centre, and a close-up of the car.
//
// Ground frame (MODEL.md §1): X along the initial heading, Y to its right, yaw ψ clockwise seen from
// above. The screen mapping is screen-x = X, screen-y = Y (downwards), a right-handed top view:
// the car starts heading to the right of the screen and a right turn (r > 0) curves downwards,
// i.e. clockwise on screen — as seen from above. Canvas rotations are clockwise for a positive
// angle, so the body is simply rotated by ψ and a wheel by its steer angle δ.

import { Camera } from './camera.js';

const TAU = Math.PI * 2;
const NO_DASH = [];
// Dash patterns in metres, rewritten in place for the current zoom (no allocation per frame).
const dashHeading = [0, 0];
const dashCentre = [0, 0];
function dash(pattern, onPx, offPx, px) {
  pattern[0] = onPx * px;
  pattern[1] = offPx * px;
  return pattern;
}
const FRONT_OVERHANG_M = 0.85; // body ahead of the front axle (drawing only)
const REAR_OVERHANG_M = 0.9; // body behind the rear axle (drawing only)
const BODY_MARGIN_M = 0.16; // body half-width beyond half the track
const WHEEL_WIDTH_M = 0.21;
const INSET_W = 150; // close-up box, CSS px
const INSET_H = 214;

function cssColour(style, name, fallback) {
  const v = style.getPropertyValue(name).trim();
  return v || fallback;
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
   * @param trail  a Trail
   * @param geometry {a, b, track, wheelRadius} in metres
   */
  constructor(canvas, trail, geometry) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.trail = trail;
    this.geometry = geometry;
    this.cssW = 1;
    this.cssH = 1;
    this.dpr = 1;
    this.dirty = true;
    this.camera = new Camera(this);

    // The car's current pose and motion, set by update().
    this.car = { x: 0, y: 0, psi: 0, u: 0, v: 0, r: 0, deltaF: 0, deltaR: 0, kl: 0, speed: 0 };

    const style = getComputedStyle(document.documentElement);
    this.colours = {
      ground: cssColour(style, '--ground', '#1a212c'),
      gridMinor: cssColour(style, '--grid-minor', '#232c39'),
      gridMajor: cssColour(style, '--grid-major', '#303c4d'),
      text: cssColour(style, '--text', '#e7edf5'),
      textDim: cssColour(style, '--text-dim', '#9aa8ba'),
      trail: cssColour(style, '--trail', '#ffb020'),
      front: cssColour(style, '--accent', '#ffd166'),
      neg: cssColour(style, '--neg', '#ff4f8b'),
      pos: cssColour(style, '--pos', '#2ec4f1'),
      neutral: cssColour(style, '--neutral', '#a7b3c2'),
      vel: cssColour(style, '--vel', '#7cf29c'),
      centre: cssColour(style, '--centre', '#c39bff'),
      panel: cssColour(style, '--panel', '#161e2a'),
      line: cssColour(style, '--line', '#2a3647'),
    };
    this.font = '12px ' + cssColour(style, '--font', 'system-ui, sans-serif');
    this.fontSmall = '11px ' + cssColour(style, '--font', 'system-ui, sans-serif');

    this._bounds = new Float64Array(4);
    this._resizeObserver = new ResizeObserver((entries) => this._onResize(entries));
    try {
      this._resizeObserver.observe(canvas, { box: 'device-pixel-content-box' });
    } catch {
      this._resizeObserver.observe(canvas);
    }
    this._measure(null);
  }

  setGeometry(geometry) {
    this.geometry = geometry;
    this.dirty = true;
  }

  _onResize(entries) {
    this._measure(entries[entries.length - 1]);
    this.dirty = true;
    this.draw(); // redraw at once so a resize never shows a stretched or blank frame
  }

  _measure(entry) {
    const rect = this.canvas.getBoundingClientRect();
    this.cssW = Math.max(1, rect.width);
    this.cssH = Math.max(1, rect.height);
    this.dpr = window.devicePixelRatio || 1;
    let w = Math.round(this.cssW * this.dpr);
    let h = Math.round(this.cssH * this.dpr);
    const box = entry && entry.devicePixelContentBoxSize && entry.devicePixelContentBoxSize[0];
    // The exact device-pixel size, when the browser reports one that agrees with CSS size × dpr
    // (emulated or zoomed screens may not).
    if (box && Math.abs(box.inlineSize - w) <= 2 && Math.abs(box.blockSize - h) <= 2) {
      w = box.inlineSize;
      h = box.blockSize;
    }
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
  }

  /** Copies the car state from the latest sample (called once per frame). */
  update(bridge) {
    const c = this.car, ch = bridge.ch;
    c.x = bridge.latest(ch.x);
    c.y = bridge.latest(ch.y);
    c.psi = bridge.latest(ch.psi);
    c.u = bridge.latest(ch.u);
    c.v = bridge.latest(ch.v);
    c.r = bridge.latest(ch.r);
    c.deltaF = bridge.latest(ch.deltaF);
    c.deltaR = bridge.latest(ch.deltaR);
    c.kl = bridge.latest(ch.kl);
    c.speed = bridge.latest(ch.speed);
    this.dirty = true;
  }

  /** CSS px of the canvas kept free of the path by "fit path" (overlays sit there). */
  get fitPadding() {
    const insetShown = this.cssW >= 420 && this.cssH >= 300;
    return { left: 24, right: insetShown ? INSET_W + 56 : 24, top: 40, bottom: 44 };
  }

  /** Pixels per metre along the world axes, in device pixels. */
  get deviceScale() {
    return this.camera.scale * this.dpr;
  }

  /** Draws the whole view if anything changed (at most once per frame). */
  draw() {
    const animating = this.camera.tick(this.car);
    const moving = animating ? 'true' : 'false';
    if (this.canvas.dataset.cameraMoving !== moving) this.canvas.dataset.cameraMoving = moving;
    if (this.canvas.dataset.camera !== this.camera.mode) this.canvas.dataset.camera = this.camera.mode;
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
    this._drawTrail(ctx);
    this._drawTurnCentre(ctx);
    this._drawCar(ctx, this.car.x, this.car.y, this.car.psi, 1 / this.camera.scale, true);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    this._drawCarFinder(ctx);
    this._drawHud(ctx);
    this._drawInset(ctx);
  }

  carIsFinite() {
    const c = this.car;
    return Number.isFinite(c.x) && Number.isFinite(c.y) && Number.isFinite(c.psi);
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
    const halfW = this.cssW / 2 / cam.scale, halfH = this.cssH / 2 / cam.scale;
    const x0 = cam.cx - halfW, x1 = cam.cx + halfW, y0 = cam.cy - halfH, y1 = cam.cy + halfH;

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

  _drawTrail(ctx) {
    const t = this.trail;
    if (t.length < 2) return;
    ctx.setLineDash(NO_DASH);
    ctx.lineWidth = 3 / this.camera.scale;
    ctx.lineJoin = 'round';
    ctx.lineCap = 'round';
    ctx.strokeStyle = this.colours.trail;
    ctx.beginPath();
    let i = t.index(0);
    ctx.moveTo(t.x[i], t.y[i]);
    for (let k = 1; k < t.length; k++) {
      i = t.index(k);
      ctx.lineTo(t.x[i], t.y[i]);
    }
    // Join the last stored point to the car, so the path ends under it.
    ctx.lineTo(this.car.x, this.car.y);
    ctx.stroke();
  }

  _drawTurnCentre(ctx) {
    const c = this.car;
    if (!(Math.abs(c.r) > 1e-4) || !(c.speed > 0.3)) return;
    // Point of the body at rest: body coordinates (−v/r, u/r) (MODEL.md (20) with u_i = v_i = 0).
    const bx = -c.v / c.r, by = c.u / c.r;
    if (Math.hypot(bx, by) > 400) return;
    const cs = Math.cos(c.psi), sn = Math.sin(c.psi);
    const wx = c.x + bx * cs - by * sn, wy = c.y + bx * sn + by * cs;
    const px = 1 / this.camera.scale;
    ctx.strokeStyle = this.colours.centre;
    ctx.lineWidth = 1.25 * px;
    ctx.setLineDash(dash(dashCentre, 3, 5, px));
    ctx.globalAlpha = 0.8;
    ctx.beginPath();
    ctx.moveTo(c.x, c.y);
    ctx.lineTo(wx, wy);
    ctx.stroke();
    ctx.setLineDash(NO_DASH);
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
   * The car at (x, y) heading psi, in the current world transform; `px` is one CSS pixel in
   * metres (for line widths); `full` also draws the velocity arrow.
   */
  _drawCar(ctx, x, y, psi, px, full) {
    const g = this.geometry, c = this.car;
    const a = g.a, b = g.b, halfT = g.track / 2, R = g.wheelRadius;
    const front = a + FRONT_OVERHANG_M, rear = -(b + REAR_OVERHANG_M);
    const halfW = halfT + BODY_MARGIN_M;

    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(psi);
    ctx.setLineDash(NO_DASH);

    // Heading line ahead of the car (compare with the velocity arrow: the angle is the sideslip).
    ctx.strokeStyle = this.colours.text;
    ctx.globalAlpha = 0.35;
    ctx.lineWidth = 1 * px;
    ctx.setLineDash(dash(dashHeading, 6, 5, px));
    ctx.beginPath();
    ctx.moveTo(front, 0);
    ctx.lineTo(front + Math.max(4, 60 * px), 0);
    ctx.stroke();
    ctx.setLineDash(NO_DASH);
    ctx.globalAlpha = 1;

    // Body.
    ctx.fillStyle = '#dfe7f1';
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
    ctx.save();
    ctx.translate(x, y);
    ctx.rotate(d);
    ctx.strokeStyle = colour;
    ctx.globalAlpha = 0.75;
    ctx.lineWidth = 1.2 * px;
    ctx.beginPath();
    const guide = Math.max(1.1, 26 * px);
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
    ctx.restore();
  }

  /** A ring around the car when it is drawn small, and an arrow at the edge when it is off screen. */
  _drawCarFinder(ctx) {
    const cam = this.camera, dpr = this.dpr;
    const lengthPx = (this.geometry.a + this.geometry.b + 1.75) * cam.scale;
    const sx = this.cssW / 2 + (this.car.x - cam.cx) * cam.scale;
    const sy = this.cssH / 2 + (this.car.y - cam.cy) * cam.scale;
    const inside = sx >= 0 && sy >= 0 && sx <= this.cssW && sy <= this.cssH;
    ctx.strokeStyle = this.colours.text;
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
      ctx.fillStyle = this.colours.front;
      ctx.beginPath();
      ctx.moveTo(12 * dpr, 0);
      ctx.lineTo(-6 * dpr, -7 * dpr);
      ctx.lineTo(-6 * dpr, 7 * dpr);
      ctx.closePath();
      ctx.fill();
      ctx.restore();
    }
  }

  /** Axes indicator (top left) and scale bar (bottom left), in screen space. */
  _drawHud(ctx) {
    const dpr = this.dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.font = this.font;
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 1.5;
    ctx.strokeStyle = this.colours.textDim;
    ctx.fillStyle = this.colours.textDim;
    // X to the right, Y downwards (to the right of the initial heading).
    const ox = 18, oy = 18, L = 30;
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

    // Scale bar: one major grid square (a 1-2-5 length of 90–225 px).
    const scale = this.camera.scale;
    const metres = niceUp(90 / scale);
    const len = metres * scale;
    const bx = 16, by = this.cssH - 20;
    ctx.fillStyle = 'rgba(15, 20, 28, 0.75)';
    ctx.fillRect(bx - 8, by - 22, len + 16 + 96, 34);
    ctx.strokeStyle = this.colours.text;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(bx, by - 5);
    ctx.lineTo(bx, by);
    ctx.lineTo(bx + len, by);
    ctx.lineTo(bx + len, by - 5);
    ctx.stroke();
    ctx.fillStyle = this.colours.text;
    ctx.font = this.font;
    ctx.textBaseline = 'alphabetic';
    const label = metres >= 1000 ? metres / 1000 + ' km' : metres >= 1 ? metres + ' m' : Math.round(metres * 100) + ' cm';
    ctx.fillText(label, bx, by - 9);
    ctx.fillStyle = this.colours.textDim;
    ctx.fillText('= 1 grid square', bx + len + 8, by + 2);
    ctx.textBaseline = 'middle';
    ctx.setTransform(1, 0, 0, 1, 0, 0);
  }

  /** Close-up of the car, heading up the box, its right to the right (bottom right). */
  _drawInset(ctx) {
    if (this.cssW < 420 || this.cssH < 300) return;
    const dpr = this.dpr;
    const g = this.geometry;
    const bodyLen = g.a + g.b + FRONT_OVERHANG_M + REAR_OVERHANG_M;
    const s = Math.min((INSET_H - 20 - 32 - 8) / bodyLen, (INSET_W - 40) / (g.track + 1.2)); // px per m
    const x0 = this.cssW - INSET_W - 10, y0 = this.cssH - INSET_H - 10;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = 'rgba(15, 20, 28, 0.82)';
    ctx.strokeStyle = this.colours.line;
    ctx.lineWidth = 1;
    roundRect(ctx, x0 + 0.5, y0 + 0.5, INSET_W, INSET_H, 8);
    ctx.fill();
    ctx.stroke();
    ctx.fillStyle = this.colours.textDim;
    ctx.font = this.fontSmall;
    ctx.textBaseline = 'top';
    ctx.fillText('close-up (car points up)', x0 + 8, y0 + 6);
    ctx.save();
    ctx.beginPath();
    ctx.rect(x0 + 1, y0 + 20, INSET_W - 2, INSET_H - 22);
    ctx.clip();

    // Title, δf label, car (heading up: psi = −90° on screen), δr label, top to bottom.
    const carTop = y0 + 20 + 16;
    const cxp = x0 + INSET_W / 2, cyp = carTop + (g.a + FRONT_OVERHANG_M) * s;
    ctx.setTransform(s * dpr, 0, 0, s * dpr, cxp * dpr, cyp * dpr);
    this._drawCar(ctx, 0, 0, -Math.PI / 2, 1 / s, false);
    ctx.restore();

    // Angle labels.
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const c = this.car;
    ctx.font = this.fontSmall;
    ctx.textBaseline = 'alphabetic';
    ctx.textAlign = 'center';
    ctx.fillStyle = this.colours.front;
    ctx.fillText('front δf ' + degText(c.deltaF), cxp, carTop - 4);
    ctx.fillStyle = this.rearColour(c.kl);
    ctx.fillText('rear δr ' + degText(c.deltaR), cxp, cyp + (g.b + REAR_OVERHANG_M) * s + 14);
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
