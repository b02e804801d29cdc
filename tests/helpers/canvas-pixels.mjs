// The pixels of the top view or of a plot as drawn now. Their canvases may belong to workers
// (top-view-host.js, plots-host.js), so the pixels come through the page's snapshots
// (window.fourws.topView().image, window.fourws.plots(k).image: ImageBitmaps), drawn into a canvas
// of the test's own; the ImageData is left in window.topViewPixels (or window.plotPixels) for the
// test's own evaluate.

async function grab(page, which, k) {
  return page.evaluate(async ([which, k]) => {
    const source = which === 'view' ? window.fourws.topView() : window.fourws.plots(k);
    const bmp = await source.image;
    const c = document.createElement('canvas');
    c.width = bmp.width;
    c.height = bmp.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    const img = ctx.getImageData(0, 0, c.width, c.height);
    if (which === 'view') window.topViewPixels = img;
    else window.plotPixels = img;
    return { width: c.width, height: c.height, worker: source.worker };
  }, [which, k]);
}

/** Grabs the top view into window.topViewPixels ({width, height, data}); returns {width, height, worker}. */
export const grabTopView = (page) => grab(page, 'view', 0);

/** Grabs plot `k` (0 yaw rate, 1 lateral acceleration) into window.plotPixels; returns {width, height, worker}. */
export const grabPlot = (page, k) => grab(page, 'plot', k);
