// Regression: an element the page marks `hidden` is not rendered. The Export menu's "Car" field
// (a .field, display: flex) showed in one-car mode as an empty drop-down, because a class's
// display beat the attribute; each component had added its own `[hidden]` rule, and that one had
// none. style.css now makes `hidden` win everywhere. Checked in the states that hide things.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

/** Elements marked hidden that still take up space or show: ["tag#id.class"]. */
function shownThoughHidden(page) {
  return page.evaluate(() => [...document.querySelectorAll('[hidden]')]
    .filter((e) => getComputedStyle(e).display !== 'none')
    .map((e) => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') + (e.className && typeof e.className === 'string' ? '.' + e.className.trim().split(/\s+/).join('.') : '')));
}

test('the live page: what is marked hidden is not shown, with one car and with three, menus and panel open', async ({ page }) => {
  await openPage(page);
  await page.getByTestId('export-menu').click();
  await expect(page.getByTestId('scenario-cli')).toBeVisible();
  // One car: no car to choose for the scenario.
  await expect(page.getByTestId('scenario-vehicle')).toBeHidden();
  expect(await shownThoughHidden(page), 'one car, Export open').toEqual([]);
  await page.getByTestId('export-menu').click();
  await page.getByTestId('compare').click();
  await page.getByTestId('export-menu').click();
  // Three cars: the field is there, with a choice per car.
  await expect(page.getByTestId('scenario-vehicle')).toBeVisible();
  await expect(page.getByTestId('scenario-vehicle').locator('option')).toHaveCount(3);
  expect(await shownThoughHidden(page), 'three cars, Export open').toEqual([]);
  await page.getByTestId('export-menu').click();
  await page.getByTestId('params-open').click();
  await expect(page.getByTestId('params-panel')).toBeVisible();
  expect(await shownThoughHidden(page), 'three cars, the parameters panel open').toEqual([]);
});

test('the experiments page: what is marked hidden is not shown', async ({ page }) => {
  await page.goto('./experiments.html');
  await expect(page.getByTestId('exp-status')).toHaveText(/ready/, { timeout: 30_000 });
  expect(await shownThoughHidden(page)).toEqual([]);
});
