// The banner shown when the adapter reports a status other than 0 (MODEL.md §7, API.md status()),
// or when the page finds a readout beyond what a car can do (code BEYOND, readouts.js PLAUSIBLE), or
// a turn harder than a road tyre's grip allows (code GRIP).
import { G } from './format.js';

const TEXT = {
  1: ['Outside the model\'s range: tyre slip past its peak.',
    'A tyre is sliding beyond the slip angle where its grip peaks, where the paper\'s cubic tyre law stops being ' +
      'realistic. Steer less or drive slower.'],
  2: ['Vehicle spun.',
    'The car slides sideways by more than 30°: the model is past its range, so the run paused when it happened. ' +
      'Press Reset to start again (or Play to watch what the equations do next).'],
  3: ['Stopped: the state became non-finite — press Reset.',
    'The numbers of the simulation overflowed, so the car is frozen where it was. Press Reset to start again.'],
  4: ['Outside the model\'s range: the numbers are no longer physical.',
    'A value is beyond what a car can do (over 360 km/h, more than a turn a second, 5 g, or 45° of roll): the ' +
      'equations have left the range where they describe a car, so the run paused when it happened, and such readouts show their bound. ' +
      'Press Reset to start again (your settings are kept), or Play to watch what the equations do next.'],
  // 5 (GRIP): gripText(params), which depends on the car.
};

/**
 * The GRIP banner's words for the car `p` (the adapter's parameter object): the grip a road tyre
 * has scales with gravity (the page's limit is 1 g of the car's own), and the paper's cubic tyre
 * peaks at `(2/3)·C1·√(C1/(3·C3))` whatever its load, so its axles hold at most
 * `2·F_peak·L/(M·lever)` in a turn: about 2.9 g for the paper's car (the steady solver reaches
 * 2.6 g with the saturating tyre; roll and load transfer take the rest).
 */
export function gripText(p) {
  const peak = (c1, c3) => (c3 > 0 ? (2 / 3) * c1 * Math.sqrt(c1 / (3 * c3)) : Infinity);
  const m = p.mass_sprung_kg + p.mass_unsprung_kg, l = p.a_m + p.b_m;
  const hold = Math.min(2 * peak(p.c1_front_n_per_rad, p.c3_front_n_per_rad3) * l / (m * p.b_m),
    2 * peak(p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3) * l / (m * p.a_m)) / G;
  const allow = Number.isFinite(hold) ? 'its peaks allow about ' + hold.toFixed(1) + ' g on this car' : 'with C3 = 0 it has no peak at all';
  const standard = Math.abs(p.gravity_m_s2 - G) < 0.01 * G; // the paper's 9.81 is Earth's
  const limit = standard ? '1' : (p.gravity_m_s2 / G).toPrecision(2);
  return ['More grip than a road tyre has: lateral acceleration over ' + limit + ' g.',
    // Short enough for a phone on its side to keep a usable top view under it (compact-layout.spec).
    (standard ? 'Road tyres hold about 0.8 to 1 g' : 'Road tyres hold about 0.8 to 1 times gravity (here ' + p.gravity_m_s2 + ' m/s²)') +
      '; the paper\'s tyre law has no friction limit (' + allow + ', whatever the load), so the model turns harder ' +
      'than a real car, which would slide here.'];
}

/** The page's own code (after the adapter's 0…3): a readout beyond PLAUSIBLE while the model reports 0 or 1. */
export const BEYOND = 4;
/** The page's own note while the model reports 0: |ay| past a road tyre's grip (app.js GRIP_G). */
export const GRIP = 5;
/** Codes that inform (the run goes on, the banner is not an error's). */
const NOTES = [1, GRIP];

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
   * names the vehicle in compare mode ('' for the single car); `text`, [title, detail], stands
   * in for the code's own words (GRIP's, which depend on the car).
   */
  show(code, message, who = '', text = null) {
    const msg = message || '';
    const words = text || TEXT[code];
    const key = words ? words.join('\n') : '';
    if (code === this.code && msg === this.message && who === this.who && key === this.wordsKey) return;
    this.wordsKey = key;
    this.code = code;
    this.message = msg;
    this.who = who;
    if (!code) {
      this.root.hidden = true;
      this.root.dataset.status = '0';
      return;
    }
    const [title, detail] = words || ['The simulation reports a problem (status ' + code + ').', ''];
    this.titleEl.textContent = (who ? who + ': ' : '') + title;
    // The model's own words; long decimals ("t = 21.814500000003676 s") cut to three places.
    const said = msg.replace(/(\d\.\d{3})\d+/g, '$1');
    this.detailEl.textContent = detail + (said && said !== title ? ' (Model: ' + said + ')' : '');
    this.root.classList.toggle('is-error', !NOTES.includes(code));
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
