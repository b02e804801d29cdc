// The simulator in a course page's frame. Regression: the mouse wheel over the top view zoomed it
// (to a dot: "50 m = 1 grid square") and neither the frame nor the course page scrolled, so a
// student scrolling the lecture got stuck on the view. In a frame the wheel now scrolls, and Ctrl
// or ⌘ + wheel (a trackpad's pinch) zooms, as the hint under the view says; alone, the page keeps
// its plain wheel zoom.
import { test, expect } from '@playwright/test';
import { openPage, setRunning } from './helpers/sim-page.mjs';
import { grabTopView } from './helpers/canvas-pixels.mjs';

const HOST = '<!doctype html><meta charset="utf-8"><title>A course page</title><body style="margin:0">' +
  '<p style="height:200px">Lecture 7: four-wheel steering.</p>' +
  '<iframe src="./?steer=2" allow="clipboard-write" style="width:760px;height:600px;border:0"></iframe>' +
  '<p style="height:2000px">Exercises.</p></body>';

/** Canvas pixels bright enough to be the car's body: more when the view is zoomed in. */
async function carPixels(target) {
  await expect(target.getByTestId('top-view')).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await grabTopView(target);
  return target.evaluate(() => {
    const d = window.topViewPixels.data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 170 && d[i + 1] > 170 && d[i + 2] > 170) n++;
    return n;
  });
}

test('in a frame the wheel scrolls the course page and Ctrl + wheel zooms the view', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.route('**/__course.html', (r) => r.fulfill({ contentType: 'text/html; charset=utf-8', body: HOST }));
  await page.goto('./__course.html');
  const frame = page.frames().find((f) => f !== page.mainFrame());
  await expect(frame.getByTestId('play')).toHaveAttribute('data-running', 'true', { timeout: 30_000 });
  await setRunning(frame, false);
  const canvas = frame.getByTestId('top-view');
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  const hint = frame.locator('.view-hint');
  await expect(hint).toHaveText(/^(Ctrl|⌘) \+ wheel or pinch to zoom, drag to pan$/);
  const start = await carPixels(frame);
  expect(start, 'the car is drawn').toBeGreaterThan(300);

  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 300);
  await expect.poll(async () => (await page.evaluate(() => scrollY)) + (await frame.evaluate(() => scrollY)),
    'the wheel scrolled the frame or the course page').toBeGreaterThan(0);
  await expect(hint, 'the hint says how to zoom').toHaveClass(/is-flashing/);
  expect(await carPixels(frame), 'the plain wheel left the view alone').toBe(start);

  const again = await canvas.boundingBox();
  await page.mouse.move(again.x + again.width / 2, again.y + again.height / 2);
  await page.keyboard.down('Control');
  await page.mouse.wheel(0, -300);
  await page.keyboard.up('Control');
  expect(await carPixels(frame), 'Ctrl + wheel zooms in').toBeGreaterThan(1.2 * start);
});

test('alone, the page zooms its view with the plain wheel', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=2');
  await setRunning(page, false);
  const canvas = page.getByTestId('top-view');
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await expect(page.locator('.view-hint')).toHaveText('Wheel or pinch to zoom, drag to pan');
  const start = await carPixels(page);
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, -300);
  expect(await carPixels(page), 'the wheel zooms in').toBeGreaterThan(1.2 * start);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true });

  test('in a frame a one-finger vertical swipe over the view scrolls, not pans', async ({ page }) => {
    await page.route('**/__course.html', (r) => r.fulfill({ contentType: 'text/html; charset=utf-8', body: HOST.replace('width:760px;height:600px', 'width:358px;height:700px') }));
    await page.goto('./__course.html');
    const frame = page.frames().find((f) => f !== page.mainFrame());
    await expect(frame.getByTestId('play')).toHaveAttribute('data-running', 'true', { timeout: 30_000 });
    await setRunning(frame, false);
    const canvas = frame.getByTestId('top-view');
    await expect(canvas).toHaveAttribute('data-camera', 'follow');
    await expect(frame.locator('.view-hint')).toHaveText('Pinch to zoom, two fingers to pan');
    await page.evaluate(() => scrollTo(0, 0));
    await frame.evaluate(() => scrollTo(0, 0));
    const box = await canvas.boundingBox();
    expect(box.y, 'the view is in sight').toBeGreaterThan(0);
    const x = box.x + box.width / 2, y0 = box.y + box.height * 0.7;
    const cdp = await page.context().newCDPSession(page);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: y0, id: 1 }] });
    for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y0 - 15 * k, id: 1 }] });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await expect.poll(async () => (await page.evaluate(() => scrollY)) + (await frame.evaluate(() => scrollY)),
      'the swipe scrolled the frame or the course page').toBeGreaterThan(0);
    await expect(canvas, 'and did not pan the view').toHaveAttribute('data-camera', 'follow');
    // Two fingers still zoom it (touch.spec: the same on the page alone).
    const b2 = await canvas.boundingBox();
    const cx = b2.x + b2.width / 2, cy = b2.y + b2.height / 2;
    const before = await carPixels(frame);
    const at = (gap) => [{ x: cx - gap / 2, y: cy, id: 1 }, { x: cx + gap / 2, y: cy, id: 2 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(40) });
    for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(40 + 12 * k) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    expect(await carPixels(frame), 'spreading two fingers zooms in').toBeGreaterThan(1.2 * before);
    // And two fingers moved together pan it (from "Follow car"; one finger cannot here).
    const pair = (dx) => [{ x: cx - 30 + dx, y: cy, id: 1 }, { x: cx + 30 + dx, y: cy, id: 2 }];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: pair(0) });
    for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: pair(-8 * k) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await expect(canvas, 'two fingers pan the view').toHaveAttribute('data-camera', 'free');
  });
});
