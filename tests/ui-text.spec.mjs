// Regressions:
// - Markdown leaked into the pages' text: the experiments page wrote "as `fourws figures` draws
//   them" with its backticks, and the parameters panel's tooltips and its message for a bad JSON
//   file "as `fourws params` prints";
// - the pages sent the reader to a document the site does not serve: "MODEL.md §9" in the damped
//   preset's tooltip, "MODEL.md §8 d" in the 4th car's, "MODEL.md §6" and "§8" in the experiments'
//   notes.
// Every text a user can read (the text of both pages with every explanation, the parameters panel
// and the Export menu open, the tooltips and accessible names, and every note of the experiments'
// catalog, whichever input is chosen) is checked for a backtick and for those documents' names.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

const UNREADABLE = /.{0,30}(`|MODEL\.md|API\.md).{0,30}/g;
const unreadable = (texts) => texts.flatMap((t) => [...t.matchAll(UNREADABLE)].map((m) => m[0]));

/** Every readable text with a backtick or a document's name in it, with 30 characters of context. */
const unreadableTexts = async (page) => unreadable(await page.evaluate(() => {
  const texts = [document.body.innerText];
  for (const el of document.querySelectorAll('[title], [aria-label], [placeholder]')) {
    texts.push(el.title || '', el.getAttribute('aria-label') || '', el.getAttribute('placeholder') || '');
  }
  return texts;
}));

test('the simulator page: no Markdown backtick and no unserved document in any text a user reads', async ({ page }) => {
  await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19');
  await expect(page.locator('.vehicle-add')).toHaveAttribute('title', /zero-sideslip ratio Kl0 at 20\.0 m\/s, at which/);
  await page.getByTestId('params-open').click();
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  expect(await unreadableTexts(page)).toEqual([]);
  // The panel's message for a file that is JSON but not an object.
  await page.getByTestId('params-load').setInputFiles({ name: 'list.json', mimeType: 'application/json', buffer: Buffer.from('[1, 2]') });
  await expect(page.getByTestId('params-status')).toContainText('fourws params');
  expect(await unreadableTexts(page)).toEqual([]);
});

test('the experiments page: no Markdown backtick and no unserved document in any text a user reads', async ({ page }) => {
  await page.goto('./experiments.html');
  await expect(page.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  expect(await unreadableTexts(page)).toEqual([]);
  await expect(page.locator('#exp-setup code')).toHaveText('fourws figures');
  // The notes of the inputs not shown: every string of the catalog the page reads them from.
  const catalog = await (await page.request.get('./experiments-catalog.json')).json();
  const strings = [];
  (function walk(v) {
    if (typeof v === 'string') strings.push(v);
    else if (v && typeof v === 'object') Object.values(v).forEach(walk);
  })(catalog);
  expect(strings.length).toBeGreaterThan(50);
  expect(unreadable(strings)).toEqual([]);
});
