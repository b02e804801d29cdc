// Both pages on paper (a teacher's handout).
//
// The experiments page. Regression: it printed the screen's dark
// theme (light text that Chromium darkens on a white sheet, or on black with backgrounds on), its
// form controls and buttons, figures cut by page breaks, "How to read these figures" closed, and a
// plot at the width it was drawn on screen, cut at the sheet's edge when the sheet was narrower;
// and, as printing drops backgrounds, without its title (gradient text) or the colour dots that
// tell the cars apart in the chips and legends.
//
// The simulator page. Regression: it printed the screen's dark theme too, with its title gone
// (gradient text), its buttons, menus and hints that only work on screen, the colour of its
// slider tracks, legend swatches and phase tags dropped, and the plots' panel cut by a page break.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

/** Contrast ratio (WCAG) of two CSS rgb()/rgba() colours, the second opaque. */
function contrast(fg, bg) {
  const parse = (c) => c.match(/[\d.]+/g).map(Number);
  const lum = ([r, g, b]) => {
    const f = (v) => ((v /= 255) <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4);
    return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
  };
  const [a, b] = [lum(parse(fg)), lum(parse(bg))];
  return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
}

/** Every visible text on the sheet with its colour and what is behind it (the page, a panel, a chip
 * or a plot's sheet). */
function sheetTexts(page) {
  return page.evaluate(() => {
    const out = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!n.data.trim() || !el.checkVisibility({ visibilityProperty: true })) continue;
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.height === 0) continue;
      let bg = 'rgb(255, 255, 255)';
      for (let e = el; e; e = e.parentElement) {
        const c = getComputedStyle(e).backgroundColor;
        if (c !== 'rgba(0, 0, 0, 0)' && c !== 'transparent') { bg = c; break; }
      }
      const cs = getComputedStyle(el);
      const px = parseFloat(cs.fontSize);
      const large = px >= 24 || (px >= 18.66 && Number(cs.fontWeight) >= 700);
      out.push({ text: n.data.trim().slice(0, 40), fg: cs.color, bg, large, opacity: cs.opacity });
    }
    return out;
  });
}

/** Each element's print-color-adjust ('exact': its backgrounds print). */
function printColorAdjust(locator) {
  return locator.evaluateAll((els) =>
    els.map((el) => { const cs = getComputedStyle(el); return cs.printColorAdjust || cs.webkitPrintColorAdjust; }));
}

/** How many A4 sheets the page prints on (the PDF's page count). */
async function sheets(page, landscape = false) {
  const pdf = (await page.pdf({ format: 'A4', landscape })).toString('latin1');
  const counts = [...pdf.matchAll(/\/Type \/Pages\b[^>]*?\/Count (\d+)|\/Count (\d+)[^>]*?\/Type \/Pages\b/g)].map((m) => Number(m[1] ?? m[2]));
  expect(counts.length, 'one page tree in the PDF').toBe(1);
  return counts[0];
}

/** The texts below WCAG AA, 4.5:1 (3:1 for large text); transparent text (a gradient clipped to
 * the text) vanishes with the background. */
function poorContrast(texts) {
  const alpha = (c) => { const v = c.match(/[\d.]+/g).map(Number); return v.length > 3 ? v[3] : 1; };
  return texts.filter((t) => alpha(t.fg) < 0.9 || contrast(t.fg, t.bg) < (t.large ? 3 : 4.5)).map((t) => `${t.text}: ${t.fg} on ${t.bg}`);
}

test.describe('the experiments page', () => {
  test.beforeEach(async ({ page }) => {
    await page.setViewportSize({ width: 1400, height: 900 }); // two columns of figures on screen
    await page.goto('./experiments.html');
    await expect(page.getByTestId('exp-status')).toHaveText('ready', { timeout: 30_000 });
    await expect(page.getByTestId('exp-print-settings')).toBeHidden(); // a line for paper only
  });

  test('printed, the experiments page is dark on white, with its settings as text and no controls', async ({ page }) => {
    await page.emulateMedia({ media: 'print' });
    const body = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    expect(body).toBe('rgb(255, 255, 255)');
    await expect(page.getByTestId('exp-print-settings'))
      .toHaveText('Settings: ramp steer, 20 m/s, amplitude A = 2°, car: paper (undamped).');
    for (const id of ['exp-input', 'exp-speed', 'exp-amplitude', 'exp-preset', 'exp-kl-add', 'exp-status']) {
      await expect(page.getByTestId(id)).toBeHidden();
    }
    expect(await page.locator('.exp-png').count()).toBe(10);
    for (const b of await page.locator('.exp-png').all()) await expect(b).toBeHidden();
    await expect(page.getByTestId('exp-kl-list')).toContainText('Kl = +0.3 (positive phase)');

    // Every text on the sheet, against what is behind it (the page, a panel, a chip or a plot's
    // sheet): WCAG AA, 4.5:1 (3:1 for large text).
    const texts = await sheetTexts(page);
    expect(texts.length).toBeGreaterThan(40);
    expect(poorContrast(texts)).toEqual([]);
    await expect(page.locator('.brand h1')).toHaveText('fourws');
    // The colour dots that say which car a chip or a legend entry is are backgrounds, which a
    // printer drops unless told not to.
    const dots = await printColorAdjust(page.locator('.exp-kl-swatch, .exp-swatch-dot'));
    expect(dots.length).toBeGreaterThan(3);
    expect(dots.every((d) => d === 'exact'), dots.join()).toBe(true);
  });

  test('printed, each figure is one block a page break does not cut, its plot scaled to the sheet', async ({ page }) => {
    const onScreen = await page.locator('.exp-sheet canvas').first().evaluate((c) => c.getBoundingClientRect().width);
    await page.emulateMedia({ media: 'print' });
    const figs = await page.locator('.exp-fig').evaluateAll((els) => els.map((el) => getComputedStyle(el).breakInside));
    expect(figs).toEqual(Array(10).fill('avoid'));
    // One column: a plot as wide as the sheet, whatever size its canvas was drawn at (printing does
    // not redraw it: here its bitmap is made a third of that and half as tall to show that).
    const sizes = await page.locator('.exp-sheet').evaluateAll((sheets) => sheets.map((s) => {
      const c = s.querySelector('canvas');
      c.width = 300;
      c.height = 50;
      const box = s.getBoundingClientRect(), cr = c.getBoundingClientRect();
      const pad = parseFloat(getComputedStyle(s).paddingLeft) + parseFloat(getComputedStyle(s).paddingRight);
      return { sheet: box.width - pad - 2, left: cr.left - box.left, right: box.right - cr.right, w: cr.width, h: cr.height };
    }));
    for (const s of sizes) {
      expect(s.w).toBeGreaterThan(onScreen * 1.5);
      expect(Math.abs(s.w - s.sheet)).toBeLessThan(2);
      expect(s.left).toBeGreaterThanOrEqual(0);
      expect(s.right).toBeGreaterThanOrEqual(0);
      expect(Math.abs(s.h - (s.w * 50) / 300)).toBeLessThan(1.5);
    }
  });

  test('printing opens "How to read these figures" for the sheet, and closes it again after', async ({ page }) => {
    const details = page.locator('details.exp-explain');
    await expect(details).not.toHaveAttribute('open');
    await page.evaluate(() => dispatchEvent(new Event('beforeprint')));
    await expect(details).toHaveAttribute('open');
    await page.evaluate(() => dispatchEvent(new Event('afterprint')));
    await expect(details).not.toHaveAttribute('open');
    // One the reader opened stays open.
    await details.locator('summary').click();
    await page.evaluate(() => { dispatchEvent(new Event('beforeprint')); dispatchEvent(new Event('afterprint')); });
    await expect(details).toHaveAttribute('open');
  });
});

test.describe('the simulator page', () => {
  test('printed, the simulator is dark on white, its settings as they read and no buttons', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openPage(page, '?steer=3&kl=-0.3');
    await page.waitForTimeout(1500);
    await page.emulateMedia({ media: 'print' });
    expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe('rgb(255, 255, 255)');
    const texts = await sheetTexts(page);
    expect(texts.length).toBeGreaterThan(60);
    expect(poorContrast(texts)).toEqual([]);
    await expect(page.locator('.brand h1')).toHaveText('fourws');

    // What only works on screen is left out...
    for (const id of ['play', 'step', 'reset', 'compare', 'params-open', 'export-menu', 'copy-link', 'camera-follow',
      'camera-fit', 'zoom-in', 'zoom-out', 'predict-always', 'predict-horizon']) {
      await expect(page.getByTestId(id), id).toBeHidden();
    }
    await expect(page.locator('#toolbar')).toBeHidden(); // with one car, nothing of it is left
    await expect(page.locator('.view-hint')).toBeHidden();
    await expect(page.locator('.footer span', { hasText: 'Keys:' })).toBeHidden();
    // ...and the run's settings and state are on the sheet as they read on screen.
    for (const id of ['steer', 'kl', 'speed-target', 'time-scale', 'preset', 'sim-time', 'top-view', 'plot-yaw-rate', 'plot-lat-accel']) {
      await expect(page.getByTestId(id), id).toBeVisible();
    }
    await expect(page.locator('.sliders')).toContainText('+3.00');
    await expect(page.locator('.sliders')).toContainText('−0.30');
    await expect(page.locator('.readouts-pane')).toContainText('Yaw rate');
    // The colours that say what a mark is are backgrounds, which a printer drops unless told not to:
    // the legend's swatches (on its dark plate over the dark top view), the phase tags, the tracks.
    const adjust = await printColorAdjust(page.locator('.view-legend, .view-legend .swatch, .tag, .slider-track input'));
    expect(adjust.length).toBeGreaterThan(10);
    expect(adjust.every((a) => a === 'exact'), adjust.join()).toBe(true);
  });

  test('printed in compare mode, the cars and their Kl stay, and no panel is cut by a page break', async ({ page }) => {
    await page.setViewportSize({ width: 1280, height: 800 });
    await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19&steer=2');
    await page.emulateMedia({ media: 'print' });
    await expect(page.locator('#vehicles')).toBeVisible();
    for (const v of [0, 1, 2, 3]) await expect(page.getByTestId('kl-' + v)).toBeVisible();
    await expect(page.getByTestId('vehicle-remove').first()).toBeHidden();
    await expect(page.getByTestId('compare')).toBeHidden();
    const breaks = await page.locator('.sliders, .view-pane, .readouts-pane, .plots-pane, .explain:not([hidden])')
      .evaluateAll((els) => els.filter((el) => el.checkVisibility()).map((el) => getComputedStyle(el).breakInside));
    expect(breaks.length).toBeGreaterThanOrEqual(5);
    expect(breaks.every((b) => b === 'avoid'), breaks.join()).toBe(true);
    expect(poorContrast(await sheetTexts(page))).toEqual([]);
    // The page prints: two A4 sheets here.
    expect(await sheets(page)).toBe(2);
  });

  test('printed from a short window, the sheet keeps its arrangement, the top view its proportions, and no sheet is blank', async ({ page }) => {
    // A phone on its side: the compact layout, whose controls sit beside a window-tall top view.
    await page.setViewportSize({ width: 844, height: 390 });
    await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19&steer=2');
    await expect(page.locator('body')).toHaveClass(/is-compact/);
    // Printing lays the page out on the sheet, where the compact layout's queries do not match:
    // the elements moved back while the sheets were laid out left a third, blank one.
    expect(await sheets(page)).toBe(2);
    await expect(page.locator('body')).toHaveClass(/is-compact/);
    await page.emulateMedia({ media: 'print' });
    // The top view's bitmap is drawn for the window: on the sheet it is scaled, not stretched.
    const view = await page.getByTestId('top-view').evaluate((c) => {
      const cs = getComputedStyle(c);
      return { fit: cs.objectFit, h: c.getBoundingClientRect().height, wrapH: c.parentElement.getBoundingClientRect().height };
    });
    expect(view.fit).toBe('contain');
    expect(view.h).toBeCloseTo(360, 0);
    expect(view.wrapH).toBeCloseTo(360, 0);
  });

  test('printed on a landscape sheet, the readouts, the plots and the explanation are on it', async ({ page }) => {
    // Regression: a landscape sheet (1123 × 794 px, A4) matched the desktop layout's query, whose
    // size containment of the right column gave it no height on paper: the readouts, the plots
    // and the explanation sat under the footer, and the sheets had the top view alone.
    await page.setViewportSize({ width: 1280, height: 800 });
    await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19&steer=2');
    await page.setViewportSize({ width: 1123, height: 794 });
    await page.emulateMedia({ media: 'print' });
    const box = (sel) => page.locator(sel).first().evaluate((el) => { const r = el.getBoundingClientRect(); return { top: r.top, bottom: r.bottom, h: r.height }; });
    const side = await box('.side-pane');
    const plots = await box('.plots-pane');
    const footer = await box('.footer');
    expect(side.h).toBeGreaterThan(500);
    expect(plots.h).toBeGreaterThan(200);
    expect(footer.top).toBeGreaterThanOrEqual(plots.bottom);
    // The plots keep the proportions they were drawn in: a fixed height stretched their text to
    // twice its width on this sheet.
    const plotFits = await page.locator('.plot-canvas').evaluateAll((cs) => cs.map((c) => {
      const r = c.getBoundingClientRect();
      const stretch = (r.width / r.height) / (c.width / c.height);
      return getComputedStyle(c).objectFit === 'contain' || Math.abs(stretch - 1) < 0.01 ? 'kept' : `stretched ${stretch.toFixed(2)}×`;
    }));
    expect(plotFits).toEqual(['kept', 'kept']);
    expect(await sheets(page, true)).toBeGreaterThanOrEqual(2);
  });
});
