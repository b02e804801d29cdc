// The top view's pixels as drawn now. The canvas may belong to a worker (top-view-host.js), so they
// come through the page's snapshot (window.fourws.topView().image, an ImageBitmap), drawn into a
// canvas of the test's own; the ImageData is left in window.topViewPixels for the test's evaluate.

/** Grabs the view into window.topViewPixels ({width, height, data}); returns {width, height, worker}. */
export async function grabTopView(page) {
  return page.evaluate(async () => {
    const view = window.fourws.topView();
    const bmp = await view.image;
    const c = document.createElement('canvas');
    c.width = bmp.width;
    c.height = bmp.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(bmp, 0, 0);
    window.topViewPixels = ctx.getImageData(0, 0, c.width, c.height);
    return { width: c.width, height: c.height, worker: view.worker };
  });
}
