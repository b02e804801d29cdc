// fourws page: loads the wasm model, builds the controls, and runs the frame loop.
//
// Per frame: one call into wasm, `advance(wallDt × timeScale)`; the samples it wrote are read from
// wasm memory (sim-bridge.js) into the path ring buffers, the plot buffers and the run history;
// then the top view (drawn in a worker: top-view-host.js), the plots (at most once per frame, only
// if changed) and the readouts are redrawn. The vehicles' status codes are read from wasm memory
// too (no call).
//
// Single mode drives one car with the Kl slider; compare mode (compare.js) up to four, each with
// its own Kl and colour. Every setting that differs from its default is mirrored in the address
// (url-state.js); the parameter panel (params-panel.js) and the exports (export.js) are rare paths.

import { loadSimulator } from './sim-bridge.js';
import { boot } from './boot.js';
import { buildSliders } from './sliders.js';
import { Trail } from './trail.js';
import { TopViewHost } from './top-view-host.js';
import { PlotBuffer } from './plots.js';
import { PlotsHost } from './plots-host.js';
import { cssVar } from './offscreen.js';
import { Readouts } from './readouts.js';
import { Controls } from './controls.js';
import { StatusBanner, BEYOND, GRIP, gripText } from './status-banner.js';
import { DEG_PER_RAD, G, fixed, signed } from './format.js';
import { CompareReadouts, beyondRange, boundOf } from './readouts.js';
import { CompareBar } from './compare.js';
import { RunHistory, csvPartsOf } from './history.js';
import { ParamsPanel } from './params-panel.js';
import { WideRange } from './wide-range.js';
import { makeFastForward } from './fast-forward.js';
import { FrameStats } from './frame-stats.js';
import { setLiveText } from './live-text.js';
import { Prediction, DT_S, HORIZON_S, HORIZON_MIN_S, HORIZON_MAX_S } from './prediction.js';
import { compactLayout } from './compact-layout.js';
import { parseQuery, buildQuery, AddressWriter, beforeAddressRead, errorText } from './url-state.js';
import { rememberSettings, linkWithSettings } from './page-links.js';
import { download, composePng, scenarioConfig, fileNum } from './export.js';
import { acceptDecimalComma } from './decimal-comma.js';
import {
  MAX_VEHICLES, DEFAULT_KLS, vehicleColours, klLabel, numText, fourthKl, fourthKlNote,
} from './vehicles.js';

const PLOT_WINDOW_S = 20;
const MAX_WALL_DT_S = 0.1; // a stalled frame or a background tab does not jump the simulation
const STEP_DT_S = 1 / 60; // one frame's worth, for the Step button
const SPEED_NOTE_EVERY_FRAMES = 6;
const READOUT_EVERY_FRAMES = 3; // 20 Hz: legible numbers
const STEER_PROMPT = 'Drag the slider to steer: the car turns, and the readouts and plots follow.';
/** What a car short of a spin cannot do (readouts.js PLAUSIBLE), checked after the speed. */
const PAST_A_CAR = ['r', 'ay', 'phi'];
const GRIP_G = 1; // |ay| in g past which the page says a road tyre could not hold the turn

function $(id) {
  return document.getElementById(id);
}

linkWithSettings('experiments', 'experiments.html'); // to the experiments as this tab left them

/** The title of the notice that says a typed setting was corrected. */
const CORRECTED = 'A setting was corrected:';

function start(bridge) {
  acceptDecimalComma();
  // First, so that the top view is measured in the layout it will have.
  compactLayout({
    elements: { transport: document.querySelector('.transport'), sliders: $('sliders'), toolbar: $('toolbar') },
    column: document.querySelector('.side-pane'), layout: document.querySelector('.layout'),
  });
  const ch = bridge.ch;
  const api = bridge.api;
  const paper = { ...bridge.params };
  const geometryOf = (p) => ({ a: p.a_m, b: p.b_m, track: p.track_m, wheelRadius: p.wheel_radius_m });
  const colours = vehicleColours();

  const state = {
    running: false,
    steeredByHand: false, // the steering slider moved by the user: its first-load prompt is gone
    timeScale: 1,
    preset: 'manual',
    frame: 0,
    readoutsDue: true,
    crashed: false,
    autoPausedFor: new Set(), // what paused the run since it was last ok (see checkStatus)
    compare: false,
    n: DEFAULT_KLS.length, // cars in compare mode: 3, or 4 with the 4th added
    kls: [...DEFAULT_KLS, fourthKl(paper, 20)],
    shown: [true, true, true, true],
    statusVehicle: -1,
    statusKl: NaN, // the Kl of the car the banner names, as it named it
    statusWhy: 0, // what the banner's state is about: its code (× 10 + the car for spun and stopped), or for BEYOND 'car' or 'speed'
    seenStatus: new Array(MAX_VEHICLES).fill(0), // each car's status at the last check
  };
  const activeN = () => (state.compare ? state.n : 1);

  const banner = new StatusBanner($('status-banner'), $('status-title'), $('status-detail'));
  const trails = [];
  for (let v = 0; v < MAX_VEHICLES; v++) trails.push(new Trail());
  // The top view: drawn in a worker where the browser can (top-view-host.js), else on the page.
  const view = new TopViewHost($('top-view'), trails, geometryOf(paper), colours, {
    legend: document.querySelector('.view-legend'), hint: document.querySelector('.view-hint'),
  });
  const readouts = new Readouts($('readouts'));
  const compareReadouts = new CompareReadouts($('compare-readouts'), MAX_VEHICLES);
  const sampleDt = bridge.sampleEvery * 0.001;
  const plotBuffer = new PlotBuffer(PLOT_WINDOW_S, sampleDt, MAX_VEHICLES);
  const history = new RunHistory(bridge.nch, sampleDt);
  history.setVehicles(1);
  const rootStyle = getComputedStyle(document.documentElement);
  const plotColours = {
    yaw: cssVar(rootStyle, '--yaw', view.colours.vel),
    ay: cssVar(rootStyle, '--ay', '#ff9f5a'),
    vehicles: colours,
  };
  // The plots: drawn in a worker where the browser can (plots-host.js), else on the page.
  const plots = new PlotsHost($('plot-yaw'), $('plot-ay'), plotBuffer, plotColours);
  const simTime = document.querySelector('[data-testid="sim-time"]');
  const simTimeText = $('sim-time-text');
  const yawNow = $('plot-yaw-now');
  const ayNow = $('plot-ay-now');
  const legendRear = $('legend-rear');
  const legendRearText = $('legend-rear-text');
  const viewLegend = [...document.querySelectorAll('.view-legend .legend-veh')];
  const plotLegend = [...document.querySelectorAll('#plot-legend .legend-veh')];

  const sliders = buildSliders($('sliders'), bridge, {
    steer: (deg) => {
      if (state.preset !== 'manual') setPreset('manual');
      guard(() => bridge.setSteerDeg(deg));
      if (!state.steeredByHand) {
        state.steeredByHand = true; // the prompt has done its work: not shown again (nor relaid out while dragged)
        showSteerNote();
      }
      showModelNow();
      changed();
    },
    steerGrab: () => {
      if (state.preset !== 'manual') setPreset('manual');
    },
    kl: (kl) => {
      if (!state.compare) guard(() => bridge.setKl(kl, 0));
      showPhase(kl);
      showModelNow();
      changed();
    },
    speed: (mps) => {
      guard(() => bridge.setSpeedTarget(mps));
      showModelNow();
      compareBar.show(state.compare, state.n, state.kls, state.shown, addTitle());
      changed();
    },
  });

  const wide = new WideRange($('sliders'), bridge, sliders, () => changed());

  const controls = new Controls(bridge, {
    play: (on) => setRunning(on),
    step: () => {
      if (state.running) setRunning(false);
      simulate(STEP_DT_S * state.timeScale);
      state.readoutsDue = true;
    },
    reset: () => reset(),
    timeScale: (x) => {
      if (Number.isFinite(x) && x > 0) state.timeScale = x;
      changed();
    },
    preset: (name) => setPreset(name),
    notice: (text) => {
      if (text) showNotices([text], CORRECTED);
      else if (!$('notices').hidden && $('notice-title').textContent === CORRECTED) showNotices([], CORRECTED);
    },
    cameraMode: (mode) => view.camera.setMode(mode),
    zoom: (f) => view.camera.zoomBy(f),
  });
  view.camera.onModeChange = (mode) => {
    controls.showCameraMode(mode);
    changed(); // the address keeps follow or fit
  };
  controls.amplitude.addEventListener('change', () => changed());

  const compareBar = new CompareBar($('toolbar'), bridge.input('kl'), {
    toggle: (on) => {
      state.compare = on;
      applyVehicles();
      changed();
    },
    kl: (v, kl) => {
      state.kls[v] = kl;
      if (state.compare && v < bridge.nveh) guard(() => bridge.setKl(kl, v));
      showVehicles();
      changed();
      if (!state.running) checkStatus(); // the banner names the car with its Kl; paused, no frame would
    },
    visible: (v, on) => {
      state.shown[v] = on;
      showVehicles();
      changed();
      if (!state.running) checkStatus();
    },
    add: () => {
      state.kls[MAX_VEHICLES - 1] = fourthKl(bridge.params, sliders.speed.value);
      state.shown[MAX_VEHICLES - 1] = true;
      state.n = MAX_VEHICLES;
      applyVehicles();
      changed();
    },
    remove: () => {
      state.n = DEFAULT_KLS.length;
      applyVehicles();
      changed();
    },
  });
  const addTitle = () => 'Add a 4th car at Kl = ' + numText(fourthKl(bridge.params, sliders.speed.value)) + ', the ' +
    fourthKlNote(bridge.params, sliders.speed.value) + ' (restarts the run)';

  const panel = new ParamsPanel($('params-panel'), $('params-open'), api, {
    apply: (params) => {
      bridge.setParams(params); // throws (naming the field) on refusal: nothing changes
      view.setGeometry(geometryOf(params));
      state.readoutsDue = true;
      updateScenarioCli();
      changed();
    },
    save: (text, name) => download(new Blob([text], { type: 'application/json' }), name),
  });

  function guard(fn) {
    try {
      fn();
      return true;
    } catch (e) {
      console.warn('fourws:', e);
      banner.error('The model refused an input.', errorText(e));
      return false;
    }
  }

  function showPhase(kl) {
    legendRear.classList.toggle('is-neg', kl < -1e-9);
    legendRear.classList.toggle('is-pos', kl > 1e-9);
    setLiveText(legendRearText, kl < -1e-9 ? '(opposite phase)' : kl > 1e-9 ? '(same phase)' : '(2WS: fixed)');
    view.dirty = true;
  }

  /** Shows the cars' legend entries, visibility and colours everywhere (rare path). */
  function showVehicles() {
    const n = activeN();
    const shown = state.shown.map((x, v) => state.compare ? v < n && x : v === 0);
    plots.configure(shown, state.compare);
    compareReadouts.configure(state.compare ? n : 1, state.shown);
    compareBar.show(state.compare, state.n, state.kls, state.shown, addTitle());
    document.body.classList.toggle('is-compare', state.compare);
    $('readouts').hidden = state.compare;
    $('compare-readouts').hidden = !state.compare;
    $('plot-legend').hidden = !state.compare;
    $('legend-trail').hidden = state.compare;
    $('legend-ahead').classList.toggle('in-compare', state.compare); // dashed in the cars' colours
    $('legend-rear-item').hidden = state.compare;
    for (const items of [viewLegend, plotLegend]) {
      items.forEach((li, v) => {
        li.hidden = !state.compare || v >= n || !state.shown[v];
        li.querySelector('.legend-veh-text').textContent = 'Car ' + (v + 1) + ' · ' + klLabel(state.kls[v]);
      });
    }
    view.configure(state.compare, n, state.shown); // after the legend: the close-up keeps below it
    sliders.kl.enable(!state.compare && !state.crashed);
    sliders.kl.root.classList.toggle('is-parked', state.compare);
    sliders.kl.note(state.compare ? 'Compare mode: each car has its own Kl, in the bar below.' : '');
    const field = $('scenario-vehicle-field');
    field.hidden = !state.compare;
    const sel = $('scenario-vehicle');
    const want = state.compare ? n : 0;
    while (sel.options.length > want) sel.remove(sel.options.length - 1);
    while (sel.options.length < want) sel.append(document.createElement('option'));
    for (let v = 0; v < want; v++) {
      sel.options[v].value = String(v);
      sel.options[v].textContent = 'Car ' + (v + 1) + ' · ' + klLabel(state.kls[v]);
    }
    updateScenarioCli();
    showModelNow();
  }

  /** Sets the number of vehicles for the mode and restarts the run (rare path). */
  function applyVehicles() {
    const n = activeN();
    if (bridge.nveh !== n && !guard(() => bridge.setVehicles(n))) return;
    history.setVehicles(n);
    showVehicles();
    reset();
  }

  /** The steer a preset sweeps: "±2.0°" (saw, sine), "2.0°" (constant), "0 → 2.0°" (the others). */
  function swingText(name, amp) {
    const a = fixed(amp, 1) + '°';
    if (name === 'constant') return a;
    const sc = bridge.scenarios.find((s) => s.name === name);
    return sc && sc.twoSided ? '±' + a : '0 → ' + a;
  }

  /** The steering slider's note: which preset drives it, how far, and since when. */
  function showSteerNote() {
    const name = state.preset;
    // Straight ahead by hand (as on first load): what to do, since nothing moves until the slider does.
    if (name === 'manual') return sliders.steer.note(!state.steeredByHand && sliders.steer.value === 0 ? STEER_PROMPT : '');
    // A preset starts when it is picked: said, since the plots and the paper count from t = 0.
    const t = bridge.latest(ch.t);
    const when = t > 0 ? ', started at t = ' + fixed(t, 2) + ' s; Reset starts it over at t = 0' : '';
    sliders.steer.note('Following the ' + name + ' input (' + swingText(name, controls.amplitudeDeg) + when +
      '). Grab the slider to steer by hand.');
  }

  function setPreset(name) {
    const amp = controls.amplitudeDeg;
    guard(() => bridge.setPreset(name, amp));
    state.preset = name;
    controls.showPreset(name);
    const driven = name !== 'manual';
    sliders.steer.root.classList.toggle('is-driven', driven);
    showSteerNote();
    if (!driven) guard(() => bridge.setSteerDeg(sliders.steer.value));
    updateScenarioCli();
    showModelNow();
    changed();
  }

  function setRunning(on) {
    if (state.crashed) on = false;
    state.running = on;
    controls.showRunning(on);
    state.readoutsDue = true;
    // While running the status is read every few frames; paused, the banner shows the state as it is.
    if (!on && !state.crashed) checkStatus();
  }

  function reset() {
    if (state.crashed && !recover()) return;
    const n = bridge.nveh;
    guard(() => {
      for (let v = 0; v < n; v++) bridge.setKl(state.compare ? state.kls[v] : sliders.kl.value, v);
      bridge.setSpeedTarget(sliders.speed.value);
      if (state.preset === 'manual') bridge.setSteerDeg(sliders.steer.value);
      bridge.reset(sliders.speed.value);
    });
    for (const t of trails) t.clear();
    plotBuffer.clear();
    history.clear();
    showSteerNote();
    afterStateChange();
    // The start point, so that the path begins at the origin.
    const k = plotBuffer.begin(bridge.latest(ch.t));
    for (let v = 0; v < n; v++) {
      trails[v].push(bridge.latest(ch.x, v), bridge.latest(ch.y, v));
      if (k >= 0) plotBuffer.put(k, v, bridge.latest(ch.r, v), bridge.latest(ch.ay, v));
    }
    plotBuffer.flush();
    checkStatus();
  }

  /** Advances the model by h simulated seconds: the one wasm call of the frame. */
  function simulate(h) {
    if (state.crashed) return;
    let n;
    try {
      n = bridge.advance(h);
    } catch (e) {
      crash(e);
      return;
    }
    const nveh = bridge.nveh, nch = bridge.nch, stride = bridge.stride;
    const mem = bridge.mem, at = bridge.samplesAt;
    const cx = ch.x, cy = ch.y, ct = ch.t, cr = ch.r, cay = ch.ay;
    for (let i = 0; i < n; i++) {
      const base = at + i * stride;
      const k = plotBuffer.begin(mem[base + ct]);
      for (let v = 0; v < nveh; v++) {
        const b = base + v * nch;
        trails[v].push(mem[b + cx], mem[b + cy]);
        if (k >= 0) plotBuffer.put(k, v, mem[b + cr], mem[b + cay]);
      }
    }
    history.pushFrom(mem, at, n, nveh);
    plotBuffer.flush();
    afterStateChange();
    // Every frame (a few reads of wasm memory): the adapter stops its advance at the substep where
    // a car spins, and the run pauses there; checked every sixth frame, it went on for up to five
    // frames more (a third of a second at 2×).
    checkStatus();
    if (state.frame % SPEED_NOTE_EVERY_FRAMES === 0 || !state.running) showSpeedNote();
  }

  /** The speed slider's note: a car held below the target speed by its engine, and why (the
   *  page holds the speed with the drive torque, up to full throttle; a hard turn at speed takes
   *  more power than the paper's engine has). */
  let speedNoteKey = -1; // which car at what speed (0.1 m/s) the note shows: no new text while it holds
  function showSpeedNote() {
    const target = sliders.speed.value;
    let who = -1, u = 0;
    for (let v = 0; v < bridge.nveh; v++) {
      if (state.compare && !state.shown[v]) continue;
      u = bridge.latest(ch.speed, v);
      if (bridge.fullThrottle(v) && u < target - 0.5) {
        who = v;
        break;
      }
    }
    // No speed in the text: the note is a live region, and a number changing every 0.1 m/s had a
    // screen reader read the sentence five times a second (the speed readout shows it).
    const key = who < 0 ? -1 : who + (state.compare ? 10 : 0);
    if (key === speedNoteKey) return;
    speedNoteKey = key;
    sliders.speed.note(who < 0 ? '' : (state.compare ? 'Car ' + (who + 1) : 'The car') +
      ' is below the target speed: its engine gives all the torque it has (a turn takes power too).');
  }

  function afterStateChange() {
    view.update(bridge);
    if (state.preset !== 'manual') {
      // A preset steers: show its angle on the steering slider.
      const deg = bridge.latest(ch.deltaF) * DEG_PER_RAD;
      if (Number.isFinite(deg)) {
        const s = sliders.steer;
        const clamped = Math.min(s.cfg.max, Math.max(s.cfg.min, Math.round(deg / s.cfg.step) * s.cfg.step));
        s.set(+clamped.toFixed(6), deg);
      }
    }
    state.readoutsDue = true;
  }

  /**
   * The worst status of the cars, read from wasm memory; the banner names the car in compare mode:
   * the one it named while that car stays in the worst state, but a car that has just spun or
   * stopped first, so that each car's spin pauses the run and is named (the second car to spin
   * went unsaid, the banner naming the first for ever).
   */
  function checkStatus() {
    let code = 0, who = -1;
    const n = bridge.nveh, seen = state.seenStatus;
    for (let v = 0; v < n; v++) code = Math.max(code, bridge.status(v));
    for (let v = 0; code > 0 && v < n; v++) {
      if (bridge.status(v) !== code) continue;
      if (code >= 2 && seen[v] < code) {
        who = v; // it has just spun or stopped
        break;
      }
      if (who < 0 || v === state.statusVehicle) who = v;
    }
    for (let v = 0; v < seen.length; v++) seen[v] = v < n ? bridge.status(v) : 0;
    let modelCode = code;
    let beyondWhat = '';
    if (code < 3) {
      // The model may still say 0 or 1 when its numbers are no longer a car's: the page says so.
      // A spinning car turns fast and pulls g's (so those say nothing past the spin), but never
      // gains speed: past 360 km/h the numbers ran away (1000 m/s from 60 once Play went on).
      for (let v = 0; v < n; v++) {
        if (beyondRange('speed', bridge.latest(ch.speed, v))) beyondWhat = 'speed';
        else if (code < 2) {
          for (const c of PAST_A_CAR) if (beyondRange(c, bridge.latest(ch[c], v))) beyondWhat = 'car';
        }
        if (beyondWhat) {
          modelCode = bridge.status(v);
          code = BEYOND;
          who = v;
          break;
        }
      }
    }
    if (code === 0 && bridge.latest(ch.t) > 0) {
      // A turn past a road tyre's grip (the paper's tyre has no friction limit): said from 1 g,
      // and until below 0.95 g, so that a turn at the edge does not flicker the banner; not at
      // t = 0 (after Reset nothing has happened yet).
      const limit = (banner.code === GRIP ? 0.95 : 1) * GRIP_G * bridge.params.gravity_m_s2;
      for (let v = 0; v < n; v++) {
        if (Math.abs(bridge.latest(ch.ay, v)) > limit && (!state.compare || state.shown[v])) {
          code = GRIP;
          who = v;
          break;
        }
      }
    }
    // Nothing new (and nothing to allocate): the same state, the same car, its Kl unchanged.
    // A run past 5 g that then spins and runs away is three things beyond a car, each of which
    // pauses it once: one key for each ('car' for a turn, g's or roll past a car's, the code × 10
    // + the car for a spin or a stop, so each car's pauses once, 'speed' for the runaway; one
    // pause for "beyond" let the runaway after Play go on for ever when long frames skipped the spin).
    const why = code === BEYOND ? beyondWhat : code === 2 || code === 3 ? code * 10 + who : code;
    const same = code === banner.code && who === state.statusVehicle && (who < 0 || state.kls[who] === state.statusKl) &&
      why === state.statusWhy;
    if (same) return;
    state.statusWhy = why;
    let msg = '';
    try {
      msg = modelCode ? bridge.statusMessage(who) : '';
    } catch (e) {
      crash(e);
      return;
    }
    state.statusVehicle = who;
    state.statusKl = who < 0 ? NaN : state.kls[who];
    banner.show(code, msg, state.compare && code ? 'Car ' + (who + 1) + ' (' + klLabel(state.kls[who]) + ')' : '',
      code === GRIP ? gripText(bridge.params) : null);
    // Spun, stopped or beyond a car's numbers: the model is past its range, so freeze the moment once (Play goes on).
    if (code >= 2 && code !== GRIP && !state.autoPausedFor.has(why)) {
      state.autoPausedFor.add(why);
      if (state.running) setRunning(false);
    }
    if (code === 0) state.autoPausedFor.clear();
  }

  function crash(e) {
    console.warn('fourws: the simulation stopped with an error:', e);
    state.crashed = true;
    setRunning(false);
    controls.disable();
    compareBar.enable(false);
    banner.error('The simulation stopped with an internal error.',
      errorText(e) + ' — press Reset to start again with a fresh simulator (your settings are kept), or reload the page.');
  }

  /** After a crash: a fresh Simulator with the settings in force (Reset); false if that failed. */
  function recover() {
    try {
      bridge.rebuild();
    } catch (e) {
      console.warn('fourws: could not make a fresh simulator:', e);
      banner.error('The simulator could not be restarted.', errorText(e) + ' — reload the page to start again.');
      return false;
    }
    state.crashed = false;
    state.autoPausedFor.clear();
    banner.show(0, '');
    state.statusVehicle = -1;
    controls.enable();
    compareBar.enable(true);
    sliders.kl.enable(!state.compare);
    if (state.preset !== 'manual') guard(() => bridge.setPreset(state.preset, controls.amplitudeDeg));
    return true;
  }

  function updateReadouts() {
    const canvas = view.canvas; // a fresh element if the worker failed
    readouts.update(bridge);
    if (state.compare) compareReadouts.update(bridge, bridge.nveh);
    // The car's ground position and heading, SI, for tests and debugging (not shown).
    canvas.dataset.carX = String(bridge.latest(ch.x));
    canvas.dataset.carY = String(bridge.latest(ch.y));
    canvas.dataset.carPsi = String(bridge.latest(ch.psi));
    canvas.dataset.trailPoints = String(trails[0].length);
    const t = bridge.latest(ch.t);
    simTime.dataset.value = String(t);
    setLiveText(simTimeText, fixed(t, 2));
    const r = bridge.latest(ch.r) * DEG_PER_RAD;
    const ay = bridge.latest(ch.ay);
    // The readouts' bounds, short: "< −360 deg/s (beyond the model's range)" was cut on a phone.
    setLiveText(yawNow, beyondRange('r', r / DEG_PER_RAD) ? boundOf('r', r) + ' deg/s (out of range)' :
      (Number.isFinite(r) ? fixed(r, 2) : '—') + ' deg/s');
    setLiveText(ayNow, beyondRange('ay', ay) ? boundOf('ay', ay) + ' m/s² (out of range)' :
      Number.isFinite(ay) ? fixed(ay, 2) + ' m/s² · ' + fixed(ay / G, 3) + ' g' : '— m/s²');
  }

  // ---------- the address ----------
  const timeScales = [...controls.timeScale.options].map((o) => Number(o.value));
  const presets = [...controls.preset.options].map((o) => o.value);
  const urlCtx = {
    defaults: {
      steer: sliders.steer.cfg.initial,
      kl: sliders.kl.cfg.initial,
      speed: sliders.speed.cfg.initial,
      preset: 'manual',
      amp: Number(controls.amplitude.defaultValue) || 2,
      timeScale: 1,
      kls: DEFAULT_KLS,
      predict: 'drag',
      horizon: HORIZON_S,
      camera: 'follow',
    },
    ranges: {
      steer: { min: sliders.steer.cfg.min, max: sliders.steer.cfg.max, step: sliders.steer.cfg.step, unit: '°' },
      kl: { min: sliders.kl.cfg.min, max: sliders.kl.cfg.max, step: sliders.kl.cfg.step, unit: '' },
      speed: { min: sliders.speed.cfg.min, max: sliders.speed.cfg.max, step: sliders.speed.cfg.step, unit: 'm/s' },
      amp: { min: Number(controls.amplitude.min), max: Number(controls.amplitude.max), step: 0, unit: '°' },
      // The prediction's points are DT_S apart: a horizon on that grid.
      horizon: { min: HORIZON_MIN_S, max: HORIZON_MAX_S, step: DT_S, unit: 's' },
    },
    predictModes: ['off', 'drag', 'always'],
    cameraModes: ['follow', 'fit'],
    // With wide=1 in the address (wide-range.js): the model's hard limits.
    wideRanges: {
      steer: { ...wide.wideRangeOf(sliders.steer), step: sliders.steer.cfg.step, unit: '°' },
      speed: { ...wide.wideRangeOf(sliders.speed), step: sliders.speed.cfg.step, unit: 'm/s' },
    },
    presets,
    timeScales,
    paramSchema: panel.schema,
    optionSchema: panel.options,
    paper,
    validateParams: (p) => api.validateParams(p),
    fourthKl: state.kls[MAX_VEHICLES - 1],
  };

  /** Every setting, as the address writes it. */
  function settings() {
    return {
      steer: sliders.steer.value,
      kl: sliders.kl.value,
      speed: sliders.speed.value,
      preset: state.preset,
      amp: controls.amplitudeDeg,
      timeScale: state.timeScale,
      compare: state.compare,
      kls: state.kls.slice(0, state.n),
      visible: state.shown.slice(0, state.n),
      params: bridge.params,
      wide: wide.wide,
      predict: prediction.mode,
      horizon: prediction.horizon,
      camera: view.camera.mode,
    };
  }
  const address = new AddressWriter(() => buildQuery(settings(), urlCtx), {
    written: (search) => rememberSettings('live', search),
  });
  beforeAddressRead(() => address.flushPending());
  let started = false;
  function changed() {
    if (started) address.schedule();
  }

  /** After an input or the cars changed: the readouts and the view show the model's values as
   *  they are now (the adapter has already re-evaluated them); paused, no step would. */
  function showModelNow() {
    state.readoutsDue = true;
    view.update(bridge); // the cars as the inputs now leave them: drawn even while paused
  }

  function showNotices(messages, title = 'Some settings in the address could not be used:') {
    $('notice-title').textContent = title;
    const box = $('notices');
    const list = $('notice-list');
    list.textContent = '';
    for (const m of messages) {
      const li = document.createElement('li');
      li.textContent = m; // never HTML: the address is untrusted
      list.append(li);
    }
    box.hidden = messages.length === 0;
  }
  $('notices-close').addEventListener('click', () => {
    $('notices').hidden = true;
    $('play').focus(); // the notice's button is gone: on to the first control, not the page's body
  });

  /** Applies the settings found in the address (start-up). */
  function applyAddress() {
    let parsed;
    try {
      parsed = parseQuery(location.search, urlCtx);
    } catch (e) {
      console.warn('fourws: could not read the address:', e);
      showNotices(['URL: the address could not be read (' + errorText(e) + '); using the defaults']);
      return;
    }
    const s = parsed.settings;
    const messages = parsed.messages;
    if (s.params) {
      const full = { ...paper, ...s.params };
      try {
        bridge.setParams(full);
        view.setGeometry(geometryOf(full));
        panel.setApplied(full);
      } catch (e) {
        messages.push('URL: the parameters were refused (' + errorText(e) + '); using the paper\'s values');
      }
    }
    if (s.wide) wide.set(true); // before the values: the sliders' ranges must hold them
    if (s.steer !== undefined) sliders.steer.set(s.steer);
    if (s.kl !== undefined) {
      sliders.kl.set(s.kl);
      showPhase(s.kl);
    }
    if (s.speed !== undefined) sliders.speed.set(s.speed);
    if (s.timeScale !== undefined) {
      state.timeScale = s.timeScale;
      controls.timeScale.value = String(s.timeScale);
    }
    if (s.amp !== undefined) controls.setAmplitude(s.amp);
    if (s.kls) {
      state.n = s.kls.length;
      s.kls.forEach((k, v) => {
        state.kls[v] = k;
      });
      if (s.kls.length < MAX_VEHICLES) state.kls[MAX_VEHICLES - 1] = fourthKl(bridge.params, sliders.speed.value);
    }
    if (s.visible) s.visible.forEach((x, v) => {
      state.shown[v] = x;
    });
    if (s.compare !== undefined) state.compare = s.compare;
    if (s.predict !== undefined) prediction.setMode(s.predict);
    if (s.horizon !== undefined) prediction.setHorizon(s.horizon);
    if (s.camera !== undefined) view.camera.setMode(s.camera);
    guard(() => bridge.setSpeedTarget(sliders.speed.value));
    if (s.preset !== undefined && s.preset !== 'manual') setPreset(s.preset);
    showNotices(messages);
  }

  // A narrow view folds its legend behind a button (style.css); wider, the button is not shown.
  const legendToggle = $('legend-toggle');
  legendToggle.addEventListener('click', () => {
    const open = $('canvas-wrap').classList.toggle('legend-open');
    legendToggle.setAttribute('aria-expanded', String(open));
    legendToggle.textContent = open ? 'Hide legend' : 'Legend';
  });

  // ---------- exports ----------
  const menu = $('export-menu');
  document.addEventListener('click', (e) => {
    // Trusted clicks only: a download's own synthetic click on its link (outside the menu) must not close it.
    if (menu.open && e.isTrusted && !menu.contains(e.target)) menu.open = false;
  });
  // Tab out of the open menu closes it: it stayed open over what the focus went on to.
  menu.addEventListener('focusout', (e) => {
    if (menu.open && e.relatedTarget instanceof Node && !menu.contains(e.relatedTarget)) menu.open = false;
  });
  menu.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && menu.open) {
      menu.open = false;
      menu.querySelector('summary').focus();
    }
  });
  menu.addEventListener('toggle', () => {
    if (!menu.open) return;
    const t = history.durationS;
    $('run-csv-info').textContent = 'Every channel of ' + (state.compare ? 'every car (' + bridge.nveh + ')' : 'the car') +
      ', one row per car and sample (100 Hz): ' + history.length + ' samples, ' + fixed(t, 2) + ' s' +
      (history.dropped ? ' (the last 10 min; earlier samples are no longer kept)' : '') + '. Columns: see "Compare, export and share".';
    updateScenarioCli();
  });

  const settingsLine = () => {
    const steer = state.preset === 'manual' ? 'steer ' + signed(sliders.steer.value, 2) + '°' :
      state.preset + ' input ' + swingText(state.preset, controls.amplitudeDeg);
    const kl = state.compare ? '' : ' · ' + klLabel(sliders.kl.value);
    const changedParams = panel.changedNames();
    return 't = ' + fixed(bridge.latest(ch.t), 2) + ' s · ' + steer + kl + ' · target ' + fixed(sliders.speed.value, 1) + ' m/s' +
      (changedParams.length ? ' · changed: ' + changedParams.join(', ') : ' · paper parameters');
  };
  const legendItems = () => {
    if (!state.compare) return [];
    const out = [];
    for (let v = 0; v < state.n; v++) if (state.shown[v]) out.push({ colour: colours[v], text: 'Car ' + (v + 1) + ' · ' + klLabel(state.kls[v]) });
    return out;
  };
  const stamp = () => 't' + fixed(bridge.latest(ch.t), 1).replace('−', '-') + 's';

  // The run CSV: made in a worker (csv-worker.js) where the browser has one, as it can be
  // seconds of work; here otherwise. The run goes on meanwhile; the file holds the run up to the
  // click, and is named for it.
  let csvWorker = null; // null: not tried yet; false: none
  /** Car v's latest sample, every channel in the history's order (the adapter's). */
  const latestSample = (v) => Float64Array.from(bridge.channels, (_, i) => bridge.latest(i, v));
  let csvJob = 0;
  /** The worker's jobs in flight, by id: {message(m) for its replies, fail(why) to make it here}. */
  const csvJobs = new Map();
  /** The CSV worker, started on first use; false where the browser cannot start one. */
  const startCsvWorker = () => {
    if (csvWorker !== null) return csvWorker;
    try {
      csvWorker = new Worker(new URL('./csv-worker.js', import.meta.url), { type: 'module', name: 'fourws-csv' });
    } catch (e) {
      console.warn('fourws: no CSV worker, making the CSV on the page:', e);
      return (csvWorker = false);
    }
    // One handler for both exports: a run CSV and a scenario CSV may be in flight at once.
    csvWorker.onmessage = (ev) => {
      const job = csvJobs.get(ev.data.id);
      if (job) job.message(ev.data);
    };
    csvWorker.onerror = (e) => {
      const why = e.message || 'it did not start';
      console.warn('fourws: the CSV worker failed, making the CSV on the page:', why);
      csvWorker.terminate();
      csvWorker = false;
      const jobs = [...csvJobs.values()];
      csvJobs.clear();
      for (const job of jobs) job.fail(why);
    };
    return csvWorker;
  };
  /** Hands job `id` to the worker: `message` gets its replies until it calls done(). */
  const csvJobStart = (id, message, fail) => {
    const done = () => csvJobs.delete(id);
    csvJobs.set(id, { message: (m) => message(m, done), fail });
  };
  $('export-csv').addEventListener('click', () => {
    const button = $('export-csv'), progress = $('run-csv-progress');
    if (button.disabled) return;
    const what = state.compare ? 'compare' + bridge.nveh : 'kl' + fileNum(sliders.kl.value);
    const name = 'fourws-run-' + what + '-' + stamp() + '.csv';
    const snap = history.snapshot(latestSample);
    const finish = (blob) => {
      button.disabled = false;
      progress.textContent = '';
      if (blob) download(blob, name);
    };
    const here = (s) => finish(new Blob(csvPartsOf(s, bridge.channels), { type: 'text/csv' }));
    if (!startCsvWorker()) return here(snap);
    const id = ++csvJob;
    button.disabled = true;
    progress.textContent = 'Preparing the CSV…';
    const fail = () => here(history.snapshot(latestSample)); // the first copy went to the worker
    csvJobStart(id, (m, done) => {
      if (m.type === 'progress') {
        progress.textContent = 'Preparing the CSV… ' + Math.floor((100 * m.done) / m.total) + ' %';
        return;
      }
      done();
      if (m.type === 'done') finish(m.blob);
      else fail();
    }, fail);
    csvWorker.postMessage({ id, snapshot: snap, channels: bridge.channels }, snap.cars.map((c) => c.buffer));
  });

  function scenarioSettings() {
    const msg = $('scenario-msg');
    const dur = Number($('scenario-duration').value);
    const every = Number($('scenario-every').value);
    let problem = '';
    if (!(dur >= 0.01 && dur <= 600)) problem = 'Duration must be a number of seconds from 0.01 to 600.';
    else if (!(Number.isInteger(every) && every >= 1 && every <= 1000)) problem = 'Sample every must be a whole number of 1 ms steps from 1 to 1000.';
    msg.textContent = problem;
    if (problem) return null;
    const v = state.compare ? Math.min(Number($('scenario-vehicle').value) || 0, state.n - 1) : 0;
    const kl = state.compare ? state.kls[v] : sliders.kl.value;
    return scenarioConfig({
      preset: state.preset,
      amplitudeDeg: controls.amplitudeDeg,
      steerDeg: sliders.steer.value,
      kl,
      speed: sliders.speed.value,
      duration: dur,
      every,
      params: bridge.params,
      paperChanged: panel.changedNames().length > 0,
    });
  }
  function updateScenarioCli() {
    const sc = scenarioSettings();
    const code = $('scenario-cli');
    code.textContent = '';
    if (!sc) return;
    // One unbreakable piece per option, so that a line never breaks inside "--kl 0.3".
    sc.cli.split(/ (?=--)/).forEach((part, i) => {
      if (i) code.append(' ');
      const span = document.createElement('span');
      span.className = 'cli-part';
      span.textContent = part;
      code.append(span);
    });
  }
  for (const id of ['scenario-duration', 'scenario-every', 'scenario-vehicle']) $(id).addEventListener('input', updateScenarioCli);
  $('scenario-vehicle').addEventListener('change', updateScenarioCli);
  // The scenario CSV: run in the CSV worker (600 s sampled every step is 430 MB of text, half a
  // minute of work that froze the page when it ran here); the page keeps running meanwhile, and
  // says how long it has been at it (the run is one call, so there is no percentage to give).
  $('export-scenario-csv').addEventListener('click', () => {
    const button = $('export-scenario-csv'), msg = $('scenario-msg');
    if (button.disabled) return;
    const sc = scenarioSettings();
    if (!sc) return;
    const c = sc.config;
    const name = 'fourws-' + c.input + '-kl' + fileNum(c.kl) + '-u' + fileNum(c.speed) + '-a' + fileNum(c.amplitudeDeg) + '.csv';
    const refused = (e) => { msg.textContent = 'The model refused the scenario: ' + errorText(e); };
    const here = () => {
      try {
        download(new Blob([api.scenarioCsv(c)], { type: 'text/csv' }), name);
      } catch (e) {
        refused(e);
      }
    };
    if (!startCsvWorker()) return here();
    const id = ++csvJob;
    const rows = Math.floor(Math.round(c.duration / c.dt) / c.every) + 1;
    const started = performance.now();
    // Said once (the message is a live region); the seconds go beside the button, unannounced.
    msg.textContent = 'Running the scenario: ' + rows.toLocaleString('en-GB') + ' rows…';
    msg.classList.add('is-busy');
    const clock = $('scenario-progress');
    const tick = setInterval(() => { clock.textContent = Math.floor((performance.now() - started) / 1000) + ' s'; }, 1000);
    button.disabled = true;
    const end = () => {
      clearInterval(tick);
      button.disabled = false;
      msg.textContent = '';
      msg.classList.remove('is-busy');
      clock.textContent = '';
    };
    csvJobStart(id, (m, done) => {
      done();
      end();
      if (m.type === 'done') download(m.blob, name);
      else if (m.refused) refused(m.message);
      else here(); // the worker could not load the model: make it here
    }, () => {
      end();
      here();
    });
    csvWorker.postMessage({ id, scenario: c });
  });

  /** The top view's legend as the page shows it over the view (its visible entries, the cars'
   * in compare mode among them), for the image, which has only the canvas: each swatch with the
   * text up to the next one, drawn as a bar, a dash (the path ahead) or a dot (the turn centre). */
  const viewLegendItems = () => {
    const out = [];
    for (const sw of document.querySelectorAll('.view-legend .swatch')) {
      const li = sw.closest('li');
      if (li.hidden || getComputedStyle(li).display === 'none') continue;
      let text = '';
      for (let n = sw.nextSibling; n && !(n.classList && n.classList.contains('swatch')); n = n.nextSibling) text += n.textContent;
      const cs = getComputedStyle(sw);
      const dash = cs.backgroundImage.includes('gradient');
      out.push({
        colour: dash ? view.colours.textDim : cs.backgroundColor,
        text: text.replace(/\s+/g, ' ').trim(),
        shape: dash ? 'dash' : cs.borderRadius === '50%' ? 'dot' : 'bar',
      });
    }
    return out;
  };

  async function exportPng(source, title, name, dpr, legend, detail, when) {
    try {
      const blob = await composePng(source, {
        title, detail, legend, dpr,
        background: view.colours.panel, text: view.colours.text, dim: view.colours.textDim,
      });
      download(blob, name + '-' + when + '.png');
    } catch (e) {
      banner.error('The image could not be made.', errorText(e));
    }
  }
  /** A click that exports `snapshot()`'s image (from a worker or the page's canvas) drawn at `source.dpr`. */
  const exportImage = (snapshot, source, title, name, legend = legendItems) => async () => {
    // The caption and the file name say the moment of the click, which the image shows: the
    // run goes on while the image is fetched and composed.
    const detail = settingsLine(), when = stamp(), items = legend();
    let image;
    try {
      image = await snapshot();
    } catch (e) {
      banner.error('The image could not be made.', errorText(e));
      return;
    }
    exportPng(image, title, name, source.dpr, items, detail, when);
  };
  $('export-png-view').addEventListener('click', exportImage(() => view.snapshot(), view, // the view as drawn now
    'fourws · top view (to scale, seen from above; X = start heading, Y to its right)', 'fourws-top-view', viewLegendItems));
  $('export-png-yaw').addEventListener('click', exportImage(() => plots.snapshot(0), plots, // with every sample so far
    'fourws · yaw rate r (deg/s, right axis rad/s) against simulated time (s)', 'fourws-yaw-rate'));
  $('export-png-ay').addEventListener('click', exportImage(() => plots.snapshot(1), plots,
    'fourws · lateral acceleration ay (m/s², right axis g) against simulated time (s)', 'fourws-lat-accel'));

  // The link with every setting: to the clipboard, or (where the browser refuses: an embedding frame
  // without clipboard-write, no Clipboard API) in a field of its own, selected, to copy by hand.
  const linkBox = $('copy-link-box'), linkField = $('copy-link-field'), linkNote = $('copy-link-note');
  let linkNoteTimer = 0;
  const closeLinkBox = () => {
    linkBox.hidden = true;
  };
  linkField.addEventListener('blur', closeLinkBox);
  linkField.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' || e.key === 'Enter') {
      closeLinkBox();
      $('copy-link').focus();
    }
  });
  $('copy-link').addEventListener('click', async () => {
    address.flush();
    const url = location.href;
    clearTimeout(linkNoteTimer);
    try {
      await navigator.clipboard.writeText(url);
      closeLinkBox();
      linkNote.textContent = 'Link copied.';
      linkNoteTimer = setTimeout(() => {
        linkNote.textContent = '';
      }, 4000);
    } catch {
      linkNote.textContent = '';
      linkField.value = url;
      linkBox.hidden = false;
      linkField.focus();
      linkField.select();
    }
  });

  let last = -1;
  // The predicted paths (prediction.js) and the frame loop's own timing (frame-stats.js).
  // The help and the legend say how far ahead the path looks and when it shows, from the prediction
  // itself (not the page's text).
  const showPathAhead = () => {
    const h = numText(prediction.horizon) + ' s';
    setLiveText($('explain-horizon'), h);
    // The legend names the dashed path while there is one to see.
    $('legend-ahead').hidden = prediction.mode === 'off';
    $('legend-ahead-text').textContent = prediction.mode === 'always' ? '(next ' + h + ')' : '(' + h + ', while a slider moves)';
  };
  const prediction = new Prediction(bridge, view, document.querySelector('.view-tools'), $('sliders'), {
    onChange: () => {
      showPathAhead();
      changed();
    },
  });
  showPathAhead();
  view.overlay = prediction;
  const frameStats = new FrameStats();

  function frame(now) {
    requestAnimationFrame(frame);
    let dt = last < 0 ? 0 : (now - last) / 1000;
    last = now;
    if (!(dt >= 0)) dt = 0;
    if (dt > MAX_WALL_DT_S) dt = MAX_WALL_DT_S;
    frameStats.begin();
    tick(dt);
    frameStats.lap(4);
    frameStats.end();
  }

  /** One frame's update for `dt` s of wall time: the frame loop's, and fastForward's (fast-forward.js). */
  function tick(dt) {
    state.frame++;
    if (state.running && dt > 0) simulate(dt * state.timeScale);
    frameStats.lap(0);
    prediction.update();
    frameStats.lap(1);
    view.draw();
    frameStats.lap(2);
    plots.render();
    frameStats.lap(3);
    if (state.readoutsDue && (!state.running || state.frame % READOUT_EVERY_FRAMES === 0)) {
      state.readoutsDue = false;
      updateReadouts();
    }
  }

  // Start: the settings in the address (else the defaults), the paper car, going straight, running.
  showPhase(sliders.kl.value);
  applyAddress();
  applyVehicles();
  for (const s of [sliders.steer, sliders.speed]) s.enable(true);
  wide.enable(true);
  sliders.kl.enable(!state.compare);
  controls.enable();
  compareBar.enable(true);
  $('params-open').disabled = false;
  controls.showCameraMode(view.camera.mode);
  $('version').textContent = bridge.version ? 'fourws ' + bridge.version : '';
  updateReadouts();
  setRunning(true);
  started = true;
  address.flush();
  requestAnimationFrame(frame);

  const fastForward = makeFastForward({ tick, running: () => state.running, timeScale: () => state.timeScale });
  window.fourws = Object.freeze({
    get sim() {
      return bridge.sim; // a getter: Reset after a crash makes a fresh one
    },
    wasm: bridge.wasm, api: bridge.api, bridge, settings, fastForward, runHistory: history,
    prediction: () => prediction.snapshot(),
    topView: () => ({ worker: view.inWorker, image: view.snapshot(), overlays: view.overlaysAt }),
    plots: (k) => ({ worker: plots.inWorker, image: plots.snapshot(k) }),
    ready: Promise.all([view.ready, plots.ready, prediction.ready]).then(() => true), // the workers started (or are not used)
    setPrediction: (mode) => prediction.setMode(mode),
    frameStats: (opts) => {
      if (opts && opts.reset) frameStats.reset();
      return frameStats.summary();
    },
  });
}

boot({
  what: 'The simulator',
  load: loadSimulator,
  start,
  hint: 'You can still read "What am I looking at?" below.',
  bodyClass: 'sim-unavailable',
  uPlot: false, // the plots are drawn by plots.js
});
