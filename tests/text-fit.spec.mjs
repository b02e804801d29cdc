// Regression: no live number, unit or label is cut off, from a 320 px phone to a 2560 px screen
// and on short windows (the compact layout).
// Every such text sits in a box of fixed size (style.css .live-text) that clips what does not fit
// with an ellipsis; between 861 and ~1250 px of window four readouts in a row, the sliders' values
// beside their labels and the plots' values beside their titles did not fit ("−20.0 deg/…",
// "−4.00 ° le…"), nor four compare-table columns of "+167.8" on a phone, and the sliders' values
// were 2 px taller than their boxes at any width. Style.css container queries now give each the
// room it needs. Checked with turning cars (values of 3 digits and a sign) at each width, and with
// cars nearly straight (a turn radius from 10 km up reads "> 10 km", not its growing number of km).
// The sliders' ticks keep apart too (a narrow slider leaves out "phase" and the km/h), each
// drop-down is as wide as its widest option, and no button's text takes two lines.
import { test, expect } from '@playwright/test';
import { openPage, setRunning, setSlider } from './helpers/sim-page.mjs';

const WIDTHS = [320, 375, 600, 759, 760, 800, 820, 861, 900, 1000, 1100, 1180, 1250, 1366, 1920, 2560];
// Each width at a tall window, then short ones (the compact layout: a phone on its side, a course
// page's frame, a short laptop window), where the sliders and the readouts share a column.
const SIZES = [...WIDTHS.map((w) => [w, w < 861 ? 900 : 800]), [667, 375], [844, 390], [800, 600], [1024, 600], [1280, 480], [1920, 610]];

/** The visible texts whose box is smaller than their content: ["testid or class: text"]. */
function cutOff(page) {
  return page.evaluate(() => [...document.querySelectorAll('.live-text, .readout-label, .compare-table td, .compare-table th, .vehicle input[type="number"]')]
    .filter((e) => e.offsetParent !== null && (e.scrollWidth > e.clientWidth + 0.5 || e.scrollHeight > e.clientHeight + 0.5))
    .map((e) => (e.closest('[data-testid]')?.dataset.testid || e.className) + ` ${e.scrollWidth}×${e.scrollHeight} in ${e.clientWidth}×${e.clientHeight}: ` + JSON.stringify(e.value ?? e.textContent)));
}

// After the saw the cars drive nearly straight: turn radii of hundreds to thousands of km, which
// the compare table printed in full ("6418.9 km" in a cell for six characters on a phone).
const NEARLY_STRAIGHT = async (page) => {
  await page.evaluate(() => window.fourws.fastForward(7));
  await setRunning(page, false);
  const radii = await page.evaluate(() => [...document.querySelectorAll('[data-testid^="radius"]')]
    .filter((e) => e.offsetParent !== null).map((e) => [Number(e.dataset.value), e.textContent]));
  const far = radii.filter(([r]) => Number.isFinite(r) && Math.abs(r) >= 1e4);
  expect(far.length, `cars turning on more than 10 km: ${JSON.stringify(radii)}`).toBeGreaterThan(0);
  for (const [r, text] of far) expect(text, `the radius ${r} m`).toMatch(/(^|radius)> ?10 km/);
};

// Past the bounds (readouts.js PLAUSIBLE): "< −360 deg/s" was cut to "< −360 de…" from 861 px up.
// (Opened driving straight, so that it still plays when openPage looks; then steered hard, and
// paused at a moment a yaw rate shows its bound, which it does for a tenth of a second at a time.)
const BEYOND_BOUNDS = async (page) => {
  await setRunning(page, false);
  await setSlider(page, 'steer', -68.75);
  await page.getByTestId('reset').click();
  await expect.poll(() => page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.t))).toBe(0);
  const paused = await page.evaluate(async () => {
    const play = document.querySelector('[data-testid="play"]');
    const yawBeyond = () => [...document.querySelectorAll('[data-testid^="yaw-rate"]')].some((e) => e.offsetParent !== null && e.dataset.range === 'beyond');
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
    for (let k = 0; k < 300; k++) {
      if (play.getAttribute('data-running') !== 'true') play.click();
      await window.fourws.fastForward(0.01, { frameS: 0.01 });
      if (!yawBeyond()) continue;
      if (play.getAttribute('data-running') === 'true') play.click();
      await frame();
      await frame();
      if (yawBeyond()) return true;
    }
    return false;
  });
  expect(paused, 'paused with a yaw rate at its bound').toBe(true);
  expect(await page.locator('[data-range="beyond"]:visible').count(), 'and the lateral acceleration at its').toBeGreaterThanOrEqual(2);
};

for (const [what, query, settle] of [
  ['one car, wide range', '?steer=-10&kl=-0.5&speed=25&wide=1'],
  // (Kl boxes of five characters: "−0.43" showed as "-0.4" in a box 7 px too narrow.)
  ['compare mode, four cars', '?steer=9&compare=1&kls=-0.55,0,0.45,-0.43&speed=25'],
  ['one car nearly straight after the saw', '?kl=0.25&preset=saw', NEARLY_STRAIGHT],
  ['compare mode, four cars nearly straight after the saw', '?compare=1&kls=-0.5,0,0.5,0.25&preset=saw', NEARLY_STRAIGHT],
  ['one car beyond the bounds', '?speed=60&wide=1&kl=1', BEYOND_BOUNDS],
  ['compare mode, four cars beyond the bounds', '?speed=60&wide=1&compare=1&kls=1,0.9,0.8,1', BEYOND_BOUNDS],
]) {
  test(`${what}: every live number, unit and label fits its box at every window width`, async ({ page }) => {
    test.setTimeout(90_000);
    await openPage(page, query);
    if (settle) {
      await settle(page);
    } else {
      await page.waitForTimeout(3500); // the turn develops: headings past ±100°, yaw rates of ±20 deg/s
      await setRunning(page, false);
    }
    for (const [width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const at = `at ${width} × ${height}`;
      expect(await cutOff(page), `cut off ${at}`).toEqual([]);
      expect(await crowdedTicks(page), `slider ticks run together ${at}`).toEqual([]);
      expect(await narrowedSelects(page), `drop-downs too narrow for their options ${at}`).toEqual([]);
      expect(await wrappedButtons(page), `buttons whose text takes two lines ${at}`).toEqual([]);
    }
  });
}

/**
 * The visible drop-downs narrower than their widest option ("ramp: steer in over 1 s, then hold (p"
 * was all the steering input showed of its option): their width with and without their max-width.
 */
function narrowedSelects(page) {
  return page.evaluate(() => [...document.querySelectorAll('select')].filter((e) => e.offsetParent !== null).flatMap((e) => {
    const shown = e.getBoundingClientRect().width;
    const old = e.style.maxWidth;
    e.style.maxWidth = 'none';
    const natural = e.getBoundingClientRect().width;
    e.style.maxWidth = old;
    return natural > shown + 0.5 ? [`${e.dataset.testid || e.id}: ${Math.round(natural)} px wide shown in ${Math.round(shown)}`] : [];
  }));
}

/** The visible buttons with a text that wraps ("Copy / link" on a 320 px phone, in a 34 px tall button). */
function wrappedButtons(page) {
  return page.evaluate(() => [...document.querySelectorAll('.btn')].filter((b) => b.offsetParent !== null).flatMap((b) => {
    const walker = document.createTreeWalker(b, NodeFilter.SHOW_TEXT);
    const range = document.createRange();
    for (let t = walker.nextNode(); t; t = walker.nextNode()) {
      if (!t.data.trim()) continue;
      range.selectNodeContents(t);
      if (new Set([...range.getClientRects()].map((r) => Math.round(r.top))).size > 1) return [JSON.stringify(b.textContent.trim())];
    }
    return [];
  }));
}

/** Slider ticks (under each slider: "−10° left", "straight", …) closer than 6 px to the next or past the slider. */
function crowdedTicks(page) {
  return page.evaluate(() => [...document.querySelectorAll('.slider-ticks')].flatMap((row) => {
    const box = row.getBoundingClientRect();
    const spans = [...row.children].map((e) => [e.textContent, e.getBoundingClientRect()]);
    const bad = [];
    spans.forEach(([text, r], i) => {
      if (r.left < box.left - 0.5 || r.right > box.right + 0.5) bad.push(`${JSON.stringify(text)} leaves its slider`);
      const next = spans[i + 1];
      if (next && next[1].left - r.right < 6) bad.push(`${JSON.stringify(text)} and ${JSON.stringify(next[0])} ${Math.round(next[1].left - r.right)} px apart`);
      if (r.height > 20) bad.push(`${JSON.stringify(text)} wraps`);
    });
    return bad;
  }));
}

// Three sliders in a row from 760 px of window (a course page's column, a tablet held upright):
// they took a row each below 861 px, putting the top view a screen's height down.
test('the three sliders share one row from 760 px of window up, and take one each below', async ({ page }) => {
  await openPage(page, '?steer=3&kl=-0.3');
  for (const [width, row] of [[390, false], [759, false], [760, true], [800, true], [860, true], [861, true], [1280, true]]) {
    await page.setViewportSize({ width, height: 800 });
    await page.waitForTimeout(100);
    const tops = await page.evaluate(() => [...document.querySelectorAll('.slider')].map((e) => Math.round(e.getBoundingClientRect().top)));
    expect(tops.length).toBe(3);
    expect(new Set(tops).size === 1, `at ${width} px the sliders' tops are ${tops}`).toBe(row);
  }
});
