// What the drawing workers (top-view-worker.js, plots-worker.js) share: their message loop, which
// reports a failure to the page instead of dying silently, and the snapshot answer.

export function text(e) {
  return String(e && e.message ? e.message : e);
}

/** Runs `handle(message)` for each message; an exception goes to the page as {type: 'error', message}. */
export function serve(handle) {
  self.onmessage = (ev) => {
    try {
      handle(ev.data);
    } catch (e) {
      postMessage({ type: 'error', message: text(e) });
    }
  };
}

/** Answers snapshot `id` with an ImageBitmap of `canvas` (transferred), or the reason it failed. */
export function postSnapshot(canvas, id) {
  createImageBitmap(canvas).then(
    (bitmap) => postMessage({ type: 'snapshot', id, bitmap }, [bitmap]),
    (e) => postMessage({ type: 'snapshot', id, error: text(e) }),
  );
}
