// Small helpers for driving the live page (web/index.html) in the robustness tests
// (standstill-page, extreme, long-session, failures): open it, read the readouts (data-value is
// SI), play/pause, and read the model's state through the page's debugging handle window.fourws.
import { expect } from '@playwright/test';

export const LOAD_TIMEOUT = 30_000;
export const READOUTS = ['speed', 'yaw-rate', 'lat-accel', 'sideslip', 'radius', 'roll', 'heading', 'rear-steer'];

/**
 * Opens the page (optionally with a query) and waits until the simulation runs and its workers
 * have started (leaving the page earlier would abort their module requests still in flight).
 */
export async function openPage(page, query = '') {
  await page.goto('./' + query);
  await expect(page.getByTestId('play')).toBeEnabled({ timeout: LOAD_TIMEOUT });
  await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'true');
  await page.evaluate(() => window.fourws.ready);
}

/**
 * Makes the page's clipboard refuse every write, as a course page's frame without
 * allow="clipboard-write" does (call before openPage): "Copy link" then shows the link to copy by hand.
 */
export function refuseClipboard(page) {
  return page.addInitScript(() => {
    Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new DOMException('refused', 'NotAllowedError')) } });
  });
}

export async function value(page, testid) {
  return Number(await page.getByTestId(testid).getAttribute('data-value'));
}

export const simTime = (page) => value(page, 'sim-time');

/**
 * Play (true) or pause (false) with the Play button. Pausing tolerates the page pausing itself at
 * the same moment (a spin-out does, and then the click would resume): it checks until it stays paused.
 * `strict: false` presses Play without insisting that it stays on (the page may pause at once).
 */
export async function setRunning(page, on, { strict = true } = {}) {
  const play = page.getByTestId('play');
  if (on) {
    if ((await play.getAttribute('data-running')) !== 'true') await play.click();
    if (strict) await expect(play).toHaveAttribute('data-running', 'true');
    return;
  }
  await expect.poll(async () => {
    if ((await play.getAttribute('data-running')) === 'true') await play.click();
    await page.waitForTimeout(50);
    return play.getAttribute('data-running');
  }, { message: 'the run pauses' }).toBe('false');
}

/** Pauses and waits until the readouts show the paused state (two equal reads of sim-time). */
export async function pauseAndSettle(page) {
  await setRunning(page, false);
  let last = NaN;
  await expect
    .poll(async () => {
      const t = await simTime(page);
      const same = t === last;
      last = t;
      return same;
    }, { intervals: [100, 100, 200] })
    .toBe(true);
}

/** The model's current state of car `v`, by channel name (the adapter's, SI), read from wasm memory. */
export function state(page, v = 0) {
  return page.evaluate((veh) => {
    const b = window.fourws.bridge;
    const out = {};
    b.channels.forEach((c, i) => {
      out[c.name] = b.latest(i, veh);
    });
    out.status = b.status(veh);
    return out;
  }, v);
}

/** Every readout: {testid: {value (data-value, SI), text (as shown), range (data-range)}}. */
export function readouts(page) {
  return page.evaluate((ids) => {
    const out = {};
    for (const id of ids) {
      const e = document.querySelector(`#readouts [data-testid="${id}"]`);
      out[id] = {
        value: Number(e.dataset.value),
        raw: e.dataset.value,
        main: e.querySelector('.readout-value').textContent,
        text: e.innerText.replace(/\s+/g, ' ').trim(),
        range: e.dataset.range || '',
      };
    }
    return out;
  }, READOUTS);
}

/**
 * Checks that what the readouts show is sane: no NaN, no "—" (nothing non-finite; but a car at rest
 * shows its sideslip and turn radius so, with "at rest"), and every number
 * shown plausible (|speed| < 100 m/s = 360 km/h, |yaw rate| ≤ 360 deg/s, |ay| ≤ 50 m/s², |roll| ≤ 45°),
 * or else marked as beyond the model's range (data-range="beyond") and showing that bound.
 */
export function expectSaneReadouts(r, what, { allowDash = false } = {}) {
  const bound = { speed: 360, 'yaw-rate': 360, 'lat-accel': 50, roll: 45 };
  for (const [id, o] of Object.entries(r)) {
    expect(o.text, `${what}: readout ${id} shows NaN: "${o.text}"`).not.toMatch(/NaN|undefined|Infinity/);
    // A car at rest has no sideslip or turn radius (readouts.js STILL_M_S): a dash and "at rest".
    const atRest = (id === 'sideslip' || id === 'radius') && /— \S+ at rest$/.test(o.text);
    if (!allowDash && !atRest) expect(o.text, `${what}: readout ${id} shows a dash: "${o.text}"`).not.toContain('—');
    if (atRest) continue;
    if (id === 'radius') {
      expect(o.raw === 'Infinity' || o.raw === '-Infinity' || Number.isFinite(o.value), `${what}: radius data-value ${o.raw}`).toBe(true);
      continue;
    }
    expect(Number.isFinite(o.value), `${what}: readout ${id} data-value ${o.raw} is finite`).toBe(true);
    if (bound[id] === undefined) continue;
    const shown = Number(o.main.replace(/^[<>]\s*/, '').replace('−', '-').match(/^[-+]?[\d.]+/)?.[0]);
    expect(Number.isFinite(shown), `${what}: readout ${id} shows a number: "${o.text}"`).toBe(true);
    expect(Math.abs(shown), `${what}: readout ${id} shows "${o.text}"`).toBeLessThanOrEqual(bound[id]);
    if (o.range === 'beyond') expect(o.text, `${what}: ${id} beyond its range says so`).toContain('beyond the model');
  }
}

/** The status banner: {hidden, status (data-status), title, detail}. */
export function bannerState(page) {
  return page.evaluate(() => {
    const b = document.getElementById('status-banner');
    return {
      hidden: b.hidden,
      status: b.dataset.status || '0',
      title: document.getElementById('status-title').textContent,
      detail: document.getElementById('status-detail').textContent,
    };
  });
}

/** Sets a range slider to `v` as a user would (fires input). */
export async function setSlider(page, testid, v) {
  await page.getByTestId(testid).fill(String(v));
  await expect(page.getByTestId(testid)).toHaveValue(String(v));
}
