// Regression: on a phone the Export menu's body ran off the window's left edge (62 px of it at
// 320 px: "Run data" read "ata", "Download run CSV" "load run CSV"). It hung from the Export
// button's right edge, and where "Copy link" wraps to a line of its own that edge is far from
// the window's right. Both drop-downs (the menu and the link to copy by hand) now hang from the
// toolbar's end. Checked at phone, tablet, compact and desktop sizes, one car and four.
import { test, expect } from '@playwright/test';
import { openPage, refuseClipboard } from './helpers/sim-page.mjs';

const SIZES = [[320, 700], [360, 740], [390, 844], [600, 900], [760, 1000], [844, 390], [1000, 800], [1280, 800]];

/** The element's box against the window: {left, right, W}. */
const box = (page, sel) => page.evaluate((s) => {
  const r = document.querySelector(s).getBoundingClientRect();
  return { left: r.left, right: r.right, width: r.width, W: document.documentElement.clientWidth };
}, sel);

for (const [what, query] of [
  ['one car', ''],
  ['four cars', '?compare=1&kls=-0.3,0,0.3,0.19'],
]) {
  test(`${what}: the Export menu and the link to copy by hand open inside the window at every width`, async ({ page }) => {
    test.setTimeout(90_000);
    await refuseClipboard(page);
    await openPage(page, query);
    for (const [width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(100);
      const at = `at ${width} × ${height}`;
      await page.locator('#export-menu summary').click();
      await expect(page.locator('.menu-body')).toBeVisible();
      const m = await box(page, '.menu-body');
      expect(m.left, `the Export menu's left edge is in the window ${at}`).toBeGreaterThanOrEqual(0);
      expect(m.right, `and its right edge ${at}`).toBeLessThanOrEqual(m.W);
      expect(m.width, `it keeps its width ${at}`).toBeGreaterThanOrEqual(Math.min(440, m.W - 24) - 1);
      await page.locator('#export-menu summary').click();
      await expect(page.locator('.menu-body')).toBeHidden();
      await page.getByTestId('copy-link').click();
      await expect(page.getByTestId('copy-link-box')).toBeVisible();
      const c = await box(page, '[data-testid="copy-link-box"]');
      expect(c.left, `the link to copy by hand is in the window ${at}`).toBeGreaterThanOrEqual(0);
      expect(c.right, `and its right edge ${at}`).toBeLessThanOrEqual(c.W);
      await page.keyboard.press('Escape');
      await expect(page.getByTestId('copy-link-box')).toBeHidden();
    }
  });
}
