// Dashed lines cut into plain sub-paths (moveTo/lineTo pairs) here rather than by the canvas's
// setLineDash: without GPU raster (as in a headless or GPU-less browser) the canvas strokes at the
// frame's commit on the main thread, and a dash pattern costs several times the same dashes given
// as segments; a long line (a turn centre 400 m away) is also cut only where it is visible.

/**
 * Adds the polyline of `n` points (x, y pairs in `mem` from `base`) to the current path as dashes
 * of length `on` with gaps `off` (its units), the pattern running on across the vertices.
 */
export function dashPolyline(ctx, mem, base, n, on, off) {
  if (!(on > 0) || !(off >= 0)) return;
  let inDash = true, left = on; // what is left of the current dash or gap
  let x = mem[base], y = mem[base + 1];
  ctx.moveTo(x, y);
  for (let k = 1; k < n; k++) {
    const x1 = mem[base + 2 * k], y1 = mem[base + 2 * k + 1];
    const dx = x1 - x, dy = y1 - y;
    const len = Math.hypot(dx, dy);
    if (!(len > 0)) continue;
    let at = 0; // along this segment
    while (len - at > left) {
      at += left;
      const px = x + (dx * at) / len, py = y + (dy * at) / len;
      if (inDash) ctx.lineTo(px, py);
      else ctx.moveTo(px, py);
      inDash = !inDash;
      left = inDash ? on : off;
    }
    left -= len - at;
    if (inDash) ctx.lineTo(x1, y1);
    x = x1;
    y = y1;
  }
}

/**
 * Adds the dashes of the segment A→B between its fractions t0 ≤ t1 of the way (the pattern
 * starting at A, so that a clipped line's dashes stay put) to the current path.
 */
export function dashSegment(ctx, ax, ay, bx, by, on, off, t0 = 0, t1 = 1) {
  const dx = bx - ax, dy = by - ay;
  const len = Math.hypot(dx, dy);
  const period = on + off;
  if (!(len > 0) || !(on > 0) || !(off >= 0) || !(t1 > t0)) return;
  const s0 = t0 * len, s1 = Math.min(t1, 1) * len;
  const ux = dx / len, uy = dy / len;
  for (let k = Math.floor(s0 / period) * period; k < s1; k += period) {
    const a = Math.max(k, s0), b = Math.min(k + on, s1);
    if (b > a) {
      ctx.moveTo(ax + ux * a, ay + uy * a);
      ctx.lineTo(ax + ux * b, ay + uy * b);
    }
  }
}
