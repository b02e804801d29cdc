// What the page sends the top view's worker each frame (top-view-host.js → top-view-worker.js), one
// Float64Array, posted as a copy (offscreen.js PostBuffer):
//
//   [0]                 1 if the cars moved or anything else changed (redraw), else 0
//   [1, 1 + 4 × 10)     each car slot's pose and motion, CAR_FIELDS in order
//   then                the predicted paths: shown (1/0), points a car, cars, and
//                       cars × points × [x, y] (prediction.js)
//   then, per car slot  the path driven: reset (1: clear first), count, count × [x, y], the points
//                       kept since the last frame (all of them after a reset; trail.js)

import { mustResend, unsentCount } from './offscreen.js';

/** A car's fields, as TopView's cars hold them and as the sample channels are named (sim-bridge.js). */
export const CAR_FIELDS = ['x', 'y', 'psi', 'u', 'v', 'r', 'deltaF', 'deltaR', 'kl', 'speed'];
export const MAX_CARS = 4;
export const CARS_AT = 1;
export const PATHS_AT = CARS_AT + MAX_CARS * CAR_FIELDS.length;

/** Copies MAX_CARS × CAR_FIELDS numbers from src[at] into the car objects `cars`. */
export function readCars(src, at, cars) {
  let k = at;
  for (let v = 0; v < MAX_CARS; v++) {
    const c = cars[v];
    for (const f of CAR_FIELDS) c[f] = src[k++];
  }
  return k;
}

/** Reads the frame `buf` into the view's cars, `paths` ({points, cars, xy}) and the trails. */
export function unpackFrame(buf, view, paths, trails) {
  let k = readCars(buf, CARS_AT, view.cars);
  const shown = buf[k++], points = buf[k++], cars = buf[k++];
  const n = shown ? cars * points * 2 : 0;
  if (paths.xy.length < n) paths.xy = new Float64Array(n);
  paths.xy.set(buf.subarray(k, k + n));
  k += n;
  paths.points = shown ? points : 0;
  paths.cars = shown ? cars : 0;
  for (let v = 0; v < MAX_CARS; v++) {
    const t = trails[v];
    const reset = buf[k++], count = buf[k++];
    if (reset) t.clear();
    for (let i = 0; i < count; i++, k += 2) t.push(buf[k], buf[k + 1]);
  }
  return buf[0] !== 0;
}

/** Per trail, what the worker already has: {epoch, total} (see packFrame, offscreen.js mustResend). */
export function newTrailMarks() {
  const marks = [];
  for (let v = 0; v < MAX_CARS; v++) marks.push({ epoch: -1, total: 0 });
  return marks;
}

/** Numbers packFrame will write. */
export function frameLength(paths, points, trails, marks) {
  let n = PATHS_AT + 3 + (paths ? Math.min(paths.cars, MAX_CARS) * points * 2 : 0);
  for (let v = 0; v < MAX_CARS; v++) {
    const t = trails[v];
    n += 2 + 2 * unsentCount(marks[v], t.epoch, t.pushed, t.length);
  }
  return n;
}

/**
 * Writes a frame into `buf` (at least frameLength() long): `cars` a Float64Array of MAX_CARS ×
 * CAR_FIELDS, `paths` {mem, at, stride, cars} with `points` a car or null, the trails' new points
 * (and updates `marks`).
 */
export function packFrame(buf, dirty, cars, paths, points, trails, marks) {
  buf[0] = dirty ? 1 : 0;
  buf.set(cars, CARS_AT);
  let k = PATHS_AT;
  if (paths) {
    const n = Math.min(paths.cars, MAX_CARS);
    buf[k++] = 1;
    buf[k++] = points;
    buf[k++] = n;
    for (let v = 0; v < n; v++) {
      const from = paths.at + v * paths.stride;
      buf.set(paths.mem.subarray(from, from + 2 * points), k);
      k += 2 * points;
    }
  } else {
    buf[k++] = 0;
    buf[k++] = 0;
    buf[k++] = 0;
  }
  for (let v = 0; v < MAX_CARS; v++) {
    const t = trails[v], mark = marks[v];
    const count = unsentCount(mark, t.epoch, t.pushed, t.length);
    buf[k++] = mustResend(mark, t.epoch, t.pushed, t.length) ? 1 : 0;
    buf[k++] = count;
    for (let i = t.length - count; i < t.length; i++) {
      const j = t.index(i);
      buf[k++] = t.x[j];
      buf[k++] = t.y[j];
    }
    mark.epoch = t.epoch;
    mark.total = t.pushed;
  }
  return k;
}
