// Regression: on a desktop window too short (or too narrow, so that the bars above wrap) for the
// top view's 300 px minimum, the view pane clipped the canvas's bottom, and with it the scale bar:
// the page was fixed to the window with `overflow: hidden`, so nothing could reach it (1180 × 680
// lost 34 px of the canvas with one car; with four cars' bar, 870 × 640 showed 12 of its 300 px). Now
// the layout keeps the view's minimum and the page scrolls; windows where it fits are unchanged:
// no page scroll, the right column scrolls on its own.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';

/** Where the top view's canvas, its pane, the right column and the footer are, in page px. */
function boxes(page) {
  return page.evaluate(() => {
    const at = (sel) => {
      const r = document.querySelector(sel).getBoundingClientRect();
      return { top: r.top + scrollY, bottom: r.bottom + scrollY, height: r.height };
    };
    const side = document.querySelector('.side-pane');
    return {
      canvas: at('[data-testid="top-view"]'), pane: at('.view-pane'), side: at('.side-pane'), footer: at('.footer'),
      sideScrolls: side.scrollHeight > side.clientHeight + 1,
      pageHeight: document.documentElement.scrollHeight, windowHeight: innerHeight,
    };
  });
}

for (const [what, query] of [
  ['one car', '?steer=3'],
  ['compare mode, four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19'],
]) {
  test(`${what}: the whole top view, scale bar included, can be seen on short desktop windows`, async ({ page }) => {
    test.setTimeout(90_000);
    await openPage(page, query);
    for (const [width, height] of [[1280, 620], [1180, 680], [1180, 760], [1000, 640], [870, 640], [862, 900]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const b = await boxes(page);
      const at = `at ${width} × ${height}`;
      expect(b.canvas.height, `the top view keeps its minimum ${at}`).toBeGreaterThanOrEqual(299.5);
      expect(b.canvas.bottom, `the canvas ends inside its pane ${at}`).toBeLessThanOrEqual(b.pane.bottom);
      expect(b.footer.top, `the footer comes after the panes ${at}`).toBeGreaterThanOrEqual(Math.max(b.pane.bottom, b.side.bottom));
      // Scrolled to the end, the canvas's bottom edge (where the scale bar is drawn) is on screen and not under anything.
      await page.evaluate(() => scrollTo(0, document.documentElement.scrollHeight));
      const seen = await page.evaluate(() => {
        const c = document.querySelector('[data-testid="top-view"]');
        const r = c.getBoundingClientRect();
        return r.bottom <= innerHeight && document.elementFromPoint(r.left + 20, r.bottom - 4) === c;
      });
      expect(seen, `the canvas's bottom edge can be scrolled into view ${at}`).toBe(true);
      await page.evaluate(() => scrollTo(0, 0));
    }
    for (const [width, height] of [[1280, 720], [1440, 900], [1920, 1080]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const b = await boxes(page);
      const at = `at ${width} × ${height}`;
      expect(b.pageHeight, `the page fits the window ${at}`).toBeLessThanOrEqual(b.windowHeight);
      expect(b.canvas.height, `the top view takes the spare height ${at}`).toBeGreaterThan(320);
      expect(b.sideScrolls, `the right column scrolls on its own ${at}`).toBe(true);
      expect(b.side.bottom, `the right column ends with the view pane ${at}`).toBeCloseTo(b.pane.bottom, 0);
    }
  });
}
