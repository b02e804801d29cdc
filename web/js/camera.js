// The top view's camera: follows the car, fits the whole path, or stays where the user dragged it
// (or moved it with the arrow keys); zoom with the wheel, a pinch, the +/− buttons or keys. Scale
// is in CSS pixels per metre.
// With several cars (compare mode), "follow" keeps the visible cars' centre in view and zooms out
// as far as needed to keep them all on screen; "fit" fits every visible path.

const MIN_SCALE = 0.2;
const MAX_SCALE = 250;
const DEFAULT_SCALE = 22;
const SMOOTH = 0.22; // fraction of the remaining way covered per frame
const PAN_KEY_PX = 40; // CSS px an arrow key pans the view
const PAN_KEYS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

function clampScale(s) {
  return Math.min(MAX_SCALE, Math.max(MIN_SCALE, s));
}

export class Camera {
  constructor(view) {
    this.view = view;
    this.mode = 'follow'; // 'follow' | 'fit' | 'free'
    this.scale = DEFAULT_SCALE;
    this.followScale = DEFAULT_SCALE;
    this.cx = 0;
    this.cy = 0;
    this.offX = 0; // follow mode: centre − car, eased to 0 after a mode change
    this.offY = 0;
    this.onModeChange = null;
  }

  setMode(mode) {
    if (mode === this.mode) return;
    if (mode === 'follow') {
      const f = this.view.focus();
      this.offX = this.cx - f.x;
      this.offY = this.cy - f.y;
      if (!Number.isFinite(this.offX) || !Number.isFinite(this.offY)) this.offX = this.offY = 0;
    }
    this.mode = mode;
    this.view.dirty = true;
    if (this.onModeChange) this.onModeChange(mode);
  }

  /** Moves towards the mode's target; returns true while still moving (needs another frame). */
  tick() {
    let moving = false;
    const f = this.view.focus();
    if (this.mode === 'follow') {
      if (Math.abs(this.offX) + Math.abs(this.offY) > 1e-3) {
        this.offX *= 1 - SMOOTH;
        this.offY *= 1 - SMOOTH;
        moving = true;
      } else {
        this.offX = this.offY = 0;
      }
      let target = this.followScale;
      let sx = 0, sy = 0;
      if (f.count > 1) {
        // Several cars: zoom out until they all fit the free area, centred in it.
        const pad = this.view.fitPadding;
        const margin = 6; // metres: a car and a bit
        const availW = Math.max(40, this.view.cssW - pad.left - pad.right);
        const availH = Math.max(40, this.view.cssH - pad.top - pad.bottom);
        const fit = Math.min(availW / (f.x1 - f.x0 + 2 * margin), availH / (f.y1 - f.y0 + 2 * margin));
        if (Number.isFinite(fit)) target = clampScale(Math.min(target, fit));
        sx = (pad.left - pad.right) / 2 / this.scale;
        sy = (pad.top - pad.bottom) / 2 / this.scale;
      }
      if (Number.isFinite(f.x) && Number.isFinite(f.y)) {
        this.cx = f.x - sx + this.offX;
        this.cy = f.y - sy + this.offY;
      }
      moving = this._easeScale(target) || moving;
    } else if (this.mode === 'fit') {
      const b = this.view._fitBounds;
      let x0 = f.x0, y0 = f.y0, x1 = f.x1, y1 = f.y1;
      if (this.view.pathBounds(b)) {
        x0 = Math.min(x0, b[0]); y0 = Math.min(y0, b[1]);
        x1 = Math.max(x1, b[2]); y1 = Math.max(y1, b[3]);
      }
      if (!Number.isFinite(x0 + y0 + x1 + y1)) return false;
      const margin = 3; // metres: the car's size
      const w = x1 - x0 + 2 * margin, h = y1 - y0 + 2 * margin;
      // Keep clear of the overlays: the legend and close-up on the right, the axes and scale bar on the left.
      const pad = this.view.fitPadding;
      const availW = Math.max(40, this.view.cssW - pad.left - pad.right);
      const availH = Math.max(40, this.view.cssH - pad.top - pad.bottom);
      const target = clampScale(Math.min(availW / w, availH / h, 60));
      // Centre of the free area, in world terms at the target scale.
      const shiftX = (pad.left - pad.right) / 2 / target, shiftY = (pad.top - pad.bottom) / 2 / target;
      const tx = (x0 + x1) / 2 - shiftX, ty = (y0 + y1) / 2 - shiftY;
      const dx = tx - this.cx, dy = ty - this.cy;
      if (Math.abs(dx) + Math.abs(dy) > 1e-3 * Math.max(1, w)) {
        this.cx += dx * SMOOTH;
        this.cy += dy * SMOOTH;
        moving = true;
      } else {
        this.cx = tx;
        this.cy = ty;
      }
      moving = this._easeScale(target) || moving;
    }
    return moving;
  }

  _easeScale(target) {
    const ratio = target / this.scale;
    if (Math.abs(ratio - 1) < 1e-3) {
      this.scale = target;
      return false;
    }
    this.scale *= Math.pow(ratio, SMOOTH);
    return true;
  }

  /** Zooms by `factor` about the CSS point (sx, sy) of the canvas (the centre when omitted). */
  zoomBy(factor, sx, sy) {
    if (this.mode === 'follow') {
      this.followScale = clampScale(this.followScale * factor);
      this.scale = clampScale(this.scale * factor);
    } else {
      const W = this.view.cssW, H = this.view.cssH;
      const ax = sx === undefined ? W / 2 : sx, ay = sy === undefined ? H / 2 : sy;
      const wx = this.cx + (ax - W / 2) / this.scale;
      const wy = this.cy + (ay - H / 2) / this.scale;
      const s = clampScale(this.scale * factor);
      this.cx = wx - (ax - W / 2) / s;
      this.cy = wy - (ay - H / 2) / s;
      this.scale = s;
      this.followScale = s;
      this.setMode('free');
    }
    this.view.dirty = true;
  }

  panBy(dxCss, dyCss) {
    if (this.mode !== 'free') {
      this.followScale = this.scale;
      this.setMode('free');
    }
    this.cx -= dxCss / this.scale;
    this.cy -= dyCss / this.scale;
    this.view.dirty = true;
  }
}

/** Whether the page is shown inside a frame of another page (a course page's iframe). */
export function inFrame() {
  try {
    return window.self !== window.top;
  } catch {
    return true;
  }
}

/**
 * The canvas's gestures: mouse wheel, drag or the arrow keys to pan, two-finger pinch to zoom;
 * double-click: follow the car again. `camera` is a Camera, or the page's stand-in for the one in
 * the top view's worker (top-view-host.js): anything with `mode`, zoomBy(factor, x, y),
 * panBy(dx, dy) and setMode(mode).
 *
 * `cooperative` (the page in a frame): the wheel alone scrolls the page around the frame and only
 * Ctrl or ⌘ + wheel (a trackpad's pinch too) zooms; one finger's vertical swipe scrolls
 * (style.css) and one finger no longer pans (two do); `hint` is the element that says so,
 * flashed when a plain wheel passes by. Before, a student scrolling a course page over the view
 * zoomed it out to a dot, and the page stuck.
 */
export function attachGestures(canvas, camera, { cooperative = false, hint = null } = {}) {
  const pointers = new Map();
  let pinch = 0;
  let hintTimer = 0;
  canvas.classList.toggle('is-cooperative', cooperative);
  if (cooperative && hint) {
    const mac = /Mac|iPhone|iPad/.test(navigator.platform || navigator.userAgent);
    const touch = matchMedia('(pointer: coarse)').matches;
    hint.textContent = touch ? 'Pinch to zoom, two fingers to pan' : (mac ? '⌘' : 'Ctrl') + ' + wheel or pinch to zoom, drag to pan';
  }
  const flashHint = () => {
    if (!hint) return;
    hint.classList.add('is-flashing');
    clearTimeout(hintTimer);
    hintTimer = setTimeout(() => hint.classList.remove('is-flashing'), 1500);
  };
  const spread = () => {
    const [a, b] = pointers.values();
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  };
  const mid = () => {
    const [a, b] = pointers.values();
    return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 };
  };
  canvas.addEventListener(
    'wheel',
    (e) => {
      if (cooperative && !e.ctrlKey && !e.metaKey) {
        flashHint();
        return; // the page scrolls
      }
      e.preventDefault();
      const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
      const rect = canvas.getBoundingClientRect();
      camera.zoomBy(Math.exp(-e.deltaY * unit * 0.0015), e.clientX - rect.left, e.clientY - rect.top);
    },
    { passive: false },
  );
  canvas.addEventListener('pointerdown', (e) => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    pinch = pointers.size === 2 ? spread() : 0;
    canvas.classList.add('is-dragging');
  });
  canvas.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p) return;
    if (pointers.size === 1) {
      if (cooperative && e.pointerType === 'touch') {
        // One finger scrolls the page; two pan. (Kept up to date, so a second finger's pinch
        // starts from where this one is, not from where it landed.)
        p.x = e.clientX;
        p.y = e.clientY;
        return;
      }
      const dx = e.clientX - p.x, dy = e.clientY - p.y;
      if (dx !== 0 || dy !== 0) camera.panBy(dx, dy);
      p.x = e.clientX;
      p.y = e.clientY;
    } else if (pointers.size === 2) {
      const before = mid();
      p.x = e.clientX;
      p.y = e.clientY;
      const now = spread();
      const after = mid();
      const rect = canvas.getBoundingClientRect();
      if (pinch > 0 && now > 0) camera.zoomBy(now / pinch, after.x - rect.left, after.y - rect.top);
      // Two fingers pan as well as zoom; following the car, only a frame's touch pans (there one
      // finger scrolls the page, so two are the only way to move the view).
      if (camera.mode !== 'follow' || (cooperative && e.pointerType === 'touch')) camera.panBy(after.x - before.x, after.y - before.y);
      pinch = now;
    }
  });
  const end = (e) => {
    pointers.delete(e.pointerId);
    pinch = pointers.size === 2 ? spread() : 0;
    if (pointers.size === 0) canvas.classList.remove('is-dragging');
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('dblclick', () => camera.setMode('follow'));
  // The arrow keys pan as a drag would, where the canvas has the focus (Tab, or a click on it): the
  // view moves the arrow's way, PAN_KEY_PX a press, four times that with Shift.
  canvas.addEventListener('keydown', (e) => {
    const d = PAN_KEYS[e.key];
    if (!d || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault(); // not the page's scroll
    const px = e.shiftKey ? 4 * PAN_KEY_PX : PAN_KEY_PX;
    camera.panBy(-d[0] * px, -d[1] * px);
  });
}
