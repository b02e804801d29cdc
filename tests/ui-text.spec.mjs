// Regression: Markdown leaked into the pages' text: the experiments page wrote "as `fourws
// figures` draws them" with its backticks, and the parameters panel's tooltips and its message for
// a bad JSON file "as `fourws params` prints". Every text a user can read (the text of both pages
// with every explanation, the parameters panel and the Export menu open, and the tooltips and
// accessible names) is checked for a backtick.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

/** Every readable text with a backtick in it, with 30 characters of context. */
const backticks = (page) => page.evaluate(() => {
  const texts = [document.body.innerText];
  for (const el of document.querySelectorAll('[title], [aria-label], [placeholder]')) {
    texts.push(el.title || '', el.getAttribute('aria-label') || '', el.getAttribute('placeholder') || '');
  }
  return texts.flatMap((t) => [...t.matchAll(/.{0,30}`.{0,30}/g)].map((m) => m[0]));
});

test('the simulator page: no Markdown backtick in any text a user reads', async ({ page }) => {
  await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19');
  await page.getByTestId('params-open').click();
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  expect(await backticks(page)).toEqual([]);
  // The panel's message for a file that is JSON but not an object.
  await page.getByTestId('params-load').setInputFiles({ name: 'list.json', mimeType: 'application/json', buffer: Buffer.from('[1, 2]') });
  await expect(page.getByTestId('params-status')).toContainText('fourws params');
  expect(await backticks(page)).toEqual([]);
});

test('the experiments page: no Markdown backtick in any text a user reads', async ({ page }) => {
  await page.goto('./experiments.html');
  await expect(page.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  expect(await backticks(page)).toEqual([]);
  await expect(page.locator('#exp-setup code')).toHaveText('fourws figures');
});
