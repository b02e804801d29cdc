// The whole run, for the CSV export: every channel of every sample of every vehicle, in bounded
// ring buffers (the last HISTORY_S seconds of simulated time at the sample rate, 100 Hz by default).
//
// One Float64Array per vehicle slot, `capacity × channels`, allocated the first time the slot is
// used (a rare path: start-up or turning compare mode on) and kept; the frame loop only copies
// numbers into it. A large ArrayBuffer costs address space, not memory, until it is written.
//
// CSV ("tidy": one row per vehicle and sample, vehicle by vehicle, time ascending):
//   vehicle,t_s,x_m,y_m,psi_rad,u_m_s,...,kl,...,radius_m,speed_m_s,model_weight
// `vehicle` is 1…4 (the legend's order); the other columns are the adapter's channels
// (channelList(), the CLI's CSV columns) with their SI unit in the name; inf for a straight-line
// radius.

export const HISTORY_S = 600;

/** Column name with its SI unit: the channel name if it already ends in it, else name_unit. */
export function columnName(ch) {
  const suffix = {
    s: 's', m: 'm', rad: 'rad', 'm/s': 'm_s', 'rad/s': 'rad_s', 'm/s²': 'm_s2', N: 'n', 'N·m': 'nm', '-': '',
  }[ch.unit];
  const tail = suffix === undefined ? String(ch.unit).replace(/[^A-Za-z0-9]+/g, '_') : suffix;
  if (!tail || ch.name.endsWith('_' + tail)) return ch.name;
  return ch.name + '_' + tail;
}

function numberText(v) {
  if (v === Infinity) return 'inf';
  if (v === -Infinity) return '-inf';
  return String(v);
}

export class RunHistory {
  /** @param nch channels per sample; @param sampleDtS sample period, s */
  constructor(nch, sampleDtS, seconds = HISTORY_S) {
    this.nch = nch;
    this.sampleDtS = sampleDtS;
    this.capacity = Math.ceil(seconds / sampleDtS);
    this.buffers = [];
    this.nveh = 1;
    this.clear();
  }

  /** Makes room for `n` vehicles (rare path: allocates the missing slots' buffers). */
  setVehicles(n) {
    while (this.buffers.length < n) {
      let buf;
      try {
        buf = new Float64Array(this.capacity * this.nch);
      } catch (e) {
        // Not enough memory for the full history: keep a shorter one.
        console.warn('fourws: run history shortened:', e);
        this.capacity = Math.max(1000, Math.floor(this.capacity / 4));
        this.buffers = [];
        continue;
      }
      this.buffers.push(buf);
    }
    this.nveh = n;
    this.clear();
  }

  clear() {
    this.start = 0; // ring index of the oldest sample
    this.length = 0;
    this.dropped = 0; // samples that fell out of the window
  }

  /**
   * Copies `n` samples of `nveh` vehicles from wasm memory `mem` at f64 index `at`
   * (layout `[sample][vehicle][channel]`).
   */
  pushFrom(mem, at, n, nveh) {
    const nch = this.nch, cap = this.capacity;
    const m = Math.min(nveh, this.nveh);
    for (let i = 0; i < n; i++) {
      let slot;
      if (this.length < cap) {
        slot = (this.start + this.length) % cap;
        this.length++;
      } else {
        slot = this.start;
        this.start = (this.start + 1) % cap;
        this.dropped++;
      }
      const dst0 = slot * nch;
      for (let v = 0; v < m; v++) {
        const buf = this.buffers[v];
        const src = at + (i * nveh + v) * nch;
        for (let c = 0; c < nch; c++) buf[dst0 + c] = mem[src + c];
      }
    }
  }

  get durationS() {
    return this.length * this.sampleDtS;
  }

  /**
   * A copy of the run so far, oldest sample first: `{ nch, rows, cars }`, `cars` one
   * Float64Array of `rows × nch` per vehicle. A memory copy, quick even for ten minutes of four
   * cars; the text is made from it elsewhere (csvPartsOf, in a worker), while the run goes on.
   */
  snapshot(now) {
    const nch = this.nch, cap = this.capacity, n = this.length;
    // The samples are the states each step started from, so the run's latest state (what the
    // page shows) is not among them yet: `now(v)`, if given, is car v's, added as a last row
    // when it is later than the last sample (channel 0 is the time).
    const tails = now && n > 0 ? Array.from({ length: this.nveh }, (_, v) => now(v)) : null;
    const extra = tails && tails[0][0] > this.buffers[0][((this.start + n - 1) % cap) * nch] ? 1 : 0;
    const cars = [];
    for (let v = 0; v < this.nveh; v++) {
      const buf = this.buffers[v], out = new Float64Array((n + extra) * nch);
      const first = Math.min(n, cap - this.start); // up to the end of the ring, then from its start
      out.set(buf.subarray(this.start * nch, (this.start + first) * nch), 0);
      if (first < n) out.set(buf.subarray(0, (n - first) * nch), first * nch);
      if (extra) out.set(tails[v], n * nch);
      cars.push(out);
    }
    return { nch, rows: n + extra, cars };
  }

}

/**
 * The CSV text of a `snapshot()` as Blob parts of about 1000 rows each. `onRows(done, total)`,
 * if given, hears of the progress after each part.
 */
export function csvPartsOf(snap, channels, onRows) {
  const parts = ['vehicle,' + channels.map(columnName).join(',') + '\n'];
  const { nch, rows, cars } = snap;
  const total = rows * cars.length;
  const row = new Array(nch + 1);
  let chunk = [];
  let done = 0;
  for (let v = 0; v < cars.length; v++) {
    const buf = cars[v];
    row[0] = String(v + 1);
    for (let k = 0; k < rows; k++) {
      const base = k * nch;
      for (let c = 0; c < nch; c++) row[c + 1] = numberText(buf[base + c]);
      chunk.push(row.join(','));
      if (chunk.length === 1000) {
        parts.push(chunk.join('\n') + '\n');
        chunk = [];
        done += 1000;
        if (onRows) onRows(done, total);
      }
    }
  }
  if (chunk.length) parts.push(chunk.join('\n') + '\n');
  return parts;
}
