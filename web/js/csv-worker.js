// Makes the run CSV off the page's thread: ten minutes of four cars is 240 000 rows and about
// 180 MB of text, seconds of work that froze the page when it was done there. The page posts
// a copy of the run (RunHistory.snapshot(), its buffers transferred) and the channel list; the
// worker answers with progress messages and then the finished Blob.
import { csvPartsOf } from './history.js';

self.onmessage = (ev) => {
  const { id, snapshot, channels } = ev.data;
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
