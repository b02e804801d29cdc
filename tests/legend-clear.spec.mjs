// Regression: with several cars, "Follow car" zooms and centres the view so that they all fit
// the free area, but the free area ignored the legend (top right, HTML over the canvas). On a
// phone the legend spans most of the view's width and a third of its height, and two of four
// cars drove under it. The cars now keep left of the legend where that leaves half the width,
// else below it (the host measures where the legend is, as it does the hint).
// Drawn by the page's own TopView (helpers/top-view-copy.mjs), with the page's cars.
import { test, expect } from '@playwright/test';
import { openPage, setRunning } from './helpers/sim-page.mjs';
import { installTopViewCopy } from './helpers/top-view-copy.mjs';

for (const [what, query, n] of [
  ['four cars turning right', '?steer=3&compare=1&kls=-0.3,0,0.3,0.19', 4],
  ['three cars turning left', '?steer=-4&compare=1&kls=-0.5,0,0.5', 3],
]) {
  test(`${what}: following the cars keeps every one of them off the legend, phone to desktop`, async ({ page }) => {
    test.setTimeout(60_000);
    await openPage(page, query);
    await page.evaluate(() => window.fourws.fastForward(4));
    await setRunning(page, false);
    await installTopViewCopy(page);
    for (const [width, height] of [[320, 700], [390, 844], [600, 900], [844, 390], [861, 700], [1280, 800]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(150);
      const r = await page.evaluate(async (n) => {
        const { view, W, H, legend } = await window.newTopViewCopy(n);
        view.update(window.fourws.bridge);
        view.camera.setMode('follow');
        let frames = 0;
        do view.draw(); while (view.cameraMoving && ++frames < 600);
        const cam = view.camera, g = view.geometry;
        const reach = (g.a + g.b) / 2 + 1; // m from the car's reference point to its bumpers, and a bit
        const under = [];
        view.cars.slice(0, n).forEach((c, v) => {
          const x = W / 2 + (c.x - cam.cx) * cam.scale, y = H / 2 + (c.y - cam.cy) * cam.scale;
          const d = reach * cam.scale;
          if (x + d > legend.left && x - d < legend.right && y + d > legend.top && y - d < legend.bottom) under.push(v + 1);
          if (x < 0 || x > W || y < 0 || y > H) under.push(`car ${v + 1} off the view`);
        });
        return { frames, under, scale: cam.scale };
      }, n);
      const at = `at ${width} × ${height}`;
      expect(r.frames, `the camera settles ${at}`).toBeLessThan(600);
      expect(r.under, `cars under the legend ${at} (scale ${r.scale.toFixed(1)} px/m)`).toEqual([]);
    }
  });
}

test('a narrow view folds its legend behind a button; open, the view keeps clear of it; wide, it is over the corner', async ({ page }) => {
  // Regression: on a phone the legend over the picture covered the axis key, and at 320 px most of
  // the car the camera keeps in the middle.
  await openPage(page, '?steer=2&compare=1&kls=-0.3,0,0.3,0.19');
  const legend = page.locator('.view-legend');
  const toggle = page.getByTestId('legend-toggle');
  const overlays = () => page.evaluate(() => window.fourws.topView().overlays);
  for (const [width, height, narrow] of [[320, 480, true], [390, 844, true], [844, 390, true], [861, 700, true], [1024, 768, false], [1280, 800, false]]) {
    await page.setViewportSize({ width, height });
    const at = `at ${width} × ${height}`;
    if (!narrow) {
      await expect(toggle, at).toBeHidden();
      await expect(legend, at).toBeVisible();
      await expect.poll(async () => (await overlays()).legendBottom, at).toBeGreaterThan(30);
      continue;
    }
    await expect(legend, `folded ${at}`).toBeHidden();
    await expect(toggle, at).toHaveAttribute('aria-expanded', 'false');
    await expect.poll(async () => (await overlays()).legendBottom, `nothing to keep clear ${at}`).toBe(0);
    await toggle.click();
    await expect(legend, `open ${at}`).toBeVisible();
    await expect(toggle, at).toHaveAttribute('aria-expanded', 'true');
    const [t, l] = await Promise.all([toggle.boundingBox(), legend.boundingBox()]);
    expect(l.y, `the open legend is below its button ${at}`).toBeGreaterThanOrEqual(t.y + t.height);
    await expect.poll(async () => (await overlays()).legendBottom, `the view keeps clear of the open legend ${at}`).toBeGreaterThan(30);
    await toggle.click();
    await expect(legend, `folded again ${at}`).toBeHidden();
  }
});
