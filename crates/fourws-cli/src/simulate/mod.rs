//! `fourws simulate`: one scenario run of the full model, every channel streamed as CSV or
//! JSON. Everything physical is `fourws_core`: this module only turns options into a
//! `Scenario`, `Inputs`, `Params` and `RunConfig` ([`setup`]), calls `fourws_core::run`, and
//! writes ([`crate::output`]).

mod flags;
mod setup;
mod summary;

pub use flags::flags;

use crate::core_errors::input_error;
use crate::failure::{exit_on_write_error, Failure};
use crate::output::{self, Sink};
use crate::{args, help};
use fourws_core::{run, Inputs, State};
use setup::Setup;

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
    let writer = output::open(setup.out.as_deref())?;
    let mut sink = Sink::start(writer, setup.format)?;
    let base = Inputs {
        steer_front_rad: 0.0,
        rear_steer: setup.rear,
        longitudinal: setup.longitudinal,
    };
    let drive = setup.scenario.drive(base);
    let result = run(
        &setup.vehicle.params,
        &State::straight(setup.speed),
        &drive,
        &setup.config,
        |s| {
            if let Err(e) = sink.sample(s) {
                // The callback cannot return an error; stop the run here (quietly on a closed pipe).
                exit_on_write_error(e)
            }
        },
    );
    match result {
        Ok(summary) => {
            let summary = setup.summary(&summary, sink.rows());
            sink.finish(&summary)?;
            Ok(())
        }
        Err(e) => {
            let rows = sink.rows();
            sink.abandon()?;
            Err(match (input_error(&args, e), &setup.out) {
                (Failure::Run(m), Some(path)) => {
                    Failure::Run(format!("{m} ({rows} samples up to then are in {path})"))
                }
                (f, _) => f,
            })
        }
    }
}
