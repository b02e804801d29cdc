// The one module that talks to the wasm adapter (crates/fourws-wasm, API.md).
//
// Per frame exactly one call crosses into wasm, `advance(frameDt)`; the samples it wrote, the latest
// state and the vehicles' status codes are then read straight out of wasm memory through a
// Float64Array view over the whole `wasm.memory.buffer`, rebuilt only when the buffer changes
// (memory growth detaches the old one). Nothing is allocated per frame here.
//
// Up to four vehicles run at once (compare mode); every read takes the vehicle index last, 0 by
// default, so the single-vehicle callers need not know.

import { loadModel } from './boot.js';
import { MAX_VEHICLES } from './vehicles.js';

/** Loads the adapter and its WebAssembly; resolves to a SimBridge or rejects with a BootError. */
export async function loadSimulator() {
  const { api, wasm } = await loadModel();
  return new SimBridge(api, wasm);
}

/** Channel names the page reads; their indices come from `channelList()`. */
const NEEDED = {
  t: 't', x: 'x', y: 'y', psi: 'psi', u: 'u', v: 'v', r: 'r', phi: 'phi', ay: 'ay',
  beta: 'beta_rad', deltaF: 'delta_f_rad', deltaR: 'delta_r_rad', kl: 'kl',
  radius: 'radius_m', speed: 'speed_m_s',
};

export class SimBridge {
  constructor(api, wasm) {
    this.api = api;
    this.wasm = wasm;
    this.inputs = api.inputSchema();
    this.channels = api.channelList();
    this.scenarios = api.scenarioList();
    this.params = api.presetParams('paper');
    this.version = typeof api.version === 'function' ? api.version() : '';
    this.sim = new api.Simulator();
    this.nch = this.sim.channels;
    this.nveh = this.sim.vehicles;
    this.sampleEvery = this.sim.sampleEvery;
    this.stride = this.nveh * this.nch; // f64s per sample (all vehicles)

    /** Channel index by short name (see NEEDED). */
    this.ch = {};
    for (const key of Object.keys(NEEDED)) {
      const i = this.channels.findIndex((c) => c.name === NEEDED[key]);
      if (i < 0) throw new Error('the adapter has no channel ' + NEEDED[key]);
      this.ch[key] = i;
    }

    this.count = 0; // samples written by the last advance (per vehicle)
    this._buffer = null;
    this._f64 = null;
    this._samplesAt = 0; // f64 index of the last advance's samples
    this._latestAt = 0; // f64 index of the latest sample
    this._statusAt = 0; // f64 index of the status codes
    this._refreshLatest();
  }

  /** The f64 view over all of wasm memory; rebuilt only when memory grew. */
  get mem() {
    const b = this.wasm.memory.buffer;
    if (b !== this._buffer) {
      this._buffer = b;
      this._f64 = new Float64Array(b);
      if (this.sim) this._refreshPointers(); // rare: after memory growth
    }
    return this._f64;
  }

  // The adapter allocates its sample buffers once per Simulator (crates/fourws-wasm/src/live.rs),
  // so the pointers are read at start, after a reset and after memory growth, not every frame.
  _refreshPointers() {
    this._latestAt = this.sim.latestPtr() >>> 3;
    this._samplesAt = this.sim.samplesPtr() >>> 3;
    this._statusAt = this.sim.statusPtr() >>> 3;
  }

  /** f64 index in `mem` of the last advance's samples, `[sample][vehicle][channel]`. */
  get samplesAt() {
    void this.mem; // refreshes the pointers after memory growth
    return this._samplesAt;
  }

  _refreshLatest() {
    this._refreshPointers();
  }

  /** The per-frame call (the only one): advances by `dt` simulated seconds; returns the samples written. */
  advance(dt) {
    const n = this.sim.advance(dt);
    this.count = n;
    return n;
  }

  /** Channel `c` of vehicle `v` in the i-th sample of the last advance. */
  sample(i, c, v = 0) {
    return this.mem[this._samplesAt + i * this.stride + v * this.nch + c];
  }

  /** Channel `c` of vehicle `v`'s current state. */
  latest(c, v = 0) {
    return this.mem[this._latestAt + v * this.nch + c];
  }

  /** Vehicle `v`'s status, read from memory (no call): 0 ok, 1 tyre past its peak, 2 spun, 3 stopped. */
  status(v = 0) {
    return this.mem[this._statusAt + v];
  }

  /** Whether vehicle `v`'s drive line gives all it can (it cannot hold the target speed), from memory. */
  fullThrottle(v = 0) {
    // The adapter's status block: a code per vehicle slot, then the slots' full-throttle flags.
    return this.mem[this._statusAt + MAX_VEHICLES + v] === 1;
  }

  statusMessage(v = 0) {
    return this.sim.statusMessage(v);
  }

  /** 1…4 vehicles; every vehicle restarts at the origin (a reset). */
  setVehicles(n) {
    this.sim.setVehicles(n);
    this.nveh = this.sim.vehicles;
    this.stride = this.nveh * this.nch;
    this.count = 0;
    this._refreshLatest();
  }

  /** Replaces the parameters (throws naming a bad field; then nothing changes). State kept. */
  setParams(obj) {
    this.sim.setParams(obj);
    this.params = { ...obj };
  }

  setSteerDeg(deg) { this.sim.setSteerDeg(deg); }
  setKl(kl, v = 0) { this.sim.setKl(v, kl); }
  setSpeedTarget(mps) { this.sim.setSpeedTarget(mps); }
  setPreset(name, amplitudeDeg) { this.sim.setPreset(name, amplitudeDeg); }

  reset(speedMps) {
    this.sim.reset(speedMps);
    this.count = 0;
    this._refreshLatest();
  }

  /**
   * A fresh Simulator with the parameters and vehicle count in force (rare path: after the old one
   * threw, so that Reset can start again). Throws if the adapter cannot make one.
   */
  rebuild() {
    const old = this.sim;
    const sim = new this.api.Simulator(this.params, this.nveh);
    sim.sampleEvery = this.sampleEvery;
    this.sim = sim;
    this.count = 0;
    this._buffer = null; // the views and pointers are rebuilt from the new Simulator
    void this.mem;
    this._refreshLatest();
    try {
      old.free();
    } catch (e) {
      console.warn('fourws: the old simulator could not be freed:', e);
    }
  }

  /** Schema entry of the slider input `name` (steer_deg, kl, speed_target_m_s, time_scale). */
  input(name) {
    return this.inputs.find((s) => s.name === name) || null;
  }
}
