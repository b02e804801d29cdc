// Module worker: runs the paper's experiments off the main thread, so the page never freezes.
//
// Messages in:  {type: 'run', id, job}   (job: see compute.js)
//               {type: 'cancel', id}     (the page no longer wants run id: stop after this car)
// Messages out: {type: 'ready', catalog, channels, version} once the wasm is up,
//               {type: 'init-error', message} if it could not start,
//               {type: 'progress', id, done, total} after each car,
//               {type: 'result', id, data (transferred), ran, failed, perCar, ms},
//               {type: 'cancelled', id} when a newer request or a cancel stopped it mid-run,
//               {type: 'error', id, message}.
// Requests that queue up while a run is going are coalesced: only the newest is computed.
import init, * as api from '../../pkg/fourws_wasm.js';
import { compute, describe } from './compute.js';

let latest = null; // newest request not yet started
let busy = false;
let cancelled = -1; // id of a run the page cancelled

const ready = init().then(describe.bind(null, api)).then(
  (info) => {
    postMessage({ type: 'ready', ...info });
    return true;
  },
  (e) => {
    postMessage({ type: 'init-error', message: String(e && e.message ? e.message : e) });
    return false;
  },
);

// Lets queued messages in (a newer request), then tells whether to stop the current run.
const yieldToMessages = () => new Promise((resolve) => setTimeout(resolve, 0));

async function drain() {
  if (!(await ready)) return;
  while (latest) {
    const { id, job } = latest;
    latest = null;
    try {
      const out = await compute(api, job, {
        between: async (done, total) => {
          postMessage({ type: 'progress', id, done, total });
          await yieldToMessages();
          return latest !== null || cancelled === id;
        },
      });
      if (out === null) postMessage({ type: 'cancelled', id });
      else postMessage({ type: 'result', id, ...out }, [out.data.buffer]);
    } catch (e) {
      postMessage({ type: 'error', id, message: String(e && e.message ? e.message : e) });
    }
  }
}

self.onmessage = (e) => {
  const msg = e.data;
  if (msg && msg.type === 'cancel') {
    cancelled = msg.id;
    if (latest && latest.id === msg.id) latest = null; // not started yet: never start it
    return;
  }
  if (!msg || msg.type !== 'run') return;
  latest = msg;
  if (busy) return;
  busy = true;
  // After the current task, so that a burst of messages collapses into its newest one.
  setTimeout(() => drain().finally(() => { busy = false; if (latest) self.onmessage({ data: latest }); }), 0);
};
