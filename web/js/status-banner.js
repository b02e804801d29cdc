// The banner shown when the adapter reports a status other than 0 (MODEL.md §7, API.md status()).

const TEXT = {
  1: ['Outside the model\'s range: tyre slip past its peak.',
    'A tyre is sliding beyond the slip angle where its grip peaks, where the paper\'s cubic tyre law stops being ' +
      'realistic. Steer less or drive slower.'],
  2: ['Vehicle spun.',
    'The car slides sideways by more than 30°: the model is past its range, so the run is paused. ' +
      'Press Reset to start again (or Play to watch what the equations do next).'],
  3: ['Stopped: the state became non-finite — press Reset.',
    'The numbers of the simulation overflowed, so the car is frozen where it was. Press Reset to start again.'],
};

export class StatusBanner {
  constructor(root, titleEl, detailEl) {
    this.root = root;
    this.titleEl = titleEl;
    this.detailEl = detailEl;
    this.code = 0;
    this.message = '';
    this.who = '';
  }

  /**
   * Shows the banner for status `code` (0 hides it); `message` is the adapter's own text; `who`
   * names the vehicle in compare mode ('' for the single car).
   */
  show(code, message, who = '') {
    const msg = message || '';
    if (code === this.code && msg === this.message && who === this.who) return;
    this.code = code;
    this.message = msg;
    this.who = who;
    if (!code) {
      this.root.hidden = true;
      this.root.dataset.status = '0';
      return;
    }
    const [title, detail] = TEXT[code] || ['The simulation reports a problem (status ' + code + ').', ''];
    this.titleEl.textContent = (who ? who + ': ' : '') + title;
    this.detailEl.textContent = detail + (msg && msg !== title ? ' (Model: ' + msg + ')' : '');
    this.root.classList.toggle('is-error', code >= 2);
    this.root.dataset.status = String(code);
    this.root.hidden = false;
  }

  /** A problem of the page itself (not a model status). */
  error(title, detail) {
    this.code = -1;
    this.message = '';
    this.titleEl.textContent = title;
    this.detailEl.textContent = detail;
    this.root.classList.add('is-error');
    this.root.dataset.status = 'error';
    this.root.hidden = false;
  }
}
