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

test.describe('a finger that lands on a slider', () => {
  test.use({ isMobile: true });

  /** One finger from (x, y), moved 10 times by (dx, dy), then lifted. */
  async function swipe(cdp, x, y, dx, dy) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y, id: 1 }] });
    for (let k = 1; k <= 10; k++) {
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + dx * k, y: y + dy * k, id: 1 }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  }

  test('scrolling the page past it leaves it (and a running preset) alone; a sideways drag or a tap sets it', async ({ page }) => {
    // Regression: on a phone the sliders span the screen, and a swipe up the page that began on
    // one moved its thumb to the finger (Kl 0 → 0.63) and, on the steer, ended the preset.
    test.setTimeout(60_000);
    await openPage(page, '?preset=sine');
    const kl = page.getByTestId('kl');
    const steer = page.getByTestId('steer');
    const klNow = async () => Number(await kl.inputValue());
    const cdp = await page.context().newCDPSession(page);
    for (const [slider, what] of [[kl, 'Kl'], [steer, 'steer']]) {
      await slider.scrollIntoViewIfNeeded();
      const y0 = await page.evaluate(() => scrollY);
      const box = await slider.boundingBox();
      await swipe(cdp, box.x + box.width * 0.8, box.y + box.height / 2, 0, -20);
      await expect.poll(() => page.evaluate(() => scrollY), `${what}: the swipe scrolls the page`).toBeGreaterThan(y0 + 50);
      await expect(kl, `${what}: Kl stays`).toHaveValue('0');
      await expect(page.getByTestId('preset'), `${what}: the preset runs on`).toHaveValue('sine');
    }
    await expect.poll(() => page.url(), 'nothing was applied').not.toContain('kl=');
    // A sideways drag from 80 % of the track to 37 %: Kl follows the finger.
    await kl.scrollIntoViewIfNeeded();
    let box = await kl.boundingBox();
    await swipe(cdp, box.x + box.width * 0.8, box.y + box.height / 2, -box.width * 0.043, 0);
    await expect.poll(klNow).toBeLessThan(-0.1);
    expect(await klNow()).toBeGreaterThan(-0.5);
    await expect.poll(() => page.url(), 'and the car has it').toMatch(/kl=-0\.[1-4]/);
    // A tap where the finger lands sets it there, as the browser's own slider does.
    box = await kl.boundingBox();
    await swipe(cdp, box.x + box.width * 0.9, box.y + box.height / 2, 0, 0);
    await expect.poll(klNow).toBeGreaterThan(0.6);
    // A sideways drag on the steer hands it to the user: the preset gives way to manual steering.
    await steer.scrollIntoViewIfNeeded();
    box = await steer.boundingBox();
    await swipe(cdp, box.x + box.width * 0.5, box.y + box.height / 2, box.width * 0.02, 0);
    await expect(page.getByTestId('preset')).toHaveValue('manual');
    await cdp.detach();
  });

  test('on the experiments page too: a swipe up the page leaves the speed, a sideways drag sets it', async ({ page }) => {
    await page.goto('./experiments.html');
    const speed = page.getByTestId('exp-speed');
    await expect(speed).toBeEnabled({ timeout: 30_000 });
    await speed.scrollIntoViewIfNeeded();
    const y0 = await page.evaluate(() => scrollY);
    const box = await speed.boundingBox();
    const cdp = await page.context().newCDPSession(page);
    await swipe(cdp, box.x + box.width * 0.9, box.y + box.height / 2, 0, -20);
    await expect.poll(() => page.evaluate(() => scrollY), 'the swipe scrolls the page').toBeGreaterThan(y0 + 50);
    await expect(speed).toHaveValue('20');
    expect(page.url()).toContain('speed=20&');
    await speed.scrollIntoViewIfNeeded();
    const at = await speed.boundingBox();
    await swipe(cdp, at.x + at.width * 0.9, at.y + at.height / 2, -at.width * 0.01, 0);
    await expect.poll(async () => Number(await speed.inputValue())).toBeGreaterThan(30);
    await cdp.detach();
  });
});
