// The parameter panel: every vehicle parameter of paramSchema() (Table 1 of the paper and the
// MODEL.md §9 additions) and the three model options of optionSchema(), grouped, each with its
// symbol, unit, allowed range, the paper's value and its one-line meaning.
//
// Editing: a field is checked as it is typed (number, range, then the whole set with the adapter's
// validateParams for the cross-field rules; the message appears next to the field it names), and
// applied when it is committed (Enter, leaving the field, choosing an option) if the whole set is
// valid: `onApply(params)` then calls Simulator.setParams (the motion is kept). An invalid set is
// never applied — the simulation keeps the last valid parameters — and what the user typed stays in
// its field. "Paper values" and "Damped" load the adapter's presets; a JSON file in the format
// `fourws params` prints can be loaded (keys left out take the paper's values, as the CLI's
// --params does) and the parameters in force saved as such a file.

import { errorText, fieldsNamed } from './url-state.js';
import { numText } from './vehicles.js';

/** Where the drawer (style.css: min(480px, 100vw) wide) leaves the page behind it less than a
 * fifth of the window: there it is modal. */
const DRAWER_COVERS_QUERY = '(max-width: 600px)';

/** Groups, by parameter name; anything not listed goes to "Other". */
const GROUPS = [
  ['Mass and inertia', ['mass_unsprung_kg', 'mass_sprung_kg', 'iz_kgm2', 'ix_sprung_kgm2', 'iy_sprung_kgm2', 'ixz_sprung_kgm2', 'gravity_m_s2']],
  ['Geometry', ['a_m', 'b_m', 'track_m', 'wheel_radius_m', 'hcg_m', 'hsg_m', 'h_m', 'c_m']],
  ['Tyres', ['tyre_model', 'c1_front_n_per_rad', 'c1_rear_n_per_rad', 'c3_front_n_per_rad3', 'c3_rear_n_per_rad3']],
  ['Aerodynamics', ['aero_model', 'air_density_kg_m3', 'cx', 'cy', 'area_x_m2', 'area_y_m2']],
  ['Suspension (roll and pitch)', ['k_roll_nm_per_rad', 'k_pitch_nm_per_rad', 'c_roll_nms_per_rad', 'c_pitch_nms_per_rad', 'krsf']],
  ['Driveline, engine and brakes', ['i_wheel_front_kgm2', 'i_driveline_kgm2', 'rr_offset_m', 'brake_front_share', 'engine_model', 'engine_torque_nm',
    'gear_ratio', 'final_drive_ratio', 'driveline_efficiency', 'engine_pmax_kw', 'engine_np_rpm', 'engine_c1', 'engine_c2']],
  ['Low speed and speed tracking', ['u_floor_m_s', 'standstill_blend_m_s', 'standstill_friction_m_s', 'kinematic_relax_s',
    'track_tau_s', 'track_accel_max_m_s2', 'track_decel_max_m_s2', 'track_stop_decel_m_s2', 'track_retard_torque_nm']],
];

const OPTION_DOCS = {
  tyre_model: 'Lateral tyre law: paper = the cubic −(C1·α − C3·α³), which loses force past its peak; saturate = the cubic held at its peak.',
  aero_model: 'Drag law: quadratic = ½ρ·Cx·Ax·u|u|; paper_linear = ½ρ·Cx·Ax·u as eq. (23) prints it.',
  engine_model: 'Engine torque law: constant = throttle × Me; curve = the power curve (30)–(31). The page\'s speed tracking drives with it at full throttle at most, so a weaker engine (or the curve past its peak power) holds a lower speed than the target.',
};

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

function rangeText(min, max) {
  const f = (x) => {
    const a = Math.abs(x);
    const s = a >= 1e5 ? a.toExponential().replace('e+', 'e') : String(a);
    return (x < 0 ? '−' : '') + s;
  };
  return f(min) + ' … ' + f(max);
}

/**
 * Problems JSON.parse passes over in a flat parameter file, in the CLI's words: a key given twice
 * (the last would win unseen) and a number beyond a double (1e400 reads as Infinity). Scans the
 * text once for the top-level keys and their lines; null when there is nothing to say.
 */
export function paramsFileProblem(text, obj) {
  const lines = new Map(); // key → the line it is first given on
  let depth = 0;
  let line = 1;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '\n') line++;
    else if (c === '{' || c === '[') depth++;
    else if (c === '}' || c === ']') depth--;
    else if (c === '"') {
      let j = i + 1;
      while (j < text.length && text[j] !== '"') j += text[j] === '\\' ? 2 : 1;
      let k = j + 1;
      while (k < text.length && ' \t\r\n'.includes(text[k])) k++;
      if (depth === 1 && text[k] === ':') {
        const key = JSON.parse(text.slice(i, j + 1));
        if (lines.has(key)) return 'field "' + key + '" is given twice (lines ' + lines.get(key) + ', ' + line + ')';
        lines.set(key, line);
      }
      i = j;
    }
  }
  for (const [key, v] of Object.entries(obj)) {
    if (typeof v === 'number' && !Number.isFinite(v)) {
      return 'field "' + key + '" is a number beyond the range of a double (line ' + lines.get(key) +
        '); every parameter is a finite number in its range';
    }
  }
  return null;
}

/** The parameters as `fourws params` prints them (pretty JSON, floats with a decimal point). */
export function paramsJson(params, schema, options) {
  const num = (v) => (Number.isInteger(v) && Math.abs(v) < 1e16 ? v.toFixed(1) : String(v));
  const lines = [];
  for (const s of schema) lines.push('  ' + JSON.stringify(s.name) + ': ' + num(params[s.name]));
  for (const o of options) lines.push('  ' + JSON.stringify(o.name) + ': ' + JSON.stringify(params[o.name]));
  return '{\n' + lines.join(',\n') + '\n}\n';
}

export class ParamsPanel {
  /**
   * @param root the drawer (<aside id="params-panel">)
   * @param opener the button that opens it
   * @param api the adapter (paramSchema, optionSchema, presetParams, validateParams)
   * @param on {apply(params) → throws on refusal, save(text, filename)}
   */
  constructor(root, opener, api, on) {
    this.root = root;
    this.opener = opener;
    this.api = api;
    this.on = on;
    this.schema = api.paramSchema();
    this.options = api.optionSchema();
    this.paper = api.presetParams('paper');
    this.damped = api.presetParams('damped');
    this.names = [...this.schema.map((s) => s.name), ...this.options.map((o) => o.name)];
    this.applied = { ...this.paper };
    this.fields = new Map();

    this.status = root.querySelector('#params-status');
    const groupsEl = root.querySelector('#params-groups');
    const bySpec = new Map(this.schema.map((s) => [s.name, s]));
    const byOption = new Map(this.options.map((o) => [o.name, o]));
    const placed = new Set();
    const groups = GROUPS.map(([title, names]) => [title, names.filter((n) => bySpec.has(n) || byOption.has(n))]);
    const rest = this.names.filter((n) => !GROUPS.some(([, names]) => names.includes(n)));
    if (rest.length) groups.push(['Other', rest]);
    for (const [title, names] of groups) {
      if (!names.length) continue;
      const box = el('details', 'param-group');
      box.open = true;
      const sum = el('summary', '', title);
      const count = el('span', 'muted param-count', '');
      sum.append(count);
      box.append(sum);
      const list = el('div', 'param-list');
      box.append(list);
      for (const n of names) {
        if (placed.has(n)) continue;
        placed.add(n);
        list.append(bySpec.has(n) ? this._numberField(bySpec.get(n)) : this._optionField(byOption.get(n)));
      }
      box.dataset.group = title;
      this.fields.forEach((f) => {
        if (!f.group && names.includes(f.name)) f.group = count;
      });
      groupsEl.append(box);
    }

    root.querySelector('#params-reset').addEventListener('click', () => this._load({ ...this.paper }, 'the paper\'s values (Table 1)'));
    root.querySelector('#params-damped').addEventListener('click', () => this._load({ ...this.damped }, 'the damped preset (roll and pitch damping, ζ ≈ 0.3)'));
    root.querySelector('#params-save').addEventListener('click', () => this._save());
    // A whole set loaded over edited values can be taken back (the address is rewritten at once,
    // so the browser's Back would not bring them back).
    this.undoButton = root.querySelector('#params-undo');
    this._undoTo = null;
    this.undoButton.addEventListener('click', () => {
      const back = this._undoTo;
      if (back) this._load(back, 'the values from before');
      // Undo hides itself: focus goes to the drawer's first button, not to the page's body.
      if (this.undoButton.hidden) root.querySelector('#params-reset').focus();
    });
    const file = root.querySelector('#params-file');
    file.addEventListener('change', () => {
      const f = file.files && file.files[0];
      file.value = '';
      if (f) this._loadFile(f);
    });
    root.querySelector('#params-close').addEventListener('click', () => this.open(false));
    opener.addEventListener('click', () => this.open(root.hidden));
    root.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') {
        e.stopPropagation();
        this.open(false);
      }
    });
    // Esc closes it wherever the focus is (on a wide window the page beside it stays usable).
    document.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && !root.hidden && !e.defaultPrevented) this.open(false);
    });
    // Where the drawer covers the whole window (a phone), the page behind it is inert: the
    // keyboard cannot reach the controls it hides. The query is the stylesheet's.
    this._covers = matchMedia(DRAWER_COVERS_QUERY);
    this._covers.addEventListener('change', () => this._coverPage(!root.hidden));
    this._show(this.applied);
    this._say('Using the paper\'s values (Table 1).', '');
  }

  open(on) {
    this.root.hidden = !on;
    this.opener.setAttribute('aria-expanded', on ? 'true' : 'false');
    document.body.classList.toggle('params-open', on);
    this._coverPage(on);
    if (on) {
      const first = this.root.querySelector('#params-reset');
      if (first) first.focus();
    } else if (document.activeElement && this.root.contains(document.activeElement)) {
      this.opener.focus();
    }
  }

  /** Makes everything but the drawer inert while it is open and covers the window. */
  _coverPage(open) {
    const cover = open && this._covers && this._covers.matches;
    for (const e of document.body.children) {
      if (e !== this.root && !e.contains(this.root) && e.tagName !== 'SCRIPT') e.inert = cover;
    }
  }

  /**
   * A field's row: the label (symbol and headline) for `input`, `shown` (the input, with its unit
   * if any), a line of detail and the field's message line, which the input names as its
   * description with the detail (the message is read out when it changes). Registers the field; returns it.
   */
  _field(name, kind, spec, input, shown, sym, head, meta) {
    const row = el('div', 'param');
    row.dataset.name = name;
    const id = 'param-' + name;
    const label = el('label', 'param-label');
    label.htmlFor = id;
    label.append(el('span', 'param-sym', sym), el('span', 'param-head', head));
    input.id = id;
    input.dataset.testid = id;
    const msg = el('div', 'param-msg', '');
    msg.id = 'param-msg-' + name;
    msg.dataset.testid = msg.id;
    // Not a live region: the drawer's status (role="status") says the same problem with the
    // field's name, and a screen reader read every bad value twice. The input's description
    // carries it for whoever comes back to the field.
    // Described by its message, then by its detail line (unit, allowed range, the paper's value):
    // a screen reader read about 50 values without a unit.
    const detail = el('div', 'param-meta', meta);
    detail.id = 'param-meta-' + name;
    input.setAttribute('aria-describedby', msg.id + ' ' + detail.id);
    row.append(label, shown, detail, msg);
    const f = { name, kind, spec, row, input, msg, group: null };
    this.fields.set(name, f);
    return f;
  }

  _numberField(spec) {
    const name = spec.name;
    const doc = String(spec.doc || '').trim();
    const cut = doc.indexOf('. ');
    const head = cut > 0 ? doc.slice(0, cut) : doc.replace(/\.$/, '');
    const tail = cut > 0 ? doc.slice(cut + 2) : '';
    const input = el('input');
    input.type = 'number';
    input.autocomplete = 'off'; // a Back that reloads must not restore stale values (back-forward.spec)
    input.step = 'any';
    input.min = String(spec.min);
    input.max = String(spec.max);
    input.title = doc;
    const value = el('span', 'with-unit');
    value.append(input, el('span', 'unit', spec.unit === '-' ? '' : spec.unit));
    const meta = name + ' · range ' + rangeText(spec.min, spec.max) + (spec.unit === '-' ? '' : ' ' + spec.unit) +
      ' · paper ' + numText(this.paper[name]) + (tail ? ' · ' + tail : '');
    const f = this._field(name, 'number', spec, input, value, spec.symbol || name, head, meta);
    input.addEventListener('input', () => {
      const p = this._check();
      if (p && !this._same(p, this.applied)) this._say('Valid: press Enter or leave the field to apply it.', '');
    });
    input.addEventListener('change', () => this._commit(name));
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this._commit(name);
    });
    return f.row;
  }

  _optionField(opt) {
    const name = opt.name;
    const select = el('select');
    select.autocomplete = 'off';
    for (const v of opt.values) {
      const o = el('option', '', v);
      o.value = v;
      select.append(o);
    }
    select.title = OPTION_DOCS[name] || '';
    const meta = (OPTION_DOCS[name] || '') + ' Paper: ' + this.paper[name] + '.';
    const f = this._field(name, 'option', null, select, select, name, 'option', meta);
    select.addEventListener('change', () => this._commit(name));
    return f.row;
  }

  /** The fields as a parameter object; `bad` lists per-field problems (number, range). */
  _draft() {
    const params = {};
    const bad = [];
    for (const f of this.fields.values()) {
      if (f.kind === 'option') {
        params[f.name] = f.input.value;
        continue;
      }
      const text = f.input.value.trim();
      // A number input reports '' for text it cannot read; badInput tells "empty" from "not a number".
      const x = text === '' ? NaN : Number(text);
      const s = f.spec;
      const range = '[' + s.min + ', ' + s.max + ']' + (s.unit && s.unit !== '-' ? ' ' + s.unit : '');
      let problem = '';
      if ((f.input.validity && f.input.validity.badInput) || (text !== '' && !Number.isFinite(x))) {
        problem = 'parameter ' + f.name + ' must be a number in ' + range;
      } else if (text === '') problem = 'parameter ' + f.name + ' is empty: give a number in ' + range;
      else if (x < s.min || x > s.max) problem = 'parameter ' + f.name + ' = ' + text + ' is outside its allowed range ' + range;
      if (problem) bad.push([f.name, problem]);
      params[f.name] = x;
    }
    return { params, bad };
  }

  /** Checks the fields and shows each problem next to its field; returns the params or null. */
  _check() {
    for (const f of this.fields.values()) this._mark(f, '');
    const { params, bad } = this._draft();
    if (bad.length) {
      for (const [name, problem] of bad) this._mark(this.fields.get(name), problem);
      // Each field shows its own problem; the status names the first and counts the rest.
      const more = bad.length > 1 ? ' (and ' + (bad.length - 1) + ' more marked: ' + bad.slice(1).map((b) => b[0]).join(', ') + ')' : '';
      this._say('Not applied: ' + bad[0][1] + more + '. The simulation keeps the last valid parameters.', 'error');
      return null;
    }
    try {
      this.api.validateParams(params);
    } catch (e) {
      const msg = errorText(e);
      const named = fieldsNamed(msg, this.names);
      const f = this.fields.get(named[0]);
      if (f) this._mark(f, msg);
      this._say('Not applied: ' + msg + '. The simulation keeps the last valid parameters.', 'error');
      return null;
    }
    this._sayInForce();
    return params;
  }

  _mark(f, problem) {
    if (f.msg.textContent !== problem) f.msg.textContent = problem;
    f.row.classList.toggle('is-invalid', !!problem);
    f.input.setAttribute('aria-invalid', problem ? 'true' : 'false');
  }

  _commit() {
    const params = this._check();
    if (!params) return;
    if (this._same(params, this.applied)) return;
    this._apply(params, '');
  }

  _same(a, b) {
    return this.names.every((n) => a[n] === b[n]);
  }

  _apply(params, what) {
    this._offerUndo(null);
    try {
      this.on.apply(params);
    } catch (e) {
      // The adapter refused (it checks again): nothing changes, the fields keep what was typed.
      const msg = errorText(e);
      const f = this.fields.get(fieldsNamed(msg, this.names)[0]);
      if (f) this._mark(f, msg);
      this._say('Not applied: ' + msg + '. The simulation keeps the last valid parameters.', 'error');
      return false;
    }
    this.applied = { ...params };
    this._markChanged();
    this._sayInForce(what);
    return true;
  }

  /** Loads a whole set into the fields and applies it. */
  _load(params, what) {
    const before = this.applied;
    this._show(params);
    const checked = this._check();
    if (!checked || !this._apply(checked, what)) {
      // Keep the user's last valid set on screen rather than a set that was refused.
      this._show(before);
      return;
    }
    this._offerUndo(before);
  }

  /** Shows "Undo" back to `before` when applying a whole set changed something (null: hides it). */
  _offerUndo(before) {
    const offer = before && !this._same(before, this.applied);
    this._undoTo = offer ? { ...before } : null;
    this.undoButton.hidden = !offer;
    if (offer) {
      const changed = this.names.filter((n) => before[n] !== this.paper[n]);
      this.undoButton.title = 'Back to the parameters in force before: ' +
        (changed.length ? 'the paper\'s values except ' + changed.join(', ') : 'the paper\'s values');
    }
  }

  async _loadFile(file) {
    const name = file.name || 'the file';
    let text;
    try {
      text = await file.text();
    } catch (e) {
      this._say(name + ' could not be read: ' + errorText(e) + '. Nothing was loaded.', 'error');
      return;
    }
    let obj;
    try {
      obj = JSON.parse(text);
    } catch (e) {
      this._say(name + ' is not valid JSON (' + errorText(e) + '). Nothing was loaded.', 'error');
      return;
    }
    if (obj === null || typeof obj !== 'object' || Array.isArray(obj)) {
      this._say(name + ' must hold a JSON object of name: value, as the command fourws params prints. Nothing was loaded.', 'error');
      return;
    }
    const problem = paramsFileProblem(text, obj);
    if (problem) {
      this._say(name + ': ' + problem + '. Nothing was loaded; the parameters in force are unchanged.', 'error');
      return;
    }
    const full = { ...this.paper, ...obj };
    try {
      this.api.validateParams(full);
    } catch (e) {
      const msg = errorText(e);
      this._say(name + ': ' + msg + '. Nothing was loaded; the parameters in force are unchanged.', 'error');
      return;
    }
    const before = this.applied;
    this._show(full);
    const params = this._check();
    if (params && this._apply(params, name)) this._offerUndo(before);
  }

  _save() {
    const text = paramsJson(this.applied, this.schema, this.options);
    this.on.save(text, 'fourws-params.json');
    const pending = [...this.fields.values()].some((f) => f.row.classList.contains('is-invalid'));
    this._say('Saved the parameters in force as fourws-params.json' + (pending ? ' (the marked fields are not applied, so not saved)' : '') +
      '. The CLI reads it back: fourws simulate --params fourws-params.json …', pending ? 'error' : 'ok');
  }

  /** Puts `params` into the fields (no apply). */
  _show(params) {
    for (const f of this.fields.values()) {
      const v = params[f.name];
      f.input.value = f.kind === 'option' ? String(v) : String(v);
      this._mark(f, '');
    }
  }

  /** The page applied `params` itself (start-up, the address): show them as in force. */
  setApplied(params) {
    this._offerUndo(null);
    this.applied = { ...this.paper, ...params };
    this._show(this.applied);
    this._markChanged();
    this._sayInForce();
  }

  changedNames() {
    return this.names.filter((n) => this.applied[n] !== this.paper[n]);
  }

  _markChanged() {
    const perGroup = new Map();
    for (const f of this.fields.values()) {
      const changed = this.applied[f.name] !== this.paper[f.name];
      f.row.classList.toggle('is-changed', changed);
      if (f.group) perGroup.set(f.group, (perGroup.get(f.group) || 0) + (changed ? 1 : 0));
    }
    for (const [count, n] of perGroup) count.textContent = n ? ' · ' + n + ' changed' : '';
    this.opener.classList.toggle('has-changes', this.changedNames().length > 0);
  }

  _sayInForce(what) {
    const changed = this.changedNames();
    const base = what ? 'Applied ' + what + '. ' : '';
    if (!changed.length) this._say(base + 'In force: the paper\'s values (Table 1).', 'ok');
    else if (this._same(this.applied, this.damped)) this._say(base + 'In force: the damped preset.', 'ok');
    else this._say(base + 'In force: the paper\'s values except ' + changed.join(', ') + '.', 'ok');
  }

  _say(text, kind) {
    this.status.textContent = text;
    this.status.dataset.kind = kind || '';
  }
}
