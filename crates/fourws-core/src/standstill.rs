//! The standstill regime, MODEL.md §9 (ours; the paper's model is for forward motion only).
//!
//! Three pieces, each exactly neutral above its band so the paper model is untouched there:
//!
//! * **Friction-like resistances.** Rolling resistance `e·Fz_i` and brake torque `Tbrk_i` act
//!   like Coulomb friction: full and against the wheel's motion while it rolls. In throttle
//!   and brake modes, below `u_fric` (0.1 m/s) the car is held by static friction when the
//!   resistances can hold it: the model then prescribes `u̇ = u̇_slide·u/u_fric` (u̇_slide: the
//!   deceleration sliding with full friction, so u̇ is continuous at the band's edge and zero at
//!   rest) and solves for the share of the friction capacity this needs, sliding with the full
//!   friction if the share exceeds ±1. A braked or coasting car therefore comes to rest and
//!   stays there, its speed never changing sign, whatever the body's pitch does; a throttle
//!   below the rolling resistance does not move it; a larger one drives it off forwards.
//!   In track mode, stopping within the band, the tracker's u̇ is kept, but where the rolling
//!   resistance alone would decelerate more than that, the drive lets go (torque 0) and the
//!   resistance holds the asked u̇ as static friction (`dynamics`): a stopped car is not driven.
//! * **Tyre lateral forces** are multiplied by `w(u) = smoothstep(u / u_blend)`
//!   (`3x² − 2x³`, 0 at rest, 1 from u_blend up), removing the slip-angle singularity that
//!   would push a steered car sideways at rest.
//! * **Sideslip and yaw** follow `v̇ = w·v̇_dyn + (1 − w)(v_kin − v)/τ_kin` and likewise ṙ,
//!   with the kinematic single-track values (no slip at either axle)
//!   `r_kin = u (tan δf − tan δr)/L`, `v_kin = u (b tan δf + a tan δr)/L`.
//!
//! * **Slip angle below the floor speed** (see [`slip_angle_rad`]): where a wheel's forward
//!   speed u_i is below `u_floor`, (21) with `max(u_i, u_floor)` would report a slip of about
//!   `−(1 − u_i/u_floor)·δ_i` for a wheel that rolls without slip, and the blended tyre forces
//!   would then fight the kinematic relations (a car at full lock with part throttle crept at
//!   0.3 m/s for ever). Below the floor the slip is measured from the rolling direction:
//!   `α_i = atan(v_i/u_floor) − atan(u_i·tan δ_i/u_floor)`, which is 0 for rolling without slip,
//!   meets (21) at `u_i = u_floor` and is (21) itself above it.
//!
//! The weight w is C¹ in the state and the slip angle continuous at `u_i = u_floor`, so the
//! state derivative does not jump at the band edges.

use crate::math::{atan, smoothstep, tan};
use crate::params::Params;

/// Weight of the dynamic (paper) model at forward speed `u_m_s`: 0 at rest, 1 from the blend speed up.
#[inline]
pub fn dynamic_weight(p: &Params, u_m_s: f64) -> f64 {
    smoothstep(u_m_s / p.standstill_blend_m_s)
}

/// Direction factor of the resistances of a wheel moving forward at `u_m_s`: +1 forward,
/// −1 backward, 0 at rest (Coulomb friction). Near rest, throttle and brake modes switch to
/// static friction (`dynamics`), so this sign never reverses the car.
#[inline]
pub fn friction_factor(_p: &Params, u_m_s: f64) -> f64 {
    if u_m_s > 0.0 {
        1.0
    } else if u_m_s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Kinematic single-track `(v_kin, r_kin)` at forward speed u and road-wheel angles δf, δr.
#[inline]
pub fn kinematic_velocities(p: &Params, u_m_s: f64, steer_front_rad: f64, steer_rear_rad: f64) -> (f64, f64) {
    let (tf, tr) = (tan(steer_front_rad), tan(steer_rear_rad));
    let l = p.wheelbase_m();
    (u_m_s * (p.b_m * tf + p.a_m * tr) / l, u_m_s * (tf - tr) / l)
}

/// Slip angle α_i of a wheel with forward speed `u_i`, lateral speed `v_i` and steer `delta_i`
/// (body axes), rad: (21) `atan(v_i/u_i) − δ_i` exactly when `u_i ≥ u_floor`; below the floor
/// `atan(v_i/u_floor) − atan(u_i·tan δ_i/u_floor)`, zero when the wheel rolls along its plane
/// (`v_i = u_i·tan δ_i`) and continuous at `u_i = u_floor`. (Fix: the plain floor of MODEL.md
/// §7, `atan(v_i/max(u_i, u_floor)) − δ_i`, gives a wheel rolling without slip below the floor a
/// slip of up to −δ_i.)
#[inline]
pub fn slip_angle_rad(p: &Params, u_i: f64, v_i: f64, delta_i: f64) -> f64 {
    if u_i >= p.u_floor_m_s {
        atan(v_i / u_i) - delta_i
    } else {
        atan(v_i / p.u_floor_m_s) - atan(u_i * tan(delta_i) / p.u_floor_m_s)
    }
}
