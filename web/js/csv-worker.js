// Makes the CSV files off the page's thread: ten minutes of four cars is 240 000 rows and about
// 180 MB of text, and a scenario of 600 s sampled every step 600 000 rows and 430 MB, seconds
// of work that froze the page when it was done there.
//
// Messages in:  {id, snapshot, channels}   the run CSV: a copy of the run (RunHistory.snapshot(),
//                                          its buffers transferred) and the channel list;
//               {id, scenario: config}     the scenario CSV: the adapter's scenarioCsv(config),
//                                          the wasm loaded here on the first such job.
// Messages out: {id, type: 'progress', done, total} (the run CSV), then {id, type: 'done', blob};
//               {id, type: 'error', message}; for a scenario the model refused, refused: true.
import { csvPartsOf } from './history.js';
import { text } from './worker-messages.js';

let wasm = null; // the adapter's module, once loaded

async function scenarioBlob(config) {
  if (!wasm) {
    const mod = await import('../pkg/fourws_wasm.js');
    await mod.default();
    wasm = mod;
  }
  return new Blob([wasm.scenarioCsv(config)], { type: 'text/csv' });
}

self.onmessage = async (ev) => {
  const { id, snapshot, channels, scenario } = ev.data;
  if (scenario) {
    let blob;
    try {
      blob = await scenarioBlob(scenario);
    } catch (e) {
      // Loaded but refused: the model's own words for the page; not loaded: the page makes it.
      self.postMessage({ id, type: 'error', message: text(e), refused: wasm !== null });
      return;
    }
    self.postMessage({ id, type: 'done', blob });
    return;
  }
  try {
    let next = 0;
    const parts = csvPartsOf(snapshot, channels, (done, total) => {
      if (done >= next) {
        next = done + Math.max(10_000, Math.ceil(total / 50)); // a few dozen updates at most
        self.postMessage({ id, type: 'progress', done, total });
      }
    });
    self.postMessage({ id, type: 'done', blob: new Blob(parts, { type: 'text/csv' }) });
  } catch (e) {
    self.postMessage({ id, type: 'error', message: String((e && e.message) || e) });
  }
};
