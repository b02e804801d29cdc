//! Advancing the model: single steps for real-time callers, whole runs for scenarios.
//!
//! [`step`] / [`step_with`] take one RK4 step (MODEL.md §7: inputs at the stage times) and
//! return the outputs at the state the step started from — the first stage's evaluation, so a
//! sampled stream costs no extra evaluation. [`run`] integrates a scenario with RK4 or
//! Dormand–Prince and hands each kept sample to a callback; [`run_dense`] lets Dormand–Prince
//! take its own steps and interpolates the kept samples from its continuous extension. Every
//! step checks the state: a non-finite value ends the run with [`Error::NonFinite`] naming the time.

use crate::channels::{self, Sample};
use crate::dynamics::{evaluate, evaluate_into, Outputs};
use crate::error::{check_input, Error};
use crate::integrate::{Dopri5, Method, Rk4, System};
use crate::params::Params;
use crate::scenario::{Drive, ScenarioDrive};
use crate::state::{State, N_STATES};

/// Largest fixed step accepted, s.
pub const DT_MAX_S: f64 = 0.05;
/// Smallest fixed step accepted, s.
pub const DT_MIN_S: f64 = 1.0e-6;
/// Longest run accepted, s.
pub const DURATION_MAX_S: f64 = 1.0e5;

/// The model as an ODE system for the integrators.
pub struct VehicleSystem<'a, D: Drive> {
    /// Parameters (read-only).
    pub params: &'a Params,
    /// Inputs over time.
    pub drive: &'a D,
}

impl<D: Drive> System<N_STATES> for VehicleSystem<'_, D> {
    // Not inlined: the integrators call it at several stages, and one copy keeps the wasm small
    // (the call costs nothing next to the evaluation).
    #[inline(never)]
    fn derivative(&mut self, t: f64, y: &[f64; N_STATES], dy: &mut [f64; N_STATES]) -> Result<(), Error> {
        let params = self.params;
        self.drive.with_inputs_at(t, |steer_front_rad, rest| evaluate_into(params, t, y, steer_front_rad, rest, dy, None))
    }
    fn next_kink_after(&self, t: f64) -> Option<f64> {
        self.drive.next_kink_after(t)
    }
}

/// Outputs at the current state (one derivative evaluation).
pub fn outputs_at<D: Drive>(params: &Params, state: &State, drive: &D) -> Result<Outputs, Error> {
    Ok(evaluate(params, state.t_s, &state.vector(), &drive.inputs_at(state.t_s))?.outputs)
}

/// [`outputs_at`] into `out`, the same values to the bit, for the runs' samples: the drive lends
/// its inputs and the caller's `out` and `dy` are reused, so a sample neither copies the inputs
/// nor zeroes a fresh evaluation (in wasm each copy or zeroing is a call out of the compiled code).
fn outputs_into<D: Drive>(
    params: &Params,
    state: &State,
    drive: &D,
    dy: &mut [f64; N_STATES],
    out: &mut Outputs,
) -> Result<(), Error> {
    let (t, y) = (state.t_s, state.vector());
    drive.with_inputs_at(t, |steer_front_rad, rest| evaluate_into(params, t, &y, steer_front_rad, rest, dy, Some(out)))
}

/// One RK4 step of `dt_s` with inputs held constant; returns the outputs at the starting state.
///
/// The per-frame path: it checks nothing up front (it runs thousands of times a second). Check
/// once before stepping — [`Params::validate`], [`crate::Inputs::validate`], [`State::validate`]
/// and `dt_s` within [`DT_MIN_S`]..=[`DT_MAX_S`] (or [`RunConfig::validate`]) — as [`run`] does.
/// What it never does is panic, or return `Ok` with a non-finite state: a step that blows up
/// is `Err` ([`Error::NonFinite`], [`Error::Singular`]). `state.t_s` grows by `dt_s` at each
/// step, so a long loop of steps drifts from `n·dt` by rounding; [`run`] keeps an exact grid.
///
/// ```
/// use fourws_core::{step, Inputs, Params, RearSteer, State};
///
/// let p = Params::paper();
/// p.validate().unwrap();
/// let mut car = State::straight(20.0);
/// // 2° of right steer, the rear wheels at 0.3 of it (positive phase), speed held.
/// let inputs = Inputs { steer_front_rad: 2f64.to_radians(), rear_steer: RearSteer::Ratio(0.3), ..Inputs::default() };
/// inputs.validate().unwrap();
/// for _ in 0..3000 {
///     step(&p, &mut car, &inputs, 1e-3).unwrap();
/// }
/// assert!(car.r_rad_s > 0.0 && car.y_m > 0.0); // turning right, to the right of the start
/// ```
pub fn step(params: &Params, state: &mut State, inputs: &crate::Inputs, dt_s: f64) -> Result<Outputs, Error> {
    step_with(params, state, inputs, dt_s)
}

/// One RK4 step of `dt_s` with inputs from `drive` at the stage times; returns the outputs at
/// the starting state. On error the state is left unchanged. Like [`step`], it checks nothing
/// up front.
pub fn step_with<D: Drive>(params: &Params, state: &mut State, drive: &D, dt_s: f64) -> Result<Outputs, Error> {
    let t = state.t_s;
    let mut y = state.vector();
    let (mut first, mut out) = ([0.0; N_STATES], Outputs::default());
    outputs_into(params, state, drive, &mut first, &mut out)?;
    let mut sys = VehicleSystem { params, drive };
    Rk4::default().step_from(&mut sys, t, &mut y, dt_s, &first)?;
    let next = State::from_vector(t + dt_s, &y);
    if let Some(name) = next.first_non_finite() {
        return Err(Error::NonFinite { t_s: t + dt_s, state: name });
    }
    *state = next;
    Ok(out)
}

/// How to run a scenario.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunConfig {
    /// Simulated duration, s (0 – 1e5).
    pub duration_s: f64,
    /// Fixed step (RK4) or output interval (Dormand–Prince), s (1e-6 – 0.05).
    pub dt_s: f64,
    /// Integrator.
    pub method: Method,
    /// Keep every n-th sample, starting with t = 0 (≥ 1).
    pub every: usize,
}

impl Default for RunConfig {
    fn default() -> Self {
        RunConfig { duration_s: 10.0, dt_s: 1.0e-3, method: Method::Rk4, every: 1 }
    }
}

impl RunConfig {
    /// Checks the settings.
    pub fn validate(&self) -> Result<(), Error> {
        check_input("duration_s", self.duration_s, 0.0, DURATION_MAX_S)?;
        check_input("dt_s", self.dt_s, DT_MIN_S, DT_MAX_S)?;
        if self.every == 0 {
            return Err(Error::InputOutOfRange { name: "every", value: 0.0, min: 1.0, max: f64::INFINITY });
        }
        if self.duration_s / self.dt_s > 1.0e9 {
            return Err(Error::InputOutOfRange {
                name: "duration_s / dt_s",
                value: self.duration_s / self.dt_s,
                min: 0.0,
                max: 1.0e9,
            });
        }
        if let Method::Dopri5 { rtol, atol } = self.method {
            check_input("rtol", rtol, 1.0e-14, 1.0)?;
            check_input("atol", atol, 1.0e-14, 1.0)?;
        }
        Ok(())
    }

    /// Number of fixed steps (the duration rounded to whole steps).
    pub fn steps(&self) -> u64 {
        libm::round(self.duration_s / self.dt_s) as u64
    }
}

/// What a run did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    /// State at the end.
    pub final_state: State,
    /// Output intervals advanced.
    pub steps: u64,
    /// Derivative evaluations.
    pub evaluations: u64,
    /// Adaptive steps accepted (Dormand–Prince only).
    pub accepted: u64,
    /// Adaptive steps rejected (Dormand–Prince only).
    pub rejected: u64,
}

/// Never hands out a NaN: a sample whose outputs are not finite ends the run, naming its time.
fn emit_finite<F: FnMut(&Sample)>(user_emit: &mut F, s: &Sample) -> Result<(), Error> {
    match channels::first_non_finite(s) {
        Some(name) => Err(Error::NonFinite { t_s: s[0], state: name }),
        None => {
            user_emit(s);
            Ok(())
        }
    }
}

/// What every run checks before its first step: the parameters, the settings, the inputs at
/// the start and the initial state.
fn check_start<D: Drive>(params: &Params, cfg: &RunConfig, drive: &D, initial: &State) -> Result<(), Error> {
    params.validate()?;
    cfg.validate()?;
    drive.validate()?;
    drive.inputs_at(initial.t_s).validate()?;
    if let Some(name) = initial.first_non_finite() {
        return Err(Error::NonFinite { t_s: initial.t_s, state: name });
    }
    initial.validate()
}

/// Runs `drive` from `initial` for `cfg.duration_s`, calling `emit` with every kept sample
/// (the one at `initial.t_s` first). Validates the parameters, the settings, the drive (a
/// scenario's own settings), the inputs at the start and the initial state first.
pub fn run<D: Drive, F: FnMut(&Sample)>(
    params: &Params,
    initial: &State,
    drive: &D,
    cfg: &RunConfig,
    mut user_emit: F,
) -> Result<RunSummary, Error> {
    let mut emit = |s: &Sample| emit_finite(&mut user_emit, s);
    check_start(params, cfg, drive, initial)?;
    let n = cfg.steps();
    let t_start = initial.t_s;
    let mut state = *initial;
    let mut evaluations = 0u64;
    match cfg.method {
        Method::Rk4 => {
            for i in 0..n {
                let before = state;
                let out = step_with(params, &mut state, drive, cfg.dt_s)?;
                evaluations += 4;
                if i % cfg.every as u64 == 0 {
                    emit(&channels::sample(&before, &out))?;
                }
                // Fixed output grid: t = t0 + i·dt exactly, never an accumulated sum.
                state.t_s = t_start + (i + 1) as f64 * cfg.dt_s;
            }
            if n % cfg.every as u64 == 0 {
                let out = outputs_at(params, &state, drive)?;
                evaluations += 1;
                emit(&channels::sample(&state, &out))?;
            }
            Ok(RunSummary { final_state: state, steps: n, evaluations, accepted: 0, rejected: 0 })
        }
        Method::Dopri5 { rtol, atol } => {
            let mut dp = Dopri5::<N_STATES>::new(rtol, atol);
            dp.h_max = cfg.dt_s.max(1.0e-3) * 100.0;
            // Landing on every output takes a step each: the budget is on top of those.
            dp.max_steps = dp.max_steps.saturating_add(n);
            let mut sys = VehicleSystem { params, drive };
            let mut y = state.vector();
            let mut t = t_start;
            let (mut dy, mut out) = ([0.0; N_STATES], Outputs::default());
            for i in 0..=n {
                if i > 0 {
                    let target = t_start + i as f64 * cfg.dt_s;
                    dp.advance_to(&mut sys, &mut t, &mut y, target)?;
                    t = target;
                    let s = State::from_vector(t, &y);
                    if let Some(name) = s.first_non_finite() {
                        return Err(Error::NonFinite { t_s: t, state: name });
                    }
                }
                if i % cfg.every as u64 == 0 {
                    let s = State::from_vector(t, &y);
                    outputs_into(params, &s, drive, &mut dy, &mut out)?;
                    evaluations += 1;
                    emit(&channels::sample(&s, &out))?;
                }
            }
            let st = dp.stats();
            Ok(RunSummary {
                final_state: State::from_vector(t, &y),
                steps: n,
                evaluations: evaluations + st.evaluations,
                accepted: st.accepted,
                rejected: st.rejected,
            })
        }
    }
}

/// Longest step of [`run_dense`], s.
pub const DENSE_H_MAX_S: f64 = 0.1;

/// Runs `drive` like [`run`] — same checks, same kept sample times (`t0 + i·dt_s` for every
/// `every`-th i, and the end when it is one of them), same samples up to the integration
/// error — but with Dormand–Prince 5(4) at `rtol`, `atol` taking its own steps (at most
/// [`DENSE_H_MAX_S`], landing on every kink of the inputs and on the end, never on the samples):
/// each kept sample's state comes from the fourth-order continuous extension of the step that
/// contains it ([`Dopri5::dense_output`]), and its outputs from one evaluation. Far fewer
/// evaluations than RK4 at `dt_s` when samples are sparse (every 10 ms: about 1/15 for the paper's
/// experiments). `cfg.method` is ignored.
pub fn run_dense<D: Drive, F: FnMut(&Sample)>(
    params: &Params,
    initial: &State,
    drive: &D,
    cfg: &RunConfig,
    rtol: f64,
    atol: f64,
    mut user_emit: F,
) -> Result<RunSummary, Error> {
    let mut emit = |s: &Sample| emit_finite(&mut user_emit, s);
    check_start(params, &RunConfig { method: Method::Dopri5 { rtol, atol }, ..*cfg }, drive, initial)?;
    let n = cfg.steps();
    let every = cfg.every as u64;
    let t_start = initial.t_s;
    let t_end = t_start + n as f64 * cfg.dt_s;
    let mut dp = Dopri5::<N_STATES>::new(rtol, atol);
    dp.h_max = DENSE_H_MAX_S;
    let mut sys = VehicleSystem { params, drive };
    let mut y = initial.vector();
    let mut t = t_start;
    let mut evaluations = 0u64;
    let mut at = [0.0; N_STATES];
    let (mut dy, mut out) = ([0.0; N_STATES], Outputs::default());
    let mut i = 0u64;
    while i <= n {
        // Fixed output grid: t = t0 + i·dt exactly, as in `run`.
        let ts = t_start + i as f64 * cfg.dt_s;
        while t < ts {
            t = dp.step(&mut sys, t, &mut y, t_end)?;
            if let Some(name) = State::from_vector(t, &y).first_non_finite() {
                return Err(Error::NonFinite { t_s: t, state: name });
            }
        }
        if ts == t {
            at = y;
        } else {
            dp.dense_output(ts, &mut at);
        }
        let s = State::from_vector(ts, &at);
        if let Some(name) = s.first_non_finite() {
            return Err(Error::NonFinite { t_s: ts, state: name });
        }
        outputs_into(params, &s, drive, &mut dy, &mut out)?;
        evaluations += 1;
        emit(&channels::sample(&s, &out))?;
        i += every;
    }
    while t < t_end {
        t = dp.step(&mut sys, t, &mut y, t_end)?;
    }
    let st = dp.stats();
    let final_state = State::from_vector(t_end, &y);
    if let Some(name) = final_state.first_non_finite() {
        return Err(Error::NonFinite { t_s: t_end, state: name });
    }
    Ok(RunSummary {
        final_state,
        steps: n,
        evaluations: evaluations + st.evaluations,
        accepted: st.accepted,
        rejected: st.rejected,
    })
}

/// [`run`] (RK4 or Dormand–Prince as `cfg.method` says) or, with `dense = Some((rtol, atol))`,
/// [`run_dense`], for a scenario, the samples going to a `dyn` sink. Not generic: every caller
/// shares one compiled instance of each integrator (the wasm adapter's runs and its timing
/// exports, `fourws_core::workloads`), which keeps the adapter's wasm small.
pub fn run_scenario(
    params: &Params,
    initial: &State,
    drive: &ScenarioDrive,
    cfg: &RunConfig,
    dense: Option<(f64, f64)>,
    emit: &mut dyn FnMut(&Sample),
) -> Result<RunSummary, Error> {
    match dense {
        Some((rtol, atol)) => run_dense(params, initial, drive, cfg, rtol, atol, emit),
        None => run(params, initial, drive, cfg, emit),
    }
}
