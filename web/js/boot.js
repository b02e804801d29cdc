// The start-up both pages share (the live simulator, app.js; the experiments, experiments/main.js):
// load the wasm adapter (with uPlot alongside), then start the page; whatever fails replaces the
// "loading" box (#boot in the markup) with what happened and what to do, never a blank page.
//
// Paths are relative to this module, so the site works under any sub-path.

const PKG_URL = new URL('../pkg/fourws_wasm.js', import.meta.url).href;
const UPLOT_URL = new URL('../vendor/uPlot.esm.js', import.meta.url).href;

/** Why a page could not start, in words for the page: a title and what to do. */
export class BootError extends Error {
  constructor(title, detail, cause) {
    super(title);
    this.title = title;
    this.detail = detail;
    this.cause = cause;
  }
}

function message(e) {
  return String(e && e.message ? e.message : e);
}

/** Imports the adapter and instantiates its WebAssembly: {api, wasm}, or a BootError. */
export async function loadModel() {
  if (typeof WebAssembly !== 'object' || typeof WebAssembly.instantiate !== 'function') {
    throw new BootError(
      'This browser cannot run WebAssembly.',
      'The vehicle model is compiled to WebAssembly. Please use a current version of Chrome, Edge, Firefox or Safari, ' +
        'and check that WebAssembly is not switched off (some locked-down or "JIT-less" browser settings disable it).',
    );
  }
  let api;
  try {
    api = await import(PKG_URL);
  } catch (e) {
    throw new BootError(
      'The model\'s code could not be loaded.',
      'The file pkg/fourws_wasm.js did not arrive (offline, moved, or not built). If you host this page, build it with ' +
        'scripts/build.sh and copy all of dist/, including pkg/. Then reload the page.',
      e,
    );
  }
  let wasm;
  try {
    wasm = await api.default();
  } catch (e) {
    const msg = message(e);
    const csp = /Content Security Policy|wasm-eval|wasm-unsafe-eval|Refused to compile/i.test(msg);
    throw new BootError(
      csp ? 'The browser refused to start the WebAssembly model.' : 'The WebAssembly model could not be loaded.',
      csp
        ? 'The site\'s Content-Security-Policy must allow WebAssembly: add \'wasm-unsafe-eval\' to script-src.'
        : 'The file pkg/fourws_wasm_bg.wasm could not be fetched or compiled (' + msg + '). Check your connection or ' +
            'the hosting (the file must be served, ideally as application/wasm), then reload the page.',
      e,
    );
  }
  return { api, wasm };
}

/** uPlot's ES module, or null (the pages then run without plots and say so in the console). */
export async function loadUPlot() {
  try {
    return (await import(UPLOT_URL)).default;
  } catch (e) {
    console.warn('fourws: uPlot did not load, plots are off:', e);
    return null;
  }
}

/**
 * Turns the "loading" box into an error box: `title`, `detail`, and `hint` (what still works);
 * `bodyClass` goes on <body> so the page's CSS can hide what cannot work.
 */
export function showBootError(title, detail, { hint = '', bodyClass = '' } = {}) {
  const boot = document.getElementById('boot');
  if (!boot) return;
  boot.hidden = false;
  boot.className = 'boot boot-error';
  document.getElementById('boot-title').textContent = title;
  document.getElementById('boot-detail').textContent = detail;
  document.getElementById('boot-hint').textContent = hint;
  if (bodyClass) document.body.classList.add(bodyClass);
}

/**
 * Runs a page's start-up: `load()` (resolves to what `start` needs; may throw a BootError) while
 * uPlot loads (unless `uPlot` is false: the live page draws its own plots), then
 * `start(loaded, uPlot)`; on success hides the loading box. `what` names the page in messages
 * ("The simulator"); `onError` runs after an error box is shown.
 */
export async function boot({ what, load, start, hint = '', bodyClass = '', onError = () => {}, uPlot = true }) {
  const fail = (title, detail) => {
    showBootError(title, detail, { hint, bodyClass });
    onError();
  };
  const uPlotPromise = uPlot ? loadUPlot() : Promise.resolve(null);
  let loaded;
  try {
    loaded = await load();
  } catch (e) {
    if (e instanceof BootError) {
      fail(e.title, e.detail);
      if (e.cause) console.warn('fourws:', e.cause);
    } else {
      fail(what + ' could not start.', message(e));
    }
    return;
  }
  try {
    start(loaded, await uPlotPromise);
    document.getElementById('boot').hidden = true;
    // boot-check.js may have feared the modules would not run (an opaque origin whose host sends
    // CORS headers runs them after all): they did.
    if (bodyClass) document.body.classList.remove(bodyClass);
  } catch (e) {
    console.warn('fourws: start failed:', e);
    fail(what + ' could not start.', message(e) +
      ' — this page and its WebAssembly model may be from different versions; reload, or rebuild the site.');
  }
}
