// The top view drawn in a worker (web/js/top-view-host.js, top-view-worker.js): the camera's
// gestures reach it, it draws what the page would draw itself, and where the canvas cannot go to a
// worker, or the worker fails, the page draws the view on its own canvas instead.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { blockWorker, grabPlot, grabTopView, differsFrom, pixelsOf, workerAndPage } from './helpers/canvas-pixels.mjs';
import { openPage, pauseAndSettle } from './helpers/sim-page.mjs';

const canvasOf = (page) => page.getByTestId('top-view');

/** Paused at the start (Reset): the same state, whatever the frames so far. */
async function atStart(page, query = '?compare=1&kls=-0.3,0,0.3,0.19&steer=2') {
  await openPage(page, query);
  await page.waitForTimeout(500);
  await pauseAndSettle(page);
  await page.getByTestId('reset').click();
  await pauseAndSettle(page);
  await expect(canvasOf(page)).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
}

const differs = (page, before, tol) => differsFrom(page, 'topViewPixels', before, tol);
const pixels = (page) => pixelsOf(page, 'topViewPixels');

/** Wheel, drag, arrow keys and double-click on the canvas, checked through data-camera and the pixels. */
async function cameraGestures(page) {
  const canvas = canvasOf(page);
  await expect(canvas).toHaveAttribute('data-camera', 'follow');
  await grabTopView(page);
  const start = await pixels(page);
  const box = await canvas.boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  // The wheel zooms (out: four cars side by side already fill the view as far as "follow" zooms in).
  await page.mouse.move(cx, cy);
  await page.mouse.wheel(0, 400);
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await grabTopView(page);
  expect(await differs(page, start), 'the zoomed view differs').toBeGreaterThan(0.02);
  await expect(canvas).toHaveAttribute('data-camera', 'follow');
  const zoomed = await pixels(page);
  // A drag pans, leaving "follow" for "free" (the buttons say so).
  await page.mouse.down();
  await page.mouse.move(cx + 120, cy + 40, { steps: 5 });
  await page.mouse.up();
  await expect(canvas).toHaveAttribute('data-camera', 'free');
  await expect(page.getByTestId('camera-follow')).toHaveAttribute('aria-pressed', 'false');
  await grabTopView(page);
  expect(await differs(page, zoomed), 'the panned view differs').toBeGreaterThan(0.01);
  // A double-click follows the cars again: the view eases back to the zoomed one.
  await canvas.dblclick({ position: { x: box.width / 2, y: box.height / 2 } });
  await expect(canvas).toHaveAttribute('data-camera', 'follow');
  await expect(page.getByTestId('camera-follow')).toHaveAttribute('aria-pressed', 'true');
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await grabTopView(page);
  expect(await differs(page, zoomed), 'back on the cars').toBeLessThan(0.002);
  // The arrow keys pan where the canvas has the focus: → shows what is to the right, the same
  // view as dragging the ground 40 px to the left.
  await canvas.focus();
  await page.keyboard.press('ArrowRight');
  await expect(canvas).toHaveAttribute('data-camera', 'free');
  await grabTopView(page);
  expect(await differs(page, zoomed), 'the view moved').toBeGreaterThan(0.005);
  const byKey = await pixels(page);
  await canvas.dblclick({ position: { x: box.width / 2, y: box.height / 2 } });
  await expect(canvas).toHaveAttribute('data-camera', 'follow');
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await page.mouse.move(cx, cy);
  await page.mouse.down();
  await page.mouse.move(cx - 40, cy, { steps: 4 });
  await page.mouse.up();
  await expect(canvas).toHaveAttribute('data-camera', 'free');
  await grabTopView(page);
  expect(await differs(page, byKey), 'the arrow pans as the drag does').toBeLessThan(0.002);
  // ↑ then ↓ (Shift: four steps each way) comes back to the same view, and the page did not scroll.
  const scrollY = await page.evaluate(() => window.scrollY);
  await canvas.focus();
  await page.keyboard.press('Shift+ArrowUp');
  await page.keyboard.press('Shift+ArrowDown');
  await grabTopView(page);
  expect(await differs(page, byKey), 'up and down again').toBeLessThan(0.002);
  expect(await page.evaluate(() => window.scrollY)).toBe(scrollY);
  await canvas.dblclick({ position: { x: box.width / 2, y: box.height / 2 } });
  await expect(canvas).toHaveAttribute('data-camera', 'follow');
}

test('the top view is drawn in a worker, and the camera answers the wheel, a drag, the arrow keys and a double-click', async ({ page, baseURL }) => {
  test.setTimeout(120_000); // each gesture waits for the view to settle (slowest where the page draws it)
  const watch = await watchPage(page, baseURL);
  await atStart(page);
  expect((await grabTopView(page)).worker, 'drawn in a worker').toBe(true);
  await cameraGestures(page);
  watch.expectClean();
});

test('where the canvas cannot go to a worker the page draws the same view itself', async ({ browser, baseURL }) => {
  test.setTimeout(120_000); // each gesture waits for the view to settle (slowest where the page draws it)
  const { context, inWorker, onPage } = await workerAndPage(browser, baseURL);
  const watch = await watchPage(onPage, baseURL);
  await atStart(inWorker);
  await atStart(onPage);
  expect((await grabTopView(inWorker)).worker).toBe(true);
  const grab = await grabTopView(onPage);
  expect(grab.worker, 'drawn on the page').toBe(false);
  const fromWorker = await pixels(inWorker);
  expect(fromWorker.length, 'the same size').toBe(grab.width * grab.height * 4);
  // The same drawing; text may be rasterised a shade differently in a worker.
  expect(await differs(onPage, fromWorker), 'pixels that differ').toBeLessThan(0.002);
  await cameraGestures(onPage);
  watch.expectClean();
  await context.close();
});

test('if the top view\'s worker fails, the page draws on a fresh canvas and keeps going', async ({ page }) => {
  test.setTimeout(120_000); // each gesture waits for the view to settle (slowest where the page draws it)
  const warnings = await blockWorker(page, 'top-view-worker.js');
  await atStart(page);
  await expect.poll(async () => (await grabTopView(page)).worker).toBe(false);
  expect(warnings.join('\n')).toContain('the top view worker failed, drawing on the page');
  await expect(canvasOf(page)).toHaveCount(1);
  // Drawn: the ground and the four cars' colours are there.
  const share = await page.evaluate(() => {
    const d = window.topViewPixels.data;
    let lit = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 200) lit++;
    return lit / (d.length / 4);
  });
  expect(share, 'something bright drawn (cars, legend, text)').toBeGreaterThan(0.002);
  await cameraGestures(page);
  // The run goes on, drawn on the page.
  await page.getByTestId('play').click();
  await expect.poll(async () => Number(await canvasOf(page).getAttribute('data-trail-points')), { timeout: 10_000 })
    .toBeGreaterThan(5);
});

test('the view and the plots keep to their canvases\' sizes at the screen\'s pixel density when the window changes', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ baseURL, viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const watch = await watchPage(page, baseURL);
  await atStart(page);
  // The top view and both plots (plots-host.js: the same measuring).
  const fits = async () => {
    const out = [];
    for (const [grab, el] of [[grabTopView, canvasOf(page)], [(p) => grabPlot(p, 0), page.getByTestId('plot-yaw-rate').locator('canvas')],
      [(p) => grabPlot(p, 1), page.getByTestId('plot-lat-accel').locator('canvas')]]) {
      const g = await grab(page);
      const b = await el.boundingBox();
      if (!(Math.abs(g.width - 2 * b.width) <= 2 && Math.abs(g.height - 2 * b.height) <= 2)) out.push(`${g.width}×${g.height} for ${b.width}×${b.height} CSS px`);
    }
    return out.length ? out.join('; ') : 'fits';
  };
  await expect.poll(fits).toBe('fits');
  const before = (await grabTopView(page)).width;
  await page.setViewportSize({ width: 1000, height: 760 });
  await expect.poll(fits, { message: 'the view redrawn at its new size' }).toBe('fits');
  expect((await grabTopView(page)).width).toBeLessThan(before);
  // Drawn at that size: the cars and the text are there, not a blank or stretched frame.
  const lit = await page.evaluate(() => {
    const d = window.topViewPixels.data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 200) n++;
    return n / (d.length / 4);
  });
  expect(lit).toBeGreaterThan(0.002);
  watch.expectClean();
  await context.close();
});

test('a worker failing mid-run: the page goes on drawing the cars where they are, from the paths it kept', async ({ page }) => {
  await openPage(page, '?steer=3&timescale=4');
  await page.waitForTimeout(1500);
  await pauseAndSettle(page);
  await expect(canvasOf(page)).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  expect((await grabTopView(page)).worker).toBe(true);
  const before = await pixels(page);
  const worker = page.workers().find((w) => w.url().endsWith('/js/top-view-worker.js'));
  expect(worker, 'the top view worker').toBeTruthy();
  await worker.evaluate(() => {
    self.onmessage = () => {
      throw new Error('a failure injected by the test');
    };
  });
  await page.getByTestId('camera-follow').click(); // a message to the worker: it fails
  await expect.poll(async () => (await grabTopView(page)).worker, { message: 'drawn on the page' }).toBe(false);
  await expect(canvasOf(page)).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await grabTopView(page);
  expect(await differs(page, before), 'the same view, drawn on the page').toBeLessThan(0.002);
});
