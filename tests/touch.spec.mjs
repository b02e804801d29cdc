// Touch on a phone (real touch input through Chromium's pipeline, CDP Input.dispatchTouchEvent):
// spreading two fingers on the top view zooms in and pinching them zooms out; one finger pans
// (leaving "Follow car"); neither scrolls the page meanwhile. No test touched the view before:
// the hint under it says "pinch to zoom", and a phone is where a student meets it.
import { test, expect } from '@playwright/test';
import { grabTopView } from './helpers/canvas-pixels.mjs';
import { openPage, pauseAndSettle } from './helpers/sim-page.mjs';

test.use({ viewport: { width: 390, height: 750 }, hasTouch: true });

/** Canvas pixels bright enough to be the car's body (the ground, the grid and the path are dark or coloured). */
function brightPixels(page) {
  return page.evaluate(() => {
    const d = window.topViewPixels.data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i] > 170 && d[i + 1] > 170 && d[i + 2] > 170) n++;
    return n;
  });
}

/** Two fingers on the canvas's centre, from `from` px apart to `to` px apart (horizontally). */
async function pinch(cdp, cx, cy, from, to) {
  const at = (gap) => [{ x: cx - gap / 2, y: cy, id: 1 }, { x: cx + gap / 2, y: cy, id: 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(from) });
  for (let k = 1; k <= 10; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(from + ((to - from) * k) / 10) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

test('on a phone, two fingers zoom the top view in and out, one finger pans it, and the page does not scroll', async ({ page }) => {
  test.setTimeout(60_000);
  await openPage(page, '');
  await pauseAndSettle(page);
  await page.getByTestId('reset').click();
  await pauseAndSettle(page);
  const canvas = page.getByTestId('top-view');
  await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
  await canvas.scrollIntoViewIfNeeded();
  const scrollY = await page.evaluate(() => scrollY);
  const box = await canvas.boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  const cdp = await page.context().newCDPSession(page);
  const settled = async () => {
    await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
    await grabTopView(page);
    return brightPixels(page);
  };
  const start = await settled();
  expect(start, 'the car is drawn').toBeGreaterThan(500);

  await pinch(cdp, cx, cy, 40, 160); // fingers apart: 4× closer
  const zoomedIn = await settled();
  expect(zoomedIn, 'spreading the fingers draws the car larger').toBeGreaterThan(2 * start);
  await expect(canvas, 'the camera still follows the car').toHaveAttribute('data-camera', 'follow');

  await pinch(cdp, cx, cy, 160, 40); // and back together
  const zoomedOut = await settled();
  expect(zoomedOut, 'pinching them draws it smaller again').toBeLessThan(zoomedIn / 2);

  // One finger pans: the camera leaves "follow", and the car moves on the canvas.
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: cx, y: cy, id: 1 }] });
  for (let k = 1; k <= 8; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: cx, y: cy - 15 * k, id: 1 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await expect(canvas).toHaveAttribute('data-camera', 'free');
  await expect(page.getByTestId('camera-follow')).toHaveAttribute('aria-pressed', 'false');
  expect(await page.evaluate(() => scrollY), 'a finger on the view pans it, not the page').toBe(scrollY);
  await cdp.detach();
});
