// Behaviour of the simulator page, against the real release build (dist/) served by
// scripts/serve.mjs (see playwright.config.mjs). The page is driven only through its controls;
// values are read from the readouts' data-value (SI units) and from the canvas pixels.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { grabTopView } from './helpers/canvas-pixels.mjs';
import { LOAD_TIMEOUT, openPage as open, pauseAndSettle, setRunning, simTime, value } from './helpers/sim-page.mjs';

const DEG = Math.PI / 180;

/**
 * Sets the inputs while paused, resets, runs at 2× until `until` s of simulated time, pauses and
 * returns the readouts (SI).
 */
async function runTo(page, { steer = 0, kl = 0, speed = 20, until = 4, timeScale = '2' }) {
  await setRunning(page, false);
  await page.getByTestId('preset').selectOption('manual');
  await page.getByTestId('kl').fill(String(kl));
  await page.getByTestId('steer').fill(String(steer));
  await page.getByTestId('speed-target').fill(String(speed));
  await page.getByTestId('time-scale').selectOption(timeScale);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBeLessThan(0.05);
  await setRunning(page, true);
  await expect.poll(() => simTime(page), { timeout: 30_000, intervals: [100] }).toBeGreaterThanOrEqual(until);
  await pauseAndSettle(page);
  const out = {};
  for (const id of ['sim-time', 'speed', 'yaw-rate', 'lat-accel', 'sideslip', 'radius', 'roll', 'rear-steer', 'heading']) {
    out[id] = await value(page, id);
  }
  return out;
}

/**
 * Trail pixels of the top view, read from the canvas (the path is drawn in the trail colour):
 * mean screen y of the leftmost and of the rightmost fifth of them.
 */
async function trailShape(page) {
  await grabTopView(page);
  return page.evaluate(() => {
    const { width, height, data } = window.topViewPixels;
    const xs = [];
    const ys = [];
    // #ffb020 (the --trail colour): strong red, middling green, little blue.
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        const i = (y * width + x) * 4;
        const r = data[i], g = data[i + 1], b = data[i + 2];
        if (r > 200 && g > 130 && g < 200 && b < 90) {
          xs.push(x);
          ys.push(y);
        }
      }
    }
    if (xs.length === 0) return { count: 0 };
    const minX = Math.min(...xs), maxX = Math.max(...xs);
    const span = maxX - minX;
    let sl = 0, nl = 0, sr = 0, nr = 0;
    for (let k = 0; k < xs.length; k++) {
      if (xs[k] <= minX + span / 5) { sl += ys[k]; nl++; }
      if (xs[k] >= maxX - span / 5) { sr += ys[k]; nr++; }
    }
    return { count: xs.length, span, leftY: sl / nl, rightY: sr / nr, height };
  });
}

test.describe('the simulator page', () => {
  test('loads with no console error and no failed request, shows finite values and units', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await open(page);
    await page.waitForTimeout(1000);
    const text = await page.locator('body').innerText();
    expect(text).not.toContain('NaN');
    expect(text).toContain('km/h');
    expect(text).toContain('deg/s');
    expect(text).toContain('m/s²');
    for (const id of ['speed', 'yaw-rate', 'lat-accel', 'sideslip', 'roll', 'rear-steer', 'sim-time']) {
      expect(Number.isFinite(await value(page, id)), `${id} has a finite data-value`).toBe(true);
    }
    expect(await page.getByTestId('radius').getAttribute('data-value')).toMatch(/Infinity/); // straight ahead
    await expect(page.getByTestId('radius')).toContainText('∞');
    await expect(page.locator('#status-banner')).toBeHidden();
    await expect(page.getByTestId('time-scale')).toHaveJSProperty('tagName', 'SELECT');
    await expect(page.getByTestId('preset')).toHaveJSProperty('tagName', 'SELECT');
    // The debugging handle.
    expect(await page.evaluate(() => typeof window.fourws?.sim?.advance === 'function' && window.fourws.wasm.memory instanceof WebAssembly.Memory)).toBe(true);
    await page.screenshot({ path: testInfo.outputPath('page-loaded.png') });
    watch.expectClean('the simulator page');
  });

  test('steering right gives a positive yaw rate, steering left a negative one', async ({ page }) => {
    await open(page);
    const right = await runTo(page, { steer: 2, until: 3 });
    expect(right['yaw-rate']).toBeGreaterThan(0.05);
    expect(right['lat-accel']).toBeGreaterThan(0.5);
    expect(right.heading).toBeGreaterThan(0);
    expect(right.radius).toBeGreaterThan(0);
    await expect(page.getByTestId('yaw-rate')).toContainText('right');
    const left = await runTo(page, { steer: -2, until: 3 });
    expect(left['yaw-rate']).toBeLessThan(-0.05);
    expect(left['lat-accel']).toBeLessThan(-0.5);
    expect(left.radius).toBeLessThan(0);
    await expect(page.getByTestId('yaw-rate')).toContainText('left');
    // Mirror symmetry of the model, seen through the page.
    expect(Math.abs(right['yaw-rate'] + left['yaw-rate'])).toBeLessThan(0.02 * Math.abs(right['yaw-rate']));
  });

  test('steady yaw rate: Kl = +0.3 below 2WS below Kl = −0.3 (same steer and speed)', async ({ page }) => {
    await open(page);
    const pos = await runTo(page, { steer: 2, kl: 0.3, until: 5 });
    const zero = await runTo(page, { steer: 2, kl: 0, until: 5 });
    const neg = await runTo(page, { steer: 2, kl: -0.3, until: 5 });
    const r = [pos, zero, neg].map((o) => o['yaw-rate']);
    expect(r[0]).toBeGreaterThan(0);
    expect(r[0]).toBeLessThan(r[1]);
    expect(r[1]).toBeLessThan(r[2]);
    // The linear bicycle model (MODEL.md §8 c1) within 5 %: r/δ = u(1 − Kl) / (L(1 + K u²)).
    const L = 2.6, K = 2.3885e-3, u = 20, delta = 2 * DEG;
    for (const [kl, got] of [[0.3, r[0]], [0, r[1]], [-0.3, r[2]]]) {
      const lin = (u * (1 - kl) * delta) / (L * (1 + K * u * u));
      expect(Math.abs(got - lin) / lin, `Kl = ${kl}: ${got} vs linear ${lin}`).toBeLessThan(0.06);
    }
    // The rear wheels: Kl·δf, opposite phase for Kl < 0.
    expect(neg['rear-steer']).toBeCloseTo(-0.3 * delta, 6);
    expect(pos['rear-steer']).toBeCloseTo(0.3 * delta, 6);
    // Negative phase turns tighter.
    expect(neg.radius).toBeLessThan(zero.radius);
    expect(zero.radius).toBeLessThan(pos.radius);
  });

  test('the drawn path curves the way the yaw-rate readout says', async ({ page }, testInfo) => {
    await open(page);
    for (const [steer, sign] of [[3, 1], [-3, -1]]) {
      const out = await runTo(page, { steer, until: 5 });
      expect(Math.sign(out['yaw-rate'])).toBe(sign);
      await page.getByTestId('camera-fit').click();
      const canvas = page.getByTestId('top-view');
      await expect(canvas).toHaveAttribute('data-camera', 'fit');
      await expect(canvas).toHaveAttribute('data-camera-moving', 'false', { timeout: 10_000 });
      await page.screenshot({ path: testInfo.outputPath(`path-${sign > 0 ? 'right' : 'left'}.png`) });
      const shape = await trailShape(page);
      expect(shape.count, 'trail pixels on the canvas').toBeGreaterThan(200);
      expect(shape.span, 'the trail spans the view').toBeGreaterThan(100);
      // Screen y grows downwards = +Y = right of the start heading: a right turn ends lower.
      if (sign > 0) expect(shape.rightY - shape.leftY).toBeGreaterThan(20);
      else expect(shape.leftY - shape.rightY).toBeGreaterThan(20);
      await page.getByTestId('camera-follow').click();
    }
  });

  test('the plots gain points while running and none while paused', async ({ page }) => {
    await open(page);
    const yaw = page.getByTestId('plot-yaw-rate');
    const ay = page.getByTestId('plot-lat-accel');
    await setRunning(page, false);
    await page.getByTestId('reset').click();
    await page.waitForTimeout(300);
    const p0 = Number(await yaw.getAttribute('data-points'));
    await page.waitForTimeout(800);
    expect(Number(await yaw.getAttribute('data-points')), 'no points while paused').toBe(p0);
    await setRunning(page, true);
    await expect.poll(async () => Number(await yaw.getAttribute('data-points'))).toBeGreaterThan(p0 + 30);
    await expect.poll(async () => Number(await ay.getAttribute('data-points'))).toBeGreaterThan(p0 + 30);
    await setRunning(page, false);
    await page.waitForTimeout(200);
    const p1 = Number(await yaw.getAttribute('data-points'));
    const t1 = Number(await yaw.getAttribute('data-points-total'));
    await page.waitForTimeout(1000);
    expect(Number(await yaw.getAttribute('data-points'))).toBe(p1);
    expect(Number(await yaw.getAttribute('data-points-total'))).toBe(t1);
    // The plots are labelled with their units (the axes themselves are drawn on canvas).
    await expect(yaw).toHaveAttribute('aria-label', /deg\/s.*time in s/);
    await expect(ay).toHaveAttribute('aria-label', /m\/s².*g\).*time in s/);
    await expect(page.locator('.plots-pane')).toContainText('deg/s');
    await expect(page.locator('.plots-pane')).toContainText('m/s²');
    await expect(page.getByTestId('plot-yaw-rate').locator('canvas')).toHaveCount(1);
  });

  test('speed follows the slider through the model (set 10 m/s, the readout approaches 10)', async ({ page }) => {
    await open(page);
    await runTo(page, { speed: 20, until: 0.5 });
    expect(await value(page, 'speed')).toBeCloseTo(20, 0);
    // Paused: moving the slider does not set the speed.
    await page.getByTestId('speed-target').fill('10');
    await expect(page.getByTestId('speed-target')).toHaveValue('10');
    await page.waitForTimeout(200);
    expect(await value(page, 'speed')).toBeGreaterThan(19.5);
    await setRunning(page, true);
    await expect.poll(() => simTime(page), { timeout: 30_000 }).toBeGreaterThan(2);
    const mid = await value(page, 'speed');
    expect(mid, 'slowing down gradually').toBeLessThan(19.5);
    expect(mid).toBeGreaterThan(10.2);
    await expect.poll(() => simTime(page), { timeout: 30_000 }).toBeGreaterThan(14);
    await pauseAndSettle(page);
    expect(Math.abs((await value(page, 'speed')) - 10)).toBeLessThan(0.3);
    await expect(page.getByTestId('speed')).toContainText('km/h');
  });

  test('reset returns to the start: time 0, at the origin, heading +X', async ({ page }) => {
    await open(page);
    const out = await runTo(page, { steer: 4, until: 3 });
    expect(out['sim-time']).toBeGreaterThanOrEqual(3);
    const canvas = page.getByTestId('top-view');
    expect(Math.abs(Number(await canvas.getAttribute('data-car-x')))).toBeGreaterThan(20);
    await page.getByTestId('reset').click();
    await expect.poll(() => simTime(page)).toBe(0);
    expect(Number(await canvas.getAttribute('data-car-x'))).toBe(0);
    expect(Number(await canvas.getAttribute('data-car-y'))).toBe(0);
    expect(Number(await canvas.getAttribute('data-car-psi'))).toBe(0);
    expect(await value(page, 'heading')).toBe(0);
    expect(await value(page, 'yaw-rate')).toBe(0);
    expect(Number(await canvas.getAttribute('data-trail-points'))).toBeLessThanOrEqual(1);
    await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false'); // reset keeps pause
  });

  test('the time scale changes simulated time per frame (2× runs about twice as fast as 1×)', async ({ page }) => {
    await open(page);
    const rate = async (scale) => {
      await page.getByTestId('time-scale').selectOption(scale);
      await setRunning(page, true);
      await page.waitForTimeout(300);
      const w0 = Date.now(), s0 = await simTime(page);
      await page.waitForTimeout(2000);
      const w1 = Date.now(), s1 = await simTime(page);
      return (s1 - s0) / ((w1 - w0) / 1000);
    };
    const one = await rate('1');
    const two = await rate('2');
    const quarter = await rate('0.25');
    expect(one).toBeGreaterThan(0.3); // frames do run
    expect(two / one).toBeGreaterThan(1.6);
    expect(two / one).toBeLessThan(2.4);
    expect(quarter / one).toBeGreaterThan(0.15);
    expect(quarter / one).toBeLessThan(0.35);
  });

  test('play/pause says what it will do; step advances one frame while paused', async ({ page }) => {
    await open(page);
    await pauseAndSettle(page);
    await page.getByTestId('time-scale').selectOption('1');
    const t0 = await simTime(page);
    await page.getByTestId('step').click();
    await expect.poll(() => simTime(page)).toBeGreaterThan(t0);
    const dt = (await simTime(page)) - t0;
    expect(dt).toBeGreaterThan(1 / 60 - 0.0015);
    expect(dt).toBeLessThan(1 / 60 + 0.0015);
    await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false');
    // Regression: the button was also a pressed toggle, and a screen reader read "Pause, toggle
    // button, pressed" while the run played. Its name alone says what a press does.
    await expect(page.getByRole('button', { name: 'Play', exact: true })).toHaveCount(1);
    await expect(page.getByTestId('play')).not.toHaveAttribute('aria-pressed', /.*/);
    // Space is the play/pause shortcut when no control has the focus.
    await page.locator('.readouts-pane h2').click();
    await page.keyboard.press('Space');
    await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'true');
    await expect(page.getByRole('button', { name: 'Pause', exact: true })).toHaveCount(1);
    await expect(page.getByTestId('play')).not.toHaveAttribute('aria-pressed', /.*/);
  });

  test('sliders: keyboard operable, values in the units they show', async ({ page }) => {
    await open(page);
    await setRunning(page, false);
    const steer = page.getByTestId('steer');
    await steer.fill('0');
    await steer.focus();
    await page.keyboard.press('ArrowRight');
    const v = Number(await steer.inputValue());
    expect(v).toBeGreaterThan(0);
    expect(v).toBeLessThanOrEqual(0.1 + 1e-9); // fine steps near 0
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    expect(Number(await steer.inputValue())).toBeLessThan(0);
    expect(Number(await steer.getAttribute('min'))).toBe(-10);
    expect(Number(await steer.getAttribute('max'))).toBe(10);
    const kl = page.getByTestId('kl');
    expect(Number(await kl.getAttribute('min'))).toBe(-1);
    expect(Number(await kl.getAttribute('max'))).toBe(1);
    await kl.fill('-0.3');
    await expect(page.locator('.slider-kl')).toContainText('negative');
    await kl.fill('0.3');
    await expect(page.locator('.slider-kl')).toContainText('positive');
    const speed = page.getByTestId('speed-target');
    expect(Number(await speed.getAttribute('max'))).toBe(40);
    await speed.fill('10');
    await expect(page.locator('.slider-speed')).toContainText('36 km/h');
  });

  test('a preset drives the steering slider; grabbing the slider goes back to manual', async ({ page }) => {
    await open(page);
    await runTo(page, { steer: 0, kl: 0.3, until: 0.2 });
    await page.getByTestId('preset-amplitude').fill('2');
    await page.getByTestId('preset').selectOption('ramp');
    await page.getByTestId('reset').click();
    await setRunning(page, true);
    await expect.poll(() => simTime(page), { timeout: 30_000 }).toBeGreaterThan(2);
    // The ramp holds A = 2° after t0 + 1 s.
    await expect.poll(async () => Number(await page.getByTestId('steer').inputValue())).toBeCloseTo(2, 1);
    expect(await value(page, 'rear-steer')).toBeCloseTo(0.3 * 2 * DEG, 4);
    await page.getByTestId('steer').focus();
    await page.keyboard.press('ArrowLeft');
    await expect(page.getByTestId('preset')).toHaveValue('manual');
    const steer = Number(await page.getByTestId('steer').inputValue());
    expect(steer).toBeLessThan(2);
    expect(steer).toBeGreaterThan(1.8);
  });

  test('in manual mode the amplitude field says it waits for a preset', async ({ page }) => {
    // Regression: a student told to "set a steering angle of 2°" typed 2 into the amplitude, which
    // looked like any other field and did nothing in manual mode, without a word.
    await open(page);
    const amp = page.getByTestId('preset-amplitude');
    const field = amp.locator('xpath=ancestor::label[contains(@class, "field")]');
    await expect(field).toHaveClass(/field-idle/);
    await expect(amp).toHaveAttribute('title', /In manual mode the steering slider sets the angle/);
    await expect(page.locator('details.explain').first()).toContainText('drag the Steering slider to 2°');
    await page.getByTestId('preset').selectOption('saw');
    await expect(field).not.toHaveClass(/field-idle/);
    await expect(amp).toHaveAttribute('title', /Amplitude of the steering input/);
    await page.getByTestId('steer').focus();
    await page.keyboard.press('ArrowLeft'); // grabbing the slider: manual again
    await expect(page.getByTestId('preset')).toHaveValue('manual');
    await expect(field).toHaveClass(/field-idle/);
  });

  test('the amplitude field shows the amplitude in force and says what it corrected', async ({ page }) => {
    // Regression: 100 stayed in the field while the model used 10°, and an emptied field meant 0.1°.
    await open(page);
    await page.getByTestId('preset').selectOption('saw');
    const amp = page.getByTestId('preset-amplitude');
    const notice = page.getByTestId('url-messages');
    const inForce = () => page.evaluate(() => window.fourws.settings().amp);
    for (const [typed, shown, says] of [['100', '10', 'Amplitude 100° is outside 0.1 to 10°: set to 10°.'],
      ['', '10', 'Amplitude: not a number from 0.1 to 10°; kept 10°.'], ['-3', '0.1', 'set to 0.1°'], ['1e3', '10', 'set to 10°']]) {
      await amp.fill(typed);
      await amp.press('Enter');
      await expect(amp, typed).toHaveValue(shown);
      expect(await inForce(), typed).toBe(Number(shown));
      await expect(notice, typed).toBeVisible();
      await expect(notice, typed).toContainText('A setting was corrected:');
      await expect(notice, typed).toContainText(says);
      await page.getByTestId('url-messages-close').click();
    }
    // A value in range is taken as typed, with nothing to say.
    await amp.fill('3.5');
    await amp.press('Enter');
    expect(await inForce()).toBe(3.5);
    await expect(notice).toBeHidden();
    await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('amp'))).toBe('3.5');
    // Regressions: a correction's notice stayed up after a good value replaced it, and "010"
    // stayed in the field (a later notice then said "kept 010°").
    await amp.fill('100');
    await amp.press('Enter');
    await expect(notice).toBeVisible();
    await amp.fill('010');
    await amp.press('Enter');
    await expect(notice).toBeHidden();
    await expect(amp).toHaveValue('10');
    await amp.fill('');
    await amp.press('Enter');
    await expect(notice).toContainText('kept 10°.');
  });

  test('without WebAssembly the page explains what happened (never blank)', async ({ page }) => {
    await page.addInitScript(() => {
      delete globalThis.WebAssembly;
    });
    await page.goto('./');
    await expect(page.locator('#boot')).toBeVisible();
    await expect(page.locator('#boot')).toContainText('WebAssembly');
    await expect(page.locator('#boot')).toContainText('browser');
  });
});
