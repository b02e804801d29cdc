#!/usr/bin/env node
// Writes bench/results/bench.md and bench/results/bench.json from the pieces scripts/bench.sh
// collected in one run: the machine, native rounds (examples/bench_native.rs --json), browser
// rounds (bench/wasm-bench.mjs: the release wasm in Chromium, and the page's frame times), the
// wasm's size. Native and wasm rounds were interleaved; each row pools its rounds' samples.
//
//   node bench/report.mjs DIR      (DIR holds machine.json, native-*.json, browser-*.json, size.json)
import { readdirSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { median } from './stats.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const dir = resolve(process.argv[2] || join(root, '.cache', 'bench'));
const outDir = join(root, 'bench', 'results');
const read = (f) => JSON.parse(readFileSync(join(dir, f), 'utf8'));
const files = readdirSync(dir);
const machine = read('machine.json');
const size = read('size.json');
const natives = files.filter((f) => /^native-\d+\.json$/.test(f)).sort().map(read);
const browsers = files.filter((f) => /^browser-\d+\.json$/.test(f)).sort().map(read);
const frames = files.includes('frames.json') ? read('frames.json').frames : null;
const paired = files.includes('paired.json') ? read('paired.json').paired : null;
const commonroad = files.includes('commonroad.txt') ? readFileSync(join(dir, 'commonroad.txt'), 'utf8').trim() : null;

const pool = (rounds, pick) => {
  const all = [];
  let meta = null;
  for (const r of rounds) {
    const row = pick(r);
    if (!row) continue;
    all.push(...row.s_all);
    meta = meta || row;
  }
  return all.length ? { ...meta, s_all: all, s_median: median(all), s_min: Math.min(...all) } : null;
};

// Rows measured on both sides: the same fourws_core::workloads code.
const ROWS = [
  ['evaluate', 'one derivative evaluation (full model, 5×5 solve)', 'ns per evaluation'],
  ['rk4_step', 'one library RK4 step of 1 ms (4 evaluations, outputs)', 'ns per step'],
  ['ramp_rk4', '10 s ramp, RK4 at 1 ms, every sample (10 001)', 'ms per run'],
  ['ramp_dopri5', '10 s ramp, Dormand–Prince rtol = atol = 1e-6, landing on 10 ms outputs', 'ms per run'],
  ['ramp_dense', '10 s ramp, Dormand–Prince rtol = atol = 1e-8, dense output every 10 ms (the page\'s experiments)', 'ms per run'],
  ['experiment3_dense', 'the page\'s experiment: ramp × 3 Kl, dense Dormand–Prince, core only', 'ms per run'],
  ['experiment3_rk4', 'the same with RK4 at 1 ms (the CLI\'s `fourws figures`)', 'ms per run'],
];
const rows = ROWS.map(([key, what, unit]) => {
  const n = pool(natives, (r) => r.rows[key]);
  const w = pool(browsers, (r) => r.wasm && r.wasm.rows[key]);
  const scale = unit.startsWith('ns') ? (row) => (row.s_median / row.per_call) * 1e9 : (row) => row.s_median * 1e3;
  const scaleMin = unit.startsWith('ns') ? (row) => (row.s_min / row.per_call) * 1e9 : (row) => row.s_min * 1e3;
  return {
    key, what, unit,
    native: n && { median: scale(n), min: scaleMin(n), cpu_median_s: n.cpu_s_median, samples: n.s_all.length, evaluations: n.evaluations, accepted: n.accepted, rejected: n.rejected },
    wasm: w && { median: scale(w), min: scaleMin(w), samples: w.s_all.length, evaluations: w.evaluations, accepted: w.accepted, rejected: w.rejected },
    ratio: n && w ? w.s_median / n.s_median : NaN,
    ratio_min: n && w ? w.s_min / n.s_min : NaN,
    paired: paired && paired.rows[key] ? {
      pairs: paired.rows[key].pairs, ratio_median: paired.rows[key].ratio_median,
      ratio_q1: paired.rows[key].ratio_q1, ratio_q3: paired.rows[key].ratio_q3,
    } : null,
  };
});
const api = {};
for (const key of ['runExperiment_3cars_dense', 'runExperiment_3calls_dense', 'runExperiment_3cars_rk4']) {
  const r = pool(browsers, (b) => b.wasm && b.wasm.api[key]);
  if (r) api[key] = { median_ms: r.s_median * 1e3, min_ms: r.s_min * 1e3, samples: r.s_all.length };
}
const chromium = browsers.find((b) => b.chromium)?.chromium || '';

// Targets.
const ratioRows = rows.filter((r) => Number.isFinite(r.ratio));
const worstRatio = ratioRows.reduce((a, r) => (r.ratio > a.ratio ? r : a), { ratio: -Infinity });
const pairedRows = rows.filter((r) => r.paired && Number.isFinite(r.paired.ratio_median));
const worstPaired = pairedRows.reduce((a, r) => (r.paired.ratio_median > a.paired.ratio_median ? r : a), { paired: { ratio_median: -Infinity } });
const expMs = api.runExperiment_3cars_dense?.median_ms;
const expCallsMs = api.runExperiment_3calls_dense?.median_ms;
const frameModesAll = frames ? frames.modes : {};
// 'startup' (the first seconds after load, V8 still settling) is shown but not judged.
const frameModes = Object.fromEntries(Object.entries(frameModesAll).filter(([m]) => m !== 'startup'));
const worstFrame = Object.entries(frameModes).reduce((a, [mode, f]) => (f.p99Ms > a.p99 ? { mode, p99: f.p99Ms } : a), { mode: '', p99: -Infinity });
// The whole main-frame task in thread CPU time (Chrome's trace): what the target is judged on, as
// it holds all of the frame's main-thread work, the canvas raster at commit included.
const traced = Object.entries(frameModes).filter(([, f]) => f.trace && f.trace.frameTask);
const worstTask = traced.reduce((a, [mode, f]) => (f.trace.frameTask.p99Ms > a.p99 ? { mode, p99: f.trace.frameTask.p99Ms } : a), { mode: '', p99: -Infinity });
const targets = [
  {
    target: 'wasm within 1.5× of native (every shared row)',
    value: (pairedRows.length
      ? `paired calls (the median of each row's wasm/native ratios of calls made moments apart): worst ${worstPaired.key}: ` +
        `${fmt(worstPaired.paired.ratio_median, 2)}× (geometric mean ${fmt(geomean(pairedRows.map((r) => r.paired.ratio_median)), 2)}×); `
      : 'paired calls not measured; ') +
      `the rounds' pooled medians: worst ${worstRatio.key}: ${fmt(worstRatio.ratio, 2)}× (geometric mean ${fmt(geomean(ratioRows.map((r) => r.ratio)), 2)}×)`,
    // Judged on the paired ratios when measured: separate rounds see different loads.
    met: pairedRows.length > 0
      ? pairedRows.length === ratioRows.length && pairedRows.every((r) => r.paired.ratio_median <= 1.5)
      : ratioRows.length > 0 && ratioRows.every((r) => r.ratio <= 1.5),
  },
  {
    target: 'the 10 s experiment for three vehicles in under 16 ms in Chromium (runExperiment)',
    value: `${fmt(expMs, 1)} ms in one call, ${fmt(expCallsMs, 1)} ms as the page calls it (one call per car)`,
    met: Math.max(expMs, expCallsMs) < 16,
  },
  {
    target: 'per-frame main-thread work under 2 ms at the 99th percentile, four vehicles (60 fps, every prediction mode, after the startup)',
    value: frames
      ? 'whole main-frame task, thread CPU time: ' + (traced.length ? traced.map(([m, f]) => `${m} p99 ${fmt(f.trace.frameTask.p99Ms, 2)} ms`).join(', ') : 'not traced') +
        '; the frame callback alone, wall clock: ' + Object.entries(frameModes).map(([m, f]) => `${m} p99 ${fmt(f.p99Ms, 2)} ms`).join(', ') +
        (frames.floor && frames.floor.frameTask ? `. For scale, the floor (a frame that only posts one message to a drawing worker), traced alike: p99 ${fmt(frames.floor.frameTask.p99Ms, 2)} ms` : '') +
        (frames.floorNumbers ? `; the floor with the numbers (the same and 32 numbers changed at 20 Hz, nothing else): p99 ${fmt(frames.floorNumbers.idle.frameTask.p99Ms, 2)} ms, ${fmt(frames.floorNumbers.drag.frameTask.p99Ms, 2)} ms while a range input is dragged` : '') +
        (frames.floorWork && frames.floorWork.callback ? `; the same fixed 1 ms of work every frame: callback median ${fmt(frames.floorWork.callback.medianMs, 2)} ms, p99 ${fmt(frames.floorWork.callback.p99Ms, 2)} ms` : '')
      : 'not measured',
    met: frames ? traced.length === Object.keys(frameModes).length && worstTask.p99 < 2 && worstFrame.p99 < 2 : false,
  },
  {
    target: 'release wasm under 60 KB gzipped',
    value: `${size.gzip} bytes gzip -9 (${fmt(size.gzip / 1024, 1)} KiB), ${size.raw} bytes raw`,
    met: size.gzip < 60000,
  },
];

function fmt(x, d = 2) {
  if (!Number.isFinite(x)) return '—';
  return x.toLocaleString('en-GB', { minimumFractionDigits: d, maximumFractionDigits: d });
}
function geomean(v) {
  return v.length ? Math.exp(v.reduce((a, x) => a + Math.log(x), 0) / v.length) : NaN;
}

const json = {
  generated: new Date().toISOString(),
  machine,
  chromium,
  rounds: { native: natives.length, browser: browsers.length },
  rows,
  runExperiment: api,
  frames,
  size,
  targets,
  commonroad: commonroad || null,
};
mkdirSync(outDir, { recursive: true });
writeFileSync(join(outDir, 'bench.json'), JSON.stringify(json, null, 2) + '\n');

const L = [];
L.push('# fourws performance: native, in Chromium, per frame, size');
L.push('');
L.push(`Generated by \`npm run bench\` (scripts/bench.sh) on ${machine.date} (UTC). One run: the native and the wasm rounds were interleaved on the same machine (${natives.length} + ${browsers.length} rounds).`);
L.push('');
L.push(`* **Machine:** ${machine.cpu}, ${machine.cores} logical cores, ${machine.os}; load average ${machine.load_before} before, ${machine.load_after} after (a shared machine: others may be compiling).`);
L.push(`* **Versions:** ${machine.rustc}; Node ${machine.node}; Chromium ${chromium} (headless, Playwright ${machine.playwright}); wasm-bindgen ${machine.wasm_bindgen}; wasm-opt ${machine.wasm_opt}.`);
L.push('* **Build:** native `cargo --release` (LTO, codegen-units = 1, x86-64 baseline); wasm: the release build of scripts/build.sh (the same profile, `wasm-opt -O3`), served from dist/.');
L.push('* **Statistic:** each row pools every round\'s timed calls (native: after one warm-up call; wasm: after at least 400 ms of warm-up calls, so that V8 has swapped in its optimised code); median and fastest. Native times are wall clock (`Instant`), wasm times `performance.now()` around each call in a cross-origin-isolated page (5 µs resolution). *wasm / native* divides the medians (the fastest calls in brackets). This is a shared virtual machine: its speed varies by up to 2× from minute to minute with the other sessions\' load, which the medians absorb only in part. *Paired* times each row again as pairs of calls, one native (`bench_native --serve`) and one wasm, made one straight after the other (alternating which goes first): the median of the pairs\' ratios (quartiles in brackets) compares the two under the same load, and is what the target is judged on.');
L.push('');
L.push('## Native and wasm, the same code (fourws_core::workloads)');
L.push('');
L.push('| measurement | unit | native median | native fastest | wasm median | wasm fastest | wasm / native | paired wasm / native | evaluations | steps (rejected) |');
L.push('|---|---|---:|---:|---:|---:|---:|---:|---:|---:|');
for (const r of rows) {
  const d = r.unit.startsWith('ns') ? 0 : 2;
  const steps = r.native && r.native.accepted ? `${r.native.accepted} (${r.native.rejected})` : '';
  L.push(`| ${r.what} | ${r.unit} | ${fmt(r.native?.median, d)} | ${fmt(r.native?.min, d)} | ${fmt(r.wasm?.median, d)} | ${fmt(r.wasm?.min, d)} | ${fmt(r.ratio, 2)} (${fmt(r.ratio_min, 2)}) | ${r.paired ? `${fmt(r.paired.ratio_median, 2)} (${fmt(r.paired.ratio_q1, 2)}–${fmt(r.paired.ratio_q3, 2)}), ${r.paired.pairs} pairs` : '—'} | ${r.native?.evaluations ?? ''} | ${steps} |`);
}
L.push('');
L.push('## The experiments page\'s call, in Chromium');
L.push('');
L.push('`runExperiment` as the page calls it: the ramp for Kl = −0.3, 0, +0.3, 10 s at 20 m/s, a sample every 10 ms, all 41 channels returned as a Float64Array (serde-free settings in, 3 × 1001 × 41 numbers out).');
L.push('');
L.push('| call | median, ms | fastest, ms |');
L.push('|---|---:|---:|');
const apiNames = {
  runExperiment_3cars_dense: 'one call, three cars (dense Dormand–Prince, the default)',
  runExperiment_3calls_dense: 'one call per car, as web/js/experiments/compute.js does',
  runExperiment_3cars_rk4: 'one call, three cars, `method: \'rk4\'` (RK4 at 1 ms, as the CLI)',
};
for (const [k, v] of Object.entries(api)) L.push(`| ${apiNames[k] || k} | ${fmt(v.median_ms, 2)} | ${fmt(v.min_ms, 2)} |`);
L.push('');
if (frames) {
  L.push(`## Per frame, main thread: compare mode with ${frames.vehicles} cars at 60 fps`);
  L.push('');
  L.push(`The main page (\`?compare=1&kls=-0.3,0,0.3,0.19\`, 1280 × 900) running for ${frames.seconds} s per mode; the page times its frame callback\'s work with performance.now() (web/js/frame-stats.js: the wasm call and reading its samples, the prediction, the top view (posting its frame to the worker that draws it), the plots, the rest). *drag*: the steering slider dragged back and forth the whole time, so the prediction is recomputed every frame, as when a user steers; *always*: the prediction toggle on "Always"; *off*: prediction switched off; these three from 20 s after load on. *startup*: the first ${frames.seconds} s after load (prediction "Always"), while V8 still compiles and settles the page's code; on this machine the wasm call's time swells then (up to ~3 ms in one frame of ten), and later comes and goes in bursts with the machine's other load.`);
  L.push('');
  L.push('| prediction | frames | median, ms | p99, ms | max, ms | physics p99 | prediction p99 | top view p99 | plots p99 |');
  L.push('|---|---:|---:|---:|---:|---:|---:|---:|---:|');
  for (const [m, f] of Object.entries(frameModesAll)) {
    const p = f.parts || {};
    L.push(`| ${m} | ${f.frames} | ${fmt(f.medianMs, 3)} | ${fmt(f.p99Ms, 3)} | ${fmt(f.maxMs, 2)} | ${fmt(p.physics?.p99Ms, 3)} | ${fmt(p.prediction?.p99Ms, 3)} | ${fmt(p.view?.p99Ms, 3)} | ${fmt(p.plots?.p99Ms, 3)} |`);
  }
  L.push('');
  if (traced.length) {
    L.push('### The whole frame as Chrome accounts it (thread CPU time)');
    L.push('');
    L.push(`The same modes again for ${frames.seconds} s each under Chrome's tracing (CDP, categories toplevel, devtools.timeline, cc; it adds 10–20 % to the page's own work), timed in the renderer main thread's CPU time, so that what the OS gives to other processes on this shared 2-core machine is not counted. *main-frame task*: all of a frame's main-thread work (the frame callback above, style, layout, paint, and the commit, where a canvas drawn on the page without GPU raster, as in this headless Chromium, would rasterise its strokes: the page's canvases are drawn in workers); *commit*: that last part alone; *busy*: the main thread's total work per second, input events and timers included; *workers*: the same for the page's workers together (the top view's, the plots' and the prediction's drawing and computing, on their own threads).`);
    L.push('');
    L.push('| prediction | frames | main-frame task median, ms | p99, ms | frame callback median, ms | p99, ms | commit median, ms | p99, ms | busy, ms per s | workers, ms per s |');
    L.push('|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
    const row = (name, t) => `| ${name} | ${t.frameTask.n} | ${fmt(t.frameTask.medianMs, 3)} | ${fmt(t.frameTask.p99Ms, 3)} | ${fmt(t.callback.medianMs, 3)} | ${fmt(t.callback.p99Ms, 3)} | ${fmt(t.commit.medianMs, 3)} | ${fmt(t.commit.p99Ms, 3)} | ${fmt(t.busyMsPerS, 0)} | ${fmt(t.workersBusyMsPerS, 0)} |`;
    for (const [m, f] of traced) L.push(row(m, f.trace));
    const fl = frames.floor;
    if (fl && fl.frameTask) {
      L.push(row('*floor*', fl));
      const fn = frames.floorNumbers;
      if (fn) L.push(row('*floor with the numbers*', fn.idle), row('*the same, a slider dragged*', fn.drag));
      const f1 = frames.floorNumbersOneText, fd = frames.floorNumbersDrawn;
      if (f1) L.push(row('*the numbers as one text node*', f1.idle), row('*the same, a slider dragged*', f1.drag));
      if (fd) L.push(row('*the numbers drawn by the worker*', fd.idle), row('*the same, a role="slider" element dragged*', fd.drag));
      const fw = frames.floorWork;
      if (fw && fw.frameTask) L.push(row('*floor with 1 ms of fixed work*', fw));
      L.push('');
      L.push('*floor*: not the page, but the least a frame costs here, for scale: a page whose frame callback only posts a copy of a 16 KB Float64Array to a worker that draws four cars and their trails on an OffscreenCanvas (bench/wasm-bench.mjs, FLOOR_HTML): no DOM change, no wasm, traced alike. A page that moved all of its work off the main thread would still measure about this.');
      if (fn) {
        L.push('');
        L.push('*floor with the numbers*: the same page with only what any page showing four cars\' values live as text must add: 32 numbers and a time, each in a fixed-size box laid out alone, in a region painted apart on its own layer (as the page\'s readouts), changed every third frame (20 Hz, as the readouts while the cars turn); then the same while a range input on it is dragged, its value shown as text. No wasm, no physics, no plots.');
      }
      if (f1 || fd) {
        L.push('');
        L.push('*the numbers as one text node*: the same 32 numbers written into one text node (eight lines of a <pre>) instead of 32 boxes. *the numbers drawn by the worker*: the same numbers posted with the frame and drawn by the worker on its canvas, no text on the page; its slider an element with role="slider" whose thumb moves by a transform, instead of a range input. Where the numbers\' cost lies: in the number of text boxes changed, and in the range input\'s own repaint.');
      }
      if (fw && fw.frameTask) {
        L.push('');
        L.push(`*floor with 1 ms of fixed work*: the plain floor, its frame callback also doing the same arithmetic every frame (a loop sized at load to take about 1 ms). The work never changes, so its callback\'s p99 over its median (${fmt(fw.callback.p99Ms / fw.callback.medianMs, 2)}×) is this machine\'s own spread at that length of work, in thread CPU time: the part of any p99 that no page\'s code removes.`);
      }
    }
    L.push('');
  }
}
L.push('## Size of the release wasm');
L.push('');
L.push(`dist/pkg/fourws_wasm_bg.wasm: **${size.raw.toLocaleString('en-GB')} bytes raw, ${size.gzip.toLocaleString('en-GB')} bytes gzip -9** (${fmt(size.gzip / 1024, 1)} KiB); its JS glue fourws_wasm.js ${size.js_raw.toLocaleString('en-GB')} bytes (${size.js_gzip.toLocaleString('en-GB')} gzipped).`);
L.push('');
L.push('## Targets');
L.push('');
L.push('| target | measured | met |');
L.push('|---|---|---|');
for (const t of targets) L.push(`| ${t.target} | ${t.value} | ${t.met ? 'met' : '**not met**'} |`);
L.push('');
if (commonroad) {
  L.push('## CommonRoad comparison');
  L.push('');
  L.push(commonroad);
  L.push('');
}
L.push('Timings on a shared 2-core machine vary by ±10–20 % between runs; ratios between rows of one run are steadier than absolute times. The criterion benches (crates/fourws-core/benches/step.rs) run with `npm run bench -- --criterion`.');
writeFileSync(join(outDir, 'bench.md'), L.join('\n') + '\n');
console.log(L.join('\n'));
