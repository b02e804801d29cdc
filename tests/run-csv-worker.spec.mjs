// The run CSV of a long run. Regression: it was made on the page's thread in one go; ten minutes
// of four cars (240 000 rows, 180 MB) froze the page for about 9 s. It is now made in a worker,
// with its progress shown, and holds the very rows of the run up to the click.
import { test, expect } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { openPage, setRunning } from './helpers/sim-page.mjs';

test('a long run\'s CSV is made off the page\'s thread, row for row the run', async ({ page }) => {
  test.setTimeout(240_000);
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19&steer=1');
  await page.evaluate(() => window.fourws.fastForward(120)); // 4 × 12 000 rows
  await setRunning(page, false);
  const expected = await page.evaluate(() => {
    // What the page holds, read as the CSV must give it (the history's own snapshot).
    const h = window.fourws.runHistory;
    const s = h.snapshot();
    return { rows: s.rows, cars: s.cars.length, first: Array.from(s.cars[0].subarray(0, s.nch)), last: Array.from(s.cars[3].subarray((s.rows - 1) * s.nch)) };
  });
  expect(expected.rows).toBeGreaterThan(11_000);
  await setRunning(page, true);
  // Long tasks on the page's thread while the file is made (the run goes on).
  await page.evaluate(() => {
    window.__long = [];
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__long.push(e.duration); }).observe({ type: 'longtask' });
  });
  await page.getByTestId('export-menu').click();
  const [dl] = await Promise.all([page.waitForEvent('download', { timeout: 120_000 }), page.getByTestId('export-csv').click()]);
  const text = readFileSync(await dl.path(), 'utf8');
  const longest = await page.evaluate(() => Math.max(0, ...window.__long));
  // Making the text took seconds; on the page only the copy and the hand-over remain.
  expect(longest, 'the longest task on the page while the CSV was made, ms').toBeLessThan(250);
  const lines = text.trimEnd().split('\n');
  expect(lines.length - 1).toBeGreaterThanOrEqual(4 * expected.rows);
  const row = (l) => l.split(',').slice(1).map((x) => (x === 'inf' ? Infinity : x === '-inf' ? -Infinity : Number(x)));
  expect(lines[1].startsWith('1,')).toBe(true);
  expect(row(lines[1])).toEqual(expected.first);
  const rows4 = lines.filter((l) => l.startsWith('4,'));
  expect(row(rows4[expected.rows - 1])).toEqual(expected.last);
  await expect(page.getByTestId('run-csv-progress')).toHaveText('');
  await expect(page.getByTestId('export-csv')).toBeEnabled();
});

test('paused, the run CSV ends at the state on the screen', async ({ page }) => {
  // Regression: the rows are the states each step started from, so the file ended one sample
  // (10 ms) before the readouts: "10.30 s" on the page, 10.29 in the last row.
  await page.setViewportSize({ width: 1280, height: 800 });
  await openPage(page, '?steer=2');
  await page.evaluate(() => window.fourws.fastForward(2));
  await setRunning(page, false);
  const shown = await page.evaluate(() => {
    const b = window.fourws.bridge;
    return { t: b.latest(b.ch.t), r: b.latest(b.ch.r) };
  });
  await page.getByTestId('export-menu').click();
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-csv').click()]);
  const lines = readFileSync(await dl.path(), 'utf8').trimEnd().split('\n');
  const header = lines[0].split(',');
  const last = lines[lines.length - 1].split(',');
  expect(Number(last[header.indexOf('t_s')])).toBe(shown.t);
  expect(Number(last[header.indexOf('r_rad_s')])).toBe(shown.r);
  const before = lines[lines.length - 2].split(',');
  expect(Number(before[header.indexOf('t_s')])).toBeLessThan(shown.t); // once, not twice
});
