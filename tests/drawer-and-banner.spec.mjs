// The parameters drawer as a keyboard user meets it, and the status banner as the cars change
// under it. Regressions: on a phone, where the drawer covers the window, Tab left it for the
// controls it hides (and Esc then did nothing, its listener being on the drawer); the banner kept
// naming a car by the Kl it had before it was edited, and kept naming a car hidden while paused;
// the spin banner said "the run is paused" after Play.
import { test, expect } from '@playwright/test';
import { openPage, setRunning } from './helpers/sim-page.mjs';

const inDrawer = (page) => page.evaluate(() => {
  const a = document.activeElement;
  return !a || a === document.body || document.getElementById('params-panel').contains(a);
});

test('on a phone the open parameters drawer keeps the keyboard in it, and Esc closes it', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openPage(page);
  await page.getByTestId('params-open').click();
  await expect(page.getByTestId('params-panel')).toBeVisible();
  for (let k = 0; k < 90; k++) {
    await page.keyboard.press('Tab');
    expect(await inDrawer(page), `after ${k + 1} Tabs the focus is on ${await page.evaluate(() => document.activeElement.id || document.activeElement.tagName)}`).toBe(true);
  }
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('params-panel')).toBeHidden();
  // Closed, the page is usable again.
  expect(await page.evaluate(() => document.querySelector('main').inert)).toBe(false);
  await page.getByTestId('params-open').focus();
  await expect(page.getByTestId('params-open')).toBeFocused();
});

test('on a wide window Esc closes the drawer wherever the focus is, and the page beside it stays usable', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page);
  await page.getByTestId('params-open').click();
  await expect(page.getByTestId('params-panel')).toBeVisible();
  expect(await page.evaluate(() => document.querySelector('main').inert)).toBe(false);
  await page.getByTestId('steer').focus();
  await expect(page.getByTestId('steer')).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('params-panel')).toBeHidden();
});

test('the banner names a car by its Kl as it is now, and follows the cars shown while paused', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?compare=1&speed=30&steer=5');
  await page.evaluate(() => window.fourws.fastForward(4));
  const title = page.locator('#status-title');
  await expect(title).toContainText('Car 1 (Kl −0.30)');
  await setRunning(page, false);
  await page.getByTestId('kl-0').fill('-0.45');
  await expect(title).toContainText('Car 1 (Kl −0.45)');
  // Car 1 hidden while paused: the banner names a car still shown, or none.
  await page.getByTestId('vis-0').click();
  const banner = page.locator('#status-banner');
  await expect.poll(async () => (await banner.isHidden()) || !(await title.textContent()).includes('Car 1')).toBe(true);
});

test('after a spin, Play goes on under a banner that says the run paused when it happened', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  // Not openPage: it waits to see the run playing, and under load the spin can pause it first.
  await page.goto('./?compare=1&speed=30&wide=1&kls=-1,0,0.3&steer=20');
  await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '2', { timeout: 30_000 });
  await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false');
  await setRunning(page, true, { strict: false });
  await expect(page.locator('#status-detail')).toContainText('the run paused when it happened');
  await expect(page.locator('#status-detail')).not.toContainText('the run is paused');
});

test('the engine law\'s description says the page\'s speed tracking is limited by it', async ({ page }) => {
  await openPage(page);
  await page.getByTestId('params-open').click();
  const row = page.locator('.param[data-name="engine_model"]');
  await expect(row).toContainText('speed tracking drives with it at full throttle at most');
  await expect(row).not.toContainText('throttle mode only');
  // Its own group, not "Other", holds the stopping deceleration.
  await expect(page.locator('[data-group="Low speed and speed tracking"] .param[data-name="track_stop_decel_m_s2"]')).toHaveCount(1);
});
