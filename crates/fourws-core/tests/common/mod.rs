//! Helpers shared by the integration tests: running a scenario into a vector of samples and
//! reading channels by name. Nothing here computes a reference value.
#![allow(dead_code)]

pub mod analytic;

use fourws_core::channels::index_of;
use fourws_core::scenario::Drive;
use fourws_core::{run, Inputs, Longitudinal, Params, RearSteer, RunConfig, Sample, Scenario, ScenarioKind, State};

/// Index of channel `name` (panics with the name if it does not exist).
pub fn ch(name: &str) -> usize {
    index_of(name).unwrap_or_else(|| panic!("no channel named {name}"))
}

/// Runs `drive` from `initial` with `cfg` and returns every emitted sample.
pub fn run_drive<D: Drive>(p: &Params, initial: &State, drive: &D, cfg: &RunConfig) -> Vec<Sample> {
    let mut out = Vec::with_capacity(cfg.steps() as usize / cfg.every + 2);
    run(p, initial, drive, cfg, |s| out.push(*s)).unwrap_or_else(|e| panic!("run failed: {e}"));
    out
}

/// A steering scenario at speed `u0` with a constant Kl and a longitudinal mode, run for
/// `duration_s` with RK4 at 1 ms.
pub fn run_scenario(p: &Params, sc: &Scenario, kl: f64, lon: Longitudinal, u0: f64, duration_s: f64) -> Vec<Sample> {
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(kl), longitudinal: lon };
    let cfg = RunConfig { duration_s, ..RunConfig::default() };
    run_drive(p, &State::straight(u0), &sc.drive(base), &cfg)
}

/// `kind` with the MODEL.md §6 defaults and amplitude `a_deg`.
pub fn scenario(kind: ScenarioKind, a_deg: f64) -> Scenario<'static> {
    Scenario::new(kind).with_amplitude_deg(a_deg)
}

/// The column `c` of `samples`.
pub fn column(samples: &[Sample], c: usize) -> Vec<f64> {
    samples.iter().map(|s| s[c]).collect()
}

/// The sample whose time is closest to `t`.
pub fn at_time(samples: &[Sample], t: f64) -> &Sample {
    samples
        .iter()
        .min_by(|a, b| (a[0] - t).abs().total_cmp(&(b[0] - t).abs()))
        .expect("no samples")
}

/// The samples with `t0 ≤ t ≤ t1`.
pub fn window(samples: &[Sample], t0: f64, t1: f64) -> impl Iterator<Item = &Sample> {
    samples.iter().filter(move |s| s[0] >= t0 - 1e-9 && s[0] <= t1 + 1e-9)
}

/// Largest |x| of channel `c` over `samples`.
pub fn max_abs(samples: &[Sample], c: usize) -> f64 {
    samples.iter().fold(0.0f64, |m, s| m.max(s[c].abs()))
}

/// A drive that is neither of the crate's (so the `Drive` trait's provided methods run): steers
/// with the time, brakes after 2 s.
pub struct Weave;

impl Drive for Weave {
    fn inputs_at(&self, t_s: f64) -> Inputs {
        Inputs {
            steer_front_rad: 0.05 * (3.0 * t_s).sin(),
            rear_steer: RearSteer::ZeroSideslip,
            longitudinal: if t_s < 2.0 { Longitudinal::Hold } else { Longitudinal::Brake { torque_nm: 800.0 } },
        }
    }
}
