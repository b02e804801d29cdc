// The benchmark's statistics, one definition for the harness (wasm-bench.mjs) and the report
// (report.mjs). (web/js/frame-stats.js summarize() is the page's own, for frame times.)

/** Median: the middle value, or the mean of the two middle ones; NaN for none. */
export function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
}

/** The value below which a share `p` of them lie (the sample at floor(p·n)); NaN for none. */
export function quantile(values, p) {
  const s = [...values].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(p * s.length))] : NaN;
}
