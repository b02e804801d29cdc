//! Benchmark workloads, defined once so that the native bench (`examples/bench_native.rs`) and
//! the wasm adapter's timing exports (`fourws-wasm` `bench_js.rs`) run exactly the same code,
//! and a wasm/native ratio compares like with like. Nothing here measures time: callers time
//! the calls. Each returns a checksum (or the run's summary) so the work cannot be optimised away.
//! Runs go through [`run_scenario`] and the RK4 steps use a [`ScenarioDrive`]: the very
//! compiled instances that the adapter's `runExperiment` and `scenarioCsv` use, so its timing
//! exports add next to nothing to its wasm.

use crate::dynamics::evaluate;
use crate::error::Error;
use crate::experiments::{base_inputs, Input, DENSE_ATOL, DENSE_RTOL, DURATION_S, PLOT_EVERY, SPEED_M_S};
use crate::inputs::{Inputs, Longitudinal, RearSteer};
use crate::integrate::Method;
use crate::params::Params;
use crate::run::{run_scenario, step_with, RunConfig, RunSummary};
use crate::scenario::{Scenario, ScenarioDrive, ScenarioKind};
use crate::state::State;
use crate::Sample;

/// A state in the middle of a turn (20 m/s, 2° steer, Kl = 0.3): X, Y, ψ, u, v, r, φ, p, θ, q.
pub const MID_STATE: [f64; 10] = [12.0, 0.4, 0.05, 20.0, -0.04, 0.034, -0.0024, 0.001, 0.0002, 0.0001];

/// The inputs at [`MID_STATE`]: 2° front steer, Kl = 0.3, hold mode.
pub fn mid_inputs() -> Inputs {
    Inputs { steer_front_rad: 2.0f64.to_radians(), rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold }
}

/// `n` derivative evaluations of the full model at [`MID_STATE`] (the state nudged each time by
/// a rounding-sized amount so no evaluation can be reused); returns the sum of the ṙ's.
pub fn evaluations(p: &Params, n: u32) -> f64 {
    let inputs = mid_inputs();
    let mut s = MID_STATE;
    let mut acc = 0.0;
    for _ in 0..n {
        match evaluate(p, 0.0, &s, &inputs) {
            Ok(e) => {
                acc += e.derivative[5];
                s[4] += e.derivative[5] * 1e-18;
            }
            Err(_) => return f64::NAN,
        }
    }
    acc
}

/// `n` library RK4 steps of 1 ms ([`crate::step_with`], outputs returned) from [`MID_STATE`]
/// with [`mid_inputs`] held; returns the final yaw rate plus the sum of the lateral accelerations.
pub fn rk4_steps(p: &Params, n: u32) -> f64 {
    let drive: ScenarioDrive = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(2.0).drive(mid_inputs());
    let mut st = State::from_vector(0.0, &MID_STATE);
    let mut acc = 0.0;
    for _ in 0..n {
        match step_with(p, &mut st, &drive, 1.0e-3) {
            Ok(out) => acc += out.ay_m_s2,
            Err(_) => return f64::NAN,
        }
    }
    acc + st.r_rad_s
}

/// How [`ramp`] integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RampMethod {
    /// RK4 at 1 ms, every sample emitted (10 001): `fourws simulate`'s default.
    Rk4,
    /// Dormand–Prince 5(4) at rtol = atol = 1e-6, landing on every 10 ms output time ([`run`](crate::run::run)).
    Dopri5,
    /// Dormand–Prince 5(4) at the page's tolerances with dense output every 10 ms ([`run_dense`](crate::run::run_dense)).
    Dense,
}

impl RampMethod {
    /// `rk4`, `dopri5`, `dense`.
    pub fn from_name(name: &str) -> Option<RampMethod> {
        match name {
            "rk4" => Some(RampMethod::Rk4),
            "dopri5" => Some(RampMethod::Dopri5),
            "dense" => Some(RampMethod::Dense),
            _ => None,
        }
    }
}

/// The paper's 10 s ramp (MODEL.md §6: 0 until 0.5 s, to 2° over 1 s, held) at 20 m/s, hold
/// mode, Kl = 0; every kept sample goes to `emit`.
pub fn ramp(p: &Params, method: RampMethod, emit: &mut dyn FnMut(&Sample)) -> Result<RunSummary, Error> {
    let drive = Scenario::new(ScenarioKind::Ramp).drive(Inputs::default());
    let start = State::straight(SPEED_M_S);
    match method {
        RampMethod::Rk4 => run_scenario(p, &start, &drive, &RunConfig::default(), None, emit),
        RampMethod::Dopri5 => {
            let cfg = RunConfig { dt_s: 0.01, method: Method::Dopri5 { rtol: 1e-6, atol: 1e-6 }, ..RunConfig::default() };
            run_scenario(p, &start, &drive, &cfg, None, emit)
        }
        RampMethod::Dense => run_scenario(p, &start, &drive, &experiment_config(), Some((DENSE_RTOL, DENSE_ATOL)), emit),
    }
}

fn experiment_config() -> RunConfig {
    RunConfig { duration_s: DURATION_S, dt_s: 1.0e-3, method: Method::Rk4, every: PLOT_EVERY }
}

/// The page's experiment: `input` for every Kl in `kls`, 10 s at 20 m/s in hold mode, a sample
/// every 10 ms to `emit` (as `runExperiment` computes it), with dense Dormand–Prince (`dense`)
/// or RK4 at 1 ms. Returns the evaluations.
pub fn experiment(p: &Params, input: &Input, kls: &[f64], dense: bool, emit: &mut dyn FnMut(&Sample)) -> Result<u64, Error> {
    let mut evaluations = 0;
    for &kl in kls {
        let drive = input.scenario().drive(base_inputs(kl));
        let start = State::straight(SPEED_M_S);
        let cfg = experiment_config();
        let s = run_scenario(p, &start, &drive, &cfg, dense.then_some((DENSE_RTOL, DENSE_ATOL)), &mut *emit)?;
        evaluations += s.evaluations;
    }
    Ok(evaluations)
}

/// A sink for [`ramp`] and [`experiment`]: adds up one channel of every sample.
pub struct Checksum {
    /// The channel added up.
    pub channel: usize,
    /// The sum so far.
    pub sum: f64,
}

impl Checksum {
    /// Adds up the yaw rate.
    pub fn yaw_rate() -> Checksum {
        Checksum { channel: crate::channels::index_of("r").unwrap_or(0), sum: 0.0 }
    }

    /// Adds `s`.
    pub fn add(&mut self, s: &Sample) {
        self.sum += s[self.channel];
    }
}
