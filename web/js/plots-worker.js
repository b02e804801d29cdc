// Module worker: the two live plots drawn off the main thread, on the OffscreenCanvases the page
// handed over (plots-host.js), from a copy of the page's PlotBuffer.
//
// Messages in:  {type: 'init', canvases: [yaw, ay], windowS, sampleDtS, vehicles, style, sizes}
//               {type: 'samples', buf}   PlotBuffer.writeNew's layout; buf is sent back
//               {type: 'resize', k, size} size {cssW, cssH, dpr, w, h}
//               {type: 'configure', shown, colours} · {type: 'cursor', k, x, y} (x null: none)
//               {type: 'snapshot', id, k}
// Messages out: {type: 'ready'} once 'init' is done · {type: 'drawn', buf} · {type: 'snapshot', id, bitmap | error} ·
//               {type: 'error', message} when something failed here (the page then draws itself).
import { PlotBuffer, PlotCanvas, PLOT_SPECS } from './plots.js';
import { serve, postSnapshot } from './worker-messages.js';

let buffer = null;
let plots = null;

function handle(m) {
  if (m.type === 'init') {
    buffer = new PlotBuffer(m.windowS, m.sampleDtS, m.vehicles);
    plots = m.canvases.map((c, k) => new PlotCanvas(c, PLOT_SPECS[k], m.style));
    m.sizes.forEach((s, k) => plots[k].resize(s.cssW, s.cssH, s.dpr, s.w, s.h));
    postMessage({ type: 'ready' });
    return;
  }
  if (!plots) throw new Error('the plots worker got "' + m.type + '" before "init"');
  switch (m.type) {
    case 'samples':
      if (buffer.readNew(m.buf)) for (const p of plots) p.draw(buffer);
      postMessage({ type: 'drawn', buf: m.buf }, [m.buf.buffer]);
      return;
    case 'resize': {
      const s = m.size, p = plots[m.k];
      p.resize(s.cssW, s.cssH, s.dpr, s.w, s.h);
      p.draw(buffer);
      return;
    }
    case 'configure':
      for (const p of plots) {
        p.shown = m.shown;
        p.colours = m.colours[p.spec.series];
        p.draw(buffer);
      }
      return;
    case 'cursor': {
      const p = plots[m.k];
      p.cursor = m.x === null ? null : { x: m.x, y: m.y };
      p.draw(buffer);
      return;
    }
    case 'snapshot': {
      const p = plots[m.k];
      p.draw(buffer);
      postSnapshot(p.canvas, m.id);
      return;
    }
    default:
      throw new Error('the plots worker does not know "' + m.type + '"');
  }
}

serve(handle);
