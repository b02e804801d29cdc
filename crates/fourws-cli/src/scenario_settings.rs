//! Which scenario settings (`--amplitude-deg`, `--t0`, ...) each steering input uses, their
//! core names, units and allowed ranges. One table serves the parser (a setting that has no
//! effect on the chosen input is an error, not silently ignored), `fourws scenarios` and the
//! help text. Defaults and ranges are read from `fourws_core::Scenario` itself.

use fourws_core::{Error, Scenario, ScenarioKind};

/// One numeric setting of [`Scenario`].
pub struct Setting {
    /// The CLI option.
    pub flag: &'static str,
    /// The field's name in the core (as its range errors name it).
    pub field: &'static str,
    /// Placeholder for the help.
    pub metavar: &'static str,
    /// What it is.
    pub help: &'static str,
    /// Reads it.
    pub get: fn(&Scenario) -> f64,
    /// Writes it.
    pub set: fn(&mut Scenario, f64),
}

/// Every numeric scenario setting.
pub const SETTINGS: [Setting; 5] = [
    Setting {
        flag: "--amplitude-deg",
        field: "amplitude_deg",
        metavar: "A",
        help: "amplitude A of the front road-wheel angle δf, degrees (positive steers right)",
        get: |s| s.amplitude_deg,
        set: |s, x| s.amplitude_deg = x,
    },
    Setting {
        flag: "--t0",
        field: "t0_s",
        metavar: "S",
        help: "start time t0 of the manoeuvre, s",
        get: |s| s.t0_s,
        set: |s, x| s.t0_s = x,
    },
    Setting {
        flag: "--ramp-time",
        field: "ramp_s",
        metavar: "S",
        help: "ramp time t_r: δf rises linearly from 0 to A between t0 and t0 + t_r, s",
        get: |s| s.ramp_s,
        set: |s, x| s.ramp_s = x,
    },
    Setting {
        flag: "--period",
        field: "period_s",
        metavar: "S",
        help:
            "period P: saw is one full triangle 0 → +A → −A → 0 over P, halfsaw its first half, s",
        get: |s| s.period_s,
        set: |s, x| s.period_s = x,
    },
    Setting {
        flag: "--frequency",
        field: "frequency_hz",
        metavar: "HZ",
        help: "frequency f of δf = A·sin(2πf(t − t0)), Hz",
        get: |s| s.frequency_hz,
        set: |s, x| s.frequency_hz = x,
    },
];

/// The settings `kind` uses, as flags.
pub fn used_by(kind: ScenarioKind) -> &'static [&'static str] {
    match kind {
        ScenarioKind::Ramp => &["--amplitude-deg", "--t0", "--ramp-time"],
        ScenarioKind::Saw | ScenarioKind::HalfSaw => &["--amplitude-deg", "--t0", "--period"],
        ScenarioKind::Step => &["--amplitude-deg", "--t0"],
        ScenarioKind::Sine => &["--amplitude-deg", "--t0", "--frequency"],
        ScenarioKind::Constant => &["--amplitude-deg"],
        ScenarioKind::None => &[],
        ScenarioKind::Table => &["--table"],
    }
}

/// The inputs that use `flag`, e.g. `--input saw or halfsaw`.
pub fn users_of(flag: &str) -> String {
    let names: Vec<&str> = ScenarioKind::ALL
        .iter()
        .filter(|k| used_by(**k).contains(&flag))
        .map(|k| k.name())
        .collect();
    match names.split_last() {
        None => "no input".to_string(),
        Some((last, [])) => format!("--input {last}"),
        Some((last, rest)) => format!("--input {} or {last}", rest.join(", ")),
    }
}

/// The allowed range of a setting, as the core checks it (read off its own error).
pub fn range(setting: &Setting) -> (f64, f64) {
    let mut s = Scenario::new(ScenarioKind::Ramp);
    (setting.set)(&mut s, f64::NAN);
    match s.validate() {
        Err(Error::InputOutOfRange { min, max, .. }) => (min, max),
        _ => (f64::NEG_INFINITY, f64::INFINITY),
    }
}

/// The default of a setting for `kind` (MODEL.md §6).
pub fn default_of(setting: &Setting, kind: ScenarioKind) -> f64 {
    (setting.get)(&Scenario::new(kind))
}
