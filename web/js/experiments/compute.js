// The experiment runs, shared by the worker (worker.js) and the main-thread fallback (engine.js).
//
// One call of the adapter's runExperiment per Kl, so that a worker can look for a newer request
// between two cars and drop a stale one, and so that one car leaving the model's range (the
// adapter throws) costs only its own series.

const paramsCache = new Map();

/** The named parameter set ('paper' | 'damped'), fetched once from the adapter. */
export function presetParams(api, name) {
  if (!paramsCache.has(name)) paramsCache.set(name, api.presetParams(name));
  return paramsCache.get(name);
}

// The catalog (figures, labels, colours, notes) is a static file written by scripts/build.sh from
// the core (fourws_core::experiments::write_catalog_json), so that its text is not in the wasm the
// main page loads. Relative to this module: works under any sub-path, in the worker too.
const CATALOG_URL = new URL('../../experiments-catalog.json', import.meta.url);

/** The experiments catalog, fetched once. */
let catalogPromise = null;
export function loadCatalog() {
  if (!catalogPromise) {
    catalogPromise = fetch(CATALOG_URL).then((r) => {
      if (!r.ok) throw new Error('experiments-catalog.json: HTTP ' + r.status + ' (rebuild the site: scripts/build.sh)');
      return r.json();
    });
    catalogPromise.catch(() => {
      catalogPromise = null; // a later call may try again
    });
  }
  return catalogPromise;
}

/** What the page needs besides the runs: the catalog, and from the adapter its channels and version. */
export async function describe(api) {
  return {
    catalog: await loadCatalog(),
    channels: api.channelList().map((c) => ({ name: c.name, unit: c.unit })),
    version: typeof api.version === 'function' ? api.version() : '',
  };
}

function message(e) {
  return String(e && e.message ? e.message : e);
}

/**
 * Runs `job` = {input, kls, speed, amplitudeDeg, preset, durationS, dtS, every, method?} (method:
 * 'dense', the adapter's default, or 'rk4').
 * `hooks.between(done, total)` is awaited after each car (the worker yields there; it returns
 * true to stop: a newer request came). Resolves to null when stopped, else to
 * {data: Float64Array [car][sample][channel] of the cars that ran, ran: [index into job.kls],
 *  failed: [{kl, message}], samples, channels, ms}.
 */
export async function compute(api, job, hooks = {}) {
  const t0 = performance.now();
  const params = presetParams(api, job.preset);
  const parts = [];
  const ran = [];
  const failed = [];
  const total = job.kls.length;
  for (let i = 0; i < total; i++) {
    const kl = job.kls[i];
    try {
      parts.push(api.runExperiment({
        input: job.input,
        kls: [kl],
        speed: job.speed,
        duration: job.durationS,
        dt: job.dtS,
        amplitudeDeg: job.amplitudeDeg,
        every: job.every,
        params,
        ...(job.method ? { method: job.method } : {}),
      }));
      ran.push(i);
    } catch (e) {
      failed.push({ kl, message: message(e) });
    }
    if (hooks.between && (await hooks.between(i + 1, total))) return null;
  }
  const ms = performance.now() - t0;
  const per = parts.length ? parts[0].length : 0;
  const data = new Float64Array(per * parts.length);
  parts.forEach((p, k) => data.set(p, k * per));
  return { data, ran, failed, perCar: per, ms };
}
