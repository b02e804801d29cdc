// The "wide range" option of the driver inputs: the steering and target-speed sliders normally
// span the paper's range (inputSchema min…max: ±10°, 0…40 m/s); with this box ticked they reach
// the adapter's hard limits (inputSchema `limit`: ±68.75°, 60 m/s), for trying the extremes —
// tyres past their peak, spin-outs — where the banner then says the model is out of its range.
// A plain checkbox (keyboard and screen-reader operable); unticking it clamps a value that lies
// outside the normal range back into it, and that is applied like a move of the slider.

/** Range of `slider` with its schema `spec`, normal or wide: {min, max}. */
function rangeOf(spec, cfgStep, wide) {
  if (!wide || !Number.isFinite(spec.limit)) return { min: spec.min, max: spec.max };
  // The largest multiple of the slider's step inside the hard limit (68.754… → 68.75).
  const top = +(Math.floor(spec.limit / cfgStep + 1e-9) * cfgStep).toFixed(6);
  return { min: spec.min < 0 ? -top : spec.min, max: top };
}

export class WideRange {
  /**
   * @param container the sliders' section; @param bridge the SimBridge (inputSchema);
   * @param sliders {steer, speed} of buildSliders; @param onChange(wide) after a toggle
   */
  constructor(container, bridge, sliders, onChange) {
    this.bridge = bridge;
    this.sliders = [
      [sliders.steer, bridge.input('steer_deg')],
      [sliders.speed, bridge.input('speed_target_m_s')],
    ].filter(([s, spec]) => s && spec);
    this.onChange = onChange;
    this.wide = false;

    const box = document.createElement('div');
    box.className = 'wide-range';
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.autocomplete = 'off';
    input.id = 'wide-range';
    input.dataset.testid = 'wide-range';
    input.disabled = true;
    const text = document.createElement('span');
    text.textContent = 'Wide range: ' + this._limitsText() +
      ' — the model\'s hard limits, far outside the paper\'s range (tyres past their peak, spin-outs)';
    label.append(input, text);
    const note = document.createElement('span');
    note.className = 'wide-range-note muted';
    note.id = 'wide-range-note';
    note.setAttribute('aria-live', 'polite');
    input.setAttribute('aria-describedby', note.id);
    box.append(label, note);
    container.append(box);
    this.input = input;
    this.noteEl = note;
    input.addEventListener('change', () => this.set(input.checked));
  }

  _limitsText() {
    const parts = [];
    for (const [s, spec] of this.sliders) {
      const r = rangeOf(spec, s.cfg.step, true);
      parts.push(spec.name === 'steer_deg' ? 'steering to ±' + r.max + '°' : 'target speed to ' + r.max + ' m/s');
    }
    return parts.join(', ');
  }

  /** The wide range of `slider` (for the address): {min, max}. */
  wideRangeOf(slider) {
    const hit = this.sliders.find(([s]) => s === slider);
    return hit ? rangeOf(hit[1], slider.cfg.step, true) : { min: slider.cfg.min, max: slider.cfg.max };
  }

  /** Whether `value` of `slider` needs the wide range. */
  needsWide(slider, value) {
    const hit = this.sliders.find(([s]) => s === slider);
    if (!hit) return false;
    const normal = rangeOf(hit[1], slider.cfg.step, false);
    return value < normal.min - 1e-9 || value > normal.max + 1e-9;
  }

  enable(on) {
    this.input.disabled = !on;
  }

  /** Widens (true) or restores (false) the ranges; a clamped value is applied by the slider. */
  set(wide) {
    wide = !!wide;
    this.input.checked = wide;
    if (wide === this.wide) return;
    this.wide = wide;
    for (const [s, spec] of this.sliders) {
      const r = rangeOf(spec, s.cfg.step, wide);
      s.setRange(r.min, r.max);
    }
    this.noteEl.textContent = wide ? 'Beyond ±10° or 40 m/s the banner says when the model leaves its range; Reset always starts again.' : '';
    if (this.onChange) this.onChange(wide);
  }
}
