// Regression: the top view's scale bar (bottom left, drawn on the canvas) ran under the hint over
// the bottom right corner ("Wheel or pinch to zoom, drag to pan", HTML) on a narrow view: on a
// phone its "= 1 grid square" and the hint's words were printed over each other. Its plate could
// also reach under the close-up on views of 420–505 px (windows of about 870–980 px).
// The bar's label is now above it, so its plate is at most 241 px wide, and where the plate would
// reach the hint it sits on the hint's line, above it (the host measures where the hint is).
import { test, expect } from '@playwright/test';
import { openPage, setRunning } from './helpers/sim-page.mjs';
import { grabTopView } from './helpers/canvas-pixels.mjs';
import { installTopViewCopy } from './helpers/top-view-copy.mjs';

const SIZES = [[390, 844], [600, 900], [844, 390], [870, 700], [960, 720], [1280, 800]];

for (const [what, query, n] of [
  ['one car', '?steer=3', 1],
  ['compare mode, four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 4],
]) {
  test(`${what}: at every zoom the scale bar keeps clear of the hint and the close-up`, async ({ page }) => {
    test.setTimeout(90_000);
    await openPage(page, query);
    await installTopViewCopy(page);
    for (const [width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const r = await page.evaluate(async (n) => {
        const { TopView, view, canvas, W, H, hint } = await window.newTopViewCopy(n);
        const ctx = canvas.getContext('2d');
        // The bottom of the view, below the axes' plate (its top 70 px): the bar, the hint and the close-up.
        const band = Math.min(H - 70, 320);
        const insetShown = Object.getOwnPropertyDescriptor(TopView.prototype, 'insetShown').get;
        const picture = (bar, inset) => {
          view._drawHud = bar ? TopView.prototype._drawHud : () => {}; // the axes (top left) and the scale bar
          Object.defineProperty(view, 'insetShown', { configurable: true, get: () => inset && insetShown.call(view) });
          view.dirty = true;
          view.draw();
          return ctx.getImageData(0, H - band, W, band).data;
        };
        const differ = (a, b, i) => a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2];
        const out = { shown: false, scales: 0, minBar: Infinity, underHint: 0, underInset: 0, lowest: 0, hint, H };
        // Scales from 9 to 45 px/m: the bar's 1-2-5 length goes through its whole range (90–225 px) twice.
        for (let k = 0; k <= 16; k++) {
          view.camera.scale = 9 * Math.pow(5, k / 16);
          const barOnly = picture(true, false), none = picture(false, false), insetOnly = picture(false, true);
          out.shown = out.shown || view.insetShown;
          let bar = 0;
          for (let y = 0; y < band; y++) {
            for (let x = 0; x < W; x++) {
              const i = 4 * (y * W + x);
              if (!differ(barOnly, none, i)) continue;
              bar++;
              const Y = H - band + y;
              out.lowest = Math.max(out.lowest, Y);
              if (x >= hint.left && x < hint.right && Y >= hint.top && Y < hint.bottom) out.underHint++;
              if (differ(insetOnly, none, i)) out.underInset++;
            }
          }
          out.minBar = Math.min(out.minBar, bar);
          out.scales++;
        }
        return out;
      }, n);
      const at = `at ${width} × ${height}`;
      expect(r.minBar, `the scale bar is drawn at every zoom ${at}`).toBeGreaterThan(300);
      expect(r.underHint, `pixels of the scale bar under the hint ${at}`).toBe(0);
      expect(r.underInset, `pixels of the scale bar under the close-up ${at}`).toBe(0);
      if (width >= 1280) {
        expect(r.shown, `the close-up is shown ${at}`).toBe(true);
        // Lifted only where it must be: on a wide view it keeps the bottom line beside the hint.
        expect(r.lowest, `the bar's lowest pixel row ${at}`).toBeGreaterThan(r.hint.top);
      }
    }
  });
}

test('the page measures the hint: on a phone the top view drawn in its worker keeps the scale bar off it', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await openPage(page, '');
  await setRunning(page, false);
  await page.evaluate(() => document.querySelector('#top-view').scrollIntoView());
  const shot = await grabTopView(page);
  expect(shot.worker, 'the top view is drawn in its worker').toBe(true);
  const r = await page.evaluate(() => {
    const img = window.topViewPixels;
    const c = document.querySelector('#top-view').getBoundingClientRect();
    const h = document.querySelector('.view-hint').getBoundingClientRect();
    const k = img.width / c.width; // device px per CSS px
    // The scale bar's plate darkens the ground under it: count its pixels in a rectangle.
    const ground = [0x1a, 0x21, 0x2c];
    const plate = (x0, y0, x1, y1) => {
      let count = 0;
      for (let y = Math.floor(y0 * k); y < Math.ceil(y1 * k); y++) {
        for (let x = Math.floor(x0 * k); x < Math.ceil(x1 * k); x++) {
          const i = 4 * (y * img.width + x);
          if (img.data[i] < ground[0] - 4 && img.data[i + 1] < ground[1] - 4 && img.data[i + 2] < ground[2] - 4) count++;
        }
      }
      return count;
    };
    const hx = h.left - c.left, hy = h.top - c.top;
    return {
      underHint: plate(hx, hy, hx + h.width, Math.min(c.height, hy + h.height)),
      nearBottomLeft: plate(0, c.height - 90, 200, c.height),
    };
  });
  expect(r.nearBottomLeft, 'the scale bar\'s plate is drawn bottom left').toBeGreaterThan(2000);
  expect(r.underHint, 'plate pixels under the hint').toBe(0);
});
