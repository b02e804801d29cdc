//! RK4's fixed step against the vehicle's fastest modes (`fourws_core::stability`). A step past
//! RK4's limit makes the run grow at the step rate: a right steer that ends as a left turn, a
//! stiff-tyred car that spins. So the step is checked before the run at its starting speed and
//! at the speed it heads for (a usage error naming a `--dt` that works), and while it runs at
//! each new speed it reaches (the run stops there: a failed run).

use super::setup::Setup;
use crate::failure::{usage, Failure};
use crate::numfmt::sig;
use fourws_core::stability::Linearised;
use fourws_core::{Inputs, Longitudinal, Method, Params, RunConfig};

/// Largest extra growth of a disturbance that RK4 may add over the span checked, beyond what
/// the linearised car does: a stable step stays near 1, an unstable one is astronomically past.
const GROWTH_MAX: f64 = 100.0;
/// Steps a speed met during the run is checked over: the span of one second near it.
const TRANSIENT_S: f64 = 1.0;
/// Span over which an offered step must stay stable: long enough that only a step inside RK4's
/// stability region passes, s.
const STABLE_SPAN_S: f64 = 1000.0;
/// Simulated time between two checks during the run, s.
const CHECK_EVERY_S: f64 = 0.1;
/// A speed within this share of one already checked is not checked again.
const SPEED_SHARE: f64 = 0.05;
/// Steps offered instead of a failing `--dt`, longest first.
const STEPS_OFFERED_S: [f64; 16] = [
    0.04, 0.03, 0.025, 0.02, 0.015, 0.01, 0.008, 0.005, 0.004, 0.003, 0.002, 0.001, 5e-4, 2e-4, 1e-4, 1e-5,
];

/// The check of one run.
pub struct StepCheck {
    params: Params,
    inputs: Inputs,
    config: RunConfig,
    /// Speeds checked so far.
    checked: Vec<f64>,
    next_t_s: f64,
}

impl StepCheck {
    /// Checks the step at the run's starting speed and, in track mode, at its target, over the
    /// whole run. `None` when the run is adaptive (it chooses its own steps).
    pub fn before_run(setup: &Setup) -> Result<Option<StepCheck>, Failure> {
        if setup.config.method != Method::Rk4 {
            return Ok(None);
        }
        let mut check = StepCheck {
            params: setup.vehicle.params,
            inputs: Inputs { steer_front_rad: 0.0, rear_steer: setup.rear, longitudinal: setup.longitudinal },
            config: setup.config,
            checked: Vec::new(),
            next_t_s: 0.0,
        };
        let mut speeds = vec![setup.speed];
        if let Longitudinal::Track { target_m_s } = setup.longitudinal {
            speeds.push(target_m_s);
        }
        let span_s = setup.config.duration_s;
        for &u in &speeds {
            if let Some(growth) = check.unstable(u, setup.config.dt_s, steps_over(span_s, setup.config.dt_s))? {
                return Err(usage(format!(
                    "--dt {} is too long a step for RK4 with this car at {} m/s: it is unstable there (a disturbance would grow {} over the run where the car damps it; RK4 needs |λ|·dt below about 2.8 for the tyres' fastest mode, λ ≈ −C/(M·u)); {}",
                    sig(setup.config.dt_s, 6),
                    sig(u, 4),
                    times(growth),
                    check.advice(&speeds)?
                )));
            }
            check.checked.push(u);
        }
        Ok(Some(check))
    }

    /// During the run: checks the speed of a sample at time `t_s` if it is new; an error
    /// (a failed run) if the step is unstable there.
    pub fn during_run(&mut self, t_s: f64, u_m_s: f64) -> Result<(), Failure> {
        if t_s < self.next_t_s {
            return Ok(());
        }
        self.next_t_s = t_s + CHECK_EVERY_S;
        let near = |c: &f64| (u_m_s - c).abs() <= SPEED_SHARE * c.abs().max(1.0);
        if self.checked.iter().any(near) {
            return Ok(());
        }
        let dt = self.config.dt_s;
        let verdict = self.unstable(u_m_s, dt, steps_over(TRANSIENT_S, dt))?;
        self.checked.push(u_m_s);
        match verdict {
            None => Ok(()),
            Some(growth) => {
                Err(Failure::Run(format!(
                    "RK4's step --dt {} is unstable at u = {} m/s, reached at t = {} s: the run was stopped there (a disturbance would grow {} in a second where the car damps it); {}",
                    sig(dt, 6),
                    sig(u_m_s, 3),
                    sig(t_s, 10),
                    times(growth),
                    self.advice(&self.checked)?
                )))
            }
        }
    }

    /// The extra growth over `steps` of `dt_s` at speed `u`, if past [`GROWTH_MAX`]. Speeds
    /// inside the standstill friction band are skipped: static friction switches there, and the
    /// tyres' forces, blended out, are far from their stiffest.
    fn unstable(&self, u: f64, dt_s: f64, steps: u64) -> Result<Option<f64>, Failure> {
        if u.abs() < 1.5 * self.params.standstill_friction_m_s {
            return Ok(None);
        }
        let l = Linearised::straight(&self.params, &self.inputs, u)
            .map_err(|e| Failure::Run(format!("cannot check RK4's step at {} m/s: {e}", sig(u, 4))))?;
        let growth = l.rk4_excess_growth(dt_s, steps);
        Ok((growth > GROWTH_MAX).then_some(growth))
    }

    /// What to do instead: the longest offered `--dt` that is stable for good (over
    /// [`STABLE_SPAN_S`]) at every speed in `speeds` and, unless the speed is held, at the speeds
    /// around the standstill blend, where the tyres' modes are fastest.
    fn advice(&self, speeds: &[f64]) -> Result<String, Failure> {
        let mut speeds = speeds.to_vec();
        if self.inputs.longitudinal != Longitudinal::Hold {
            let blend = self.params.standstill_blend_m_s;
            speeds.extend((2..=12).map(|i| blend * i as f64 / 8.0));
        }
        for &dt in STEPS_OFFERED_S.iter().filter(|&&dt| dt < self.config.dt_s) {
            let steps = steps_over(STABLE_SPAN_S, dt);
            let mut all = true;
            for &u in &speeds {
                if self.unstable(u, dt, steps)?.is_some() {
                    all = false;
                    break;
                }
            }
            if all {
                return Ok(format!("use --dt {} or less, or --method dopri5", sig(dt, 3)));
            }
        }
        Ok("use --method dopri5 (no offered --dt is stable here)".into())
    }
}

/// A growth factor for messages: `×2e6`, or `without bound` past f64's range.
fn times(growth: f64) -> String {
    if growth.is_finite() {
        format!("×{growth:.0e}")
    } else {
        "without bound".into()
    }
}

/// Steps of `dt_s` in `span_s` (at least one).
fn steps_over(span_s: f64, dt_s: f64) -> u64 {
    ((span_s / dt_s).round() as u64).max(1)
}
