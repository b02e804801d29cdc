// Regression: on a portrait tablet (768 × 1024: the stacked layout, 640–860 px wide) the top
// bar's transport wrapped as a flex row and left "Simulated time" alone on a line of its own, a
// row of the first screen for one number. There the buttons and the time now share the first line
// and the time scale, the steering input and its amplitude the second; wider windows keep the
// transport on one line or beside the title. Tab order stays the document's.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

const PORTRAIT = [[640, 900], [768, 1024], [800, 1280], [820, 1180], [860, 1000]];
const WIDER = [[861, 1000], [1024, 1366], [1280, 800], [1440, 900]];

/** In a window of `width` × `height`: the window's width W and the transport's items (test id or class, window px). */
async function transportAt(page, width, height) {
  await page.setViewportSize({ width, height });
  await page.waitForTimeout(150);
  return page.evaluate(() => ({
    W: innerWidth,
    all: [...document.querySelector('.transport').children].map((el) => {
      const r = el.getBoundingClientRect();
      return {
        what: el.dataset.testid || el.querySelector('[data-testid]')?.dataset.testid || el.className,
        top: r.top, bottom: r.bottom, left: r.left, right: r.right,
      };
    }),
  }));
}

const overlap = (a, b) => Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 10;

test('a portrait tablet: the simulated time shares the buttons\' line, the steering input\'s fields the next', async ({ page }) => {
  await openPage(page, '');
  for (const [width, height] of PORTRAIT) {
    const { W, all } = await transportAt(page, width, height);
    const by = Object.fromEntries(all.map((i) => [i.what, i]));
    const at = `at ${width} × ${height}`;
    const time = by['sim-time'], play = by.play;
    expect(overlap(time, play), `${at}: the time is on the buttons' line`).toBe(true);
    for (const id of ['step', 'reset']) expect(overlap(by[id], play), `${at}: ${id}`).toBe(true);
    for (const id of ['time-scale', 'preset', 'preset-amplitude']) {
      expect(by[id].top, `${at}: ${id} is on the second line`).toBeGreaterThan(play.bottom);
      expect(overlap(by[id], by.preset), `${at}: ${id} shares the steering input's line`).toBe(true);
    }
    for (const i of all) expect(i.right, `${at}: ${i.what} inside the window`).toBeLessThanOrEqual(W - 8);
    expect(time.right, `${at}: the time at the line's end`).toBeGreaterThan(W - 140);
  }
  // Tab order is the document's: the buttons, then the time scale, the steering input, the amplitude.
  await page.setViewportSize({ width: 768, height: 1024 });
  await page.getByTestId('reset').focus();
  await page.keyboard.press('Tab');
  await expect(page.getByTestId('time-scale')).toBeFocused();
});

test('wider windows: the transport stays on one line', async ({ page }) => {
  await openPage(page, '');
  for (const [width, height] of WIDER) {
    const { W, all } = await transportAt(page, width, height);
    const play = all.find((i) => i.what === 'play');
    for (const i of all) {
      expect(overlap(i, play), `at ${width} × ${height}: ${i.what} on the play button's line`).toBe(true);
      expect(i.right).toBeLessThanOrEqual(W - 8);
    }
  }
});
