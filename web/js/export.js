// Exports: the run as CSV (every channel of every vehicle, from the run history), a scenario CSV
// byte-identical to the command line's `fourws simulate` (the adapter's scenarioCsv), and PNGs of
// the top view and of each plot (their canvases, with a title and the legend drawn above).
// Downloads go through a Blob, an object URL and an <a download> (allowed under the strict CSP).

import { numText } from './vehicles.js';

/** Saves `blob` as `filename` through a temporary <a download>. */
export function download(blob, filename) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 30_000);
}

/** Greedy word wrap of `text` into lines no wider than `width` in the context's current font. */
function wrap(ctx, text, width) {
  const lines = [];
  let line = '';
  for (const word of String(text).split(' ')) {
    const next = line ? line + ' ' + word : word;
    if (line && ctx.measureText(next).width > width) {
      lines.push(line);
      line = word;
    } else {
      line = next;
    }
  }
  if (line) lines.push(line);
  return lines;
}

/**
 * A PNG of `source` (a canvas, or an ImageBitmap with its `dpr`) under a header: `title`, a line
 * of `detail`, and `legend` entries {colour, text, shape}, shape 'bar' (the default), 'dash' or
 * 'dot', each wrapped to the image's width. Resolves to a Blob.
 */
export function composePng(source, { title, detail, legend = [], background = '#161e2a', text = '#e7edf5', dim = '#9aa8ba', dpr }) {
  if (!(dpr > 0)) dpr = Math.max(1, source.width / Math.max(1, source.clientWidth || source.width));
  const pad = 10 * dpr;
  const W = source.width;
  const inner = W - 2 * pad;
  const out = document.createElement('canvas');
  const ctx = out.getContext('2d');
  const titleFont = `600 ${14 * dpr}px system-ui, sans-serif`;
  const bodyFont = `${12 * dpr}px system-ui, sans-serif`;
  const lineH = 18 * dpr;
  // Lay the header out first (the canvas size depends on it).
  ctx.font = titleFont;
  const titleLines = wrap(ctx, title, inner);
  ctx.font = bodyFont;
  const detailLines = wrap(ctx, detail, inner);
  const rows = [[]];
  let x = 0;
  for (const item of legend) {
    const w = 19 * dpr + ctx.measureText(item.text).width;
    if (x > 0 && x + w > inner) {
      rows.push([]);
      x = 0;
    }
    rows[rows.length - 1].push({ ...item, x });
    x += w + 16 * dpr;
  }
  const legendRows = legend.length ? rows.length : 0;
  const headH = Math.round(8 * dpr + (titleLines.length + detailLines.length + legendRows) * lineH + 6 * dpr);
  out.width = W;
  out.height = source.height + headH;
  ctx.fillStyle = background;
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.textBaseline = 'top';
  let y = 8 * dpr;
  ctx.font = titleFont;
  ctx.fillStyle = text;
  for (const l of titleLines) {
    ctx.fillText(l, pad, y);
    y += lineH;
  }
  ctx.font = bodyFont;
  ctx.fillStyle = dim;
  for (const l of detailLines) {
    ctx.fillText(l, pad, y);
    y += lineH;
  }
  if (legend.length) {
    for (const row of rows) {
      for (const item of row) {
        ctx.fillStyle = item.colour;
        const x0 = pad + item.x;
        if (item.shape === 'dash') {
          for (let k = 0; k < 2; k++) ctx.fillRect(x0 + k * 7 * dpr, y + 6 * dpr, 4 * dpr, 2 * dpr);
        } else if (item.shape === 'dot') {
          ctx.beginPath();
          ctx.arc(x0 + 4 * dpr, y + 7 * dpr, 4 * dpr, 0, 2 * Math.PI);
          ctx.fill();
        } else {
          ctx.fillRect(x0, y + 4 * dpr, 14 * dpr, 6 * dpr);
        }
        ctx.fillStyle = text;
        ctx.fillText(item.text, pad + item.x + 19 * dpr, y);
      }
      y += lineH;
    }
  }
  ctx.drawImage(source, 0, headH);
  return new Promise((resolve, reject) => {
    out.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser could not encode the PNG'))), 'image/png');
  });
}

/**
 * The scenario settings of the page in the CLI's terms: preset (manual = `constant` at the
 * steering angle), amplitude, Kl, speed, duration, dt 1 ms, every, params (when not the paper's).
 */
export function scenarioConfig({ preset, amplitudeDeg, steerDeg, kl, speed, duration, every, params, paperChanged }) {
  const input = preset === 'manual' ? 'constant' : preset;
  const amp = preset === 'manual' ? steerDeg : amplitudeDeg;
  const config = { input, kl, speed, duration, dt: 0.001, amplitudeDeg: amp, every };
  if (paperChanged) config.params = params;
  const cli = ['fourws simulate', '--input ' + input, '--kl ' + numText(kl), '--speed ' + numText(speed),
    '--duration ' + numText(duration), '--dt 0.001', '--amplitude-deg ' + numText(amp), '--every ' + every];
  if (paperChanged) cli.push('--params fourws-params.json');
  return { config, cli: cli.join(' ') };
}

/** Safe file-name piece of a number: "-0.3" → "m0.3". */
export function fileNum(v) {
  return numText(v).replace('-', 'm');
}
