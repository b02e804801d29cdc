#!/usr/bin/env node
// The in-browser half of `npm run bench` (scripts/bench.sh): times the release wasm in Debian's
// Chromium (Playwright, /usr/bin/chromium) and measures the main page's frame work.
//
//   node bench/wasm-bench.mjs [--root dist] [--runs N] [--frames-s S] [--warm-s S] [--no-floor]
//                             [--no-frames] [--no-wasm] [--paired NATIVE_BIN [--pairs N]] [--out FILE.json]
//
// (--warm-s: how long after load the frame modes start, 20 s by default; --no-floor: the page's
// frames only, without the floor pages. tests/bench-scripts.spec.mjs runs a short frames run.)
//
// 1. wasm: a blank page on the served site imports pkg/fourws_wasm.js and times, with
//    performance.now() around each call, the adapter's timing exports (bench_js.rs: the same
//    fourws_core::workloads as examples/bench_native.rs) and the real runExperiment the
//    experiments page calls (three cars, 10 s, a sample every 10 ms; in one call, and one call
//    per car as web/js/experiments/compute.js does). Median and fastest of N runs after a warm-up.
// 2. frames: the main page in compare mode with four cars (?compare=1&kls=-0.3,0,0.3,0.19),
//    running, for S seconds each with the prediction off, on while the steering is dragged
//    (the default; the steering moves every frame) and always on; the page's own per-frame
//    main-thread times (window.fourws.frameStats(): physics, prediction, top view and plots,
//    performance.now() around the frame callback's work), then each mode again under Chrome's
//    tracing (thread CPU time), and, for scale, the floor: a frame that only posts one message to a
//    drawing worker (FLOOR_HTML), traced the same way; then the floor with the numbers: the same
//    page with 32 numbers and the time changed at 20 Hz, as the readouts, idle and while a range
//    input on it is dragged, and two variants of it (the numbers as one text node; drawn by the
//    worker, with a role="slider" element for the range input); and the floor with 1 ms of fixed
//    work a frame (the machine's spread).
// 3. paired (with --paired, the path of examples/bench_native built --release): each shared row
//    timed as pairs (about 1.5 s of them a row: short rows get more, up to 10 N, N = 31 by
//    default; at least 11) of one native call (bench_native --serve, a process kept
//    open) and one wasm call made straight after or before it (the order alternates), after both
//    have warmed up; the row's wasm/native ratio is the median of the pairs' ratios. Two calls
//    moments apart see the same load on a shared machine, which separate rounds do not.
// Prints one JSON object (and writes it to --out).
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { summarize } from '../web/js/frame-stats.js';
import { median, quantile } from './stats.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : fallback;
};
const siteDir = resolve(root, opt('--root', 'dist'));
const runs = Math.max(3, Number(opt('--runs', '11')));
const frameSeconds = Math.max(2, Number(opt('--frames-s', '10')));
const WARM_S = Math.max(0, Number(opt('--warm-s', '20'))); // the per-frame modes are measured from this long after load on
const out = opt('--out', '');
const doFrames = !args.includes('--no-frames');
const doWasm = !args.includes('--no-wasm');
const doFloor = !args.includes('--no-floor');
const pairedBin = opt('--paired', '');
const pairs = Math.max(5, Number(opt('--pairs', '31')));

const CHROMIUM_ARGS = [
  '--no-sandbox', '--headless', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
  // Keep the timer of a headless, never-focused page at full rate.
  '--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows',
];

function serve(dir) {
  const child = spawn(process.execPath, [join(root, 'scripts', 'serve.mjs'), '--root', dir, '--port', '0'], {
    cwd: root,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  return new Promise((resolveUrl, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error('serve.mjs did not start:\n' + text)), 10_000);
    const onData = (d) => {
      text += d;
      const m = /http:\/\/127\.0\.0\.1:\d+\//.exec(text);
      if (m) {
        clearTimeout(timer);
        resolveUrl({ url: m[0], close: () => child.kill('SIGTERM') });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => reject(new Error('serve.mjs exited with ' + code + ':\n' + text)));
  });
}

// Cross-origin isolation (COOP + COEP on every response) gives performance.now() Chromium's fine
// resolution (5 µs instead of 100 µs); the page works the same with or without it.
const ISOLATION = { 'cross-origin-opener-policy': 'same-origin', 'cross-origin-embedder-policy': 'require-corp' };

async function isolated(browser, options = {}) {
  const context = await browser.newContext(options);
  await context.route('**/*', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), ...ISOLATION } });
  });
  return context;
}

async function wasmTimings(browser, url) {
  const context = await isolated(browser);
  const page = await context.newPage();
  // A blank page of the site's own origin: nothing else runs while the wasm is timed.
  await page.route('**/__fourws-bench.html', (r) =>
    r.fulfill({
      contentType: 'text/html; charset=utf-8',
      headers: ISOLATION,
      body: '<!doctype html><meta charset="utf-8"><title>fourws bench</title>',
    }));
  await page.goto(url + '__fourws-bench.html');
  const res = await page.evaluate(async (runs) => {
    const api = await import(new URL('pkg/fourws_wasm.js', document.baseURI).href);
    await api.default();
    const median = (v) => {
      const s = [...v].sort((a, b) => a - b);
      const n = s.length;
      return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    };
    const time = (per, fn, n = runs) => {
      // Warm-up for 400 ms at least: V8 first runs wasm from its baseline compiler and swaps in
      // the optimised code of a function once it is hot (dynamic tiering), in the background.
      let last;
      const until = performance.now() + 400;
      do last = fn(); while (performance.now() < until);
      const ms = [];
      for (let i = 0; i < n; i++) {
        const t0 = performance.now();
        last = fn();
        ms.push(performance.now() - t0);
      }
      return { per_call: per, s_median: median(ms) / 1e3, s_min: Math.min(...ms) / 1e3, s_all: ms.map((x) => x / 1e3), last };
    };
    const rows = {};
    const N_EVAL = 20000, N_STEP = 5000;
    rows.evaluate = time(N_EVAL, () => api.benchEvaluate(N_EVAL));
    rows.rk4_step = time(N_STEP, () => api.benchStep(N_STEP));
    for (const m of ['rk4', 'dopri5', 'dense']) {
      const r = time(1, () => api.benchRamp(m));
      const [evaluations, accepted, rejected, rFinal] = r.last;
      rows['ramp_' + m] = { ...r, evaluations, accepted, rejected, r_final_rad_s: rFinal };
    }
    for (const [name, dense] of [['experiment3_dense', true], ['experiment3_rk4', false]]) {
      const r = time(1, () => api.benchExperiment(dense), Math.min(runs, 7));
      rows[name] = { ...r, evaluations: r.last[0], cars: 3 };
    }
    // The real API call of the experiments page (serde in, Float64Array out).
    const params = api.presetParams('paper');
    const cfg = { input: 'ramp', speed: 20, duration: 10, dt: 0.001, amplitudeDeg: 2, every: 10, params };
    const kls = [-0.3, 0, 0.3];
    const one = time(1, () => api.runExperiment({ ...cfg, kls }).length);
    const perCar = time(1, () => kls.reduce((n, kl) => n + api.runExperiment({ ...cfg, kls: [kl] }).length, 0));
    const rk4 = time(1, () => api.runExperiment({ ...cfg, kls, method: 'rk4' }).length, Math.min(runs, 5));
    const api_rows = {
      runExperiment_3cars_dense: { ...one, values: one.last },
      runExperiment_3calls_dense: { ...perCar, values: perCar.last },
      runExperiment_3cars_rk4: { ...rk4, values: rk4.last },
    };
    for (const r of [...Object.values(rows), ...Object.values(api_rows)]) delete r.last;
    return { rows, api: api_rows, userAgent: navigator.userAgent, crossOriginIsolated: self.crossOriginIsolated === true };
  }, runs);
  await context.close();
  return res;
}

// The rows of examples/bench_native.rs --serve and the adapter's exports that run the same code.
const PAIRED_ROWS = ['evaluate', 'rk4_step', 'ramp_rk4', 'ramp_dopri5', 'ramp_dense', 'experiment3_dense', 'experiment3_rk4'];

/** bench_native --serve as a function: one timed native call of a row per await. */
function nativeServer(bin) {
  const child = spawn(bin, ['--serve'], { stdio: ['pipe', 'pipe', 'inherit'] });
  let buf = '';
  const waiting = [];
  child.stdout.on('data', (d) => {
    buf += d;
    let i;
    while ((i = buf.indexOf('\n')) >= 0) {
      const line = buf.slice(0, i);
      buf = buf.slice(i + 1);
      const w = waiting.shift();
      if (w) w(line);
    }
  });
  const exited = new Promise((_, reject) => child.on('exit', (code) => reject(new Error(`${bin} --serve exited with ${code}`))));
  exited.catch(() => {});
  return {
    async call(row) {
      const line = await Promise.race([new Promise((r) => { waiting.push(r); child.stdin.write(row + '\n'); }), exited]);
      const j = JSON.parse(line);
      if (j.error) throw new Error(`bench_native --serve ${row}: ${j.error}`);
      return j.s;
    },
    close: () => child.kill('SIGTERM'),
  };
}

async function pairedTimings(browser, url, bin, n) {
  const context = await isolated(browser);
  const page = await context.newPage();
  await page.route('**/__fourws-bench.html', (r) =>
    r.fulfill({ contentType: 'text/html; charset=utf-8', headers: ISOLATION, body: '<!doctype html><meta charset="utf-8"><title>fourws bench</title>' }));
  await page.goto(url + '__fourws-bench.html');
  await page.evaluate(async () => {
    const api = await import(new URL('pkg/fourws_wasm.js', document.baseURI).href);
    await api.default();
    const calls = {
      evaluate: () => api.benchEvaluate(20000),
      rk4_step: () => api.benchStep(5000),
      ramp_rk4: () => api.benchRamp('rk4'),
      ramp_dopri5: () => api.benchRamp('dopri5'),
      ramp_dense: () => api.benchRamp('dense'),
      experiment3_dense: () => api.benchExperiment(true),
      experiment3_rk4: () => api.benchExperiment(false),
    };
    // One timed call, s; warm(): 400 ms of calls first (V8 swaps in its optimised code once hot).
    window.__pairs = {
      time(row) {
        const t0 = performance.now();
        calls[row]();
        return (performance.now() - t0) / 1e3;
      },
      warm(row) {
        const until = performance.now() + 400;
        do calls[row](); while (performance.now() < until);
      },
    };
  });
  const native = nativeServer(bin);
  const rows = {};
  try {
    for (const row of PAIRED_ROWS) {
      await page.evaluate((r) => window.__pairs.warm(r), row);
      let t1 = Infinity;
      for (let k = 0; k < 3; k++) t1 = Math.min(t1, await native.call(row));
      // About 1.5 s of pairs a row (wasm ≈ 1.3× native): short calls are the noisiest, so they get
      // the most pairs; at least 11 and at most 10 × n.
      const count = Math.max(11, Math.min(10 * n, Math.ceil(1.5 / (2.3 * t1))));
      const nat = [], wasm = [], ratio = [];
      for (let k = 0; k < count; k++) {
        let a, b;
        if (k % 2 === 0) {
          a = await native.call(row);
          b = await page.evaluate((r) => window.__pairs.time(r), row);
        } else {
          b = await page.evaluate((r) => window.__pairs.time(r), row);
          a = await native.call(row);
        }
        nat.push(a);
        wasm.push(b);
        ratio.push(b / a);
      }
      rows[row] = {
        pairs: count, ratio_median: median(ratio), ratio_q1: quantile(ratio, 0.25), ratio_q3: quantile(ratio, 0.75),
        native_s_median: median(nat), wasm_s_median: median(wasm), native_s: nat, wasm_s: wasm,
      };
    }
  } finally {
    native.close();
    await context.close();
  }
  return { rows };
}

// Chrome's own account of the renderer's main thread while `during()` runs (CDP tracing, thread
// CPU time, so time the OS gave to other processes is not counted): per frame, the whole
// main-frame task (the page's frame callback and its microtasks, style, layout, paint and the
// commit, where a canvas without GPU raster draws its recorded strokes), the frame callback
// alone and the commit alone; the main thread's total busy time per second (input events and
// timers included), and that of the page's workers (the top view, the plots, the prediction:
// the work moved off the main thread is still work, on other threads).
async function traceMainThread(context, page, during) {
  const cdp = await context.newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (e) => {
    for (const ev of e.value) events.push(ev);
  });
  const complete = new Promise((r) => cdp.once('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { categories: 'toplevel,devtools.timeline,cc', transferMode: 'ReportEvents' });
  const t0 = Date.now();
  await during();
  const seconds = (Date.now() - t0) / 1000;
  await cdp.send('Tracing.end');
  await complete;
  await cdp.detach();
  const main = events.find((e) => e.name === 'thread_name' && e.args && e.args.name === 'CrRendererMain');
  if (!main) return null;
  const on = (name) => events.filter((e) => e.pid === main.pid && e.tid === main.tid && e.ph === 'X' && e.name === name)
    .map((e) => (e.tdur ?? e.dur) / 1000);
  const stats = (v) => ({ n: v.length, ...summarize(v) });
  const busy = on('ThreadControllerImpl::RunTask').reduce((a, b) => a + b, 0);
  const workers = new Set(events.filter((e) => e.name === 'thread_name' && e.pid === main.pid && e.args &&
    /^DedicatedWorker/.test(e.args.name)).map((e) => e.tid));
  const workerBusy = events.filter((e) => e.pid === main.pid && workers.has(e.tid) && e.ph === 'X' && e.name === 'ThreadControllerImpl::RunTask')
    .reduce((a, e) => a + (e.tdur ?? e.dur) / 1000, 0);
  return {
    seconds,
    frameTask: stats(on('ProxyMain::BeginMainFrame')),
    callback: stats(on('FireAnimationFrame')),
    commit: stats(on('LayerTreeHost::DoUpdateLayers')),
    busyMsPerS: busy / seconds,
    workersBusyMsPerS: workerBusy / seconds,
  };
}

// Drags a range input back and forth for the frame modes' time, as a user steering would.
async function dragSlider(page, slider) {
  const box = await slider.boundingBox();
  const y = box.y + box.height / 2;
  const x0 = box.x + box.width * 0.5, amp = box.width * 0.08;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  const t0 = Date.now();
  let k = 0;
  while (Date.now() - t0 < frameSeconds * 1000) {
    await page.mouse.move(x0 + amp * Math.sin(k++ / 10), y);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
}

async function frameTimings(browser, url) {
  const context = await isolated(browser, { viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url + '?compare=1&kls=-0.3,0,0.3,0.19');
  await page.getByTestId('play').waitFor();
  await page.waitForFunction(() => window.fourws && typeof window.fourws.frameStats === 'function' &&
    document.querySelector('[data-testid="play"]').dataset.running === 'true', null, { timeout: 30_000 });
  const loadedAt = Date.now();
  const hasPredict = (await page.getByTestId('predict').count()) > 0;
  const modes = hasPredict ? ['off', 'drag', 'always'] : ['none'];
  const result = {};
  // The first seconds after load, reported apart ('startup', prediction on "Always"): V8 is still
  // compiling and settling the page's code, and on a 2-core machine the wasm call's time swells
  // (up to ~3 ms in one frame of ten for the first ~10 s).
  await page.evaluate(() => window.fourws.setPrediction && window.fourws.setPrediction('always'));
  await page.evaluate(() => window.fourws.frameStats({ reset: true }));
  await page.waitForTimeout(frameSeconds * 1000);
  result.startup = await page.evaluate(() => window.fourws.frameStats());
  delete result.startup.samplesMs;
  // Then the steady state, at least WARM_S after load, every path hot.
  await page.waitForTimeout(Math.max(0, WARM_S * 1000 - (Date.now() - loadedAt)));
  for (const mode of modes) {
    await page.evaluate((m) => window.fourws.setPrediction && window.fourws.setPrediction(m), mode);
    await page.getByTestId('reset').click();
    await page.waitForTimeout(300);
    const drive = () => (mode === 'drag' ? dragSlider(page, page.getByTestId('steer')) : page.waitForTimeout(frameSeconds * 1000));
    await page.evaluate(() => window.fourws.frameStats({ reset: true }));
    await drive();
    result[mode] = await page.evaluate(() => window.fourws.frameStats());
    delete result[mode].samplesMs;
    // The same again under Chrome's tracing (which adds 10–20 % to the page's work): thread times.
    result[mode].trace = await traceMainThread(context, page, drive);
  }
  const vehicles = await page.evaluate(() => window.fourws.bridge.nveh);
  const isolatedPage = await page.evaluate(() => self.crossOriginIsolated === true);
  await context.close();
  return { vehicles, seconds: frameSeconds, crossOriginIsolated: isolatedPage, modes: result, errors };
}

// The least a frame costs here, for scale: a page of the site's origin whose frame callback only
// fills 64 numbers and posts a copy of a 16 KB Float64Array (the size of the top view's frame) to a
// module worker that draws four cars and their trails on an OffscreenCanvas of the top view's size.
// No DOM changes, no wasm. Measured under the same tracing as the page's modes, for as long.
const FLOOR_WORKER = `let ctx = null, w = 0, h = 0;
onmessage = (e) => {
  const m = e.data;
  if (m.canvas) { ctx = m.canvas.getContext('2d'); w = m.canvas.width; h = m.canvas.height; return; }
  const b = m.buf;
  ctx.fillStyle = '#111a24'; ctx.fillRect(0, 0, w, h);
  ctx.strokeStyle = '#22303f'; ctx.lineWidth = 1; ctx.beginPath();
  for (let x = 0; x < w; x += 40) { ctx.moveTo(x, 0); ctx.lineTo(x, h); }
  for (let y = 0; y < h; y += 40) { ctx.moveTo(0, y); ctx.lineTo(w, y); }
  ctx.stroke();
  for (let v = 0; v < 4; v++) {
    ctx.strokeStyle = ['#f06', '#aab', '#3cf', '#fa3'][v]; ctx.lineWidth = 2; ctx.beginPath();
    for (let i = 0; i < 400; i++) { const a = i / 60 + v; ctx.lineTo(w / 2 + (150 + 40 * v) * Math.cos(a + b[v]), h / 2 + (150 + 40 * v) * Math.sin(a + b[v])); }
    ctx.stroke();
    ctx.save(); ctx.translate(w / 2 + 100 * Math.cos(b[v]), h / 2 + 100 * Math.sin(b[v])); ctx.rotate(b[v]);
    ctx.fillStyle = ctx.strokeStyle; ctx.fillRect(-22, -9, 44, 18); ctx.restore();
  }
  if (m.nums) {
    ctx.fillStyle = '#fff'; ctx.font = '14px sans-serif';
    for (let i = 0; i < m.nums.length; i++) ctx.fillText(m.nums[i].toFixed(2), 16 + (i % 4) * 76, 24 + Math.floor(i / 4) * 20);
  }
};`;
// With ?numbers=1 (the floor with the numbers): also what any page that shows four cars' values
// live must do, with nothing else: a 4 × 8 table of numbers and the simulated time, each in a
// fixed-size box the browser lays out alone, in a region painted apart on a layer of its own (as
// the page's readouts), changed every third frame (20 Hz, as the readouts while the cars turn),
// and a range input whose value is shown as text while it is dragged (this page's 'drag' run).
// With ?numbers=one, the same 32 numbers as one text node (a <pre> of 8 lines), and with
// ?numbers=worker, drawn by the worker on its canvas (the text left to the worker, as the top
// view's): where the numbers' cost lies. With &slider=custom, the range input is instead an
// element with role="slider" whose thumb moves by a transform (its value not shown).
// With ?work=1 (the floor with fixed work): the plain floor, and in each frame callback the same
// fixed amount of arithmetic, sized at load to take about 1 ms: identical work every frame, so
// that its p99 over its median is this machine's own spread, the part of any p99 that no page's
// code can remove.
const FLOOR_HTML = `<!doctype html><meta charset="utf-8"><title>fourws bench: frame floor</title>
<style>body { margin: 16px; font: 14px sans-serif; } #numbers { contain: paint; transform: translateZ(0); } .n { display: block; contain: strict; width: 64px; height: 18px; }
input, .track { display: block; contain: strict; width: 400px; height: 20px; }
.track { position: relative; background: #ccc; touch-action: none; } .thumb { position: absolute; width: 16px; height: 20px; background: #36c; will-change: transform; }</style>
<canvas id="c" width="800" height="500" style="width:800px;height:500px"></canvas>
<div id="numbers"></div>
<script type="module">
const worker = new Worker(URL.createObjectURL(new Blob([${JSON.stringify(FLOOR_WORKER)}], { type: 'text/javascript' })));
const off = document.getElementById('c').transferControlToOffscreen();
worker.postMessage({ canvas: off }, [off]);
const buf = new Float64Array(2048);
const query = new URLSearchParams(location.search);
const texts = [];
const numbers = query.get('numbers');
const nums = numbers === 'worker' ? new Float64Array(32) : null;
let oneText = null;
if (numbers) {
  const root = document.getElementById('numbers');
  const custom = query.get('slider') === 'custom';
  root.innerHTML = '<span class="n">0.00</span>' +
    (custom ? '<div class="track" id="slider" role="slider" tabindex="0" aria-valuemin="-10" aria-valuemax="10" aria-valuenow="0"><div class="thumb"></div></div>'
      : '<input type="range" id="slider" min="-10" max="10" step="0.01" value="0"><span class="n" id="value">0.00</span>') +
    (numbers === 'one' ? '<pre style="contain: strict; width: 320px; height: 170px; margin: 0"></pre>'
      : numbers === 'worker' ? ''
      : '<table>' + Array.from({ length: 8 }, () => '<tr>' + '<td><span class="n">0.00</span></td>'.repeat(4) + '</tr>').join('') + '</table>');
  for (const n of root.querySelectorAll('span.n:not(#value)')) texts.push(n.firstChild);
  if (numbers === 'one') oneText = root.querySelector('pre').appendChild(document.createTextNode(''));
  const slider = document.getElementById('slider');
  if (custom) {
    const thumb = slider.firstChild;
    let dragging = false;
    const set = (x) => {
      const f = Math.min(1, Math.max(0, (x - slider.getBoundingClientRect().left) / 400));
      thumb.style.transform = 'translateX(' + f * 384 + 'px)';
      slider.setAttribute('aria-valuenow', (f * 20 - 10).toFixed(2));
    };
    slider.addEventListener('pointerdown', (e) => { dragging = true; slider.setPointerCapture(e.pointerId); set(e.clientX); });
    slider.addEventListener('pointermove', (e) => { if (dragging) set(e.clientX); });
    slider.addEventListener('pointerup', () => { dragging = false; });
  } else {
    const value = document.getElementById('value').firstChild;
    slider.addEventListener('input', () => { value.data = Number(slider.value).toFixed(2); });
  }
}
// Fixed work: a loop of \`spins\` multiply-adds, sized once (the median of 9 timings) to ~1 ms.
let spins = 0, sink = 0;
const spin = (n) => { let a = 1.000001; for (let i = 0; i < n; i++) a = a * 0.9999999 + 1e-7; return a; };
if (query.has('work')) {
  spins = 200000;
  for (let k = 0; k < 3; k++) {
    const t = [];
    for (let j = 0; j < 9; j++) { const t0 = performance.now(); sink += spin(spins); t.push(performance.now() - t0); }
    t.sort((a, b) => a - b);
    spins = Math.max(1000, Math.round(spins * 1 / Math.max(0.05, t[4])));
  }
}
let frames = 0;
function frame(now) {
  requestAnimationFrame(frame);
  if (spins) sink += spin(spins);
  for (let i = 0; i < 64; i++) buf[i] = now / 1000 + i;
  const change = frames++ % 3 === 0;
  if (nums && change) {
    for (let i = 0; i < 32; i++) nums[i] = Math.sin(now / 700 + i) * 50;
    worker.postMessage({ buf, nums });
  } else {
    worker.postMessage({ buf });
  }
  if (change) texts.forEach((t, i) => { t.data = (Math.sin(now / 700 + i) * 50).toFixed(2); });
  if (oneText && change) {
    let s = '';
    for (let i = 0; i < 32; i++) s += (Math.sin(now / 700 + i) * 50).toFixed(2) + (i % 4 === 3 ? '\\n' : '  ');
    oneText.data = s;
  }
}
requestAnimationFrame(frame);
</script>`;

// The floor page traced idle; `variant` '' (the plain floor), 'numbers' (then also while its
// range input is dragged) or 'work' (see FLOOR_HTML).
async function floorTimings(browser, url, variant, query = variant ? variant + '=1' : '') {
  const context = await isolated(browser, { viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.route('**/__fourws-floor.html*', (r) =>
    r.fulfill({ contentType: 'text/html; charset=utf-8', headers: ISOLATION, body: FLOOR_HTML }));
  await page.goto(url + '__fourws-floor.html' + (query ? '?' + query : ''));
  await page.waitForTimeout(3000);
  const trace = await traceMainThread(context, page, () => page.waitForTimeout(frameSeconds * 1000));
  if (variant !== 'numbers') {
    await context.close();
    return trace;
  }
  const dragged = await traceMainThread(context, page, () => dragSlider(page, page.locator('#slider')));
  await context.close();
  return { idle: trace, drag: dragged };
}

const server = await serve(siteDir);
const browser = await chromium.launch({ executablePath: process.env.FOURWS_CHROMIUM || '/usr/bin/chromium', args: CHROMIUM_ARGS });
const report = { chromium: browser.version(), site: siteDir };
try {
  if (doWasm) report.wasm = await wasmTimings(browser, server.url);
  if (pairedBin) report.paired = await pairedTimings(browser, server.url, resolve(pairedBin), pairs);
  if (doFrames) {
    report.frames = await frameTimings(browser, server.url);
  }
  if (doFrames && doFloor) {
    report.frames.floor = await floorTimings(browser, server.url, '');
    report.frames.floorNumbers = await floorTimings(browser, server.url, 'numbers');
    report.frames.floorNumbersOneText = await floorTimings(browser, server.url, 'numbers', 'numbers=one');
    report.frames.floorNumbersDrawn = await floorTimings(browser, server.url, 'numbers', 'numbers=worker&slider=custom');
    report.frames.floorWork = await floorTimings(browser, server.url, 'work');
  }
} finally {
  await browser.close();
  server.close();
}
const text = JSON.stringify(report, null, 2);
if (out) {
  mkdirSync(dirname(resolve(out)), { recursive: true });
  writeFileSync(out, text + '\n');
}
console.log(text);
