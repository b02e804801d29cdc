// Accessibility audit with axe-core (the engine of the common browser audits), on both pages in
// the states a user reaches: one car and four, the parameters panel and the Export menu open, a
// phone upright and on its side (the compact layout), an address with bad values, the banner
// past the tyres' peak, the page whose model could not load, and the experiments page with every
// explanation open. Every rule axe checks by default must pass (contrast, names and labels,
// landmarks, heading order, ARIA use); a failure lists the rule and the elements. Regressions it
// guards: the Export menu's headings skipped a level (h1 → h3), and the experiments page's Kl bar
// sat outside every landmark.
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { openPage, refuseClipboard } from './helpers/sim-page.mjs';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** axe's violations on the page as it is now: ["rule (impact): selector, …"]. */
async function violations(page) {
  await page.evaluate(AXE);
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => `${v.id} (${v.impact}): ` + v.nodes.map((n) => n.target.join(' ')).join(', '));
  });
}

const LIVE = [
  ['one car, turning', '?steer=3&kl=-0.3', 1280, 800, null],
  ['four cars, the Export menu open', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 1280, 800, 'export-menu'],
  ['the parameters panel open', '', 1280, 800, 'params-open'],
  ['a phone, four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 390, 844, null],
  ['a phone on its side (the compact layout), four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 844, 390, null],
  ['an address with bad values (the notice)', '?steer=zz&kl=9&speed=-4', 1280, 800, null],
];

for (const [what, query, width, height, click] of LIVE) {
  test(`the live page, ${what}: no accessibility violation`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openPage(page, query);
    if (query.includes('zz')) await expect(page.getByTestId('url-messages')).toBeVisible();
    if (click) await page.getByTestId(click).click();
    await page.waitForTimeout(300);
    expect(await violations(page)).toEqual([]);
  });
}

test('the live page past the tyres\' peak, its banner up: no accessibility violation', async ({ page }) => {
  await openPage(page, '?wide=1&steer=40&speed=20');
  const banner = page.locator('#status-banner');
  for (let k = 0; k < 24 && !(await banner.isVisible()); k++) await page.evaluate(() => window.fourws.fastForward(0.5));
  await expect(banner).toBeVisible(); // tyre slip past its peak
  expect(await violations(page)).toEqual([]);
});

test('the live page showing the link to copy by hand (the clipboard refused): no accessibility violation', async ({ page }) => {
  await refuseClipboard(page);
  await openPage(page, '?steer=3');
  await page.getByTestId('copy-link').click();
  await expect(page.getByTestId('copy-link-box')).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

test('the live page whose model could not load (its explanation): no accessibility violation', async ({ page }) => {
  await page.route('**/pkg/fourws_wasm_bg.wasm', (r) => r.abort('blockedbyclient'));
  await page.goto('./');
  await expect(page.locator('#boot')).toHaveClass(/boot-error/, { timeout: 15_000 });
  expect(await violations(page)).toEqual([]);
});

for (const [width, height] of [[1280, 800], [390, 844]]) {
  test(`the experiments page at ${width} × ${height}, every explanation open: no accessibility violation`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await page.goto('./experiments.html');
    await expect(page.getByTestId('exp-kl-list').locator('li')).toHaveCount(3, { timeout: 30_000 });
    await expect(page.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
    await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
    expect(await violations(page)).toEqual([]);
  });
}
