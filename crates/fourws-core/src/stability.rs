//! Whether a fixed RK4 step is stable for a vehicle (MODEL.md §7).
//!
//! Per step, RK4 multiplies each mode of the linearised model by
//! `R(z) = 1 + z + z²/2 + z³/6 + z⁴/24`, `z = λ·dt`, and is stable only while `|R(z)| ≤ 1`:
//! on the negative real axis up to `|z| ≈ 2.79`. The model's fastest modes are the tyres' damping
//! of sway and yaw, `λ ≈ −C/(M·u)`: faster as the speed falls (down to the standstill blend)
//! and as the tyres stiffen. A step past the limit does not just lose accuracy: the run
//! oscillates at the step rate and grows without bound, and the car turns the wrong way or spins
//! from nothing but the step's length.
//!
//! [`Linearised`] is the model's Jacobian over `(u, v, r, φ, p, θ, q)` about straight running
//! at one speed (where the tyres are stiffest: the cubic tyre only softens with slip). Its
//! [`Linearised::rk4_excess_growth`] compares `n` RK4 steps with the exact linear flow over the
//! same time: far above 1 only when the step, not the vehicle, makes disturbances grow (a car
//! that is unstable in fact grows as fast in both).

use crate::dynamics::derivative;
use crate::error::Error;
use crate::inputs::Inputs;
use crate::math::{exp, ln, sqrt};
use crate::state::{State, N_STATES};
use crate::Params;

/// States linearised: u, v, r, φ, p, θ, q (X, Y and ψ feed nothing back but the path).
const M: usize = 7;
/// Index of u in the state vector.
const FIRST: usize = 3;
/// RK4 sub-steps per step for the reference flow: accurate to far below the test's margin.
const EXACT_SUBSTEPS_LOG2: u32 = 10;
/// Most steps the growth is compared over (2²⁴): a run's length beyond it changes nothing.
pub const STEPS_MAX: u64 = 1 << 24;

type Mat = [[f64; M]; M];

/// |λ|·dt that [`rk4_step_bound_s`] allows for its estimate of the fastest |λ|: RK4's limit is
/// about 2.8 (2.785 on the negative real axis, 2√2 on the imaginary one), and the full model's
/// fastest mode is within about 20 % of the estimate, from a light car to tyres 20 times the
/// paper's (the tests below): 1.8 leaves the step at least 1.25 times inside the limit.
const BOUND_MARGIN: f64 = 1.8;

/// A step at which RK4 is stable for the vehicle driving at `speed_m_s`, from an estimate of its
/// fastest modes: the linear single-track model's sway and yaw (blended with the standstill
/// relaxation below the blend speed, as the model is), the roll and pitch springs and dampers,
/// and the speed tracker. A few dozen flops, for a caller that picks a step per point (the page's
/// prediction); [`Linearised`] checks a step exactly. Checked against it in the tests below.
pub fn rk4_step_bound_s(p: &Params, speed_m_s: f64) -> f64 {
    let speed = speed_m_s.abs();
    let u = speed.max(p.u_floor_m_s);
    let w = crate::standstill::dynamic_weight(p, speed);
    // Sway and yaw: the single-track modes (MODEL.md §8 c1).
    let [[a11, a12], [a21, a22]] = crate::bicycle::state_matrix(p, u);
    let (half_trace, det) = (0.5 * (a11 + a22), a11 * a22 - a12 * a21);
    let disc = half_trace * half_trace - det;
    let sway_yaw = if disc >= 0.0 { half_trace.abs() + sqrt(disc) } else { sqrt(det) };
    let tyres = w * sway_yaw + (1.0 - w) / p.kinematic_relax_s;
    // A spring–damper's |λ| is at most ω + c/I.
    let roll = sqrt(p.k_roll_nm_per_rad / p.ix_sprung_kgm2) + p.c_roll_nms_per_rad / p.ix_sprung_kgm2;
    let pitch = sqrt(p.k_pitch_nm_per_rad / p.iy_sprung_kgm2) + p.c_pitch_nms_per_rad / p.iy_sprung_kgm2;
    let fastest = tyres.max(roll).max(pitch).max(1.0 / p.track_tau_s);
    BOUND_MARGIN / fastest
}

/// The model's Jacobian about straight running at one speed, for step-stability checks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linearised {
    jacobian: Mat,
}

impl Linearised {
    /// Linearises about straight running at `speed_m_s` (δf = 0, all angles and rates zero)
    /// with the rear-steer law and longitudinal mode of `inputs` (its steer is not read), by
    /// central differences. Speeds inside the standstill friction band (where static friction
    /// switches) are not linear there: pass speeds above it.
    pub fn straight(p: &Params, inputs: &Inputs, speed_m_s: f64) -> Result<Linearised, Error> {
        let inputs = Inputs { steer_front_rad: 0.0, ..*inputs };
        Linearised::at(p, &inputs, &State::straight(speed_m_s).vector())
    }

    /// Linearises about the state vector `s0` (`(X, Y, ψ, u, v, r, φ, p, θ, q)`, e.g. a steady
    /// turn's) with `inputs` as given, by central differences.
    pub fn at(p: &Params, inputs: &Inputs, s0: &[f64; N_STATES]) -> Result<Linearised, Error> {
        let (s0, inputs) = (*s0, *inputs);
        let mut jacobian = [[0.0; M]; M];
        for col in 0..M {
            let i = FIRST + col;
            let h = 1e-6 * s0[i].abs().max(1.0);
            let (mut plus, mut minus) = (s0, s0);
            plus[i] += h;
            minus[i] -= h;
            let dp = derivative(p, 0.0, &plus, &inputs)?;
            let dm = derivative(p, 0.0, &minus, &inputs)?;
            for (row, jrow) in jacobian.iter_mut().enumerate() {
                jrow[col] = (dp[FIRST + row] - dm[FIRST + row]) / (2.0 * h);
            }
        }
        debug_assert_eq!(N_STATES, FIRST + M);
        Ok(Linearised { jacobian })
    }

    /// How fast the linearised vehicle's disturbances grow, 1/s: the slope of ln‖exp(J·t)‖_F
    /// between t = T and 2T (T = 500 s), which tends to the largest real part of J's eigenvalues
    /// while the difference cancels a transient's constant amplification. Negative: every
    /// disturbance dies out; about 0: an undamped mode (the paper car's roll and pitch) or a
    /// held speed; clearly positive: the state is an unstable equilibrium. Infinite when it
    /// overflows or J is not finite.
    pub fn growth_rate_per_s(&self) -> f64 {
        const T_S: f64 = 500.0;
        // exp(J·T) = exp(J·T/n)ⁿ by squaring, each factor RK4's (Taylor's) 4th-degree
        // polynomial, with n a power of two that keeps ‖J·T/n‖ below 0.05 (error ~1e-9 a factor).
        let size = norm(&self.jacobian) * T_S;
        if !size.is_finite() {
            return f64::INFINITY;
        }
        let log2_n = if size > 0.05 { libm::ceil(libm::log2(size / 0.05)) as u32 } else { 0 };
        let n = 1u64 << log2_n.min(62);
        let factor = rk4_matrix(&self.jacobian, T_S / n as f64);
        let flow_t = power_log(&factor, n);
        let flow_2t = Scaled::normalised(mul(&flow_t.matrix, &flow_t.matrix), 2.0 * flow_t.ln_scale);
        // The Frobenius norm, not the row-sum norm: it holds still over an undamped rotation.
        let rate = (flow_2t.ln_frobenius() - flow_t.ln_frobenius()) / T_S;
        if rate.is_nan() { f64::INFINITY } else { rate }
    }

    /// `‖R(J·dt)ⁿ‖ / max(‖exp(J·n·dt)‖, 1)` with `n = min(steps, STEPS_MAX)`: how much more
    /// `n` RK4 steps of `dt_s` can amplify a disturbance than the linearised vehicle does. Near
    /// 1 (or below) for a stable step; it grows exponentially with `n` past RK4's limit.
    /// Infinite when the step's growth overflows, or the Jacobian is not finite.
    pub fn rk4_excess_growth(&self, dt_s: f64, steps: u64) -> f64 {
        let n = steps.clamp(1, STEPS_MAX);
        let step = rk4_matrix(&self.jacobian, dt_s);
        let sub = rk4_matrix(&self.jacobian, dt_s / (1u64 << EXACT_SUBSTEPS_LOG2) as f64);
        // The flow over one step, E = matrix·e^ln_scale, so Eⁿ = matrixⁿ·e^(n·ln_scale).
        let exact = power_log(&sub, 1u64 << EXACT_SUBSTEPS_LOG2);
        let ln_step = power_log(&step, n).ln_norm();
        let ln_exact = power_log(&exact.matrix, n).ln_norm() + n as f64 * exact.ln_scale;
        let excess = ln_step - ln_exact.max(0.0);
        if excess.is_nan() {
            return f64::INFINITY;
        }
        exp(excess)
    }
}

/// `R(A) = I + A + A²/2 + A³/6 + A⁴/24` with `A = J·dt` (Horner).
fn rk4_matrix(j: &Mat, dt_s: f64) -> Mat {
    let mut a = *j;
    for row in a.iter_mut() {
        for x in row.iter_mut() {
            *x *= dt_s;
        }
    }
    // I + A(I + A/2(I + A/3(I + A/4)))
    let mut r = identity();
    for k in [4.0, 3.0, 2.0, 1.0] {
        let mut ar = mul(&a, &r);
        for (row, ar_row) in ar.iter_mut().enumerate() {
            for x in ar_row.iter_mut() {
                *x /= k;
            }
            ar_row[row] += 1.0;
        }
        r = ar;
    }
    r
}

/// A matrix power kept as `matrix · e^ln_scale`, the matrix normalised to unit norm, so that
/// millions of steps neither overflow nor underflow.
struct Scaled {
    matrix: Mat,
    ln_scale: f64,
}

impl Scaled {
    fn normalised(matrix: Mat, ln_scale: f64) -> Scaled {
        let n = norm(&matrix);
        if n == 0.0 || !n.is_finite() {
            return Scaled { matrix, ln_scale: if n == 0.0 { f64::NEG_INFINITY } else { f64::INFINITY } };
        }
        let mut m = matrix;
        for row in m.iter_mut() {
            for x in row.iter_mut() {
                *x /= n;
            }
        }
        Scaled { matrix: m, ln_scale: ln_scale + ln(n) }
    }

    /// ln of the (max-row-sum) norm of the value.
    fn ln_norm(&self) -> f64 {
        self.ln_scale + ln(norm(&self.matrix))
    }

    /// ln of the Frobenius norm of the value.
    fn ln_frobenius(&self) -> f64 {
        self.ln_scale + 0.5 * ln(self.matrix.iter().flatten().map(|x| x * x).sum::<f64>())
    }
}

/// `mⁿ` by squaring.
fn power_log(m: &Mat, n: u64) -> Scaled {
    let mut result = Scaled { matrix: identity(), ln_scale: 0.0 };
    let mut base = Scaled::normalised(*m, 0.0);
    let mut n = n;
    while n > 0 {
        if n & 1 == 1 {
            result = Scaled::normalised(mul(&result.matrix, &base.matrix), result.ln_scale + base.ln_scale);
        }
        n >>= 1;
        if n > 0 {
            base = Scaled::normalised(mul(&base.matrix, &base.matrix), 2.0 * base.ln_scale);
        }
    }
    result
}

fn identity() -> Mat {
    let mut m = [[0.0; M]; M];
    for (i, row) in m.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    m
}

fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut c = [[0.0; M]; M];
    for i in 0..M {
        for k in 0..M {
            let aik = a[i][k];
            for j in 0..M {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

/// Max-row-sum norm.
fn norm(m: &Mat) -> f64 {
    let mut best: f64 = 0.0;
    for row in m {
        let s: f64 = row.iter().map(|x| x.abs()).sum();
        if s > best || s.is_nan() {
            best = s; // a NaN propagates: the caller reads it as unbounded
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(entries: &[(usize, usize, f64)]) -> Linearised {
        let mut jacobian = [[0.0; M]; M];
        for &(r, c, x) in entries {
            jacobian[r][c] = x;
        }
        Linearised { jacobian }
    }

    /// Cars from light to stiff-tyred and stiff-sprung, as a user's parameters may make them.
    fn cars() -> [(&'static str, Params); 7] {
        let stiff = |k: f64| {
            let mut p = Params::default();
            p.c1_front_n_per_rad *= k;
            p.c1_rear_n_per_rad *= k;
            p
        };
        let mut light = Params::default();
        (light.mass_sprung_kg, light.mass_unsprung_kg, light.iz_kgm2) = (300.0, 100.0, 400.0);
        let mut springy = Params::default();
        (springy.k_roll_nm_per_rad, springy.k_pitch_nm_per_rad) = (2e6, 2e6);
        [
            ("paper", Params::default()),
            ("damped", crate::Preset::Damped.params()),
            ("tyres ×2", stiff(2.0)),
            ("tyres ×5", stiff(5.0)),
            ("tyres ×20", stiff(20.0)),
            ("light", light),
            ("stiff springs", springy),
        ]
    }

    const SPEEDS: [f64; 13] = [0.3, 0.8, 1.2, 1.5, 1.8, 2.0, 2.5, 3.0, 6.0, 10.0, 20.0, 40.0, 60.0];

    #[test]
    fn the_growth_rate_is_the_largest_real_part_of_the_eigenvalues() {
        // Decoupled: −1, +0.3, and an oscillation −0.05 ± 2i: the unstable mode wins.
        let j = with(&[(0, 0, -1.0), (1, 1, 0.3), (2, 2, -0.05), (2, 3, 2.0), (3, 2, -2.0), (3, 3, -0.05), (4, 4, -3.0), (5, 5, -3.0), (6, 6, -3.0)]);
        assert!((j.growth_rate_per_s() - 0.3).abs() < 1e-6, "{}", j.growth_rate_per_s());
        // All damped: the slowest decay, −0.05, through a strong transient coupling (×1000).
        let j = with(&[(0, 0, -1.0), (0, 1, 1000.0), (1, 1, -0.2), (2, 2, -0.05), (2, 3, 2.0), (3, 2, -2.0), (3, 3, -0.05), (4, 4, -3.0), (5, 5, -3.0), (6, 6, -3.0)]);
        assert!((j.growth_rate_per_s() + 0.05).abs() < 1e-6, "{}", j.growth_rate_per_s());
        // An undamped oscillation: 0.
        let j = with(&[(0, 0, -1.0), (1, 2, 5.0), (2, 1, -5.0)]);
        assert!(j.growth_rate_per_s().abs() < 1e-6, "{}", j.growth_rate_per_s());
        assert_eq!(with(&[(0, 0, f64::NAN)]).growth_rate_per_s(), f64::INFINITY);
    }

    #[test]
    fn the_step_bound_is_stable_for_every_car_at_every_speed() {
        for (name, p) in cars() {
            for u in SPEEDS {
                let l = Linearised::straight(&p, &Inputs::default(), u).unwrap();
                let h = rk4_step_bound_s(&p, u);
                // A stable step stays within a small factor of the flow; past the limit it is
                // astronomically past it (rk4_limit_… below). 1.25 × the bound: still stable.
                for k in [1.0, 1.25] {
                    let g = l.rk4_excess_growth(k * h, 10_000);
                    assert!(g < 5.0, "{name} at {u} m/s: {k} × the bound {h} s grows ×{g:e}");
                }
            }
        }
    }

    #[test]
    fn the_step_bound_is_not_far_inside_the_limit() {
        // Twice the bound is unstable where the tyres or the body set it: the estimate is not
        // so cautious that the page's prediction takes many more steps than it needs.
        let p = Params::default();
        for u in [2.0, 3.0, 6.0, 10.0, 20.0, 60.0] {
            let l = Linearised::straight(&p, &Inputs::default(), u).unwrap();
            let h = rk4_step_bound_s(&p, u);
            assert!(l.rk4_excess_growth(2.0 * h, 10_000) > 1e6, "paper car at {u} m/s: 2 × {h} s is still stable");
        }
    }

    #[test]
    fn rk4_limit_on_the_negative_real_axis_is_2_785() {
        // |R(z)| = 1 at z ≈ −2.7853 on the real axis.
        let l = with(&[(0, 0, -100.0), (1, 1, -1.0)]);
        assert!(l.rk4_excess_growth(2.78 / 100.0, STEPS_MAX) <= 1.0);
        assert!(l.rk4_excess_growth(2.79 / 100.0, STEPS_MAX) > 1e30);
    }

    #[test]
    fn rk4_limit_on_the_imaginary_axis_is_2_828() {
        // An undamped oscillation (the paper's roll and pitch): stable up to ω·dt = 2√2. The
        // exact flow only rotates, so what grows is the step's doing.
        let l = with(&[(0, 1, 50.0), (1, 0, -50.0)]);
        assert!(l.rk4_excess_growth(2.82 / 50.0, STEPS_MAX) <= 1.0 + 1e-9);
        assert!(l.rk4_excess_growth(2.84 / 50.0, STEPS_MAX) > 1e30);
    }

    #[test]
    fn a_mode_unstable_in_fact_is_not_the_steps_doing() {
        // An oversteering car past its critical speed diverges; RK4 follows it at a fine step.
        let l = with(&[(0, 0, 0.5), (1, 1, -20.0)]);
        let g = l.rk4_excess_growth(0.01, 1000);
        assert!((0.99..1.01).contains(&g), "{g}");
    }

    #[test]
    fn the_paper_car_is_stiffest_near_the_standstill_blend() {
        let p = Params::default();
        let at = |u: f64, dt: f64| Linearised::straight(&p, &Inputs::default(), u).unwrap().rk4_excess_growth(dt, 10_000);
        // A stable step stays within a small factor of the flow (their modes' shapes differ a
        // little); an unstable one is astronomically past it.
        // 1 ms, the page's step, is stable everywhere; 50 ms is unstable at 2 m/s only.
        for u in [0.5, 1.5, 2.0, 3.0, 20.0, 60.0] {
            assert!(at(u, 1e-3) < 1.1, "u = {u}");
        }
        assert!(at(2.0, 0.05) > 1e30 && at(2.0, 0.03) < 1.1, "{} {}", at(2.0, 0.05), at(2.0, 0.03));
        assert!(at(3.0, 0.05) < 1.1 && at(20.0, 0.05) < 1.1);
    }
}
