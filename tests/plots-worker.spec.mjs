// The live plots drawn in a worker (web/js/plots-host.js, plots-worker.js, plots.js PlotCanvas):
// they show the run's traces, the cursor line under the pointer, draw the same as the page would
// itself, and where canvases cannot go to a worker, or the worker fails, the page draws them.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { blockWorker, grabPlot, grabPng, differsFrom, pixelsOf, workerAndPage } from './helpers/canvas-pixels.mjs';
import { openPage, pauseAndSettle, setRunning } from './helpers/sim-page.mjs';

const YAW = [0x7c, 0xf2, 0x9c]; // --yaw, the single car's yaw-rate trace
const AY = [0xff, 0x9f, 0x5a]; // --ay

/** Pixels of the last grabbed plot within `tol` of an RGB colour. */
function colourCount(page, rgb, tol = 40) {
  return page.evaluate(([r0, g0, b0, t]) => {
    const d = window.plotPixels.data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (Math.abs(d[i] - r0) < t && Math.abs(d[i + 1] - g0) < t && Math.abs(d[i + 2] - b0) < t) n++;
    }
    return n;
  }, [...rgb, tol]);
}

const differs = (page, before, tol) => differsFrom(page, 'plotPixels', before, tol);
const pixels = (page) => pixelsOf(page, 'plotPixels');

/** Steering 3° for 6 s or more (at 4×), so that both traces run across part of the plots; then paused. */
async function aTurn(page, query = '?steer=3&timescale=4') {
  await openPage(page, query);
  await expect.poll(async () => Number(await page.getByTestId('plot-yaw-rate').getAttribute('data-points')), { timeout: 15_000 })
    .toBeGreaterThan(600);
  await pauseAndSettle(page);
}

/** The traces are drawn, and the cursor follows the pointer and goes with it. */
async function tracesAndCursor(page) {
  await grabPlot(page, 0);
  expect(await colourCount(page, YAW), 'yaw-rate trace pixels').toBeGreaterThan(100);
  await grabPlot(page, 1);
  expect(await colourCount(page, AY), 'lateral-acceleration trace pixels').toBeGreaterThan(100);
  const plot = page.getByTestId('plot-yaw-rate').locator('canvas');
  await expect(plot).toHaveCount(1);
  await grabPlot(page, 0);
  const plain = await pixels(page);
  const box = await plot.boundingBox();
  await page.mouse.move(box.x + 80, box.y + box.height / 2);
  await expect.poll(async () => {
    await grabPlot(page, 0);
    return differs(page, plain);
  }, { message: 'the cursor line and values drawn' }).toBeGreaterThan(0.003);
  await page.mouse.move(box.x + box.width / 2, box.y - 60); // off the plot
  await expect.poll(async () => {
    await grabPlot(page, 0);
    return differs(page, plain);
  }, { message: 'the cursor gone with the pointer' }).toBe(0);
}

test('the plots are drawn in a worker: the traces, and a cursor under the pointer', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await aTurn(page);
  expect((await grabPlot(page, 0)).worker, 'drawn in a worker').toBe(true);
  await tracesAndCursor(page);
  // Hiding and showing cars in compare mode: one trace per shown car, in its colour.
  await setRunning(page, true);
  await page.getByTestId('compare').click();
  await expect.poll(async () => Number(await page.getByTestId('plot-yaw-rate').getAttribute('data-points')), { timeout: 15_000 })
    .toBeGreaterThan(600);
  await pauseAndSettle(page);
  await grabPlot(page, 0);
  const car1 = [0xff, 0x4f, 0x8b]; // --neg: car 1, Kl −0.3
  expect(await colourCount(page, car1, 30), 'car 1\'s trace').toBeGreaterThan(50);
  await page.getByTestId('vis-0').click();
  await expect(page.getByTestId('plot-yaw-rate')).toHaveAttribute('data-shown', /^0,/);
  await expect.poll(async () => {
    await grabPlot(page, 0);
    return colourCount(page, car1, 30);
  }, { message: 'car 1 hidden' }).toBeLessThan(5);
  watch.expectClean();
});

test('where canvases cannot go to a worker the page draws the same plots itself', async ({ browser, baseURL }) => {
  const { context, inWorker, onPage } = await workerAndPage(browser, baseURL);
  const watch = await watchPage(onPage, baseURL);
  // The same state in both: paused at the start, a single point (axes, grid and labels only).
  for (const p of [inWorker, onPage]) {
    await openPage(p);
    await pauseAndSettle(p);
    await p.getByTestId('reset').click();
    await pauseAndSettle(p);
  }
  for (const k of [0, 1]) {
    expect((await grabPlot(inWorker, k)).worker).toBe(true);
    const fromWorker = await pixels(inWorker);
    const grab = await grabPlot(onPage, k);
    expect(grab.worker, 'drawn on the page').toBe(false);
    expect(fromWorker.length, 'the same size').toBe(grab.width * grab.height * 4);
    expect(await differs(onPage, fromWorker), `plot ${k}: pixels that differ`).toBeLessThan(0.002);
  }
  await onPage.getByTestId('play').click();
  await expect.poll(async () => Number(await onPage.getByTestId('plot-yaw-rate').getAttribute('data-points'))).toBeGreaterThan(20);
  watch.expectClean();
  await context.close();
});

test('if the plots\' worker fails, the page draws them on fresh canvases and keeps going', async ({ page }) => {
  const warnings = await blockWorker(page, 'plots-worker.js');
  await aTurn(page);
  await expect.poll(async () => (await grabPlot(page, 0)).worker).toBe(false);
  expect(warnings.join('\n')).toContain('the plots worker failed, drawing on the page');
  await tracesAndCursor(page);
});

test('paused, both plots on screen show the last samples (the one whose turn it was not follows on its own)', async ({ page }) => {
  await aTurn(page);
  await page.waitForTimeout(300);
  for (const [k, id] of [[0, 'plot-yaw-rate'], [1, 'plot-lat-accel']]) {
    // What the compositor shows (its text may be antialiased a shade differently: by more than 24
    // in a channel only where the drawing itself differs).
    const shown = await page.getByTestId(id).locator('canvas').screenshot();
    await grabPlot(page, k); // drawn afresh from every sample
    await grabPng(page, shown);
    const differing = await page.evaluate(() => {
      // The element's box may start and end on fractions of a pixel: the screenshot is then a pixel
      // larger, shifted by one; compare at the best of those alignments.
      const c = window.pngPixels, p = window.plotPixels, a = c.data, b = p.data;
      if (c.width < p.width || c.height < p.height || c.width > p.width + 1 || c.height > p.height + 1) return -1;
      let best = Infinity;
      for (let oy = 0; oy <= c.height - p.height; oy++) {
        for (let ox = 0; ox <= c.width - p.width; ox++) {
          let n = 0;
          for (let y = 0; y < p.height; y++) {
            for (let x = 0; x < p.width; x++) {
              const i = ((y + oy) * c.width + x + ox) * 4, j = (y * p.width + x) * 4;
              if (Math.abs(a[i] - b[j]) > 24 || Math.abs(a[i + 1] - b[j + 1]) > 24 || Math.abs(a[i + 2] - b[j + 2]) > 24) n++;
            }
          }
          best = Math.min(best, n);
        }
      }
      return best;
    });
    expect(differing, `${id}: pixels on screen that differ from the latest drawing`).toBe(0);
  }
});

/** Columns of the last grabbed plot that are a vertical line (non-background over 60 % of the height), left to right. */
function lineColumns(page) {
  return page.evaluate(() => {
    const { data: d, width: w, height: h } = window.plotPixels;
    const bg = [d[0], d[1], d[2]];
    const out = [];
    for (let x = 0; x < w; x++) {
      let n = 0;
      for (let y = 0; y < h; y++) {
        const i = 4 * (y * w + x);
        if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 12) n++;
      }
      if (n > 0.6 * h) out.push(x);
    }
    return out;
  });
}

test('the two plots\' time axes span the same pixels, whatever their value axes\' labels take', async ({ page }) => {
  // Regression: each plot sized its value axes to its own labels, so their time axes ended a few
  // pixels apart (yaw rate 0.2 rad/s against 0.5 g): a peak of r and one of ay did not line up.
  await page.setViewportSize({ width: 390, height: 844 });
  await openPage(page, '?preset=saw&compare=1&kls=-0.3,0,0.3,0.19');
  await page.evaluate(() => window.fourws.fastForward(4));
  await pauseAndSettle(page);
  await grabPlot(page, 0);
  const yaw = await lineColumns(page);
  await grabPlot(page, 1);
  const ay = await lineColumns(page);
  expect(yaw.length, 'grid lines found').toBeGreaterThan(3);
  expect([yaw[0], yaw.at(-1)], 'the first and last time grid lines').toEqual([ay[0], ay.at(-1)]);
});
