// A car that cannot hold the target speed says why. Regression: in a hard turn at speed the car
// fell well below the target (25–27 m/s for 30 at 10° of steer) without a word, while the
// scenario CSV (hold mode) kept the speed; the drive line was at its torque limit.
import { test, expect } from '@playwright/test';
import { openPage, value } from './helpers/sim-page.mjs';

test('a hard turn at speed: the speed slider says the engine is at full torque below the target', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?speed=30');
  const note = page.locator('#sliders .slider-note').nth(2);
  await page.evaluate(() => window.fourws.fastForward(3));
  await expect(note).toHaveText(''); // straight at 30 m/s the engine has torque to spare
  await page.getByTestId('steer').fill('10');
  await page.evaluate(() => window.fourws.fastForward(20));
  await expect(note).toHaveText('The car is below the target speed: its engine gives all the torque it has (a turn takes power too).');
  expect(await value(page, 'speed')).toBeLessThan(29);
  // The note is a live region: it changes with the state, not with every 0.1 m/s of speed (a
  // screen reader read it five times a second while the car slowed).
  const changes = await page.evaluate(async () => {
    const el = document.querySelectorAll('#sliders .slider-note')[2];
    let n = 0;
    const mo = new MutationObserver(() => n++);
    mo.observe(el, { subtree: true, childList: true, characterData: true });
    window.fourws.fastForward(5);
    await new Promise((r) => setTimeout(r, 1000));
    mo.disconnect();
    return n;
  });
  expect(changes).toBe(0);
  // Straight again, the car gets back to the target and the note goes.
  await page.getByTestId('steer').fill('0');
  await page.evaluate(() => window.fourws.fastForward(30));
  await expect(note).toHaveText('');
  expect(Math.abs((await value(page, 'speed')) - 30)).toBeLessThan(0.2);
});
