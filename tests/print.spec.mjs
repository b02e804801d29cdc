// The experiments page on paper (a teacher's handout). Regression: it printed the screen's dark
// theme (light text that Chromium darkens on a white sheet, or on black with backgrounds on), its
// form controls and buttons, figures cut by page breaks, "How to read these figures" closed, and a
// plot at the width it was drawn on screen, cut at the sheet's edge when the sheet was narrower;
// and, as printing drops backgrounds, without its title (gradient text) or the colour dots that
// tell the cars apart in the chips and legends.
import { test, expect } from '@playwright/test';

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
  const texts = await page.evaluate(() => {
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
  expect(texts.length).toBeGreaterThan(40);
  // Transparent text (the title's gradient, clipped to the text) vanishes with the background.
  const alpha = (c) => { const v = c.match(/[\d.]+/g).map(Number); return v.length > 3 ? v[3] : 1; };
  const poor = texts.filter((t) => alpha(t.fg) < 0.9 || contrast(t.fg, t.bg) < (t.large ? 3 : 4.5)).map((t) => `${t.text}: ${t.fg} on ${t.bg}`);
  expect(poor).toEqual([]);
  await expect(page.locator('.brand h1')).toHaveText('fourws');
  // The colour dots that say which car a chip or a legend entry is are backgrounds, which a
  // printer drops unless told not to.
  const dots = await page.locator('.exp-kl-swatch, .exp-swatch-dot').evaluateAll((els) =>
    els.map((el) => { const cs = getComputedStyle(el); return cs.printColorAdjust || cs.webkitPrintColorAdjust; }));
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
