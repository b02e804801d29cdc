//! The output channels of one sample: the ten standard outputs of MODEL.md §6 first, in the
//! CLI's column order, then everything else under unit-suffixed names.

use crate::dynamics::Outputs;
use crate::state::State;

/// One output channel.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Channel {
    /// Column name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Meaning.
    pub doc: &'static str,
}

const fn ch(name: &'static str, unit: &'static str, doc: &'static str) -> Channel {
    Channel { name, unit, doc }
}

/// Number of channels in a [`Sample`].
pub const N_CHANNELS: usize = 41;

/// One sample: every channel at one instant, in [`CHANNELS`] order.
pub type Sample = [f64; N_CHANNELS];

/// The channels, in sample order.
pub const CHANNELS: [Channel; N_CHANNELS] = [
    ch("t", "s", "time"),
    ch("x", "m", "ground X of O (initial heading)"),
    ch("y", "m", "ground Y of O (right of the initial heading)"),
    ch("psi", "rad", "yaw angle, positive right"),
    ch("u", "m/s", "forward velocity"),
    ch("v", "m/s", "lateral velocity, positive right"),
    ch("r", "rad/s", "yaw rate, positive right turn"),
    ch("phi", "rad", "roll angle, positive right side down"),
    ch("theta", "rad", "pitch angle, positive nose up"),
    ch("ay", "m/s²", "lateral acceleration v̇ + r·u, positive right"),
    ch("p_rad_s", "rad/s", "roll rate"),
    ch("q_rad_s", "rad/s", "pitch rate"),
    ch("ax_m_s2", "m/s²", "forward acceleration u̇ − r·v"),
    ch("beta_rad", "rad", "sideslip angle atan2(v, u)"),
    ch("delta_f_rad", "rad", "front road-wheel angle"),
    ch("delta_r_rad", "rad", "rear road-wheel angle Kl·δf"),
    ch("kl", "-", "rear/front steer ratio in force"),
    ch("alpha_fr_rad", "rad", "slip angle, front right"),
    ch("alpha_fl_rad", "rad", "slip angle, front left"),
    ch("alpha_rr_rad", "rad", "slip angle, rear right"),
    ch("alpha_rl_rad", "rad", "slip angle, rear left"),
    ch("fy_fr_n", "N", "lateral tyre force, front right (wheel axes, positive right)"),
    ch("fy_fl_n", "N", "lateral tyre force, front left"),
    ch("fy_rr_n", "N", "lateral tyre force, rear right"),
    ch("fy_rl_n", "N", "lateral tyre force, rear left"),
    ch("ft_fr_n", "N", "tangential tyre force, front right (positive forward)"),
    ch("ft_fl_n", "N", "tangential tyre force, front left"),
    ch("ft_rr_n", "N", "tangential tyre force, rear right"),
    ch("ft_rl_n", "N", "tangential tyre force, rear left"),
    ch("fz_fr_n", "N", "normal load, front right"),
    ch("fz_fl_n", "N", "normal load, front left"),
    ch("fz_rr_n", "N", "normal load, rear right"),
    ch("fz_rl_n", "N", "normal load, rear left"),
    ch("omega_fr_rad_s", "rad/s", "wheel spin, front right"),
    ch("omega_fl_rad_s", "rad/s", "wheel spin, front left"),
    ch("omega_rr_rad_s", "rad/s", "wheel spin, rear right"),
    ch("omega_rl_rad_s", "rad/s", "wheel spin, rear left"),
    ch("drive_torque_nm", "N·m", "drive torque per rear wheel (negative: retarding)"),
    ch("radius_m", "m", "instantaneous turning radius √(u²+v²)/r, signed like r; inf when r = 0"),
    ch("speed_m_s", "m/s", "ground speed √(u²+v²)"),
    ch("model_weight", "-", "weight of the paper model vs the standstill regime (1 above the blend speed)"),
];

/// Index of the channel `name`.
pub fn index_of(name: &str) -> Option<usize> {
    CHANNELS.iter().position(|c| c.name == name)
}

/// Fills a sample from a state and the outputs evaluated at it.
pub fn sample(state: &State, o: &Outputs) -> Sample {
    let mut s = [0.0; N_CHANNELS];
    let head = [
        state.t_s,
        state.x_m,
        state.y_m,
        state.psi_rad,
        state.u_m_s,
        state.v_m_s,
        state.r_rad_s,
        state.phi_rad,
        state.theta_rad,
        o.ay_m_s2,
        state.p_rad_s,
        state.q_rad_s,
        o.ax_m_s2,
        o.sideslip_rad,
        o.steer_front_rad,
        o.steer_rear_rad,
        o.kl,
    ];
    s[..17].copy_from_slice(&head);
    s[17..21].copy_from_slice(&o.slip_rad);
    s[21..25].copy_from_slice(&o.lateral_force_n);
    s[25..29].copy_from_slice(&o.tangential_force_n);
    s[29..33].copy_from_slice(&o.normal_force_n);
    s[33..37].copy_from_slice(&o.wheel_spin_rad_s);
    s[37] = o.drive_torque_nm;
    s[38] = o.radius_m;
    s[39] = state.speed_m_s();
    s[40] = o.dynamic_weight;
    s
}

/// The name of the first channel of `s` that is NaN or infinite, if any (`radius_m` may be
/// ±∞: that is a straight line, not a failure).
pub fn first_non_finite(s: &Sample) -> Option<&'static str> {
    s.iter()
        .zip(CHANNELS.iter())
        .find(|(x, c)| !(x.is_finite() || (c.name == "radius_m" && x.is_infinite())))
        .map(|(_, c)| c.name)
}
