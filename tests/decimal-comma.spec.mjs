// A decimal comma, as much of Europe types it. Regression: Chromium's number fields drop a typed
// ",", so "0,3" in the amplitude became 3° (ten times over), "1160,5" kg became 11605 kg, and on
// the experiments page "0,5" became 5°, all without a word.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test('the simulator reads a typed or pasted decimal comma as the point', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page);
  const amp = page.getByTestId('preset-amplitude');
  await amp.fill('');
  await amp.pressSequentially('0,3');
  await expect(amp).toHaveValue('0.3');
  await amp.press('Enter');
  await page.getByTestId('preset').selectOption('step');
  await expect(page.locator('#sliders .slider-note').first()).toContainText('(0 → 0.3°');

  await page.getByTestId('params-open').click();
  const mass = page.getByTestId('param-mass_sprung_kg');
  await mass.fill('');
  await mass.focus();
  await page.keyboard.insertText('1160,5'); // as a paste arrives
  await expect(mass).toHaveValue('1160.5');
  await mass.press('Enter');
  await expect.poll(() => page.evaluate(() => window.fourws.bridge.params.mass_sprung_kg)).toBe(1160.5);

  // A thousands separator beside a point is not guessed at: the field refuses it, as before.
  const kl = page.getByTestId('kl');
  expect(await kl.getAttribute('type')).toBe('range'); // (not a number field: untouched)
  await mass.fill('');
  await mass.pressSequentially('1,160.5');
  expect(await mass.inputValue()).not.toBe('1160.5');
});

test('the experiments page reads a decimal comma as the point', async ({ page }) => {
  await page.goto('./experiments.html');
  const amp = page.getByTestId('exp-amplitude');
  await expect(amp).toBeEnabled({ timeout: 30_000 });
  await amp.fill('');
  await amp.pressSequentially('0,5');
  await expect(amp).toHaveValue('0.5');
});
