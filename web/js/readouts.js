// The live readouts. Each shows human units (km/h, deg/s, m/s² and g, deg, m, ∞ when straight)
// and carries its unrounded SI value (m/s, rad/s, m/s², rad, m) in data-value. A non-finite
// value shows "—". The DOM is touched only where the text changed.

import { fixed, signed, signedAdaptive, side, DASH, DEG_PER_RAD, G } from './format.js';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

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
    sub: (v) => fixed(v, 4) + ' rad/s · ' + side(v, 1e-5, 'right', 'left', 'straight'),
    tone: (v) => side(v, 1e-5, 'tone-right', 'tone-left', ''),
  },
  {
    testid: 'lat-accel', ch: 'ay', label: 'Lat. accel. ay', si: 'm/s²',
    main: (v) => signedAdaptive(v, 2), unit: 'm/s²',
    sub: (v) => signed(v / G, 3) + ' g',
    tone: (v) => side(v, 1e-4, 'tone-right', 'tone-left', ''),
  },
  {
    testid: 'sideslip', ch: 'beta', label: 'Sideslip β', si: 'rad',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: (v) => side(v, 1e-6, 'moves right of nose', 'moves left of nose', 'moves where it points'),
  },
  {
    testid: 'radius', ch: 'radius', label: 'Turn radius', si: 'm',
    main: (v) => {
      if (v === Infinity || v === -Infinity) return '∞';
      if (!Number.isFinite(v)) return DASH;
      const a = Math.abs(v);
      return a >= 10000 ? fixed(a / 1000, 1) : a >= 100 ? fixed(a, 0) : fixed(a, 1);
    },
    unit: (v) => (Number.isFinite(v) && Math.abs(v) >= 10000 ? 'km' : 'm'),
    sub: (v) => {
      if (Number.isNaN(v)) return '';
      if (!Number.isFinite(v)) return 'driving straight';
      return 'centre ' + side(v, 0, 'to the right', 'to the left', '');
    },
  },
  {
    testid: 'roll', ch: 'phi', label: 'Roll φ', si: 'rad',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: (v) => side(v, 1e-6, 'leans right', 'leans left', 'level'),
  },
  {
    testid: 'heading', ch: 'psi', label: 'Heading ψ', si: 'rad',
    main: (v) => signed(v * DEG_PER_RAD, 1), unit: '°',
    sub: (v) => side(v, 1e-6, 'right of start', 'left of start', 'as at start'),
  },
  {
    testid: 'rear-steer', ch: 'deltaR', label: 'Rear steer δr', si: 'rad',
    main: (v) => signedAdaptive(v * DEG_PER_RAD, 2), unit: '°',
    sub: null, // phase, from Kl (see update)
    tone: null,
  },
];

export class Readouts {
  constructor(container) {
    this.items = DEFS.map((d) => {
      const root = el('div', 'readout');
      root.dataset.testid = d.testid;
      root.dataset.value = '0';
      root.dataset.unit = d.si;
      const label = el('span', 'readout-label', d.label);
      const main = el('span', 'readout-main');
      const value = el('span', 'readout-value', DASH);
      const unit = el('span', 'unit', ' ' + (typeof d.unit === 'string' ? d.unit : 'm'));
      main.append(value, unit);
      const sub = el('span', 'readout-sub', '');
      root.append(label, main, sub);
      container.append(root);
      return { def: d, root, value, unit, sub, last: { v: NaN, main: '', unit: '', sub: '', tone: '' } };
    });
    this.byId = Object.fromEntries(this.items.map((it) => [it.def.testid, it]));
  }

  /** Updates every readout from the bridge's latest sample. */
  update(bridge) {
    const kl = bridge.latest(bridge.ch.kl);
    for (const it of this.items) {
      const d = it.def;
      const v = bridge.latest(bridge.ch[d.ch]);
      if (Object.is(v, it.last.v) && d.testid !== 'rear-steer') continue;
      it.last.v = v;
      it.root.dataset.value = String(v);
      const main = d.main(v);
      this._text(it, 'value', 'main', main);
      const unit = ' ' + (typeof d.unit === 'function' ? d.unit(v) : d.unit);
      this._text(it, 'unit', 'unit', unit);
      let sub;
      let tone = d.tone ? d.tone(v) : '';
      if (d.testid === 'rear-steer') {
        sub = phaseWord(kl);
        tone = side(kl, 1e-9, 'tone-pos', 'tone-neg', '');
      } else {
        sub = Number.isFinite(v) || v === Infinity || v === -Infinity ? d.sub(v) : '';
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
      it[elKey].textContent = text;
    }
  }
}
