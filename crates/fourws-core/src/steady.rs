//! Steady-state cornering: the equilibrium of the full model at constant speed and steer.
//!
//! Hold mode, p = q = 0: Newton's method on `v̇ = ṙ = ṗ = q̇ = 0` over the unknowns
//! `(v, r, φ, θ)`, with a forward-difference Jacobian of the full [`evaluate`], started from
//! the extended linear limit of MODEL.md §8 (c2). Converges in a handful of iterations
//! below the tyre peak; reports how many and the final residual, and whether the turn is
//! stable (the linearised model's growth rate about it, [`crate::stability`]).

use crate::bicycle;
use crate::dynamics::{derivative, evaluate};
use crate::error::{check_input, Error};
use crate::inputs::{Inputs, Longitudinal, RearSteer};
use crate::linsolve::solve5;
use crate::params::Params;
use crate::tyre::peak_slip_rad;

/// A steady turn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadyState {
    /// Forward speed u, m/s.
    pub u_m_s: f64,
    /// Lateral velocity v, m/s.
    pub v_m_s: f64,
    /// Yaw rate r, rad/s.
    pub r_rad_s: f64,
    /// Roll angle φ, rad.
    pub phi_rad: f64,
    /// Pitch angle θ, rad.
    pub theta_rad: f64,
    /// Lateral acceleration r·u, m/s².
    pub ay_m_s2: f64,
    /// Sideslip atan2(v, u), rad.
    pub sideslip_rad: f64,
    /// Turning radius √(u²+v²)/r, m (∞ when r = 0).
    pub radius_m: f64,
    /// Drive torque per rear wheel that holds the speed, N·m.
    pub drive_torque_nm: f64,
    /// Newton iterations taken.
    pub iterations: u32,
    /// Largest |residual| at the end (m/s², rad/s²).
    pub residual: f64,
    /// The plain linear bicycle model's yaw rate at the same inputs, rad/s (for comparison).
    pub linear_r_rad_s: f64,
    /// Slip angles α_i of the turn, rad, order fR fL rR rL (as [`Outputs::slip_rad`](crate::dynamics::Outputs::slip_rad)).
    pub slip_rad: [f64; 4],
    /// Slip angle at which the front and the rear tyre's cubic peaks, `√(C1/(3C3))`, rad.
    pub peak_slip_rad: [f64; 2],
    /// How fast a disturbance of the turn grows, 1/s (the largest real part of the linearised
    /// model's eigenvalues, [`Linearised::growth_rate_per_s`](crate::stability::Linearised::growth_rate_per_s)):
    /// negative when the car settles into it, about 0 for the paper car's undamped roll and
    /// pitch and for the held speed (a mode that neither grows nor decays), positive for an
    /// unstable equilibrium, which no run reaches. Typ. −1e-3 to 0 for the presets' turns, 0.4
    /// to 0.8 for a rear-weak car past its critical speed.
    pub growth_rate_per_s: f64,
}

impl SteadyState {
    /// Whether any tyre works past its peak slip: there the paper's cubic loses force as slip
    /// grows (the `saturate` tyre holds it). Newton finds such turns, but they lie outside the
    /// tyre's useful range; the live page flags the same condition.
    pub fn past_tyre_peak(&self) -> bool {
        self.slip_rad[..2].iter().any(|a| a.abs() > self.peak_slip_rad[0])
            || self.slip_rad[2..].iter().any(|a| a.abs() > self.peak_slip_rad[1])
    }

    /// Whether the turn is an unstable equilibrium: the equations balance, but a disturbance
    /// grows faster than [`UNSTABLE_GROWTH_PER_S`], so a car never settles into it (a run
    /// from straight running spins or runs wide instead).
    pub fn unstable(&self) -> bool {
        self.growth_rate_per_s > UNSTABLE_GROWTH_PER_S || self.growth_rate_per_s.is_nan()
    }
}

/// Growth rate above which [`SteadyState::unstable`] holds, 1/s: an e-folding time of 100 s, far
/// above the round-off of an undamped mode's ~0 and far below a spinning car's ~1/s.
pub const UNSTABLE_GROWTH_PER_S: f64 = 0.01;

/// Solves for the steady turn at speed `u_m_s`, front steer `steer_front_rad`, ratio `kl`.
pub fn steady_state(p: &Params, u_m_s: f64, steer_front_rad: f64, kl: f64) -> Result<SteadyState, Error> {
    p.validate()?;
    check_input("speed_m_s", u_m_s, p.standstill_blend_m_s, crate::inputs::SPEED_MAX_M_S)?;
    let inputs = Inputs { steer_front_rad, rear_steer: RearSteer::Ratio(kl), longitudinal: Longitudinal::Hold };
    inputs.validate()?;
    let (v0, r0) = bicycle::extended_steady(p, u_m_s, steer_front_rad, kl);
    let ms_g_h = p.mass_sprung_kg * p.gravity_m_s2 * p.h_m;
    let phi0 = -p.mass_sprung_kg * p.h_m * r0 * u_m_s / (p.k_roll_nm_per_rad - ms_g_h);
    let mut x = [v0, r0, phi0, 0.0];
    let residual = |x: &[f64; 4]| -> Result<[f64; 4], Error> {
        let s = [0.0, 0.0, 0.0, u_m_s, x[0], x[1], x[2], 0.0, x[3], 0.0];
        let d = derivative(p, 0.0, &s, &inputs)?;
        Ok([d[4], d[5], d[7], d[9]])
    };
    let mut res = residual(&x)?;
    let mut iterations = 0;
    let scale = 1.0e-8;
    while iterations < 50 && res.iter().fold(0.0f64, |m, r| m.max(r.abs())) > 1.0e-13 {
        iterations += 1;
        let mut jac = [[0.0; 5]; 5];
        for j in 0..4 {
            let mut xp = x;
            let hj = scale * (1.0 + x[j].abs());
            xp[j] += hj;
            let rp = residual(&xp)?;
            for i in 0..4 {
                jac[i][j] = (rp[i] - res[i]) / hj;
            }
        }
        jac[4][4] = 1.0;
        let mut rhs = [-res[0], -res[1], -res[2], -res[3], 0.0];
        if !solve5(&mut jac, &mut rhs) {
            return Err(Error::Singular { t_s: 0.0 });
        }
        for j in 0..4 {
            x[j] += rhs[j];
        }
        res = residual(&x)?;
    }
    let worst = res.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    if worst.is_nan() || worst > 1.0e-9 {
        return Err(Error::NoSteadyState { reason: "Newton's method did not converge (the turn may be past the tyre's peak)" });
    }
    // Newton can land on roots no car can be in (past the cubic tyre's peak, or with the
    // body tipped over): accept only a turn with the body upright and the car moving forward.
    if x[2].abs() > 0.5 || x[3].abs() > 0.5 || x[0].abs() >= u_m_s {
        return Err(Error::NoSteadyState { reason: "the only equilibrium found is not physical (|roll| or |pitch| > 0.5 rad, or |v| ≥ u)" });
    }
    let s = [0.0, 0.0, 0.0, u_m_s, x[0], x[1], x[2], 0.0, x[3], 0.0];
    let ev = evaluate(p, 0.0, &s, &inputs)?;
    let (_, r_lin) = bicycle::linear_steady(p, u_m_s, steer_front_rad, kl);
    let growth_rate_per_s = crate::stability::Linearised::at(p, &inputs, &s)?.growth_rate_per_s();
    Ok(SteadyState {
        u_m_s,
        v_m_s: x[0],
        r_rad_s: x[1],
        phi_rad: x[2],
        theta_rad: x[3],
        ay_m_s2: ev.outputs.ay_m_s2,
        sideslip_rad: ev.outputs.sideslip_rad,
        radius_m: ev.outputs.radius_m,
        drive_torque_nm: ev.outputs.drive_torque_nm,
        iterations,
        residual: worst,
        linear_r_rad_s: r_lin,
        slip_rad: ev.outputs.slip_rad,
        peak_slip_rad: [
            peak_slip_rad(p.c1_front_n_per_rad, p.c3_front_n_per_rad3),
            peak_slip_rad(p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3),
        ],
        growth_rate_per_s,
    })
}
