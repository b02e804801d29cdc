//! Dormand–Prince 5(4) with local error control (Hairer, Nørsett & Wanner, *Solving ODEs I*,
//! §II.4–II.5): FSAL stages, the standard step-size controller, steps clipped to land exactly
//! on the caller's target time and on every kink the system reports.
//!
//! Dense output (§II.6): every accepted step also keeps the coefficients of the method's
//! fourth-order continuous extension (the `dense` coefficients of Hairer's `dopri5.f`,
//! routine `CONTD5`), so [`Dopri5::dense_output`] gives the solution anywhere inside the last
//! step at the cost of a few multiplications and no derivative evaluation.

use super::System;
use crate::error::Error;
use crate::math::pow;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order weights minus the embedded 4th-order ones.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output: the fourth-order continuous extension of Dormand & Prince (1980) as in
// `dopri5.f` (Hairer & Wanner), coefficient of each stage in the θ²(1−θ)² term.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Counters of an adaptive run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Dopri5Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Derivative evaluations.
    pub evaluations: u64,
}

/// Adaptive Dormand–Prince 5(4).
#[derive(Debug, Clone, Copy)]
pub struct Dopri5<const N: usize> {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step, s.
    pub h_max: f64,
    /// Smallest step before giving up, s.
    pub h_min: f64,
    /// Most steps (accepted and rejected) before giving up: a run never hangs.
    pub max_steps: u64,
    h: f64,
    k1: [f64; N],
    k1_valid: bool,
    /// Stages k2..k7 of the step being tried: kept here rather than zeroed on the stack at every
    /// try (in wasm each zeroing is a `memory.fill`, a call out of the compiled code).
    stages: [[f64; N]; 6],
    stats: Dopri5Stats,
    /// Continuous extension of the last accepted step, `dopri5.f`'s `RCONT1..5`.
    dense: [[f64; N]; 5],
    /// Start time and length of the last accepted step (length 0: none yet).
    dense_t0: f64,
    dense_h: f64,
}

impl<const N: usize> Dopri5<N> {
    /// A fresh integrator with tolerances `rtol`, `atol` (the first step is chosen automatically).
    pub fn new(rtol: f64, atol: f64) -> Self {
        Dopri5 {
            rtol,
            atol,
            h_max: 0.1,
            h_min: 1e-12,
            max_steps: 1_000_000,
            h: 0.0,
            k1: [0.0; N],
            k1_valid: false,
            stages: [[0.0; N]; 6],
            stats: Dopri5Stats::default(),
            dense: [[0.0; N]; 5],
            dense_t0: 0.0,
            dense_h: 0.0,
        }
    }

    /// The interval `(t_old, t_new)` of the last accepted step, over which
    /// [`dense_output`](Self::dense_output) interpolates; `None` before the first step.
    pub fn last_step(&self) -> Option<(f64, f64)> {
        (self.dense_h > 0.0).then_some((self.dense_t0, self.dense_t0 + self.dense_h))
    }

    /// The solution at time `t` from the continuous extension of the last accepted step
    /// (Hairer, Nørsett & Wanner II.6, `CONTD5` of `dopri5.f`): fourth-order accurate inside
    /// the step, equal to its start and end values at its ends (to rounding). Meant for
    /// `t` in [`last_step`](Self::last_step); outside it, it extrapolates. Costs no evaluation.
    /// Before the first step it writes zeros.
    #[allow(clippy::needless_range_loop)]
    pub fn dense_output(&self, t: f64, out: &mut [f64; N]) {
        if self.dense_h <= 0.0 {
            *out = [0.0; N];
            return;
        }
        let theta = (t - self.dense_t0) / self.dense_h;
        let theta1 = 1.0 - theta;
        let [r1, r2, r3, r4, r5] = &self.dense;
        for i in 0..N {
            out[i] = r1[i] + theta * (r2[i] + theta1 * (r3[i] + theta * (r4[i] + theta1 * r5[i])));
        }
    }

    /// Counters so far.
    pub fn stats(&self) -> Dopri5Stats {
        self.stats
    }

    /// Forgets the stored first stage (call after changing the state or inputs from outside).
    pub fn invalidate(&mut self) {
        self.k1_valid = false;
    }

    // Index loops over the stage arrays read like the Butcher tableau they implement.
    #[allow(clippy::needless_range_loop)]
    fn initial_step<S: System<N>>(&mut self, sys: &mut S, t: f64, y: &[f64; N]) -> Result<f64, Error> {
        // Hairer's starting-step heuristic (II.4), order 5.
        let sc = |i: usize, y: &[f64; N]| self.atol + self.rtol * y[i].abs();
        // `x * x`, not `powi`: f64::powi is not in core, so no_std builds (wasm32v1-none) lack it.
        let sq = |x: f64| x * x;
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            d0 += sq(y[i] / sc(i, y));
            d1 += sq(self.k1[i] / sc(i, y));
        }
        let (d0, d1) = (crate::math::sqrt(d0 / N as f64), crate::math::sqrt(d1 / N as f64));
        let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = y[i] + h0 * self.k1[i];
        }
        let mut f1 = [0.0; N];
        sys.derivative(t + h0, &y1, &mut f1)?;
        self.stats.evaluations += 1;
        let mut d2 = 0.0;
        for i in 0..N {
            d2 += sq((f1[i] - self.k1[i]) / sc(i, y));
        }
        let d2 = crate::math::sqrt(d2 / N as f64) / h0;
        let h1 = if d1.max(d2) <= 1e-15 { (h0 * 1e-3).max(1e-6) } else { pow(0.01 / d1.max(d2), 0.2) };
        Ok((100.0 * h0).min(h1).min(self.h_max))
    }

    #[allow(clippy::needless_range_loop)]
    /// Takes one accepted step from `t` towards `t_end` (never past it, nor past a kink).
    /// Returns the new time. Rejected trial steps are retried internally.
    pub fn step<S: System<N>>(&mut self, sys: &mut S, t: f64, y: &mut [f64; N], t_end: f64) -> Result<f64, Error> {
        if !self.k1_valid {
            sys.derivative(t, y, &mut self.k1)?;
            self.stats.evaluations += 1;
            self.k1_valid = true;
            if self.h <= 0.0 {
                self.h = self.initial_step(sys, t, y)?;
            }
        }
        let mut limit = t_end;
        let mut at_kink = false;
        if let Some(k) = sys.next_kink_after(t) {
            if k <= limit {
                limit = k;
                at_kink = true;
            }
        }
        loop {
            if self.stats.accepted + self.stats.rejected >= self.max_steps {
                return Err(Error::StepTooSmall { t_s: t });
            }
            let mut h = self.h.min(self.h_max);
            let mut last = false;
            // Stretch by up to 1 % rather than leave a sliver before the limit.
            if t + 1.01 * h >= limit {
                h = limit - t;
                last = true;
            }
            if h < self.h_min {
                if last && h > 0.0 {
                    // A sliver left by rounding: finish it.
                } else {
                    return Err(Error::StepTooSmall { t_s: t });
                }
            }
            let k1 = self.k1;
            // Every stage is written by its evaluation before it is read.
            let [k2, k3, k4, k5, k6, k7] = &mut self.stages;
            let mut yt = [0.0; N];
            let mut y_new = [0.0; N];
            // A stage that fails at a trial state (non-finite, or a singular 5×5 system) says the
            // trial step went too far, not that the run must end: reject it and shrink, as for a
            // non-finite error estimate below.
            let trial: Result<f64, Error> = 'trial: {
                for i in 0..N {
                    yt[i] = y[i] + h * A21 * k1[i];
                }
                if let Err(e) = sys.derivative(t + C2 * h, &yt, k2) {
                    break 'trial Err(e);
                }
                for i in 0..N {
                    yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
                }
                if let Err(e) = sys.derivative(t + C3 * h, &yt, k3) {
                    break 'trial Err(e);
                }
                for i in 0..N {
                    yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
                }
                if let Err(e) = sys.derivative(t + C4 * h, &yt, k4) {
                    break 'trial Err(e);
                }
                for i in 0..N {
                    yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
                }
                if let Err(e) = sys.derivative(t + C5 * h, &yt, k5) {
                    break 'trial Err(e);
                }
                for i in 0..N {
                    yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
                }
                // The last stages sit at t + h; when that is a kink, evaluate them a rounding step
                // before it, so this step sees only its own smooth piece of a piecewise input.
                let t_new = if last { limit } else { t + h };
                let t_eval = if last && at_kink { t_new.next_down() } else { t_new };
                if let Err(e) = sys.derivative(t_eval, &yt, k6) {
                    break 'trial Err(e);
                }
                for i in 0..N {
                    y_new[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
                }
                if let Err(e) = sys.derivative(t_eval, &y_new, k7) {
                    break 'trial Err(e);
                }
                Ok(t_new)
            };
            let t_new = match trial {
                Ok(t_new) => t_new,
                Err(e) => {
                    self.stats.rejected += 1;
                    self.h = h * 0.2;
                    if !matches!(e, Error::NonFinite { .. } | Error::Singular { .. }) || self.h < self.h_min {
                        return Err(e);
                    }
                    continue;
                }
            };
            self.stats.evaluations += 6;
            let mut err = 0.0;
            for i in 0..N {
                let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
                let sc = self.atol + self.rtol * y[i].abs().max(y_new[i].abs());
                err += (e / sc) * (e / sc);
            }
            let err = crate::math::sqrt(err / N as f64);
            if !err.is_finite() {
                self.stats.rejected += 1;
                self.h = h * 0.2;
                if self.h < self.h_min {
                    return Err(Error::NonFinite { t_s: t, state: "adaptive step" });
                }
                continue;
            }
            let factor = if err == 0.0 { 5.0 } else { (0.9 * pow(err, -0.2)).clamp(0.2, 5.0) };
            if err <= 1.0 {
                self.stats.accepted += 1;
                // Continuous extension (dopri5.f: RCONT1..5) before y is overwritten.
                for i in 0..N {
                    let ydiff = y_new[i] - y[i];
                    let bspl = h * k1[i] - ydiff;
                    self.dense[0][i] = y[i];
                    self.dense[1][i] = ydiff;
                    self.dense[2][i] = bspl;
                    self.dense[3][i] = ydiff - h * k7[i] - bspl;
                    self.dense[4][i] =
                        h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
                }
                self.dense_t0 = t;
                self.dense_h = t_new - t;
                *y = y_new;
                self.k1 = *k7;
                // At a kink the right-hand side changes: the FSAL stage belongs to the old piece.
                if last && at_kink {
                    self.k1_valid = false;
                }
                if !last || factor < 1.0 {
                    self.h = h * factor.min(if last { 1.0 } else { 5.0 });
                }
                return Ok(t_new);
            }
            self.stats.rejected += 1;
            self.h = h * factor.min(1.0);
        }
    }

    /// Integrates from `t` to `t_end` exactly, in as many adaptive steps as needed.
    pub fn advance_to<S: System<N>>(&mut self, sys: &mut S, t: &mut f64, y: &mut [f64; N], t_end: f64) -> Result<(), Error> {
        while *t < t_end {
            *t = self.step(sys, *t, y, t_end)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator driven at 3 rad/s.
    struct Forced;

    impl System<2> for Forced {
        fn derivative(&mut self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), Error> {
            *dy = [y[1], -4.0 * y[0] - 0.3 * y[1] + libm::sin(3.0 * t)];
            Ok(())
        }
    }

    /// The stage buffers are reused from try to try without clearing: a stage must be written
    /// before it is read. With NaN left in them, the steps must be those of a fresh integrator.
    #[test]
    fn a_step_never_reads_a_stage_left_from_an_earlier_try() {
        let mut fresh = Dopri5::<2>::new(1e-8, 1e-10);
        let mut stale = fresh;
        stale.stages = [[f64::NAN; 2]; 6];
        let (mut ya, mut yb) = ([1.0, 0.0], [1.0, 0.0]);
        let (mut ta, mut tb) = (0.0, 0.0);
        while ta < 5.0 {
            ta = fresh.step(&mut Forced, ta, &mut ya, 5.0).unwrap();
            tb = stale.step(&mut Forced, tb, &mut yb, 5.0).unwrap();
            assert_eq!((ta.to_bits(), ya.map(f64::to_bits)), (tb.to_bits(), yb.map(f64::to_bits)), "at t = {ta}");
            stale.stages = [[f64::NAN; 2]; 6];
        }
        assert!(fresh.stats().accepted > 20, "a real run, not a single step");
    }
}
