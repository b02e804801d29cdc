// Fuzzes the page's URL state (web/js/url-state.js): random query strings built from the real
// keys, parameter names from the schema and hostile values must never break the page. Each one
// opens to a running simulation with finite readouts, shows what it ignored as text (never as
// HTML), and raises no console error. Seeded, so a failure names a reproducible address.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { openPage, value } from './helpers/sim-page.mjs';

const KEYS = ['steer', 'kl', 'speed', 'preset', 'amp', 'timescale', 'compare', 'kls', 'vis', 'wide', 'predict', 'horizon', 'camera',
  'p.mass_sprung_kg', 'p.h_m', 'p.tyre_model', 'p.k_roll_nm_per_rad', 'p.ixz_sprung_kgm2', 'p.no_such', 'zzz'];
const VALUES = ['0', '-0.3', '1e309', '-1e309', 'NaN', 'Infinity', '', ' ', '3', '999', '-5', '0x10', '1,2,3',
  '-0.3,0,0.3,0.6,1.2', 'ramp', 'saw', 'wiggle', 'saturate', '<img src=x onerror="window.__owned=1">',
  '"><script>window.__owned=1</script>', '%', '%E2%82%AC', '1;drop', 'true', 'null', '٣', 'always', 'off', '20.05', 'fit', 'follow', 'free'];

function lcg(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

function randomQuery(rnd) {
  const n = 1 + Math.floor(rnd() * 5);
  const parts = [];
  for (let i = 0; i < n; i++) {
    const k = KEYS[Math.floor(rnd() * KEYS.length)];
    const v = VALUES[Math.floor(rnd() * VALUES.length)];
    // Some values go in raw (possibly malformed percent-encoding), most encoded.
    parts.push(`${k}=${rnd() < 0.2 ? v : encodeURIComponent(v)}`);
  }
  return '?' + parts.join('&');
}

test('random addresses never break the page', async ({ page, baseURL }) => {
  test.setTimeout(240_000);
  const rnd = lcg(20261214);
  for (let i = 0; i < 24; i++) {
    const query = randomQuery(rnd);
    const watch = await watchPage(page, baseURL);
    await openPage(page, query);
    const t0 = await value(page, 'sim-time');
    await expect.poll(() => value(page, 'sim-time'), { message: `runs with ${query}` }).toBeGreaterThan(t0);
    for (const id of ['speed', 'yaw-rate', 'lat-accel', 'sideslip', 'roll', 'rear-steer']) {
      expect(Number.isFinite(await value(page, id)), `${id} finite with ${query}`).toBe(true);
    }
    expect(await page.evaluate(() => window.__owned), `no injected code ran with ${query}`).toBeUndefined();
    expect(await page.locator('[data-testid="url-messages"] img, [data-testid="url-messages"] script').count()).toBe(0);
    watch.expectClean(`the page opened with ${query}`);
  }
});
