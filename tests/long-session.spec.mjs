// A long session: one simulated hour in Chromium through the page's own frame update (advance +
// path + plots + readouts + top view: app.js tick, run back to back by window.fourws.fastForward,
// web/js/fast-forward.js, each update at most 0.25 s of simulated time, real frames in between).
// Memory stays bounded — the path and plot buffers at their caps, the JS heap (after a GC) below
// twice its size after the first simulated minute, the wasm memory not growing, the DOM the same
// size — frame time does not grow, the readouts stay sane, and no console error.
import { test, expect } from '@playwright/test';
import { CHROMIUM_ARGS } from '../playwright.config.mjs';
import { watchPage } from './helpers/page-watch.mjs';
import { openPage, simTime, setRunning, readouts, expectSaneReadouts, bannerState, state } from './helpers/sim-page.mjs';

// Precise performance.memory (otherwise Chromium rounds it and updates it rarely).
test.use({
  launchOptions: {
    executablePath: process.env.FOURWS_CHROMIUM || '/usr/bin/chromium',
    args: [...CHROMIUM_ARGS, '--enable-precise-memory-info'],
  },
});

const HOUR_S = 3600;
const CHUNK_S = 60; // simulated seconds per fastForward call (240 updates of 0.25 s)
const TRAIL_CAP = 16384; // web/js/trail.js Trail capacity
const PLOT_CAP = 2001; // web/js/plots.js PlotBuffer: 20 s window at 10 ms + 1

/** After a full GC (DevTools protocol): the JS heap, the wasm memory, the DOM size, the buffers' fill. */
async function measure(page, cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  return page.evaluate(() => ({
    heap: performance.memory.usedJSHeapSize,
    wasm: window.fourws.wasm.memory.buffer.byteLength,
    nodes: document.getElementsByTagName('*').length,
    trail: Number(document.querySelector('[data-testid="top-view"]').dataset.trailPoints),
    plotYaw: Number(document.querySelector('[data-testid="plot-yaw-rate"]').dataset.points),
    plotAy: Number(document.querySelector('[data-testid="plot-lat-accel"]').dataset.points),
    plotTotal: Number(document.querySelector('[data-testid="plot-yaw-rate"]').dataset.pointsTotal),
  }));
}

/**
 * 100 page updates of one 60 Hz frame each (fastForward's timing; the best median of 3 rounds, as
 * the machine may be shared) and the intervals of 100 real frames.
 */
async function frameTimes(page) {
  const rounds = [];
  for (let k = 0; k < 3; k++) rounds.push(await page.evaluate(() => window.fourws.fastForward(100 / 60, { frameS: 1 / 60 })));
  const ff = rounds.reduce((a, b) => (b.medianMs < a.medianMs ? b : a));
  const real = await page.evaluate(() => new Promise((resolve) => {
    const t = [];
    const step = (now) => {
      t.push(now);
      if (t.length <= 100) requestAnimationFrame(step);
      else {
        const d = t.slice(1).map((x, i) => x - t[i]).sort((a, b) => a - b);
        resolve({ median: d[50], p90: d[90] });
      }
    };
    requestAnimationFrame(step);
  }));
  return { tick: ff.medianMs, tickP90: ff.p90Ms, ticks: ff.ticks, frame: real.median, frameP90: real.p90 };
}

test('one simulated hour through the page\'s frame pipeline: bounded memory, steady frame time, sane readouts', async ({ page, baseURL }, testInfo) => {
  test.setTimeout(240_000);
  const wall0 = Date.now();
  const watch = await watchPage(page, baseURL);
  const cdp = await page.context().newCDPSession(page);
  // A steady right turn at 2° (the paper's car at 20 m/s, Kl −0.3), then the sine preset.
  await openPage(page, '?steer=2&kl=-0.3');
  await setRunning(page, true);

  // The first simulated minute: the plot buffer fills, the JIT warms up; the memory baseline.
  const first = await page.evaluate((h) => window.fourws.fastForward(h), CHUNK_S);
  expect(first.advancedS).toBeCloseTo(CHUNK_S, 6);
  expect(first.ticks, 'each update advances at most 0.25 s').toBeGreaterThanOrEqual(CHUNK_S / 0.25);
  const base = await measure(page, cdp);
  console.log('after 1 min:', JSON.stringify(base));
  expect(base.heap).toBeGreaterThan(1e6);

  let worstHeap = base.heap;
  let minutes = 1;
  let wallFF = first.ms;
  // Frame times are compared within one way of driving (the steady turn: minutes 3 and 30; the
  // sine: minutes 33 and 60), each time with the path buffer full (after 3 min: 100 points/s).
  const times = {};
  while ((await simTime(page)) < HOUR_S) {
    if (minutes === 3) expect((await measure(page, cdp)).trail, 'the path buffer is full').toBe(TRAIL_CAP);
    if (minutes === 3 || minutes === 30 || minutes === 33) {
      times[minutes] = await frameTimes(page);
      console.log(`frame times after ${minutes} min:`, JSON.stringify(times[minutes]));
    }
    if (minutes === 30) {
      // Half way: the sine preset steers instead (the slider follows it), so the path changes shape.
      await page.getByTestId('preset').selectOption('sine');
      await expect(page.getByTestId('preset')).toHaveValue('sine');
    }
    const r = await page.evaluate((h) => window.fourws.fastForward(h), CHUNK_S);
    expect(r.advancedS, `minute ${minutes + 1}: the run went on (no pause: ${JSON.stringify(await bannerState(page))})`).toBeCloseTo(CHUNK_S, 6);
    wallFF += r.ms;
    minutes++;
    if (minutes % 10 === 0) {
      const m = await measure(page, cdp);
      worstHeap = Math.max(worstHeap, m.heap);
      console.log(`after ${minutes} min (t = ${(await simTime(page)).toFixed(1)} s):`, JSON.stringify(m));
      expect(m.trail, 'path points within the cap').toBeLessThanOrEqual(TRAIL_CAP);
      expect(m.plotYaw, 'plot points within the cap').toBeLessThanOrEqual(PLOT_CAP);
      expect(m.wasm, 'wasm memory does not grow').toBe(base.wasm);
      expectSaneReadouts(await readouts(page), `after ${minutes} simulated minutes`);
      watch.expectClean(`the page after ${minutes} simulated minutes`);
    }
  }
  const t = await simTime(page);
  expect(t).toBeGreaterThanOrEqual(HOUR_S);
  const end = await measure(page, cdp);
  const last = await frameTimes(page);
  console.log(`after ${minutes} min (t = ${t.toFixed(1)} s):`, JSON.stringify(end), 'frame times', JSON.stringify(last),
    `fastForward wall ${(wallFF / 1000).toFixed(1)} s, test wall ${((Date.now() - wall0) / 1000).toFixed(1)} s`);

  // Bounded buffers, full and no fuller.
  expect(end.trail).toBe(TRAIL_CAP);
  expect(end.plotYaw).toBe(PLOT_CAP);
  expect(end.plotAy).toBe(PLOT_CAP);
  expect(end.plotTotal, 'every sample went through the plot buffer (100 Hz)').toBeGreaterThan(HOUR_S * 100 * 0.99);
  // Memory.
  expect(end.wasm, 'wasm memory.buffer.byteLength constant').toBe(base.wasm);
  expect(end.heap, `JS heap ${end.heap} vs ${base.heap} after the first minute`).toBeLessThan(2 * base.heap);
  expect(worstHeap, 'JS heap at every check').toBeLessThan(2 * base.heap);
  expect(end.nodes, 'no DOM growth').toBeLessThanOrEqual(base.nodes + 5);
  // The run history for the CSV keeps its last 10 minutes only.
  await page.getByTestId('export-menu').click();
  await expect(page.locator('#run-csv-info')).toContainText('60000 samples, 600.00 s');
  await expect(page.locator('#run-csv-info')).toContainText('the last 10 min');
  await page.getByTestId('export-menu').click();
  // Frame time does not grow: an unbounded buffer would multiply it (the path alone would hold
  // 20 times its cap after an hour). The medians are a few 0.1 ms ticks of the page's clock on a
  // shared machine, hence the allowance of half a millisecond on top of twice as long.
  for (const [from, to, what] of [[times[3], times[30], 'steady turn, minute 3 → 30'], [times[33], last, 'sine, minute 33 → 60']]) {
    expect(to.tick, `page update median ${to.tick} ms vs ${from.tick} ms (${what})`).toBeLessThan(2 * from.tick + 0.5);
    expect(to.frame, `real frame interval median ${to.frame} ms vs ${from.frame} ms (${what})`).toBeLessThan(2 * from.frame + 0.5);
  }
  // The state and the readouts after an hour.
  const s = await state(page);
  expect(s.status).toBe(0);
  expect(s.speed_m_s).toBeCloseTo(20, 0);
  expectSaneReadouts(await readouts(page), 'after one simulated hour');
  expect(await page.locator('body').innerText()).not.toContain('NaN');
  await expect(page.locator('#status-banner')).toBeHidden();
  await page.screenshot({ path: testInfo.outputPath('after-one-hour.png') });
  // Reset after an hour: back to the start, buffers emptied.
  await setRunning(page, false);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBe(0);
  expect((await measure(page, cdp)).trail).toBeLessThanOrEqual(1);
  watch.expectClean('the page after one simulated hour');
});
