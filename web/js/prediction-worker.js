// Module worker: the live prediction off the main thread (prediction.js).
//
// Messages in:  {type: 'params', params}   the page's parameters (at start and when they change)
//               {type: 'predict', seq, seed, out, horizonS, dtS}
//                 seed: Float64Array from Simulator.writePredictionSeed() on the page (a copy);
//                 out: a Float64Array to fill (transferred, and sent back)
// Messages out: {type: 'ready'} once the wasm is up, {type: 'init-error', message} if not;
//               {type: 'points', seq, points, vehicles, out}: out holds
//                 [vehicle][point][x, y] with `points` points a vehicle, packed;
//               {type: 'error', seq, message, out} if the seed or the parameters were refused.
// A seed predicts the same paths here as on the page, bit for bit (the adapter's test
// prediction_from_a_seed_is_bit_identical_and_bad_seeds_throw).
import init, { Simulator } from '../pkg/fourws_wasm.js';
import { text } from './worker-messages.js';

let wasm = null;
let sim = null;

const ready = init().then(
  (w) => {
    wasm = w;
    postMessage({ type: 'ready' });
  },
  (e) => postMessage({ type: 'init-error', message: text(e) }),
);

self.onmessage = async (ev) => {
  await ready;
  if (!wasm) return;
  const m = ev.data;
  if (m.type === 'params') {
    try {
      const next = new Simulator(m.params, 4);
      if (sim) sim.free();
      sim = next;
    } catch (e) {
      postMessage({ type: 'error', seq: -1, message: 'parameters refused: ' + text(e) });
    }
    return;
  }
  if (m.type !== 'predict') return;
  const { seq, seed, out } = m;
  if (!sim) {
    postMessage({ type: 'error', seq, message: 'no parameters yet', out }, [out.buffer]);
    return;
  }
  let points;
  try {
    new Float64Array(wasm.memory.buffer).set(seed, sim.predictionSeedPtr() >>> 3); // no allocation
    points = sim.predictFromSeed(m.horizonS, m.dtS);
  } catch (e) {
    postMessage({ type: 'error', seq, message: text(e), out }, [out.buffer]);
    return;
  }
  const n = sim.vehicles;
  const mem = new Float64Array(wasm.memory.buffer); // a fresh view: memory may have grown
  const at = sim.predictionPtr() >>> 3;
  const stride = sim.predictionStride * 2;
  for (let v = 0; v < n; v++) out.set(mem.subarray(at + v * stride, at + v * stride + 2 * points), v * 2 * points);
  postMessage({ type: 'points', seq, points, vehicles: n, out }, [out.buffer]);
};
