// The shareable address: every setting that differs from its default, as query parameters, e.g.
//   ?steer=2&kl=-0.3&speed=25&preset=saw&amp=3&timescale=2&compare=1&kls=-0.3,0,0.3,0.19&vis=1,0,1,1
//    &predict=always&horizon=10&camera=fit&p.mass_sprung_kg=1300&p.tyre_model=saturate
// (parameters and the three model options by their schema names). The page rewrites the address
// with history.replaceState once a changed setting has been still for a moment (AddressWriter);
// opening such an address restores the settings.
//
// Parsing never trusts the address: each value is checked against the schemas (inputSchema,
// paramSchema / optionSchema ranges, then validateParams on the whole parameter set for the
// cross-field rules). A bad value is dropped with a message naming it, e.g.
//   URL: kl=5 is outside [−1, 1]; using 0
// The messages are plain text (the page shows them with textContent only).

import { numText } from './vehicles.js';

const MINUS = '−';
const SHOW_MAX = 40; // characters of a bad value quoted in a message

function quote(raw) {
  const s = String(raw);
  return s.length > SHOW_MAX ? s.slice(0, SHOW_MAX - 1) + '…' : s;
}

/** How many times each key is in the query `q` (URLSearchParams), in the order first given. */
export function keyCounts(q) {
  const counts = new Map();
  for (const [key] of q) counts.set(key, (counts.get(key) || 0) + 1);
  return counts;
}

/**
 * A number as people write it in an address: plain decimals, "-" or the page's own "−" before
 * them. Not Number()'s extras ("0x14" is 20 to it, "0b1" 1, "" 0): NaN for those.
 */
export function parseNumber(raw) {
  const t = String(raw).trim().replace(/^\u2212/, '-');
  return /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(t) ? Number(t) : NaN;
}

function rangeText(min, max, unit) {
  const f = (x) => String(x).replace('-', MINUS);
  return '[' + f(min) + ', ' + f(max) + ']' + (unit ? ' ' + unit : '');
}

/** Names every parameter message refers to, in the order they appear (first = the culprit). */
export function fieldsNamed(message, names) {
  const hits = [];
  for (const n of names) {
    const re = new RegExp('(^|[^A-Za-z0-9_])' + n.replace(/[.*+?^${}()|[\]\\]/g, '\\$&') + '(?![A-Za-z0-9_])');
    const m = re.exec(message);
    if (m) hits.push([m.index + m[1].length, n]);
  }
  hits.sort((a, b) => a[0] - b[0]);
  return hits.map((h) => h[1]);
}

/** Message of a thrown adapter error. */
export function errorText(e) {
  return String(e && e.message ? e.message : e);
}

/**
 * Reads the settings from a query string.
 * @param search location.search
 * @param ctx {defaults, ranges: {steer, kl, speed, amp, horizon} as {min, max, step, unit}, presets: [..],
 *             timeScales: [..], predictModes: [..], cameraModes: [..], paramSchema, optionSchema, paper (params),
 *             validateParams}
 * @returns {settings, messages} — `settings` holds only the keys the address set validly.
 */
export function parseQuery(search, ctx) {
  const q = new URLSearchParams(search);
  const settings = {};
  const messages = [];
  const d = ctx.defaults;
  const say = (text) => messages.push('URL: ' + text);
  // A key given twice: the first counts, for every key alike, and the address says so.
  for (const [key, n] of keyCounts(q)) {
    // An empty setting ("&&", "=1"): said once, below, not as a key given twice.
    if (n > 1 && key !== '') say(quote(key) + ' is given ' + n + ' times; using the first (' + quote(q.get(key)) + ')');
  }

  const number = (key, range, fallback) => {
    if (!q.has(key)) return undefined;
    const raw = q.get(key);
    const x = parseNumber(raw);
    if (!Number.isFinite(x)) {
      say(key + '=' + quote(raw) + ' is not a number in ' + rangeText(range.min, range.max, range.unit) + '; using ' + numText(fallback));
      return undefined;
    }
    if (x < range.min || x > range.max) {
      // Inside the wide range: say how to reach it.
      const wide = !settings.wide && ctx.wideRanges && ctx.wideRanges[key];
      const hint = wide && x >= wide.min && x <= wide.max ? ' (add wide=1 for ' + rangeText(wide.min, wide.max, wide.unit) + ')' : '';
      say(key + '=' + quote(raw) + ' is outside ' + rangeText(range.min, range.max, range.unit) + hint + '; using ' + numText(fallback));
      return undefined;
    }
    if (range.step > 0) {
      const snapped = +(Math.round((x - range.min) / range.step) * range.step + range.min).toFixed(6);
      if (Math.abs(snapped - x) > 1e-9) {
        say(key + '=' + quote(raw) + ' rounded to ' + numText(snapped) + ' (the control\'s step is ' + range.step + ')');
        return snapped;
      }
    }
    return x;
  };

  // A word from a list (a preset, the prediction's mode, the camera's).
  const oneOf = (key, values, fallback) => {
    if (!q.has(key)) return undefined;
    const raw = q.get(key);
    if (values.includes(raw)) return raw;
    say(key + '=' + quote(raw) + ' is not one of ' + values.join(', ') + '; using ' + fallback);
    return undefined;
  };

  // wide=1: the steering and speed sliders reach the model's hard limits (wide-range.js).
  let ranges = ctx.ranges;
  if (q.has('wide')) {
    const raw = q.get('wide').toLowerCase();
    if (raw === '1' || raw === 'true' || raw === 'on') {
      settings.wide = true;
      if (ctx.wideRanges) ranges = { ...ctx.ranges, ...ctx.wideRanges };
    } else if (raw !== '0' && raw !== 'false' && raw !== 'off') {
      say('wide=' + quote(q.get('wide')) + ' is not 1 or 0; the sliders keep their normal range');
    }
  }
  const steer = number('steer', ranges.steer, d.steer);
  if (steer !== undefined) settings.steer = steer;
  const kl = number('kl', ctx.ranges.kl, d.kl);
  if (kl !== undefined) settings.kl = kl;
  const speed = number('speed', ranges.speed, d.speed);
  if (speed !== undefined) settings.speed = speed;
  const amp = number('amp', ctx.ranges.amp, d.amp);
  if (amp !== undefined) settings.amp = amp;

  const preset = oneOf('preset', ctx.presets, d.preset);
  if (preset !== undefined) settings.preset = preset;
  // Under a preset the preset steers: a steer in the address would be dropped without a word.
  if (settings.preset && settings.preset !== 'manual' && settings.steer !== undefined) {
    say('steer=' + quote(q.get('steer')) + ' is not used with preset=' + settings.preset + ' (the preset steers, to amp); ignored');
    delete settings.steer;
  }
  // The predicted path: its mode (off, drag = while a slider moves, always) and horizon.
  const predict = oneOf('predict', ctx.predictModes, d.predict);
  if (predict !== undefined) settings.predict = predict;
  const horizon = number('horizon', ctx.ranges.horizon, d.horizon);
  if (horizon !== undefined) settings.horizon = horizon;
  // The top view's camera: following the car, or fitting the whole path (a panned or zoomed
  // view is the user's own, not a setting).
  const camera = oneOf('camera', ctx.cameraModes, d.camera);
  if (camera !== undefined) settings.camera = camera;
  if (q.has('timescale')) {
    const raw = q.get('timescale');
    const x = parseNumber(raw);
    if (ctx.timeScales.includes(x)) settings.timeScale = x;
    else say('timescale=' + quote(raw) + ' is not one of ' + ctx.timeScales.join(', ') + '; using ' + d.timeScale);
  }
  if (q.has('compare')) {
    const raw = q.get('compare').toLowerCase();
    if (raw === '1' || raw === 'true' || raw === 'on') settings.compare = true;
    else if (raw === '0' || raw === 'false' || raw === 'off') settings.compare = false;
    else say('compare=' + quote(q.get('compare')) + ' is not 1 or 0; compare mode stays off');
  }
  if (q.has('kls')) {
    const raw = q.get('kls');
    const parts = raw.split(',');
    if (parts.length < 3 || parts.length > 4) {
      say('kls=' + quote(raw) + ' must list 3 or 4 ratios; using ' + d.kls.map(numText).join(','));
    } else {
      const kls = [];
      parts.forEach((p, i) => {
        const x = parseNumber(p);
        const fallback = i < d.kls.length ? d.kls[i] : ctx.fourthKl;
        if (!Number.isFinite(x) || x < ctx.ranges.kl.min || x > ctx.ranges.kl.max) {
          say('kls entry ' + (i + 1) + ' = ' + quote(p) + ' is ' + (Number.isFinite(x) ? 'outside ' : 'not a number in ') + rangeText(ctx.ranges.kl.min, ctx.ranges.kl.max) +
            '; using ' + numText(fallback));
          kls.push(fallback);
        } else {
          kls.push(x);
        }
      });
      settings.kls = kls;
    }
  }
  if (q.has('vis')) {
    const raw = q.get('vis');
    const parts = raw.split(',');
    if (parts.length > 4 || parts.some((p) => p !== '0' && p !== '1')) {
      say('vis=' + quote(raw) + ' must be up to four 1s and 0s (shown / hidden); every car is shown');
    } else {
      settings.visible = parts.map((p) => p === '1');
    }
  }

  // Parameters: range and type per field first, then the whole set (cross-field rules).
  const specs = new Map(ctx.paramSchema.map((s) => [s.name, s]));
  const options = new Map(ctx.optionSchema.map((o) => [o.name, o]));
  const names = [...specs.keys(), ...options.keys()];
  const params = {};
  const rawOf = {};
  const read = new Set();
  for (const [key, raw] of q) {
    if (!key.startsWith('p.') || read.has(key)) continue;
    read.add(key);
    const name = key.slice(2);
    const spec = specs.get(name);
    const opt = options.get(name);
    if (!spec && !opt) {
      say(quote(key) + '=' + quote(raw) + ': unknown parameter \'' + quote(name) + '\'; ignored');
      continue;
    }
    if (spec) {
      const x = parseNumber(raw);
      const paper = numText(ctx.paper[name]);
      if (!Number.isFinite(x)) {
        say(key + '=' + quote(raw) + ': parameter ' + name + ' must be a number in ' +
          rangeText(spec.min, spec.max, spec.unit === '-' ? '' : spec.unit) + '; using the paper\'s ' + paper);
        continue;
      }
      if (x < spec.min || x > spec.max) {
        // As typed: numText would show 1e-300 as 0, inside the range it is said to be outside.
        say(key + '=' + quote(raw) + ': parameter ' + name + ' = ' + quote(raw.trim()) + ' is outside its allowed range ' +
          rangeText(spec.min, spec.max, spec.unit === '-' ? '' : spec.unit) + '; using the paper\'s ' + paper);
        continue;
      }
      params[name] = x;
    } else {
      if (!opt.values.includes(raw)) {
        say(key + '=' + quote(raw) + ': option ' + name + ' must be one of ' + opt.values.join(', ') + '; using ' + ctx.paper[name]);
        continue;
      }
      params[name] = raw;
    }
    rawOf[name] = raw;
  }
  for (let guard = 0; guard < 64 && Object.keys(params).length; guard++) {
    try {
      ctx.validateParams({ ...ctx.paper, ...params });
      break;
    } catch (e) {
      const msg = errorText(e);
      // Drop the field the message is about (or, if it names only unset fields, the last one set).
      const named = fieldsNamed(msg, names).filter((n) => n in params);
      const drop = named.length ? named[0] : Object.keys(params).pop();
      say('p.' + drop + '=' + quote(rawOf[drop]) + ': ' + msg + '; using the paper\'s ' + (typeof ctx.paper[drop] === 'number' ? numText(ctx.paper[drop]) : ctx.paper[drop]));
      delete params[drop];
    }
  }
  if (Object.keys(params).length) settings.params = params;

  const known = new Set(['steer', 'kl', 'speed', 'amp', 'preset', 'timescale', 'compare', 'kls', 'vis', 'wide', 'predict', 'horizon', 'camera']);
  for (const key of new Set(q.keys())) {
    if (key === '') say('an empty setting ("&&" or "=…" without a name) is in the address; ignored');
    else if (!known.has(key) && !key.startsWith('p.')) say(quote(key) + ' is not a setting of this page; ignored');
  }
  return { settings, messages };
}

/**
 * The query string ('' or '?…') of `s` (the page's full current settings), listing what differs
 * from `ctx.defaults` and the paper's parameters.
 */
export function buildQuery(s, ctx) {
  const d = ctx.defaults;
  const q = [];
  const put = (k, v) => q.push(k + '=' + encodeURIComponent(v).replace(/%2C/g, ','));
  if (s.preset === 'manual' && s.steer !== d.steer) put('steer', numText(s.steer));
  if (s.kl !== d.kl) put('kl', numText(s.kl));
  if (s.speed !== d.speed) put('speed', numText(s.speed));
  if (s.preset !== d.preset) put('preset', s.preset);
  if (s.amp !== d.amp) put('amp', numText(s.amp));
  if (s.timeScale !== d.timeScale) put('timescale', numText(s.timeScale));
  if (s.compare) put('compare', '1');
  if (s.wide) put('wide', '1');
  const klsDefault = s.kls.length === d.kls.length && s.kls.every((k, i) => k === d.kls[i]);
  if (!klsDefault) put('kls', s.kls.map(numText).join(','));
  const vis = s.visible.slice(0, s.kls.length);
  if (vis.some((x) => !x)) put('vis', vis.map((x) => (x ? '1' : '0')).join(','));
  if (s.predict !== d.predict) put('predict', s.predict);
  if (s.horizon !== d.horizon) put('horizon', numText(s.horizon));
  if (s.camera !== d.camera && ctx.cameraModes.includes(s.camera)) put('camera', s.camera);
  for (const spec of ctx.paramSchema) {
    const v = s.params[spec.name];
    // In full (shortest round-trip form): a link must rebuild the very car, the damped preset's
    // computed dampers included (6 decimals made it another car, and 1e-7 became 0).
    if (typeof v === 'number' && v !== ctx.paper[spec.name]) put('p.' + spec.name, String(v));
  }
  for (const o of ctx.optionSchema) {
    const v = s.params[o.name];
    if (typeof v === 'string' && v !== ctx.paper[o.name]) put('p.' + o.name, v);
  }
  return q.length ? '?' + q.join('&') : '';
}

/**
 * Calls `fn` before the address can be read or lost while a write may still be waiting: when the
 * window loses focus (a click into the address bar) and when the page is left (pagehide).
 */
export function beforeAddressRead(fn) {
  addEventListener('pagehide', fn);
  addEventListener('blur', fn);
}

/**
 * Rewrites the address (history.replaceState) with the latest query once the settings have been
 * still for `quietMs`, and at least every `maxWaitMs` while they keep changing (a long drag).
 * Each replaceState costs the page milliseconds (Chromium loads and renders the SVG favicon again
 * for it), so a dragged slider should not write four times a second. `flush()` writes at once
 * (copy link); `flushPending()` only if a change is waiting (beforeAddressRead). `written`
 * hears each write (page-links.js remembers it).
 */
export class AddressWriter {
  constructor(build, { quietMs = 300, maxWaitMs = 2000, written = () => {} } = {}) {
    this.build = build;
    this.written = written; // called with location.search after each write
    this.quietMs = quietMs;
    this.maxWaitMs = maxWaitMs;
    this.timer = 0;
    this.firstPending = 0;
  }

  /** Writes now if a change has not been written yet. */
  flushPending() {
    if (this.timer !== 0) this.flush();
  }

  schedule() {
    const now = performance.now();
    if (!this.timer) this.firstPending = now;
    else if (now - this.firstPending >= this.maxWaitMs) return; // overdue: written when this timer fires
    else clearTimeout(this.timer);
    // Then in the main thread's idle time between frames, not in front of one.
    this.timer = setTimeout(() => {
      if (typeof requestIdleCallback === 'function') requestIdleCallback(() => this.flush(), { timeout: 1000 });
      else this.flush();
    }, this.quietMs);
  }

  flush() {
    if (this.timer) clearTimeout(this.timer);
    this.timer = 0;
    let query;
    try {
      query = this.build();
    } catch (e) {
      console.warn('fourws: could not build the address:', e);
      return;
    }
    const url = location.pathname + query + location.hash;
    if (url !== location.pathname + location.search + location.hash) {
      try {
        history.replaceState(history.state, '', url);
      } catch (e) {
        console.warn('fourws: could not update the address:', e);
      }
    }
    this.written(location.search);
  }
}
