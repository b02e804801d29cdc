// The transport and input controls of the top bar: play/pause, step, reset, time scale, steering
// preset with its amplitude, the camera buttons, and keyboard shortcuts.

// Short enough for the drop-down's 290 px (it cut "ramp: steer in over 1 s, then hold (paper Fig. 7)"
// after "(p"); each option's title is the core's full description.
const PRESETS = [
  ['ramp', 'ramp: steer in and hold (Fig. 7)'],
  ['saw', 'saw: lane change (Fig. 16)'],
  ['halfsaw', 'half-saw: in and back (Fig. 20)'],
  ['step', 'step'],
  ['sine', 'sine'],
];

function byId(id) {
  const e = document.getElementById(id);
  if (!e) throw new Error('page element #' + id + ' is missing');
  return e;
}

export class Controls {
  /**
   * @param bridge the SimBridge (for the scenario list and time-scale range)
   * @param on callbacks: play(bool), step(), reset(), timeScale(x), preset(name, amplitudeDeg),
   *           cameraMode(mode), zoom(factor)
   */
  constructor(bridge, on) {
    this.on = on;
    this.play = byId('play');
    this.playLabel = this.play.querySelector('.btn-label');
    this.step = byId('step');
    this.reset = byId('reset');
    this.timeScale = byId('time-scale');
    this.preset = byId('preset');
    this.amplitude = byId('preset-amplitude');
    this.amplitudeField = this.amplitude.closest('.field');
    this._amplitudeIdle(true);
    this.camFollow = byId('cam-follow');
    this.camFit = byId('cam-fit');
    this.zoomIn = byId('zoom-in');
    this.zoomOut = byId('zoom-out');

    // Presets: those of the adapter's scenarioList() we know how to label, in our order.
    const known = new Map(bridge.scenarios.map((s) => [s.name, s.doc]));
    for (const [name, label] of PRESETS) {
      if (!known.has(name)) continue;
      const opt = document.createElement('option');
      opt.value = name;
      opt.textContent = label;
      opt.title = known.get(name) || '';
      this.preset.append(opt);
    }

    // Time scale: keep the options inside the adapter's range, if it gives one.
    const ts = bridge.input('time_scale');
    if (ts && Number.isFinite(ts.min) && Number.isFinite(ts.max)) {
      for (const opt of [...this.timeScale.options]) {
        const v = Number(opt.value);
        if (v < ts.min - 1e-12 || v > ts.max + 1e-12) opt.remove();
      }
    }

    this.play.addEventListener('click', () => on.play(this.play.dataset.running !== 'true'));
    this.step.addEventListener('click', () => on.step());
    this.reset.addEventListener('click', () => on.reset());
    this.timeScale.addEventListener('change', () => on.timeScale(Number(this.timeScale.value)));
    this.preset.addEventListener('change', () => on.preset(this.preset.value, this.amplitudeDeg));
    this._amplitudeKept = this.amplitude.value;
    this.amplitude.addEventListener('change', () => {
      on.notice(this._settleAmplitude()); // null: a good value, and any earlier correction is old news
      if (this.preset.value !== 'manual') on.preset(this.preset.value, this.amplitudeDeg);
    });
    this.camFollow.addEventListener('click', () => on.cameraMode('follow'));
    this.camFit.addEventListener('click', () => on.cameraMode('fit'));
    this.zoomIn.addEventListener('click', () => on.zoom(1.25));
    this.zoomOut.addEventListener('click', () => on.zoom(0.8));

    document.addEventListener('keydown', (e) => this._key(e));
  }

  /** Makes the amplitude field show the value in force: a number outside its range is set to the
   * nearest end, anything else (empty, not a number) puts back the last good value. Returns what
   * was corrected, for the user, or null. (The field showed 100 while the model used 10, and an
   * emptied field silently meant 0.1.) */
  _settleAmplitude() {
    const el = this.amplitude;
    const min = Number(el.min), max = Number(el.max);
    const text = el.value.trim();
    const v = Number(text);
    if (text === '' || !Number.isFinite(v)) {
      el.value = this._amplitudeKept;
      return 'Amplitude: not a number from ' + min + ' to ' + max + '°; kept ' + this._amplitudeKept + '°.';
    }
    if (v < min || v > max) {
      el.value = String(v < min ? min : max);
      this._amplitudeKept = el.value;
      return 'Amplitude ' + text + '° is outside ' + min + ' to ' + max + '°: set to ' + el.value + '°.';
    }
    el.value = String(v); // as the model reads it: "010" shows as 10
    this._amplitudeKept = el.value;
    return null;
  }

  /** Sets the amplitude field (a value already checked, from the address). */
  setAmplitude(deg) {
    this.amplitude.value = String(deg);
    this._amplitudeKept = this.amplitude.value;
  }

  get amplitudeDeg() {
    const v = Number(this.amplitude.value);
    const min = Number(this.amplitude.min), max = Number(this.amplitude.max);
    if (!Number.isFinite(v)) return 2;
    return Math.min(max, Math.max(min, v));
  }

  enable() {
    for (const e of [this.play, this.step, this.reset, this.timeScale, this.preset, this.amplitude]) e.disabled = false;
  }

  disable() {
    for (const e of [this.play, this.step, this.timeScale, this.preset, this.amplitude]) e.disabled = true;
  }

  /** The button says what it will do (Play, Pause), so it is not also a pressed toggle: a screen
   *  reader read "Pause, toggle button, pressed" for a run that plays. data-running keeps the state
   *  for the styles and the tests. */
  showRunning(running) {
    this.play.dataset.running = running ? 'true' : 'false';
    this.playLabel.textContent = running ? 'Pause' : 'Play';
  }

  /** In manual mode the amplitude waits for a preset (the slider sets the angle): dimmed, and its
   * tooltip says so. (A student told to "set a steering angle of 2°" typed it there, to no effect.) */
  _amplitudeIdle(manual) {
    this.amplitudeField.classList.toggle('field-idle', manual);
    this.amplitude.title = manual
      ? 'Amplitude of the steering-input presets (ramp, saw, …), used once you pick one. In manual mode the steering slider sets the angle.'
      : 'Amplitude of the steering input, in degrees of front-wheel angle (' + this.amplitude.min + ' to ' + this.amplitude.max + '°).';
  }

  showPreset(name) {
    this._amplitudeIdle(name === 'manual');
    if (this.preset.value !== name) this.preset.value = name;
  }

  showCameraMode(mode) {
    this.camFollow.setAttribute('aria-pressed', mode === 'follow' ? 'true' : 'false');
    this.camFit.setAttribute('aria-pressed', mode === 'fit' ? 'true' : 'false');
  }

  _key(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    const tag = t && t.tagName;
    const inField = tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || (t && t.isContentEditable);
    if (inField) return; // the sliders and fields keep their own keys
    if (e.key === ' ' && tag !== 'BUTTON' && tag !== 'SUMMARY') {
      e.preventDefault();
      if (!this.play.disabled) this.play.click();
    } else if (e.key === '.') {
      if (!this.step.disabled) this.step.click();
    } else if (e.key === 'f' || e.key === 'F') {
      this.camFit.click();
    } else if (e.key === '+' || e.key === '=') {
      this.zoomIn.click();
    } else if (e.key === '-' || e.key === '_') {
      this.zoomOut.click();
    }
  }
}
