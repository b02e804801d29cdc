// Smoke tests of the built site (dist/): it loads and runs with no console
// error, no failed request and no request to another origin; also under a
// sub-path and under the strict Content-Security-Policy header.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { startServer } from './helpers/server.mjs';

const LOAD_TIMEOUT = 30_000;

// Wait until the page publishes its first yaw rate, failing early (with the
// reason) as soon as the page reports a problem.
async function expectRunning(page, watch, what) {
  const yaw = page.getByTestId('yaw-rate');
  const deadline = Date.now() + LOAD_TIMEOUT;
  while (Date.now() < deadline && watch.problems.length === 0) {
    if ((await yaw.count()) > 0 && (await yaw.first().getAttribute('data-value')) !== null) break;
    await page.waitForTimeout(100);
  }
  watch.expectClean(what);
  await expect(
    yaw,
    `the page never published a yaw rate: [data-testid="yaw-rate"] has no data-value attribute after ${LOAD_TIMEOUT / 1000} s ` +
      '(did the wasm module load and the first simulation step run?)',
  ).toHaveAttribute('data-value', { timeout: 1_000 });
  // Let a few animation frames run, so errors from the frame loop show up too.
  await page.waitForTimeout(500);
  // The top view, the plots and the prediction each run in their worker (under the CSP too).
  await page.evaluate(() => window.fourws.ready);
  expect(await page.evaluate(() => ({
    view: window.fourws.topView().worker, plots: window.fourws.plots(0).worker, prediction: window.fourws.prediction().worker,
  })), `${what}: the workers`).toEqual({ view: true, plots: true, prediction: true });
  watch.expectClean(what);
}

test('the page loads: no console error, no failed request, nothing from another origin', async ({ page, baseURL }, testInfo) => {
  const watch = await watchPage(page, baseURL);
  const response = await page.goto('./');
  expect(response?.status(), 'GET / of dist/').toBe(200);
  await expectRunning(page, watch, 'the page served from /');
  await page.screenshot({ path: testInfo.outputPath('page.png'), fullPage: true });
});

test('the page works under a sub-path (/course/4ws/) and under the strict CSP header', async ({ page }) => {
  const server = await startServer({ base: '/course/4ws/', csp: true });
  try {
    expect(server.url).toMatch(/\/course\/4ws\/$/);
    const watch = await watchPage(page, server.url);
    const response = await page.goto(server.url);
    expect(response?.status(), `GET ${server.url}`).toBe(200);
    expect(response?.headers()['content-security-policy'], 'the server sends the strict CSP').toContain("script-src 'self' 'wasm-unsafe-eval'");
    await expectRunning(page, watch, 'the page under /course/4ws/ with the strict CSP');
  } finally {
    await server.close();
  }
});

test('the strict CSP header on its own (site at /)', async ({ page }) => {
  const server = await startServer({ csp: true });
  try {
    const watch = await watchPage(page, server.url);
    await page.goto(server.url);
    await expectRunning(page, watch, 'the page with the strict CSP');
  } finally {
    await server.close();
  }
});
