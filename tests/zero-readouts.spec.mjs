// A readout whose number shows as zero says no side. Regression: after the saw lane change the
// readouts read "0.00 deg/s · 0.0000 rad/s · right" in the right-turn colour, "0.00° moves right
// of nose" and "0.0° left of start": the side words' thresholds lay below the digits shown.
import { test, expect } from '@playwright/test';
import { openPage, setRunning } from './helpers/sim-page.mjs';

const SIDE_WORDS = /\b(right|left)\b/;
const ZERO = /^[+\u2212-]?0(\.0*)?$/;

test('a value shown as zero has no side word and no side colour', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?preset=saw&kl=0.3');
  let checked = 0;
  const tiny = new Set();
  for (let t = 0; t < 8; t++) {
    await page.evaluate(() => window.fourws.fastForward(1.5));
    await setRunning(page, false);
    for (const id of ['yaw-rate', 'sideslip', 'roll', 'heading', 'lat-accel']) {
      const r = page.getByTestId(id);
      const [main, sub, cls, v] = await Promise.all([
        r.locator('.readout-value').textContent(), r.locator('.readout-sub').textContent(),
        r.getAttribute('class'), r.getAttribute('data-value')]);
      if (!ZERO.test(main)) continue;
      checked++;
      if (Number(v) !== 0) tiny.add(id);
      expect(sub, `${id}: "${main}" with "${sub}"`).not.toMatch(SIDE_WORDS);
      expect(cls, `${id}: "${main}" coloured as a side`).not.toMatch(/tone-(right|left)/);
    }
    await setRunning(page, true);
  }
  // The run does pass through values too small to show but not zero (the case that went wrong).
  expect(checked).toBeGreaterThan(5);
  expect([...tiny]).toEqual(expect.arrayContaining(['yaw-rate', 'sideslip']));
});
