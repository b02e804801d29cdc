// The top view's thinned trail (web/js/trail-path.js): it strokes a small fraction of the stored
// points, yet every stored point stays within √2 × a quarter of a device pixel of the line drawn,
// on smooth paths, spins, back-and-forth, noise, a full ring that drops its oldest points, a clear,
// and a zoom in that needs a finer tolerance. Run in Chromium on the built page's own modules.
import { test, expect } from '@playwright/test';
import { addPathRecorder } from './helpers/path-recorder.mjs';

test.beforeEach(({ page }) => addPathRecorder(page));

test('thinned trail: few vertices, every stored point within a fraction of a pixel of the line', async ({ page }) => {
  await page.goto('./');
  const results = await page.evaluate(async () => {
    const { Trail } = await import('./js/trail.js');
    const { TrailPath, TOL_DEVICE_PX } = await import('./js/trail-path.js');
    const segDist = (px, py, a, b) => {
      const dx = b[0] - a[0], dy = b[1] - a[1];
      const L = dx * dx + dy * dy;
      const u = L > 0 ? Math.max(0, Math.min(1, ((px - a[0]) * dx + (py - a[1]) * dy) / L)) : 0;
      return Math.hypot(px - a[0] - u * dx, py - a[1] - u * dy);
    };
    // Worst distance (device px) of a stored point from the drawn polyline. The vertices are
    // stored points, drawn in the points' order: each point is measured against the segment that
    // spans it, the one ending at the next point that is a vertex.
    const worst = (t, pts, scale) => {
      let w = 0, m = 0;
      for (let k = 0; k < t.length; k++) {
        const i = t.index(k);
        const x = t.x[i], y = t.y[i];
        if (m === 0 && k === 0) {
          if (x !== pts[0][0] || y !== pts[0][1]) return Infinity; // must start at the oldest point
          continue;
        }
        if (m + 1 >= pts.length) return Infinity; // points past the line's end
        w = Math.max(w, segDist(x, y, pts[m], pts[m + 1]) * scale);
        if (x === pts[m + 1][0] && y === pts[m + 1][1]) m++;
      }
      return m === pts.length - 1 ? w : Infinity; // the line must end at the newest point
    };
    let seed = 11;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    const paths = {
      // Points 5 cm apart along the path (the page keeps one every 4 cm or more).
      straight: (s) => [s, 0.001 * s],
      circle: (s) => [30 * Math.sin(s / 30), 30 - 30 * Math.cos(s / 30)],
      tight: (s) => [4 * Math.sin(s / 4), 4 - 4 * Math.cos(s / 4)],
      spiral: (s) => {
        const r = 2 + s / 20;
        return [r * Math.cos(s / r), r * Math.sin(s / r)];
      },
      slalom: (s) => [s, 3 * Math.sin(s / 8)],
      // Back and forth over the same line (a spin, a reverse): the drawn line must come back too.
      shuttle: (s) => [5 * Math.sin(s / 2), 0.3 * Math.cos(s / 7)],
      noise: (s) => [s * 0.2 + 0.3 * rand(), 0.3 * rand()],
    };
    const out = {};
    for (const [name, f] of Object.entries(paths)) {
      for (const scale of [3, 12, 60]) {
        const t = new Trail(4096);
        const path = new TrailPath(t.capacity);
        // Pushed in frames of 8 points, synced after each, as the page does.
        for (let k = 0; k < 6000; k++) {
          const [x, y] = f(k * 0.05);
          t.push(x, y);
          if (k % 8 === 7) path.sync(t, scale);
        }
        path.sync(t, scale);
        const rec = new PathRecorder();
        path.trace(rec, t);
        out[`${name} @${scale}`] = { points: t.length, vertices: rec.pts.length, worstPx: worst(t, rec.pts, scale), full: t.length === t.capacity };
      }
    }
    // Zoom in after the vertices were made: the next sync must rebuild them finer.
    {
      const t = new Trail(4096);
      const path = new TrailPath(t.capacity);
      for (let k = 0; k < 3000; k++) t.push(...paths.circle(k * 0.05));
      path.sync(t, 2);
      path.sync(t, 40);
      const rec = new PathRecorder();
      path.trace(rec, t);
      out['zoomed in'] = { points: t.length, vertices: rec.pts.length, worstPx: worst(t, rec.pts, 40) };
    }
    // A clear starts over: nothing of the old path is drawn.
    {
      const t = new Trail(4096);
      const path = new TrailPath(t.capacity);
      for (let k = 0; k < 500; k++) t.push(...paths.circle(k * 0.05));
      path.sync(t, 10);
      t.clear();
      for (let k = 0; k < 100; k++) t.push(100 + k * 0.05, 50);
      path.sync(t, 10);
      const rec = new PathRecorder();
      path.trace(rec, t);
      out['after clear'] = { points: t.length, vertices: rec.pts.length, worstPx: worst(t, rec.pts, 10), minX: Math.min(...rec.pts.map((p) => p[0])) };
    }
    return { tolPx: TOL_DEVICE_PX, out };
  });
  const limit = Math.SQRT2 * results.tolPx + 1e-9;
  for (const [name, r] of Object.entries(results.out)) {
    expect(r.worstPx, `${name}: a stored point ${r.worstPx} px from the drawn line`).toBeLessThanOrEqual(limit);
  }
  // The point of it: smooth paths draw a small fraction of their points.
  for (const name of ['straight @3', 'circle @3', 'circle @12', 'spiral @12', 'slalom @12', 'zoomed in']) {
    const r = results.out[name];
    expect(r.vertices, `${name}: ${r.vertices} vertices for ${r.points} points`).toBeLessThan(r.points / 5);
  }
  expect(results.out['straight @3'].vertices).toBeLessThan(10);
  // A full ring (6000 pushes into 4096) still starts the line at its oldest point.
  expect(results.out['circle @12'].full).toBe(true);
  expect(results.out['after clear'].minX).toBeGreaterThanOrEqual(100);
});

// Regression: the axes indicator (top left: X, Y, "ground frame") sits on a plate like the scale
// bar's. Without it a path passing there ran through the letters (the README's screenshot).
test('a path under the axes indicator is dimmed by its plate, and drawn in full beside it', async ({ page }) => {
  await page.goto('./');
  const px = await page.evaluate(async () => {
    const { TopView, viewStyle } = await import('./js/top-view.js');
    const { Trail } = await import('./js/trail.js');
    const W = 600, H = 400;
    const canvas = document.createElement('canvas');
    const trails = [0, 1, 2, 3].map(() => new Trail(64));
    const view = new TopView(canvas, trails, { a: 1.2, b: 1.4, track: 1.5, wheelRadius: 0.3 }, ['#f00', '#0f0', '#00f', '#ff0'], viewStyle());
    view.resize(W, H, 1, W, H);
    view.camera.setMode('free');
    const s = view.camera.scale;
    // A straight path along X through the middle of screen row 45: under the plate, clear of its
    // letters (between "ground frame" and the "Y"); the car in the middle of the view.
    const y = (45.5 - H / 2) / s;
    trails[0].push(-W / s, y);
    trails[0].push(W / s, y);
    view.dirty = true;
    view.draw();
    const ctx = canvas.getContext('2d');
    const at = (x, yy) => [...ctx.getImageData(x, yy, 1, 1).data.slice(0, 3)];
    return { under: at(75, 45), beside: at(450, 45), ground: at(450, 60) };
  });
  const light = (c) => c[0] + c[1] + c[2];
  expect(light(px.beside), `the path beside the plate ${px.beside} stands out of the ground ${px.ground}`).toBeGreaterThan(light(px.ground) + 150);
  expect(light(px.under), `the path under the plate ${px.under} is dimmed (beside it ${px.beside})`).toBeLessThan(light(px.beside) * 0.5);
  expect(light(px.under), 'but still seen through it').toBeGreaterThan(light(px.ground) * 0.6);
});
