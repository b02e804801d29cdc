// Loading a whole parameter set over edited values can be taken back. Regression: "Paper
// values", "Damped preset" and "Load JSON…" dropped every edit without a way back (the address
// is rewritten at once, so not even the browser's Back had them).
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

const params = (page) => page.evaluate(() => window.fourws.bridge.params);

test('a preset loaded over edits offers Undo, which brings them back', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?p.mass_sprung_kg=1300&p.a_m=1&p.tyre_model=saturate');
  await page.getByTestId('params-open').click();
  const undo = page.getByTestId('params-undo');
  await expect(undo).toBeHidden(); // nothing to take back yet
  await page.getByTestId('params-damped').click();
  await expect(page.getByTestId('params-status')).toContainText('In force: the damped preset.');
  expect((await params(page)).mass_sprung_kg).toBe(1160);
  await expect(undo).toBeVisible();
  await expect(undo).toHaveAttribute('title', /except .*mass_sprung_kg/);
  await undo.click();
  const back = await params(page);
  expect([back.mass_sprung_kg, back.a_m, back.tyre_model]).toEqual([1300, 1, 'saturate']);
  await expect.poll(() => new URL(page.url()).searchParams.get('p.mass_sprung_kg')).toBe('1300');
  await expect(page.getByTestId('params-status')).toContainText('Applied the values from before.');
  // Undo again returns to the preset; a field edit ends the offer.
  await expect(undo).toBeVisible();
  const a = page.getByTestId('param-a_m');
  await a.fill('1.1');
  await a.press('Enter');
  await expect(undo).toBeHidden();
  // Loading what is already in force changes nothing, so offers nothing.
  await page.getByTestId('params-reset').click();
  await expect(undo).toBeVisible();
  await undo.click();
  await page.getByTestId('params-reset').click();
  await page.getByTestId('params-reset').click();
  await expect(undo).toBeHidden();
});
