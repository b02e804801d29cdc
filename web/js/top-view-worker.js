// Module worker: the top view drawn off the main thread, on the OffscreenCanvas the page handed over
// (HTMLCanvasElement.transferControlToOffscreen); the same TopView, camera and trails as on the page.
// Its strokes are rasterised here, not in the page's frame, and shown by the compositor.
//
// Messages in:  {type: 'init', canvas, trailCapacity, geometry, vehicleColours, style, size, overlays}
//               {type: 'frame', buf}     (layout: top-view-frame.js; a copy)
//               {type: 'resize', size}   size {cssW, cssH, dpr, w, h}
//               {type: 'overlays', overlays} (where the HTML over the canvas is: TopView.setOverlays)
//               {type: 'configure', compare, n, shown} · {type: 'geometry', geometry}
//               {type: 'camera', op: 'mode' | 'zoom' | 'pan', ...}
//               {type: 'snapshot', id}
// Messages out: {type: 'status', camera, moving, paths} after a frame that changed them (camera: its
//               mode; moving: still easing, so more frames are wanted; paths: predicted paths
//               drawn), and after each resize or camera input;
//               {type: 'snapshot', id, bitmap} (an ImageBitmap of the view, transferred);
//               {type: 'ready'} once 'init' is done;
//               {type: 'error', message} when something failed here (the page then draws itself).
import { TopView } from './top-view.js';
import { Trail } from './trail.js';
import { drawPaths } from './prediction.js';
import { MAX_CARS, unpackFrame } from './top-view-frame.js';
import { serve, postSnapshot } from './worker-messages.js';

let view = null;
let trails = null;
// The predicted paths of the last frame, kept for redraws between frames (camera, resize).
const paths = {
  xy: new Float64Array(0), points: 0, cars: 0,
  src: { mem: null, at: 0, stride: 0, cars: 0 },
  draw(ctx, v) {
    const s = this.src;
    s.mem = this.xy;
    s.stride = 2 * this.points;
    s.cars = this.cars;
    return drawPaths(ctx, v, this.points > 1 ? s : null, this.points);
  },
};

// What the page was last told: a frame that changes none of it sends nothing (a message a frame
// would be a task on the page's thread each frame).
const told = { camera: '', moving: null, paths: -1 };

/** Tells the page the camera's state and the paths drawn (`always`: even if unchanged). */
function status(always) {
  const camera = view.camera.mode, moving = view.cameraMoving, paths = view.overlayDrawn;
  if (!always && camera === told.camera && moving === told.moving && paths === told.paths) return;
  told.camera = camera;
  told.moving = moving;
  told.paths = paths;
  postMessage({ type: 'status', camera, moving, paths });
}

function handle(m) {
  if (m.type === 'init') {
    trails = [];
    for (let v = 0; v < MAX_CARS; v++) trails.push(new Trail(m.trailCapacity));
    view = new TopView(m.canvas, trails, m.geometry, m.vehicleColours, m.style);
    view.overlay = paths;
    view.setOverlays(m.overlays);
    const s = m.size;
    view.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
    postMessage({ type: 'ready' });
    return;
  }
  if (!view) throw new Error('the top view worker got "' + m.type + '" before "init"');
  switch (m.type) {
    case 'frame': {
      if (unpackFrame(m.buf, view, paths, trails)) view.dirty = true;
      view.draw();
      status(false);
      return;
    }
    case 'resize': {
      const s = m.size;
      view.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      view.draw(); // at once: a resize never shows a stretched or blank frame for long
      status(true);
      return;
    }
    case 'overlays':
      view.setOverlays(m.overlays);
      return;
    case 'configure':
      view.configure(m.compare, m.n, m.shown);
      return;
    case 'geometry':
      view.setGeometry(m.geometry);
      return;
    case 'camera': {
      const cam = view.camera;
      if (m.op === 'mode') cam.setMode(m.mode);
      else if (m.op === 'zoom') cam.zoomBy(m.factor, m.x, m.y);
      else if (m.op === 'pan') cam.panBy(m.dx, m.dy);
      view.draw();
      status(true);
      return;
    }
    case 'snapshot': {
      view.dirty = true;
      view.draw();
      postSnapshot(view.canvas, m.id);
      return;
    }
    default:
      throw new Error('the top view worker does not know "' + m.type + '"');
  }
}

serve(handle);
