//! The options of `fourws simulate`: one table for the parser, the messages and the help.
//! Ranges and defaults are the core's constants (or read off its own range errors).

use super::{DEFAULT_SPEED_M_S, DEFAULT_TOLERANCE};
use crate::args::Flag;
use crate::numfmt::range;
use crate::output::Format;
use crate::scenario_settings::{self, SETTINGS};
use crate::vehicle;
use fourws_core::inputs::{BRAKE_MAX_NM, KL_MAX, SPEED_MAX_M_S};
use fourws_core::run::{DT_MAX_S, DT_MIN_S, DURATION_MAX_S};
use fourws_core::{Error, Method, RunConfig, ScenarioKind};

pub fn names<T>(options: &[(&str, T)]) -> String {
    options
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn kinds() -> Vec<(&'static str, ScenarioKind)> {
    ScenarioKind::ALL.iter().map(|k| (k.name(), *k)).collect()
}

/// Longitudinal modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// u̇ ≡ 0.
    Hold,
    /// Engine torque from the throttle.
    Throttle,
    /// Brake torque.
    Brake,
    /// Speed tracking.
    Track,
}

/// The modes with their names.
pub const MODES: [(&str, Mode); 4] = [
    ("hold", Mode::Hold),
    ("throttle", Mode::Throttle),
    ("brake", Mode::Brake),
    ("track", Mode::Track),
];

pub const METHODS: [(&str, bool); 2] = [("rk4", false), ("dopri5", true)];
pub const FORMATS: [(&str, Format); 2] = [("csv", Format::Csv), ("json", Format::Json)];

/// The options of `fourws simulate`, in help order.
pub fn flags() -> Vec<Flag> {
    const S: &str = "Steering";
    const R: &str = "Rear steer";
    const L: &str = "Longitudinal";
    const I: &str = "Integration";
    const O: &str = "Output";
    let mut f = vec![Flag::new(
        S,
        "--input",
        "NAME",
        "front-steer scenario δf(t); `fourws scenarios` describes each",
    )
    .allowed(format!("one of {}", names(&kinds())))
    .default("ramp")];
    for s in &SETTINGS {
        let (min, max) = scenario_settings::range(s);
        let default = scenario_settings::default_of(s, ScenarioKind::Ramp);
        f.push(
            Flag::new(
                S,
                s.flag,
                s.metavar,
                format!(
                    "{}; used by {}",
                    s.help,
                    scenario_settings::users_of(s.flag)
                ),
            )
            .allowed(format!("a number in {}", range(min, max)))
            .default(crate::numfmt::sig(default, 6)),
        );
    }
    f.push(
        Flag::new(S, "--table", "FILE.csv", "steering table for --input table (implied by it): lines t_s,steer_deg, piecewise-linear, held constant before the first and after the last point; optional header line, # comments; - reads standard input")
            .allowed(format!("a CSV file of 1 to {} points, t_s ≥ 0 strictly increasing", crate::tables::STEER_TABLE_POINTS_MAX)),
    );
    f.push(
        Flag::new(R, "--kl", "K", "rear/front steer ratio Kl, δr = Kl·δf: negative = opposite phase, 0 = front steer only (2WS), positive = same phase")
            .allowed(format!("a number in {}", range(-KL_MAX, KL_MAX)))
            .default("0"),
    );
    f.push(
        Flag::new(R, "--kl-schedule", "SPEC", "Kl as a function of the current speed u instead of a constant: zero_sideslip = Kl0(u) of MODEL.md §8(d), which zeroes the linear model's steady sideslip, held within [−1, 1] (below about 6 m/s the paper car's Kl0 lies past −1: a warning says so); or a CSV file of speed_m_s,kl lines (linear, clamped at the ends; - reads standard input)")
            .allowed(format!("zero_sideslip or a CSV file of 1 to {} points", fourws_core::inputs::KL_TABLE_CAPACITY)),
    );
    f.push(
        Flag::new(
            L,
            "--speed",
            "U",
            "initial forward speed u(0), m/s; 0 starts from rest",
        )
        .allowed(format!("a number in {}", range(0.0, SPEED_MAX_M_S)))
        .default(crate::numfmt::sig(DEFAULT_SPEED_M_S, 6)),
    );
    f.push(
        Flag::new(L, "--mode", "MODE", "longitudinal input: hold = the rear drive torque holds u constant; throttle = engine torque from --throttle (0 = coast-down); brake = brake torque --brake-torque, no drive; track = drive/brake torque that steers u towards --target-speed (MODEL.md §9)")
            .allowed(format!("one of {}", names(&MODES)))
            .default("hold, or the mode its setting below implies"),
    );
    f.push(
        Flag::new(
            L,
            "--throttle",
            "X",
            "throttle position τ for --mode throttle (implies it)",
        )
        .allowed("a number in [0, 1]"),
    );
    f.push(
        Flag::new(L, "--brake-torque", "NM", "brake torque Tbrk for --mode brake (implies it), N·m: as eq. (28) splits it, each front wheel gets brake_front_share·Tbrk and each rear wheel (1 − brake_front_share)·Tbrk, so the car brakes with 2·Tbrk in all (MODEL.md note 14)")
            .allowed(format!("a number in {}", range(0.0, BRAKE_MAX_NM))),
    );
    f.push(
        Flag::new(
            L,
            "--target-speed",
            "U",
            "target speed U_set for --mode track (implies it), m/s",
        )
        .allowed(format!("a number in {}", range(0.0, SPEED_MAX_M_S))),
    );
    f.extend(vehicle::flags());
    let (tol_min, tol_max) = tolerance_range();
    f.push(
        Flag::new(I, "--method", "NAME", "integrator: rk4 = classical Runge–Kutta at the fixed step --dt; dopri5 = adaptive Dormand–Prince 5(4), restarted at the kinks of δf(t), output every --dt")
            .allowed(format!("one of {}", names(&METHODS)))
            .default("rk4"),
    );
    f.push(
        Flag::new(
            I,
            "--rtol",
            "R",
            "relative tolerance of dopri5 (implies --method dopri5)",
        )
        .allowed(format!("a number in {}", range(tol_min, tol_max)))
        .default(crate::numfmt::bound(DEFAULT_TOLERANCE)),
    );
    f.push(
        Flag::new(
            I,
            "--atol",
            "A",
            "absolute tolerance of dopri5 (implies --method dopri5)",
        )
        .allowed(format!("a number in {}", range(tol_min, tol_max)))
        .default(crate::numfmt::bound(DEFAULT_TOLERANCE)),
    );
    let cfg = RunConfig::default();
    f.push(
        Flag::new(
            I,
            "--duration",
            "T",
            "simulated time, s; the last sample is at the duration rounded to whole steps",
        )
        .allowed(format!("a number in {}", range(0.0, DURATION_MAX_S)))
        .default(crate::numfmt::sig(cfg.duration_s, 6)),
    );
    f.push(
        Flag::new(
            I,
            "--dt",
            "DT",
            "step of rk4 and sample interval of both methods, s; an rk4 step past its stability limit for the car is refused, and the message offers one that works",
        )
        .allowed(format!("a number in {}", range(DT_MIN_S, DT_MAX_S)))
        .default(crate::numfmt::sig(cfg.dt_s, 6)),
    );
    f.push(
        Flag::new(
            O,
            "--every",
            "N",
            "keep every N-th sample, starting with t = 0 (rows: ⌊steps/N⌋ + 1)",
        )
        .allowed("a whole number ≥ 1")
        .default("1"),
    );
    f.push(
        Flag::new(O, "--format", "FMT", "csv = header line of channel names, then one row per sample; json = one object {\"channels\", \"samples\", \"summary\"}, non-finite values as null")
            .allowed(format!("one of {}", names(&FORMATS)))
            .default("csv, or json when --out ends in .json"),
    );
    f.push(
        Flag::new(O, "--progress", "WHEN", "report how far the run has got on stderr, once it has taken over a second: auto = when stderr is a terminal and the samples go elsewhere (one line, rewritten), always = also into a pipe or a log (a line every 5 s), never")
            .allowed(format!("one of {}", names(&super::progress::WHENS)))
            .default("auto"),
    );
    f.push(Flag::new(O, "--out", "FILE", "write to FILE instead of standard output (- is standard output); on a failed run the samples up to the failure stay in it").allowed("a file path"));
    f
}

/// The tolerance range the core accepts (read off its own error).
fn tolerance_range() -> (f64, f64) {
    let cfg = RunConfig {
        method: Method::Dopri5 {
            rtol: f64::NAN,
            atol: DEFAULT_TOLERANCE,
        },
        ..RunConfig::default()
    };
    match cfg.validate() {
        Err(Error::InputOutOfRange { min, max, .. }) => (min, max),
        _ => (0.0, f64::INFINITY),
    }
}
