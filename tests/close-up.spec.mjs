// Regressions in the top view's close-up (bottom right: the cars pointing up, their steer angles):
// - the hint under it ("Wheel or pinch to zoom, drag to pan", HTML over the canvas) ran into the
//   rear angle's label wherever the box was full height (one car on a usual window);
// - the wheels' guide lines and the heading line ran through the front label ("front δf +2.0°"),
//   and the rear guide lines into the rear labels;
// - in compare mode the box kept one car's height, its lower half empty.
// Drawn by the page's own TopView (helpers/top-view-copy.mjs) at the page's sizes: what the
// cars add and what the labels add to the picture are compared row by row.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';
import { installTopViewCopy } from './helpers/top-view-copy.mjs';

for (const [what, query, n] of [
  ['one car', '?steer=3', 1],
  ['compare mode, three cars', '?steer=3&compare=1&kls=-0.3,0,0.3', 3],
  ['compare mode, four cars', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 4],
]) {
  test(`${what}: the close-up's labels, its cars and the hint under it keep clear of each other`, async ({ page }) => {
    test.setTimeout(60_000);
    await openPage(page, query);
    await installTopViewCopy(page);
    for (const [width, height] of [[1280, 720], [1280, 800], [1440, 900], [1920, 1080]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const r = await page.evaluate(async (n) => {
        // One picture of the view, parked cars steered 2° (so their guide lines point straight at
        // the labels), with the close-up's cars, its text or all of it left out.
        let W = 0, H = 0, hint = null;
        const draw = async (leave) => {
          const copy = await window.newTopViewCopy(n);
          const { TopView, view, canvas } = copy;
          ({ W, H, hint } = copy);
          for (const car of view.cars) Object.assign(car, { deltaF: 0.035, deltaR: 0.035 * 0.3, kl: 0.3 });
          if (leave === 'inset') Object.defineProperty(view, 'insetShown', { get: () => false });
          if (leave === 'cars') view._drawCar = function (ctx, car, x, y, psi, px, full, body) {
            if (full) TopView.prototype._drawCar.call(this, ctx, car, x, y, psi, px, full, body);
          };
          if (leave === 'text') view._paintInset = function (ctx, ...rest) {
            const fillText = ctx.fillText;
            ctx.fillText = () => {};
            TopView.prototype._paintInset.call(this, ctx, ...rest);
            ctx.fillText = fillText;
          };
          view.dirty = true;
          view.draw();
          return { px: canvas.getContext('2d').getImageData(0, 0, W, H).data, shown: view.insetShown, h: view.insetH };
        };
        const all = await draw(null), noInset = await draw('inset'), noCars = await draw('cars'), noText = await draw('text');
        // Rows (and columns) where two pictures differ, inside a rectangle.
        const diff = (a, b, x0, y0, x1, y1) => {
          const rows = new Set();
          let count = 0;
          for (let y = Math.max(0, Math.floor(y0)); y < Math.min(H, Math.ceil(y1)); y++) {
            for (let x = Math.max(0, Math.floor(x0)); x < Math.min(W, Math.ceil(x1)); x++) {
              const i = 4 * (y * W + x);
              if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) { rows.add(y); count++; }
            }
          }
          return { rows, count };
        };
        const underHint = diff(all.px, noInset.px, hint.left, hint.top, hint.right, hint.bottom).count;
        const inset = diff(all.px, noInset.px, 0, 0, W, H).count;
        const carRows = diff(all.px, noCars.px, W / 2, 0, W, H).rows;
        const textRows = diff(all.px, noText.px, W / 2, 0, W, H).rows;
        const shared = [...carRows].filter((y) => textRows.has(y));
        return { shown: all.shown, h: all.h, underHint, inset, carRows: carRows.size, textRows: textRows.size, shared };
      }, n);
      const at = `at ${width} × ${height}`;
      expect(r.shown, `the close-up is shown ${at}`).toBe(true);
      expect(r.inset, `the close-up draws something ${at}`).toBeGreaterThan(1000);
      expect(r.carRows, `its cars draw something ${at}`).toBeGreaterThan(40);
      expect(r.textRows, `its labels draw something ${at}`).toBeGreaterThan(20);
      expect(r.underHint, `nothing of the close-up under the hint ${at}`).toBe(0);
      expect(r.shared, `no row holds both a label and a car or its guide lines ${at}`).toEqual([]);
      if (n > 1) expect(r.h, `the box no taller than its cars need ${at}`).toBeLessThan(185);
    }
  });
}
