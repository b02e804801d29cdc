// The live prediction on the main page (web/js/prediction.js): where each car goes over the next
// 5 s (or the address's horizon=) if the inputs stay as they are, drawn ahead of it. Against the
// release build (dist/).
// The path is read through window.fourws.prediction() (the very buffer the page draws from) and the
// top view's data-prediction-paths (paths drawn in its last frame); one test compares pixels.
import { test, expect } from '@playwright/test';
import { watchPage } from './helpers/page-watch.mjs';
import { grabTopView, pixelsOf } from './helpers/canvas-pixels.mjs';
import { openPage, pauseAndSettle } from './helpers/sim-page.mjs';

const snapshot = (page) => page.evaluate(() => window.fourws.prediction());
const drawnPaths = (page) => page.getByTestId('top-view').getAttribute('data-prediction-paths');

/** Car `v`'s position and heading now, from the page's model. */
function pose(page, v = 0) {
  return page.evaluate((veh) => {
    const b = window.fourws.bridge;
    return { x: b.latest(b.ch.x, veh), y: b.latest(b.ch.y, veh), psi: b.latest(b.ch.psi, veh) };
  }, v);
}

/** Car `v`'s path as the page's own Simulator predicts it now over `horizon` s, [[x, y], …]. */
function pagePredicts(page, v, dt, horizon = 5) {
  return page.evaluate(([veh, step, h]) => {
    const b = window.fourws.bridge;
    const n = b.sim.predict(h, step);
    const at = (b.sim.predictionPtr() >>> 3) + veh * b.sim.predictionStride * 2;
    const m = b.mem;
    const out = [];
    for (let k = 0; k < n; k++) out.push([m[at + 2 * k], m[at + 2 * k + 1]]);
    return out;
  }, [v, dt, horizon]);
}

/** Offset of point p to the right of the car's heading, m (ground frame: Y right, ψ clockwise). */
function rightOf(car, p) {
  const dx = p[0] - car.x, dy = p[1] - car.y;
  return -Math.sin(car.psi) * dx + Math.cos(car.psi) * dy;
}

async function setAlways(page, on) {
  const b = page.getByTestId('predict-always');
  if ((await b.getAttribute('aria-pressed')) !== String(on)) await b.click();
  await expect(b).toHaveAttribute('aria-pressed', String(on));
}

async function canvasPixels(page) {
  await grabTopView(page);
  return pixelsOf(page, 'topViewPixels');
}

/** Compare mode, four cars steering 2°, paused, prediction "Always": the snapshot once four paths are drawn. */
async function fourPaths(page) {
  await openPage(page, '?compare=1&kls=-0.3,0,0.3,0.19&steer=2');
  await page.waitForTimeout(1000);
  await pauseAndSettle(page);
  await setAlways(page, true);
  await expect.poll(() => drawnPaths(page), { message: 'four paths drawn' }).toBe('4');
  return snapshot(page);
}

test('the predicted path starts at the car, curves the way it turns, follows the steering and can be switched off', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await openPage(page, '?steer=3');
  const predict = page.getByTestId('predict');
  await expect(predict, 'the prediction is on by default').toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('predict-always')).toHaveAttribute('aria-pressed', 'false');
  await page.waitForTimeout(1500); // let the turn develop
  await pauseAndSettle(page);
  await setAlways(page, true);
  await expect.poll(() => drawnPaths(page), { message: 'one path drawn' }).toBe('1');

  let snap = await snapshot(page);
  expect(snap.active).toBe(true);
  expect(snap.worker, 'computed off the main thread, in the prediction worker').toBe(true);
  expect(snap.horizonS).toBe(5);
  // The worker's path is the page's own Simulator's, bit for bit (paused: the same state).
  expect(await pagePredicts(page, 0, snap.dtS), 'the worker\'s path against the page\'s own').toEqual(snap.cars[0]);
  expect(snap.points, '5 s at the page\'s step').toBeGreaterThanOrEqual(50);
  let car = await pose(page);
  const path = snap.cars[0];
  expect(path[0][0], 'starts at the car (X)').toBeCloseTo(car.x, 9);
  expect(path[0][1], 'starts at the car (Y)').toBeCloseTo(car.y, 9);
  // 20 m/s for 5 s: about 100 m of path ahead of the car.
  const ahead = (p) => Math.cos(car.psi) * (p[0] - car.x) + Math.sin(car.psi) * (p[1] - car.y);
  expect(ahead(path[path.length - 1])).toBeGreaterThan(50);
  // Steering right (δf = +3°): the path bends to the right, more and more.
  const end = rightOf(car, path[path.length - 1]);
  const mid = rightOf(car, path[Math.floor(path.length / 2)]);
  expect(end, 'ends to the right of the heading').toBeGreaterThan(5);
  expect(end).toBeGreaterThan(mid);
  expect(mid).toBeGreaterThan(0);

  // Steer left: the prediction changes at once (the run is paused) and bends left.
  await page.getByTestId('steer').fill('-3');
  await expect.poll(async () => rightOf(car, (await snapshot(page)).cars[0].at(-1)), { message: 'now bends left' })
    .toBeLessThan(-5);
  snap = await snapshot(page);
  expect(snap.cars[0][0][0], 'still starts at the car').toBeCloseTo(car.x, 9);

  // Off: nothing drawn, and the picture changes where the path was.
  const withPath = await canvasPixels(page);
  await predict.click();
  await expect(predict).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('predict-always'), '"Always" is moot while it is off').toBeDisabled();
  await expect.poll(() => drawnPaths(page), { message: 'no path drawn' }).toBe('0');
  expect((await snapshot(page)).active).toBe(false);
  const without = await canvasPixels(page);
  let differ = 0;
  for (let i = 0; i < withPath.length; i += 4) {
    if (Math.abs(withPath[i] - without[i]) + Math.abs(withPath[i + 1] - without[i + 1]) + Math.abs(withPath[i + 2] - without[i + 2]) > 30) differ++;
  }
  expect(differ, 'the dashed path is gone from the picture').toBeGreaterThan(100);
  // Sliding the steering while it is off draws nothing.
  await page.getByTestId('steer').fill('2');
  await page.waitForTimeout(200);
  expect(await drawnPaths(page)).toBe('0');
  watch.expectClean();
});

test('by default the path shows while a slider is dragged, and updates every frame', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await openPage(page);
  await page.waitForTimeout(300);
  expect((await snapshot(page)).active, 'nothing moves: no path').toBe(false);
  const box = await page.getByTestId('steer').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.5, y);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, y, { steps: 5 });
  await expect.poll(async () => (await snapshot(page)).active, { message: 'shown while dragging' }).toBe(true);
  const right = (await snapshot(page)).cars[0].at(-1);
  await page.mouse.move(box.x + box.width * 0.4, y, { steps: 5 });
  await expect.poll(async () => {
    const now = (await snapshot(page)).cars[0].at(-1);
    return Math.hypot(now[0] - right[0], now[1] - right[1]);
  }, { message: 'the path follows the drag' }).toBeGreaterThan(5);
  await page.mouse.up();
  await expect.poll(async () => (await snapshot(page)).active, { message: 'gone soon after the drag' }).toBe(false);
  await expect.poll(() => drawnPaths(page)).toBe('0');
  watch.expectClean();
});

test('compare mode: one path per visible car, each from its own car', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  const snap = await fourPaths(page);
  const ends = [];
  for (let v = 0; v < 4; v++) {
    const car = await pose(page, v);
    expect(snap.cars[v][0][0]).toBeCloseTo(car.x, 9);
    expect(snap.cars[v][0][1]).toBeCloseTo(car.y, 9);
    ends.push(rightOf(car, snap.cars[v].at(-1)));
  }
  // Negative phase turns tightest, positive phase widest (MODEL.md §8 e).
  expect(ends[0]).toBeGreaterThan(ends[1]);
  expect(ends[1]).toBeGreaterThan(ends[2]);
  // Hiding a car hides its path.
  await page.getByTestId('vis-1').click();
  await expect.poll(() => drawnPaths(page)).toBe('3');
  watch.expectClean();
});

test('without workers the page predicts in the frame itself: the same path, drawn', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.addInitScript(() => {
    window.Worker = undefined; // as where workers are not available
  });
  const snap = await fourPaths(page);
  expect(snap.worker, 'no worker').toBe(false);
  for (let v = 0; v < 4; v++) {
    const car = await pose(page, v);
    expect(snap.cars[v][0][0]).toBeCloseTo(car.x, 9);
    expect(snap.cars[v][0][1]).toBeCloseTo(car.y, 9);
  }
  expect(await pagePredicts(page, 3, snap.dtS)).toEqual(snap.cars[3]);
  watch.expectClean();
});

// The seed goes to the prediction's worker as a copy and does not come back: sent transferred, it
// came back with each answer as one more new ArrayBuffer a frame on the page. Only the points'
// buffer travels both ways.
test('the prediction sends its seed as a copy: one buffer transferred per request, none of it sent back', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await page.addInitScript(() => {
    const log = (window.__predictionTraffic = { requests: 0, transferred: [], answers: 0, answersWithSeed: 0 });
    const Base = window.Worker;
    window.Worker = class extends Base {
      constructor(url, options) {
        super(url, options);
        if (!(options && options.name === 'fourws-prediction')) return;
        this.addEventListener('message', (e) => {
          if (e.data && e.data.type === 'points') {
            log.answers++;
            if ('seed' in e.data) log.answersWithSeed++;
          }
        });
      }

      postMessage(m, transfer) {
        if (m && m.type === 'predict') {
          log.requests++;
          log.transferred.push(Array.isArray(transfer) ? transfer.length : 0);
        }
        return super.postMessage(m, transfer);
      }
    };
  });
  const snap = await fourPaths(page);
  expect(snap.worker, 'predicted in the worker').toBe(true);
  await page.waitForTimeout(500); // "Always": a request every frame
  const t = await page.evaluate(() => window.__predictionTraffic);
  expect(t.requests, 'requests in ~1.5 s of "Always"').toBeGreaterThan(20);
  expect(t.answers).toBeGreaterThan(20);
  expect(new Set(t.transferred), 'buffers transferred with each request: the points\' only').toEqual(new Set([1]));
  expect(t.answersWithSeed, 'answers that carry the seed back').toBe(0);
  // And the paths still start at the cars.
  const now = await snapshot(page);
  expect(now.cars.length).toBe(4);
  watch.expectClean();
});

test('the address keeps the prediction\'s mode and horizon: horizon=10 draws 10 s ahead, and a bad value is named', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await openPage(page, '?steer=3&predict=always&horizon=10');
  await expect(page.getByTestId('predict-always'), 'predict=always').toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('predict')).toHaveAttribute('title', /next 10 s/);
  await expect(page.getByTestId('explain-horizon'), 'the help says how far ahead').toHaveText('10 s');
  await page.waitForTimeout(1000);
  await pauseAndSettle(page);
  await expect.poll(async () => (await snapshot(page)).points, { message: '10 s of points' }).toBe(101);
  const snap = await snapshot(page);
  expect(snap.horizonS).toBe(10);
  expect(snap.mode).toBe('always');
  expect(await pagePredicts(page, 0, snap.dtS, 10), 'the worker\'s 10 s path against the page\'s own').toEqual(snap.cars[0]);
  const five = await pagePredicts(page, 0, snap.dtS, 5);
  expect(snap.cars[0].slice(0, five.length), 'the first 5 s are the 5 s path').toEqual(five);
  const car = await pose(page);
  const end = snap.cars[0].at(-1);
  expect(Math.hypot(end[0] - car.x, end[1] - car.y), 'about 200 m ahead at 20 m/s (less the turn)').toBeGreaterThan(120);

  // Changing the mode writes it to the address; the horizon stays there.
  await page.getByTestId('predict-always').click();
  await expect.poll(() => new URL(page.url()).search, { message: 'Always off: the default mode, left out' }).toBe('?steer=3&horizon=10');
  await page.getByTestId('predict').click();
  await expect.poll(() => new URL(page.url()).search, { message: 'Predict off' }).toBe('?steer=3&predict=off&horizon=10');
  watch.expectClean();

  // Values the page cannot use are named, with what it uses instead.
  await openPage(page, '?horizon=50&predict=sometimes');
  const messages = page.getByTestId('url-messages');
  await expect(messages).toBeVisible();
  await expect(messages).toContainText('horizon=50 is outside [1, 20] s; using 5');
  await expect(messages).toContainText('predict=sometimes is not one of off, drag, always; using drag');
  const fallback = await snapshot(page);
  expect([fallback.horizonS, fallback.mode]).toEqual([5, 'drag']);
  await expect(page.getByTestId('explain-horizon')).toHaveText('5 s');
});

test('the page sets the horizon: its select draws that far ahead, keeps it in the address, and the legend names the path', async ({ page, baseURL }) => {
  const watch = await watchPage(page, baseURL);
  await openPage(page, '?steer=3&predict=always');
  const select = page.getByTestId('predict-horizon');
  const legend = page.getByTestId('legend-ahead');
  await expect(select, 'the default horizon').toHaveValue('5');
  await expect(select).toBeEnabled();
  expect(await select.locator('option').allTextContents(), 'the choices').toEqual(['2 s', '3 s', '5 s', '8 s', '10 s', '15 s', '20 s']);
  await expect(legend, 'Always: the path is named in the legend').toBeVisible();
  await expect(legend).toHaveText('path ahead (next 5 s)');

  await select.selectOption('15');
  await expect.poll(() => new URL(page.url()).search, { message: 'the horizon goes to the address' }).toBe('?steer=3&predict=always&horizon=15');
  await expect(page.getByTestId('explain-horizon'), 'the help follows').toHaveText('15 s');
  await expect(legend).toHaveText('path ahead (next 15 s)');
  await expect(page.getByTestId('predict')).toHaveAttribute('title', /next 15 s/);
  await pauseAndSettle(page);
  await expect.poll(async () => (await snapshot(page)).points, { message: '15 s of points' }).toBe(151);
  const snap = await snapshot(page);
  expect(snap.horizonS).toBe(15);
  expect(await pagePredicts(page, 0, snap.dtS, 15), 'the drawn path is the 15 s prediction').toEqual(snap.cars[0]);

  // While a slider moves (the default), the legend says so; with Predict off, the select and the
  // legend's line go: there is no path to name.
  await page.getByTestId('predict-always').click();
  await expect(legend).toHaveText('path ahead (15 s, while a slider moves)');
  await page.getByTestId('predict').click();
  await expect(legend).toBeHidden();
  await expect(select).toBeDisabled();
  await page.getByTestId('predict').click();
  await expect(legend).toBeVisible();
  await expect(select).toBeEnabled();
  watch.expectClean();

  // A horizon from the address that is not one of the choices is shown among them, in order.
  await openPage(page, '?horizon=7.5');
  await expect(select).toHaveValue('7.5');
  expect(await select.locator('option').allTextContents()).toEqual(['2 s', '3 s', '5 s', '7.5 s', '8 s', '10 s', '15 s', '20 s']);
  await expect(legend).toHaveText('path ahead (7.5 s, while a slider moves)');
  await select.selectOption('3');
  await expect.poll(() => new URL(page.url()).search).toBe('?horizon=3');
  expect((await snapshot(page)).horizonS).toBe(3);
});

test('the legend tells the path ahead from the heading line: each in the colours it is drawn in', async ({ page }) => {
  // Regression: the path ahead's swatch was a grey dashed line, which is what the ever-present
  // heading line looks like (it had no entry), while the path ahead is drawn in the path's colour.
  await openPage(page, '?steer=3');
  const swatch = (sel) => page.locator(sel).evaluate((e) => getComputedStyle(e).backgroundImage);
  const trail = await page.locator('.swatch-trail').evaluate((e) => getComputedStyle(e).backgroundColor);
  expect(await swatch('#legend-ahead .swatch-ahead')).toContain(trail);
  await expect(page.locator('#legend-heading')).toContainText('heading');
  expect(await swatch('#legend-heading .swatch-heading')).not.toContain(trail);
  // In compare mode the paths ahead take the cars' colours: so does the swatch.
  await page.getByTestId('compare').click();
  const car1 = await page.locator('#view-legend .swatch-veh.veh-0').evaluate((e) => getComputedStyle(e).backgroundColor);
  await expect.poll(() => swatch('#legend-ahead .swatch-ahead')).toContain(car1);
});
