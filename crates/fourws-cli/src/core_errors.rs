//! Core errors reworded for the command line: a range error names the option the value
//! came from (`--kl 3 is outside the allowed range [-1, 1]`), a failed run names the time
//! and what to change.

use crate::args::Parsed;
use crate::failure::{usage, Failure};
use crate::scenario_settings::SETTINGS;
use fourws_core::Error;

/// Names of the core's range errors and the options they come from.
/// (The scenario settings' names are in [`SETTINGS`].)
pub const CORE_NAMES: [(&str, &str); 10] = [
    ("duration_s", "--duration"),
    ("dt_s", "--dt"),
    ("every", "--every"),
    ("rtol", "--rtol"),
    ("atol", "--atol"),
    ("kl", "--kl"),
    ("throttle", "--throttle"),
    ("brake_torque_nm", "--brake-torque"),
    ("speed_target_m_s", "--target-speed"),
    ("speed_m_s", "--speed"),
];

/// A core error about the inputs, reworded to name the option the value came from.
pub fn input_error(args: &Parsed, e: Error) -> Failure {
    match e {
        Error::InputOutOfRange { name: "duration_s / dt_s", value, max, .. } => usage(format!(
            "--duration {} / --dt {} is {} steps, more than the {} allowed",
            args.text("--duration").unwrap_or("10"),
            args.text("--dt").unwrap_or("0.001"),
            crate::numfmt::sig(value, 10),
            crate::numfmt::sig(max, 4)
        )),
        Error::InputOutOfRange { name, min, max, .. } => {
            let setting = SETTINGS.iter().find(|s| s.field == name).map(|s| s.flag);
            match CORE_NAMES.iter().find(|(n, _)| *n == name).map(|(_, f)| *f).or(setting) {
                Some(flag) => args.out_of_range(flag, min, max),
                None => usage(e.to_string()),
            }
        }
        Error::NonFinite { t_s, state } => Failure::Run(format!(
            "the state became non-finite ({state}) at t = {} s: the run was stopped; {}",
            time(t_s),
            // The adaptive method chooses its own steps: there, the model itself diverged.
            if adaptive(args) {
                "bring the inputs back into the model's range"
            } else {
                "reduce --dt or bring the inputs back into the model's range"
            }
        )),
        Error::Singular { t_s } => Failure::Run(format!(
            "the acceleration system became singular at t = {} s: the run was stopped; check the masses and inertias, or reduce --dt if the run diverged",
            time(t_s)
        )),
        Error::StepTooSmall { t_s } => Failure::Run(format!(
            "the adaptive integrator gave up at t = {} s (its step fell below its floor, or it took a million steps more than one per --dt output): the run was stopped; loosen --rtol / --atol, or bring the inputs back into the model's range",
            time(t_s)
        )),
        // The inputs were valid; the solver found no turn: a failed computation, not a usage error.
        Error::NoSteadyState { .. } => Failure::Run(e.to_string()),
        _ => usage(e.to_string()),
    }
}

/// Whether the run is adaptive (`--method dopri5`, or implied by a tolerance).
fn adaptive(args: &Parsed) -> bool {
    args.text("--method") == Some("dopri5") || args.has("--rtol") || args.has("--atol")
}

/// A simulated time for messages: the sample grid's value without float noise (0.35, not 0.35000000000000003).
fn time(t_s: f64) -> String {
    crate::numfmt::sig(t_s, 10)
}
