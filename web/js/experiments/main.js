// fourws experiments page: the paper's section-6 experiments (ramp, saw, half-saw steering for
// Kl = −0.3, 0, +0.3 and any added Kl), computed in a worker (engine.js), drawn as the
// catalog's figures (figures.js) with the catalog's notes.
//
// The settings live in the query string (?input=saw&speed=30&amp=2&preset=paper&kl=0.15,-0.5),
// so a view can be linked to. Every change recomputes, debounced; a result that a newer request
// replaced is dropped.

import { Engine } from './engine.js';
import { boot } from '../boot.js';
import { FigureView } from './figures.js';
// parseDecimal: plain decimals only (Number() took speed=0x14 as 20 m/s without a word).
import { beforeAddressRead, keyCounts, parseNumber as parseDecimal } from '../url-state.js';
import { acceptDecimalComma } from '../decimal-comma.js';
import { guardSliderTouch } from '../touch-guard.js';
import { rememberSettings, linkWithSettings } from '../page-links.js';

linkWithSettings('live', 'index.html'); // back to the live simulator as this tab left it

const DEBOUNCE_MS = { select: 50, slider: 220, number: 450 };
const CUSTOM_COLOURS = ['#6a4c93', '#2b9348', '#e36414', '#3a86ff', '#8d6e63'];
const MAX_KLS = 8; // the adapter's limit for one runExperiment
const SPEED = { min: 5, max: 40 };
const AMPLITUDE = { min: 0.1, max: 5 };
const KL_LIMIT = 1;
const MINUS = '−';
const SETTINGS = ['input', 'speed', 'amp', 'preset', 'kl', 'method']; // the keys of the page's address
/** The title of the notice that says a typed setting was corrected (as on the live page). */
const CORRECTED = 'A setting was corrected:';
const ADDRESS_NOTICES = 'Some settings in the address could not be used:';

/** An input's note with its steering angles at amplitude `a` instead of the catalog's A = 2°
 * (the note describes the input: "to 2° over 1 s", "0 → +2° → −2° → 0"). The results it reports
 * stay as checked at 2°, as the page's hint says. */
export function withAmplitude(note, a, catalogA = 2) {
  if (Math.abs(a - catalogA) < 1e-9) return note;
  const shown = num(a, 2);
  return note.replace(new RegExp('([+−]?)' + String(catalogA).replace('.', '\\.') + '°', 'g'), (m, sign) => sign + shown + '°');
}

function $(id) {
  const e = document.getElementById(id);
  if (!e) throw new Error('page element #' + id + ' is missing');
  return e;
}

function num(v, digits) {
  const s = (+v.toFixed(digits)).toString();
  return s.replace('-', MINUS);
}

function signedKl(kl) {
  if (Math.abs(kl) < 1e-12) return '0';
  return (kl > 0 ? '+' : MINUS) + String(+Math.abs(kl).toFixed(3));
}

function phase(kl) {
  return kl < -1e-12 ? 'negative phase' : kl > 1e-12 ? 'positive phase' : '2WS';
}

/** Settings from the query string, each checked; anything odd falls back to the default, and
 * `notices` says what was not used (as the simulator's address does). */
function settingsFromUrl(catalog) {
  const q = new URLSearchParams(location.search);
  const s = {
    input: catalog.inputs[0].id,
    speed: catalog.speedMps,
    amplitudeDeg: catalog.amplitudeDeg,
    preset: 'paper',
    custom: [],
    // 'dense' (the adapter's default: Dormand–Prince with dense output) or 'rk4' (?method=rk4:
    // RK4 at 1 ms, exactly what `fourws figures` computes; about 13 times slower).
    method: 'dense',
    notices: [],
  };
  const say = (text) => s.notices.push(text);
  const shown = (raw) => '"' + (raw.length > 40 ? raw.slice(0, 40) + '…' : raw) + '"';
  // A key given twice: the first counts (URLSearchParams.get), and the notice says so, as the
  // live page's does; a key the page does not know is named rather than dropped unseen.
  for (const [key, n] of keyCounts(q)) {
    if (!SETTINGS.includes(key)) say(`${shown(key)} is not a setting of this page (its settings: ${SETTINGS.join(', ')}); ignored`);
    else if (n > 1) say(`${key} is given ${n} times; using the first (${shown(q.get(key))})`);
  }
  const choice = (key, options, fallback) => {
    if (!q.has(key)) return fallback;
    const raw = q.get(key);
    if (options.includes(raw)) return raw;
    say(`${key}=${shown(raw)} is not one of ${options.join(', ')}; using ${fallback}`);
    return fallback;
  };
  const number = (key, range, unit, fallback) => {
    if (!q.has(key)) return fallback;
    const raw = q.get(key);
    const x = parseDecimal(raw);
    if (Number.isFinite(x) && x >= range.min && x <= range.max) return x;
    say(`${key}=${shown(raw)} is not a number from ${range.min} to ${range.max}${unit === '°' ? '' : ' '}${unit}; using ${num(fallback, 2)}`);
    return fallback;
  };
  s.method = choice('method', ['dense', 'rk4'], 'dense');
  s.input = choice('input', catalog.inputs.map((i) => i.id), s.input);
  const speed = number('speed', SPEED, 'm/s', s.speed);
  s.speed = Math.round(speed);
  if (s.speed !== speed) say(`speed=${shown(q.get('speed'))} rounded to ${s.speed} m/s (the speeds are whole m/s)`);
  const amp = number('amp', AMPLITUDE, '°', s.amplitudeDeg);
  s.amplitudeDeg = +amp.toFixed(2);
  if (s.amplitudeDeg !== amp) {
    say(`amp=${shown(q.get('amp'))} rounded to ${num(s.amplitudeDeg, 2)}° ` +
      `(amplitudes from ${AMPLITUDE.min} to ${AMPLITUDE.max}° are kept to two decimals)`);
  }
  s.preset = choice('preset', ['paper', 'damped'], 'paper');
  for (const part of (q.get('kl') || '').split(',')) {
    if (part.trim() === '') continue;
    const x = parseDecimal(part);
    const kl = +x.toFixed(3); // as kept: compared as kept, so no ratio comes in twice
    if (!Number.isFinite(kl) || Math.abs(kl) > KL_LIMIT) {
      say(`kl entry ${shown(part)} is not a ratio from −${KL_LIMIT} to ${KL_LIMIT}; left out`);
      continue;
    }
    const all = catalog.kls.map((k) => k.kl).concat(s.custom);
    if (all.some((k) => Math.abs(k - kl) < 1e-9)) {
      // Rounded onto a ratio already compared: the one asked for is not drawn, so say so. A
      // difference below 1e-6 (0.9999999 beside 1) is how a program writes that same ratio.
      if (Math.abs(x - kl) >= 1e-6) {
        say(`kl entry ${shown(part)} rounded to ${num(kl, 3)} (three decimals), which is already compared`);
      }
      continue;
    }
    if (all.length >= MAX_KLS) {
      say(`kl: at most ${MAX_KLS} ratios are compared; ${shown(part)} and any after it left out`);
      break;
    }
    if (kl !== x) say(`kl entry ${shown(part)} rounded to ${num(kl, 3)} (three decimals)`);
    s.custom.push(kl);
  }
  return s;
}

function start(engine, uPlot) {
  acceptDecimalComma();
  const catalog = engine.catalog;
  const channelIndex = new Map(engine.channels.map((c, i) => [c.name, i]));
  const nch = engine.channels.length;
  for (const f of catalog.figures) {
    for (const ch of [f.x.channel, f.y.channel, f.reference && f.reference.channel]) {
      if (ch && !channelIndex.has(ch)) throw new Error('the model has no channel ' + ch + ' (figure ' + f.id + ')');
    }
  }

  const ui = {
    input: $('exp-input'),
    speed: $('exp-speed'),
    speedValue: $('exp-speed-value'),
    speedQuick: [...document.querySelectorAll('[data-speed]')],
    amplitude: $('exp-amplitude'),
    preset: $('exp-preset'),
    klCustom: $('exp-kl-custom'),
    klAdd: $('exp-kl-add'),
    klList: $('exp-kl-list'),
    klMsg: $('exp-kl-msg'),
    status: $('exp-status'),
    timing: $('exp-timing'),
    progress: $('exp-progress-bar'),
    figures: $('exp-figures'),
    banner: $('exp-banner'),
    bannerTitle: $('exp-banner-title'),
    bannerDetail: $('exp-banner-detail'),
  };

  // The input selector follows the catalog.
  ui.input.replaceChildren(...catalog.inputs.map((inp) => {
    const o = document.createElement('option');
    o.value = inp.id;
    o.textContent = inp.title + ' (' + inp.paper + ')';
    return o;
  }));

  const state = settingsFromUrl(catalog);
  function showNotices(messages, title = ADDRESS_NOTICES) {
    $('exp-notice-title').textContent = title;
    $('exp-notice-list').replaceChildren(...messages.map((m) => {
      const li = document.createElement('li');
      li.textContent = m; // never HTML: the address is untrusted
      return li;
    }));
    $('exp-notices').hidden = messages.length === 0;
  }
  showNotices(state.notices);
  $('exp-notices-close').addEventListener('click', () => {
    $('exp-notices').hidden = true;
    ui.input.focus(); // the notice's button is gone: on to the first control, not the page's body
  });
  const views = catalog.figures.map((f) => new FigureView(uPlot, f, ui.figures));
  let last = null; // {job, out, figures: Map id -> {series, reference}}
  let timer = 0;
  let urlPending = false; // a change whose address waits for the settings to settle
  beforeAddressRead(() => {
    if (urlPending) syncUrl();
  });

  function klItems() {
    const base = catalog.kls.map((k) => ({ kl: k.kl, label: k.label, colour: k.colour, custom: false }));
    const added = state.custom.map((kl, i) => ({
      kl,
      label: 'Kl = ' + signedKl(kl) + ' (' + phase(kl) + ', added)',
      colour: CUSTOM_COLOURS[i % CUSTOM_COLOURS.length],
      custom: true,
    }));
    return base.concat(added);
  }

  // ---------- controls ----------
  function showControls() {
    ui.input.value = state.input;
    ui.speed.value = String(state.speed);
    ui.speedValue.textContent = state.speed + ' m/s';
    ui.speed.setAttribute('aria-valuetext', state.speed + ' metres per second');
    for (const b of ui.speedQuick) b.setAttribute('aria-pressed', String(Number(b.dataset.speed) === state.speed));
    ui.amplitude.value = String(state.amplitudeDeg);
    ui.preset.value = state.preset;
    const full = klItems().length >= MAX_KLS;
    ui.klAdd.disabled = full;
    ui.klCustom.disabled = full;
  }

  function renderKlList() {
    ui.klList.replaceChildren(...klItems().map((it, i) => {
      const li = document.createElement('li');
      li.className = 'exp-kl-chip' + (it.custom ? ' is-custom' : '');
      const sw = document.createElement('span');
      sw.className = 'exp-kl-swatch';
      sw.setAttribute('aria-hidden', 'true');
      sw.style.backgroundColor = it.colour;
      const label = document.createElement('span');
      label.textContent = it.label;
      li.append(sw, label);
      if (it.custom) {
        const rm = document.createElement('button');
        rm.type = 'button';
        rm.className = 'exp-kl-remove';
        rm.textContent = '×';
        rm.setAttribute('aria-label', 'Remove ' + it.label);
        rm.title = 'Remove this Kl';
        rm.setAttribute('data-testid', 'exp-kl-remove');
        rm.addEventListener('click', () => {
          state.custom.splice(i - catalog.kls.length, 1);
          ui.klMsg.textContent = 'Removed ' + it.label + '.';
          changed(DEBOUNCE_MS.select);
          ui.klCustom.focus();
        });
        li.append(rm);
      }
      return li;
    }));
  }

  function addKl() {
    const raw = ui.klCustom.value.trim().replace(MINUS, '-');
    const kl = +Number(raw).toFixed(3); // as kept: the set is checked for it as it will be
    const items = klItems();
    let msg = '';
    if (raw === '' || !Number.isFinite(kl)) msg = 'Type a number between −1 and 1.';
    else if (Math.abs(kl) > KL_LIMIT) msg = 'Kl must lie between −1 and 1 (the model\'s range).';
    else if (items.some((k) => Math.abs(k.kl - kl) < 1e-9)) msg = 'Kl = ' + signedKl(kl) + ' is already in the set.';
    else if (items.length >= MAX_KLS) msg = 'At most ' + MAX_KLS + ' ratios at once: remove one first.';
    ui.klMsg.classList.toggle('is-error', msg !== '');
    ui.klCustom.setAttribute('aria-invalid', String(msg !== ''));
    if (msg) {
      ui.klMsg.textContent = msg;
      return;
    }
    state.custom.push(kl);
    const rounded = kl !== Number(raw) ? ' (to three decimals)' : '';
    ui.klMsg.textContent = 'Added Kl = ' + signedKl(kl) + rounded + '.';
    changed(DEBOUNCE_MS.select);
  }

  ui.input.addEventListener('change', () => {
    state.input = ui.input.value;
    changed(DEBOUNCE_MS.select);
  });
  guardSliderTouch(ui.speed); // a swipe up the page that lands on the slider leaves the speed alone
  ui.speed.addEventListener('input', () => {
    state.speed = Math.round(Number(ui.speed.value));
    changed(DEBOUNCE_MS.slider);
  });
  for (const b of ui.speedQuick) {
    b.addEventListener('click', () => {
      state.speed = Number(b.dataset.speed);
      changed(DEBOUNCE_MS.select);
    });
  }
  const setAmplitude = (a, delay, opts) => {
    if (a === state.amplitudeDeg) return;
    state.amplitudeDeg = a;
    changed(delay, opts);
  };
  // While typing: a value in range counts at once (rounded as the model takes it); anything
  // else waits for the field's change, which corrects it and says so.
  let amplitudeKept = state.amplitudeDeg; // as last settled: what a field left unreadable goes back to
  ui.amplitude.addEventListener('input', () => {
    const v = parseDecimal(ui.amplitude.value);
    if (v >= AMPLITUDE.min && v <= AMPLITUDE.max) setAmplitude(+v.toFixed(2), DEBOUNCE_MS.number, { keepAmplitudeField: true });
  });
  // Done typing: the field shows the amplitude in force, and a correction is named with the range
  // (the field put back "abc", clamped 100 to 5 and showed 2.345 for 2.35, all without a word).
  ui.amplitude.addEventListener('change', () => {
    const text = ui.amplitude.value.trim();
    const typed = (text.length > 40 ? text.slice(0, 40) + '…' : text).replace(/^-/, MINUS);
    const v = parseDecimal(text);
    const range = `${AMPLITUDE.min} to ${AMPLITUDE.max}°`;
    let a, msg = null;
    if (Number.isNaN(v)) {
      // (Chromium's field reads "abc" and 1e999 alike as empty: its value is all there is to see.)
      a = amplitudeKept;
      msg = `Amplitude: not a number from ${range}; kept ${num(a, 2)}°.`;
    } else if (v < AMPLITUDE.min || v > AMPLITUDE.max) {
      a = v < AMPLITUDE.min ? AMPLITUDE.min : AMPLITUDE.max;
      msg = `Amplitude ${typed}° is outside ${range}: set to ${a}°.`;
    } else {
      a = +v.toFixed(2);
      if (a !== v) msg = `Amplitude ${typed}° rounded to ${a}° (${range}, to two decimals).`;
    }
    ui.amplitude.value = String(a); // as the model reads it ("010" shows as 10)
    amplitudeKept = a;
    if (msg) showNotices([msg], CORRECTED);
    // A good value: an earlier correction is old news.
    else if (!$('exp-notices').hidden && $('exp-notice-title').textContent === CORRECTED) showNotices([]);
    setAmplitude(a, DEBOUNCE_MS.select);
  });
  ui.preset.addEventListener('change', () => {
    state.preset = ui.preset.value === 'damped' ? 'damped' : 'paper';
    changed(DEBOUNCE_MS.select);
  });
  ui.klAdd.addEventListener('click', addKl);
  ui.klCustom.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      addKl();
    }
  });

  // ---------- text ----------
  function inputIndex() {
    return Math.max(0, catalog.inputs.findIndex((i) => i.id === state.input));
  }

  function context() {
    const inp = catalog.inputs[inputIndex()];
    return `${inp.title}, ${state.speed} m/s, A = ${num(state.amplitudeDeg, 2)}°, ${state.preset} car`;
  }

  function showText() {
    const inp = catalog.inputs[inputIndex()];
    $('exp-input-title').textContent = inp.title;
    $('exp-input-paper').textContent = '· paper ' + inp.paper;
    $('exp-input-note').textContent = withAmplitude(inp.note, state.amplitudeDeg, catalog.amplitudeDeg);
    const rk4 = `RK4 at ${num(catalog.dtS * 1000, 3)} ms`;
    const dense = catalog.pageMethod && state.method !== 'rk4';
    const cli = document.createElement('code'); // the command, as a command (not in backticks)
    cli.textContent = 'fourws figures';
    $('exp-setup').replaceChildren(
      `Each car starts straight at ${state.speed} m/s, which is then held; the front wheels follow the input with ` +
        `amplitude A = ${num(state.amplitudeDeg, 2)}°; ${num(catalog.durationS, 1)} s simulated with ` +
        (dense ? `${catalog.pageMethod} (its curves agree with ${rk4}, as ` : rk4),
      ...(dense ? [cli, ' draws them, within 1e-6 of the peak yaw rate)'] : []),
      `, one point drawn every ${num(catalog.dtS * catalog.plotEvery * 1000, 3)} ms.`,
    );
    // On paper the settings' controls are not printed: this line, shown only there, says what they were.
    $('exp-print-settings').textContent = `Settings: ${inp.title.toLowerCase()}, ${state.speed} m/s, amplitude ` +
      `A = ${num(state.amplitudeDeg, 2)}°, car: ${ui.preset.selectedOptions[0]?.textContent ?? state.preset}.`;
    const checked = $('exp-checked');
    const standard = state.preset === 'paper' && Math.abs(state.amplitudeDeg - catalog.amplitudeDeg) < 1e-9;
    let hint = '';
    if (!standard || ![10, 20, 30].includes(state.speed)) {
      hint = `The notes below were checked with: ${catalog.notesCheckedFor || 'the paper preset at 20 m/s'}. ` +
        'With these settings the figures still show the model, but the notes may not apply.';
      // As fourws figures says it: the notes speak of the paper's undamped body.
      if (state.preset === 'damped') {
        hint += ' With the damped car, the remarks on undamped roll and pitch (ringing on, loops that do not shrink) do not apply: its body settles.';
      }
    } else if (state.speed !== catalog.speedMps) {
      hint = `The orderings in the notes hold at ${state.speed} m/s too; their numbers are for ${catalog.speedMps} m/s.`;
    }
    checked.textContent = hint;
    checked.hidden = hint === '';
    const idx = inputIndex();
    for (const v of views) v.setNote(idx);
    document.title = `fourws: ${inp.title.toLowerCase()}, 2WS and 4WS compared`;
  }

  function syncUrl() {
    urlPending = false;
    const q = new URLSearchParams();
    q.set('input', state.input);
    q.set('speed', String(state.speed));
    q.set('amp', String(state.amplitudeDeg));
    q.set('preset', state.preset);
    if (state.custom.length) q.set('kl', state.custom.join(','));
    if (state.method === 'rk4') q.set('method', 'rk4');
    try {
      // Commas as typed (a link to read and edit by hand; a comma needs no escape in a query).
      history.replaceState(null, '', '?' + q.toString().replace(/%2C/g, ','));
    } catch (e) {
      // file:// or a sandboxed frame: the settings just stay out of the address bar.
    }
    rememberSettings('experiments', location.search);
  }

  // ---------- status ----------
  function setStatus(kind, text, detail) {
    ui.status.dataset.state = kind;
    ui.status.textContent = text;
    ui.timing.textContent = detail || '';
    const busy = kind === 'computing';
    // The one live region: its result, not "computing…" and each "2 of 3 runs done" (a change of
    // speed was read out 6 to 10 times, twice over by two nested live regions).
    if (!busy) {
      const what = kind === 'ready' ? 'Figures ready' : kind === 'error' ? 'The figures could not be computed' : text;
      $('exp-announce').textContent = what + (detail ? ': ' + detail : '');
    }
    ui.figures.classList.toggle('is-stale', busy && last !== null);
    ui.figures.setAttribute('aria-busy', String(busy));
    if (!busy) ui.progress.style.width = '0%';
  }

  function banner(title, detail) {
    ui.banner.hidden = !title;
    ui.bannerTitle.textContent = title || '';
    ui.bannerDetail.textContent = detail || '';
  }

  // ---------- computing ----------
  function changed(delay, opts = {}) {
    if (!opts.keepAmplitudeField) showControls();
    else {
      // Typing in the amplitude field: leave what is being typed alone.
      const a = ui.amplitude.value;
      showControls();
      ui.amplitude.value = a;
    }
    renderKlList();
    showText();
    urlPending = true;
    setStatus('computing', 'computing…', 'waiting for the settings to settle');
    engine.cancel(); // what it computes is stale now: free the worker for the new settings
    clearTimeout(timer);
    timer = setTimeout(() => {
      syncUrl(); // once the settings settle: each replaceState makes Chromium render the favicon again
      compute();
    }, delay);
  }

  function compute() {
    const kls = klItems();
    const job = {
      input: state.input,
      kls: kls.map((k) => k.kl),
      speed: state.speed,
      amplitudeDeg: state.amplitudeDeg,
      preset: state.preset,
      durationS: catalog.durationS,
      dtS: catalog.dtS,
      every: catalog.plotEvery,
      method: state.method,
    };
    const where = engine.mode === 'worker' ? 'in a worker' : 'on the page';
    setStatus('computing', 'computing…', `${job.kls.length} runs × ${num(job.durationS, 1)} s, ${where}`);
    ui.progress.style.width = '4%';
    const t0 = performance.now();
    engine
      .run(job, (done, total) => {
        ui.progress.style.width = Math.round((100 * done) / total) + '%';
        ui.timing.textContent = `${done} of ${total} runs done ${where}`;
      })
      .then((out) => {
        if (out === null) return; // a newer request replaced this one
        render(job, kls, out, performance.now() - t0);
      })
      .catch((e) => {
        console.warn('fourws: the experiment failed:', e);
        setStatus('error', 'error', String(e && e.message ? e.message : e));
        banner('The experiment could not be computed.', String(e && e.message ? e.message : e));
      });
  }

  function render(job, kls, out, wallMs) {
    const t0 = performance.now();
    const perCar = out.perCar;
    const samples = perCar / nch;
    const ran = out.ran.map((i) => kls[i]);
    const figures = new Map();
    const column = (car, channel, scale) => {
      const c = channelIndex.get(channel);
      const a = new Float64Array(samples);
      const off = car * perCar + c;
      for (let i = 0; i < samples; i++) a[i] = out.data[off + i * nch] * scale;
      return a;
    };
    const ctx = context();
    const stem = `fourws-${job.input}-${job.speed}mps`;
    const refCar = Math.max(0, ran.findIndex((k) => Math.abs(k.kl) < 1e-12));
    views.forEach((view) => {
      const f = view.fig;
      const series = ran.map((k, car) => ({
        kl: k.kl,
        label: k.label,
        colour: k.colour,
        x: column(car, f.x.channel, f.x.scale),
        y: column(car, f.y.channel, f.y.scale),
      }));
      const reference = f.reference && ran.length
        ? { label: f.reference.label, colour: catalog.referenceColour, y: column(refCar, f.reference.channel, f.y.scale) }
        : null;
      figures.set(f.id, { series, reference });
      view.fileName = `${stem}-${f.id}.png`;
      view.draw(series, reference, ctx, f.x.channel === 't' ? [0, job.durationS] : null);
    });
    last = { job, out, figures };
    const drawMs = performance.now() - t0;
    ui.status.dataset.ms = String(Math.round(out.ms));
    ui.status.dataset.drawMs = String(Math.round(drawMs));
    ui.status.dataset.mode = engine.mode;
    const where = engine.mode === 'worker' ? 'in a worker' : 'on the page';
    setStatus('ready', 'ready',
      `${ran.length} runs × ${num(job.durationS, 1)} s: computed in ${Math.round(out.ms)} ms ${where}, drawn in ${Math.round(drawMs)} ms`);
    ui.figures.dataset.input = job.input;
    if (out.failed.length) {
      banner('Some runs left the model\'s range.',
        out.failed.map((f) => `Kl = ${signedKl(f.kl)}: ${f.message}`).join(' · ') + ' Their curves are not drawn.');
    } else {
      banner('');
    }
  }

  // ---------- layout ----------
  let resizeQueued = false;
  new ResizeObserver(() => {
    if (resizeQueued) return;
    resizeQueued = true;
    requestAnimationFrame(() => {
      resizeQueued = false;
      for (const v of views) v.resize();
    });
  }).observe(ui.figures);

  // A printed page has no "open" to press: the explanations closed on screen print open, and close again after.
  let openedForPrint = [];
  addEventListener('beforeprint', () => {
    openedForPrint = [...document.querySelectorAll('details:not([open])')];
    for (const d of openedForPrint) d.open = true;
  });
  addEventListener('afterprint', () => {
    for (const d of openedForPrint) d.open = false;
    openedForPrint = [];
  });

  for (const c of [ui.input, ui.speed, ui.amplitude, ui.preset, ui.klCustom, ui.klAdd, ...ui.speedQuick]) c.disabled = false;
  $('exp-version').textContent = engine.version ? 'fourws ' + engine.version : '';

  // For tests and for the curious: the catalog, the settings and the data of every figure.
  window.fourwsExperiments = Object.freeze({
    catalog,
    mode: engine.mode,
    stats: engine.stats,
    get state() {
      return JSON.parse(JSON.stringify(state));
    },
    /** The run in progress, {input, done, total} (cars done of total), or null. */
    get computing() {
      return engine.computing;
    },
    get job() {
      return last ? { ...last.job, kls: [...last.job.kls] } : null;
    },
    /** {series: [{kl, label, colour, x: number[], y: number[]}], reference: {label, colour, y} | null} */
    figure(id) {
      const f = last && last.figures.get(id);
      if (!f) return null;
      return {
        series: f.series.map((s) => ({ kl: s.kl, label: s.label, colour: s.colour, x: [...s.x], y: [...s.y] })),
        reference: f.reference ? { label: f.reference.label, colour: f.reference.colour, y: [...f.reference.y] } : null,
      };
    },
    /** Where figure `id` draws the data point (x, y): CSS px from the plot area's top left, or null. */
    drawnAt(id, x, y) {
      const v = views.find((view) => view.fig.id === id);
      if (!v || !v.plot) return null;
      return { left: v.plot.valToPos(x, 'x'), top: v.plot.valToPos(y, 'y') };
    },
  });

  changed(0);
}

boot({
  what: 'The experiments',
  load: () => Engine.start(),
  start,
  hint: 'The live simulator may still work: see the link at the top of the page.',
  bodyClass: 'exp-unavailable',
  onError: () => {
    const status = $('exp-status');
    status.textContent = 'unavailable';
    status.dataset.state = 'error';
  },
});
