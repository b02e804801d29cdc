//! Errors: every one names what was wrong and what is allowed, so the CLI and the page can
//! show it as it is.

use core::fmt;

/// A rule between parameters (`Params::validate`), held by reference: with both texts in it
/// [`Error`] grew, and every `Result` of the hot path with it (0.8 KB more wasm).
#[derive(Debug, PartialEq, Eq)]
pub struct ParamRule {
    /// The condition, in words, up to its bound, e.g. "must not exceed hsg_m".
    pub text: &'static str,
    /// Why it holds, e.g. "else the pivot is below ground".
    pub why: &'static str,
}

/// Everything that can go wrong in the core.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Error {
    /// A numeric parameter is non-finite or outside its range.
    ParamOutOfRange {
        /// Field name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest allowed.
        min: f64,
        /// Largest allowed.
        max: f64,
    },
    /// A parameter breaks a condition that involves another field.
    ParamConstraint {
        /// Field name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// The condition and why it holds.
        rule: &'static ParamRule,
        /// The bound's value.
        limit: f64,
    },
    /// A non-numeric option has a value outside its list.
    BadOption {
        /// Option name.
        name: &'static str,
        /// The allowed values, comma-separated.
        allowed: &'static str,
    },
    /// No parameter of that name.
    UnknownParameter,
    /// A driver input or scenario setting is non-finite or out of range.
    InputOutOfRange {
        /// Input name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest allowed.
        min: f64,
        /// Largest allowed.
        max: f64,
    },
    /// A table (steering or Kl schedule) is malformed.
    BadTable {
        /// Which table.
        name: &'static str,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// The state became non-finite: the run stops here rather than emit NaN.
    NonFinite {
        /// Simulated time at which it happened, s.
        t_s: f64,
        /// Name of the first non-finite state.
        state: &'static str,
    },
    /// The 5×5 acceleration system was singular (parameters far outside any vehicle).
    Singular {
        /// Simulated time, s.
        t_s: f64,
    },
    /// The steady-state solver found no physical steady turn.
    NoSteadyState {
        /// Why the result was rejected.
        reason: &'static str,
    },
    /// The adaptive integrator could not meet its tolerance with a step above its floor, or
    /// within its step budget.
    StepTooSmall {
        /// Simulated time, s.
        t_s: f64,
    },
}

impl Error {
    /// Writes the message of [`Display`](fmt::Display) with every number written as `num(x)`
    /// displays (Display itself writes [`MessageNum`]: Rust's `{}`, huge numbers as `{:?}`). For a caller that formats
    /// numbers its own way — the wasm adapter formats them through JS, which leaves the core
    /// formatter's float code out of its binary — and must print the very same text.
    pub fn write_message<W: fmt::Write + ?Sized, N: fmt::Display>(&self, f: &mut W, num: impl Fn(f64) -> N) -> fmt::Result {
        match *self {
            Error::ParamOutOfRange { name, value, min, max } => {
                write!(f, "parameter {name} = {} is outside its allowed range [{}, {}]", num(value), num(min), num(max))
            }
            Error::ParamConstraint { name, value, rule, limit } => {
                write!(f, "parameter {name} = {} {} = {} ({})", num(value), rule.text, num(limit), rule.why)
            }
            Error::BadOption { name, allowed } => write!(f, "option {name} must be one of: {allowed}"),
            Error::UnknownParameter => write!(f, "unknown parameter"),
            Error::InputOutOfRange { name, value, min, max } => {
                write!(f, "input {name} = {} is outside its allowed range [{}, {}]", num(value), num(min), num(max))
            }
            Error::BadTable { name, reason } => write!(f, "table {name}: {reason}"),
            Error::NonFinite { t_s, state } => write!(
                f,
                "the state became non-finite ({state}) at t = {} s: the run was stopped; \
                 reduce the step or bring the inputs back into the model's range",
                num(t_s)
            ),
            Error::Singular { t_s } => {
                write!(f, "the acceleration system became singular at t = {} s (check the masses and inertias)", num(t_s))
            }
            Error::NoSteadyState { reason } => write!(f, "no steady turn found: {reason}"),
            Error::StepTooSmall { t_s } => {
                write!(f, "the adaptive integrator gave up at t = {} s: its step fell below its floor or it used up its step budget (loosen rtol/atol, or bring the parameters back into a vehicle's range)", num(t_s))
            }
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_message(f, MessageNum)
    }
}

/// Whether a message writes `x` in exponent form: from 1e16 on, where `{}` would spell out every
/// digit (1e308 is 309 characters), as `{:?}` does. Smaller numbers read as `{}` writes them.
pub fn message_uses_exponent(x: f64) -> bool {
    x.is_finite() && x.abs() >= 1e16
}

/// A number in a message: `{:?}` (exponent form) where [`message_uses_exponent`], else `{}`.
#[derive(Debug, Clone, Copy)]
pub struct MessageNum(pub f64);

impl fmt::Display for MessageNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if message_uses_exponent(self.0) {
            write!(f, "{:?}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

// `core::error::Error` (Rust 1.81+): the std trait itself, so no_std users have it too.
impl core::error::Error for Error {}

/// Checks that `value` is finite and in `[min, max]`.
#[inline(never)] // a cold check, called from many places: one copy
pub(crate) fn check_input(name: &'static str, value: f64, min: f64, max: f64) -> Result<(), Error> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(Error::InputOutOfRange { name, value, min, max })
    }
}
