// Dashes cut in JS (web/js/dashes.js) for the top view's dashed lines: the predicted paths
// (a polyline, the pattern running on across its vertices) and the turn-centre and heading lines
// (a segment, cut only where it is in view, the pattern anchored at its start so that the dashes
// stay put while the clipping changes). Run in Chromium on the built page's module.
import { test, expect } from '@playwright/test';
import { addPathRecorder } from './helpers/path-recorder.mjs';

test.beforeEach(({ page }) => addPathRecorder(page));

test('dashed polyline (the predicted paths): the pattern\'s lengths, carried across vertices, on the line', async ({ page }) => {
  await page.goto('./');
  const r = await page.evaluate(async () => {
    const { dashPolyline: dashes } = await import('./js/dashes.js');
    const rec = new PathRecorder();
    const subpaths = rec.subpaths;
    // A bent line with a repeated point: 10 + 0 + 7.5 + 20 long.
    const pts = [0, 0, 10, 0, 10, 0, 10, 7.5, 30, 7.5];
    dashes(rec, Float64Array.from(pts), 0, 5, 3, 2);
    const len = (sp) => sp.slice(1).reduce((a, p, i) => a + Math.hypot(p[0] - sp[i][0], p[1] - sp[i][1]), 0);
    // Distance of a point from the polyline.
    const off = ([x, y]) => {
      let best = Infinity;
      for (let k = 0; k + 3 < pts.length; k += 2) {
        const ax = pts[k], ay = pts[k + 1], bx = pts[k + 2], by = pts[k + 3];
        const dx = bx - ax, dy = by - ay, L = dx * dx + dy * dy;
        const u = L > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / L)) : 0;
        best = Math.min(best, Math.hypot(x - ax - u * dx, y - ay - u * dy));
      }
      return best;
    };
    // A dash that turns a corner comes as two pieces meeting there: join them.
    const dashesJoined = [];
    for (const sp of subpaths) {
      const last = dashesJoined[dashesJoined.length - 1];
      const end = last && last[last.length - 1];
      if (end && Math.hypot(end[0] - sp[0][0], end[1] - sp[0][1]) < 1e-12) last.push(...sp.slice(1));
      else dashesJoined.push([...sp]);
    }
    const starts = dashesJoined.map((sp) => sp[0]);
    // A far point (a car flung off at speed) with the view's rectangle: the dashes are cut only
    // within it, so there are few of them, all inside.
    const far = Float64Array.from([0, 0, 50, 0, 1e12, 3e11, -1e15, 0]);
    const farRec = new PathRecorder();
    const farPaths = farRec.subpaths;
    const rect = [-10, -10, 100, 60];
    dashes(farRec, far, 0, 4, 0.07, 0.06, rect);
    const outside = farPaths.flat().filter(([x, y]) => x < rect[0] - 1e-6 || x > rect[2] + 1e-6 || y < rect[1] - 1e-6 || y > rect[3] + 1e-6).length;
    return {
      lengths: dashesJoined.map(len),
      worstOff: Math.max(...subpaths.flat().map(off)),
      starts,
      far: { dashes: farPaths.length, outside },
    };
  });
  // 37.5 long, 3 on and 2 off: 7 whole dashes and a last one of 2.5.
  expect(r.lengths.length).toBe(8);
  for (const l of r.lengths.slice(0, -1)) expect(l).toBeCloseTo(3, 9);
  expect(r.lengths[7]).toBeCloseTo(2.5, 9);
  expect(r.worstOff).toBeLessThan(1e-9);
  // The dash round the corner at (10, 0) is bent: from (10 − 0, 0)… it starts at 10 along the line.
  expect(r.starts[2][0]).toBeCloseTo(10, 9);
  expect(r.starts[2][1]).toBeCloseTo(0, 9);
  expect(r.starts[3][0]).toBeCloseTo(10, 9);
  expect(r.starts[3][1]).toBeCloseTo(5, 9);
  // Only the ~100 m of line inside the rectangle is cut: about 800 dashes of 0.13 m, all inside.
  expect(r.far.outside).toBe(0);
  expect(r.far.dashes).toBeGreaterThan(300);
  expect(r.far.dashes).toBeLessThan(3000);
});

test('dashed segment, clipped: the same dashes as the whole line, only within the part kept', async ({ page }) => {
  await page.goto('./');
  const r = await page.evaluate(async () => {
    const { dashSegment } = await import('./js/dashes.js');
    // A to B: 100 long along a diagonal, dashes 3 on 2 off.
    const [ax, ay, bx, by] = [10, 20, 10 + 60, 20 + 80];
    const along = ([x, y]) => Math.hypot(x - ax, y - ay);
    const whole = new PathRecorder();
    dashSegment(whole, ax, ay, bx, by, 3, 2);
    const part = new PathRecorder();
    dashSegment(part, ax, ay, bx, by, 3, 2, 0.333, 0.5);
    const none = new PathRecorder();
    dashSegment(none, ax, ay, bx, by, 3, 2, 0.5, 0.5);
    return {
      whole: whole.subpaths.map((s) => s.map(along)),
      part: part.subpaths.map((s) => s.map(along)),
      none: none.subpaths.length,
    };
  });
  expect(r.whole.length).toBe(20);
  r.whole.forEach(([a, b], k) => {
    expect(a).toBeCloseTo(5 * k, 9);
    expect(b).toBeCloseTo(5 * k + 3, 9);
  });
  // 33.3 to 50: the end of the dash at 30–33 (none: it ends before), 35–38, 40–43, 45–48.
  expect(r.part.length).toBe(3);
  expect(r.part[0][0]).toBeCloseTo(35, 9);
  expect(r.part[2][1]).toBeCloseTo(48, 9);
  const r2 = await page.evaluate(async () => {
    const { dashSegment } = await import('./js/dashes.js');
    const ctx = new PathRecorder();
    dashSegment(ctx, 0, 0, 100, 0, 3, 2, 0.36, 0.5); // starts inside the dash at 35–38
    return ctx.pts;
  });
  expect(r2[0][0]).toBeCloseTo(36, 9);
  expect(r2[1][0]).toBeCloseTo(38, 9);
  expect(r.none).toBe(0);
});
