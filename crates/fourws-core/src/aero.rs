//! Aerodynamic forces, MODEL.md §3.4 (23) and §4.3: drag and side force at O, no moment.

use crate::params::{AeroModel, Params};

/// `(Fxa, Fya)`, N: the forces that oppose the motion (they enter the balances as −Fxa, −Fya).
#[inline]
pub fn forces_n(p: &Params, u_m_s: f64, v_m_s: f64) -> (f64, f64) {
    let qx = 0.5 * p.air_density_kg_m3 * p.cx * p.area_x_m2;
    let qy = 0.5 * p.air_density_kg_m3 * p.cy * p.area_y_m2;
    match p.aero_model {
        AeroModel::Quadratic => (qx * u_m_s * u_m_s.abs(), qy * v_m_s * v_m_s.abs()),
        AeroModel::PaperLinear => (qx * u_m_s, qy * v_m_s),
    }
}
