//! Linear single-track (bicycle) references, MODEL.md §8 (c1), (c2), (d).
//!
//! These closed forms are what the full model must approach for small angles; they also seed
//! the steady-state solver and give the zero-sideslip rear-steer schedule of §9.

use crate::params::Params;

/// Stability factor `K = M(b C_r − a C_f)/(L² C_f C_r)`, s²/m² (2.3885e-3 for the paper's car).
pub fn stability_factor_s2_per_m2(p: &Params) -> f64 {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let l = p.wheelbase_m();
    p.mass_kg() * (p.b_m * cr - p.a_m * cf) / (l * l * cf * cr)
}

/// Steady yaw-rate gain `r/δf = u(1 − Kl)/(L(1 + K u²))`, 1/s (§8 c1).
pub fn yaw_rate_gain_per_s(p: &Params, u_m_s: f64, kl: f64) -> f64 {
    let k = stability_factor_s2_per_m2(p);
    u_m_s * (1.0 - kl) / (p.wheelbase_m() * (1.0 + k * u_m_s * u_m_s))
}

/// Steady `(v, r)` of the plain linear bicycle model at speed u, front steer δf and ratio Kl.
pub fn linear_steady(p: &Params, u_m_s: f64, steer_front_rad: f64, kl: f64) -> (f64, f64) {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let (a, b, m) = (p.a_m, p.b_m, p.mass_kg());
    let dr = kl * steer_front_rad;
    // Lateral: (Cf+Cr)/u·v + (M u + (a Cf − b Cr)/u)·r = Cf δf + Cr δr
    // Yaw:     (b Cr − a Cf)/u·v − (a² Cf + b² Cr)/u·r = −a Cf δf + b Cr δr
    solve2(
        [[(cf + cr) / u_m_s, m * u_m_s + (a * cf - b * cr) / u_m_s], [(b * cr - a * cf) / u_m_s, -(a * a * cf + b * b * cr) / u_m_s]],
        [cf * steer_front_rad + cr * dr, -a * cf * steer_front_rad + b * cr * dr],
    )
}

/// Steady `(v, r)` of the extended linear limit of §8 (c2): the bicycle model plus the
/// tangential forces of hold mode and the yaw moment of the rolling-resistance difference.
pub fn extended_steady(p: &Params, u_m_s: f64, steer_front_rad: f64, kl: f64) -> (f64, f64) {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let (a, b, m, l, g, r) = (p.a_m, p.b_m, p.mass_kg(), p.wheelbase_m(), p.gravity_m_s2, p.wheel_radius_m);
    let (ms, h, d) = (p.mass_sprung_kg, p.h_m, p.track_m);
    let u = u_m_s;
    let e = p.rr_offset_m;
    let f_tf = -e * m * g * b / (l * r);
    let f_tr = p.drag_factor_kg_per_m() * u * u + e * m * g * b / (l * r);
    let k_rr = (e * m * p.hcg_m / (2.0 * r)) * (1.0 + g * ms * ms * h * h / (m * d * (p.k_roll_nm_per_rad - ms * g * h)));
    let df = steer_front_rad;
    let dr = kl * df;
    solve2(
        [[(cf + cr) / u, m * u + (a * cf - b * cr) / u], [(b * cr - a * cf) / u, -((a * a * cf + b * b * cr) / u + k_rr * u)]],
        [(cf + f_tf) * df + (cr + f_tr) * dr, -a * (cf + f_tf) * df + b * (cr + f_tr) * dr],
    )
}

/// The rear/front ratio that zeroes the bicycle model's steady sideslip (§8 d):
/// `Kl0(u) = (−b + a M u²/(L C_r)) / (a + b M u²/(L C_f))`.
pub fn zero_sideslip_kl(p: &Params, u_m_s: f64) -> f64 {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let q = p.mass_kg() * u_m_s * u_m_s / p.wheelbase_m();
    (-p.b_m + p.a_m * q / cr) / (p.a_m + p.b_m * q / cf)
}

/// Derivative of the linear bicycle model's `(v, r)` at constant u: the cheapest vehicle model
/// there is, the floor the benchmarks compare the full model against.
pub fn linear_bicycle_derivative(p: &Params, u_m_s: f64, v_m_s: f64, r_rad_s: f64, steer_front_rad: f64, kl: f64) -> (f64, f64) {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let ff = -cf * ((v_m_s + p.a_m * r_rad_s) / u_m_s - steer_front_rad);
    let fr = -cr * ((v_m_s - p.b_m * r_rad_s) / u_m_s - kl * steer_front_rad);
    ((ff + fr) / p.mass_kg() - r_rad_s * u_m_s, (p.a_m * ff - p.b_m * fr) / p.iz_kgm2)
}

/// The bicycle model's free response at forward speed `u_m_s`: `(v̇, ṙ) = A·(v, r)` with the
/// steer held at zero (MODEL.md §8 c1), `A` in rows (v̇, ṙ). Its eigenvalues are the sway–yaw modes.
pub fn state_matrix(p: &Params, u_m_s: f64) -> [[f64; 2]; 2] {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let (a, b, m, iz, u) = (p.a_m, p.b_m, p.mass_kg(), p.iz_kgm2, u_m_s);
    [
        [-(cf + cr) / (m * u), -(a * cf - b * cr) / (m * u) - u],
        [-(a * cf - b * cr) / (iz * u), -(a * a * cf + b * b * cr) / (iz * u)],
    ]
}

fn solve2(a: [[f64; 2]; 2], b: [f64; 2]) -> (f64, f64) {
    let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    ((b[0] * a[1][1] - a[0][1] * b[1]) / det, (a[0][0] * b[1] - a[1][0] * b[0]) / det)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_matrix_is_the_derivative_with_the_steer_at_zero() {
        let p = Params::default();
        for u in [3.0, 20.0, 45.0] {
            let m = state_matrix(&p, u);
            for (v, r) in [(0.3, 0.0), (0.0, 0.2), (-0.4, 0.1)] {
                let (dv, dr) = linear_bicycle_derivative(&p, u, v, r, 0.0, 0.3);
                let (mv, mr) = (m[0][0] * v + m[0][1] * r, m[1][0] * v + m[1][1] * r);
                assert!((dv - mv).abs() <= 1e-12 * dv.abs().max(1.0), "v̇ at u {u}: {dv} vs {mv}");
                assert!((dr - mr).abs() <= 1e-12 * dr.abs().max(1.0), "ṙ at u {u}: {dr} vs {mr}");
            }
        }
    }
}
