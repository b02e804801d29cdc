// Regression: the text that changes while the car runs (the simulated time, the readouts, the
// compare table, the slider values while dragged) is laid out alone. Each sits in a fixed-size box
// (style.css .live-text) that Chromium lays out by itself; without it every change of the time,
// 20 times a second, laid out the whole page (~560 objects) and repainted it, 1.5-3 ms of the
// main thread. Read from Chrome's own trace (CDP): every layout of a running page must be small.
// And the regions whose text changes are layers of their own (style.css): a change re-records that
// layer for the compositor, not the page's, which repainted with every change of the time.
import { test, expect } from '@playwright/test';
import { openPage } from './helpers/sim-page.mjs';
import { addressWrites, watchAddressWrites } from './helpers/address-writes.mjs';

/** The Layout events of `ms` of the page's life while `act` runs: [{objects, partial}]. */
async function layouts(page, act) {
  const cdp = await page.context().newCDPSession(page);
  const events = [];
  cdp.on('Tracing.dataCollected', (e) => events.push(...e.value));
  const done = new Promise((r) => cdp.on('Tracing.tracingComplete', r));
  await cdp.send('Tracing.start', { categories: 'devtools.timeline', transferMode: 'ReportEvents' });
  await act();
  await cdp.send('Tracing.end');
  await done;
  await cdp.detach();
  return events.filter((e) => e.name === 'Layout' && e.ph === 'X' && e.args && e.args.beginData)
    .map((e) => ({ objects: e.args.beginData.totalObjects, partial: e.args.beginData.partialLayout }));
}

/** How many layout objects the whole page has (one forced full layout). */
async function pageObjects(page) {
  const all = await layouts(page, () => page.evaluate(() => {
    document.body.style.width = '99.9%'; // invalidates the page's layout from the top
    void document.body.offsetHeight;
    document.body.style.width = '';
    void document.body.offsetHeight;
  }));
  return Math.max(...all.map((l) => l.objects));
}

const SMALL = 100; // objects: a few boxes and their text, far below the page's

for (const [what, query] of [['one car', ''], ['compare mode, four cars', '?compare=1&kls=-0.3,0,0.3,0.19']]) {
  test(`${what}: the running page's changing text is laid out alone, not the whole page`, async ({ page }) => {
    await openPage(page, query);
    await page.waitForTimeout(1000);
    const whole = await pageObjects(page);
    expect(whole, 'layout objects of the whole page').toBeGreaterThan(4 * SMALL);

    // Running: the time and the readouts change 20 times a second.
    const running = await layouts(page, () => page.waitForTimeout(1500));
    expect(running.length, 'layouts while running (the time changes)').toBeGreaterThan(10);
    const big = running.filter((l) => l.objects >= SMALL);
    expect(big, `layouts of ${SMALL}+ objects while running (the page has ${whole})`).toEqual([]);

    // Dragging the steering slider: its value, the thumb, the readouts. The first drag may widen a
    // plot's axis for a longer tick label (a layout of the page, once: plots.js axisSizer keeps the
    // width); the same drag again lays out nothing big.
    const box = await page.getByTestId('steer').boundingBox();
    const y = box.y + box.height / 2, x0 = box.x + box.width * 0.5;
    const drag = async () => {
      await page.mouse.move(x0, y);
      await page.mouse.down();
      for (let k = 0; k < 40; k++) {
        await page.mouse.move(x0 + box.width * 0.1 * Math.sin(k / 5), y);
        await page.waitForTimeout(16);
      }
      await page.mouse.up();
    };
    await drag();
    const dragging = await layouts(page, drag);
    expect(dragging.length, 'layouts while dragging').toBeGreaterThan(10);
    const bigDrag = dragging.filter((l) => l.objects >= SMALL);
    expect(bigDrag, `layouts of ${SMALL}+ objects while the slider is dragged (the page has ${whole})`).toEqual([]);
  });
}

/** How many times each of the page's composited layers painted while `act` ran: [{node, area, paints}]. */
async function layerPaints(page, act) {
  const cdp = await page.context().newCDPSession(page);
  let layers = [];
  cdp.on('LayerTree.layerTreeDidChange', (e) => {
    if (e.layers) layers = e.layers;
  });
  await cdp.send('DOM.enable');
  await cdp.send('LayerTree.enable');
  await page.waitForTimeout(500);
  const counts = () => new Map(layers.filter((l) => l.drawsContent).map((l) => [l.layerId, l]));
  const before = counts();
  await act();
  const after = counts();
  const ids = {};
  const { root } = await cdp.send('DOM.getDocument');
  for (const sel of ['#readouts', '#compare-readouts', '.topbar', '.transport']) {
    const { nodeId } = await cdp.send('DOM.querySelector', { nodeId: root.nodeId, selector: sel });
    if (nodeId) ids[(await cdp.send('DOM.describeNode', { nodeId })).node.backendNodeId] = sel;
  }
  await cdp.detach();
  return [...after.values()].map((l) => ({
    node: ids[l.backendNodeId] || '', area: l.width * l.height,
    paints: l.paintCount - (before.has(l.layerId) ? before.get(l.layerId).paintCount : 0),
  }));
}

for (const [what, query, readouts] of [['one car', '?steer=2', '#readouts'],
  ['compare mode, four cars', '?steer=2&compare=1&kls=-0.3,0,0.3,0.19', '#compare-readouts']]) {
  test(`${what}: the running page's changing text repaints its own layers, not the page's`, async ({ page }) => {
    await openPage(page, query);
    await page.waitForTimeout(500);
    const layers = await layerPaints(page, () => page.waitForTimeout(1500));
    const page0 = layers.reduce((a, l) => (l.area > a.area ? l : a));
    expect(page0.area, 'the largest layer is the page\'s (1280 × 720 at least)').toBeGreaterThanOrEqual(1280 * 720);
    // The car turns: the readouts and the time change 20 times a second, each in its own layer.
    expect(page0.paints, 'the page\'s own layer repainted while the text changed').toBeLessThanOrEqual(2);
    const find = (sel) => layers.find((l) => l.node === sel);
    expect(find(readouts), `${readouts} is a layer`).toBeTruthy();
    expect(find(readouts).paints, `${readouts} repainted while running`).toBeGreaterThan(5);
    expect(find('.topbar').paints, 'the top bar (the time) repainted while running').toBeGreaterThan(5);
  });
}

// The layouts that move the transport into the page's column (compact-layout.js): there the time
// changes in the transport's own layer, not the top bar's, and still not in the page's.
for (const [what, width, height] of [['compact (a phone on its side)', 844, 390], ['narrow (a phone upright)', 390, 750]]) {
  test(`the ${what} layout: the running page's changing text repaints its own layers, not the page's`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openPage(page, '?steer=2');
    await page.waitForTimeout(500);
    const layers = await layerPaints(page, () => page.waitForTimeout(1500));
    const page0 = layers.reduce((a, l) => (l.area > a.area ? l : a));
    expect(page0.area, 'the largest layer is the page\'s').toBeGreaterThanOrEqual(width * height);
    expect(page0.paints, 'the page\'s own layer repainted while the text changed').toBeLessThanOrEqual(2);
    const find = (sel) => layers.find((l) => l.node === sel);
    expect(find('#readouts') && find('#readouts').paints, '#readouts repainted while running').toBeGreaterThan(5);
    expect(find('.transport') && find('.transport').paints, 'the transport (the time) repainted while running').toBeGreaterThan(5);
  });
}

/**
 * Counts, from now on, each replacement of the text of the element each selector picks (a
 * replaced text is laid out and painted again, even if it reads the same): read with rewrites().
 */
async function watchRewrites(page, selectors) {
  await page.evaluate((sels) => {
    window.__rewrites = {};
    for (const sel of sels) {
      window.__rewrites[sel] = 0;
      new MutationObserver((records) => { window.__rewrites[sel] += records.length; })
        .observe(document.querySelector(sel), { childList: true, characterData: true, subtree: true });
    }
  }, selectors);
}

const rewrites = (page) => page.evaluate(() => window.__rewrites);

test('dragging the steering slider rewrites its number, not the unchanged direction beside it', async ({ page }) => {
  await openPage(page, '?steer=2');
  const number = '.slider-steer .slider-value .live-text > :first-child';
  const direction = '.slider-steer .slider-value .slider-sub';
  await watchRewrites(page, [number, direction]);
  const box = await page.getByTestId('steer').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * 0.6, y);
  await page.mouse.down();
  for (let k = 0; k < 20; k++) await page.mouse.move(box.x + box.width * (0.6 + 0.3 * k / 20), y); // right of centre all along
  await page.mouse.up();
  const n = await rewrites(page);
  expect(n[number], 'the number, rewritten as it changes').toBeGreaterThan(5);
  expect(n[direction], 'the direction ("right" throughout)').toBe(0);
  await expect(page.locator(direction)).toHaveText(/right/);
});

test('driving straight, the plots\' current values are not rewritten: only the time changes', async ({ page }) => {
  await openPage(page, '');
  await watchRewrites(page, ['#plot-yaw-now', '#plot-ay-now', '#sim-time-text']);
  await page.waitForTimeout(1000);
  const n = await rewrites(page);
  expect(n['#sim-time-text'], 'the time, 20 times a second').toBeGreaterThan(10);
  expect(n['#plot-yaw-now'], 'the yaw rate (0.00 deg/s throughout)').toBe(0);
  expect(n['#plot-ay-now'], 'the lateral acceleration (0.00 throughout)').toBe(0);
  await expect(page.locator('#plot-yaw-now')).toHaveText('0.00 deg/s');
});

// A text node replaced (textContent =) needs a style recalculation as well as a layout; the same
// node with new data (live-text.js) only the layout.
for (const [what, query, readouts] of [['one car', '?steer=2', '#readouts'],
  ['compare mode, four cars', '?steer=2&compare=1&kls=-0.3,0,0.3,0.19', '#compare-readouts']]) {
  test(`${what}: the running readouts, time and plot values change their text in place, replacing no node`, async ({ page }) => {
    await openPage(page, query);
    await page.waitForTimeout(300); // every readout has had its first text
    const kinds = await page.evaluate(async (sels) => {
      const n = { childList: 0, characterData: 0 };
      const obs = new MutationObserver((records) => {
        for (const r of records) n[r.type]++;
      });
      for (const sel of sels) obs.observe(document.querySelector(sel), { childList: true, characterData: true, subtree: true });
      await new Promise((r) => setTimeout(r, 1000));
      obs.disconnect();
      return n;
    }, [readouts, '#sim-time-text', '#plot-yaw-now', '#plot-ay-now']);
    expect(kinds.characterData, 'texts changed in 1 s of a turn').toBeGreaterThan(20);
    expect(kinds.childList, 'text nodes replaced').toBe(0);
  });
}

test('dragging a slider writes the address once it stops, not while it moves; a long drag now and then', async ({ page }) => {
  await openPage(page, '');
  await watchAddressWrites(page);
  const box = await page.getByTestId('steer').boundingBox();
  const y = box.y + box.height / 2, x0 = box.x + box.width * 0.5;
  // Right of the centre (`side` 1) or left of it (−1): the long drag never passes the value the
  // first one left in the address, where a due write would find nothing to change (no replaceState).
  const drag = async (ms, side) => {
    await page.mouse.move(x0, y);
    await page.mouse.down();
    const t0 = Date.now();
    for (let k = 0; Date.now() - t0 < ms; k++) {
      await page.mouse.move(x0 + side * box.width * (0.05 + 0.1 * Math.abs(Math.sin(k / 7))), y);
      await page.waitForTimeout(30);
    }
    await page.mouse.up();
  };
  await drag(1200, 1);
  expect(await addressWrites(page), 'addresses written while the slider moved for 1.2 s').toBe(0);
  await expect.poll(() => addressWrites(page), { timeout: 3000 }).toBe(1);
  const steer = await page.getByTestId('steer').inputValue();
  expect(new URL(page.url()).searchParams.get('steer'), 'the address holds where the slider stopped').toBe(steer);

  await watchAddressWrites(page);
  await drag(5000, -1);
  const long = await addressWrites(page);
  expect(long, 'addresses written in a 5 s drag (every 2 s or so)').toBeGreaterThanOrEqual(1);
  expect(long, 'addresses written in a 5 s drag (every 2 s or so)').toBeLessThanOrEqual(3);
});

test('a change not yet in the address is written when the window loses focus or the page is left', async ({ page }) => {
  await openPage(page, '');
  for (const event of ['blur', 'pagehide']) {
    await page.getByTestId('steer').focus();
    await page.keyboard.press('ArrowRight');
    const value = await page.getByTestId('steer').inputValue();
    const [before, after] = await page.evaluate((ev) => {
      const b = new URLSearchParams(location.search).get('steer');
      dispatchEvent(new Event(ev));
      return [b, new URLSearchParams(location.search).get('steer')];
    }, event);
    expect(before, `${event}: not written yet (the settings are still for 300 ms first)`).not.toBe(value);
    expect(after, `${event}: written at once`).toBe(value);
  }
});

/** The workers still draw: the top view follows the cars, the yaw-rate plot takes the new samples. */
async function expectStillDrawing(page) {
  const shots = () => Promise.all(['top-view', 'plot-yaw-rate'].map(async (id) => (await page.getByTestId(id).screenshot()).toString('base64')));
  const [view0, plot0] = await shots();
  await page.waitForTimeout(500);
  const [view1, plot1] = await shots();
  expect(view1, 'the top view changes as the cars drive').not.toBe(view0);
  expect(plot1, 'the yaw-rate plot grows').not.toBe(plot0);
}

// The top view's and the plots' workers get a copy of each frame's numbers and send nothing back
// for it: a buffer sent back arrived on the page each frame as a task on its thread and a new
// ArrayBuffer for its garbage collector.
test('the drawing workers send the page nothing per frame, and still draw every frame', async ({ page }) => {
  await page.addInitScript(() => {
    const counts = (window.__workerMessages = {});
    const Base = window.Worker;
    window.Worker = class extends Base {
      constructor(url, options) {
        super(url, options);
        const name = (options && options.name) || String(url);
        counts[name] = 0;
        this.addEventListener('message', () => counts[name]++);
      }
    };
  });
  await openPage(page, '?steer=3&compare=1&kls=-0.3,0,0.3,0.19');
  expect(await page.evaluate(() => window.fourws.topView().worker), 'the top view is drawn in a worker').toBe(true);
  expect(await page.evaluate(() => window.fourws.plots(0).worker), 'the plots are drawn in a worker').toBe(true);
  await page.waitForTimeout(500);
  const before = await page.evaluate(() => ({ ...window.__workerMessages }));
  await page.waitForTimeout(1500);
  const after = await page.evaluate(() => ({ ...window.__workerMessages }));
  for (const name of ['fourws-top-view', 'fourws-plots']) {
    expect(after[name] - before[name], `messages from ${name} in 1.5 s of running (~90 frames)`).toBeLessThanOrEqual(3);
  }
  await expectStillDrawing(page);
});

// A copy posted to a worker is the whole buffer, whatever part of it holds the frame: the top
// view's frame went as 16 KB and the plots' samples as 8 KB each frame, for a few hundred numbers.
// Each post now takes the smallest buffer its numbers fit (offscreen.js PostBuffer).
test('each frame posts its numbers to the drawing workers in a buffer sized to them, not the largest', async ({ page }) => {
  await page.addInitScript(() => {
    const sizes = (window.__postSizes = { frame: [], samples: [] });
    const post = Worker.prototype.postMessage;
    Worker.prototype.postMessage = function (m, transfer) {
      if (m && (m.type === 'frame' || m.type === 'samples') && m.buf) sizes[m.type].push(m.buf.buffer.byteLength);
      return post.call(this, m, transfer);
    };
  });
  await openPage(page, '?steer=3&compare=1&kls=-0.3,0,0.3,0.19');
  await page.evaluate(() => window.fourws.setPrediction('off'));
  await page.waitForTimeout(500);
  await page.evaluate(() => {
    window.__postSizes.frame.length = 0;
    window.__postSizes.samples.length = 0;
  });
  await page.waitForTimeout(1000);
  const sizes = await page.evaluate(() => window.__postSizes);
  const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
  for (const [type, v] of Object.entries(sizes)) {
    expect(v.length, `'${type}' posts in 1 s of four cars running`).toBeGreaterThan(30);
    expect(median(v), `bytes a '${type}' post copies (median)`).toBeLessThanOrEqual(4096);
  }
  await expectStillDrawing(page);
});
