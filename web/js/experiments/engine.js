// Where the experiments are computed: a module worker (worker.js) when the browser has one,
// else the main thread, in one go after the "computing" state has been painted.
//
//   const engine = await Engine.start();        // {catalog, channels, version, mode}
//   engine.run(job, onProgress) -> Promise of the result (see compute.js), or of null when a
//   newer run() replaced it (its result, if it still arrives, is dropped).

import { compute, describe } from './compute.js';
import { BootError, loadModel } from '../boot.js';

const WORKER_START_TIMEOUT_MS = 30_000;

const nextFrame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));

function startWorker() {
  return new Promise((resolve, reject) => {
    let worker;
    try {
      worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module', name: 'fourws-experiments' });
    } catch (e) {
      reject(e);
      return;
    }
    const timer = setTimeout(() => {
      worker.terminate();
      reject(new Error('the worker did not start within ' + WORKER_START_TIMEOUT_MS / 1000 + ' s'));
    }, WORKER_START_TIMEOUT_MS);
    const onError = (e) => {
      clearTimeout(timer);
      worker.terminate();
      reject(new Error('the worker failed to load' + (e && e.message ? ': ' + e.message : '')));
    };
    worker.addEventListener('error', onError, { once: true });
    worker.addEventListener('message', function first(e) {
      const m = e.data;
      if (m.type !== 'ready' && m.type !== 'init-error') return;
      clearTimeout(timer);
      worker.removeEventListener('error', onError);
      worker.removeEventListener('message', first);
      if (m.type === 'ready') resolve({ worker, info: m });
      else {
        worker.terminate();
        reject(new Error(m.message));
      }
    });
  });
}

async function loadApi() {
  const { api } = await loadModel();
  if (typeof api.runExperiment !== 'function') {
    throw new BootError(
      'This build of the model has no experiments.',
      'pkg/fourws_wasm.js lacks runExperiment(): the page and the model are from different ' +
        'versions. Rebuild the site (scripts/build.sh) and reload.',
    );
  }
  return api;
}

export class Engine {
  /** Starts the worker, or the main-thread fallback when there is none (or it failed). */
  static async start() {
    if (typeof Worker === 'function') {
      try {
        const { worker, info } = await startWorker();
        return new Engine('worker', info, worker, null);
      } catch (e) {
        console.warn('fourws: no experiment worker, computing on the main thread:', e);
      }
    }
    const api = await loadApi();
    let info;
    try {
      info = await describe(api);
    } catch (e) {
      throw new BootError('The experiments could not be read from the model.', String(e && e.message ? e.message : e), e);
    }
    return new Engine('main-thread', info, null, api);
  }

  constructor(mode, info, worker, api) {
    this.mode = mode; // 'worker' | 'main-thread'
    this.catalog = info.catalog;
    this.channels = info.channels;
    this.version = info.version;
    this.worker = worker;
    this.api = api;
    this.seq = 0;
    this.pending = null; // {id, resolve, reject, onProgress}
    this.stats = { requested: 0, completed: 0, superseded: 0, cancelledInWorker: 0 };
    if (worker) {
      worker.addEventListener('message', (e) => this._onMessage(e.data));
      worker.addEventListener('error', (e) => {
        console.warn('fourws: the experiment worker failed:', e.message || e);
        this._fail(new Error('the background worker stopped: ' + (e.message || 'unknown error')));
      });
    }
  }

  /** Computes `job`; an earlier run still going resolves to null (superseded). */
  run(job, onProgress) {
    this.stats.requested++;
    this.cancel();
    const id = ++this.seq;
    const p = new Promise((resolve, reject) => {
      this.pending = { id, job, resolve, reject, onProgress, done: 0, total: job.kls.length };
    });
    if (this.worker) this.worker.postMessage({ type: 'run', id, job });
    else this._runHere(id, job);
    return p;
  }

  /**
   * Stops the run in progress, if any: its promise resolves to null and the worker drops it
   * after the car it is on. Called as soon as the settings change, so that a stale run does
   * not hold the worker while the new settings settle.
   */
  cancel() {
    const p = this.pending;
    if (!p) return false;
    this.pending = null;
    this.stats.superseded++;
    p.resolve(null);
    if (this.worker) this.worker.postMessage({ type: 'cancel', id: p.id });
    return true;
  }

  /** The run in progress: {input, done, total} (cars), or null. */
  get computing() {
    const p = this.pending;
    return p ? { input: p.job.input, done: p.done, total: p.total } : null;
  }

  _settle(id, fn) {
    const p = this.pending;
    if (!p || p.id !== id) return false; // stale: a newer run replaced it
    this.pending = null;
    fn(p);
    return true;
  }

  _fail(err) {
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    p.reject(err);
  }

  _onMessage(m) {
    if (m.type === 'progress') {
      const p = this.pending;
      if (p && p.id === m.id) {
        p.done = m.done;
        if (p.onProgress) p.onProgress(m.done, m.total);
      }
    } else if (m.type === 'result') {
      const { type, id, ...out } = m;
      if (this._settle(id, (p) => p.resolve(out))) this.stats.completed++;
    } else if (m.type === 'cancelled') {
      this.stats.cancelledInWorker++;
    } else if (m.type === 'error') {
      this._settle(m.id, (p) => p.reject(new Error(m.message)));
    }
  }

  // Fallback: paint the "computing" state first, then compute in one go.
  async _runHere(id, job) {
    await nextFrame();
    await nextFrame();
    if (!this.pending || this.pending.id !== id) return; // replaced while waiting
    try {
      const out = await compute(this.api, job);
      if (this._settle(id, (p) => p.resolve(out))) this.stats.completed++;
    } catch (e) {
      this._settle(id, (p) => p.reject(e));
    }
  }
}
