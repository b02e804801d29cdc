// Regression: where the stacked layout hides the car, a student steering saw no car on the first
// screen. Stacked, the top bar, the sliders and the toolbar came first and the top view started at
// y = 420 px or lower on a short window (a phone on its side, a course page's frame of 800 × 600:
// at 844 × 390 not one pixel of it), and at y = 755 on a phone upright (390 × 844). On any window
// under 620 px tall the view also grew to the right column's height, 1000 px and more, with the
// car in its middle: at 1280 × 600, a laptop's browser window, the car was at y = 830.
// web/js/compact-layout.js now moves them: on a short window the transport, the sliders and the
// toolbar head the right-hand column, and the top view beside them fills the first screen and
// stays in sight while the page scrolls (compact); on a phone upright the sliders come right after
// the top view (narrow).
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

const COMPACT = [[844, 390], [932, 430], [667, 375], [800, 600], [700, 760], [1024, 600], [1280, 590], [1280, 480], [1920, 610]];

/**
 * Window px of the top view's canvas, the play button and the steering and Kl sliders, and
 * whether the steering slider's middle and the canvas's corner are the topmost elements there.
 */
function layout(page) {
  return page.evaluate(() => {
    const rect = (sel) => {
      const r = document.querySelector(sel).getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, width: r.width, height: r.height };
    };
    const steer = document.querySelector('[data-testid="steer"]');
    const s = steer.getBoundingClientRect();
    const canvas = rect('[data-testid="top-view"]');
    return {
      canvas, play: rect('[data-testid="play"]'), steer: rect('[data-testid="steer"]'), kl: rect('[data-testid="kl"]'),
      steerOnTop: document.elementFromPoint(s.left + s.width / 2, s.top + s.height / 2) === steer,
      canvasOnTop: document.elementFromPoint(canvas.left + 30, canvas.bottom - 30) === document.querySelector('[data-testid="top-view"]'),
      W: innerWidth, H: innerHeight,
    };
  });
}

const inWindow = (r, l) => r.top >= -0.5 && r.left >= -0.5 && r.bottom <= l.H + 0.5 && r.right <= l.W + 0.5;

// Phones upright, with the height a browser leaves the page under its bars, and whether the Kl
// slider fits too (not on the smallest phones: there the steering slider does).
const NARROW = [[390, 750, true], [360, 660, true], [412, 800, true], [375, 553, false], [320, 600, false]];

/** The layout at the top of the page in a window of `width` × `height`. */
async function firstScreen(page, width, height) {
  await page.setViewportSize({ width, height });
  await page.evaluate(() => scrollTo(0, 0));
  await page.waitForTimeout(150);
  return layout(page);
}

for (const [what, query] of [
  ['one car', '?steer=3'],
  ['compare mode, four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19'],
]) {
  test(`${what}: on short windows the top view, the play button and the steering slider are all on the first screen`, async ({ page }) => {
    test.setTimeout(90_000);
    await openPage(page, query);
    for (const [width, height] of COMPACT) {
      const at = `at ${width} × ${height}`;
      const l = await firstScreen(page, width, height);
      expect(inWindow(l.canvas, l), `the whole top view is on the first screen ${at}: ${JSON.stringify(l.canvas)}`).toBe(true);
      expect(l.canvas.height, `the top view takes most of the window's height ${at}`).toBeGreaterThanOrEqual(0.45 * height);
      expect(l.canvas.width, `and a good part of its width ${at}`).toBeGreaterThanOrEqual(0.4 * width);
      expect(inWindow(l.play, l), `the play button is on the first screen ${at}`).toBe(true);
      expect(inWindow(l.steer, l), `the steering slider is on the first screen ${at}`).toBe(true);
      expect(l.steerOnTop, `nothing covers the steering slider ${at}`).toBe(true);
      expect(l.canvasOnTop, `nothing covers the top view ${at}`).toBe(true);
      // Scrolled to the end (the plots, the explanation), the top view is still in sight.
      await page.evaluate(() => scrollTo(0, document.documentElement.scrollHeight));
      await page.waitForTimeout(50);
      const end = await layout(page);
      expect(inWindow(end.canvas, end), `the top view stays in sight, scrolled to the end ${at}`).toBe(true);
      const footer = await page.evaluate(() => document.querySelector('.footer').getBoundingClientRect().bottom <= innerHeight + 0.5);
      expect(footer, `the footer can be scrolled to ${at}`).toBe(true);
    }
  });

  test(`${what}: on a phone upright the top view and the steering and Kl sliders share the first screen`, async ({ page }) => {
    test.setTimeout(90_000);
    await openPage(page, query);
    for (const [width, height, klToo] of NARROW) {
      const at = `at ${width} × ${height}`;
      const l = await firstScreen(page, width, height);
      expect(inWindow(l.canvas, l), `the whole top view is on the first screen ${at}: ${JSON.stringify(l.canvas)}`).toBe(true);
      expect(l.canvas.height, `the top view takes a good part of the height ${at}`).toBeGreaterThanOrEqual(0.4 * height);
      expect(inWindow(l.steer, l), `the steering slider is on the first screen ${at}`).toBe(true);
      expect(l.steerOnTop, `nothing covers the steering slider ${at}`).toBe(true);
      // In compare mode the Kl slider is parked (each car has its own); one car: it is on screen.
      if (klToo && !query.includes('compare')) expect(inWindow(l.kl, l), `the Kl slider is on the first screen ${at}`).toBe(true);
    }
  });
}

test('turning a phone: the layout follows, and the focused slider keeps its focus and still steers', async ({ page }) => {
  test.setTimeout(60_000);
  await page.setViewportSize({ width: 844, height: 390 });
  await openPage(page, '');
  const place = () => page.evaluate(() => ({
    layout: ['is-compact', 'is-narrow'].filter((c) => document.body.classList.contains(c)).join(' ') || 'stacked',
    transportInTopBar: !!document.querySelector('.topbar .transport'),
    // In document order: where the transport, the sliders and the toolbar are against the top view.
    order: [...document.querySelectorAll('.transport, #sliders, #toolbar, .view-pane, .readouts-pane')].map((e) => e.id || e.className.split(' ')[0]),
    focused: document.activeElement && document.activeElement.dataset.testid,
  }));
  const COMPACT_ORDER = ['view-pane', 'transport', 'sliders', 'toolbar', 'readouts-pane'];
  expect(await place()).toMatchObject({ layout: 'is-compact', transportInTopBar: false, order: COMPACT_ORDER });
  const steer = page.getByTestId('steer');
  await steer.focus();
  for (const [width, height, expected] of [
    [390, 844, { layout: 'is-narrow', transportInTopBar: false, order: ['view-pane', 'sliders', 'transport', 'toolbar', 'readouts-pane'] }],
    [1024, 900, { layout: 'stacked', transportInTopBar: true, order: ['transport', 'sliders', 'toolbar', 'view-pane', 'readouts-pane'] }],
    [844, 390, { layout: 'is-compact', transportInTopBar: false, order: COMPACT_ORDER }],
  ]) {
    await page.setViewportSize({ width, height });
    await page.waitForTimeout(100);
    expect(await place(), `at ${width} × ${height}`).toEqual({ ...expected, focused: 'steer' });
  }
  const before = Number(await steer.inputValue());
  await page.keyboard.press('ArrowRight');
  expect(Number(await steer.inputValue()), 'the moved slider still takes the keys').toBeGreaterThan(before);
  // The slider still drives the model: the front wheels follow.
  await expect.poll(() => page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.deltaF))).toBeGreaterThan(0);
});

test('a banner above the layout (the address notice, the tyres past their peak): the top view still fits the first screen', async ({ page }) => {
  test.setTimeout(60_000);
  await page.setViewportSize({ width: 844, height: 390 });
  await openPage(page, '?steer=zz&wide=1');
  await expect(page.getByTestId('url-messages')).toBeVisible();
  await page.waitForTimeout(100);
  let l = await layout(page);
  expect(inWindow(l.canvas, l), `with the address notice: ${JSON.stringify(l.canvas)}`).toBe(true);
  await page.getByTestId('url-messages-close').click();
  const steer = page.getByTestId('steer');
  await steer.fill('40');
  const banner = page.locator('#status-banner');
  for (let k = 0; k < 24 && !(await banner.isVisible()); k++) await page.evaluate(() => window.fourws.fastForward(0.5));
  await expect(banner).toBeVisible();
  await page.evaluate(() => scrollTo(0, 0));
  await page.waitForTimeout(100);
  l = await layout(page);
  expect(inWindow(l.canvas, l), `with the banner past the tyres' peak: ${JSON.stringify(l.canvas)}`).toBe(true);
  expect(l.canvas.height, 'the view keeps a usable height (its pane\'s 200 px less its head)').toBeGreaterThanOrEqual(140);
});

test('a course page\'s 1000 px frame: the toolbar keeps its buttons beside the compare hint', async ({ page }) => {
  // Regression: from 1100 px down the hint took the toolbar's row and pushed Parameters, Export and
  // Copy link onto a second one, 46 px more above the top view in a frame that had none to spare.
  for (const width of [1000, 900, 1280]) {
    await page.setViewportSize({ width, height: 700 });
    if (width === 1000) await openPage(page, '');
    await page.waitForTimeout(100);
    const box = (sel) => page.locator(sel).evaluate((e) => { const r = e.getBoundingClientRect(); return { top: r.top, bottom: r.bottom }; });
    const [compare, hint, end] = [await box('#compare'), await box('#compare-hint'), await box('.toolbar-end')];
    expect(end.top, `at ${width} px the buttons share the compare button's row`).toBeLessThan(compare.bottom);
    expect(hint.bottom - hint.top, `at ${width} px the hint wraps to two lines at most`).toBeLessThan(40);
  }
});
