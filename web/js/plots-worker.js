// Module worker: the two live plots drawn off the main thread, on the OffscreenCanvases the page
// handed over (plots-host.js), from a copy of the page's PlotBuffer. While samples stream in, the
// two plots take turns (each at 30 fps when the page runs at 60): half the drawing for the same
// look; the other one follows a frame later, or within LATE_MS when no more samples come.
//
// Messages in:  {type: 'init', canvases: [yaw, ay], windowS, sampleDtS, vehicles, style, sizes}
//               {type: 'samples', buf}   PlotBuffer.writeNew's layout (a copy)
//               {type: 'resize', k, size} size {cssW, cssH, dpr, w, h}
//               {type: 'configure', shown, colours} · {type: 'cursor', k, x, y} (x null: none)
//               {type: 'snapshot', id, k}
// Messages out: {type: 'ready'} once 'init' is done · {type: 'snapshot', id, bitmap | error} ·
//               {type: 'error', message} when something failed here (the page then draws itself).
import { PlotBuffer, PlotCanvas, linkPlots, PLOT_SPECS, Turns } from './plots.js';
import { serve, postSnapshot } from './worker-messages.js';

const LATE_MS = 20;

let buffer = null;
let plots = null;
const turns = new Turns();
let late = 0; // the timer that draws what is still pending

function drawPending() {
  late = 0;
  for (let k = 0; k < 2; k++) if (turns.pending[k]) draw(k);
}

function draw(k) {
  turns.pending[k] = false;
  plots[k].draw(buffer);
}

function handle(m) {
  if (m.type === 'init') {
    buffer = new PlotBuffer(m.windowS, m.sampleDtS, m.vehicles);
    plots = linkPlots(m.canvases.map((c, k) => new PlotCanvas(c, PLOT_SPECS[k], m.style)));
    m.sizes.forEach((s, k) => plots[k].resize(s.cssW, s.cssH, s.dpr, s.w, s.h));
    postMessage({ type: 'ready' });
    return;
  }
  if (!plots) throw new Error('the plots worker got "' + m.type + '" before "init"');
  switch (m.type) {
    case 'samples': {
      if (buffer.readNew(m.buf)) turns.markAll();
      const k = turns.next();
      if (k >= 0) draw(k);
      // The other one: with the next samples, or on its own if they are late (paused, slow frames).
      clearTimeout(late);
      late = turns.any ? setTimeout(drawPending, LATE_MS) : 0;
      return;
    }
    case 'resize': {
      const s = m.size;
      plots[m.k].resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      draw(m.k);
      return;
    }
    case 'configure':
      plots.forEach((p, k) => {
        p.shown = m.shown;
        p.colours = m.colours[p.spec.series];
        draw(k);
      });
      return;
    case 'cursor':
      plots[m.k].cursor = m.x === null ? null : { x: m.x, y: m.y };
      draw(m.k);
      return;
    case 'snapshot':
      draw(m.k);
      postSnapshot(plots[m.k].canvas, m.id);
      return;
    default:
      throw new Error('the plots worker does not know "' + m.type + '"');
  }
}

serve(handle);
