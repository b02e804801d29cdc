// The experiments page (web/experiments.html) on the built site (dist/): the paper's section-6
// experiments for ramp, saw and half-saw, every catalog figure drawn with one series per Kl and
// its notes; computed in a worker so the page stays responsive; stale results dropped; the
// numbers agree with MODEL.md §8 e; PNG export; strict CSP and a sub-path.
import { readFileSync } from 'node:fs';
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { startServer } from './helpers/server.mjs';
import { addressWrites, watchAddressWrites } from './helpers/address-writes.mjs';

const READY_TIMEOUT = 30_000;
const INPUTS = ['ramp', 'saw', 'halfsaw'];

/** Waits until the page shows "ready" for `input`, failing early on a page problem. */
async function waitReady(page, watch, input) {
  const status = page.getByTestId('exp-status');
  const deadline = Date.now() + READY_TIMEOUT;
  while (Date.now() < deadline && watch.problems.length === 0) {
    const [text, shown] = await Promise.all([
      status.textContent(),
      page.getByTestId('exp-figures').getAttribute('data-input'),
    ]);
    if (text === 'ready' && (!input || shown === input)) break;
    if (text === 'error' || text === 'unavailable') break;
    await page.waitForTimeout(50);
  }
  watch.expectClean('the experiments page');
  await expect(status, 'the experiment did not finish').toHaveText('ready', { timeout: 1_000 });
  if (input) await expect(page.getByTestId('exp-figures')).toHaveAttribute('data-input', input, { timeout: 1_000 });
  const ms = Number(await status.getAttribute('data-ms'));
  expect(ms, 'data-ms is the compute time in ms').toBeGreaterThan(0);
  return ms;
}

const catalogOf = (page) => page.evaluate(() => window.fourwsExperiments.catalog);

/** Every catalog figure is drawn with `series` Kl series of the right length, and its notes. */
async function expectFigures(page, catalog, input, series) {
  const inputIndex = catalog.inputs.findIndex((i) => i.id === input);
  const points = Math.floor(Math.round(catalog.durationS / catalog.dtS) / catalog.plotEvery) + 1;
  await expect(page.getByTestId('exp-input-title')).toHaveText(catalog.inputs[inputIndex].title);
  await expect(page.getByTestId('exp-input-note')).toHaveText(catalog.inputs[inputIndex].note);
  for (const f of catalog.figures) {
    const fig = page.getByTestId('fig-' + f.id);
    await expect(fig, `figure ${f.id}`).toBeVisible();
    await expect(fig, `figure ${f.id}: series drawn`).toHaveAttribute('data-series', String(series));
    await expect(fig, `figure ${f.id}: points per series`).toHaveAttribute('data-points', String(points));
    await expect(fig.locator('canvas').first(), `figure ${f.id} has a plot`).toBeVisible();
    await expect(fig.getByRole('heading', { name: f.title, exact: true })).toBeVisible();
    await expect(fig.locator('.exp-legend li'), `figure ${f.id}: legend`).toHaveCount(
      series + (f.reference ? 1 : 0) + (f.x.channel === 't' ? 0 : 1),
    );
    for (const k of catalog.kls) await expect(fig.locator('.exp-legend')).toContainText(k.label);
    const note = f.notes[inputIndex];
    await expect(page.getByTestId('note-paper-' + f.id)).toContainText(note.paper);
    await expect(page.getByTestId('note-model-' + f.id)).toContainText(note.model);
    const label = await page.getByTestId('plot-' + f.id).getAttribute('aria-label');
    expect(label, `figure ${f.id}: aria-label names both axes`).toContain(f.x.label);
    expect(label).toContain(f.y.label);
  }
}

test('the experiments page draws every figure with its notes for ramp, saw and half-saw', async ({ page, baseURL }, testInfo) => {
  const watch = await watchPage(page, baseURL);
  const response = await page.goto('./experiments.html');
  expect(response?.status()).toBe(200);
  await waitReady(page, watch, 'ramp');
  const catalog = await catalogOf(page);
  expect(catalog.inputs.map((i) => i.id)).toEqual(INPUTS);
  expect(catalog.figures.length).toBeGreaterThanOrEqual(10);
  expect(await page.evaluate(() => window.fourwsExperiments.mode), 'computed in the worker').toBe('worker');
  for (const input of INPUTS) {
    if (input !== 'ramp') await page.getByTestId('exp-input').selectOption(input);
    await waitReady(page, watch, input);
    await expectFigures(page, catalog, input, catalog.kls.length);
    await page.screenshot({ path: testInfo.outputPath(`experiments-${input}.png`), fullPage: true });
  }
  watch.expectClean();
});

test('the figures agree with the model\'s claims (MODEL.md §8 e) and with a direct runExperiment', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?input=saw');
  await waitReady(page, watch, 'saw');
  const fig = (id) => page.evaluate((i) => window.fourwsExperiments.figure(i), id);
  const peakAbs = (s) => Math.max(...s.y.map(Math.abs));
  const atT = (s, t) => s.y[s.x.findIndex((x) => x >= t - 1e-9)];
  const klOrder = (series) => series.map((s) => s.kl);

  for (const input of ['saw', 'halfsaw']) {
    if (input !== 'saw') {
      await page.getByTestId('exp-input').selectOption(input);
      await waitReady(page, watch, input);
    }
    const yaw = await fig('yaw-rate');
    expect(klOrder(yaw.series)).toEqual([-0.3, 0, 0.3]);
    const peaks = yaw.series.map(peakAbs);
    expect(peaks[0], `${input}: peak |r| of Kl = −0.3 > 2WS`).toBeGreaterThan(peaks[1]);
    expect(peaks[1], `${input}: peak |r| of 2WS > Kl = +0.3`).toBeGreaterThan(peaks[2]);
    for (const [k, s] of yaw.series.entries()) {
      const late = Math.max(...s.y.filter((_, i) => s.x[i] >= 7).map(Math.abs));
      expect(late, `${input}: r decays below 2 % of its peak by 7 s (Kl = ${s.kl})`).toBeLessThan(0.02 * peaks[k]);
    }
    // The reference series is the front steer: the same scenario for every Kl.
    const steer = await fig('steer');
    expect(Math.max(...steer.reference.y)).toBeCloseTo(2, 6);
    expect(atT({ x: steer.series[0].x, y: steer.reference.y }, 2.0)).toBeCloseTo(input === 'saw' ? -2 : 0, 6);
  }

  await page.getByTestId('exp-input').selectOption('ramp');
  await waitReady(page, watch, 'ramp');
  const yaw = await fig('yaw-rate');
  const steady = yaw.series.map((s) => s.y[s.y.length - 1]);
  expect(steady[0], 'ramp: r(−0.3) > r(0)').toBeGreaterThan(steady[1]);
  expect(steady[1], 'ramp: r(0) > r(+0.3)').toBeGreaterThan(steady[2]);
  expect(steady[2], 'ramp: r(+0.3) > 0').toBeGreaterThan(0);
  const roll = await fig('roll');
  for (const s of roll.series) expect(s.y[s.y.length - 1], 'roll settles outward (φ < 0)').toBeLessThan(0);
  const pitch = await fig('pitch');
  for (const s of pitch.series) expect(peakAbs(s), '|θ| < 2e-3 rad').toBeLessThan((2e-3 * 180) / Math.PI);
  const path = await fig('path');
  for (const s of path.series) expect(s.x[0] === 0 && s.y[0] === 0, 'paths start at the origin').toBe(true);
  // Seen from above, as the live top view: X to the right, Y (right of the heading) downwards, so
  // the right turn bends clockwise, its end below its start (it was once drawn mirrored, Y up).
  for (const s of path.series) {
    const n = s.x.length - 1;
    const [a, b] = await page.evaluate(([x0, y0, x1, y1]) =>
      [window.fourwsExperiments.drawnAt('path', x0, y0), window.fourwsExperiments.drawnAt('path', x1, y1)], [s.x[0], s.y[0], s.x[n], s.y[n]]);
    expect(s.y[n], 'the ramp turns right (Y > 0)').toBeGreaterThan(10);
    expect(b.top - a.top, `Kl = ${s.kl}: the path's end is drawn below its start`).toBeGreaterThan(50);
    expect(b.left - a.left, `Kl = ${s.kl}: and to the right of it`).toBeGreaterThan(50);
  }

  // The same numbers straight from the adapter, on the page's main thread.
  const direct = await page.evaluate(async () => {
    const api = await import(new URL('pkg/fourws_wasm.js', document.baseURI).href);
    await api.default();
    const names = api.channelList().map((c) => c.name);
    const r = names.indexOf('r');
    const scale = window.fourwsExperiments.catalog.figures.find((f) => f.id === 'yaw-rate').y.scale;
    const data = api.runExperiment({ input: 'ramp', kls: [-0.3, 0, 0.3], speed: 20, duration: 10, amplitudeDeg: 2, every: 10, params: api.presetParams('paper') });
    const per = data.length / 3;
    return [0, 1, 2].map((k) => {
      const out = [];
      for (let i = 0; i < per / names.length; i++) out.push(data[k * per + i * names.length + r] * scale);
      return out;
    });
  });
  for (let k = 0; k < 3; k++) expect(yaw.series[k].y, `the worker's yaw rate equals runExperiment's (Kl #${k})`).toEqual(direct[k]);
  watch.expectClean();
});

test('the page stays responsive while an experiment computes, and drops stale results', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  // Eight cars with RK4 at 1 ms (?method=rk4): the longest run the page makes. (The default, dense
  // Dormand–Prince, computes eight cars in a few tens of ms: too fast to interrupt or to watch.)
  await page.goto('./experiments.html?input=ramp&kl=0.1,0.2,-0.1,-0.2,0.5&method=rk4');
  await waitReady(page, watch, 'ramp');
  await expect(page.getByTestId('fig-yaw-rate')).toHaveAttribute('data-series', '8');
  await page.evaluate(() => {
    const w = (window.__frames = { count: 0, maxGap: 0, last: 0, on: true });
    const status = document.querySelector('[data-testid="exp-status"]');
    const tick = (now) => {
      if (status.textContent !== 'ready') {
        if (w.last) w.maxGap = Math.max(w.maxGap, now - w.last);
        w.count++;
        w.last = now;
      } else w.last = 0;
      if (w.on) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  // A real click during the computation: its handler runs within 100 ms of the input event.
  const toggle = page.getByText('How to read these figures');
  await page.evaluate(() => {
    document.querySelector('.exp-explain summary').addEventListener('click', (e) => {
      window.__click = {
        delay: performance.now() - e.timeStamp,
        status: document.querySelector('[data-testid="exp-status"]').textContent,
      };
    }, { once: true });
  });
  const t0 = Date.now();
  await page.getByTestId('exp-input').selectOption('saw');
  await toggle.click();
  const ms = await waitReady(page, watch, 'saw');
  const wall = Date.now() - t0;
  const frames = await page.evaluate(() => {
    window.__frames.on = false;
    return window.__frames;
  });
  const click = await page.evaluate(() => window.__click);
  // A fast run may be over before the click lands; a click that came while computing must
  // have been handled within 100 ms.
  if (click.status === 'computing…') {
    expect(click.delay, 'a click while computing is handled within 100 ms').toBeLessThan(100);
  }
  await expect(page.locator('.exp-explain'), 'the click was handled').toHaveAttribute('open', '');
  // Frames must keep coming for as long as the computation lasts (a fast one leaves room for few).
  expect(frames.count, `animation frames kept coming while computing (${ms} ms compute, ${wall} ms in all)`)
    .toBeGreaterThanOrEqual(Math.min(5, Math.floor(ms / 40)));
  expect(frames.maxGap, `no frame waited long while computing for ${ms} ms`).toBeLessThan(Math.max(250, ms / 2));

  // A new request while one is running: the running one stops, only the new one is drawn.
  // The worker sees the cancel between two cars. On a loaded machine the page may read the ramp's
  // first progress only once the worker has run every car, leaving nothing to stop: then the
  // stale result must be dropped, and the race is run again (up to three times) until a cancel
  // lands mid-run.
  const stats = () => page.evaluate(() => ({ ...window.fourwsExperiments.stats }));
  let before, after, superseded;
  for (let attempt = 0; attempt < 3; attempt++) {
    before = await stats();
    await page.getByTestId('exp-input').selectOption('ramp');
    // Change the input from inside the page the moment the ramp has finished its first car with
    // at least two to go: the change cancels the run at once (no race with its end), and the
    // worker, on the next car, must see the cancel and stop.
    superseded = await page.evaluate(() => new Promise((resolve, reject) => {
      const api = window.fourwsExperiments;
      const t0 = performance.now();
      const look = () => {
        const c = api.computing;
        if (c && c.input === 'ramp' && c.done >= 1 && c.done <= c.total - 2) {
          const select = document.querySelector('[data-testid="exp-input"]');
          select.value = 'halfsaw';
          select.dispatchEvent(new Event('change', { bubbles: true }));
          resolve({ at: c, computingAfter: api.computing });
        } else if (performance.now() - t0 > 60_000) reject(new Error('the ramp never ran: ' + JSON.stringify(c)));
        else setTimeout(look, 0);
      };
      look();
    }));
    expect(superseded.computingAfter, 'the change stopped the running ramp at once').toBeNull();
    await waitReady(page, watch, 'halfsaw');
    after = await stats();
    expect(after.superseded, 'the running request was superseded').toBeGreaterThan(before.superseded);
    if (after.cancelledInWorker > before.cancelledInWorker) break;
  }
  expect(after.cancelledInWorker, `the worker stopped the stale ramp (cancelled after car ${superseded.at.done} of ${superseded.at.total})`)
    .toBeGreaterThan(before.cancelledInWorker);
  await page.getByTestId('exp-speed').fill('30');
  // The speed change is debounced: wait for the job at the new speed, then check it.
  await expect
    .poll(() => page.evaluate(() => {
      const j = window.fourwsExperiments.job;
      const ready = document.querySelector('[data-testid="exp-status"]').textContent === 'ready';
      return ready && j && j.input === 'halfsaw' ? j.speed : null;
    }), { timeout: 60_000, message: 'the half-saw at 30 m/s is computed' })
    .toBe(30);
  await waitReady(page, watch, 'halfsaw');
  const job = await page.evaluate(() => window.fourwsExperiments.job);
  expect(job.input).toBe('halfsaw');
  expect(job.speed).toBe(30);
  const steer = await page.evaluate(() => window.fourwsExperiments.figure('steer'));
  expect(steer.series[0].x[200]).toBeCloseTo(2.0, 9);
  expect(steer.reference.y[200], 'the half-saw input (0 at 2.0 s) is drawn, not the ramp (2°)').toBeCloseTo(0, 9);
  watch.expectClean();
});

test('without Web Workers the page computes on the main thread, after painting "computing"', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.addInitScript(() => {
    delete window.Worker;
    window.__statusSeen = [];
    new MutationObserver(() => {
      const s = document.querySelector('[data-testid="exp-status"]');
      if (s && window.__statusSeen[window.__statusSeen.length - 1] !== s.textContent) window.__statusSeen.push(s.textContent);
    }).observe(document, { subtree: true, childList: true, characterData: true });
  });
  await page.goto('./experiments.html?input=halfsaw');
  await waitReady(page, watch, 'halfsaw');
  expect(await page.evaluate(() => window.fourwsExperiments.mode)).toBe('main-thread');
  await expect(page.getByTestId('exp-status')).toHaveAttribute('data-mode', 'main-thread');
  expect(await page.evaluate(() => window.__statusSeen)).toContain('computing…');
  const catalog = await catalogOf(page);
  await expectFigures(page, catalog, 'halfsaw', 3);
  await expect(page.getByTestId('exp-timing')).toContainText('on the page');
  watch.expectClean();
});

test('controls: speed, amplitude, car preset and an added Kl, by keyboard too; settings in the URL', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?input=saw');
  await waitReady(page, watch, 'saw');
  const job = () => page.evaluate(() => window.fourwsExperiments.job);

  await page.getByRole('button', { name: '30 m/s', exact: true }).click();
  await waitReady(page, watch, 'saw');
  expect((await job()).speed).toBe(30);
  await page.getByTestId('exp-speed').focus();
  await page.keyboard.press('ArrowRight');
  await waitReady(page, watch, 'saw');
  expect((await job()).speed).toBe(31);
  await expect(page.getByTestId('exp-speed').locator('..').locator('..')).toContainText('31 m/s');

  await page.getByTestId('exp-amplitude').fill('1');
  await page.getByTestId('exp-amplitude').press('Tab');
  await waitReady(page, watch, 'saw');
  expect((await job()).amplitudeDeg).toBe(1);
  const steer = await page.evaluate(() => window.fourwsExperiments.figure('steer'));
  expect(Math.max(...steer.reference.y)).toBeCloseTo(1, 6);
  await expect(page.getByTestId('exp-checked'), 'settings other than the notes\' say so').toBeVisible();

  await expect(page.getByTestId('exp-checked')).not.toContainText('damped car');
  await page.getByTestId('exp-preset').selectOption('damped');
  await waitReady(page, watch, 'saw');
  expect((await job()).preset).toBe('damped');
  // The notes' remarks on the undamped body's ringing are disowned for the damped car (they were not).
  await expect(page.getByTestId('exp-checked')).toContainText('With the damped car, the remarks on undamped roll and pitch');

  await page.getByTestId('exp-kl-custom').fill('-0.5');
  await page.getByTestId('exp-kl-custom').press('Enter');
  await waitReady(page, watch, 'saw');
  expect((await job()).kls).toEqual([-0.3, 0, 0.3, -0.5]);
  for (const id of ['yaw-rate', 'path', 'roll-phase']) {
    await expect(page.getByTestId('fig-' + id)).toHaveAttribute('data-series', '4');
    await expect(page.getByTestId('fig-' + id).locator('.exp-legend')).toContainText('Kl = −0.5 (negative phase, added)');
  }
  const yaw = await page.evaluate(() => window.fourwsExperiments.figure('yaw-rate'));
  expect(yaw.series.map((s) => s.colour).length, 'four series').toBe(4);
  expect(new Set(yaw.series.map((s) => s.colour)).size, 'each series its own colour').toBe(4);
  const url = new URL(page.url());
  expect(Object.fromEntries(url.searchParams)).toEqual({ input: 'saw', speed: '31', amp: '1', preset: 'damped', kl: '-0.5' });

  // The same view from the URL alone.
  await page.goto(page.url());
  await waitReady(page, watch, 'saw');
  expect(await job()).toMatchObject({ input: 'saw', speed: 31, amplitudeDeg: 1, preset: 'damped', kls: [-0.3, 0, 0.3, -0.5] });

  await page.getByTestId('exp-kl-remove').focus();
  await page.keyboard.press('Enter');
  await waitReady(page, watch, 'saw');
  await expect(page.getByTestId('fig-yaw-rate')).toHaveAttribute('data-series', '3');
  watch.expectClean();
});

test('the address: each value it could not use is named, and the input note follows the amplitude', async ({ page, baseURL }) => {
  // Regression: bad values and a ninth Kl were dropped without a word (the simulator names
  // them), and the saw's note said "0 → +2° → −2° → 0" whatever the amplitude.
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?input=xx&speed=abc&amp=1e9&preset=sporty&kl=0.1,0.2,0.4,0.5,0.6,0.7,abc');
  await waitReady(page, watch, 'ramp');
  const box = page.getByTestId('exp-url-messages');
  await expect(box).toBeVisible();
  for (const said of ['input="xx" is not one of ramp, saw, halfsaw; using ramp', 'speed="abc" is not a number from 5 to 40 m/s; using 20',
    'amp="1e9" is not a number from 0.1 to 5°; using 2', 'preset="sporty" is not one of paper, damped; using paper',
    'kl: at most 8 ratios are compared; "0.7" and any after it left out']) await expect(box).toContainText(said);
  expect(await page.evaluate(() => window.fourwsExperiments.job)).toMatchObject({ input: 'ramp', speed: 20, amplitudeDeg: 2, kls: [-0.3, 0, 0.3, 0.1, 0.2, 0.4, 0.5, 0.6] });
  await page.getByTestId('exp-url-messages-close').click();
  await expect(box).toBeHidden();
  // A clean address has nothing to say; the saw's note gives the amplitude in force.
  await page.goto('./experiments.html?input=saw&amp=4');
  await waitReady(page, watch, 'saw');
  await expect(box).toBeHidden();
  await expect(page.getByTestId('exp-input-note')).toContainText('one triangle 0 → +4° → −4° → 0 over 2 s');
  await page.getByTestId('exp-amplitude').fill('2');
  await page.getByTestId('exp-amplitude').press('Tab');
  await waitReady(page, watch, 'saw');
  await expect(page.getByTestId('exp-input-note')).toContainText('one triangle 0 → +2° → −2° → 0 over 2 s');
  watch.expectClean();
});

test('moving the speed slider writes the address once the settings settle, not at every step', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?input=ramp&speed=20');
  await waitReady(page, watch, 'ramp');
  await watchAddressWrites(page);
  await page.getByTestId('exp-speed').focus();
  for (let k = 0; k < 8; k++) await page.keyboard.press('ArrowRight'); // eight steps, each an input event
  await waitReady(page, watch, 'ramp');
  expect(new URL(page.url()).searchParams.get('speed')).toBe('28');
  expect(await addressWrites(page), 'addresses written for eight quick steps').toBe(1);

  // A change whose address still waits for the settings to settle is written when the window
  // loses focus (a click into the address bar) or the page is left.
  for (const event of ['blur', 'pagehide']) {
    await page.getByTestId('exp-speed').focus();
    await page.keyboard.press('ArrowRight');
    const speed = await page.getByTestId('exp-speed').inputValue();
    const after = await page.evaluate((ev) => {
      dispatchEvent(new Event(ev));
      return new URLSearchParams(location.search).get('speed');
    }, event);
    expect(after, `${event}: the address holds the new speed at once`).toBe(speed);
    await waitReady(page, watch, 'ramp');
  }
  watch.expectClean();
});

test('each figure downloads as a PNG', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?input=saw');
  await waitReady(page, watch, 'saw');
  for (const id of ['yaw-rate', 'path']) {
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByTestId('png-' + id).click()]);
    expect(download.suggestedFilename()).toBe(`fourws-saw-20mps-${id}.png`);
    const bytes = readFileSync(await download.path());
    expect([...bytes.subarray(0, 8)], 'a PNG file').toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    const width = bytes.readUInt32BE(16), height = bytes.readUInt32BE(20);
    const box = await page.getByTestId('plot-' + id).boundingBox();
    expect(width, 'the PNG holds the whole plot').toBeGreaterThan(box.width);
    expect(height, 'the PNG holds the plot, title and legend').toBeGreaterThan(box.height);
  }
  watch.expectClean();
});

test('the experiments page works under a sub-path with the strict CSP, linked from the live page', async ({ page }) => {
  const server = await startServer({ base: '/course/4ws/', csp: true });
  try {
    const watch = await watchPage(page, server.url);
    await page.goto(server.url);
    // Leave the live page only once it runs and its top view's worker has drawn: navigating away
    // mid-load aborts the requests still in flight (the wasm, the worker's modules).
    await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
    await page.evaluate(() => window.fourws.ready);
    await page.getByTestId('nav-experiments').click();
    await expect(page).toHaveURL(/\/course\/4ws\/experiments\.html/);
    await waitReady(page, watch, 'ramp');
    const head = await page.request.get(server.url + 'experiments.html');
    expect(head.headers()['content-security-policy']).toContain("script-src 'self' 'wasm-unsafe-eval'");
    await page.getByTestId('exp-input').selectOption('halfsaw');
    await waitReady(page, watch, 'halfsaw');
    expect(await page.evaluate(() => window.fourwsExperiments.mode), 'the worker runs under the strict CSP').toBe('worker');
    const catalog = await catalogOf(page);
    await expectFigures(page, catalog, 'halfsaw', 3);
    await page.getByTestId('nav-live').click();
    await expect(page).toHaveURL(/\/course\/4ws\/index\.html$/);
    watch.expectClean('the experiments page under /course/4ws/ with the strict CSP');
  } finally {
    await server.close();
  }
});

test('a ratio is compared as it is kept, so none comes in twice, and the address keeps its commas', async ({ page, baseURL }) => {
  // Regression: the set was checked with the typed value but kept it rounded to three decimals,
  // so 0.9999 next to 1 gave two "Kl = +1" cars (and 0.0004 a second 2WS); the address read
  // kl=1%2C-1.
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?kl=1,0.9999999,1e-9,-0.5');
  await waitReady(page, watch, 'ramp');
  expect((await page.evaluate(() => window.fourwsExperiments.job)).kls).toEqual([-0.3, 0, 0.3, 1, -0.5]);
  await expect(page.getByTestId('exp-url-messages')).toBeHidden();
  const custom = page.getByTestId('exp-kl-custom');
  for (const typed of ['0.9999', '-0.3004', '0.0004']) {
    await custom.fill(typed);
    await custom.press('Enter');
    await expect(page.locator('#exp-kl-msg')).toContainText('is already in the set');
  }
  await custom.fill('0.12345');
  await custom.press('Enter');
  await expect(page.locator('#exp-kl-msg')).toHaveText('Added Kl = +0.123 (to three decimals).');
  await waitReady(page, watch, 'ramp');
  await expect.poll(() => new URL(page.url()).search).toContain('kl=1,-0.5,0.123');
  watch.expectClean();
});

test('an amplitude left empty or not a number shows the amplitude in force', async ({ page, baseURL }) => {
  // Regression: "abc" left the field blank while the figures used the last amplitude.
  const watch = await watchPage(page, baseURL);
  await page.goto('./experiments.html?amp=1.5');
  await waitReady(page, watch, 'ramp');
  const amp = page.getByTestId('exp-amplitude');
  for (const typed of ['abc', '']) {
    await amp.fill('');
    if (typed) await amp.pressSequentially(typed);
    await amp.press('Enter');
    await amp.blur();
    await expect(amp, typed).toHaveValue('1.5');
  }
  expect((await page.evaluate(() => window.fourwsExperiments.job)).amplitudeDeg).toBe(1.5);
  watch.expectClean();
});

test('an upper-case label keeps the symbol Kl, and the printed positive-phase tag stays readable', async ({ page }) => {
  // Regressions: "ADD A KL" (the subscript l made a capital); on paper the positive-phase tag was
  // dark text on dark teal, about 2.5:1.
  await page.goto('./experiments.html');
  await expect(page.locator('label[for="exp-kl-custom"]')).toHaveText('Add a Kl');
  expect(await page.locator('label[for="exp-kl-custom"]').innerText()).toBe('ADD A Kl');
  await page.emulateMedia({ media: 'print' });
  const [bg, fg] = await page.locator('.tag-pos').first().evaluate((e) => [getComputedStyle(e).backgroundColor, getComputedStyle(e).color]);
  const lum = (c) => {
    const [r, g, b] = c.match(/\d+/g).slice(0, 3).map((v) => { const s = v / 255; return s <= 0.03928 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4; });
    return 0.2126 * r + 0.7152 * g + 0.0722 * b;
  };
  const [hi, lo] = [lum(bg), lum(fg)].sort((a, b) => b - a);
  expect((hi + 0.05) / (lo + 0.05), `contrast of ${fg} on ${bg}`).toBeGreaterThan(4.5);
});
