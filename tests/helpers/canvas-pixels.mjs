// The pixels of the top view or of a plot as drawn now. Their canvases may belong to workers
// (top-view-host.js, plots-host.js), so the pixels come through the page's snapshots
// (window.fourws.topView().image, window.fourws.plots(k).image: ImageBitmaps), drawn into a canvas
// of the test's own; the ImageData is left in window.topViewPixels (or window.plotPixels, or for
// a PNG file window.pngPixels) for the test's own evaluate.

/**
 * Two pages of one context at 1280 × 900: `inWorker` as the browser runs the page, `onPage` as
 * in a browser whose canvases cannot go to a worker (no transferControlToOffscreen).
 */
export async function workerAndPage(browser, baseURL) {
  const context = await browser.newContext({ baseURL, viewport: { width: 1280, height: 900 } });
  const inWorker = await context.newPage();
  const onPage = await context.newPage();
  await onPage.addInitScript(() => {
    delete HTMLCanvasElement.prototype.transferControlToOffscreen;
  });
  return { context, inWorker, onPage };
}

/**
 * Makes the worker script `file` (in js/) fail to load, so that the page must draw on its own;
 * returns the page's console warnings, collected as they come (the fall-back says why in one).
 */
export async function blockWorker(page, file) {
  await page.route('**/js/' + file, (route) => route.abort());
  const warnings = [];
  page.on('console', (m) => {
    if (m.type() === 'warning') warnings.push(m.text());
  });
  return warnings;
}

async function grab(page, which, k, png) {
  return page.evaluate(async ([which, k, png]) => {
    const source = which === 'view' ? window.fourws.topView() : which === 'plot' ? window.fourws.plots(k) :
      { image: createImageBitmap(new Blob([new Uint8Array(png)], { type: 'image/png' })), worker: null };
    const bmp = await source.image;
    const c = document.createElement('canvas');
    c.width = bmp.width;
    c.height = bmp.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    const img = ctx.getImageData(0, 0, c.width, c.height);
    window[{ view: 'topViewPixels', plot: 'plotPixels', png: 'pngPixels' }[which]] = img;
    return { width: c.width, height: c.height, worker: source.worker };
  }, [which, k, png]);
}

/** Grabs the top view into window.topViewPixels ({width, height, data}); returns {width, height, worker}. */
export const grabTopView = (page) => grab(page, 'view', 0);

/** Grabs plot `k` (0 yaw rate, 1 lateral acceleration) into window.plotPixels; returns {width, height, worker}. */
export const grabPlot = (page, k) => grab(page, 'plot', k);

/** Decodes PNG `bytes` (a Buffer: a download, a screenshot) into window.pngPixels; returns {width, height}. */
export const grabPng = (page, bytes) => grab(page, 'png', 0, [...bytes]);

/** The last grab of `which` ('topViewPixels' or 'plotPixels') as a plain array, to compare with later. */
export const pixelsOf = (page, which) => page.evaluate((w) => Array.from(window[w].data), which);

/** Share of the last grab's pixels (`which` as above) that differ from `before` by more than `tol` in a channel. */
export function differsFrom(page, which, before, tol = 24) {
  return page.evaluate(([w, a, t]) => {
    const b = window[w].data;
    let n = 0;
    for (let i = 0; i < a.length; i += 4) {
      if (Math.abs(a[i] - b[i]) > t || Math.abs(a[i + 1] - b[i + 1]) > t || Math.abs(a[i + 2] - b[i + 2]) > t) n++;
    }
    return n / (a.length / 4);
  }, [which, before, tol]);
}
