// Watch a Playwright page for everything a clean page load must not have:
// console errors (CSP violations show up as these), uncaught exceptions,
// failed requests, HTTP errors, and any request to another origin (those are
// also aborted, so a test never reaches the network).
//
//   const watch = await watchPage(page, baseURL);
//   await page.goto(...);
//   watch.expectClean();
import { expect } from '@playwright/test';

export async function watchPage(page, siteURL) {
  const origin = new URL(siteURL).origin;
  const problems = [];
  const local = (url) => {
    const u = new URL(url);
    return u.protocol === 'data:' || u.protocol === 'blob:' || u.origin === origin;
  };
  await page.context().route('**/*', (route) =>
    local(route.request().url()) ? route.fallback() : route.abort('blockedbyclient'),
  );
  page.on('console', (msg) => {
    if (msg.type() !== 'error') return;
    const where = msg.location()?.url ? ` at ${msg.location().url}:${msg.location().lineNumber}` : '';
    problems.push(`console error: ${msg.text()}${where}`);
  });
  page.on('pageerror', (err) => problems.push(`uncaught exception: ${err.stack || err.message}`));
  page.on('request', (req) => {
    if (!local(req.url())) problems.push(`request to another origin: ${req.method()} ${req.url()}`);
  });
  page.on('requestfailed', (req) => {
    if (local(req.url())) problems.push(`request failed: ${req.url()} (${req.failure()?.errorText ?? 'unknown'})`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400) problems.push(`HTTP ${res.status()} for ${res.url()}`);
  });
  return {
    problems,
    expectClean(what = 'the page') {
      expect(problems, `${what} had problems:\n  ${problems.join('\n  ')}`).toEqual([]);
    },
  };
}
