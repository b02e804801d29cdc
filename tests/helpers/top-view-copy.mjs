// A copy of the page's top view for pixel tests (close-up.spec, scale-bar.spec): the page's own
// TopView class (top-view.js, as its worker runs it) drawn on a canvas of the test's, at the size
// of the page's canvas, with the legend and the hint where the page's host measures them.
// installTopViewCopy(page) defines window.newTopViewCopy(n) in the page, for the
// test's own evaluate: it resolves to { TopView, view, canvas, W, H, hint, legend } (the DOM rects
// of the hint and the legend in the canvas's CSS px), a view of `n` cars (compare mode if n > 1),
// camera free.

export function installTopViewCopy(page) {
  return page.evaluate(() => {
    window.newTopViewCopy = async (n) => {
      const { TopView, viewStyle } = await import('./js/top-view.js');
      const { Trail } = await import('./js/trail.js');
      const c = document.querySelector('#top-view').getBoundingClientRect();
      const h = document.querySelector('.view-hint').getBoundingClientRect();
      const W = Math.round(c.width), H = Math.round(c.height);
      const p = window.fourws.bridge.params;
      const geometry = { a: p.a_m, b: p.b_m, track: p.track_m, wheelRadius: p.wheel_radius_m };
      const canvas = document.createElement('canvas');
      const view = new TopView(canvas, [0, 1, 2, 3].map(() => new Trail(16)), geometry, ['#f33', '#ccc', '#3cf', '#fa3'], viewStyle());
      view.resize(W, H, 1, W, H);
      const l = document.querySelector('.view-legend').getBoundingClientRect();
      const hint = { left: h.left - c.left, top: h.top - c.top, right: h.right - c.left, bottom: h.bottom - c.top };
      const legend = { left: l.left - c.left, top: l.top - c.top, right: l.right - c.left, bottom: l.bottom - c.top };
      // Where the page's host measured them (TopViewHost._measureOverlays).
      view.setOverlays(window.fourws.topView().overlays);
      view.configure(n > 1, n, [true, true, true, true]);
      view.camera.setMode('free');
      return { TopView, view, canvas, W, H, hint, legend };
    };
  });
}
