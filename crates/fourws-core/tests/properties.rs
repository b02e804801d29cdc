//! MODEL.md §8 (a)–(g): the properties any correct implementation of the Han–Dai model must
//! show, each with the tolerance MODEL.md states. The references (the linear bicycle gain, the
//! extended 2×2 linear limit, the zero-sideslip ratio, the coast-down and braking closed forms
//! and the surge–pitch identity) are written here from MODEL.md, independently of the crate's
//! own `bicycle` module, which is checked against them as well.
//!
//! Runs: RK4 at 1 ms (`RunConfig::default()`), paper preset, `hold` unless stated.

mod common;

use common::{at_time, ch, column, max_abs, run_scenario, scenario, window};
use fourws_core::{bicycle, Longitudinal, Params, RearSteer, Sample, ScenarioKind};

const DEG: f64 = std::f64::consts::PI / 180.0;
const SPEEDS: [f64; 3] = [10.0, 20.0, 30.0];
const KLS: [f64; 3] = [-0.3, 0.0, 0.3];

/// The few derived quantities MODEL.md §8 uses, from the parameter values (inputs, not model code).
struct Car {
    m: f64,
    ms: f64,
    a: f64,
    b: f64,
    l: f64,
    cf: f64,
    cr: f64,
    g: f64,
    e: f64,
    rw: f64,
    d: f64,
    h: f64,
    hcg: f64,
    k_roll: f64,
    drag: f64,
    i_f: f64,
    i_t: f64,
}

fn car(p: &Params) -> Car {
    Car {
        m: p.mass_unsprung_kg + p.mass_sprung_kg,
        ms: p.mass_sprung_kg,
        a: p.a_m,
        b: p.b_m,
        l: p.a_m + p.b_m,
        cf: 2.0 * p.c1_front_n_per_rad,
        cr: 2.0 * p.c1_rear_n_per_rad,
        g: p.gravity_m_s2,
        e: p.rr_offset_m,
        rw: p.wheel_radius_m,
        d: p.track_m,
        h: p.h_m,
        hcg: p.hcg_m,
        k_roll: p.k_roll_nm_per_rad,
        drag: 0.5 * p.air_density_kg_m3 * p.cx * p.area_x_m2,
        i_f: p.i_wheel_front_kgm2,
        i_t: p.i_driveline_kgm2,
    }
}

impl Car {
    /// §8: `K = M(b C_r − a C_f)/(L² C_f C_r)`.
    fn stability_factor(&self) -> f64 {
        self.m * (self.b * self.cr - self.a * self.cf) / (self.l * self.l * self.cf * self.cr)
    }
    /// §8 (c1): `r/δf = u(1 − Kl)/(L(1 + K u²))`.
    fn yaw_gain(&self, u: f64, kl: f64) -> f64 {
        u * (1.0 - kl) / (self.l * (1.0 + self.stability_factor() * u * u))
    }
    /// §8 (c2): the 2×2 extended linear limit, solved by Cramer's rule; returns (v, r).
    fn extended(&self, u: f64, df: f64, kl: f64) -> (f64, f64) {
        let (cf, cr, a, b, m) = (self.cf, self.cr, self.a, self.b, self.m);
        let dr = kl * df;
        let f_tf = -self.e * m * self.g * b / (self.l * self.rw);
        let f_tr = self.drag * u * u + self.e * m * self.g * b / (self.l * self.rw);
        let k_rr = (self.e * m * self.hcg / (2.0 * self.rw))
            * (1.0 + self.g * self.ms * self.ms * self.h * self.h / (m * self.d * (self.k_roll - self.ms * self.g * self.h)));
        let a11 = (cf + cr) / u;
        let a12 = m * u + (a * cf - b * cr) / u;
        let a21 = (b * cr - a * cf) / u;
        let a22 = -((a * a * cf + b * b * cr) / u + k_rr * u);
        let r1 = (cf + f_tf) * df + (cr + f_tr) * dr;
        let r2 = -a * (cf + f_tf) * df + b * (cr + f_tr) * dr;
        let det = a11 * a22 - a12 * a21;
        ((r1 * a22 - a12 * r2) / det, (a11 * r2 - a21 * r1) / det)
    }
    /// §8 (d): `Kl0(u) = (−b + a M u²/(L C_r)) / (a + b M u²/(L C_f))`.
    fn kl0(&self, u: f64) -> f64 {
        let q = self.m * u * u / self.l;
        (-self.b + self.a * q / self.cr) / (self.a + self.b * q / self.cf)
    }
}

fn hold() -> Longitudinal {
    Longitudinal::Hold
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------------------------------------
// (a) Straight line
// ---------------------------------------------------------------------------------------------

#[test]
fn a_straight_line_stays_straight_in_every_mode() {
    let p = Params::paper();
    let lateral = ["y", "psi", "v", "r", "phi", "p_rad_s", "ay"].map(ch);
    let modes = [
        Longitudinal::Hold,
        Longitudinal::Throttle { throttle: 0.0 },
        Longitudinal::Throttle { throttle: 1.0 },
        Longitudinal::Brake { torque_nm: 1000.0 },
        Longitudinal::Track { target_m_s: 30.0 },
    ];
    for lon in modes {
        // 4 s: the braked car is still above the standstill band (u ≈ 4.3 m/s).
        let run = run_scenario(&p, &scenario(ScenarioKind::None, 2.0), 0.3, lon, 20.0, 4.0);
        for &c in &lateral {
            let m = max_abs(&run, c);
            assert!(m < 1e-12, "{lon:?}: max |{}| = {m:e} in a straight line (want < 1e-12)", fourws_core::CHANNELS[c].name);
        }
    }
}

#[test]
fn a_hold_mode_torque_balances_drag_and_rolling_resistance() {
    let p = Params::paper();
    let c = car(&p);
    let t_col = ch("drive_torque_nm");
    for u in [10.0, 20.0, 30.0] {
        let run = run_scenario(&p, &scenario(ScenarioKind::None, 0.0), 0.0, hold(), u, 1.0);
        let expected = (c.rw * c.drag * u * u + c.e * c.m * c.g) / 2.0;
        for s in &run {
            assert!(rel(s[t_col], expected) < 1e-12, "u = {u}: T = {} N·m, expected {expected}", s[t_col]);
            assert_eq!(s[ch("u")], u, "hold mode must keep u exactly");
        }
        if u == 20.0 {
            // MODEL.md §8 (a) quotes 150.38 N·m at 20 m/s.
            assert!((expected - 150.38).abs() < 0.005, "formula gives {expected}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (b) Mirror symmetry
// ---------------------------------------------------------------------------------------------

#[test]
fn b_mirror_symmetry_of_left_and_right_turns() {
    let p = Params::paper();
    let odd = ["y", "psi", "v", "r", "phi", "p_rad_s", "ay"].map(ch);
    let even = ["x", "u", "theta", "q_rad_s"].map(ch);
    let cases = [
        (ScenarioKind::Saw, 0.3, hold(), 20.0),
        (ScenarioKind::Ramp, -0.3, hold(), 30.0),
        (ScenarioKind::HalfSaw, 0.0, hold(), 10.0),
        (ScenarioKind::Saw, 0.3, Longitudinal::Throttle { throttle: 0.5 }, 20.0),
        (ScenarioKind::Ramp, -0.3, Longitudinal::Brake { torque_nm: 500.0 }, 25.0),
    ];
    for (kind, kl, lon, u0) in cases {
        let right = run_scenario(&p, &scenario(kind, 2.0), kl, lon, u0, 5.0);
        let left = run_scenario(&p, &scenario(kind, -2.0), kl, lon, u0, 5.0);
        assert_eq!(right.len(), left.len());
        let mut worst = 0.0f64;
        for (cols, sign) in [(&odd[..], -1.0), (&even[..], 1.0)] {
            for &c in cols {
                let scale = max_abs(&right, c);
                assert!(scale > 0.0 || c == ch("u"), "{kind:?}: channel {} never moves", fourws_core::CHANNELS[c].name);
                let diff = right.iter().zip(&left).fold(0.0f64, |m, (a, b)| m.max((a[c] - sign * b[c]).abs()));
                let r = if scale > 0.0 { diff / scale } else { diff };
                worst = worst.max(r);
                assert!(
                    r < 1e-9,
                    "{kind:?} Kl {kl} {lon:?}: {} breaks mirror symmetry by {r:e} (relative)",
                    fourws_core::CHANNELS[c].name
                );
            }
        }
        eprintln!("(b) {kind:?} Kl {kl:+} {lon:?} at {u0} m/s: worst relative asymmetry {worst:.1e}");
    }
}

// ---------------------------------------------------------------------------------------------
// (c1), (c2) Linear limits
// ---------------------------------------------------------------------------------------------

#[test]
fn c0_closed_forms_in_bicycle_rs_match_model_md() {
    let p = Params::paper();
    let c = car(&p);
    // §8: K = 2.3885e-3 s²/m².
    assert!((c.stability_factor() - 2.3885e-3).abs() < 5e-8, "K = {}", c.stability_factor());
    assert!(rel(bicycle::stability_factor_s2_per_m2(&p), c.stability_factor()) < 1e-14);
    for u in SPEEDS {
        for kl in KLS {
            assert!(rel(bicycle::yaw_rate_gain_per_s(&p, u, kl), c.yaw_gain(u, kl)) < 1e-14, "gain u {u} Kl {kl}");
            let df = 0.5 * DEG;
            let (v, r) = c.extended(u, df, kl);
            let (v2, r2) = bicycle::extended_steady(&p, u, df, kl);
            assert!(rel(r2, r) < 1e-12 && (v2 - v).abs() < 1e-12 * r.abs().max(1e-3), "extended u {u} Kl {kl}");
            // The plain linear bicycle steady state has exactly the closed-form gain.
            let (_, r_lin) = bicycle::linear_steady(&p, u, df, kl);
            assert!(rel(r_lin, c.yaw_gain(u, kl) * df) < 1e-12, "linear_steady u {u} Kl {kl}");
        }
        assert!(rel(bicycle::zero_sideslip_kl(&p, u), c.kl0(u)) < 1e-14);
    }
}

/// Ramp to 0.5°, hold, r at t = 4 s for every (U, Kl).
fn small_angle_runs() -> Vec<(f64, f64, Vec<Sample>)> {
    let p = Params::paper();
    let mut out = Vec::new();
    for u in SPEEDS {
        for kl in KLS {
            out.push((u, kl, run_scenario(&p, &scenario(ScenarioKind::Ramp, 0.5), kl, hold(), u, 4.0)));
        }
    }
    out
}

#[test]
fn c1_linear_bicycle_limit_and_c2_extended_linear_limit() {
    let p = Params::paper();
    let c = car(&p);
    let df = 0.5 * DEG;
    let (r_col, v_col) = (ch("r"), ch("v"));
    for (u, kl, run) in small_angle_runs() {
        let s = at_time(&run, 4.0);
        assert!((s[0] - 4.0).abs() < 1e-9);
        let (r, v) = (s[r_col], s[v_col]);
        // (c1): below the bicycle gain, within 5 %.
        let r_bic = c.yaw_gain(u, kl) * df;
        let below = (r_bic - r) / r_bic;
        // (c2): the extended limit.
        let (v_ext, r_ext) = c.extended(u, df, kl);
        let r_err = rel(r, r_ext);
        let v_err = (v - v_ext).abs();
        eprintln!(
            "(c1) U {u:2} Kl {kl:+.1}: r = {r:.6e}, bicycle {r_bic:.6e}, {:.2} % below | (c2) r off by {:.4} %, v off by {:.2e} m/s ({:.3} %)",
            100.0 * below,
            100.0 * r_err,
            v_err,
            100.0 * v_err / v_ext.abs()
        );
        assert!(r > 0.0 && r < r_bic, "U {u} Kl {kl}: r = {r} must lie below the bicycle value {r_bic}");
        assert!(below < 0.05, "U {u} Kl {kl}: r is {:.2} % below the bicycle value (limit 5 %)", 100.0 * below);
        assert!(r_err < 1e-3, "U {u} Kl {kl}: r = {r} vs extended {r_ext}: {:.4} % (limit 0.1 %)", 100.0 * r_err);
        assert!(
            v_err < 1e-4 || v_err < 5e-3 * v_ext.abs(),
            "U {u} Kl {kl}: v = {v} vs extended {v_ext} (limit 0.5 % or 1e-4 m/s)"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// (d) Zero sideslip
// ---------------------------------------------------------------------------------------------

#[test]
fn d_zero_sideslip_ratio_cancels_most_of_the_steady_sideslip() {
    let p = Params::paper();
    let c = car(&p);
    let v_col = ch("v");
    let kl_col = ch("kl");
    let quoted = [-0.433, 0.192, 0.371];
    for (u, q) in SPEEDS.into_iter().zip(quoted) {
        let kl0 = c.kl0(u);
        assert!((kl0 - q).abs() < 5e-4, "Kl0({u}) = {kl0}, MODEL.md quotes {q}");
        let ramp = scenario(ScenarioKind::Ramp, 2.0);
        let v_2ws = at_time(&run_scenario(&p, &ramp, 0.0, hold(), u, 10.0), 10.0)[v_col];
        let v_kl0 = at_time(&run_scenario(&p, &ramp, kl0, hold(), u, 10.0), 10.0)[v_col];
        // The speed schedule gives the same Kl at the held speed.
        let base = fourws_core::Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::ZeroSideslip, longitudinal: hold() };
        let sched = common::run_drive(
            &p,
            &fourws_core::State::straight(u),
            &ramp.drive(base),
            &fourws_core::RunConfig::default(),
        );
        let v_sched = at_time(&sched, 10.0)[v_col];
        assert!(sched.iter().all(|s| (s[kl_col] - kl0).abs() < 1e-12), "schedule Kl differs from Kl0({u})");
        eprintln!(
            "(d) U {u}: Kl0 = {kl0:+.4}, v_ss(2WS) = {v_2ws:+.4e}, v_ss(Kl0) = {v_kl0:+.4e} ({:.2} %), schedule {v_sched:+.4e}",
            100.0 * (v_kl0 / v_2ws).abs()
        );
        assert!(v_2ws.abs() > 1e-3, "2WS sideslip too small to compare");
        assert!((v_kl0 / v_2ws).abs() < 0.1, "U {u}: |v_ss(Kl0)| = {v_kl0} is not < 10 % of |v_ss(2WS)| = {v_2ws}");
        assert!((v_sched / v_2ws).abs() < 0.1, "U {u}: schedule: |v_ss| = {v_sched}");
    }
}

// ---------------------------------------------------------------------------------------------
// (e) The paper's qualitative claims
// ---------------------------------------------------------------------------------------------

/// Radius of the least-squares circle (Kåsa fit) through the points.
fn fit_circle_radius(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mx, my) = pts.iter().fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / n, b + y / n));
    // x² + y² + D x + E y + F = 0 in centred coordinates: normal equations.
    let mut a = [[0.0f64; 3]; 3];
    let mut rhs = [0.0f64; 3];
    for &(x, y) in pts {
        let (x, y) = (x - mx, y - my);
        let row = [x, y, 1.0];
        let t = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += row[i] * row[j];
            }
            rhs[i] += row[i] * t;
        }
    }
    let det3 = |m: &[[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let det = det3(&a);
    let mut sol = [0.0; 3];
    for k in 0..3 {
        let mut m = a;
        for i in 0..3 {
            m[i][k] = rhs[i];
        }
        sol[k] = det3(&m) / det;
    }
    let (dd, ee, ff) = (sol[0], sol[1], sol[2]);
    (0.25 * (dd * dd + ee * ee) - ff).sqrt()
}

#[test]
fn e_steady_turn_ordering_radius_and_circle_fit() {
    let p = Params::paper();
    let (u_c, v_c, r_c, x_c, y_c) = (ch("u"), ch("v"), ch("r"), ch("x"), ch("y"));
    let theta_c = ch("theta");
    let mut radius = [[0.0; 3]; 3];
    let mut yaw = [[0.0; 3]; 3];
    for (i, u0) in SPEEDS.into_iter().enumerate() {
        for (j, kl) in KLS.into_iter().enumerate() {
            let run = run_scenario(&p, &scenario(ScenarioKind::Ramp, 2.0), kl, hold(), u0, 10.0);
            let s = at_time(&run, 10.0);
            let rstar = s[u_c].hypot(s[v_c]) / s[r_c];
            radius[i][j] = rstar;
            yaw[i][j] = s[r_c];
            let pts: Vec<(f64, f64)> = window(&run, 7.0, 10.0).map(|s| (s[x_c], s[y_c])).collect();
            let fit = fit_circle_radius(&pts);
            eprintln!("(e) U {u0} Kl {kl:+.1}: r = {:.5} rad/s, R* = {rstar:.3} m, circle fit {fit:.3} m ({:.4} %)", s[r_c], 100.0 * rel(fit, rstar));
            assert!(rel(fit, rstar) < 1e-3, "U {u0} Kl {kl}: R* = {rstar} but the path's circle has radius {fit}");
            let th = max_abs(&run, theta_c);
            assert!(th < 2e-3, "U {u0} Kl {kl}: |θ| reaches {th}");
        }
        assert!(radius[i][0] < radius[i][1] && radius[i][1] < radius[i][2], "U {u0}: R* not ordered: {:?}", radius[i]);
        assert!(yaw[i][0] > yaw[i][1] && yaw[i][1] > yaw[i][2] && yaw[i][2] > 0.0, "U {u0}: r not ordered: {:?}", yaw[i]);
    }
    for j in 0..3 {
        assert!(radius[0][j] < radius[1][j] && radius[1][j] < radius[2][j], "Kl {}: R* does not grow with speed", KLS[j]);
    }
}

#[test]
fn e_transient_peaks_ordering_and_decay_after_saw_and_halfsaw() {
    let p = Params::paper();
    let (r_c, theta_c) = (ch("r"), ch("theta"));
    for kind in [ScenarioKind::Saw, ScenarioKind::HalfSaw] {
        for u0 in SPEEDS {
            let mut peaks = [0.0; 3];
            for (j, kl) in KLS.into_iter().enumerate() {
                let run = run_scenario(&p, &scenario(kind, 2.0), kl, hold(), u0, 10.0);
                let peak = max_abs(&run, r_c);
                let late: Vec<Sample> = window(&run, 7.0, 10.0).copied().collect();
                let tail = max_abs(&late, r_c);
                eprintln!("(e) {kind:?} U {u0} Kl {kl:+.1}: peak |r| {peak:.5}, max |r| after 7 s = {:.3} % of it", 100.0 * tail / peak);
                assert!(tail < 0.02 * peak, "{kind:?} U {u0} Kl {kl}: |r| after 7 s is {tail}, peak {peak}");
                let th = max_abs(&run, theta_c);
                assert!(th < 2e-3, "{kind:?} U {u0} Kl {kl}: |θ| reaches {th}");
                peaks[j] = peak;
            }
            assert!(peaks[2] < peaks[1] && peaks[1] < peaks[0], "{kind:?} U {u0}: peak |r| not ordered −0.3 > 0 > +0.3: {peaks:?}");
        }
    }
}

fn peak_to_peak<'a>(it: impl Iterator<Item = &'a Sample>, c: usize) -> f64 {
    let (lo, hi) = it.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| (lo.min(s[c]), hi.max(s[c])));
    hi - lo
}

#[test]
fn e_roll_settles_outward_under_ramp() {
    let p = Params::paper();
    let c = car(&p);
    let (phi_c, r_c, u_c) = (ch("phi"), ch("r"), ch("u"));
    for u0 in SPEEDS {
        let limit = if u0 == 10.0 { 0.21 } else { 0.15 };
        for kl in KLS {
            let run = run_scenario(&p, &scenario(ScenarioKind::Ramp, 2.0), kl, hold(), u0, 10.0);
            let end = at_time(&run, 10.0);
            // Steady roll of (41) with p = q = 0 and Aj = r u (MODEL.md §8 c2 note).
            let phi_ss = -c.ms * c.h * end[r_c] * end[u_c] / (c.k_roll - c.ms * c.g * c.h);
            let early = peak_to_peak(window(&run, 1.5, 2.5), phi_c);
            let late = peak_to_peak(window(&run, 7.0, 8.0), phi_c);
            let late_phi: Vec<f64> = window(&run, 7.0, 8.0).map(|s| s[phi_c]).collect();
            let mean_late = late_phi.iter().sum::<f64>() / late_phi.len() as f64;
            eprintln!(
                "(e) roll U {u0} Kl {kl:+.1}: φ_ss = {phi_ss:.4e}, mean 7–8 s {mean_late:.4e}, p-p 1.5–2.5 s {early:.3e}, p-p 7–8 s {late:.3e}, amplitude {:.1} % of |φ_ss|",
                100.0 * 0.5 * late / phi_ss.abs()
            );
            assert!(phi_ss < 0.0, "U {u0} Kl {kl}: the body must roll outward");
            assert!(rel(mean_late, phi_ss) < 0.1, "U {u0} Kl {kl}: roll does not oscillate about φ_ss");
            assert!(late < early, "U {u0} Kl {kl}: roll oscillation does not decay ({early} → {late})");
            assert!(0.5 * late < limit * phi_ss.abs(), "U {u0} Kl {kl}: roll amplitude {} over 7–8 s vs |φ_ss| {}", 0.5 * late, phi_ss.abs());
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (f), (g) Straight-line speed: coast-down, braking, full throttle
// ---------------------------------------------------------------------------------------------

/// `u(t) = √(B/D)·tan(arctan(u0√(D/B)) − t√(DB)/M_eff)`, the solution of `M_eff u̇ = −(D u² + B)`.
fn decel_closed_form(u0: f64, d: f64, b: f64, m_eff: f64, t: f64) -> f64 {
    (b / d).sqrt() * ((u0 * (d / b).sqrt()).atan() - t * (d * b).sqrt() / m_eff).tan()
}

/// Largest deviation from `d/dt[u − (Ms h/M_eff) cosθ q] = −(D u² + B)/M_eff`, integrated
/// with the trapezoid rule over the samples while u > u_min.
fn identity_error(run: &[Sample], c: &Car, b: f64, m_eff: f64, u_min: f64) -> f64 {
    let (u_c, th_c, q_c) = (ch("u"), ch("theta"), ch("q_rad_s"));
    let j = |s: &Sample| s[u_c] - (c.ms * c.h / m_eff) * s[th_c].cos() * s[q_c];
    let f = |s: &Sample| -(c.drag * s[u_c] * s[u_c] + b) / m_eff;
    let j0 = j(&run[0]);
    let mut integral = 0.0;
    let mut worst = 0.0f64;
    for w in run.windows(2) {
        if w[1][u_c] <= u_min {
            break;
        }
        integral += 0.5 * (w[1][0] - w[0][0]) * (f(&w[0]) + f(&w[1]));
        worst = worst.max((j(&w[1]) - j0 - integral).abs());
    }
    worst
}

#[test]
fn f_coast_down_follows_the_closed_form_and_the_surge_pitch_identity() {
    let p = Params::paper();
    let c = car(&p);
    let run = run_scenario(&p, &scenario(ScenarioKind::None, 0.0), 0.0, Longitudinal::Throttle { throttle: 0.0 }, 20.0, 10.0);
    let b = c.e * c.m * c.g / c.rw;
    let m_eff = c.m + 4.0 * c.i_f / (c.rw * c.rw);
    assert!((m_eff - 1923.3).abs() < 0.05, "M_eff = {m_eff}");
    let u_c = ch("u");
    let worst = run.iter().fold(0.0f64, |m, s| m.max((s[u_c] - decel_closed_form(20.0, c.drag, b, m_eff, s[0])).abs()));
    let u10 = at_time(&run, 10.0)[u_c];
    let id = identity_error(&run, &c, b, m_eff, 2.0);
    eprintln!("(f) coast-down: u(10 s) = {u10:.5} m/s, max |u − closed form| = {:.3} mm/s, identity error {id:.2e} m/s", 1e3 * worst);
    assert!((u10 - 14.99).abs() < 0.01, "u(10 s) = {u10}");
    assert!(worst < 5e-3, "coast-down deviates from the closed form by {worst} m/s");
    assert!(id < 1e-5, "surge–pitch identity off by {id} m/s");
}

#[test]
fn g_braking_follows_the_closed_form_and_ignores_the_brake_split() {
    let c = car(&Params::paper());
    let tbrk = 1000.0;
    let b = (2.0 * tbrk + c.e * c.m * c.g) / c.rw;
    let m_eff = c.m + 4.0 * c.i_f / (c.rw * c.rw);
    let (u_c, ft_fr, ft_rr) = (ch("u"), ch("ft_fr_n"), ch("ft_rr_n"));
    let mut runs = Vec::new();
    for kbf in [0.55, 0.0, 1.0] {
        let p = Params { brake_front_share: kbf, ..Params::paper() };
        // 4.5 s: u ≈ 2.3 m/s at the end, above the standstill band.
        let run = run_scenario(&p, &scenario(ScenarioKind::None, 0.0), 0.0, Longitudinal::Brake { torque_nm: tbrk }, 20.0, 4.5);
        assert!(run.last().unwrap()[u_c] > 2.0, "braking test left the paper-model speed range");
        for w in run.windows(2) {
            assert!(w[1][u_c] < w[0][u_c], "Kbf {kbf}: u does not decrease at t = {}", w[1][0]);
        }
        let worst = run.iter().fold(0.0f64, |m, s| m.max((s[u_c] - decel_closed_form(20.0, c.drag, b, m_eff, s[0])).abs()));
        let id = identity_error(&run, &c, b, m_eff, 2.0);
        eprintln!("(g) braking Kbf {kbf}: max |u − closed form| = {:.3} mm/s, identity error {id:.2e} m/s", 1e3 * worst);
        assert!(worst < 0.02, "Kbf {kbf}: braking deviates from the ODE by {worst} m/s");
        assert!(id < 1e-5, "Kbf {kbf}: surge–pitch identity off by {id} m/s");
        runs.push(run);
    }
    // The split moves brake force between the axles (so it is in force) but not the speed.
    let mid = &runs[0][1000];
    let (front_only, rear_only) = (&runs[2][1000], &runs[1][1000]);
    assert!((front_only[ft_fr] - mid[ft_fr]).abs() > 100.0 && (rear_only[ft_rr] - mid[ft_rr]).abs() > 100.0);
    for other in &runs[1..] {
        let d = runs[0].iter().zip(other).fold(0.0f64, |m, (a, b)| m.max((a[u_c] - b[u_c]).abs()));
        assert!(d < 1e-9, "straight-line braking depends on Kbf: Δu = {d} m/s");
    }
}

#[test]
fn g_full_throttle_satisfies_the_surge_pitch_identity() {
    let p = Params::paper();
    let c = car(&p);
    let t_drive = 0.5 * p.gear_ratio * p.final_drive_ratio * p.driveline_efficiency * p.engine_torque_nm;
    // MODEL.md §4.15: T = 960 N·m per wheel at Me = 170 N·m.
    assert!((t_drive - 960.0).abs() < 0.5, "T = {t_drive}");
    let b = c.e * c.m * c.g / c.rw - 2.0 * t_drive / c.rw;
    let m_eff = c.m + (4.0 * c.i_f + 2.0 * c.i_t) / (c.rw * c.rw);
    let run = run_scenario(&p, &scenario(ScenarioKind::None, 0.0), 0.0, Longitudinal::Throttle { throttle: 1.0 }, 20.0, 5.0);
    let t_col = ch("drive_torque_nm");
    assert!(run.iter().all(|s| (s[t_col] - t_drive).abs() < 1e-9));
    let id = identity_error(&run, &c, b, m_eff, 2.0);
    // The planar ODE itself, integrated finely by RK4 (pitch swing only: a few mm/s).
    let (mut u, mut worst) = (20.0f64, 0.0f64);
    let f = |u: f64| -(c.drag * u * u + b) / m_eff;
    let u_c = ch("u");
    for w in run.windows(2) {
        let h = w[1][0] - w[0][0];
        let (k1, k2) = (f(u), f(u + 0.5 * h * f(u)));
        let k3 = f(u + 0.5 * h * k2);
        let k4 = f(u + h * k3);
        u += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        worst = worst.max((w[1][u_c] - u).abs());
    }
    eprintln!("(g) full throttle: identity error {id:.2e} m/s, max |u − planar ODE| = {:.3} mm/s, u(5 s) = {:.4}", 1e3 * worst, run.last().unwrap()[u_c]);
    assert!(id < 1e-5, "full-throttle surge–pitch identity off by {id} m/s");
    assert!(worst < 0.02, "full throttle deviates from the planar ODE by {worst} m/s");
}

#[test]
fn scenario_defaults_match_model_md_section_6() {
    // The (e)/(c) runs rely on the §6 defaults: t0 = 0.5 s, ramp 1 s, period 2 s, 10 s at 1 ms RK4.
    let s = scenario(ScenarioKind::Ramp, 2.0);
    assert_eq!((s.t0_s, s.ramp_s, s.period_s), (0.5, 1.0, 2.0));
    assert!((s.steer_rad(1.0) - 1.0 * DEG).abs() < 1e-15);
    let cfg = fourws_core::RunConfig::default();
    assert_eq!((cfg.duration_s, cfg.dt_s), (10.0, 1e-3));
    let run = run_scenario(&Params::paper(), &s, 0.0, hold(), 20.0, 2.0);
    let d = column(&run, ch("delta_f_rad"));
    assert_eq!(d[500], 0.0);
    assert!((d[1000] - 1.0 * DEG).abs() < 1e-12 && (d[1600] - 2.0 * DEG).abs() < 1e-15);
}
