// A stand-in for a canvas context or a Path2D in tests that run page code: it records what is
// drawn. `pts`: every point in order; `subpaths`: the points of each subpath (a moveTo starts
// one; a lineTo with none open starts one, as on a canvas).

/** Defines window.PathRecorder in every page `page` opens from now on. */
export function addPathRecorder(page) {
  return page.addInitScript(() => {
    window.PathRecorder = class PathRecorder {
      constructor() {
        this.pts = [];
        this.subpaths = [];
      }

      moveTo(x, y) {
        this.pts.push([x, y]);
        this.subpaths.push([[x, y]]);
      }

      lineTo(x, y) {
        this.pts.push([x, y]);
        if (this.subpaths.length === 0) this.subpaths.push([]);
        this.subpaths[this.subpaths.length - 1].push([x, y]);
      }
    };
  });
}
