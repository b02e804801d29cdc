//! Engine and driveline, MODEL.md §3.7 (29)–(31): drive torque per rear wheel.

use crate::math::PI;
use crate::params::{EngineModel, Params};

/// Engine torque Me, N·m, at throttle `throttle` and mean rear-wheel spin `omega_rad_s`.
///
/// `curve`: `Me = τ·max(0, 9549·(pemax/np)·(c1 + c2·x − x²))`, `x = ne/np`, which equals
/// (30) `9549·pe/ne` with (31) but stays regular at ne = 0.
pub fn engine_torque_nm(p: &Params, throttle: f64, omega_rad_s: f64) -> f64 {
    match p.engine_model {
        EngineModel::Constant => throttle * p.engine_torque_nm,
        EngineModel::Curve => {
            let ne_rpm = (30.0 / PI) * p.gear_ratio * p.final_drive_ratio * omega_rad_s;
            let x = ne_rpm / p.engine_np_rpm;
            let shape = p.engine_c1 + p.engine_c2 * x - x * x;
            throttle * (9549.0 * (p.engine_pmax_kw / p.engine_np_rpm) * shape).max(0.0)
        }
    }
}

/// Drive torque per rear wheel `T = ½·ig·i0·ηT·Me` (29), N·m.
pub fn drive_torque_nm(p: &Params, throttle: f64, omega_rad_s: f64) -> f64 {
    0.5 * p.gear_ratio * p.final_drive_ratio * p.driveline_efficiency * engine_torque_nm(p, throttle, omega_rad_s)
}

/// The drive torque per rear wheel at full throttle, N·m, with the wheels spinning at
/// `wheel_spin_rad_s` (fR, fL, rR, rL; the engine turns with the rear pair's mean): the most the
/// speed tracker of track mode can ask for.
pub fn full_throttle_torque_nm(p: &Params, wheel_spin_rad_s: &[f64; 4]) -> f64 {
    drive_torque_nm(p, 1.0, 0.5 * (wheel_spin_rad_s[2] + wheel_spin_rad_s[3]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_peaks_near_the_table_torque_at_half_rated_speed() {
        let p = Params { engine_model: EngineModel::Curve, ..Params::default() };
        // ne = 2800 rpm ⇒ ω = 2800·π/30 / (ig·i0).
        let omega = 2800.0 * PI / 30.0 / (p.gear_ratio * p.final_drive_ratio);
        let me = engine_torque_nm(&p, 1.0, omega);
        assert!((me - 170.5).abs() < 0.1, "Me = {me}");
        assert_eq!(engine_torque_nm(&p, 1.0, 1.0e4), 0.0);
    }
}
