// Paused, an edited input shows at once. Regression: after the steering or Kl slider moved while
// the run was paused, the readouts kept the values from before (Kl −1 with "Rear steer 0.00°")
// until Step or Play, though the model had already re-evaluated them.
import { test, expect } from '@playwright/test';
import { openPage, pauseAndSettle, value } from './helpers/sim-page.mjs';
import { grabTopView } from './helpers/canvas-pixels.mjs';

const DEG = Math.PI / 180;

test('paused, the readouts follow the steering and Kl sliders at once', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=5');
  await page.evaluate(() => window.fourws.fastForward(3));
  await pauseAndSettle(page);
  const t = await value(page, 'sim-time');
  expect(await value(page, 'rear-steer')).toBe(0);
  const ay0 = await value(page, 'lat-accel');

  await page.getByTestId('kl').focus();
  await page.keyboard.press('Home'); // Kl = −1: the rear wheels at −5°
  await expect.poll(() => value(page, 'rear-steer')).toBeCloseTo(-5 * DEG, 6);
  const ay1 = await value(page, 'lat-accel');
  expect(Math.abs(ay1 - ay0)).toBeGreaterThan(1); // the rear tyres pull the other way: m/s²

  await page.getByTestId('steer').focus();
  await page.keyboard.press('Home'); // full left steer
  await expect.poll(() => value(page, 'rear-steer')).toBeGreaterThan(0);
  expect(await value(page, 'lat-accel')).not.toBe(ay1);
  expect(await value(page, 'sim-time')).toBe(t); // still paused: nothing ran
});

test('paused, the top view and its close-up follow the sliders too, as the readouts do', async ({ page }) => {
  // Regression: paused, the readouts showed the new steer (rear δr −2.26°, ay 7.75 m/s²) while the
  // car and the close-up were still drawn at the old one ("front δf +3.0°") until Step.
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=3&kl=-0.3&predict=off'); // the path ahead would change the view anyway
  await page.evaluate(() => window.fourws.fastForward(2));
  await pauseAndSettle(page);
  const pixels = async () => {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await grabTopView(page);
    return page.evaluate(() => Array.from(window.topViewPixels.data));
  };
  const before = await pixels();
  expect(await pixels(), 'nothing moves while paused').toEqual(before);
  await page.getByTestId('steer').focus();
  for (let i = 0; i < 20; i++) await page.keyboard.press('ArrowRight');
  const steer = Number(await page.getByTestId('steer').inputValue());
  expect(steer).toBeGreaterThan(3.5);
  await expect.poll(() => value(page, 'rear-steer')).toBeCloseTo(-0.3 * steer * DEG, 6);
  const after = await pixels();
  let changed = 0;
  for (let i = 0; i < after.length; i += 4) if (after[i] !== before[i] || after[i + 1] !== before[i + 1]) changed++;
  expect(changed, 'pixels of the top view that changed with the steer').toBeGreaterThan(50);
});

test('a preset says how far it steers, one way or both, and since when', async ({ page }) => {
  // Regression: every preset read "±2.0°", though the ramp, step and half-saw steer one way only;
  // and nothing said that a preset picked mid-run starts then, not at the plots' t = 0.
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page);
  await page.evaluate(() => window.fourws.fastForward(2));
  const note = page.locator('#sliders .slider-note').first();
  await page.getByTestId('preset').selectOption('ramp');
  await expect(note).toContainText(/Following the ramp input \(0 → 2\.0°, started at t = 2\.\d\d s; Reset starts it over at t = 0\)/);
  await page.getByTestId('preset').selectOption('saw');
  await expect(note).toContainText('(±2.0°, started at t = ');
  await page.getByTestId('reset').click();
  await expect(note).toHaveText('Following the saw input (±2.0°). Grab the slider to steer by hand.');
  await page.getByTestId('preset').selectOption('manual');
  // By hand at 0° (the saw starts there), as on first load: the note says what to do.
  expect(Number(await page.getByTestId('steer').inputValue())).toBe(0);
  await expect(note).toHaveText('Drag the slider to steer: the car turns, and the readouts and plots follow.');
  await page.getByTestId('steer').focus();
  await page.keyboard.press('ArrowRight');
  await expect(note).toHaveText('');
  await page.keyboard.press('ArrowLeft'); // back at 0°, by a hand that knows how: no prompt again
  expect(Number(await page.getByTestId('steer').inputValue())).toBe(0);
  await expect(note).toHaveText('');
});

test('on first load, with nothing steering, the steering slider says what to do', async ({ page }) => {
  // Regression: the car drove straight and nothing on screen said what to do.
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page);
  const note = page.locator('#sliders .slider-note').first();
  await expect(note).toHaveText('Drag the slider to steer: the car turns, and the readouts and plots follow.');
  await expect(note).toBeInViewport();
  await openPage(page, '?steer=2');
  await expect(note).toHaveText('');
});

test('the prompt that goes with the first drag does not move the page under the sliders', async ({ page }) => {
  // Regression: with the three sliders in a row, the steering's prompt went on the first move and
  // the top view, the readouts and the plots jumped 20 px up, under the user's hand.
  for (const width of [1280, 800]) {
    await page.setViewportSize({ width, height: 800 });
    await openPage(page);
    const note = page.locator('#sliders .slider-note').first();
    await expect(note).not.toHaveText('');
    const top = () => page.getByTestId('top-view').evaluate((e) => e.getBoundingClientRect().top + scrollY);
    const before = await top();
    await page.getByTestId('steer').focus();
    await page.keyboard.press('ArrowRight');
    await expect(note).toHaveText('');
    expect(await top(), `${width} px: the top view stays where it was`).toBe(before);
  }
});
