// fourws page: loads the wasm model, builds the controls, and runs the frame loop.
//
// Per frame: one call into wasm, `advance(wallDt × timeScale)`; the samples it wrote are read from
// wasm memory (sim-bridge.js) into the path ring buffer and the plot buffers; then the top view,
// the plots (at most once per frame, only if changed) and the readouts are redrawn.

import { loadSimulator, LoadError } from './sim-bridge.js';
import { buildSliders } from './sliders.js';
import { Trail } from './trail.js';
import { TopView } from './top-view.js';
import { PlotBuffer, Plots } from './plots.js';
import { Readouts } from './readouts.js';
import { Controls } from './controls.js';
import { StatusBanner } from './status-banner.js';
import { DEG_PER_RAD, fixed } from './format.js';

const PLOT_WINDOW_S = 20;
const MAX_WALL_DT_S = 0.1; // a stalled frame or a background tab does not jump the simulation
const STEP_DT_S = 1 / 60; // one frame's worth, for the Step button
const STATUS_EVERY_FRAMES = 6;
const READOUT_EVERY_FRAMES = 3; // 20 Hz: legible numbers

function $(id) {
  return document.getElementById(id);
}

function showBootError(title, detail) {
  const boot = $('boot');
  boot.hidden = false;
  boot.className = 'boot boot-error';
  $('boot-title').textContent = title;
  $('boot-detail').textContent = detail;
  $('boot-hint').textContent = 'You can still read "What am I looking at?" below.';
  document.body.classList.add('sim-unavailable');
}

async function loadUPlot() {
  try {
    const mod = await import('../vendor/uPlot.esm.js');
    return mod.default;
  } catch (e) {
    console.warn('fourws: uPlot did not load, plots are off:', e);
    return null;
  }
}

async function main() {
  let bridge;
  const uPlotPromise = loadUPlot();
  try {
    bridge = await loadSimulator();
  } catch (e) {
    if (e instanceof LoadError) {
      showBootError(e.title, e.detail);
      if (e.cause) console.warn('fourws:', e.cause);
    } else {
      showBootError('The simulator could not start.', String(e && e.message ? e.message : e));
    }
    return;
  }
  try {
    start(bridge, await uPlotPromise);
    $('boot').hidden = true;
  } catch (e) {
    console.warn('fourws: start failed:', e);
    showBootError('The simulator could not start.', String(e && e.message ? e.message : e) +
      ' — this page and its WebAssembly model may be from different versions; reload, or rebuild the site.');
  }
}

function start(bridge, uPlot) {
  const ch = bridge.ch;
  const p = bridge.params;
  const geometry = { a: p.a_m, b: p.b_m, track: p.track_m, wheelRadius: p.wheel_radius_m };

  const state = {
    running: false,
    timeScale: 1,
    preset: 'manual',
    frame: 0,
    readoutsDue: true,
    crashed: false,
    autoPausedFor: 0, // status code that paused the run (see checkStatus)
  };

  const banner = new StatusBanner($('status-banner'), $('status-title'), $('status-detail'));
  const trail = new Trail();
  const view = new TopView($('top-view'), trail, geometry);
  view.camera.attach($('top-view'));
  const readouts = new Readouts($('readouts'));
  const plotBuffer = new PlotBuffer(PLOT_WINDOW_S, bridge.sampleEvery * 0.001);
  const colours = { yaw: view.colours.vel, ay: '#ff9f5a' };
  const rootStyle = getComputedStyle(document.documentElement);
  colours.yaw = rootStyle.getPropertyValue('--yaw').trim() || colours.yaw;
  colours.ay = rootStyle.getPropertyValue('--ay').trim() || colours.ay;
  let plots;
  if (uPlot) {
    plots = new Plots(uPlot, $('plot-yaw'), $('plot-ay'), plotBuffer, colours);
  } else {
    plots = new PlotsUnavailable($('plot-yaw'), $('plot-ay'), plotBuffer);
  }
  const simTime = document.querySelector('[data-testid="sim-time"]');
  const simTimeText = $('sim-time-text');
  const yawNow = $('plot-yaw-now');
  const ayNow = $('plot-ay-now');
  const legendRear = $('legend-rear');
  const legendRearText = $('legend-rear-text');

  const sliders = buildSliders($('sliders'), bridge, {
    steer: (deg) => {
      if (state.preset !== 'manual') setPreset('manual');
      guard(() => bridge.setSteerDeg(deg));
    },
    steerGrab: () => {
      if (state.preset !== 'manual') setPreset('manual');
    },
    kl: (kl) => {
      guard(() => bridge.setKl(kl));
      showPhase(kl);
    },
    speed: (mps) => guard(() => bridge.setSpeedTarget(mps)),
  });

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
    },
    preset: (name) => setPreset(name),
    cameraMode: (mode) => view.camera.setMode(mode),
    zoom: (f) => view.camera.zoomBy(f),
  });
  view.camera.onModeChange = (mode) => controls.showCameraMode(mode);

  function guard(fn) {
    try {
      fn();
    } catch (e) {
      console.warn('fourws:', e);
      banner.error('The model refused an input.', String(e && e.message ? e.message : e));
    }
  }

  function showPhase(kl) {
    legendRear.classList.toggle('is-neg', kl < -1e-9);
    legendRear.classList.toggle('is-pos', kl > 1e-9);
    legendRearText.textContent = kl < -1e-9 ? '(opposite phase)' : kl > 1e-9 ? '(same phase)' : '(2WS: fixed)';
    view.dirty = true;
  }

  function setPreset(name) {
    const amp = controls.amplitudeDeg;
    guard(() => bridge.setPreset(name, amp));
    state.preset = name;
    controls.showPreset(name);
    const driven = name !== 'manual';
    sliders.steer.root.classList.toggle('is-driven', driven);
    if (driven) {
      sliders.steer.note('Following the ' + name + ' input (±' + fixed(amp, 1) + '°). Grab the slider to steer by hand.');
    } else {
      sliders.steer.note('');
      guard(() => bridge.setSteerDeg(sliders.steer.value));
    }
  }

  function setRunning(on) {
    if (state.crashed) on = false;
    state.running = on;
    controls.showRunning(on);
    state.readoutsDue = true;
  }

  function reset() {
    guard(() => {
      bridge.setKl(sliders.kl.value);
      bridge.setSpeedTarget(sliders.speed.value);
      if (state.preset === 'manual') bridge.setSteerDeg(sliders.steer.value);
      bridge.reset(sliders.speed.value);
    });
    trail.clear();
    plotBuffer.clear();
    afterStateChange();
    // The start point, so that the path begins at the origin.
    trail.push(bridge.latest(ch.x), bridge.latest(ch.y));
    plotBuffer.push(bridge.latest(ch.t), bridge.latest(ch.r), bridge.latest(ch.ay));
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
    const x = ch.x, y = ch.y, t = ch.t, r = ch.r, ay = ch.ay;
    for (let i = 0; i < n; i++) {
      trail.push(bridge.sample(i, x), bridge.sample(i, y));
      plotBuffer.push(bridge.sample(i, t), bridge.sample(i, r), bridge.sample(i, ay));
    }
    plotBuffer.flush();
    afterStateChange();
    if (state.frame % STATUS_EVERY_FRAMES === 0 || !state.running) checkStatus();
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

  function checkStatus() {
    let code = 0, msg = '';
    try {
      code = bridge.status();
      msg = code === banner.code ? banner.message : code ? bridge.statusMessage() : '';
    } catch (e) {
      crash(e);
      return;
    }
    banner.show(code, msg);
    // Spun or stopped: the model is past its range, so freeze the moment once (Play goes on).
    if (code >= 2 && state.autoPausedFor !== code) {
      state.autoPausedFor = code;
      if (state.running) setRunning(false);
    }
    if (code === 0) state.autoPausedFor = 0;
  }

  function crash(e) {
    console.warn('fourws: the simulation stopped with an error:', e);
    state.crashed = true;
    setRunning(false);
    controls.disable();
    banner.error('The simulation stopped with an internal error.',
      String(e && e.message ? e.message : e) + ' — reload the page to start again.');
  }

  const canvas = $('top-view');
  function updateReadouts() {
    readouts.update(bridge);
    // The car's ground position and heading, SI, for tests and debugging (not shown).
    canvas.dataset.carX = String(bridge.latest(ch.x));
    canvas.dataset.carY = String(bridge.latest(ch.y));
    canvas.dataset.carPsi = String(bridge.latest(ch.psi));
    canvas.dataset.trailPoints = String(trail.length);
    const t = bridge.latest(ch.t);
    simTime.dataset.value = String(t);
    simTimeText.textContent = fixed(t, 2);
    const r = bridge.latest(ch.r) * DEG_PER_RAD;
    const ay = bridge.latest(ch.ay);
    yawNow.textContent = (Number.isFinite(r) ? fixed(r, 2) : '—') + ' deg/s';
    ayNow.textContent = Number.isFinite(ay) ? fixed(ay, 2) + ' m/s² · ' + fixed(ay / 9.80665, 3) + ' g' : '— m/s²';
  }

  let last = -1;
  function frame(now) {
    requestAnimationFrame(frame);
    let dt = last < 0 ? 0 : (now - last) / 1000;
    last = now;
    if (!(dt >= 0)) dt = 0;
    if (dt > MAX_WALL_DT_S) dt = MAX_WALL_DT_S;
    state.frame++;
    if (state.running && dt > 0) simulate(dt * state.timeScale);
    view.draw();
    plots.render();
    if (state.readoutsDue && (!state.running || state.frame % READOUT_EVERY_FRAMES === 0)) {
      state.readoutsDue = false;
      updateReadouts();
    }
  }

  // Start: paper car at the default target speed, going straight, running.
  showPhase(sliders.kl.value);
  reset();
  for (const s of [sliders.steer, sliders.kl, sliders.speed]) s.enable(true);
  controls.enable();
  controls.showCameraMode(view.camera.mode);
  $('version').textContent = bridge.version ? 'fourws ' + bridge.version : '';
  updateReadouts();
  setRunning(true);
  requestAnimationFrame(frame);

  window.fourws = Object.freeze({ sim: bridge.sim, wasm: bridge.wasm, api: bridge.api, bridge });
}

/** Stand-in when uPlot could not load: keeps the point counters, says why there is no plot. */
class PlotsUnavailable {
  constructor(yawEl, ayEl, buffer) {
    this.els = [yawEl, ayEl];
    this.buffer = buffer;
    for (const e of this.els) {
      const p = document.createElement('p');
      p.className = 'muted small';
      p.textContent = 'Plot unavailable: vendor/uPlot.esm.js did not load. The readouts above still work.';
      e.append(p);
    }
  }

  render() {
    if (!this.buffer.changed) return;
    this.buffer.changed = false;
    for (const e of this.els) {
      e.dataset.points = String(this.buffer.count);
      e.dataset.pointsTotal = String(this.buffer.total);
    }
  }
}

main();
