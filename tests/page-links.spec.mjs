// The links between the two pages keep each page's settings as this tab left them. Regression: the
// live page's set-up was lost on a visit to the experiments and back by their links (both went to
// the bare page), which in a course page's frame, with no Back button in sight, meant starting over.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

test('to the experiments and back by the links, each page comes back as it was left', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=1.5&kl=-0.2');
  // A change made just before leaving, not yet written to the address (it waits 300 ms for quiet).
  await page.getByTestId('compare').click();
  await page.getByTestId('nav-experiments').click();
  await expect(page).toHaveURL(/experiments\.html/);
  const input = page.getByTestId('exp-input');
  await expect(input).toBeEnabled({ timeout: 30_000 });
  await input.selectOption('saw');
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('input'))).toBe('saw');

  await page.getByTestId('nav-live').click();
  await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await expect(page.getByTestId('compare')).toHaveAttribute('aria-pressed', 'true');
  expect(Number(await page.getByTestId('steer').inputValue())).toBeCloseTo(1.5, 6);
  const q = new URL(page.url()).searchParams;
  expect(q.get('steer')).toBe('1.5');
  expect(q.get('compare')).toBe('1');

  await page.getByTestId('nav-experiments').click();
  await expect(page.getByTestId('exp-input')).toBeEnabled({ timeout: 30_000 });
  await expect(page.getByTestId('exp-input')).toHaveValue('saw');
  // Every way back (the title, the top link, the footer) carries the settings alike.
  const hrefs = await page.locator('a[data-page-link="index.html"]').evaluateAll((as) => as.map((a) => a.getAttribute('href')));
  expect(hrefs.length).toBe(3);
  for (const h of hrefs) expect(h).toMatch(/^index\.html\?.*compare=1/);
});

test('a fresh tab has plain links; remembered settings are only ever a query', async ({ page }) => {
  await page.goto('./experiments.html');
  await expect(page.getByTestId('nav-live')).toHaveAttribute('href', 'index.html');
  // Whatever sits in the storage, the link stays on this site's index.html.
  await page.evaluate(() => sessionStorage.setItem('fourws:settings:' + window.name + ':live', '//elsewhere.example/x?steer=2'));
  await page.reload();
  const href = await page.getByTestId('nav-live').getAttribute('href');
  expect(href.startsWith('index.html?')).toBe(true);
  expect(new URL(href, page.url()).origin).toBe(new URL(page.url()).origin);
});

test('two simulators on one course page each keep their own set-up', async ({ page }) => {
  // Regression: a tab's frames share one sessionStorage, and frame A's way back from the
  // experiments opened frame B's set-up.
  await page.setViewportSize({ width: 1400, height: 900 });
  await page.route('**/__two.html', (r) => r.fulfill({
    contentType: 'text/html; charset=utf-8',
    body: '<!doctype html><title>course</title><iframe id="a" src="./?kl=-0.3&steer=2" style="width:680px;height:800px"></iframe>' +
      '<iframe id="b" src="./?kl=0.3&steer=2" style="width:680px;height:800px"></iframe>',
  }));
  await page.goto('./__two.html');
  const a = page.frameLocator('#a'), b = page.frameLocator('#b');
  await expect(a.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await expect(b.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await page.waitForTimeout(500); // both have written their settings
  await a.getByTestId('nav-experiments').click();
  await expect(a.getByTestId('exp-input')).toBeEnabled({ timeout: 30_000 });
  await a.getByTestId('nav-live').click();
  await expect(a.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  expect(Number(await a.getByTestId('kl').inputValue())).toBeCloseTo(-0.3, 6);
  expect(Number(await b.getByTestId('kl').inputValue())).toBeCloseTo(0.3, 6);
});

test('a page back from the back/forward cache links with the settings the other page left', async ({ page }) => {
  // Regression: the links were set once, as the module ran, and a page restored from that cache
  // (a course site's server may allow it; this site's own sends no-store) runs no module again.
  // The restore is played by its event: the experiments page left "saw" meanwhile.
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=1');
  const link = page.getByTestId('nav-experiments');
  await expect(link).toHaveAttribute('href', 'experiments.html');
  await page.evaluate(() => {
    sessionStorage.setItem('fourws:settings:' + window.name + ':experiments', '?input=saw&speed=20');
    dispatchEvent(new PageTransitionEvent('pageshow', { persisted: true }));
  });
  await expect(link).toHaveAttribute('href', 'experiments.html?input=saw&speed=20');
});
