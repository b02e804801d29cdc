// The page's side of the top view. Where the browser can (HTMLCanvasElement.transferControlToOffscreen
// and module workers), the canvas is handed to a worker (top-view-worker.js) that owns the TopView,
// its camera and a copy of the paths: each frame the page posts one buffer with the cars' state, the
// predicted paths and the points the paths gained (top-view-frame.js), so the drawing and its
// rasterisation leave the page's main thread. Elsewhere, or if the worker fails (the canvas is then
// replaced by a fresh one), the TopView draws on the page as before. Either way this class measures
// the canvas, forwards its gestures to the camera and mirrors the camera's state on the element:
// data-camera (follow | fit | free), data-camera-moving, data-prediction-paths.

import { TopView, viewStyle } from './top-view.js';
import { attachGestures, inFrame } from './camera.js';
import { CAR_FIELDS, MAX_CARS, frameLength, packFrame, newTrailMarks, readCars } from './top-view-frame.js';
import {
  PostBuffer, canDrawInWorker, endWorker, measureCanvas, observeSize, replaceCanvas, Snapshots, startCanvasWorker,
} from './offscreen.js';

/** The camera's stand-in on the page while the real one lives in the worker. */
class RemoteCamera {
  constructor(host) {
    this.host = host;
    this.mode = 'follow'; // as the worker last said, or as just asked
    this.onModeChange = null;
  }

  setMode(mode) {
    this._post({ op: 'mode', mode });
    this.shown(mode);
  }

  zoomBy(factor, x, y) {
    this._post({ op: 'zoom', factor, x, y });
  }

  panBy(dx, dy) {
    this._post({ op: 'pan', dx, dy });
  }

  /** The worker's (or the page's) mode: tells the page's buttons when it changed. */
  shown(mode) {
    if (mode === this.mode) return;
    this.mode = mode;
    if (this.onModeChange) this.onModeChange(mode);
  }

  _post(m) {
    m.type = 'camera';
    this.host._worker.postMessage(m);
    this.host._dirty = true;
  }
}

export class TopViewHost {
  /**
   * @param canvas the <canvas>; @param trails a Trail per vehicle slot (trail.js), filled by the page
   * @param geometry {a, b, track, wheelRadius} in metres; @param vehicleColours the slots' colours
   * @param overlays {legend, hint}: the HTML legend over the canvas (the close-up keeps below it)
   *   and the hint over its bottom right corner (the close-up and the scale bar keep above it)
   * @param options.useWorker draw in a worker (default: where the browser can)
   */
  constructor(canvas, trails, geometry, vehicleColours, overlays, { useWorker = canDrawInWorker() } = {}) {
    this.canvas = canvas;
    this.trails = trails;
    this.geometry = geometry;
    this.vehicleColours = vehicleColours;
    this.overlays = overlays;
    this.style = viewStyle();
    this.colours = this.style.colours;
    this._overlay = null; // the predicted paths (prediction.js): drawn by the TopView, wherever it is
    this.compare = false;
    this.n = 1;
    this.shownCars = [true, true, true, true];
    this.size = measureCanvas(canvas, null);
    this.overlaysAt = { legendBottom: 0, legendLeft: Infinity, hint: null }; // see TopView.setOverlays
    this._local = null; // the TopView when it draws on the page
    this._worker = null;
    this._dirty = true;
    this._moving = false; // the worker's camera was still easing at its last frame
    this._cars = new Float64Array(MAX_CARS * CAR_FIELDS.length);
    this._marks = newTrailMarks();
    this._out = new PostBuffer(2048);
    this._snapshots = new Snapshots();
    this._shownState = { camera: '', moving: '', paths: '' };
    // Settles once the worker has started (or the page draws the view itself): tests wait for it
    // before leaving the page, which would abort the worker's module requests still in flight.
    this.ready = new Promise((resolve) => (this._ready = resolve));
    this._resize = new ResizeObserver((entries) => this._onResize(entries[entries.length - 1]));
    observeSize(this._resize, this.canvas);
    // The legend's width changes with its text (the rear wheels' phase, the cars' Kl): measured again then.
    this._legendSize = new ResizeObserver(() => this._measureOverlays());
    if (overlays && overlays.legend) this._legendSize.observe(overlays.legend);
    this._measureOverlays();
    if (useWorker) this._startWorker();
    if (!this._worker) this._startLocal();
  }

  /** Whether the view is drawn in the worker. */
  get inWorker() {
    return this._worker !== null;
  }

  get dirty() {
    return this._local ? this._local.dirty : this._dirty;
  }

  set dirty(v) {
    if (this._local) this._local.dirty = v;
    else this._dirty = v;
  }

  get overlay() {
    return this._overlay;
  }

  set overlay(o) {
    this._overlay = o;
    if (this._local) this._local.overlay = o;
    this._dirty = true;
  }

  /** Device pixels per CSS pixel of the canvas. */
  get dpr() {
    return this.size.dpr;
  }

  _startLocal() {
    const view = new TopView(this.canvas, this.trails, this.geometry, this.vehicleColours, this.style);
    const s = this.size;
    view.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
    view.setOverlays(this.overlaysAt);
    view.configure(this.compare, this.n, this.shownCars);
    view.overlay = this.overlay;
    readCars(this._cars, 0, view.cars); // as last sent to the worker (after its failure: the page may be paused)
    if (this.camera) {
      view.camera.onModeChange = this.camera.onModeChange;
      view.camera.setMode(this.camera.mode);
    }
    this._local = view;
    this.camera = view.camera;
    attachGestures(this.canvas, this.camera, this._gestureOptions());
    this._ready();
  }

  _startWorker() {
    this._worker = startCanvasWorker(new URL('./top-view-worker.js', import.meta.url), 'fourws-top-view', [this.canvas],
      ([canvas]) => ({
        canvas, trailCapacity: this.trails[0].capacity, geometry: this.geometry,
        vehicleColours: this.vehicleColours, style: this.style, size: this.size, overlays: this.overlaysAt,
      }),
      {
        what: 'top view', snapshots: this._snapshots, onReady: () => this._ready(),
        onMessage: (m) => this._onMessage(m), onFail: (why) => this._fallBack(why),
      });
    if (!this._worker) return;
    this.camera = new RemoteCamera(this);
    attachGestures(this.canvas, this.camera, this._gestureOptions());
  }

  /** In a frame, the wheel and a vertical swipe scroll the page around it (camera.js). */
  _gestureOptions() {
    return { cooperative: inFrame(), hint: this.canvas.parentElement.querySelector('.view-hint') };
  }

  /** The worker's 'status': the camera's state and the paths drawn, when they changed. */
  _onMessage(m) {
    this._moving = m.moving;
    this.camera.shown(m.camera);
    this._show(m.camera, m.moving, m.paths);
  }

  /** The worker failed: a fresh canvas in place of the transferred one, drawn on the page from now on. */
  _fallBack(why) {
    const w = this._worker;
    if (!w) return;
    endWorker(w, 'top view', why);
    this._worker = null;
    this.canvas = replaceCanvas(this.canvas, this._resize);
    this._shownState.camera = this._shownState.moving = this._shownState.paths = '';
    this._startLocal();
    this._local.draw();
    this._snapshots.redirect(() => this.snapshot());
  }

  /** Mirrors the camera's state and the paths drawn on the element (only what changed). */
  _show(camera, moving, paths) {
    const d = this.canvas.dataset, s = this._shownState;
    const mv = moving ? 'true' : 'false', ps = String(paths);
    if (s.camera !== camera) d.camera = s.camera = camera;
    if (s.moving !== mv) d.cameraMoving = s.moving = mv;
    if (s.paths !== ps) d.predictionPaths = s.paths = ps;
    if (this.overlay) this.overlay.drawn = paths;
  }

  _onResize(entry) {
    this.size = measureCanvas(this.canvas, entry);
    this._measureOverlays();
    const s = this.size;
    if (this._local) {
      this._local.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      this._local.draw(); // at once: a resize never shows a stretched or blank frame
      this._showLocal();
    } else {
      this._worker.postMessage({ type: 'resize', size: s });
    }
  }

  /** Where the HTML over the canvas is, in the canvas's CSS px (on a resize and a new legend: rare). */
  _measureOverlays() {
    const { legend: l, hint: h } = this.overlays || {};
    // Both are placed in the canvas's wrapper, whose corner is the canvas's: offsets are canvas px.
    const shown = l && l.offsetParent;
    const legendBottom = shown ? l.offsetTop + l.offsetHeight : 0, legendLeft = shown ? l.offsetLeft : Infinity;
    const hint = h && h.offsetParent ? { left: h.offsetLeft, top: h.offsetTop } : null;
    const old = this.overlaysAt;
    const sameHint = hint === old.hint || (hint && old.hint && hint.left === old.hint.left && hint.top === old.hint.top);
    if (legendBottom === old.legendBottom && legendLeft === old.legendLeft && sameHint) return;
    const o = (this.overlaysAt = { legendBottom, legendLeft, hint });
    if (this._local) {
      this._local.setOverlays(o);
    } else if (this._worker) {
      this._worker.postMessage({ type: 'overlays', overlays: o });
      this._dirty = true;
    }
  }

  /** Single car, or compare mode with `n` cars shown where `shown[v]` (rare path). */
  configure(compare, n, shown) {
    this.compare = compare;
    this.n = n;
    for (let v = 0; v < MAX_CARS; v++) this.shownCars[v] = !!shown[v];
    if (this._local) this._local.configure(compare, n, shown);
    else this._worker.postMessage({ type: 'configure', compare, n, shown: this.shownCars });
    this._dirty = true;
    this._measureOverlays();
  }

  setGeometry(geometry) {
    this.geometry = geometry;
    if (this._local) this._local.setGeometry(geometry);
    else this._worker.postMessage({ type: 'geometry', geometry });
    this._dirty = true;
  }

  /** Copies the cars' state from the latest sample (once per frame). */
  update(bridge) {
    if (this._local) {
      this._local.update(bridge);
      return;
    }
    const ch = bridge.ch, cars = this._cars, nf = CAR_FIELDS.length;
    const n = Math.min(bridge.nveh, MAX_CARS);
    for (let v = 0; v < n; v++) {
      for (let f = 0; f < nf; f++) cars[v * nf + f] = bridge.latest(ch[CAR_FIELDS[f]], v);
    }
    this._dirty = true;
  }

  /** Draws the view, or sends the worker what it needs to, if anything changed (once per frame). */
  draw() {
    if (this._local) {
      this._local.draw();
      this._showLocal();
      return;
    }
    if (!this._dirty && !this._moving) return;
    const paths = this.overlay ? this.overlay.shownPaths() : null;
    const points = paths ? this.overlay.points : 0;
    const len = frameLength(paths, points, this.trails, this._marks);
    const buf = this._out.take(len);
    packFrame(buf, this._dirty, this._cars, paths, points, this.trails, this._marks);
    this._dirty = false;
    this._worker.postMessage({ type: 'frame', buf }); // a copy: see PostBuffer
  }

  _showLocal() {
    const v = this._local;
    this._show(v.camera.mode, v.cameraMoving, v.overlayDrawn);
  }

  /** The view as drawn now, with everything up to this moment: a Promise of an ImageBitmap (PNG export, tests). */
  snapshot() {
    if (this._local) {
      this._local.dirty = true;
      this._local.draw();
      this._showLocal();
      return createImageBitmap(this.canvas);
    }
    this._dirty = true;
    this.draw();
    const [id, promise] = this._snapshots.ask();
    this._worker.postMessage({ type: 'snapshot', id });
    return promise;
  }
}
