// A test and debugging hook: `window.fourws.fastForward(simSeconds, {frameS})` runs the page's own
// per-frame update (app.js `tick`: advance + path + plots + readouts + top view) over and over
// without waiting for the display, each call advancing at most `frameS` ≤ 0.25 s of simulated time
// (the adapter's clamp), then lets one real frame render. It does what the frame loop does, only
// faster: it advances only while the run plays (a spin pauses it, as it pauses the loop).
//
// Resolves to {advancedS, ticks, ms, medianMs, p90Ms, maxMs}: the simulated seconds advanced, the
// updates run and their wall time (total, and per update).

export const MAX_FRAME_S = 0.25;

/**
 * @param page {tick(wallDtS), running() → bool, timeScale() → number}
 * @returns the async fastForward(simSeconds, {frameS}) function
 */
export function makeFastForward(page) {
  const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
  return async function fastForward(simSeconds, { frameS = MAX_FRAME_S } = {}) {
    const total = Number(simSeconds);
    let step = Number(frameS);
    if (!(total >= 0) || !Number.isFinite(total)) throw new Error('fastForward: simSeconds must be a finite number ≥ 0');
    if (!(step > 0)) throw new Error('fastForward: frameS must be > 0');
    step = Math.min(step, MAX_FRAME_S);
    const times = [];
    let advanced = 0;
    const start = performance.now();
    while (total - advanced > 1e-9 && page.running()) {
      const h = Math.min(step, total - advanced);
      const t0 = performance.now();
      page.tick(h / page.timeScale());
      times.push(performance.now() - t0);
      advanced += h;
    }
    const ms = performance.now() - start;
    await nextFrame();
    times.sort((a, b) => a - b);
    const at = (q) => (times.length ? times[Math.min(times.length - 1, Math.floor(q * times.length))] : 0);
    return { advancedS: advanced, ticks: times.length, ms, medianMs: at(0.5), p90Ms: at(0.9), maxMs: at(1) };
  };
}
