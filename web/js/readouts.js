// The live readouts. Each shows human units (km/h, deg/s, m/s² and g, deg, m, "> 10 km" when nearly
// straight, ∞ when straight) and carries its unrounded SI value (m/s, rad/s, m/s², rad, m) in
// data-value. A non-finite value shows "—". The DOM is touched only where the text changed.
//
// Compare mode shows the same quantities as a table, one column per vehicle; its cells are
// data-testid'd like the single readouts with the vehicle index appended (radius-0, yaw-rate-2, …).

import { fixed, signed, signedAdaptive, side, DASH, DEG_PER_RAD, G } from './format.js';
import { klLabel } from './vehicles.js';
import { setLiveText } from './live-text.js';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

/**
 * Magnitudes (SI, by channel key) beyond which a value is no longer a car's: the model is far past
 * its range (a tyre way beyond its peak, a spin). Such a readout shows the bound (">360 km/h",
 * "beyond the model's range") instead of the number, and carries data-range="beyond"; its
 * data-value keeps the raw number. 100 m/s is well above the 60 m/s hard limit of the target speed;
 * 2π rad/s is a full turn per second; 50 m/s² five times the grip of a road tyre; 45° of roll a car
 * that would have rolled over.
 */
export const PLAUSIBLE = { speed: 100, r: 2 * Math.PI, ay: 50, phi: Math.PI / 4 };

/** Whether `v` of channel key `ch` lies beyond PLAUSIBLE (never for a non-finite value). */
export function beyondRange(ch, v) {
  const lim = PLAUSIBLE[ch];
  return lim !== undefined && Number.isFinite(v) && Math.abs(v) > lim;
}

/** The bound as the readout shows it, short: ">360", "<−50" (with a space "< −360 deg/s" was
 *  cut to "< −360 de…" in the readouts' boxes of 90 px). */
function boundText(d, v) {
  const lim = PLAUSIBLE[d.ch];
  return (v > 0 ? '>' : '<') + d.main(v > 0 ? lim : -lim).replace(/\.0+$/, '');
}

/** An angle in (−π, π]. */
function wrapAngle(a) {
  if (!Number.isFinite(a) || (a > -Math.PI && a <= Math.PI)) return a;
  const w = a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
  return w <= -Math.PI ? w + 2 * Math.PI : w;
}

const BEYOND = 'beyond the model\'s range';
// Below 1 cm/s the car is at rest, where its sideslip atan2(v, u) and turn radius mean nothing: a
// car braked to rest in a turn read "90°, moves right of nose" and "1.7 m" as its u and v decayed
// at different rates. Readouts marked atRest show a dash and "at rest" there (data-value keeps the
// number).
const STILL_M_S = 0.01;
const AT_REST = 'at rest';
const SHOWN_ZERO = /^[+\u2212-]?0(\.0*)?$/; // a readout's number that reads as zero ("0.00", "0.0")
const STRAIGHT_M = 10000; // a turn radius from which the readouts say "> 10 km"

const phaseWord = (kl) => side(kl, 1e-9, 'same phase as front', 'opposite to front', '2WS: rear fixed');

/** Readout definitions: channel key (SimBridge.ch), label, SI unit, and the human formatting. */
const DEFS = [
  {
    testid: 'speed', ch: 'speed', label: 'Speed', si: 'm/s',
    main: (v) => fixed(v * 3.6, 1), unit: 'km/h',
    sub: (v) => fixed(v, 2) + ' m/s',
  },
  {
    testid: 'yaw-rate', ch: 'r', label: 'Yaw rate r', si: 'rad/s',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: 'deg/s',
    sub: (v, z) => fixed(v, 4) + ' rad/s · ' + side(z ? 0 : v, 1e-5, 'right', 'left', 'straight'),
    tone: (v) => side(v, 1e-5, 'tone-right', 'tone-left', ''),
  },
  {
    testid: 'lat-accel', ch: 'ay', label: 'Lat. accel. ay', si: 'm/s²',
    main: (v) => signedAdaptive(v, 2), unit: 'm/s²',
    sub: (v) => signed(v / G, 3) + ' g',
    tone: (v) => side(v, 1e-4, 'tone-right', 'tone-left', ''),
  },
  {
    testid: 'sideslip', ch: 'beta', label: 'Sideslip β', si: 'rad', atRest: true,
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: (v, z) => side(z ? 0 : v, 1e-6, 'moves right of nose', 'moves left of nose', 'moves where it points'),
  },
  {
    // From 10 km up (a yaw rate of 0.1 deg/s at 20 m/s) the car drives nearly straight: the readout
    // says "> 10 km" rather than a number of kilometres that grows without bound as r goes to 0.
    testid: 'radius', ch: 'radius', label: 'Turn radius', si: 'm', atRest: true,
    main: (v) => {
      if (v === Infinity || v === -Infinity) return '∞';
      if (!Number.isFinite(v)) return DASH;
      const a = Math.abs(v);
      return a >= STRAIGHT_M ? '> 10' : a >= 100 ? fixed(a, 0) : fixed(a, 1);
    },
    unit: (v) => (Number.isFinite(v) && Math.abs(v) >= STRAIGHT_M ? 'km' : 'm'),
    sub: (v) => {
      if (Number.isNaN(v)) return '';
      if (!Number.isFinite(v)) return 'driving straight';
      return Math.abs(v) >= STRAIGHT_M ? 'nearly straight' : 'centre ' + side(v, 0, 'to the right', 'to the left', '');
    },
  },
  {
    testid: 'roll', ch: 'phi', label: 'Roll φ', si: 'rad',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: (v, z) => side(z ? 0 : v, 1e-6, 'leans right', 'leans left', 'level'),
  },
  {
    // Shown within ±180° (where the car points), with how far it has turned once that is past
    // 180° (a right turn then points "left of start": said why); data-value keeps ψ itself.
    testid: 'heading', ch: 'psi', label: 'Heading ψ', si: 'rad',
    main: (v) => signed(wrapAngle(v) * DEG_PER_RAD, 1), unit: '°',
    sub: (v, z) => {
      const where = side(z ? 0 : wrapAngle(v), 1e-6, 'right of start', 'left of start', 'as at start');
      if (!(Math.abs(v) > Math.PI)) return where;
      return where + ' · turned ' + fixed(Math.abs(v) * DEG_PER_RAD, 0) + '° ' + (v > 0 ? 'right' : 'left');
    },
  },
  {
    testid: 'rear-steer', ch: 'deltaR', label: 'Rear steer δr', si: 'rad',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: null, // phase, from Kl (see update)
    tone: null,
  },
];
const DEF_OF_CHANNEL = Object.fromEntries(DEFS.map((d) => [d.ch, d]));

/** The bound channel `ch`'s readout shows for a value beyond it of the sign of `v` (">+50", "<−360"), in the
 *  readout's units: for the plots' headers, as the readouts say it. */
export function boundOf(ch, v) {
  return boundText(DEF_OF_CHANNEL[ch], v);
}

export class Readouts {
  constructor(container) {
    this.items = DEFS.map((d) => {
      const root = el('div', 'readout');
      root.dataset.testid = d.testid;
      root.dataset.value = '0';
      root.dataset.unit = d.si;
      const label = el('span', 'readout-label', d.label);
      const main = el('span', 'readout-main live-text'); // laid out alone when it changes (style.css)
      const value = el('span', 'readout-value', DASH);
      const unit = el('span', 'unit', ' ' + (typeof d.unit === 'string' ? d.unit : 'm'));
      main.append(value, unit);
      const sub = el('span', 'readout-sub live-text', '');
      root.append(label, main, sub);
      container.append(root);
      return { def: d, root, value, unit, sub, last: { v: NaN, rest: false, main: '', unit: '', sub: '', tone: '' } };
    });
    this.byId = Object.fromEntries(this.items.map((it) => [it.def.testid, it]));
  }

  /** Updates every readout from the bridge's latest sample. */
  update(bridge) {
    const kl = bridge.latest(bridge.ch.kl);
    const still = bridge.latest(bridge.ch.speed) < STILL_M_S;
    for (const it of this.items) {
      const d = it.def;
      const v = bridge.latest(bridge.ch[d.ch]);
      const rest = !!d.atRest && still;
      if (Object.is(v, it.last.v) && rest === it.last.rest && d.testid !== 'rear-steer') continue;
      it.last.v = v;
      it.last.rest = rest;
      it.root.dataset.value = String(v);
      const beyond = beyondRange(d.ch, v);
      if (beyond !== (it.root.dataset.range === 'beyond')) it.root.dataset.range = beyond ? 'beyond' : '';
      const main = rest ? DASH : beyond ? boundText(d, v) : d.main(v);
      this._text(it, 'value', 'main', main);
      const unit = ' ' + (typeof d.unit === 'function' ? d.unit(v) : d.unit);
      this._text(it, 'unit', 'unit', unit);
      // A value shown as zero gets no side word and no side colour: "0.00 deg/s · right" read as
      // a contradiction (the words' thresholds lay below the shown digits).
      const zero = !beyond && SHOWN_ZERO.test(main);
      let sub;
      let tone = d.tone && !beyond && !zero && !rest ? d.tone(v) : '';
      if (rest) {
        sub = AT_REST;
      } else if (d.testid === 'rear-steer') {
        sub = phaseWord(kl);
        tone = side(kl, 1e-9, 'tone-pos', 'tone-neg', '');
      } else if (beyond) {
        sub = BEYOND;
      } else {
        sub = Number.isFinite(v) || v === Infinity || v === -Infinity ? d.sub(v, zero) : '';
      }
      this._text(it, 'sub', 'sub', sub);
      if (tone !== it.last.tone) {
        if (it.last.tone) it.root.classList.remove(it.last.tone);
        if (tone) it.root.classList.add(tone);
        it.last.tone = tone;
      }
    }
  }

  _text(it, elKey, lastKey, text) {
    if (it.last[lastKey] !== text) {
      it.last[lastKey] = text;
      setLiveText(it[elKey], text);
    }
  }
}

/** Short quantity names and display units for the table rows (the cells hold the numbers). */
const ROW = {
  speed: ['Speed', 'km/h'],
  'yaw-rate': ['Yaw rate', 'deg/s'],
  'lat-accel': ['Lat. accel.', 'm/s²'],
  sideslip: ['Sideslip', '°'],
  radius: ['Radius', 'm'],
  roll: ['Roll', '°'],
  heading: ['Heading', '°'],
  'rear-steer': ['Rear steer', '°'],
};

/** The compare-mode table: a row per quantity, a column per vehicle slot. */
export class CompareReadouts {
  constructor(container, slots) {
    this.slots = slots;
    const table = el('table', 'compare-table');
    table.dataset.testid = 'compare-readouts';
    const cap = el('caption', 'sr-only', 'Live values of each compared vehicle');
    const head = el('tr');
    const corner = el('th', 'corner');
    corner.append(el('span', 'sr-only', 'Quantity'));
    corner.scope = 'col';
    head.append(corner);
    this.heads = [];
    for (let v = 0; v < slots; v++) {
      const th = el('th', 'veh-col veh-' + v);
      th.scope = 'col';
      const sw = el('span', 'swatch swatch-veh veh-' + v);
      sw.setAttribute('aria-hidden', 'true');
      const name = el('span', 'veh-name-text', '');
      const line = el('span', 'veh-name');
      line.append(sw, name);
      const phase = el('span', 'veh-phase', '');
      th.append(line, phase);
      head.append(th);
      this.heads.push({ th, name, phase, kl: NaN });
    }
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    this.cells = [];
    for (const d of DEFS) {
      const tr = el('tr');
      const [label, unit] = ROW[d.testid] || [d.label, d.si];
      const th = el('th', '', label + ' ');
      th.scope = 'row';
      th.append(el('span', 'unit', unit));
      tr.append(th);
      for (let v = 0; v < slots; v++) {
        const td = el('td', 'veh-' + v);
        const num = el('span', 'live-text', DASH); // laid out alone when it changes (style.css)
        td.append(num);
        td.dataset.testid = d.testid + '-' + v;
        td.dataset.value = '0';
        td.dataset.unit = d.si;
        tr.append(td);
        this.cells.push({ def: d, v, td, num, last: NaN, rest: false, text: DASH });
      }
      tbody.append(tr);
    }
    table.append(cap, thead, tbody);
    container.append(table);
    this.table = table;
    this.columns = [...table.querySelectorAll('tr')].map((tr) => [...tr.children].slice(1));
  }

  /** n slots in use, shown[v] drawn (rare path). */
  configure(n, shown) {
    for (const row of this.columns) {
      row.forEach((cell, v) => {
        cell.hidden = v >= n;
        cell.classList.toggle('is-hidden', !shown[v]);
      });
    }
    this.heads.forEach((h, v) => {
      h.th.title = shown[v] ? '' : 'hidden in the view and the plots';
    });
  }

  /** Updates the cells of the first `n` vehicles from the bridge's latest samples. */
  update(bridge, n) {
    for (let v = 0; v < n; v++) {
      const kl = bridge.latest(bridge.ch.kl, v);
      const h = this.heads[v];
      if (!Object.is(kl, h.kl)) {
        h.kl = kl;
        h.name.textContent = Number.isFinite(kl) ? 'Kl ' + signed(kl, 2).replace(/^0\.00$/, '0') : 'Kl —';
        h.phase.textContent = kl < -1e-9 ? 'opposite phase' : kl > 1e-9 ? 'same phase' : '2WS';
        h.th.setAttribute('aria-label', 'Car ' + (h.th.cellIndex) + ', ' + klLabel(kl));
      }
    }
    for (const c of this.cells) {
      if (c.v >= n) continue;
      const v = bridge.latest(bridge.ch[c.def.ch], c.v);
      const rest = !!c.def.atRest && bridge.latest(bridge.ch.speed, c.v) < STILL_M_S;
      if (Object.is(v, c.last) && rest === c.rest) continue;
      c.last = v;
      c.rest = rest;
      c.td.dataset.value = String(v);
      const beyond = beyondRange(c.def.ch, v);
      if (beyond !== (c.td.dataset.range === 'beyond')) c.td.dataset.range = beyond ? 'beyond' : '';
      const title = beyond ? BEYOND : rest ? AT_REST : '';
      if (title !== c.td.title) c.td.title = title;
      let text = rest ? DASH : beyond ? boundText(c.def, v) : c.def.main(v);
      if (!rest && c.def.testid === 'radius' && Number.isFinite(v) && Math.abs(v) >= STRAIGHT_M) text = '>10 km'; // the row's unit is m
      if (text !== c.text) {
        c.text = text;
        setLiveText(c.num, text);
      }
    }
  }
}
