// Back to the simulator from another page. Regression: when Chromium reloads the page on Back
// (rather than restoring it from its back/forward cache) it restores the form fields it saved,
// by position; the fields the page builds itself (the cars' Kl boxes) shifted those positions,
// so the Export menu's duration read −0.3 and its sample interval 0, and the scenario CSV was
// refused.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test('after Back, every field shows the page\'s own values', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=2&compare=1');
  await page.locator('a[href*="experiments.html"]').first().click();
  await page.waitForURL(/experiments\.html/);
  await page.goBack();
  await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await page.evaluate(() => window.fourws.ready);
  expect(await page.locator('#scenario-duration').inputValue()).toBe('10');
  expect(await page.locator('#scenario-every').inputValue()).toBe('10');
  for (const [v, kl] of [[0, '-0.3'], [1, '0'], [2, '0.3']]) {
    await expect(page.getByTestId('kl-' + v)).toHaveValue(kl);
  }
  expect(await page.getByTestId('steer').inputValue()).toBe('2');
  // Every field, built by the page or not, opts out of the browser's restore: the drawer's too.
  await page.getByTestId('params-open').click();
  const restorable = await page.$$eval('input, select, textarea', (els) =>
    els.filter((e) => e.getAttribute('autocomplete') !== 'off').map((e) => e.id || e.dataset.testid || e.outerHTML.slice(0, 80)));
  expect(restorable).toEqual([]);
});

test('the experiments page\'s fields opt out of the browser\'s restore too', async ({ page }) => {
  await page.goto('./experiments.html');
  const restorable = await page.$$eval('input, select, textarea', (els) =>
    els.filter((e) => e.getAttribute('autocomplete') !== 'off').map((e) => e.id || e.outerHTML.slice(0, 80)));
  expect(restorable).toEqual([]);
});
