// The compare bar: the "Compare" toggle, and in compare mode one legend entry per car — its
// colour, a show/hide checkbox, its own Kl (a number input, −1…1, checked as typed: the car keeps
// its last valid ratio while the field shows a message) — and a button to add or remove the 4th.
//
// Hooks: compare (aria-pressed), vis-0…3 (checkboxes), kl-0…3 (number inputs), vehicle-add,
// vehicle-remove.

import { MAX_VEHICLES, klLabel, phaseOf, numText } from './vehicles.js';

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

export class CompareBar {
  /**
   * @param root the bar's container (holds #compare and #vehicles)
   * @param klSpec the inputSchema() entry of kl ({min, max, step})
   * @param on callbacks: toggle(on), kl(v, kl), visible(v, shown), add(), remove()
   */
  constructor(root, klSpec, on) {
    this.on = on;
    this.min = Number.isFinite(klSpec?.min) ? klSpec.min : -1;
    this.max = Number.isFinite(klSpec?.max) ? klSpec.max : 1;
    this.button = root.querySelector('#compare');
    this.hint = root.querySelector('#compare-hint');
    this.list = root.querySelector('#vehicles');
    this.button.addEventListener('click', () => on.toggle(this.button.getAttribute('aria-pressed') !== 'true'));

    this.items = [];
    for (let v = 0; v < MAX_VEHICLES; v++) {
      const item = el('div', 'vehicle veh-' + v);
      item.dataset.slot = String(v);
      const vis = el('label', 'vehicle-vis');
      vis.title = 'Show or hide this car in the top view and the plots';
      const box = el('input');
      box.type = 'checkbox';
      box.autocomplete = 'off'; // a Back that reloads must not restore stale values (back-forward.spec)
      box.checked = true;
      box.dataset.testid = 'vis-' + v;
      const sw = el('span', 'swatch swatch-veh veh-' + v);
      sw.setAttribute('aria-hidden', 'true');
      const name = el('span', 'vehicle-name', 'Car ' + (v + 1));
      vis.append(box, sw, name);

      const klLabelEl = el('label', 'vehicle-kl');
      const klId = 'kl-input-' + v;
      klLabelEl.htmlFor = klId;
      klLabelEl.textContent = 'Kl';
      const input = el('input');
      input.type = 'number';
      input.autocomplete = 'off';
      input.id = klId;
      input.dataset.testid = 'kl-' + v;
      input.min = String(this.min);
      input.max = String(this.max);
      input.step = '0.05';
      input.inputMode = 'decimal';
      input.title = 'Rear/front steer ratio of car ' + (v + 1) + ': δr = Kl·δf, from ' + this.min + ' to ' + this.max;
      input.setAttribute('aria-label', 'Kl of car ' + (v + 1)); // four boxes all named "Kl" before
      const msg = el('span', 'vehicle-msg', '');
      msg.id = 'kl-msg-' + v;
      msg.dataset.testid = 'kl-msg-' + v;
      msg.setAttribute('aria-live', 'polite');
      input.setAttribute('aria-describedby', msg.id);
      item.append(vis, klLabelEl, input, msg);

      if (v === MAX_VEHICLES - 1) {
        const remove = el('button', 'btn btn-small btn-icon vehicle-remove', '×');
        remove.type = 'button';
        remove.dataset.testid = 'vehicle-remove';
        remove.title = 'Remove the 4th car';
        remove.setAttribute('aria-label', 'Remove the 4th car');
        remove.addEventListener('click', () => {
          on.remove();
          if (!this.add.hidden) this.add.focus(); // this button is hidden now: not to the page's body
        });
        item.append(remove);
      }

      box.addEventListener('change', () => on.visible(v, box.checked));
      const commit = () => {
        const kl = this._parse(v);
        if (kl !== null) on.kl(v, kl);
      };
      input.addEventListener('input', commit);
      input.addEventListener('change', commit);
      this.list.append(item);
      this.items.push({ item, box, input, msg, kl: 0 });
    }
    this.add = el('button', 'btn btn-small vehicle-add', '+ 4th car');
    this.add.type = 'button';
    this.add.dataset.testid = 'vehicle-add';
    this.add.addEventListener('click', () => {
      on.add();
      const last = this.items[MAX_VEHICLES - 1];
      if (!last.item.hidden) last.input.focus(); // the new car's Kl: this button is hidden now
    });
    this.list.append(this.add);
  }

  /** The typed Kl of car `v`, or null (with the message shown) when it is not a ratio in range. */
  _parse(v) {
    const it = this.items[v];
    const text = it.input.value.trim();
    const x = text === '' ? NaN : Number(text);
    let problem = '';
    if (text === '' || !Number.isFinite(x)) {
      problem = 'Kl must be a number from ' + this.min + ' to ' + this.max;
    } else if (x < this.min || x > this.max) {
      problem = 'Kl = ' + text + ' is outside [' + this.min + ', ' + this.max + ']';
    }
    // A bad field says what the car runs at meanwhile: the last good value, which may be one
    // typed on the way (the "1" of "1e999").
    it.msg.textContent = problem ? problem + ' — car ' + (v + 1) + ' keeps Kl = ' + numText(it.kl) : '';
    it.input.setAttribute('aria-invalid', problem ? 'true' : 'false');
    it.item.classList.toggle('is-invalid', !!problem);
    if (problem) return null;
    it.kl = x;
    this._describe(v);
    return x;
  }

  /** Shows the mode, the number of cars, their ratios and visibility (no callbacks). */
  show(compare, n, kls, shown, addTitle) {
    this.button.setAttribute('aria-pressed', compare ? 'true' : 'false');
    this.button.title = compare
      ? 'Comparing ' + n + ' cars: press to go back to one car (with the Kl slider); restarts the run'
      : 'Run up to four cars at once under the same steering and speed, each with its own Kl (restarts the run)';
    this.hint.hidden = compare;
    this.list.hidden = !compare;
    this.items.forEach((it, v) => {
      it.item.hidden = v >= n;
      if (v < n) {
        it.kl = kls[v];
        const text = numText(kls[v]);
        if (document.activeElement !== it.input && it.input.value !== text) it.input.value = text;
        if (document.activeElement !== it.input) {
          it.msg.textContent = '';
          it.input.setAttribute('aria-invalid', 'false');
          it.item.classList.remove('is-invalid');
        }
        this._describe(v);
        it.box.checked = !!shown[v];
        it.item.classList.toggle('is-off', !shown[v]);
      }
    });
    this.add.hidden = n >= MAX_VEHICLES;
    if (addTitle) this.add.title = addTitle;
  }

  _describe(v) {
    const it = this.items[v];
    it.item.title = 'Car ' + (v + 1) + ': ' + klLabel(it.kl) + ', ' + phaseOf(it.kl);
  }

  enable(on) {
    this.button.disabled = !on;
  }
}
