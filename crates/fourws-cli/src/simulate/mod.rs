//! `fourws simulate`: one scenario run of the full model, every channel streamed as CSV or
//! JSON. Everything physical is `fourws_core`: this module only turns options into a
//! `Scenario`, `Inputs`, `Params` and `RunConfig` ([`setup`]), calls `fourws_core::run`, and
//! writes ([`crate::output`]).

mod flags;
mod progress;
mod setup;
mod step_check;
mod summary;
mod warnings;

pub use flags::flags;

use crate::core_errors::input_error;
use crate::failure::{exit_on_write_error, Failure};
use crate::output::{self, Sink};
use crate::{args, help};
use fourws_core::{run, Inputs, State};
use setup::Setup;
use std::io::Write as _;

/// Initial forward speed when `--speed` is not given, m/s (MODEL.md §6).
pub const DEFAULT_SPEED_M_S: f64 = 20.0;
/// Dormand–Prince tolerances when `--rtol` / `--atol` are not given (MODEL.md §7 reference).
pub const DEFAULT_TOLERANCE: f64 = 1.0e-9;

/// `fourws simulate ARGS`.
pub fn command(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("simulate", argv, flags())?;
    if args.help {
        return output::print(&help::command_help("simulate", args.flags()));
    }
    let setup = Setup::from_args(&args)?;
    if let Some(out) = &setup.out {
        let inputs = [("--params", setup.vehicle.params_file.as_deref()), ("--table", setup.table_file.as_deref()), ("--kl-schedule", setup.rear_file.as_deref())];
        for (flag, path) in inputs {
            if path.is_some_and(|p| output::same_file(out, p)) {
                return Err(crate::failure::usage(format!(
                    "--out {out} is the {flag} file: writing the output would overwrite the run's input; choose another --out"
                )));
            }
        }
    }
    let mut step_check = step_check::StepCheck::before_run(&setup)?;
    let [t_col, u_col] = ["t", "u"].map(|c| fourws_core::channels::index_of(c).expect("a channel of the core"));
    let mut watch = warnings::Watch::new(&setup.vehicle.params, &setup.rear);
    let writer = output::open(setup.out.as_deref())?;
    let mut sink = Sink::start(writer, setup.format)?;
    let base = Inputs {
        steer_front_rad: 0.0,
        rear_steer: setup.rear,
        longitudinal: setup.longitudinal,
    };
    let drive = setup.scenario.drive(base);
    // The core emits every step, so that the checks below see the whole run; only every
    // `--every`-th sample is written.
    let every = setup.config.every as u64;
    let mut index = 0u64;
    let mut progress = progress::Progress::new(setup.progress, setup.config.duration_s, setup.out.as_deref().is_some_and(|o| o != "-"));
    let result = run(
        &setup.vehicle.params,
        &State::straight(setup.speed),
        &drive,
        &fourws_core::RunConfig { every: 1, ..setup.config },
        |s| {
            if index % every == 0 {
                if let Err(e) = sink.sample(s) {
                    // The callback cannot return an error; stop the run here (quietly on a closed pipe).
                    exit_on_write_error(e)
                }
            }
            index += 1;
            progress.sample(s[t_col]);
            watch.sample(s);
            if let Some(check) = &mut step_check {
                if let Err(f) = check.during_run(s[t_col], s[u_col]) {
                    // As above: the run stops here, with what it wrote so far.
                    progress.clear();
                    let warnings = watch.warnings();
                    print_warnings(&warnings);
                    stop_run(&mut sink, f, &warnings, setup.out.as_deref())
                }
            }
        },
    );
    progress.clear();
    match result {
        Ok(summary) => {
            let warnings = watch.warnings();
            let summary = setup.summary(&summary, sink.rows(), &warnings);
            sink.finish(&summary)?;
            // After the output, so that a reader of both streams sees them last.
            print_warnings(&warnings);
            Ok(())
        }
        Err(e) => {
            // What the run did before it failed often explains the failure: say it first.
            let warnings = watch.warnings();
            print_warnings(&warnings);
            let failure = input_error(&args, e);
            Err(close_failed(&mut sink, failure, &warnings, setup.out.as_deref()))
        }
    }
}

/// The `warning:` lines on stderr.
fn print_warnings(warnings: &[String]) {
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(err, "warning: {w}");
    }
}


/// Ends the output of a failed run (the JSON closed with its warnings and error) and says where
/// the samples up to the failure are.
fn close_failed(sink: &mut Sink, failure: Failure, warnings: &[String], out: Option<&str>) -> Failure {
    let message = match &failure {
        Failure::Usage(m) | Failure::Run(m) => m.clone(),
        Failure::Quiet => String::new(),
    };
    let rows = sink.rows();
    if let Err(e) = sink.abandon(&message, warnings) {
        return Failure::from(e);
    }
    match (failure, out) {
        (Failure::Run(m), Some(path)) => Failure::Run(format!("{m} ({rows} samples up to then are in {path})")),
        (f, _) => f,
    }
}

/// Stops a run from inside its sample callback, which cannot return: closes the output, reports
/// the failure and exits with its status.
fn stop_run(sink: &mut Sink, failure: Failure, warnings: &[String], out: Option<&str>) -> ! {
    std::process::exit(close_failed(sink, failure, warnings, out).report() as i32)
}
