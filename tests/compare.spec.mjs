// Compare mode, exports, the shareable address and the parameter panel, against the real release
// build (dist/). Values are read from the readouts' data-value (SI units), downloads through
// Playwright's download event, the command line's output from the fourws CLI itself.
import { test, expect } from '@playwright/test';
import { execFile } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { watchPage } from './helpers/page-watch.mjs';
import { grabPng, grabTopView } from './helpers/canvas-pixels.mjs';
import { openPage as open, pauseAndSettle, setRunning, simTime, value } from './helpers/sim-page.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const LOAD_TIMEOUT = 30_000;
const DEG = Math.PI / 180;
const PNG_MAGIC = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/** Reset, run at the current time scale until `until` s of simulated time, pause. */
async function runFromReset(page, until) {
  await setRunning(page, false);
  await page.getByTestId('reset').click();
  await expect.poll(() => simTime(page)).toBeLessThan(0.05);
  await setRunning(page, true);
  await expect.poll(() => simTime(page), { timeout: 40_000, intervals: [100] }).toBeGreaterThanOrEqual(until);
  await pauseAndSettle(page);
}

async function readCars(page, n, ids = ['radius', 'yaw-rate', 'lat-accel', 'sideslip', 'rear-steer', 'speed', 'roll']) {
  const out = [];
  for (let v = 0; v < n; v++) {
    const car = {};
    for (const id of ids) car[id] = await value(page, `${id}-${v}`);
    out.push(car);
  }
  return out;
}

/** Pixels of the top view within `tol` of an RGB colour. */
async function colourPixels(page, rgb, tol = 30) {
  await grabTopView(page);
  return page.evaluate(([r0, g0, b0, t]) => {
    const { data } = window.topViewPixels;
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - r0) < t && Math.abs(data[i + 1] - g0) < t && Math.abs(data[i + 2] - b0) < t) n++;
    }
    return n;
  }, [...rgb, tol]);
}

async function downloadOf(page, testid) {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByTestId(testid).click()]);
  const path = await dl.path();
  return { name: dl.suggestedFilename(), bytes: readFileSync(path) };
}

function run(cmd, argv) {
  return new Promise((resolve, reject) => {
    execFile(cmd, argv, { cwd: root, encoding: 'buffer', maxBuffer: 256 << 20 }, (err, stdout, stderr) => {
      if (err) reject(Object.assign(err, { stderr: String(stderr) }));
      else resolve(stdout);
    });
  });
}

// The fourws CLI, built once per run of this file from the current sources
// (`cargo build --release -p fourws-cli`; without cargo, an existing target/release/fourws).
let cliBuild = null;
function cliBinary() {
  if (!cliBuild) {
    const bin = join(root, 'target', 'release', 'fourws');
    cliBuild = run(process.env.CARGO || 'cargo', ['build', '--release', '-q', '-p', 'fourws-cli'])
      .then(() => bin)
      .catch((e) => {
        if (e.code === 'ENOENT' && existsSync(bin)) return bin;
        throw new Error(`building the fourws CLI failed: ${e.message}\n${e.stderr || ''}`);
      });
  }
  return cliBuild;
}

/** The fourws CLI's stdout for `args`. */
async function cli(args) {
  return run(await cliBinary(), args);
}

test.describe('compare 2WS and 4WS', () => {
  test('three cars at 2° and 20 m/s: radius R(−0.3) < R(0) < R(+0.3); each car can be hidden and shown', async ({ page, baseURL }, testInfo) => {
    const watch = await watchPage(page, baseURL);
    await open(page);
    await setRunning(page, false);
    const compare = page.getByTestId('compare');
    await expect(compare).toHaveAttribute('aria-pressed', 'false');
    await compare.click();
    await expect(compare).toHaveAttribute('aria-pressed', 'true');
    // The default set, each with its own input.
    await expect(page.getByTestId('kl-0')).toHaveValue('-0.3');
    await expect(page.getByTestId('kl-1')).toHaveValue('0');
    await expect(page.getByTestId('kl-2')).toHaveValue('0.3');
    await expect(page.getByTestId('kl-3')).toBeHidden();
    await page.getByTestId('steer').fill('2');
    await page.getByTestId('speed-target').fill('20');
    await page.getByTestId('time-scale').selectOption('2');
    await runFromReset(page, 6);

    const cars = await readCars(page, 3);
    const R = cars.map((c) => c.radius);
    expect(R[0], 'all turn right').toBeGreaterThan(0);
    expect(R[0], `R(−0.3) ${R[0]} < R(0) ${R[1]}`).toBeLessThan(R[1]);
    expect(R[1], `R(0) ${R[1]} < R(+0.3) ${R[2]}`).toBeLessThan(R[2]);
    const r = cars.map((c) => c['yaw-rate']);
    expect(r[0]).toBeGreaterThan(r[1]);
    expect(r[1]).toBeGreaterThan(r[2]);
    expect(r[2]).toBeGreaterThan(0);
    // Steady turn: R = V / r for each car, and the rear wheels at Kl·δf.
    [-0.3, 0, 0.3].forEach((kl, v) => {
      expect(cars[v]['rear-steer']).toBeCloseTo(kl * 2 * DEG, 6);
      expect(Math.abs(cars[v].radius - cars[v].speed / cars[v]['yaw-rate']) / cars[v].radius).toBeLessThan(0.01);
      expect(cars[v].speed).toBeGreaterThan(19);
    });
    for (const v of [0, 1, 2]) await expect(page.getByTestId(`yaw-rate-${v}`)).not.toHaveText('—');
    await page.screenshot({ path: testInfo.outputPath('compare-mode.png') });

    // Hide car 1 (Kl −0.3, #ff4f8b): its body and path leave the view, its traces the plots.
    const pink = [0xff, 0x4f, 0x8b];
    expect(await colourPixels(page, pink), 'car 1 drawn').toBeGreaterThan(150);
    await page.getByTestId('vis-0').uncheck();
    await expect.poll(() => colourPixels(page, pink)).toBeLessThan(5);
    await expect(page.getByTestId('plot-yaw-rate')).toHaveAttribute('data-shown', '0,1,1,0');
    await expect(page.getByTestId('plot-lat-accel')).toHaveAttribute('data-shown', '0,1,1,0');
    await expect(page.getByTestId('radius-0')).toHaveClass(/is-hidden/);
    await expect.poll(() => page.url()).toContain('vis=0,1,1');
    await page.getByTestId('vis-0').check();
    await expect.poll(() => colourPixels(page, pink)).toBeGreaterThan(150);
    await expect(page.getByTestId('plot-yaw-rate')).toHaveAttribute('data-shown', '1,1,1,0');
    await expect.poll(() => page.url()).not.toContain('vis=');

    // A bad Kl is refused with a message next to it; the car keeps its ratio.
    await page.getByTestId('kl-0').fill('5');
    await expect(page.getByTestId('kl-msg-0')).toContainText('outside');
    await expect(page.getByTestId('kl-0')).toHaveAttribute('aria-invalid', 'true');
    expect(await page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.kl, 0))).toBe(-0.3);
    await expect(page.getByTestId('kl-msg-0')).toContainText('car 1 keeps Kl = -0.3');
    // Typed key by key, "1e999" passes through "1", which the car takes: the message says so
    // (it used to say only "Kl must be a number").
    await page.getByTestId('kl-0').fill('');
    await page.getByTestId('kl-0').pressSequentially('1e999');
    await expect(page.getByTestId('kl-msg-0')).toContainText('car 1 keeps Kl = 1');
    expect(await page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.kl, 0))).toBe(1);
    await page.getByTestId('kl-0').fill('-0.5');
    await expect(page.getByTestId('kl-msg-0')).toHaveText('');
    await expect.poll(() => page.evaluate(() => window.fourws.bridge.latest(window.fourws.bridge.ch.kl, 0))).toBe(-0.5);

    // A 4th car, then back to one car with the Kl slider.
    await page.getByTestId('vehicle-add').click();
    await expect(page.getByTestId('kl-3')).toBeVisible();
    const kl3 = Number(await page.getByTestId('kl-3').inputValue());
    expect(kl3).toBeGreaterThan(0.1); // the zero-sideslip ratio at 20 m/s, ≈ +0.19
    expect(kl3).toBeLessThan(0.3);
    await expect(page.getByTestId('radius-3')).toBeVisible();
    await page.getByTestId('vehicle-remove').click();
    await expect(page.getByTestId('kl-3')).toBeHidden();
    await compare.click();
    await expect(compare).toHaveAttribute('aria-pressed', 'false');
    await expect(page.getByTestId('radius')).toBeVisible();
    await expect(page.getByTestId('radius-0')).toBeHidden();
    expect(await page.evaluate(() => window.fourws.bridge.nveh)).toBe(1);
    watch.expectClean('compare mode');
  });

  test('the address holds the settings; opening it restores them and the same turn', async ({ page, context }) => {
    await open(page);
    await setRunning(page, false);
    await page.getByTestId('steer').fill('2');
    await page.getByTestId('speed-target').fill('25');
    await page.getByTestId('time-scale').selectOption('2');
    await page.getByTestId('compare').click();
    await page.getByTestId('kl-2').fill('0.4');
    await page.getByTestId('vis-1').uncheck();
    await page.getByTestId('params-open').click();
    await page.getByTestId('param-mass_sprung_kg').fill('1300');
    await page.getByTestId('param-mass_sprung_kg').press('Enter');
    await page.getByTestId('params-close').click();
    await expect.poll(() => page.url()).toContain('p.mass_sprung_kg=1300');
    const url = page.url();
    const q = new URL(url).searchParams;
    expect(Object.fromEntries(q)).toEqual({
      steer: '2', speed: '25', timescale: '2', compare: '1', kls: '-0.3,0,0.4', vis: '1,0,1', 'p.mass_sprung_kg': '1300',
    });
    await runFromReset(page, 8);
    const first = await readCars(page, 3);

    const page2 = await context.newPage();
    await page2.goto(url);
    await expect(page2.getByTestId('play')).toBeEnabled({ timeout: LOAD_TIMEOUT });
    await expect(page2.getByTestId('url-messages')).toBeHidden();
    await expect(page2.getByTestId('compare')).toHaveAttribute('aria-pressed', 'true');
    await expect(page2.getByTestId('steer')).toHaveValue('2');
    await expect(page2.getByTestId('speed-target')).toHaveValue('25');
    await expect(page2.getByTestId('time-scale')).toHaveValue('2');
    await expect(page2.getByTestId('kl-0')).toHaveValue('-0.3');
    await expect(page2.getByTestId('kl-1')).toHaveValue('0');
    await expect(page2.getByTestId('kl-2')).toHaveValue('0.4');
    await expect(page2.getByTestId('vis-0')).toBeChecked();
    await expect(page2.getByTestId('vis-1')).not.toBeChecked();
    await expect(page2.getByTestId('param-mass_sprung_kg')).toHaveValue('1300');
    expect(await page2.evaluate(() => window.fourws.bridge.params.mass_sprung_kg)).toBe(1300);
    await runFromReset(page2, 8);
    const second = await readCars(page2, 3);
    // The same run, stopped at a slightly different moment of the settled turn (frames differ).
    for (let v = 0; v < 3; v++) {
      expect(second[v]['rear-steer']).toBe(first[v]['rear-steer']);
      expect(Math.abs(second[v].radius - first[v].radius) / first[v].radius, `car ${v + 1} radius`).toBeLessThan(0.015);
      expect(Math.abs(second[v]['yaw-rate'] - first[v]['yaw-rate']) / first[v]['yaw-rate'], `car ${v + 1} yaw rate`).toBeLessThan(0.015);
    }
    expect(second[0].radius).toBeLessThan(second[1].radius);
    expect(second[1].radius).toBeLessThan(second[2].radius);
    expect(new URL(page2.url()).search).toBe(new URL(url).search);
    await page2.close();
  });

  test('a bad address: each bad value is named, ignored, and the page runs with the defaults', async ({ page, baseURL }) => {
    const watch = await watchPage(page, baseURL);
    const evil = '<img src=x onerror="window.__owned=1">';
    await open(page, '?kl=abc&speed=999&p.h_m=-3&p.unknown=1&preset=' + encodeURIComponent(evil));
    const box = page.getByTestId('url-messages');
    await expect(box).toBeVisible();
    await expect(box).toContainText('kl=abc');
    await expect(box).toContainText('speed=999');
    await expect(box).toContainText('[0, 40]');
    await expect(box).toContainText('h_m');
    await expect(box).toContainText('unknown');
    await expect(box).toContainText(evil); // shown as text…
    expect(await box.locator('img').count()).toBe(0); // …never as HTML
    expect(await page.evaluate(() => window.__owned)).toBeUndefined();
    // The defaults, running.
    await expect(page.getByTestId('kl')).toHaveValue('0');
    await expect(page.getByTestId('speed-target')).toHaveValue('20');
    await expect(page.getByTestId('preset')).toHaveValue('manual');
    expect(await page.evaluate(() => window.fourws.bridge.params.h_m)).toBe(0.2);
    const t0 = await simTime(page);
    await expect.poll(() => simTime(page)).toBeGreaterThan(t0 + 0.2);
    expect(Number.isFinite(await value(page, 'yaw-rate'))).toBe(true);
    // The address now holds what is in force (nothing but defaults).
    await expect.poll(() => new URL(page.url()).search).toBe('');
    await page.getByTestId('url-messages-close').click();
    await expect(box).toBeHidden();
    watch.expectClean('the page opened with a bad address');
  });

  test('address numbers are plain decimals: hex refused with the range, the page\'s own minus taken', async ({ page }) => {
    // Regressions: Number() took steer=0x5 as 5° and p.mass_sprung_kg=0x514 as 1300 kg without a
    // word; "−5", as the page prints it, was "not a number"; the message gave no range; an empty
    // setting ("&&=&==") read "URL:  is given 2 times; using the first ()".
    await open(page, '?steer=0x5&kls=0b1,0,0.3&speed=%E2%88%925&p.mass_sprung_kg=0x514&timescale=0x2&kl=%E2%88%920.5&&=&==');
    const box = page.getByTestId('url-messages');
    await expect(box).toContainText('steer=0x5 is not a number in [−10, 10] °; using 0');
    await expect(box).toContainText('kls entry 1 = 0b1 is not a number in [−1, 1]');
    await expect(box).toContainText('parameter mass_sprung_kg must be a number in [50, 20000] kg');
    await expect(box).toContainText('timescale=0x2 is not one of');
    await expect(box).toContainText('speed=−5 is outside [0, 40]');
    await expect(box).toContainText('an empty setting ("&&" or "=…" without a name) is in the address; ignored');
    await expect(box).not.toContainText('is given');
    await expect(page.getByTestId('steer')).toHaveValue('0');
    await expect(page.getByTestId('kl')).toHaveValue('-0.5');
    expect(await page.evaluate(() => window.fourws.bridge.params.mass_sprung_kg)).not.toBe(1300);
    // A value outside its range is quoted as typed (1e-300 read "= 0", inside [0, …]).
    await open(page, '?p.u_floor_m_s=1e-300');
    await expect(box).toContainText('parameter u_floor_m_s = 1e-300 is outside its allowed range');
  });

  test('a steer the address cannot use says why: a preset steers, or the range needs wide=1', async ({ page }) => {
    // Regressions: preset=saw&steer=3 dropped the steer without a word; steer=20 was "outside
    // [−10, 10]" with no word of wide=1, which reaches it.
    await open(page, '?preset=saw&steer=3');
    await expect(page.getByTestId('url-messages')).toContainText('steer=3 is not used with preset=saw (the preset steers, to amp); ignored');
    await open(page, '?steer=20&speed=50');
    const box = page.getByTestId('url-messages');
    await expect(box).toContainText('steer=20 is outside [−10, 10] ° (add wide=1 for [−68.75, 68.75] °); using 0');
    await expect(box).toContainText('speed=50 is outside [0, 40] m/s (add wide=1 for [0, 60] m/s)');
    await open(page, '?steer=20&wide=1');
    await expect(page.getByTestId('url-messages')).toBeHidden();
    await expect(page.getByTestId('steer')).toHaveValue('20');
  });

  test('a key given twice: the first counts, for every key alike, and the notice says so', async ({ page }) => {
    // Regression: for steer the first value counted and for p.* the last, both silently, and
    // p.mass_sprung_kg=1300&p.mass_sprung_kg=abc said "using the paper's 1160" while 1300 was used.
    await open(page, '?steer=2&steer=abc&p.mass_sprung_kg=1300&p.mass_sprung_kg=abc&p.h_m=0.25&p.h_m=0.3');
    const box = page.getByTestId('url-messages');
    await expect(box).toBeVisible();
    await expect(box).toContainText('steer is given 2 times; using the first (2)');
    await expect(box).toContainText('p.mass_sprung_kg is given 2 times; using the first (1300)');
    await expect(box).toContainText('p.h_m is given 2 times; using the first (0.25)');
    await expect(box).not.toContainText('paper\'s 1160');
    await expect(page.getByTestId('steer')).toHaveValue('2');
    expect(await page.evaluate(() => [window.fourws.bridge.params.mass_sprung_kg, window.fourws.bridge.params.h_m])).toEqual([1300, 0.25]);
  });

  test('the scenario CSV equals `fourws simulate` byte for byte', async ({ page }) => {
    test.setTimeout(600_000); // the CLI may need building
    const args = ['simulate', '--input', 'saw', '--kl', '0.3', '--speed', '20', '--duration', '2', '--dt', '0.001', '--amplitude-deg', '2', '--every', '10'];
    const expected = cli(args);
    await open(page);
    await setRunning(page, false);
    await page.getByTestId('kl').fill('0.3');
    await page.getByTestId('speed-target').fill('20');
    await page.getByTestId('preset-amplitude').fill('2');
    await page.getByTestId('preset').selectOption('saw');
    await page.getByTestId('export-menu').click();
    await page.getByTestId('scenario-duration').fill('2');
    await page.getByTestId('scenario-every').fill('10');
    await expect(page.getByTestId('scenario-cli')).toHaveText('fourws ' + args.join(' '));
    const { name, bytes } = await downloadOf(page, 'export-scenario-csv');
    expect(name).toMatch(/\.csv$/);
    const want = await expected;
    expect(want.length).toBeGreaterThan(1000);
    expect(bytes.length).toBe(want.length);
    expect(Buffer.compare(bytes, want), 'the page\'s scenario CSV differs from the CLI\'s').toBe(0);
  });

  test('a long scenario CSV is made off the page\'s thread: the page keeps drawing, and says it is at work', async ({ page }) => {
    // Regression: 600 s sampled every 10 steps froze the page for about 3 s (every step: 26 s),
    // with no word; the scenario was run on the page's own thread.
    test.setTimeout(120_000);
    await open(page, '?preset=sine&amp=10&speed=40');
    await page.getByTestId('export-menu').click();
    await page.getByTestId('scenario-duration').fill('600');
    await page.getByTestId('scenario-every').fill('10');
    // The longest gap between animation frames while the file is made.
    await page.evaluate(() => {
      const w = window;
      w.__gap = 0;
      let last = performance.now();
      const loop = (t) => { w.__gap = Math.max(w.__gap, t - last); last = t; w.__raf = requestAnimationFrame(loop); };
      w.__raf = requestAnimationFrame(loop);
    });
    const downloaded = page.waitForEvent('download', { timeout: 90_000 });
    await page.getByTestId('export-scenario-csv').click();
    await expect(page.getByTestId('scenario-msg')).toHaveText('Running the scenario: 60,001 rows…');
    // Work under way, in the muted text colour, not in the error colour of a refused setting.
    const colours = await page.evaluate(() => [getComputedStyle(document.querySelector('#scenario-msg')).color,
      getComputedStyle(document.querySelector('#scenario-duration').closest('.menu-section').querySelector('.muted')).color]);
    expect(colours[0]).toBe(colours[1]);
    await expect(page.getByTestId('export-scenario-csv')).toBeDisabled();
    const dl = await downloaded;
    const gap = await page.evaluate(() => { cancelAnimationFrame(window.__raf); return window.__gap; });
    expect(gap, 'the longest frame gap while the CSV was made, ms').toBeLessThan(1000);
    const lines = readFileSync(await dl.path(), 'utf8').trimEnd().split('\n');
    expect(lines.length, 'a header and 60 001 rows').toBe(60_002);
    expect(Number(lines.at(-1).split(',')[0])).toBeCloseTo(600, 9);
    await expect(page.getByTestId('scenario-msg')).toHaveText('');
    await expect(page.getByTestId('scenario-progress')).toHaveText('');
    await expect(page.getByTestId('export-scenario-csv')).toBeEnabled();
  });

  test('without workers both CSVs are made on the page', async ({ page }) => {
    await page.addInitScript(() => { window.Worker = undefined; });
    await open(page, '?preset=saw');
    await page.getByTestId('export-menu').click();
    await page.getByTestId('scenario-duration').fill('2');
    const scenario = await downloadOf(page, 'export-scenario-csv');
    expect(scenario.bytes.toString('utf8').trimEnd().split('\n').length, 'a header and 201 rows').toBe(202);
    const run = await downloadOf(page, 'export-csv');
    expect(run.bytes.toString('utf8').split('\n')[0]).toMatch(/^vehicle,t_s,/);
  });

  test('a scenario that ends before its manoeuvre starts is refused, as the CLI refuses it', async ({ page }) => {
    // Regression: 0.3 s of the ramp (t0 = 0.5 s) downloaded 301 rows of straight running, under a
    // command line that `fourws simulate` refuses.
    await open(page, '?preset=ramp');
    await page.getByTestId('export-menu').click();
    await page.getByTestId('scenario-duration').fill('0.3');
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.getByTestId('export-scenario-csv').click();
    await expect(page.getByTestId('scenario-msg')).toContainText(
      'The model refused the scenario: duration = 0.3 s ends before the ramp input starts at t0 = 0.5 s', { timeout: 30_000 });
    await expect(page.getByTestId('export-scenario-csv')).toBeEnabled();
    // Past t0 the same export runs.
    await page.getByTestId('scenario-duration').fill('0.6');
    const { bytes } = await downloadOf(page, 'export-scenario-csv');
    expect(bytes.toString('utf8').trimEnd().split('\n').length, 'a header and 61 rows (every 10th step)').toBe(62);
    expect(downloads).toBe(1);
  });

  test('a scenario the model stops is reported from the worker, not downloaded', async ({ page }) => {
    // The live car spins at once here and pauses itself: no openPage (it waits to see it play).
    await page.goto('./?steer=68.75&speed=60&wide=1&kl=1');
    await expect(page.getByTestId('play')).toBeEnabled({ timeout: 30_000 });
    await page.evaluate(() => window.fourws.ready);
    await page.getByTestId('export-menu').click();
    await page.getByTestId('scenario-duration').fill('200');
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.getByTestId('export-scenario-csv').click();
    await expect(page.getByTestId('scenario-msg')).toContainText('The model refused the scenario: ', { timeout: 60_000 });
    await expect(page.getByTestId('scenario-msg'), 'a refusal in the error colour').not.toHaveClass(/is-busy/);
    await expect(page.getByTestId('scenario-msg')).toContainText('non-finite');
    await expect(page.getByTestId('export-scenario-csv')).toBeEnabled();
    expect(downloads).toBe(0);
  });

  test('the run CSV: one header with units, a row per car and sample', async ({ page }) => {
    await open(page);
    await setRunning(page, false);
    await page.getByTestId('compare').click();
    await page.getByTestId('steer').fill('1');
    await page.getByTestId('time-scale').selectOption('2');
    await runFromReset(page, 1);
    await page.getByTestId('export-menu').click();
    const { name, bytes } = await downloadOf(page, 'export-csv');
    expect(name).toMatch(/^fourws-run-.*\.csv$/);
    const lines = bytes.toString('utf8').trimEnd().split('\n');
    const header = lines[0].split(',');
    expect(header.slice(0, 11)).toEqual(['vehicle', 't_s', 'x_m', 'y_m', 'psi_rad', 'u_m_s', 'v_m_s', 'r_rad_s', 'phi_rad', 'theta_rad', 'ay_m_s2']);
    expect(header).toContain('radius_m');
    expect(header).toContain('kl');
    expect(header.length).toBe(42);
    const rows = lines.slice(1).map((l) => l.split(','));
    expect(rows.every((r) => r.length === 42)).toBe(true);
    const per = [1, 2, 3].map((v) => rows.filter((r) => r[0] === String(v)));
    expect(per[0].length).toBeGreaterThan(90); // ≥ 1 s at 100 Hz
    expect(per[1].length).toBe(per[0].length);
    expect(per[2].length).toBe(per[0].length);
    const klCol = header.indexOf('kl');
    expect(per.map((r) => Number(r[5][klCol]))).toEqual([-0.3, 0, 0.3]);
    const t = per[0].map((r) => Number(r[1]));
    expect(t[0]).toBe(0);
    expect(t.every((x, i) => i === 0 || x > t[i - 1])).toBe(true);
  });

  test('PNG exports of the top view and of each plot are PNG files; the view keeps its ground colour', async ({ page }) => {
    await open(page);
    await page.getByTestId('compare').click();
    await page.waitForTimeout(500);
    // One opening of the menu for the three: a download no longer closes it (its link's own
    // synthetic click, outside the menu, did, so each image took an opening of its own).
    await page.getByTestId('export-menu').click();
    for (const id of ['export-png-view', 'export-png-yaw', 'export-png-ay']) {
      await expect(page.locator('#export-menu'), `the menu is still open for ${id}`).toHaveAttribute('open', '');
      const { name, bytes } = await downloadOf(page, id);
      expect(name).toMatch(/\.png$/);
      expect([...bytes.subarray(0, 8)], `${id} starts with the PNG signature`).toEqual(PNG_MAGIC);
      expect(bytes.length).toBeGreaterThan(2000);
      if (id === 'export-png-view') {
        // The view itself, ground and all: most of the image below the header is the ground
        // colour, opaque (not black, not transparent).
        const { height: viewH } = await grabTopView(page);
        await grabPng(page, bytes);
        const share = await page.evaluate((viewH) => {
          const { width, height, data } = window.pngPixels;
          const ground = getComputedStyle(document.documentElement).getPropertyValue('--ground').trim();
          const [r0, g0, b0] = [1, 3, 5].map((i) => parseInt(ground.slice(i, i + 2), 16));
          const top = height - viewH; // the header's height
          let n = 0;
          for (let i = top * width * 4; i < data.length; i += 4) {
            if (data[i] === r0 && data[i + 1] === g0 && data[i + 2] === b0 && data[i + 3] === 255) n++;
          }
          return n / (width * (height - top));
        }, viewH);
        expect(share, 'share of the exported view that is the ground colour').toBeGreaterThan(0.5);
      }
    }
    // A click outside it still closes it.
    await page.locator('.footer').click();
    await expect(page.locator('#export-menu')).not.toHaveAttribute('open', '');
  });

  test('the top view\'s PNG carries the legend the page shows over the view, with one car as with several', async ({ page }) => {
    // Regression: with one car the image had no legend at all (only the cars' colours were drawn,
    // in compare mode), so its path, wheels, velocity and turn centre were unexplained.
    // (In compare mode each car's path has its car's colour: no "path driven" entry.)
    for (const [query, colours] of [['?steer=2&kl=-0.3', ['--trail', '--accent', '--vel', '--centre']],
      ['?steer=2&compare=1&kls=-0.3,0,0.3', ['--accent', '--vel', '--centre', '--veh-0', '--veh-1', '--veh-2']]]) {
      await open(page, query);
      await page.waitForTimeout(500);
      await page.getByTestId('export-menu').click();
      const { bytes } = await downloadOf(page, 'export-png-view');
      const { height: viewH } = await grabTopView(page);
      await grabPng(page, bytes);
      // The header above the view: its pixels of each legend colour (a swatch is 14 × 6 px or more).
      const found = await page.evaluate(([viewH, colours]) => {
        const { width, height, data } = window.pngPixels;
        const root = getComputedStyle(document.documentElement);
        const out = {};
        for (const name of colours) {
          const hex = root.getPropertyValue(name).trim();
          const [r0, g0, b0] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
          let n = 0;
          for (let i = 0; i < (height - viewH) * width * 4; i += 4) {
            if (Math.abs(data[i] - r0) < 3 && Math.abs(data[i + 1] - g0) < 3 && Math.abs(data[i + 2] - b0) < 3) n++;
          }
          out[name] = n;
        }
        return out;
      }, [viewH, colours]);
      for (const [name, n] of Object.entries(found)) expect(n, `${name} swatch in the header of ${query}`).toBeGreaterThanOrEqual(30);
    }
  });

  test('the parameter panel: bad values are refused and named, the paper\'s values come back', async ({ page }, testInfo) => {
    await open(page);
    await page.getByTestId('params-open').click();
    const panel = page.getByTestId('params-panel');
    await expect(panel).toBeVisible();
    await expect(page.getByTestId('params-open')).toHaveAttribute('aria-expanded', 'true');
    // Every parameter and option has a field.
    const schema = await page.evaluate(() => [...window.fourws.api.paramSchema(), ...window.fourws.api.optionSchema()].map((s) => s.name));
    expect(schema.length).toBeGreaterThan(40);
    for (const name of schema) {
      // Each field, number or option, is described by its own message line; the drawer's status
      // announces a problem, once (regression: the line was a live region too, and each bad value
      // was read out twice).
      await expect(page.getByTestId(`param-${name}`)).toHaveCount(1);
      await expect(page.getByTestId(`param-${name}`)).toHaveAttribute('aria-describedby', `param-msg-${name} param-meta-${name}`);
      expect(await page.getByTestId(`param-msg-${name}`).evaluate((e) => e.closest('[aria-live], [role="status"], [role="alert"]')), `${name}: its line is not live`).toBeNull();
    }
    await expect(panel).toContainText('kg·m²');
    await expect(panel).toContainText('N/rad');

    const params = () => page.evaluate(() => ({ ...window.fourws.bridge.params }));
    const before = await params();
    const mass = page.getByTestId('param-mass_sprung_kg');
    await mass.fill('-5');
    await mass.press('Enter');
    const msg = page.getByTestId('param-msg-mass_sprung_kg');
    await expect(msg).toContainText('mass_sprung_kg');
    await expect(msg).toContainText('[50, 20000]');
    await expect(page.getByTestId('params-status')).toContainText('Not applied');
    await expect(page.getByTestId('params-status'), 'the announcement names the field and its range').toContainText('mass_sprung_kg = -5 is outside its allowed range [50, 20000]');
    await expect(page.getByTestId('params-status')).toHaveAttribute('role', 'status');
    await expect(mass).toHaveValue('-5'); // what the user typed stays
    expect(await params()).toEqual(before); // the simulation keeps the last valid set
    expect(page.url()).not.toContain('mass_sprung_kg');
    await page.screenshot({ path: testInfo.outputPath('params-panel.png') });
    // Text that is not a number: named with the range and unit too (it said only "must be a number").
    await mass.fill('');
    await mass.pressSequentially('1e');
    await mass.press('Enter');
    await expect(msg).toContainText('parameter mass_sprung_kg must be a number in [50, 20000] kg');
    // Two bad fields: the status names the first and the other (it named only the first).
    await page.getByTestId('param-iz_kgm2').fill('-1');
    await page.getByTestId('param-iz_kgm2').press('Enter');
    await expect(page.getByTestId('params-status')).toContainText('mass_sprung_kg must be a number in [50, 20000] kg (and 1 more marked: iz_kgm2). The simulation keeps');
    await expect(page.getByTestId('param-msg-iz_kgm2')).toContainText('iz_kgm2 = -1 is outside its allowed range');
    await page.getByTestId('param-iz_kgm2').fill(String(before.iz_kgm2));

    // A cross-field rule: the message sits by the field it names.
    await mass.fill('1160');
    await page.getByTestId('param-h_m').fill('0.9');
    await page.getByTestId('param-h_m').press('Enter');
    await expect(page.getByTestId('param-msg-h_m')).toContainText('hsg_m');
    expect((await params()).h_m).toBe(0.2);
    await page.getByTestId('param-h_m').fill('0.25');
    await page.getByTestId('param-h_m').press('Enter');
    await expect.poll(async () => (await params()).h_m).toBe(0.25);
    await expect.poll(() => page.url()).toContain('p.h_m=0.25');

    await page.getByTestId('params-damped').click();
    await expect.poll(async () => (await params()).c_roll_nms_per_rad).toBeGreaterThan(1000);
    await page.getByTestId('params-reset').click();
    const paper = await page.evaluate(() => window.fourws.api.presetParams('paper'));
    await expect.poll(params).toEqual(paper);
    await expect(page.getByTestId('param-h_m')).toHaveValue('0.2');
    await expect.poll(() => new URL(page.url()).search).toBe('');

    // Loading a JSON file: a bad one is refused naming its field; a good one applies.
    await page.getByTestId('params-load').setInputFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"mass_sprung_kg": -5}') });
    await expect(page.getByTestId('params-status')).toContainText('mass_sprung_kg');
    await expect(page.getByTestId('params-status')).toContainText('Nothing was loaded');
    expect(await params()).toEqual(paper);
    await page.getByTestId('params-load').setInputFiles({ name: 'typo.json', mimeType: 'application/json', buffer: Buffer.from('{"mass_sprung_kgg": 1300}') });
    await expect(page.getByTestId('params-status')).toContainText('mass_sprung_kgg');
    await page.getByTestId('params-load').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"mass_sprung_kg": ') });
    await expect(page.getByTestId('params-status')).toContainText('not valid JSON');
    await page.getByTestId('params-load').setInputFiles({ name: 'heavy.json', mimeType: 'application/json', buffer: Buffer.from('{"mass_sprung_kg": 1400}') });
    await expect.poll(async () => (await params()).mass_sprung_kg).toBe(1400);
    await expect(mass).toHaveValue('1400');

    // Saving: the format `fourws params` prints (compared with the CLI in the next test's spirit: parse it back).
    const { name, bytes } = await downloadOf(page, 'params-save');
    expect(name).toBe('fourws-params.json');
    const saved = JSON.parse(bytes.toString('utf8'));
    expect(saved).toEqual({ ...paper, mass_sprung_kg: 1400 });
    await page.getByTestId('params-close').click();
    await expect(panel).toBeHidden();
  });

  test('saved parameters are byte-identical to `fourws params`', async ({ page }) => {
    test.setTimeout(600_000);
    const expected = cli(['params']);
    await open(page);
    await page.getByTestId('params-open').click();
    const { bytes } = await downloadOf(page, 'params-save');
    const want = await expected;
    expect(bytes.toString('utf8')).toBe(want.toString('utf8'));
  });
});
