// The heading readout past half a turn. Regression: a car turning right on and on read
// "−139.8° left of start", with nothing to say it had turned 220° to the right.
import { test, expect } from '@playwright/test';
import { openPage, setRunning, value } from './helpers/sim-page.mjs';

test('past 180° the heading says how far the car has turned, and which way', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?speed=10&steer=10');
  const sub = page.getByTestId('heading').locator('.readout-sub');
  await page.evaluate(() => window.fourws.fastForward(1));
  await expect(sub).toHaveText('right of start'); // under half a turn: where it points is enough
  await page.evaluate(() => window.fourws.fastForward(5));
  await setRunning(page, false);
  const psi = await value(page, 'heading');
  expect(psi).toBeGreaterThan(Math.PI);
  const deg = Math.round((psi * 180) / Math.PI);
  await expect(sub).toHaveText(new RegExp('^(left|right) of start · turned ' + deg + '° right$'));
});
