// Every failure a user can cause has a clear message and a way back, and nothing the user set is
// lost: the WebAssembly model that does not load (blocked, missing, corrupt; on both pages), a bad
// parameter file, a state that turns non-finite (extreme but valid parameters), and an internal
// error of the simulator (injected) — after which Reset starts again with a fresh simulator.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import {
  openPage, simTime, setRunning, pauseAndSettle, state, readouts, expectSaneReadouts, bannerState, setSlider,
} from './helpers/sim-page.mjs';

const WASM = '**/pkg/fourws_wasm_bg.wasm';

/** Console errors and uncaught exceptions, except the browser's own line for a request we blocked. */
function watchErrors(page, blocked) {
  const errors = [];
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    if (blocked && /Failed to load resource|net::ERR_/.test(m.text())) return;
    errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push('uncaught: ' + e.message));
  return errors;
}

/** Parameters each inside its allowed range whose run overflows at once (1° of steering, 20 m/s). */
const OVERFLOWING = {
  c1_front_n_per_rad: 1e6, c1_rear_n_per_rad: 1e6, iz_kgm2: 50, a_m: 5, b_m: 5, mass_sprung_kg: 50, mass_unsprung_kg: 20,
};

async function loadParamsFile(page, name, text) {
  await page.getByTestId('params-load').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

test.describe('failures a user can cause', () => {
  for (const [how, route] of [
    ['blocked', (r) => r.abort('blockedbyclient')],
    ['missing (404)', (r) => r.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' })],
    ['corrupt', (r) => r.fulfill({ status: 200, contentType: 'application/wasm', body: Buffer.from('this is not wasm at all') })],
  ]) {
    test(`the wasm model ${how}: the live page says what happened and what to do`, async ({ page }, testInfo) => {
      const errors = watchErrors(page, true);
      await page.route(WASM, route);
      await page.goto('./');
      const boot = page.locator('#boot');
      await expect(boot).toBeVisible();
      await expect(boot).toHaveClass(/boot-error/, { timeout: 15_000 });
      await expect(page.locator('#boot-title')).toHaveText('The WebAssembly model could not be loaded.');
      await expect(page.locator('#boot-detail')).toContainText('pkg/fourws_wasm_bg.wasm');
      await expect(page.locator('#boot-detail')).toContainText('reload the page');
      await expect(page.locator('#boot-hint')).toContainText('What am I looking at?');
      await expect(page.locator('body')).toHaveClass(/sim-unavailable/);
      // Not blank: the explanation is there, the controls are visibly off.
      await expect(page.locator('details.explain').first()).toBeVisible();
      // All of it opened, the explanation grows the page (not a short box of its own to scroll).
      expect(await page.evaluate(() => {
        document.querySelectorAll('details.explain').forEach((d) => { d.open = true; });
        const side = document.querySelector('.side-pane');
        return side.scrollHeight - side.clientHeight;
      }), 'the explanation is not cut to a scrolling box').toBeLessThanOrEqual(1);
      await expect(page.getByTestId('play')).toBeDisabled();
      await expect(page.getByTestId('reset')).toBeDisabled();
      expect(await page.evaluate(() => window.fourws)).toBeUndefined();
      await page.screenshot({ path: testInfo.outputPath(`wasm-${how.split(' ')[0]}.png`) });
      expect(errors, 'no page errors besides the failed request').toEqual([]);
      // The way back: once the file arrives, a reload works.
      await page.unroute(WASM);
      await openPage(page);
      await expect(page.locator('#boot')).toBeHidden();
      expect(errors).toEqual([]);
    });
  }

  test('the adapter\'s JS missing (404): both pages say which file and what to do, and recover', async ({ page, context }) => {
    const errors = watchErrors(page, true);
    const glue = '**/pkg/fourws_wasm.js';
    await context.route(glue, (r) => r.fulfill({ status: 404, contentType: 'text/plain', body: 'not found' }));
    for (const [path, hint] of [['./', 'What am I looking at?'], ['./experiments.html', 'live simulator']]) {
      await page.goto(path);
      await expect(page.locator('#boot')).toHaveClass(/boot-error/, { timeout: 15_000 });
      await expect(page.locator('#boot-title')).toHaveText('The model\'s code could not be loaded.');
      await expect(page.locator('#boot-detail')).toContainText('pkg/fourws_wasm.js');
      await expect(page.locator('#boot-hint')).toContainText(hint);
    }
    await expect(page.getByTestId('exp-status')).toHaveText('unavailable');
    expect(errors, 'no page errors besides the failed requests').toEqual([]);
    await context.unroute(glue);
    await openPage(page);
    await expect(page.locator('#boot')).toBeHidden();
  });

  test('the wasm model blocked: the experiments page says so too', async ({ page, context }, testInfo) => {
    const errors = watchErrors(page, true);
    await context.route(WASM, (r) => r.abort('blockedbyclient')); // the context's routes cover the worker too
    await page.goto('./experiments.html');
    await expect(page.getByTestId('exp-status')).toHaveText('unavailable', { timeout: 20_000 });
    await expect(page.locator('#boot')).toBeVisible();
    await expect(page.locator('#boot-title')).toHaveText('The WebAssembly model could not be loaded.');
    await expect(page.locator('#boot-detail')).toContainText('pkg/fourws_wasm_bg.wasm');
    await expect(page.locator('#boot-hint')).toContainText('live simulator');
    await page.screenshot({ path: testInfo.outputPath('experiments-wasm-blocked.png') });
    expect(errors).toEqual([]);
  });

  test('a bad parameter file: named, nothing loaded, nothing lost; a good one then applies', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page);
    await setRunning(page, false);
    await setSlider(page, 'steer', 2.5);
    await setSlider(page, 'kl', -0.3);
    await setSlider(page, 'speed-target', 25);
    await page.getByTestId('params-open').click();
    await page.getByTestId('param-mass_sprung_kg').fill('1300');
    await page.getByTestId('param-mass_sprung_kg').press('Enter');
    await expect.poll(() => page.evaluate(() => window.fourws.bridge.params.mass_sprung_kg)).toBe(1300);
    const before = await page.evaluate(() => ({ ...window.fourws.bridge.params }));
    const status = page.getByTestId('params-status');
    const bad = [
      ['broken.json', '{"mass_sprung_kg": 1300,', /broken\.json is not valid JSON.*Nothing was loaded/],
      ['list.json', '[1, 2, 3]', /list\.json must hold a JSON object.*Nothing was loaded/],
      ['null.json', 'null', /null\.json must hold a JSON object/],
      ['text.json', 'hello', /text\.json is not valid JSON/],
      ['empty.json', '', /empty\.json is not valid JSON/],
      ['range.json', '{"mass_sprung_kg": -5}', /range\.json: .*mass_sprung_kg.*Nothing was loaded/],
      ['typo.json', '{"mass_sprung_kgg": 1300}', /typo\.json: .*mass_sprung_kgg.*Nothing was loaded/],
      ['type.json', '{"mass_sprung_kg": "heavy"}', /type\.json: .*mass_sprung_kg.*Nothing was loaded/],
      ['option.json', '{"tyre_model": "slick"}', /option\.json: .*tyre_model.*Nothing was loaded/],
      ['binary.json', '\u0000\u0001\u0002\u00ff', /binary\.json is not valid JSON/],
      // As the CLI says of them (the page used to take the last value, and to read 1e400 as "inf").
      ['twice.json', '{"a_m": 1.0,\n "b_m": 1.5,\n "a_m": 1.1}', /^twice\.json: field "a_m" is given twice \(lines 1, 3\)\. Nothing was loaded/],
      ['huge.json', '{\n "mass_sprung_kg": 1e400}', /^huge\.json: field "mass_sprung_kg" is a number beyond the range of a double \(line 2\).*Nothing was loaded/],
    ];
    for (const [name, text, want] of bad) {
      await loadParamsFile(page, name, text);
      await expect(status, name).toHaveText(want);
      await expect(status).toHaveAttribute('data-kind', 'error');
      expect(await page.evaluate(() => ({ ...window.fourws.bridge.params })), `${name}: the parameters in force are unchanged`).toEqual(before);
      await expect(page.getByTestId('param-mass_sprung_kg'), `${name}: the field keeps the applied value`).toHaveValue('1300');
    }
    await page.screenshot({ path: testInfo.outputPath('bad-params-file.png') });
    // Nothing the user set is lost, and the run goes on.
    await page.getByTestId('params-close').click();
    await expect(page.getByTestId('steer')).toHaveValue('2.5');
    await expect(page.getByTestId('kl')).toHaveValue('-0.3');
    await expect(page.getByTestId('speed-target')).toHaveValue('25');
    await setRunning(page, true);
    const t0 = await simTime(page);
    await expect.poll(() => simTime(page)).toBeGreaterThan(t0 + 0.3);
    await expect(page.locator('#status-banner')).toBeHidden();
    // A good file applies (keys left out: the paper's values).
    await page.getByTestId('params-open').click();
    await loadParamsFile(page, 'heavy.json', '{"mass_sprung_kg": 1400}');
    await expect(status).toContainText('Applied heavy.json');
    expect(await page.evaluate(() => window.fourws.bridge.params.mass_sprung_kg)).toBe(1400);
    watch.expectClean('bad parameter files');
  });

  test('a state that turns non-finite: the banner names it and says press Reset; Reset recovers; nothing lost', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page);
    await setRunning(page, false);
    await setSlider(page, 'steer', 1);
    await setSlider(page, 'kl', 0.2);
    await page.getByTestId('params-open').click();
    await loadParamsFile(page, 'overflow.json', JSON.stringify(OVERFLOWING));
    await expect(page.getByTestId('params-status')).toContainText('Applied overflow.json');
    await page.getByTestId('params-close').click();
    await page.getByTestId('reset').click();
    await expect.poll(() => simTime(page)).toBe(0);
    // The car spins (and its numbers run away) before its state turns non-finite: each pauses the
    // run where it happens, and Play goes on to the next.
    const play = page.getByTestId('play');
    const seen = [];
    for (let k = 0; k < 4; k++) {
      await setRunning(page, true, { strict: false });
      await expect(play, 'the run paused').toHaveAttribute('data-running', 'false');
      seen.push(await page.locator('#status-banner').getAttribute('data-status'));
      if (seen.at(-1) === '3') break;
    }
    expect(seen.at(-1), `the banners on the way: ${seen.join(', ')}`).toBe('3');
    await expect(page.locator('#status-banner')).toBeVisible();
    await expect(page.locator('#status-title')).toHaveText('Stopped: the state became non-finite — press Reset.');
    await expect(page.locator('#status-detail')).toContainText('Press Reset to start again');
    await expect(page.locator('#status-detail')).toContainText('non-finite');
    await expect(page.locator('#status-detail')).not.toHaveText(/\d\.\d{4,}/); // no 21.814500000003676
    await expect(page.getByTestId('play'), 'stopped: paused').toHaveAttribute('data-running', 'false');
    const s = await state(page);
    expect(s.status).toBe(3);
    expectSaneReadouts(await readouts(page), 'stopped, non-finite');
    expect(await page.locator('body').innerText()).not.toContain('NaN');
    await page.screenshot({ path: testInfo.outputPath('stopped-non-finite.png') });
    // Play cannot make it worse: it stays frozen, the readouts sane.
    await setRunning(page, true, { strict: false });
    await page.waitForTimeout(500);
    await setRunning(page, false);
    expect((await state(page)).status).toBe(3);
    expectSaneReadouts(await readouts(page), 'stopped, after Play');
    // Reset: time 0, status ok, the "stopped" banner gone; the sliders and the parameters kept. (With
    // these parameters the 1° of steering already asks ~500 m/s² of the 70 kg car at t = 0, so the
    // page may say at once that the numbers are no longer physical: status 4, never 3.)
    await page.getByTestId('reset').click();
    await expect.poll(() => simTime(page)).toBe(0);
    expect((await state(page)).status).toBe(0);
    const b = await bannerState(page);
    expect(b.hidden || b.status === '4', `after reset: ${JSON.stringify(b)}`).toBe(true);
    expectSaneReadouts(await readouts(page), 'after reset');
    await setSlider(page, 'steer', 0);
    await page.getByTestId('reset').click();
    await expect(page.locator('#status-banner'), 'straight ahead: no banner').toBeHidden();
    await setSlider(page, 'steer', 1);
    await expect(page.getByTestId('steer')).toHaveValue('1');
    await expect(page.getByTestId('kl')).toHaveValue('0.2');
    expect(await page.evaluate(() => window.fourws.bridge.params.iz_kgm2)).toBe(50);
    // The way out: the paper's values, and it runs.
    await page.getByTestId('params-open').click();
    await page.getByTestId('params-reset').click();
    await expect(page.getByTestId('params-status')).toContainText('paper');
    await page.getByTestId('params-close').click();
    await page.getByTestId('reset').click();
    await setRunning(page, true);
    const r = await page.evaluate(() => window.fourws.fastForward(5));
    expect(r.advancedS).toBeCloseTo(5, 6);
    await pauseAndSettle(page);
    expect((await state(page)).status).toBe(0);
    await expect(page.locator('#status-banner')).toBeHidden();
    watch.expectClean('a non-finite state and its reset');
  });

  test('an internal error of the simulator: the banner says so, Reset starts a fresh one, settings kept', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await openPage(page, '?compare=1&kls=-0.3,0,0.3&steer=2&p.mass_sprung_kg=1300');
    await expect(page.getByTestId('compare')).toHaveAttribute('aria-pressed', 'true');
    await setRunning(page, true);
    const old = await page.evaluate(() => {
      const sim = window.fourws.sim;
      sim.advance = () => {
        throw new Error('injected failure in advance');
      };
      return sim.vehicles;
    });
    expect(old).toBe(3);
    await expect(page.locator('#status-banner')).toBeVisible();
    await expect(page.locator('#status-title')).toHaveText('The simulation stopped with an internal error.');
    await expect(page.locator('#status-detail')).toContainText('injected failure in advance');
    await expect(page.locator('#status-detail')).toContainText('press Reset');
    await expect(page.getByTestId('play')).toBeDisabled();
    await expect(page.getByTestId('reset')).toBeEnabled();
    await page.screenshot({ path: testInfo.outputPath('internal-error.png') });
    // Reset: a fresh simulator with everything the user set.
    await page.getByTestId('reset').click();
    await expect(page.locator('#status-banner')).toBeHidden();
    await expect(page.getByTestId('play')).toBeEnabled();
    expect(await simTime(page)).toBe(0);
    const after = await page.evaluate(() => ({
      fresh: !Object.prototype.hasOwnProperty.call(window.fourws.sim, 'advance'),
      vehicles: window.fourws.sim.vehicles,
      kls: [0, 1, 2].map((v) => window.fourws.bridge.latest(window.fourws.bridge.ch.kl, v)),
      mass: window.fourws.bridge.params.mass_sprung_kg,
      search: location.search,
    }));
    expect(after.fresh, 'a new Simulator').toBe(true);
    expect(after.vehicles).toBe(3);
    expect(after.kls.map((k) => +k.toFixed(6))).toEqual([-0.3, 0, 0.3]);
    expect(after.mass).toBe(1300);
    expect(after.search).toContain('steer=2');
    expect(after.search).toContain('p.mass_sprung_kg=1300');
    await expect(page.getByTestId('steer')).toHaveValue('2');
    await setRunning(page, true);
    const r = await page.evaluate(() => window.fourws.fastForward(3));
    expect(r.advancedS).toBeCloseTo(3, 6);
    await pauseAndSettle(page);
    expect(await page.evaluate(() => [0, 1, 2].map((v) => window.fourws.bridge.status(v)))).toEqual([0, 0, 0]);
    // The cars turn as before the error: Kl −0.3 yaws most (the physics is the same, with 1300 kg).
    const yaw = await page.evaluate(() => [0, 1, 2].map((v) => window.fourws.bridge.latest(window.fourws.bridge.ch.r, v)));
    expect(yaw[0]).toBeGreaterThan(yaw[1]);
    expect(yaw[1]).toBeGreaterThan(yaw[2]);
    expect((await bannerState(page)).hidden).toBe(true);
    watch.expectClean('an internal error and its reset');
  });
});

// Two ways a teacher's copy of the site can stop its modules from running, which the browser
// reports only in its console: each page then said "Loading the simulator…" for ever, the way out
// hidden for 5 s and wrong (it blamed an old browser).
test.describe('a page whose modules the browser will not run says why at once', () => {
  const dist = join(dirname(fileURLToPath(import.meta.url)), '..', 'dist');
  for (const [file, failClass] of [['index.html', 'sim-unavailable'], ['experiments.html', 'exp-unavailable']]) {
    test(`${file} opened from a file:// address`, async ({ page }) => {
      await page.goto(pathToFileURL(join(dist, file)).href);
      await expect(page.locator('#boot')).toHaveClass(/boot-error/, { timeout: 2000 });
      await expect(page.locator('#boot-title')).toHaveText('Open this page from a web server.');
      await expect(page.locator('#boot-detail')).toContainText('npm start');
      await expect(page.locator('#boot-detail')).toContainText('dist/');
      await expect(page.locator('body')).toHaveClass(new RegExp(failClass));
    });
  }

  test('served at its folder without the trailing slash: the unstyled page says what to fix', async ({ page }) => {
    // Every relative URL then points one folder up: no styles, no scripts, and (before) only a hint
    // about file:// and old browsers.
    const html = readFileSync(join(dist, 'index.html'), 'utf8');
    await page.route('**/course/sim', (r) => r.fulfill({ contentType: 'text/html; charset=utf-8', body: html }));
    await page.goto('./course/sim');
    const hint = page.locator('#boot-hint');
    await expect(hint).toBeVisible();
    await expect(hint).toContainText('trailing slash');
    await expect(hint).toContainText('…/sim/');
  });

  /** The live page in a course page's frame with this `sandbox` attribute. */
  async function inSandbox(page, sandbox) {
    await page.route('**/__host.html', (r) => r.fulfill({
      contentType: 'text/html; charset=utf-8',
      body: `<!doctype html><title>course</title><iframe sandbox="${sandbox}" src="./" style="width:900px;height:700px"></iframe>`,
    }));
    await page.goto('./__host.html');
    return page.frameLocator('iframe');
  }

  test('the live page in a sandboxed frame without allow-same-origin', async ({ page }) => {
    const frame = await inSandbox(page, 'allow-scripts');
    await expect(frame.locator('#boot')).toHaveClass(/boot-error/, { timeout: 5000 });
    await expect(frame.locator('#boot-title')).toHaveText('The frame this page is in blocks its scripts.');
    await expect(frame.locator('#boot-detail')).toContainText('allow-scripts allow-same-origin');
  });

  test('the live page in a frame sandboxed with allow-same-origin runs', async ({ page }) => {
    const frame = await inSandbox(page, 'allow-scripts allow-same-origin');
    await expect(frame.getByTestId('play')).toBeEnabled({ timeout: 15_000 });
    await expect(frame.locator('#boot')).toBeHidden();
    await expect(frame.locator('body')).not.toHaveClass(/sim-unavailable/);
  });
});
