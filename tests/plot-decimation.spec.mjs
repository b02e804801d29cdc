// The plots' path builder (web/js/plots.js decimatedPath): it draws about one vertex per pixel
// column, and the line it draws must stay within a pixel of the line through every sample, so that
// peaks, steps and noise look as they would at full resolution. Run in Chromium on the built page's
// own module, with Path2D replaced by a recorder of the vertices.
import { test, expect } from '@playwright/test';
import { addPathRecorder } from './helpers/path-recorder.mjs';

test.beforeEach(({ page }) => addPathRecorder(page));

test('decimated plot traces: few vertices, every sample within a pixel of the drawn line', async ({ page }) => {
  await page.goto('./');
  const results = await page.evaluate(async () => {
    const { decimatedPath } = await import('./js/plots.js');
    const n = 2001;
    let seed = 7;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    const signals = {
      sine: (i) => Math.sin(i / 60),
      spike: (i) => (i === 1000 ? 5 : 0.01 * Math.sin(i / 30)),
      step: (i) => (i < 700 ? -1 : 1),
      noise: () => rand() * 2 - 1,
      flat: () => 0.25,
    };
    const bbox = { left: 10, top: 5, width: 600, height: 200 };
    const out = {};
    const saved = window.Path2D;
    window.Path2D = PathRecorder;
    try {
      for (const [name, f] of Object.entries(signals)) {
        const xs = new Float64Array(n), ys = new Float64Array(n);
        for (let i = 0; i < n; i++) {
          xs[i] = i * 0.01;
          ys[i] = f(i);
        }
        let lo = Infinity, hi = -Infinity;
        for (const y of ys) {
          lo = Math.min(lo, y);
          hi = Math.max(hi, y);
        }
        if (hi - lo < 1e-9) {
          lo -= 1;
          hi += 1;
        }
        const u = { data: [xs, ys], scales: { x: { min: 0, max: xs[n - 1] }, y: { min: lo, max: hi } }, bbox };
        const pts = decimatedPath(u, 1, 0, n - 1).stroke.pts;
        const px = (i) => [
          bbox.left + (xs[i] / xs[n - 1]) * bbox.width,
          bbox.top + bbox.height - ((ys[i] - lo) / (hi - lo)) * bbox.height,
        ];
        // Distance of every sample to the drawn polyline (x ascends, so look at the segments
        // whose span holds the sample, and their neighbours).
        const seg = (p, a, b) => {
          const dx = b[0] - a[0], dy = b[1] - a[1];
          const t = dx * dx + dy * dy > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy))) : 0;
          return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
        };
        let worst = 0, k = 0, ascending = true;
        for (let j = 1; j < pts.length; j++) if (pts[j][0] < pts[j - 1][0] - 1e-9) ascending = false;
        for (let i = 0; i < n; i++) {
          const p = px(i);
          while (k < pts.length - 2 && pts[k + 1][0] < p[0] - 1) k++;
          let d = Infinity;
          for (let j = Math.max(0, k - 2); j < Math.min(pts.length - 1, k + 6); j++) d = Math.min(d, seg(p, pts[j], pts[j + 1]));
          worst = Math.max(worst, d);
        }
        out[name] = {
          vertices: pts.length,
          worst,
          ascending,
          first: pts[0].map((v, c) => Math.abs(v - px(0)[c])),
          last: pts[pts.length - 1].map((v, c) => Math.abs(v - px(n - 1)[c])),
        };
      }
    } finally {
      window.Path2D = saved;
    }
    return out;
  });
  for (const [name, r] of Object.entries(results)) {
    expect(r.vertices, `${name}: fewer vertices than samples (${r.vertices} of 2001)`).toBeLessThan(name === 'noise' ? 1900 : 1000);
    expect(r.vertices, `${name}: at least one vertex per column`).toBeGreaterThanOrEqual(600);
    expect(r.worst, `${name}: every sample within a pixel of the drawn line`).toBeLessThan(1);
    expect(r.ascending, `${name}: the line runs left to right`).toBe(true);
    expect(Math.max(...r.first, ...r.last), `${name}: the line starts and ends at the first and last sample`).toBeLessThan(1e-9);
  }
});
