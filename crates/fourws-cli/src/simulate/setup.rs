//! Turning the options into checked core values: `Scenario`, `Inputs`, `Params`, `RunConfig`.

use super::flags::{kinds, Mode, FORMATS, METHODS, MODES};
use super::{DEFAULT_SPEED_M_S, DEFAULT_TOLERANCE};
use crate::args::Parsed;
use crate::core_errors::input_error;
use crate::failure::{usage, Failure};
use crate::output::Format;
use crate::scenario_settings::{self, SETTINGS};
use crate::tables;
use crate::vehicle::{self, Vehicle};
use fourws_core::inputs::SPEED_MAX_M_S;
use fourws_core::{Inputs, Longitudinal, Method, RearSteer, RunConfig, Scenario, ScenarioKind};

/// Everything a run needs, checked.
pub struct Setup {
    /// Parameters and their origin.
    pub vehicle: Vehicle,
    /// Front steer δf(t).
    pub scenario: Scenario<'static>,
    /// The `--table` file, if any.
    pub table_file: Option<String>,
    /// Rear-steer law.
    pub rear: RearSteer,
    /// The `--kl-schedule` file, if any.
    pub rear_file: Option<String>,
    /// Longitudinal mode.
    pub longitudinal: Longitudinal,
    /// Initial forward speed, m/s.
    pub speed: f64,
    /// Integration settings.
    pub config: RunConfig,
    /// Output format.
    pub format: Format,
    /// `--out` path; `None` for stdout.
    pub out: Option<String>,
    /// When to report the run's progress on stderr.
    pub progress: super::progress::When,
}

impl Setup {
    pub fn from_args(args: &Parsed) -> Result<Setup, Failure> {
        let vehicle = vehicle::build(args)?;
        let (scenario, table_file) = scenario(args)?;
        let (rear, rear_file) = rear_steer(args)?;
        let longitudinal = longitudinal(args)?;
        let speed = args
            .number_in("--speed", 0.0, SPEED_MAX_M_S)?
            .unwrap_or(DEFAULT_SPEED_M_S);
        let inputs = Inputs {
            steer_front_rad: 0.0,
            rear_steer: rear,
            longitudinal,
        };
        inputs.validate().map_err(|e| input_error(args, e))?;
        let config = config(args)?;
        // A setting that has no effect is an error (the help's rule), as for the scenario settings.
        let engine_acts = matches!(longitudinal, Longitudinal::Throttle { .. } | Longitudinal::Track { .. });
        vehicle.engine_law_only_with(args, engine_acts, "--mode throttle or track (in hold and brake modes no engine torque acts)")?;
        if scenario.kind == ScenarioKind::None {
            for flag in ["--kl", "--kl-schedule"] {
                args.only_with(flag, false, "a run that steers: with --input none, δf = 0, so δr = Kl·δf is 0 too")?;
            }
        }
        if scenario.drive(inputs).steers_a_car_held_at_rest(speed) {
            // As `figures --speed 0`: a setting without effect is an error.
            return Err(usage(format!(
                "--speed 0 in hold mode holds the car at rest, so the {} input steers wheels that never roll: give a --speed above 0, or --mode throttle or track to drive off (or --input none to check the car at rest)",
                scenario.kind.name()
            )));
        }
        check_steps_per_period(&scenario, &config)?;
        // The default t0 too: `--duration 0.3` alone would run a ramp that never starts.
        if scenario.start_s().is_some_and(|t0| t0 >= config.duration_s) {
            let t0 = match args.text("--t0") {
                Some(text) => text.to_string(),
                None => format!("{} (the default)", crate::numfmt::sig(scenario.t0_s, 10)),
            };
            return Err(crate::failure::usage(format!(
                "--t0 {t0} is not before the end of the run (--duration {} s): the {} input would never start; give a t0 below the duration or a longer duration",
                crate::numfmt::sig(config.duration_s, 10),
                scenario.kind.name()
            )));
        }
        let out = args.text("--out").map(str::to_string);
        let inferred = match &out {
            Some(p) if p.to_ascii_lowercase().ends_with(".json") => Format::Json,
            _ => Format::Csv,
        };
        let format = args.choice("--format", &FORMATS)?.unwrap_or(inferred);
        Ok(Setup {
            vehicle,
            scenario,
            table_file,
            rear,
            rear_file,
            longitudinal,
            speed,
            config,
            format,
            out,
            progress: args.choice("--progress", &super::progress::WHENS)?.unwrap_or(super::progress::When::Auto),
        })
    }
}

/// `--input` and its settings.
fn scenario(args: &Parsed) -> Result<(Scenario<'static>, Option<String>), Failure> {
    let given = args.choice("--input", &kinds())?;
    let table_file = args.text("--table").map(str::to_string);
    let kind = match (given, &table_file) {
        (Some(k), _) => k,
        (None, Some(_)) => ScenarioKind::Table,
        (None, None) => ScenarioKind::Ramp,
    };
    for flag in SETTINGS.iter().map(|s| s.flag).chain(["--table"]) {
        let applies = scenario_settings::used_by(kind).contains(&flag);
        args.only_with(flag, applies, &scenario_settings::users_of(flag))?;
    }
    let mut sc = match (kind, &table_file) {
        (ScenarioKind::Table, Some(path)) => Scenario::from_table(tables::steer_table(path)?),
        (ScenarioKind::Table, None) => {
            return Err(usage(
                "--input table needs --table FILE.csv (lines t_s,steer_deg)",
            ));
        }
        (k, _) => Scenario::new(k),
    };
    for s in &SETTINGS {
        if let Some(x) = args.number(s.flag)? {
            (s.set)(&mut sc, x);
        }
    }
    sc.validate().map_err(|e| input_error(args, e))?;
    Ok((sc, table_file))
}

/// Fewest RK4 steps per period of a sine input: below this its stages sample the steering too
/// sparsely to follow it (at a whole number of periods per step every stage sees the same phase,
/// and the car drives straight).
const STEPS_PER_PERIOD_MIN: f64 = 4.0;

/// Rejects a sine input that the fixed RK4 step cannot resolve.
fn check_steps_per_period(sc: &Scenario, config: &RunConfig) -> Result<(), Failure> {
    if sc.kind != ScenarioKind::Sine || config.method != Method::Rk4 {
        return Ok(());
    }
    let steps = 1.0 / (sc.frequency_hz * config.dt_s);
    if steps >= STEPS_PER_PERIOD_MIN {
        return Ok(());
    }
    Err(usage(format!(
        "--frequency {} with --dt {} is {} RK4 steps per period of the steering, fewer than the {} it needs to follow a sine; use --dt {} or less, or --method dopri5",
        crate::numfmt::sig(sc.frequency_hz, 6),
        crate::numfmt::sig(config.dt_s, 6),
        crate::numfmt::sig(steps, 3),
        STEPS_PER_PERIOD_MIN,
        crate::numfmt::sig(1.0 / (STEPS_PER_PERIOD_MIN * sc.frequency_hz), 3),
    )))
}

/// `--kl` or `--kl-schedule`.
fn rear_steer(args: &Parsed) -> Result<(RearSteer, Option<String>), Failure> {
    match (args.number("--kl")?, args.text("--kl-schedule")) {
        (Some(_), Some(_)) => Err(usage(
            "--kl and --kl-schedule cannot be combined: give a constant ratio or a schedule",
        )),
        (Some(k), None) => Ok((RearSteer::Ratio(k), None)),
        (None, Some("zero_sideslip")) => Ok((RearSteer::ZeroSideslip, None)),
        (None, Some(path)) => Ok((
            RearSteer::Table(tables::kl_table(path)?),
            Some(path.to_string()),
        )),
        (None, None) => Ok((RearSteer::Ratio(0.0), None)),
    }
}

/// `--mode` and its one setting.
fn longitudinal(args: &Parsed) -> Result<Longitudinal, Failure> {
    let settings = [
        ("--throttle", Mode::Throttle),
        ("--brake-torque", Mode::Brake),
        ("--target-speed", Mode::Track),
    ];
    let implied: Vec<&(&str, Mode)> = settings.iter().filter(|(f, _)| args.has(f)).collect();
    let mode = match (args.choice("--mode", &MODES)?, implied.as_slice()) {
        (Some(m), _) => m,
        (None, []) => Mode::Hold,
        (None, [(_, m)]) => *m,
        (None, [(a, _), (b, _), ..]) => {
            return Err(usage(format!(
                "{a} and {b} cannot be combined: a run has one longitudinal mode"
            )));
        }
    };
    for (flag, m) in settings {
        let name = MODES.iter().find(|(_, x)| *x == m).map_or("", |(n, _)| *n);
        args.only_with(flag, mode == m, &format!("--mode {name}"))?;
    }
    let need = |flag: &str, what: &str| {
        usage(format!(
            "--mode {} needs {flag} {what}",
            args.text("--mode").unwrap_or("")
        ))
    };
    Ok(match mode {
        Mode::Hold => Longitudinal::Hold,
        Mode::Throttle => Longitudinal::Throttle {
            throttle: args
                .number("--throttle")?
                .ok_or_else(|| need("--throttle", "X (0 to 1; 0 = coast-down)"))?,
        },
        Mode::Brake => Longitudinal::Brake {
            torque_nm: args
                .number("--brake-torque")?
                .ok_or_else(|| need("--brake-torque", "NM (brake torque Tbrk of eq. (28), N·m; the four wheels together get 2·Tbrk)"))?,
        },
        Mode::Track => Longitudinal::Track {
            target_m_s: args
                .number("--target-speed")?
                .ok_or_else(|| need("--target-speed", "U (m/s)"))?,
        },
    })
}

/// `--method`, tolerances, `--duration`, `--dt`, `--every`.
fn config(args: &Parsed) -> Result<RunConfig, Failure> {
    let tolerances_given = args.has("--rtol") || args.has("--atol");
    let dopri5 = args
        .choice("--method", &METHODS)?
        .unwrap_or(tolerances_given);
    args.only_with("--rtol", dopri5, "--method dopri5")?;
    args.only_with("--atol", dopri5, "--method dopri5")?;
    let method = if dopri5 {
        Method::Dopri5 {
            rtol: args.number_or("--rtol", DEFAULT_TOLERANCE)?,
            atol: args.number_or("--atol", DEFAULT_TOLERANCE)?,
        }
    } else {
        Method::Rk4
    };
    let d = RunConfig::default();
    let config = RunConfig {
        duration_s: args.number_or("--duration", d.duration_s)?,
        dt_s: args.number_or("--dt", d.dt_s)?,
        method,
        every: args.count("--every")?.unwrap_or(1),
    };
    config.validate().map_err(|e| input_error(args, e))?;
    Ok(config)
}
