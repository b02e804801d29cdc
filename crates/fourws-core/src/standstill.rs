//! The standstill regime, MODEL.md §9 (ours; the paper's model is for forward motion only).
//!
//! Three pieces, each exactly neutral above its band so the paper model is untouched there:
//!
//! * **Friction-like resistances.** Rolling resistance `e·Fz_i` and brake torque `Tbrk_i` are
//!   multiplied by `s_i = sat(u_i / u_fric)` (u_i: the wheel's forward speed), where `sat` is
//!   the odd C¹ cubic `s(3 − s²)/2` on |s| < 1 and ±1 beyond. They oppose motion, vanish at
//!   rest and so can never push the car backwards; a braked car decays to rest with time
//!   constant ≈ `u_fric·M_eff/(brake force)` instead of reversing.
//! * **Tyre lateral forces** are multiplied by `w(u) = smoothstep(u / u_blend)`
//!   (`3x² − 2x³`, 0 at rest, 1 from u_blend up), removing the slip-angle singularity that
//!   would push a steered car sideways at rest.
//! * **Sideslip and yaw** follow `v̇ = w·v̇_dyn + (1 − w)(v_kin − v)/τ_kin` and likewise ṙ,
//!   with the kinematic single-track values (no slip at either axle)
//!   `r_kin = u (tan δf − tan δr)/L`, `v_kin = u (b tan δf + a tan δr)/L`.
//!
//! w and sat are C¹ in the state, so no state or derivative jumps at the band edges.

use crate::math::{smoothstep, tan};
use crate::params::Params;

/// Weight of the dynamic (paper) model at forward speed `u_m_s`: 0 at rest, 1 from the blend speed up.
#[inline]
pub fn dynamic_weight(p: &Params, u_m_s: f64) -> f64 {
    smoothstep(u_m_s / p.standstill_blend_m_s)
}

/// Friction factor of the resistances at wheel forward speed `u_m_s`: −1 … 1, ±1 beyond ±u_fric.
#[inline]
pub fn friction_factor(p: &Params, u_m_s: f64) -> f64 {
    let s = u_m_s / p.standstill_friction_m_s;
    if s >= 1.0 {
        1.0
    } else if s <= -1.0 {
        -1.0
    } else {
        0.5 * s * (3.0 - s * s)
    }
}

/// Kinematic single-track `(v_kin, r_kin)` at forward speed u and road-wheel angles δf, δr.
#[inline]
pub fn kinematic_velocities(p: &Params, u_m_s: f64, steer_front_rad: f64, steer_rear_rad: f64) -> (f64, f64) {
    let (tf, tr) = (tan(steer_front_rad), tan(steer_rear_rad));
    let l = p.wheelbase_m();
    (u_m_s * (p.b_m * tf + p.a_m * tr) / l, u_m_s * (tf - tr) / l)
}
