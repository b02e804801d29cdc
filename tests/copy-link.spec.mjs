// "Copy link": the page's address with every setting goes to the clipboard. Where the browser
// refuses (a course page's frame without allow="clipboard-write", no Clipboard API) the page said
// "Copy the address bar", which in a frame holds the course page's address, not the simulator's:
// the link is now shown in a field, selected, to copy by hand.
import { test, expect } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage, setSlider, refuseClipboard } from './helpers/sim-page.mjs';
import { startServer } from './helpers/server.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');

async function grantClipboard(context, urls) {
  for (const url of urls) await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(url).origin });
}

test('the link goes to the clipboard, with the settings changed on the page', async ({ page, context, baseURL }) => {
  await grantClipboard(context, [baseURL]);
  await openPage(page, '?compare=1&kls=-0.5,0,0.25');
  await setSlider(page, 'steer', 2.5);
  await page.getByTestId('copy-link').click();
  await expect(page.locator('#copy-link-note')).toHaveText('Link copied.');
  await expect(page.getByTestId('copy-link-box')).toBeHidden();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied).toBe(page.url());
  const q = new URL(copied).searchParams;
  expect(q.get('steer'), 'the slider just moved').toBe('2.5');
  expect(q.get('kls')).toBe('-0.5,0,0.25');
});

test('where the clipboard is refused the link is shown, selected, to copy by hand', async ({ page }) => {
  await refuseClipboard(page);
  await openPage(page, '?steer=3');
  await page.getByTestId('copy-link').click();
  const field = page.getByTestId('copy-link-field');
  await expect(page.getByTestId('copy-link-box')).toBeVisible();
  await expect(field).toBeFocused();
  expect(await field.inputValue()).toBe(page.url());
  expect(await field.evaluate((f) => [f.selectionStart, f.selectionEnd, f.value.length])).toEqual([0, page.url().length, page.url().length]);
  await expect(page.locator('body')).not.toContainText('address bar');
  // Typing in it moves nothing, and the page's keys (Space: pause) stay out of it.
  await field.press('Space');
  await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'true');
  await field.press('Escape');
  await expect(page.getByTestId('copy-link-box')).toBeHidden();
  await expect(page.getByTestId('copy-link')).toBeFocused();
  // Leaving the field closes it too.
  await page.getByTestId('copy-link').click();
  await expect(page.getByTestId('copy-link-box')).toBeVisible();
  await page.getByTestId('top-view').click();
  await expect(page.getByTestId('copy-link-box')).toBeHidden();
});

/**
 * Serves a course page from a second server (another origin: another port) with the simulator in
 * a frame, and opens it. Returns the frame and the server (to close).
 */
async function openCoursePage(page, baseURL, allow, testInfo) {
  const dir = testInfo.outputPath('course');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'index.html'), '<!doctype html><html lang="en"><title>Week 4</title><h1>Vehicle dynamics, week 4</h1>' +
    `<iframe src="${baseURL}index.html?steer=3"${allow} style="width:1000px;height:700px"></iframe></html>`);
  const server = await startServer({ dir: relative(ROOT, dir) });
  await page.goto(server.url);
  const frame = page.frameLocator('iframe');
  await expect(frame.getByTestId('play')).toHaveAttribute('data-running', 'true', { timeout: 30_000 });
  return { frame, server };
}


test('embedded in another site\'s page without allow="clipboard-write": the link is shown to copy', async ({ page, context, baseURL }, testInfo) => {
  const { frame, server } = await openCoursePage(page, baseURL, '', testInfo);
  try {
    await grantClipboard(context, [server.url, baseURL]); // as the next test: only `allow` differs
    await frame.getByTestId('copy-link').click();
    await expect(frame.getByTestId('copy-link-box')).toBeVisible();
    const url = await frame.getByTestId('copy-link-field').inputValue();
    expect(new URL(url).origin).toBe(new URL(baseURL).origin);
    expect(new URL(url).searchParams.get('steer')).toBe('3');
  } finally {
    await server.close();
  }
});

test('embedded with allow="clipboard-write", as the README shows: the link goes to the clipboard', async ({ page, context, baseURL }, testInfo) => {
  const { frame, server } = await openCoursePage(page, baseURL, ' allow="clipboard-write; clipboard-read"', testInfo);
  try {
    await grantClipboard(context, [server.url, baseURL]);
    await frame.getByTestId('copy-link').click();
    await expect(frame.locator('#copy-link-note')).toHaveText('Link copied.');
    await expect(frame.getByTestId('copy-link-box')).toBeHidden();
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(new URL(copied).searchParams.get('steer')).toBe('3');
  } finally {
    await server.close();
  }
});

test('a link rebuilds the very car: parameters go in full', async ({ page, context }) => {
  // Regression: parameters went into the address at 6 decimals, so the damped preset's computed
  // dampers came back as another car ("the paper's values except c_roll…") and 1e-7 as 0.
  await openPage(page);
  await page.getByTestId('params-open').click();
  await page.locator('#params-damped').click();
  await expect(page.locator('#params-status')).toContainText('In force: the damped preset.');
  const damped = await page.evaluate(() => window.fourws.bridge.params);
  await expect.poll(() => new URL(page.url()).searchParams.has('p.c_roll_nms_per_rad')).toBe(true);
  const page2 = await context.newPage();
  await page2.goto(page.url());
  await expect(page2.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  expect(await page2.evaluate(() => window.fourws.bridge.params)).toEqual(damped);
  await page2.getByTestId('params-open').click();
  await expect(page2.locator('#params-status')).toContainText('In force: the damped preset.');
  await page2.goto('./?p.c_m=0.0000001');
  await expect(page2.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  expect(await page2.evaluate(() => window.fourws.bridge.params.c_m)).toBe(1e-7);
  await expect.poll(() => new URL(page2.url()).searchParams.get('p.c_m')).toBe('1e-7');
});
