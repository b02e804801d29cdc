// What the top view's and the plots' hosts (top-view-host.js, plots-host.js) share: whether a canvas
// can be drawn in a worker here, a canvas's size, the page's CSS colours, and the snapshots a worker answers.

/** Whether this browser can hand a canvas to a worker (HTMLCanvasElement.transferControlToOffscreen). */
export function canDrawInWorker() {
  return typeof Worker === 'function' && typeof OffscreenCanvas === 'function' &&
    typeof HTMLCanvasElement.prototype.transferControlToOffscreen === 'function';
}

/** The canvas's size: CSS px, device pixel ratio and device pixels (from a ResizeObserver entry if any). */
export function measureCanvas(canvas, entry) {
  const rect = canvas.getBoundingClientRect();
  const cssW = Math.max(1, rect.width), cssH = Math.max(1, rect.height);
  const dpr = window.devicePixelRatio || 1;
  let w = Math.round(cssW * dpr), h = Math.round(cssH * dpr);
  const box = entry && entry.devicePixelContentBoxSize && entry.devicePixelContentBoxSize[0];
  // The exact device-pixel size, when the browser reports one that agrees with CSS size × dpr
  // (emulated or zoomed screens may not).
  if (box && Math.abs(box.inlineSize - w) <= 2 && Math.abs(box.blockSize - h) <= 2) {
    w = box.inlineSize;
    h = box.blockSize;
  }
  return { cssW, cssH, dpr, w, h };
}

/** A CSS custom property of computed `style` (main thread), or `fallback` where it is not set. */
export function cssVar(style, name, fallback) {
  return style.getPropertyValue(name).trim() || fallback;
}

/** Observes `canvas`'s size in device pixels where the browser can, else in CSS px. */
export function observeSize(observer, canvas) {
  try {
    observer.observe(canvas, { box: 'device-pixel-content-box' });
  } catch {
    observer.observe(canvas);
  }
}

/** Snapshots asked of a worker: a Promise per id, settled by its {type: 'snapshot', id, bitmap | error}. */
export class Snapshots {
  constructor() {
    this._pending = new Map();
    this._id = 0;
  }

  /** A new request (`what`: what it asks for, kept for redirect): [id, promise]. */
  ask(what) {
    const id = ++this._id;
    const promise = new Promise((resolve, reject) => this._pending.set(id, { resolve, reject, what }));
    return [id, promise];
  }

  /** Settles the request the worker's answer `m` is for. */
  answer(m) {
    const p = this._pending.get(m.id);
    this._pending.delete(m.id);
    if (!p) return;
    if (m.bitmap) p.resolve(m.bitmap);
    else p.reject(new Error(m.error));
  }

  /** The worker is gone: each open request is answered by `retry(what)` (a Promise) instead. */
  redirect(retry) {
    for (const [id, p] of this._pending) {
      this._pending.delete(id);
      retry(p.what).then(p.resolve, p.reject);
    }
  }
}

/** A fresh, untransferred copy of `canvas` in its place (after its worker failed), observed by `observer` instead. */
export function replaceCanvas(canvas, observer) {
  observer.unobserve(canvas);
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  observeSize(observer, fresh);
  return fresh;
}

/** Stops a worker that failed, saying so (`what` names it). */
export function endWorker(w, what, why) {
  console.warn('fourws: the ' + what + ' worker failed, drawing on the page:', why);
  w.terminate();
}

/**
 * A module worker for `url` that draws on `canvases` (transferred to it in `init`, a message
 * posted here with them), or null where that cannot be done (`what` names it in the warning).
 * The messages every drawing worker sends are answered here: 'ready' calls `onReady()`,
 * 'snapshot' settles its request in `snapshots`, 'error' (and a failure to load or to read a
 * message) calls `onFail(why)`; `onMessage(m)` gets the others.
 */
export function startCanvasWorker(url, name, canvases, init, { what, snapshots, onReady, onMessage, onFail }) {
  let w;
  let offscreen;
  try {
    w = new Worker(url, { type: 'module', name });
    offscreen = canvases.map((c) => c.transferControlToOffscreen());
  } catch (e) {
    console.warn('fourws: no ' + what + ' worker, drawing on the page:', e);
    if (w) w.terminate();
    return null;
  }
  w.onerror = (e) => onFail(e.message || 'it did not start');
  w.onmessageerror = () => onFail('a message could not be read');
  w.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'ready') onReady();
    else if (m.type === 'snapshot') snapshots.answer(m);
    else if (m.type === 'error') onFail(m.message);
    else onMessage(m);
  };
  w.postMessage({ ...init(offscreen), type: 'init' }, offscreen);
  return w;
}

/**
 * The Float64Arrays a host fills each frame and posts to its worker as a copy, never transferred.
 * A buffer transferred there and back arrived on the page as a message, a task on its thread, and
 * a new ArrayBuffer each frame for its garbage collector (twice the minor collections).
 * A copy is the whole buffer, whatever part of it is used (structured clone), and costs the page
 * ~4 µs a KB (measured: 64 numbers 5 µs a post, 2048 numbers 31 µs). So there is one buffer per
 * size from MIN_POST numbers up, doubling, and `take(n)` gives the smallest that n numbers fit (a
 * frame's usual few hundred: 2 KB), else (rarely: a trail sent whole again) a new array of exactly
 * n, used once. The workers read the counts in the buffer, never its length.
 */
const MIN_POST = 256;

export class PostBuffer {
  constructor(size) {
    this.bufs = [];
    for (let n = MIN_POST; n < size; n *= 2) this.bufs.push(new Float64Array(n));
    this.bufs.push(new Float64Array(size));
  }

  take(n) {
    const bufs = this.bufs;
    for (let i = 0; i < bufs.length; i++) if (n <= bufs[i].length) return bufs[i];
    return new Float64Array(n);
  }
}

/**
 * What a copy kept in a worker lacks of a list that grows at its end and is sometimes cleared (a
 * trail, the plots' samples): the list has been cleared `epoch` times, has had `total` items
 * appended since, and keeps the newest `count`; `mark` ({epoch, total}) is what the copy was last
 * sent. Whether the copy must clear and take all `count` again (the list was cleared since, or
 * more arrived than it keeps), and how many of the newest items to send.
 */
export function mustResend(mark, epoch, total, count) {
  const fresh = total - mark.total;
  return mark.epoch !== epoch || fresh > count || fresh < 0;
}

/** See mustResend: the number of newest items to send. */
export function unsentCount(mark, epoch, total, count) {
  return mustResend(mark, epoch, total, count) ? count : total - mark.total;
}

/** Sets a drawing's size (CSS px, device pixel ratio, backing store in device px) and its canvas's. */
export function applySize(target, cssW, cssH, dpr, w, h) {
  target.cssW = Math.max(1, cssW);
  target.cssH = Math.max(1, cssH);
  target.dpr = dpr > 0 ? dpr : 1;
  if (target.canvas.width !== w || target.canvas.height !== h) {
    target.canvas.width = w;
    target.canvas.height = h;
  }
}
