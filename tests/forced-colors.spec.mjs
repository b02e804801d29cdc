// High contrast (forced colours, as Windows' contrast themes set). Regression: every legend
// swatch turned the same system colour while the canvases kept drawing each car in its own, so
// the legend no longer told the cars apart; a pressed toggle (Follow car / Fit path, Compare)
// looked the same as an unpressed one.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test('in forced colours the legend keeps the cars\' colours and a pressed toggle shows it is pressed', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.emulateMedia({ forcedColors: 'active' });
  await openPage(page, '?compare=1');
  expect(await page.evaluate(() => matchMedia('(forced-colors: active)').matches)).toBe(true);
  const swatches = await page.$$eval('.view-legend .swatch-veh, #plot-legend .swatch-veh', (els) =>
    els.filter((e) => e.offsetParent).map((e) => getComputedStyle(e).backgroundColor));
  expect(swatches.length).toBeGreaterThanOrEqual(3);
  expect(new Set(swatches.slice(0, 3)).size, swatches.join(' | ')).toBe(3);
  const look = (id) => page.getByTestId(id).evaluate((b) => {
    const cs = getComputedStyle(b);
    return [cs.backgroundColor, cs.color, cs.borderTopWidth].join(' ');
  });
  await expect(page.getByTestId('camera-follow')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('camera-fit')).toHaveAttribute('aria-pressed', 'false');
  expect(await look('camera-follow')).not.toBe(await look('camera-fit'));
});
