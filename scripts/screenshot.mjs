// Renders docs/screenshot.png from the release build in dist/: compare mode (Kl −0.3, 0,
// +0.3) during the paper's ramp input, with the live prediction on ("Always"). Run after `npm run build`:
// `node scripts/screenshot.mjs [--out FILE.png]` (default docs/screenshot.png).
import { chromium } from '@playwright/test';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../tests/helpers/server.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const outAt = process.argv.indexOf('--out');
const out = outAt >= 0 && process.argv[outAt + 1] ? resolve(process.argv[outAt + 1]) : join(root, 'docs', 'screenshot.png');
const server = await startServer({});
const browser = await chromium.launch({
  executablePath: process.env.FOURWS_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1440, height: 900 }, deviceScaleFactor: 1 });
  await page.goto(`${server.url}?compare=1&preset=ramp&amp=2&timescale=2`);
  await page.waitForSelector('[data-testid="yaw-rate-0"][data-value]', { timeout: 20_000 });
  await page.getByTestId('predict-always').click();
  const play = page.getByTestId('play');
  if ((await play.getAttribute('data-running')) !== 'true') await play.click();
  await page.waitForFunction(() => Number(document.querySelector('[data-testid="sim-time"]')?.dataset.value) > 9, null, { timeout: 30_000 });
  await play.click();
  await page.screenshot({ path: out });
  console.log('wrote ' + relative(process.cwd(), out));
} finally {
  await browser.close();
  await server.close();
}
