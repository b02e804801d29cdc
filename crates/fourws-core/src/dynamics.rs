//! The equations of motion: MODEL.md §3.1–§3.9, with the §9 standstill regime.
//!
//! Kinematics (1)–(3); sprung-mass acceleration (11)–(13); slip angles and tyre forces
//! (20)–(22); aerodynamics (23); normal loads (34)–(37) with the §4.7 sign fix; wheels
//! (24)–(28) with pure rolling (32)–(33), (D3), (D4); engine (29)–(31); surge (D1), lateral
//! (38), yaw (39)/(D2), roll (41), pitch (42). All five balances are built as affine forms in
//! the unknowns (see [`crate::affine`]) and solved as one 5×5 system (§3.9): no iteration.

use crate::affine::Aff;
use crate::aero;
use crate::engine;
use crate::error::Error;
use crate::inputs::{Inputs, Longitudinal};
use crate::linsolve::solve5;
use crate::math::{atan2, hypot, limit, sin_cos};
use crate::params::Params;
use crate::standstill;
use crate::state::N_STATES;
use crate::tyre;
use glam::DVec2;

/// Wheel order used in every per-wheel array: front right, front left, rear right, rear left.
pub const WHEELS: [&str; 4] = ["fr", "fl", "rr", "rl"];

/// Everything the model computes besides the state derivative, at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// Forward acceleration of O, `u̇ − r v` (2), m/s².
    pub ax_m_s2: f64,
    /// Lateral acceleration of O, `v̇ + r u` (2), positive right, m/s².
    pub ay_m_s2: f64,
    /// Sideslip angle β = atan2(v, u), rad.
    pub sideslip_rad: f64,
    /// Front road-wheel angle δf, rad.
    pub steer_front_rad: f64,
    /// Rear road-wheel angle δr = Kl·δf, rad.
    pub steer_rear_rad: f64,
    /// Rear/front ratio Kl in force, –.
    pub kl: f64,
    /// Slip angles α_i (21), rad, order fR fL rR rL.
    pub slip_rad: [f64; 4],
    /// Lateral tyre forces F_i (22), wheel axes, positive to the wheel's right, N.
    pub lateral_force_n: [f64; 4],
    /// Tangential tyre forces Ft_i (D4), wheel axes, positive forward (traction), N.
    pub tangential_force_n: [f64; 4],
    /// Normal loads Fz_i (34)–(37), N.
    pub normal_force_n: [f64; 4],
    /// Wheel spins ω_i = V_i/R (32)–(33), rad/s.
    pub wheel_spin_rad_s: [f64; 4],
    /// Drive torque T per rear wheel, N·m (negative: retarding).
    pub drive_torque_nm: f64,
    /// Instantaneous turning radius √(u²+v²)/r, signed like r (positive right turn), m; +∞ when r = 0.
    pub radius_m: f64,
    /// Weight of the paper model against the standstill regime, 0–1 (1 above the blend speed).
    pub dynamic_weight: f64,
    /// Accelerations (u̇, v̇, ṙ, ṗ, q̇) in m/s² and rad/s².
    pub accelerations: [f64; 5],
}

impl Outputs {
    /// Whether the drive torque is at what full throttle gives (track mode: the speed tracker
    /// asked for more, so the car falls below its target speed, as in a hard turn at speed).
    pub fn drive_at_full_throttle(&self, p: &Params) -> bool {
        let t_max = engine::full_throttle_torque_nm(p, &self.wheel_spin_rad_s);
        t_max > 0.0 && self.drive_torque_nm >= t_max * (1.0 - 1e-9)
    }
}

/// The result of one derivative evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// `ds/dt` for `s = (X, Y, ψ, u, v, r, φ, p, θ, q)`.
    pub derivative: [f64; N_STATES],
    /// Forces, loads, accelerations and angles at this instant.
    pub outputs: Outputs,
}

/// Evaluates the model at time `t_s` (used only to label errors), state vector `s` and inputs.
pub fn evaluate(p: &Params, t_s: f64, s: &[f64; N_STATES], inputs: &Inputs) -> Result<Evaluation, Error> {
    let mut e = Evaluation { derivative: [0.0; N_STATES], outputs: Outputs::default() };
    evaluate_into(p, t_s, s, inputs.steer_front_rad, inputs, &mut e.derivative, Some(&mut e.outputs))?;
    Ok(e)
}

/// The state derivative alone, as [`evaluate`] computes it (the same value to the bit), without
/// the outputs (the integrators' stages run the same body into their own buffers).
pub fn derivative(p: &Params, t_s: f64, s: &[f64; N_STATES], inputs: &Inputs) -> Result<[f64; N_STATES], Error> {
    let mut dy = [0.0; N_STATES];
    evaluate_into(p, t_s, s, inputs.steer_front_rad, inputs, &mut dy, None)?;
    Ok(dy)
}

/// [`evaluate`], writing the derivative into `dy` and the outputs only where asked: the
/// integrators' stages skip their sideslip, radius, loads and forces, and no ~400-byte
/// [`Evaluation`] is copied per stage. One body for both, not two inlined copies: the wasm stays
/// small. The front steer is `steer_front_rad`; `inputs.steer_front_rad` is not read, so a stage
/// passes a drive's own inputs and its own buffer and nothing is copied (in wasm a copy of the
/// ~460-byte inputs or of the result is a `memory.copy`, a call out of the compiled code).
pub(crate) fn evaluate_into(
    p: &Params,
    t_s: f64,
    s: &[f64; N_STATES],
    steer_front_rad: f64,
    inputs: &Inputs,
    dy: &mut [f64; N_STATES],
    want: Option<&mut Outputs>,
) -> Result<(), Error> {
    let [_, _, psi, u, v, r, phi, p_roll, theta, q] = *s;
    let d = p.track_m;
    let rw = p.wheel_radius_m;

    let (sphi, cphi) = sin_cos(phi);
    let (sth, cth) = sin_cos(theta);

    let kl = inputs.rear_steer.kl(p, u);
    let delta_f = steer_front_rad;
    let delta_r = kl * delta_f;
    let (sdf, cdf) = sin_cos(delta_f);
    let (sdr, cdr) = sin_cos(delta_r);

    // Wheel geometry (20): fR, fL, rR, rL.
    let xw = [p.a_m, p.a_m, -p.b_m, -p.b_m];
    let yw = [0.5 * d, -0.5 * d, 0.5 * d, -0.5 * d];
    let sigma = [-1.0, -1.0, 1.0, 1.0];
    let lambda = [1.0, -1.0, 1.0, -1.0];
    let sd = [sdf, sdf, sdr, sdr];
    let cd = [cdf, cdf, cdr, cdr];
    let delta = [delta_f, delta_f, delta_r, delta_r];

    let w_dyn = standstill::dynamic_weight(p, u);

    let mut ui = [0.0; 4];
    let mut vi = [0.0; 4];
    let mut slip = [0.0; 4];
    let mut f_lat = [0.0; 4];
    let mut spin = [0.0; 4];
    let mut v_floor = [0.0; 4];
    // Velocity of each wheel centre (20): V_O + r × ρ_i for ρ_i = (x_i, y_i), in body axes.
    let v_o = DVec2::new(u, v);
    for i in 0..4 {
        let v_wheel = v_o + r * DVec2::new(xw[i], yw[i]).perp();
        (ui[i], vi[i]) = (v_wheel.x, v_wheel.y);
        slip[i] = standstill::slip_angle_rad(p, ui[i], vi[i], delta[i]);
        let (c1, c3) = if i < 2 {
            (p.c1_front_n_per_rad, p.c3_front_n_per_rad3)
        } else {
            (p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3)
        };
        f_lat[i] = w_dyn * tyre::lateral_force_n(p.tyre_model, c1, c3, slip[i]);
        let speed = hypot(ui[i], vi[i]);
        spin[i] = speed / rw;
        v_floor[i] = speed.max(p.u_floor_m_s);
    }

    // Longitudinal mode: which unknown z0 is, and the drive/brake torques (§2, §9).
    let (udot, drive, xi, brake_nm) = match inputs.longitudinal {
        Longitudinal::Hold => (Aff::constant(0.0), Aff::unknown(0), 1.0, 0.0),
        Longitudinal::Track { target_m_s } => {
            let mut a = limit((target_m_s - u) / p.track_tau_s, -p.track_decel_max_m_s2, p.track_accel_max_m_s2);
            if target_m_s < p.standstill_friction_m_s && u > target_m_s {
                // Stopping: the tracker's exponential would creep for ever. Decelerate at least
                // at a_stop down to u_fric, then in proportion to u (continuous at u_fric), so
                // the car is at rest within seconds and u never changes sign.
                let a_stop = p.track_stop_decel_m_s2.min(p.track_decel_max_m_s2);
                let floor = if u >= p.standstill_friction_m_s { a_stop } else { a_stop * u / p.standstill_friction_m_s };
                a = a.min(-floor);
            }
            (Aff::constant(a), Aff::unknown(0), 1.0, 0.0)
        }
        Longitudinal::Throttle { throttle } => {
            let omega_rear = 0.5 * (spin[2] + spin[3]);
            let t = engine::drive_torque_nm(p, throttle, omega_rear);
            (Aff::unknown(0), Aff::constant(t), if throttle > 0.0 { 1.0 } else { 0.0 }, 0.0)
        }
        Longitudinal::Brake { torque_nm } => (Aff::unknown(0), Aff::constant(0.0), 0.0, torque_nm),
    };

    let ctx = Balances {
        p,
        s,
        ui,
        vi,
        v_floor,
        f_lat,
        sd,
        cd,
        xw,
        yw,
        sigma,
        lambda,
        sphi,
        cphi,
        sth,
        cth,
        brake_nm,
    };
    let mut solved = if matches!(inputs.longitudinal, Longitudinal::Throttle { .. } | Longitudinal::Brake { .. })
        && u.abs() < p.standstill_friction_m_s
    {
        ctx.solve_with_static_friction(t_s, drive, xi)?
    } else {
        ctx.solve(t_s, udot, drive, xi, Resistance::Smooth)?
    };
    if let Longitudinal::Track { target_m_s } = inputs.longitudinal {
        // The tracker asks for an acceleration; the drive line can only give so much torque.
        let t_max = engine::full_throttle_torque_nm(p, &spin);
        let t_min = -p.track_retard_torque_nm;
        let t = solved.drive.eval(&solved.z);
        if t > t_max || t < t_min {
            let limited = Aff::constant(limit(t, t_min, t_max));
            solved = ctx.solve(t_s, Aff::unknown(0), limited, xi, Resistance::Smooth)?;
        } else if t > 0.0 && u.abs() < p.standstill_friction_m_s && target_m_s < u {
            // Stopping within the friction band, the rolling resistance alone decelerates more
            // than asked: the tracker does not drive the car on against it (that held a car "at
            // rest" with 100 N·m forever) but lets go, and the resistance holds the asked u̇ as
            // static friction, a share under 1 of its capacity. At t = 0 the two agree.
            if let Ok(stick) = ctx.solve(t_s, udot, Aff::constant(0.0), xi, Resistance::Stick) {
                if stick.z[0].abs() <= 1.0 {
                    solved = stick;
                }
            }
        }
    }
    let Solved { z, udot, drive, fz, ft } = solved;

    let u_dot = udot.eval(&z);
    let mut v_dot = z[1];
    let mut r_dot = z[2];
    if w_dyn < 1.0 {
        let (v_kin, r_kin) = standstill::kinematic_velocities(p, u, delta_f, delta_r);
        let relax = 1.0 / p.kinematic_relax_s;
        v_dot = w_dyn * v_dot + (1.0 - w_dyn) * (v_kin - v) * relax;
        r_dot = w_dyn * r_dot + (1.0 - w_dyn) * (r_kin - r) * relax;
    }

    // Kinematics (1): the body-axes velocity of O turned by ψ into the ground frame.
    let (spsi, cpsi) = sin_cos(psi);
    let ground = DVec2::new(cpsi, spsi).rotate(DVec2::new(u, v));
    *dy = [ground.x, ground.y, r, u_dot, v_dot, r_dot, p_roll, z[3], q, z[4]];
    let Some(outputs) = want else { return Ok(()) };

    let speed = hypot(u, v);
    let radius_m = if r != 0.0 { speed / r } else { f64::INFINITY };
    *outputs = Outputs {
        ax_m_s2: u_dot - r * v,
        ay_m_s2: v_dot + r * u,
        sideslip_rad: atan2(v, u),
        steer_front_rad: delta_f,
        steer_rear_rad: delta_r,
        kl,
        slip_rad: slip,
        lateral_force_n: f_lat,
        wheel_spin_rad_s: spin,
        drive_torque_nm: drive.eval(&z),
        radius_m,
        dynamic_weight: w_dyn,
        accelerations: [u_dot, v_dot, r_dot, z[3], z[4]],
        normal_force_n: fz,
        tangential_force_n: ft,
    };
    Ok(())
}

/// How rolling resistance and brake torque act on a wheel (MODEL.md §9 standstill regime).
#[derive(Clone, Copy)]
enum Resistance {
    /// `sign(u_i)·(e·Fz_i + Tbrk_i)`: full and against the wheel's motion (Coulomb friction).
    Smooth,
    /// The full `e·Fz_i + Tbrk_i`, times ±1: sliding friction at the limit.
    Full(f64),
    /// Static friction: `z0·(e·Fz0_i + Tbrk_i)`, the unknown z0 ∈ [−1, 1] being the share of
    /// the friction capacity needed to hold the prescribed u̇.
    Stick,
}

/// Everything about the state and inputs the five balances need, computed once per evaluation.
struct Balances<'a> {
    p: &'a Params,
    s: &'a [f64; N_STATES],
    ui: [f64; 4],
    vi: [f64; 4],
    v_floor: [f64; 4],
    f_lat: [f64; 4],
    sd: [f64; 4],
    cd: [f64; 4],
    xw: [f64; 4],
    yw: [f64; 4],
    sigma: [f64; 4],
    lambda: [f64; 4],
    sphi: f64,
    cphi: f64,
    sth: f64,
    cth: f64,
    brake_nm: f64,
}

/// The solved accelerations with the affine forms of u̇ and the drive torque they came from, and
/// the normal loads and tangential forces at them (values, not forms: a smaller struct to return).
struct Solved {
    z: [f64; 5],
    udot: Aff,
    drive: Aff,
    fz: [f64; 4],
    ft: [f64; 4],
}

impl Balances<'_> {
    /// Throttle and brake modes inside the friction band |u| < u_fric (Coulomb friction):
    /// first the car sliding with the full resistance against it. If that still drives it
    /// forward, it slides. Otherwise static friction holds it: u̇ is prescribed as the sliding
    /// deceleration scaled by u/u_fric (equal to it at the band's edge, so u̇ is continuous,
    /// and vanishing at rest, so u never changes sign), and the share of the friction capacity
    /// that needs is solved for; past ±1 the friction saturates and the car slides.
    fn solve_with_static_friction(&self, t_s: f64, drive: Aff, xi: f64) -> Result<Solved, Error> {
        let u = self.s[3];
        let slide = self.solve(t_s, Aff::unknown(0), drive, xi, Resistance::Full(1.0))?;
        let u_dot_slide = slide.z[0];
        if u_dot_slide >= 0.0 {
            return Ok(slide);
        }
        let held = Aff::constant(u_dot_slide * u / self.p.standstill_friction_m_s);
        match self.solve(t_s, held, drive, xi, Resistance::Stick) {
            Ok(stick) if stick.z[0].abs() <= 1.0 => Ok(stick),
            Ok(stick) => self.solve(t_s, Aff::unknown(0), drive, xi, Resistance::Full(stick.z[0].signum())),
            // No friction capacity at all (e = 0, no brake): nothing can hold the car.
            Err(Error::Singular { .. }) => Ok(slide),
            Err(e) => Err(e),
        }
    }

    /// Builds the five balances (D1), (38), (39), (41), (42) as affine forms and solves them.
    fn solve(&self, t_s: f64, udot: Aff, drive: Aff, xi: f64, resistance: Resistance) -> Result<Solved, Error> {
        let p = self.p;
        let [_, _, _, u, v, r, phi, p_roll, theta, q] = *self.s;
        let (sphi, cphi, sth, cth) = (self.sphi, self.cphi, self.sth, self.cth);
        let mu = p.mass_unsprung_kg;
        let ms = p.mass_sprung_kg;
        let m = mu + ms;
        let l = p.wheelbase_m();
        let g = p.gravity_m_s2;
        let h = p.h_m;
        let d = p.track_m;
        let rw = p.wheel_radius_m;
        let (xw, yw, ui, vi) = (self.xw, self.yw, self.ui, self.vi);
        let vdot = Aff::unknown(1);
        let rdot = Aff::unknown(2);
        let pdot = Aff::unknown(3);
        let qdot = Aff::unknown(4);

        // Sprung-mass acceleration (11)–(13).
        let ai0 = h * (sth * cphi * (p_roll * p_roll + q * q) + 2.0 * cth * sphi * p_roll * q)
            - 2.0 * h * r * cphi * p_roll
            - r * v;
        let aj0 = -h * sphi * p_roll * p_roll - 2.0 * h * r * (cth * cphi * q - sth * sphi * p_roll) + r * u;
        let ak0 = h * (cth * cphi * (p_roll * p_roll + q * q) - 2.0 * sth * sphi * p_roll * q);
        let ai = udot - (h * cth * cphi) * qdot + (h * sth * sphi) * pdot + ai0;
        let aj = vdot + (h * cphi) * pdot + aj0;
        let ak = (h * cth * sphi) * pdot + (h * sth * cphi) * qdot + ak0;

        // Normal loads (34)–(37), Π·Ai front/rear per §4.7.
        let ax = udot - r * v;
        let ayl = vdot + (ms / m * h) * pdot + (r * u - g * ms * h * sphi / (m * d));
        let big_lambda = m * p.hcg_m / (2.0 * l);
        let big_pi = ms * p.hsg_m / (2.0 * l);
        let gamma_f = p.krsf * m * p.hcg_m / (2.0 * d);
        let gamma_r = (1.0 - p.krsf) * m * p.hcg_m / (2.0 * d);
        let fz_front = m * g * p.b_m / (2.0 * l);
        let fz_rear = m * g * p.a_m / (2.0 * l);
        let fz_static = [fz_front, fz_front, fz_rear, fz_rear];
        let gamma = [gamma_f, gamma_f, gamma_r, gamma_r];

        // Wheels (24)–(28), (D3), (D4); aero (23).
        let (fxa, fya) = aero::forces_n(p, u, v);
        let i_rear = p.i_wheel_front_kgm2 + xi * p.i_driveline_kgm2;
        let inertia = [p.i_wheel_front_kgm2, p.i_wheel_front_kgm2, i_rear, i_rear];
        let front_brake = p.brake_front_share * self.brake_nm;
        let rear_brake = (1.0 - p.brake_front_share) * self.brake_nm;
        let brake = [front_brake, front_brake, rear_brake, rear_brake];

        let mut fz = [Aff::constant(0.0); 4];
        let mut ft = [Aff::constant(0.0); 4];
        let mut g1 = mu * ax + ms * ai + fxa;
        let mut g2 = mu * (vdot + r * u) + ms * aj + fya;
        let mut g3 = p.iz_kgm2 * rdot - p.ixz_sprung_kgm2 * pdot;
        for i in 0..4 {
            fz[i] = (self.sigma[i] * big_lambda) * ax + (self.sigma[i] * big_pi) * ai - (self.lambda[i] * gamma[i]) * ayl
                + fz_static[i];
            let omega_dot =
                (1.0 / (rw * self.v_floor[i])) * (ui[i] * (udot - yw[i] * rdot) + vi[i] * (vdot + xw[i] * rdot));
            let capacity = p.rr_offset_m * fz[i] + brake[i];
            let resist = match resistance {
                Resistance::Smooth => standstill::friction_factor(p, ui[i]) * capacity,
                Resistance::Full(sign) => sign * capacity,
                Resistance::Stick => capacity.k * Aff::unknown(0),
            };
            let torque = if i >= 2 { drive } else { Aff::constant(0.0) };
            ft[i] = (1.0 / rw) * (torque - resist - inertia[i] * omega_dot);
            let (sd, cd, f) = (self.sd[i], self.cd[i], self.f_lat[i]);
            g1 = g1 + f * sd - cd * ft[i];
            g2 = g2 - f * cd - sd * ft[i];
            g3 = g3 - f * (xw[i] * cd + yw[i] * sd) - (xw[i] * sd - yw[i] * cd) * ft[i];
        }
        // Roll (41) and pitch (42), with the §9 damping (0 in the paper preset).
        let g4 = p.ix_sprung_kgm2 * pdot - p.ixz_sprung_kgm2 * rdot + (ms * h * sphi) * ak + (ms * h * cth * cphi) * aj
            + (-ms * g * h * sphi + p.k_roll_nm_per_rad * phi + p.c_roll_nms_per_rad * p_roll);
        let g5 = p.iy_sprung_kgm2 * qdot + (ms * h * sth * cphi) * ak - (ms * h * cth * cphi) * ai
            + (-ms * g * h * sth * cphi + p.k_pitch_nm_per_rad * theta + p.c_pitch_nms_per_rad * q);

        // Row by row rather than through an array of the five forms, which was copied whole.
        let mut a = [g1.c, g2.c, g3.c, g4.c, g5.c];
        let mut z = [-g1.k, -g2.k, -g3.k, -g4.k, -g5.k];
        if !solve5(&mut a, &mut z) {
            // A stage of a step that is blowing up arrives here with a non-finite state (its
            // sines are NaN, so is the matrix): that is a non-finite state, not a singular system.
            if let Some(i) = self.s.iter().position(|x| !x.is_finite()) {
                return Err(Error::NonFinite { t_s, state: crate::state::STATE_NAMES[i] });
            }
            return Err(Error::Singular { t_s });
        }
        Ok(Solved { z, udot, drive, fz: fz.map(|f| f.eval(&z)), ft: ft.map(|f| f.eval(&z)) })
    }
}
