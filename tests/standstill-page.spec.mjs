// Standstill in the page (MODEL.md §9 track mode + standstill regime): with the steering at 3°, the
// speed slider taken to 0 makes the car slow down through the model's own retarding torques, stop
// (the speed readout shows 0, never below 0, the car stays where it stopped) and wait; the slider
// back up makes it drive off again, forwards along its heading. Real frames of the page at 2×, no
// console error, no NaN or "—" on any readout at any point.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import {
  openPage, value, simTime, setRunning, state, readouts, expectSaneReadouts, bannerState, setSlider,
} from './helpers/sim-page.mjs';

test('speed slider to 0 with 3° of steering: the car brakes, stops, waits, and drives off forwards', async ({ page, baseURL }, testInfo) => {
  test.setTimeout(120_000);
  const watch = await watchPage(page, baseURL);
  await openPage(page);
  await setRunning(page, false);
  await page.getByTestId('time-scale').selectOption('2');
  await setSlider(page, 'steer', 3);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBe(0);
  await setRunning(page, true);
  await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(1);
  expect(await value(page, 'speed')).toBeGreaterThan(19);
  expect(await value(page, 'yaw-rate'), 'steered right').toBeGreaterThan(0.05);

  // Slider to 0: the target changes, the speed does not jump.
  await setSlider(page, 'speed-target', 0);
  const tStop = await simTime(page);
  await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(tStop + 1);
  const s1 = await state(page);
  expect(s1.speed_m_s, '1 s after the slider: still moving (the model brakes, nothing is set)').toBeGreaterThan(8);
  expect(s1.speed_m_s).toBeLessThan(19);
  expect(s1.drive_torque_nm, 'a retarding torque slows the car').toBeLessThan(0);

  // Braking to a stop: the speed only falls, never below 0; the readouts stay sane all along.
  let last = s1.speed_m_s;
  let samples = 0;
  const deadline = Date.now() + 40_000;
  for (;;) {
    const s = await state(page);
    samples++;
    expect(s.status, `status at t = ${s.t}`).toBe(0);
    expect(s.speed_m_s, `speed at t = ${s.t}`).toBeGreaterThanOrEqual(0);
    expect(s.u, `forward speed u at t = ${s.t}: never backwards`).toBeGreaterThanOrEqual(0);
    expect(s.speed_m_s, `speed at t = ${s.t} only falls`).toBeLessThanOrEqual(last + 1e-6);
    last = s.speed_m_s;
    expectSaneReadouts(await readouts(page), `braking, t = ${s.t.toFixed(2)} s`);
    if (s.speed_m_s < 0.005 && (await page.getByTestId('speed').locator('.readout-value').textContent()) === '0.0') break;
    expect(Date.now(), `the car did not stop: speed ${s.speed_m_s} m/s at t = ${s.t} s`).toBeLessThan(deadline);
    await page.waitForTimeout(250);
  }
  expect(samples).toBeGreaterThan(5);
  await expect(page.getByTestId('speed')).toContainText('0.0');
  await expect(page.getByTestId('speed')).toContainText('km/h');

  // Stopped: wait 5 s of simulated time; the car stays where it is, facing where it faced.
  const stop = await state(page);
  await page.screenshot({ path: testInfo.outputPath('stopped.png') });
  await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(stop.t + 5);
  const wait = await state(page);
  const moved = Math.hypot(wait.x - stop.x, wait.y - stop.y);
  expect(moved, `moved ${moved} m in ${(wait.t - stop.t).toFixed(2)} s while stopped`).toBeLessThan(0.01);
  expect(Math.abs(wait.psi - stop.psi), 'heading while stopped').toBeLessThan(1e-3);
  expect(wait.speed_m_s).toBeGreaterThanOrEqual(0);
  expect(wait.speed_m_s).toBeLessThan(0.005);
  expect(wait.u).toBeGreaterThanOrEqual(0);
  await expect(page.getByTestId('speed').locator('.readout-value')).toHaveText('0.0');
  expectSaneReadouts(await readouts(page), 'stopped');
  // Regression: at rest u and v decay at their own rates, and the sideslip atan2(v, u) read 90°
  // ("moves right of nose") and the turn radius 1.7 m for a car standing still.
  const r = await readouts(page);
  for (const id of ['sideslip', 'radius']) expect(r[id].text, `stopped: ${id}`).toMatch(/^\S.* — \S+ at rest$/);
  expect(r.heading.text, 'the heading still reads its angle').toMatch(/\d/);
  expect((await bannerState(page)).hidden, 'no banner at a standstill').toBe(true);
  // The canvas's debugging values agree with the model.
  expect(Number(await page.getByTestId('top-view').getAttribute('data-car-x'))).toBeCloseTo(wait.x, 1);

  // Slider back up: the car drives off again, forwards along its heading.
  await setSlider(page, 'speed-target', 10);
  const go = await state(page);
  await expect.poll(async () => {
    const s = await state(page);
    return Math.hypot(s.x - go.x, s.y - go.y);
  }, { timeout: 20_000, message: 'the car drives off' }).toBeGreaterThan(1);
  const off = await state(page);
  const dx = off.x - go.x, dy = off.y - go.y;
  const d = Math.hypot(dx, dy);
  // X is the start heading and Y its right (MODEL.md §1): the heading's direction is (cos ψ, sin ψ).
  const along = (dx * Math.cos(go.psi) + dy * Math.sin(go.psi)) / d;
  expect(along, `drove off along its heading (cos of the angle between motion and heading = ${along})`).toBeGreaterThan(0.97);
  expect(off.u, 'forwards').toBeGreaterThan(0);
  expect(off.speed_m_s).toBeGreaterThan(0.5);
  await expect.poll(() => value(page, 'speed'), { timeout: 20_000 }).toBeGreaterThan(5);
  const final = await state(page);
  expect(final.status).toBe(0);
  expect(final.psi, 'still turning right with the steering at 3°').toBeGreaterThan(go.psi);
  const r2 = await readouts(page);
  expectSaneReadouts(r2, 'driving off');
  for (const id of ['sideslip', 'radius']) expect(r2[id].text, `driving off: ${id}`).not.toContain('at rest');
  const text = await page.locator('body').innerText();
  expect(text).not.toContain('NaN');
  await page.screenshot({ path: testInfo.outputPath('driving-off.png') });
  watch.expectClean('the page through a stop and a drive-off');
});

test('compare mode from rest: each car\'s sideslip and turn radius read at rest until it moves', async ({ page }) => {
  await openPage(page, '?compare=1&speed=0&steer=3');
  await setRunning(page, false);
  const cells = (id) => page.locator(`#compare-readouts td[data-testid^="${id}-"]:visible`);
  for (const id of ['sideslip', 'radius']) {
    await expect(cells(id)).toHaveCount(3);
    for (const td of await cells(id).all()) {
      await expect(td).toHaveText('—');
      await expect(td).toHaveAttribute('title', 'at rest');
    }
  }
  await setSlider(page, 'speed-target', 10);
  await setRunning(page, true);
  await expect.poll(() => value(page, 'speed'), { timeout: 20_000 }).toBeGreaterThan(2);
  for (const id of ['sideslip', 'radius']) {
    for (const td of await cells(id).all()) {
      await expect(td).not.toHaveText('—');
      await expect(td).not.toHaveAttribute('title', 'at rest');
    }
  }
});
