// Dashed lines cut into plain sub-paths (moveTo/lineTo pairs) here rather than by the canvas's
// setLineDash: without GPU raster (as in a headless or GPU-less browser) the canvas strokes at the
// frame's commit on the main thread, and a dash pattern costs several times the same dashes given
// as segments. Lines are cut only where they cross the view's rectangle, so that a far point (a
// turn centre hundreds of metres away, a prediction of a car flung off at speed) costs no more
// than what can be seen, and the number of dashes stays bounded whatever the coordinates.

const MAX_DASHES = 4096; // per segment: a view is at most a few thousand pixels across

/**
 * The part of the segment A→B inside `rect` ([xmin, ymin, xmax, ymax]) as fractions of the way
 * from A, written to `out` ([t0, t1]; Liang–Barsky); false when none of it is inside.
 */
export function clipSegment(out, ax, ay, bx, by, rect) {
  const dx = bx - ax, dy = by - ay;
  out[0] = 0;
  out[1] = 1;
  return clipEdge(out, -dx, ax - rect[0]) && clipEdge(out, dx, rect[2] - ax) &&
    clipEdge(out, -dy, ay - rect[1]) && clipEdge(out, dy, rect[3] - ay) && out[1] > out[0];
}

/** One edge: keeps the t of [c[0], c[1]] with p·t ≤ q; false if none is left (or NaN). */
function clipEdge(c, p, q) {
  if (p === 0) return q >= 0;
  const r = q / p;
  if (!(r === r)) return false;
  if (p < 0) {
    if (r > c[1]) return false;
    if (r > c[0]) c[0] = r;
  } else {
    if (r < c[0]) return false;
    if (r < c[1]) c[1] = r;
  }
  return true;
}

/**
 * Adds the dashes of the segment A→B between its fractions t0 ≤ t1 of the way to the current
 * path: dashes of length `on`, gaps `off`, the pattern `phase` into its period at A (so that a
 * clipped line's dashes stay put, and a polyline's pattern runs on across its vertices).
 */
export function dashSegment(ctx, ax, ay, bx, by, on, off, t0 = 0, t1 = 1, phase = 0) {
  const dx = bx - ax, dy = by - ay;
  const len = Math.hypot(dx, dy);
  const period = on + off;
  if (!(len > 0) || !(on > 0) || !(off >= 0) || !(t1 > t0) || !(len < Infinity)) return;
  const s0 = Math.max(0, t0) * len, s1 = Math.min(t1, 1) * len;
  const ux = dx / len, uy = dy / len;
  // Dash k covers [k·period − phase, k·period − phase + on) along the segment.
  const k0 = Math.floor((s0 + phase) / period);
  for (let k = k0; k < k0 + MAX_DASHES; k++) {
    const start = k * period - phase;
    if (start >= s1) break;
    const a = Math.max(start, s0), b = Math.min(start + on, s1);
    if (b > a) {
      ctx.moveTo(ax + ux * a, ay + uy * a);
      ctx.lineTo(ax + ux * b, ay + uy * b);
    }
  }
}

const clip = new Float64Array(2);

/**
 * Adds the polyline of `n` points (x, y pairs in `mem` from `base`) to the current path as dashes
 * of length `on` with gaps `off` (its units), the pattern running on across the vertices; only
 * within `rect` ([xmin, ymin, xmax, ymax]) if given. Non-finite points end the line.
 */
export function dashPolyline(ctx, mem, base, n, on, off, rect = null) {
  const period = on + off;
  if (!(on > 0) || !(off >= 0) || !(period < Infinity)) return;
  let along = 0; // pattern phase at the segment's start
  let x = mem[base], y = mem[base + 1];
  for (let k = 1; k < n; k++) {
    const x1 = mem[base + 2 * k], y1 = mem[base + 2 * k + 1];
    const len = Math.hypot(x1 - x, y1 - y);
    if (!(len < Infinity)) return;
    if (len > 0) {
      if (!rect) dashSegment(ctx, x, y, x1, y1, on, off, 0, 1, along);
      else if (clipSegment(clip, x, y, x1, y1, rect)) dashSegment(ctx, x, y, x1, y1, on, off, clip[0], clip[1], along);
      along = (along + len) % period;
    }
    x = x1;
    y = y1;
  }
}
