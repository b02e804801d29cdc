// The extremes, through the page: steering ±40° and up to the hard limit ±68.75° (the "wide range"
// option: the sliders' default ranges are ±10° and 0…40 m/s), Kl ±1, 60 m/s, spin-outs past the
// tyre's peak, with both tyre laws of the parameter panel. Whatever the model does, the page shows
// a clear state (the banner: tyre slip past its peak / vehicle spun / numbers no longer physical /
// stopped) and never garbage: no NaN, no "—", no absurd number on a readout (a value beyond what a
// car can do shows its bound, ">360 km/h", marked "beyond the model's range"). Reset always
// recovers: time 0, status ok, no banner, sane readouts, and every setting kept.
//
// The runs go through the page's own frame update, time-accelerated (window.fourws.fastForward,
// web/js/fast-forward.js), and through real frames for one case.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import {
  openPage, simTime, setRunning, pauseAndSettle, state, readouts, expectSaneReadouts, bannerState, setSlider,
} from './helpers/sim-page.mjs';

const TITLES = {
  1: /tyre slip past its peak/,
  2: /Vehicle spun/,
  3: /Stopped: the state became non-finite.*press Reset/,
  4: /no longer physical/,
  5: /More grip than a road tyre has/,
};

// 68.75° at 60 m/s with Kl = 1: over 5 g at 0.1 s, spun at 0.19 s, past 360 km/h at 0.22 s.
// Not openPage: it waits to see the run play, and the run may pause first.
const RUNAWAY = '?steer=68.75&speed=60&wide=1&kl=1';

/** Opens the run of `query` (by default the runaway) without waiting to see it play. */
async function openRun(page, query = RUNAWAY) {
  await page.goto('./' + query);
  await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
  await page.evaluate(() => window.fourws.ready);
}

/** The run of `query` (by default the runaway), paused and reset to t = 0. */
async function openRunAtStart(page, query = RUNAWAY) {
  await openRun(page, query);
  await setRunning(page, false);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBe(0);
}

/** Presses Play and runs `seconds` in updates of `frameS` (fastForward), before the next display
 *  frame; stops where the page pauses itself. */
function playFor(page, seconds, frameS) {
  return page.evaluate(([s, h]) => {
    document.querySelector('[data-testid="play"]').click();
    return window.fourws.fastForward(s, { frameS: h });
  }, [seconds, frameS]);
}

async function setWide(page, on) {
  const box = page.getByTestId('wide-range');
  if ((await box.isChecked()) !== on) await box.click();
  await expect(box).toBeChecked({ checked: on });
}

async function setTyre(page, model) {
  await page.getByTestId('params-open').click();
  const panel = page.getByTestId('params-panel');
  await expect(panel).toBeVisible();
  await page.getByTestId('param-tyre_model').selectOption(model);
  await expect.poll(() => page.evaluate(() => window.fourws.bridge.params.tyre_model)).toBe(model);
  await page.getByTestId('params-close').click();
  await expect(panel).toBeHidden();
}

/** Paused, the inputs set with the sliders, reset: the start of a run. */
async function startRun(page, { steer, kl, speed }) {
  await setRunning(page, false);
  if (kl !== undefined) await setSlider(page, 'kl', kl); // (compare mode: each car's own Kl)
  await setSlider(page, 'steer', steer);
  await setSlider(page, 'speed-target', speed);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBe(0);
}

/** The banner agrees with the model's status (or the page's BEYOND), and names it clearly. */
async function expectBannerMatches(page, what) {
  const b = await bannerState(page);
  const s = await state(page);
  if (b.hidden) {
    expect(s.status, `${what}: no banner, so the model says ok`).toBe(0);
    return 0;
  }
  const code = Number(b.status);
  expect(TITLES[code], `${what}: banner status ${b.status} (${b.title})`).toBeDefined();
  expect(b.title, `${what}: banner title for status ${code}`).toMatch(TITLES[code]);
  if (code === 4) {
    expect(s.status, `${what}: the page's "no longer physical" only while the model says 0, 1 or spun`).toBeLessThan(3);
    if (s.status === 2) expect(s.speed_m_s, `${what}: after a spin, only for a speed run away`).toBeGreaterThan(100);
  }
  else if (code === 5) expect(s.status, `${what}: the page's "more grip than a road tyre" only while the model says 0`).toBe(0);
  else expect(code, `${what}: banner status = the model's`).toBe(s.status);
  expect(b.detail.length, `${what}: the banner explains`).toBeGreaterThan(20);
  return code;
}

/**
 * Runs `seconds` of simulated time through the page's frame update, in chunks; after each chunk it
 * pauses (the banner then shows the state as it is) and checks the readouts and the banner. When
 * the page pauses itself (spun, stopped, beyond) it goes on, up to `resumes` times, pressing Play as
 * a curious user would. Returns the banner codes seen.
 */
async function runChecked(page, what, seconds, { chunk = 2, resumes = 2 } = {}) {
  const seen = new Set();
  let done = 0;
  let resumed = 0;
  while (done < seconds - 1e-9) {
    await setRunning(page, true, { strict: false });
    const want = Math.min(chunk, seconds - done);
    const r = await page.evaluate((h) => window.fourws.fastForward(h), want);
    done += r.advancedS;
    const selfPaused = r.advancedS < want - 1e-9;
    await setRunning(page, false);
    const t = await simTime(page);
    const where = `${what} at t = ${t.toFixed(2)} s`;
    seen.add(await expectBannerMatches(page, where));
    expectSaneReadouts(await readouts(page), where);
    if (selfPaused) {
      if (resumed >= resumes || (await bannerState(page)).status === '3') break; // stopped: frozen until Reset
      resumed++;
    }
  }
  return seen;
}

/** Reset recovers: time 0, status ok, banner gone, sane readouts, at the origin; the settings kept. */
async function expectResetRecovers(page, what, inputs) {
  await setRunning(page, false); // reset keeps play or pause: paused, t = 0 stays to be seen
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page), { message: `${what}: reset to t = 0` }).toBe(0);
  await pauseAndSettle(page);
  await expect(page.locator('#status-banner'), `${what}: no banner after reset`).toBeHidden();
  const s = await state(page);
  expect(s.status, `${what}: status after reset`).toBe(0);
  for (const k of ['x', 'y', 'psi', 'r']) expect(Math.abs(s[k]), `${what}: ${k} after reset`).toBe(0);
  expect(s.speed_m_s).toBeCloseTo(inputs.speed, 6);
  expectSaneReadouts(await readouts(page), `${what}, after reset`);
  expect(Number(await page.getByTestId('top-view').getAttribute('data-trail-points'))).toBeLessThanOrEqual(1);
  // Nothing the user set is lost.
  await expect(page.getByTestId('steer')).toHaveValue(String(inputs.steer));
  await expect(page.getByTestId('kl')).toHaveValue(String(inputs.kl));
  await expect(page.getByTestId('speed-target')).toHaveValue(String(inputs.speed));
  await expect(page.getByTestId('wide-range')).toBeChecked();
  await expect(page.getByTestId('play')).toBeEnabled();
  // And it runs again.
  await setRunning(page, true, { strict: false });
  const r = await page.evaluate(() => window.fourws.fastForward(0.1));
  expect(r.advancedS, `${what}: runs again after reset`).toBeGreaterThan(0);
  await setRunning(page, false);
}

test.describe('the extremes', () => {
  test('the wide-range option: the sliders reach the hard limits (keyboard, address) and come back', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page);
    const steer = page.getByTestId('steer');
    const speed = page.getByTestId('speed-target');
    const box = page.getByTestId('wide-range');
    await expect(box).not.toBeChecked();
    await expect(steer).toHaveAttribute('max', '10');
    await expect(speed).toHaveAttribute('max', '40');
    // The option has a name, and the keyboard works it.
    await expect(page.getByRole('checkbox', { name: /Wide range/ })).toBeVisible();
    await box.focus();
    await page.keyboard.press('Space');
    await expect(box).toBeChecked();
    await expect(steer).toHaveAttribute('max', '68.75');
    await expect(steer).toHaveAttribute('min', '-68.75');
    await expect(speed).toHaveAttribute('max', '60');
    await expect(page.locator('.slider-steer .slider-ticks')).toContainText('68.75° right');
    await expect(page.locator('.slider-speed .slider-ticks')).toContainText('60 m/s');
    // The keyboard reaches the hard limit, and the model gets it.
    await steer.focus();
    await page.keyboard.press('End');
    await expect(steer).toHaveValue('68.75');
    expect((await state(page)).delta_f_rad * 180 / Math.PI).toBeCloseTo(68.75, 6);
    await speed.focus();
    await page.keyboard.press('End');
    await expect(speed).toHaveValue('60');
    await setSlider(page, 'steer', -40);
    expect((await state(page)).delta_f_rad * 180 / Math.PI).toBeCloseTo(-40, 6);
    await page.screenshot({ path: testInfo.outputPath('wide-range.png') });
    // The address keeps it: opened again, the same settings.
    await expect.poll(() => new URL(page.url()).searchParams.get('wide')).toBe('1');
    await expect.poll(() => new URL(page.url()).searchParams.get('steer')).toBe('-40');
    expect(new URL(page.url()).searchParams.get('speed')).toBe('60');
    watch.expectClean('the wide-range option');
    const page2 = await page.context().newPage();
    const watch2 = await watchPage(page2, baseURL);
    await openPage(page2, new URL(page.url()).search);
    const steer2 = page2.getByTestId('steer');
    const speed2 = page2.getByTestId('speed-target');
    await expect(page2.getByTestId('wide-range')).toBeChecked();
    await expect(steer2).toHaveValue('-40');
    await expect(speed2).toHaveValue('60');
    await expect(page2.getByTestId('url-messages')).toBeHidden();
    expect((await state(page2)).delta_f_rad * 180 / Math.PI).toBeCloseTo(-40, 6);
    // Unticked: the values come back into the normal range, applied to the model.
    await page2.getByTestId('wide-range').click();
    await expect(steer2).toHaveValue('-10');
    await expect(speed2).toHaveValue('40');
    await expect(steer2).toHaveAttribute('min', '-10');
    await expect(page2.locator('.slider-steer .slider-ticks')).toContainText('10° right');
    expect((await state(page2)).delta_f_rad * 180 / Math.PI).toBeCloseTo(-10, 6);
    await expect.poll(() => new URL(page2.url()).searchParams.get('wide')).toBeNull();
    watch2.expectClean('the page opened with wide=1');
    // Without wide=1 the address keeps the normal range and says so.
    const page3 = await page.context().newPage();
    await openPage(page3, '?steer=40');
    await expect(page3.getByTestId('url-messages')).toContainText('steer=40');
    await expect(page3.getByTestId('steer')).toHaveValue('0');
  });

  for (const tyre of ['paper', 'saturate']) {
    test(`steer ±40° and ±68.75°, Kl ±1, 60 m/s with the ${tyre} tyre: clear states, sane readouts, reset recovers`, async ({ page, baseURL }, testInfo) => {
      test.setTimeout(120_000);
      const watch = await watchPage(page, baseURL);
      await openPage(page);
      await setRunning(page, false);
      await setWide(page, true);
      if (tyre !== 'paper') await setTyre(page, tyre);
      const cases = [
        // [inputs, seconds, a banner that must appear]
        [{ steer: 40, kl: 0, speed: 20 }, 6, 1],
        [{ steer: -40, kl: 0, speed: 60 }, 6, 1],
        [{ steer: 40, kl: -1, speed: 60 }, 6, 2],
        [{ steer: -40, kl: 1, speed: 60 }, 6, 2],
        [{ steer: 40, kl: 1, speed: 20 }, 6, 2],
        [{ steer: 68.75, kl: 0, speed: 60 }, 20, null],
        [{ steer: -68.75, kl: -1, speed: 20 }, 20, 2],
        // Spins as its speed runs away: "no longer physical" (4) rather than "spun" (2).
        [{ steer: 68.75, kl: 1, speed: 60 }, 20, [2, 4]],
      ];
      const shots = new Set();
      for (const [inputs, seconds, must] of cases) {
        const what = `${tyre} tyre, steer ${inputs.steer}°, Kl ${inputs.kl}, ${inputs.speed} m/s`;
        await startRun(page, inputs);
        // The first frame, stepped: the state at once past the tyre's peak is named.
        await page.getByTestId('step').click();
        await expect.poll(() => simTime(page)).toBeGreaterThan(0);
        const first = await expectBannerMatches(page, what + ', first step');
        const seen = await runChecked(page, what, seconds);
        seen.add(first);
        if (Array.isArray(must)) expect(must.some((c) => seen.has(c)), `${what}: banner states seen ${[...seen]}, one of ${must}`).toBe(true);
        else if (must !== null) expect([...seen], `${what}: banner states seen`).toContain(must);
        else expect([...seen].some((c) => c > 0), `${what}: some out-of-range state is named`).toBe(true);
        for (const c of seen) {
          if (c > 0 && !shots.has(c)) {
            shots.add(c);
            await page.screenshot({ path: testInfo.outputPath(`${tyre}-banner-${c}.png`) });
          }
        }
        expect(await page.locator('body').innerText()).not.toContain('NaN');
        await expectResetRecovers(page, what, inputs);
      }
      // Back to a normal drive: no banner at all.
      const normal = { steer: 2, kl: 0.3, speed: 20 };
      await startRun(page, normal);
      const seen = await runChecked(page, `${tyre} tyre, back to normal`, 4);
      expect([...seen]).toEqual([0]);
      watch.expectClean(`the extremes with the ${tyre} tyre`);
    });
  }

  test('a spin-out in real frames at 2×: the page pauses with the banner, readouts sane; Play and Reset work', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page);
    await setRunning(page, false);
    await setWide(page, true);
    await page.getByTestId('time-scale').selectOption('2');
    const inputs = { steer: 40, kl: -1, speed: 60 };
    await startRun(page, inputs);
    await setRunning(page, true, { strict: false });
    await expect(page.locator('#status-banner')).toBeVisible({ timeout: 10_000 });
    await expect(page.locator('#status-title')).toHaveText(TITLES[2]);
    await expect(page.getByTestId('play'), 'a spin pauses the run').toHaveAttribute('data-running', 'false');
    expectSaneReadouts(await readouts(page), 'spun');
    await page.screenshot({ path: testInfo.outputPath('spun-real-frames.png') });
    // Play goes on ("watch what the equations do next"), the readouts stay sane.
    await setRunning(page, true, { strict: false });
    const t0 = await simTime(page);
    for (let k = 0; k < 10; k++) {
      await page.waitForTimeout(300);
      expectSaneReadouts(await readouts(page), `spun, playing on, t = ${(await simTime(page)).toFixed(2)}`);
      await expectBannerMatches(page, 'spun, playing on');
    }
    expect(await simTime(page)).toBeGreaterThan(t0);
    await expectResetRecovers(page, 'spun in real frames', inputs);
    watch.expectClean('a spin-out in real frames');
  });

  test('a spin pauses the run where it happened, however long the frames', async ({ page }) => {
    // Regression: the page paused at the end of the frame it saw the spin in, and it looked every
    // sixth frame, so the paused car had turned on: 30° at 30 m/s with Kl = −1 spins at 0.22 s,
    // and in frames of 1/15 s of simulated time (2× at 30 fps) the run paused at 0.60 s.
    const query = '?wide=1&steer=30&speed=30&kl=-1';
    const pausedAt = [];
    for (const frameS of [0.001, 1 / 60, 1 / 15, 0.25]) {
      await openRunAtStart(page, query);
      const run = await playFor(page, 3, frameS);
      expect(run.advancedS, `frames of ${frameS} s: the run paused itself`).toBeLessThan(1);
      await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false');
      await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '2');
      const s = await state(page);
      expect(s.status, 'spun').toBe(2);
      pausedAt.push(s.t);
    }
    expect(pausedAt[0]).toBeGreaterThan(0.1);
    for (const t of pausedAt) expect(t, `paused at ${pausedAt.join(', ')} s`).toBeCloseTo(pausedAt[0], 9);
  });

  test('a turn harder than a road tyre could hold is named, and the run goes on', async ({ page }) => {
    // Regression: a 10° step at 40 m/s turned at 1.8 g, in the normal range, with no word: the
    // paper's tyre has no friction limit (about 3.7 g for this car), and a student took the number.
    await openPage(page, '?preset=step&amp=10&speed=40');
    await page.evaluate(() => window.fourws.fastForward(3));
    const ay = await page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.ay));
    expect(ay, 'the model turns past 1 g here').toBeGreaterThan(1.2 * 9.81);
    await expect(page.locator('#status-banner')).toBeVisible();
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '5');
    await expect(page.locator('#status-title')).toHaveText(TITLES[5]);
    await expect(page.locator('#status-banner')).not.toHaveClass(/is-error/);
    await expect(page.getByTestId('play'), 'a note: the run goes on').toHaveAttribute('data-running', 'true');
    // Below 0.95 g the note goes: the same step at 2°.
    await page.getByTestId('preset-amplitude').fill('2');
    await page.getByTestId('preset-amplitude').press('Enter');
    await page.evaluate(() => window.fourws.fastForward(4));
    await expect(page.locator('#status-banner')).toBeHidden();
  });

  test('the grip note follows the car: 1 g of its own gravity, and what its tyres can hold', async ({ page }) => {
    // Regression: the note said "about 3.7 g for this car" whatever the tyres, and "over 1 g"
    // whatever the gravity, while its limit was 1 g of the car's own gravity.
    await openPage(page, '?preset=step&amp=10&speed=40');
    await page.evaluate(() => window.fourws.fastForward(3));
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '5');
    await expect(page.locator('#status-title')).toHaveText('More grip than a road tyre has: lateral acceleration over 1 g.');
    // The paper's tyre peaks at 33° with (2/3)·C1·√(1/3) ≈ 17.1 kN: its axles hold about 2.9 g.
    await expect(page.locator('#status-detail')).toContainText('its peaks allow about 2.9 g on this car');
    // C3 four times the paper's: the peak comes at half the slip with half the force.
    await openPage(page, '?preset=step&amp=10&speed=40&p.c3_front_n_per_rad3=177600&p.c3_rear_n_per_rad3=174400');
    await page.evaluate(() => window.fourws.fastForward(3));
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '5');
    await expect(page.locator('#status-detail')).toContainText('its peaks allow about 1.5 g on this car');
    // Gravity 0.5 m/s²: a road tyre holds 0.05 g, and the title says that limit, not 1 g.
    await openPage(page, '?p.gravity_m_s2=0.5&steer=0.5');
    await page.evaluate(() => window.fourws.fastForward(3));
    const ayG = await page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.ay) / 9.80665);
    expect(ayG).toBeGreaterThan(0.051);
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '5');
    await expect(page.locator('#status-title')).toHaveText('More grip than a road tyre has: lateral acceleration over 0.051 g.');
    await expect(page.locator('#status-detail')).toContainText('Road tyres hold about 0.8 to 1 times gravity (here 0.5 m/s²)');
  });

  test('a spin whose numbers run away is called no longer physical', async ({ page }) => {
    // Regression: at 68.75° and 60 m/s with Kl = 1 the car spins (sideslip past 30° at 0.19 s) as
    // its speed runs to 1000 m/s and more (past 360 km/h at 0.22 s), and the banner said only that
    // it spun (and Play ran on for minutes of it). The page checks its own bounds once a frame, so
    // what it meets first depends on the frame length; in updates of 4 ms of simulated time
    // (fastForward's, not the display's) it meets each stage in turn, and each pauses the run.
    await openRunAtStart(page);
    const banner = page.locator('#status-banner');
    const playUntilPaused = async () => {
      const run = await playFor(page, 2, 0.004);
      expect(run.advancedS, 'the run paused itself').toBeLessThan(0.2);
      await expect(page.getByTestId('play'), 'the run paused').toHaveAttribute('data-running', 'false');
      return state(page);
    };
    // 0.1 s: over 5 g (or a turn a second) while the model still says only "past the peak".
    let s = await playUntilPaused();
    await expect(banner).toHaveAttribute('data-status', '4');
    expect(s.status, 'the model says at most past the peak').toBeLessThan(2);
    // Play: the spin.
    s = await playUntilPaused();
    await expect(banner).toHaveAttribute('data-status', '2');
    await expect(page.locator('#status-title')).toHaveText(TITLES[2]);
    expect(s.speed_m_s, 'before the speed ran away').toBeLessThan(100);
    // Play again: the speed runs away, and the page says so rather than playing on.
    s = await playUntilPaused();
    await expect(banner).toHaveAttribute('data-status', '4');
    await expect(page.locator('#status-title')).toHaveText(TITLES[4]);
    expect(s.status, 'the model still says spun').toBe(2);
    expect(s.speed_m_s, 'and the speed ran away').toBeGreaterThan(100);
  });

  test('paused for 5 g, then Play in long frames: the spin and then the runaway pause the run again', async ({ page }) => {
    // Regression: a pause for one thing beyond a car (5 g) was a pause for "beyond" itself, so when
    // frames long enough to skip the spin met the runaway next, the run played on for ever under the
    // same banner (CI's slow frames did this). The spin can no longer be skipped (the adapter stops
    // its frame there), and the runaway after it is still a pause of its own.
    await openRunAtStart(page);
    expect((await playFor(page, 3, 0.004)).advancedS, 'the 5 g paused the run').toBeLessThan(0.2);
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '4');
    expect((await state(page)).status, 'short of a spin').toBeLessThan(2);
    // Quarter-second frames: the spin pauses the run in the first of them.
    expect((await playFor(page, 3, 0.25)).advancedS, 'the spin paused the run').toBeLessThanOrEqual(0.25);
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '2');
    expect((await state(page)).speed_m_s, 'before the runaway').toBeLessThan(100);
    // Play on in quarter-second frames: the speed runs away, a pause of its own.
    const third = await playFor(page, 3, 0.25);
    expect(third.advancedS, 'the runaway paused the run').toBeLessThan(3);
    await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false');
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '4');
    const s = await state(page);
    expect(s.status, 'spun').toBe(2);
    expect(s.speed_m_s, 'and run away').toBeGreaterThan(100);
  });

  test('at the display\'s own frame rate the spin still ends paused as no longer physical', async ({ page }) => {
    // Real frames (up to 0.1 s of simulated time each when slow) may skip a stage: whichever the
    // page meets, it pauses, and Play reaches the runaway and its banner.
    await openRun(page);
    const play = page.getByTestId('play');
    for (let k = 0; k < 3; k++) {
      await expect(play, 'the run paused').toHaveAttribute('data-running', 'false', { timeout: 20_000 });
      if ((await state(page)).speed_m_s > 100) break;
      await setRunning(page, true, { strict: false });
    }
    await expect(page.locator('#status-banner')).toHaveAttribute('data-status', '4');
    await expect(page.locator('#status-title')).toHaveText(TITLES[4]);
    const s = await state(page);
    expect(s.status, 'the model says spun').toBe(2);
    expect(s.speed_m_s, 'the speed ran away').toBeGreaterThan(100);
  });

  test('compare mode: each car that spins pauses the run, and the banner names it', async ({ page }) => {
    // Regression: once one car had spun the banner named it for ever, and a second car's spin
    // neither paused the run nor was said. 30° at 30 m/s: Kl = −1 spins at 0.21 s, −0.5 later.
    await openRunAtStart(page, '?compare=1&kls=-1,-0.5,0,0.5&wide=1&steer=30&speed=30');
    const banner = page.locator('#status-banner');
    const first = await playFor(page, 5, 0.004);
    expect(first.advancedS, 'the first spin paused the run').toBeLessThan(1);
    await expect(banner).toHaveAttribute('data-status', '2');
    await expect(banner).toContainText('Car 1');
    expect((await state(page, 1)).status, 'car 2 not yet spun').toBeLessThan(2);
    const second = await playFor(page, 5, 0.004);
    expect(second.advancedS, 'the second spin paused the run').toBeLessThan(4.9);
    await expect(page.getByTestId('play')).toHaveAttribute('data-running', 'false');
    await expect(banner).toHaveAttribute('data-status', '2');
    await expect(banner).toContainText('Car 2');
    expect((await state(page, 1)).status, 'car 2 spun').toBe(2);
    // Play on: the banner keeps naming car 2 (no flicker back to car 1), and nothing pauses again.
    const third = await playFor(page, 1, 0.004);
    expect(third.advancedS).toBeCloseTo(1, 6);
    await expect(banner).toContainText('Car 2');
  });

  test('compare mode at the extremes: the banner names the car, the table stays sane', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page, '?compare=1&kls=-1,0,1&wide=1&steer=2');
    await expect(page.getByTestId('compare')).toHaveAttribute('aria-pressed', 'true');
    await expect(page.getByTestId('wide-range')).toBeChecked();
    await setRunning(page, false);
    await startRun(page, { steer: 40, speed: 60 });
    await setRunning(page, true, { strict: false });
    const seen = new Set();
    for (let k = 0; k < 8; k++) {
      await page.evaluate(() => window.fourws.fastForward(1));
      const b = await bannerState(page);
      if (!b.hidden) {
        seen.add(b.status);
        expect(b.title, 'compare mode: the banner names the car').toMatch(/^Car [1-4] \(Kl /);
      }
      const cells = await page.locator('[data-testid="compare-readouts"] td:not([hidden])').allInnerTexts();
      expect(cells.length).toBeGreaterThanOrEqual(3 * 8);
      for (const c of cells) expect(c).not.toMatch(/NaN|undefined|—/);
      const speeds = await page.evaluate(() => [0, 1, 2].map((v) => document.querySelector(`[data-testid="speed-${v}"]`).textContent));
      for (const s of speeds) expect(Math.abs(Number(s.replace(/^[<>]\s*/, '').replace('−', '-')))).toBeLessThanOrEqual(360);
      if ((await page.getByTestId('play').getAttribute('data-running')) === 'false') await setRunning(page, true, { strict: false });
    }
    expect(seen.size, 'some car leaves the model\'s range').toBeGreaterThan(0);
    await page.screenshot({ path: testInfo.outputPath('compare-extreme.png') });
    await setRunning(page, false);
    await page.getByTestId('reset').click();
    await expect.poll(() => simTime(page)).toBe(0);
    await expect(page.locator('#status-banner')).toBeHidden();
    expect(await page.evaluate(() => [0, 1, 2].map((v) => window.fourws.bridge.status(v)))).toEqual([0, 0, 0]);
    watch.expectClean('compare mode at the extremes');
  });
});
