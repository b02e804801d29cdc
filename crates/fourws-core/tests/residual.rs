//! Guards the assembly of the 5×5 acceleration system (MODEL.md §3.9) against the equations
//! it must solve. This file re-implements the five balances of §3.8 — surge (D1), lateral
//! (38), yaw (39)/(D2), roll (41), pitch (42) — as plain scalar residuals written straight
//! from §3.2–§3.8 (no `fourws_core::affine`, no shared helper), and checks, over many
//! pseudo-random states, inputs, modes and parameter sets, that the accelerations (and, in
//! `hold`/`track` mode, the drive torque) returned by `fourws_core::evaluate` make every
//! residual vanish. A sign, a missing term or a wrong coefficient anywhere in the affine
//! assembly leaves a residual far above round-off. It also checks §3.9's self-checks: the
//! normal loads sum to M·g, the reported tangential forces satisfy (D4), and the other
//! reported forces, slips and spins are those of §3.3–§3.6.

use fourws_core::{evaluate, AeroModel, EngineModel, Inputs, Longitudinal, Params, RearSteer, TyreModel};

/// Knuth's MMIX linear congruential generator: fixed seed, reproducible everywhere.
struct Lcg(u64);

impl Lcg {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
    fn pick(&mut self, n: usize) -> usize {
        ((self.next_f64() * n as f64) as usize).min(n - 1)
    }
}

/// What the independent implementation computes at one state, for given accelerations.
struct Balances {
    /// Residuals G1..G5 (surge, lateral, yaw, roll, pitch), N or N·m.
    g: [f64; 5],
    /// Σ|term| of each balance: the scale round-off is measured against.
    scale: [f64; 5],
    fz: [f64; 4],
    ft: [f64; 4],
    f_lat: [f64; 4],
    slip: [f64; 4],
    spin: [f64; 4],
    /// ω̇_i (D3).
    spin_dot: [f64; 4],
    /// Per-wheel drive torque T_i, brake torque Tbrk_i and spin inertia I_i.
    torque: [f64; 4],
    brake: [f64; 4],
    inertia: [f64; 4],
}

/// Lateral tyre force (22), with the `saturate` option of §3.3.
fn tyre(model: TyreModel, c1: f64, c3: f64, alpha: f64) -> f64 {
    if model == TyreModel::Saturate && c3 > 0.0 {
        let pk = (c1 / (3.0 * c3)).sqrt();
        if alpha.abs() > pk {
            return -alpha.signum() * (2.0 / 3.0) * c1 * pk;
        }
    }
    -(c1 * alpha - c3 * alpha.powi(3))
}

/// Drive torque per rear wheel from the engine, (29)–(31) as MODEL.md §3.7 writes them.
fn engine_torque_per_wheel(p: &Params, throttle: f64, omega_rear_mean: f64) -> f64 {
    let me = match p.engine_model {
        EngineModel::Constant => throttle * p.engine_torque_nm,
        EngineModel::Curve => {
            let ne = (30.0 / std::f64::consts::PI) * p.gear_ratio * p.final_drive_ratio * omega_rear_mean;
            let x = ne / p.engine_np_rpm;
            throttle * (9549.0 * (p.engine_pmax_kw / p.engine_np_rpm) * (p.engine_c1 + p.engine_c2 * x - x * x)).max(0.0)
        }
    };
    0.5 * p.gear_ratio * p.final_drive_ratio * p.driveline_efficiency * me
}

/// The five balances of §3.8 at state `s`, front steer `df`, ratio `kl`, accelerations
/// `z = (u̇, v̇, ṙ, ṗ, q̇)`, drive torque `t_drive` per rear wheel, `xi` (27) and brake torque.
#[allow(clippy::too_many_arguments)]
fn balances(p: &Params, s: &[f64; 10], df: f64, kl: f64, z: [f64; 5], t_drive: f64, xi: f64, tbrk: f64) -> Balances {
    let [_x, _y, _psi, u, v, r, phi, pr, th, q] = *s;
    let [ud, vd, rd, pd, qd] = z;
    let (mu, ms) = (p.mass_unsprung_kg, p.mass_sprung_kg);
    let m = mu + ms;
    let (a, b, d, h, g) = (p.a_m, p.b_m, p.track_m, p.h_m, p.gravity_m_s2);
    let l = a + b;
    let rw = p.wheel_radius_m;
    let (sf, cf) = (phi.sin(), phi.cos());
    let (st, ct) = (th.sin(), th.cos());

    // (11)–(13)
    let ai0 = h * (st * cf * (pr * pr + q * q) + 2.0 * ct * sf * pr * q) - 2.0 * h * r * cf * pr - r * v;
    let aj0 = -h * sf * pr * pr - 2.0 * h * r * (ct * cf * q - st * sf * pr) + r * u;
    let ak0 = h * (ct * cf * (pr * pr + q * q) - 2.0 * st * sf * pr * q);
    let ai = ud - h * ct * cf * qd + h * st * sf * pd + ai0;
    let aj = vd + h * cf * pd + aj0;
    let ak = h * ct * sf * pd + h * st * cf * qd + ak0;

    // (2), (34)–(37) with §4.7
    let ax = ud - r * v;
    let ayl = vd + r * u + (ms / m) * h * pd - g * (ms * h / (m * d)) * sf;
    let lam = m * p.hcg_m / (2.0 * l);
    let pi = ms * p.hsg_m / (2.0 * l);
    let gf = p.krsf * m * p.hcg_m / (2.0 * d);
    let gr = (1.0 - p.krsf) * m * p.hcg_m / (2.0 * d);
    let fz = [
        m * g * b / (2.0 * l) - lam * ax - pi * ai - gf * ayl,
        m * g * b / (2.0 * l) - lam * ax - pi * ai + gf * ayl,
        m * g * a / (2.0 * l) + lam * ax + pi * ai - gr * ayl,
        m * g * a / (2.0 * l) + lam * ax + pi * ai + gr * ayl,
    ];

    // Wheels fR, fL, rR, rL: (19)–(22), (24)–(28), (32)–(33), (D3), (D4)
    let dr = kl * df;
    let xs = [a, a, -b, -b];
    let ys = [d / 2.0, -d / 2.0, d / 2.0, -d / 2.0];
    let deltas = [df, df, dr, dr];
    let torque = [0.0, 0.0, t_drive, t_drive];
    let brake = [p.brake_front_share * tbrk, p.brake_front_share * tbrk, (1.0 - p.brake_front_share) * tbrk, (1.0 - p.brake_front_share) * tbrk];
    let i_r = p.i_wheel_front_kgm2 + xi * p.i_driveline_kgm2;
    let inertia = [p.i_wheel_front_kgm2, p.i_wheel_front_kgm2, i_r, i_r];
    let (mut ft, mut f_lat, mut slip, mut spin, mut spin_dot) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);

    // Aerodynamics (23), §4.3
    let qx = 0.5 * p.air_density_kg_m3 * p.cx * p.area_x_m2;
    let qy = 0.5 * p.air_density_kg_m3 * p.cy * p.area_y_m2;
    let (fxa, fya) = match p.aero_model {
        AeroModel::Quadratic => (qx * u * u.abs(), qy * v * v.abs()),
        AeroModel::PaperLinear => (qx * u, qy * v),
    };

    let mut surge = vec![mu * (ud - r * v), ms * ai, fxa];
    let mut lateral = vec![mu * (vd + r * u), ms * aj, fya];
    let mut yaw = vec![p.iz_kgm2 * rd, -p.ixz_sprung_kgm2 * pd];
    for i in 0..4 {
        let ui = u - r * ys[i];
        let vi = v + r * xs[i];
        // (21); below u_floor, measured from the rolling direction (src/standstill.rs: the fix
        // of MODEL.md §7's plain floor, see tests/regression_slip_below_floor_speed.rs).
        slip[i] = if ui >= p.u_floor_m_s {
            (vi / ui).atan() - deltas[i]
        } else {
            (vi / p.u_floor_m_s).atan() - (ui * deltas[i].tan() / p.u_floor_m_s).atan()
        };
        f_lat[i] = if i < 2 {
            tyre(p.tyre_model, p.c1_front_n_per_rad, p.c3_front_n_per_rad3, slip[i])
        } else {
            tyre(p.tyre_model, p.c1_rear_n_per_rad, p.c3_rear_n_per_rad3, slip[i])
        };
        let vw = (ui * ui + vi * vi).sqrt();
        spin[i] = vw / rw;
        spin_dot[i] = (ui * (ud - ys[i] * rd) + vi * (vd + xs[i] * rd)) / (rw * vw.max(p.u_floor_m_s));
        ft[i] = (torque[i] - brake[i] - p.rr_offset_m * fz[i] - inertia[i] * spin_dot[i]) / rw;
        let (sd, cd) = (deltas[i].sin(), deltas[i].cos());
        let fx = ft[i] * cd - f_lat[i] * sd; // (D0)
        let fy = ft[i] * sd + f_lat[i] * cd;
        surge.push(f_lat[i] * sd);
        surge.push(-ft[i] * cd);
        lateral.push(-f_lat[i] * cd);
        lateral.push(-ft[i] * sd);
        yaw.push(-xs[i] * fy);
        yaw.push(ys[i] * fx);
    }
    // (41), (42) with the §9 damping terms
    let roll = vec![
        p.ix_sprung_kgm2 * pd,
        -p.ixz_sprung_kgm2 * rd,
        ms * h * ak * sf,
        ms * h * aj * ct * cf,
        -ms * g * h * sf,
        p.k_roll_nm_per_rad * phi,
        p.c_roll_nms_per_rad * pr,
    ];
    let pitch = vec![
        p.iy_sprung_kgm2 * qd,
        -ms * g * h * st * cf,
        ms * h * ak * st * cf,
        -ms * h * ai * ct * cf,
        p.k_pitch_nm_per_rad * th,
        p.c_pitch_nms_per_rad * q,
    ];
    let mut gsum = [0.0; 5];
    let mut scale = [0.0; 5];
    for (k, terms) in [surge, lateral, yaw, roll, pitch].iter().enumerate() {
        gsum[k] = terms.iter().sum();
        scale[k] = terms.iter().map(|t| t.abs()).sum::<f64>().max(1.0);
    }
    Balances { g: gsum, scale, fz, ft, f_lat, slip, spin, spin_dot, torque, brake, inertia }
}

/// A random parameter set: the paper preset, or one with every coupling switched on.
fn random_params(rng: &mut Lcg, perturb: bool) -> Params {
    let mut p = Params::paper();
    if perturb {
        p.h_m = rng.range(0.1, 0.4);
        p.mass_unsprung_kg = rng.range(300.0, 900.0);
        p.mass_sprung_kg = rng.range(800.0, 2000.0);
        p.iz_kgm2 = rng.range(1500.0, 4000.0);
        p.ixz_sprung_kgm2 = rng.range(-300.0, 300.0);
        p.ix_sprung_kgm2 = rng.range(400.0, 1000.0);
        p.iy_sprung_kgm2 = rng.range(1000.0, 3000.0);
        p.a_m = rng.range(0.8, 1.5);
        p.b_m = rng.range(1.2, 1.8);
        p.track_m = rng.range(1.3, 1.6);
        p.c1_front_n_per_rad = rng.range(30_000.0, 90_000.0);
        p.c1_rear_n_per_rad = rng.range(30_000.0, 90_000.0);
        p.c3_front_n_per_rad3 = rng.range(0.0, 200_000.0);
        p.c3_rear_n_per_rad3 = rng.range(0.0, 200_000.0);
        p.hsg_m = rng.range(0.45, 0.7);
        p.hcg_m = rng.range(0.4, p.hsg_m); // the whole car's CG lies below the body's
        p.k_roll_nm_per_rad = rng.range(60_000.0, 150_000.0);
        p.k_pitch_nm_per_rad = rng.range(60_000.0, 150_000.0);
        p.c_roll_nms_per_rad = rng.range(0.0, 8000.0);
        p.c_pitch_nms_per_rad = rng.range(0.0, 10_000.0);
        p.i_wheel_front_kgm2 = rng.range(0.5, 3.0);
        p.i_driveline_kgm2 = rng.range(0.0, 1.0);
        p.wheel_radius_m = rng.range(0.28, 0.35);
        p.rr_offset_m = rng.range(0.003, 0.03);
        p.brake_front_share = rng.range(0.0, 1.0);
        p.krsf = rng.range(0.3, 0.7);
        p.cy = rng.range(0.0, 1.0);
        p.tyre_model = if rng.pick(2) == 0 { TyreModel::Paper } else { TyreModel::Saturate };
        p.aero_model = if rng.pick(2) == 0 { AeroModel::Quadratic } else { AeroModel::PaperLinear };
        p.engine_model = if rng.pick(2) == 0 { EngineModel::Constant } else { EngineModel::Curve };
    }
    p.validate().expect("random parameters must be valid");
    p
}

struct Case {
    p: Params,
    s: [f64; 10],
    inputs: Inputs,
}

/// Random cases at 3–40 m/s; with `slow`, at 0.3–3 m/s with the standstill band moved below
/// 0.3 m/s, so that the `u_floor` guards of §7 are active while the paper model still holds.
fn cases(n: usize, slow: bool) -> Vec<Case> {
    let mut rng = Lcg(if slow { 0x0051_0e5f_1000_7777 } else { 0x4f57_5753_2008_0535 });
    (0..n)
        .map(|i| {
            let mut p = random_params(&mut rng, i % 2 == 1);
            if slow {
                p.standstill_blend_m_s = 0.1;
                p.standstill_friction_m_s = 0.05;
            }
            let (u_lo, u_hi, r_max) = if slow { (0.3, 3.0, 0.2) } else { (3.0, 40.0, 0.5) };
            let s = [
                rng.range(-500.0, 500.0),
                rng.range(-500.0, 500.0),
                rng.range(-3.2, 3.2),
                rng.range(u_lo, u_hi),
                rng.range(-2.0, 2.0),
                rng.range(-r_max, r_max),
                rng.range(-0.05, 0.05),
                rng.range(-0.5, 0.5),
                rng.range(-0.05, 0.05),
                rng.range(-0.5, 0.5),
            ];
            let longitudinal = match i % 5 {
                0 => Longitudinal::Hold,
                1 => Longitudinal::Throttle { throttle: rng.range(0.0, 1.0) },
                2 => Longitudinal::Throttle { throttle: 0.0 },
                3 => Longitudinal::Brake { torque_nm: rng.range(0.0, 3000.0) },
                _ => Longitudinal::Track { target_m_s: rng.range(0.0, 60.0) },
            };
            let inputs = Inputs {
                steer_front_rad: rng.range(-10.0, 10.0).to_radians(),
                rear_steer: RearSteer::Ratio(rng.range(-1.0, 1.0)),
                longitudinal,
            };
            inputs.validate().unwrap();
            Case { p, s, inputs }
        })
        .collect()
}

/// Round-off allowance, relative to Σ|term| of a balance (≈ 1e4 N for the paper's car).
const TOL: f64 = 1e-11;

/// (T per rear wheel, ξ, Tbrk) for the case, with T from the model's outputs where it is an unknown.
fn drive_of(c: &Case, drive_torque_out: f64, spin: [f64; 4]) -> (f64, f64, f64) {
    match c.inputs.longitudinal {
        Longitudinal::Hold | Longitudinal::Track { .. } => (drive_torque_out, 1.0, 0.0),
        Longitudinal::Throttle { throttle } => {
            (engine_torque_per_wheel(&c.p, throttle, 0.5 * (spin[2] + spin[3])), if throttle > 0.0 { 1.0 } else { 0.0 }, 0.0)
        }
        Longitudinal::Brake { torque_nm } => (0.0, 0.0, torque_nm),
    }
}

#[test]
fn evaluate_solves_the_five_balances_of_model_md() {
    check_cases(&cases(4000, false));
}

#[test]
fn evaluate_solves_the_five_balances_with_the_low_speed_floors_active() {
    let cs = cases(2000, true);
    // The guards max(u_i, u_floor) and max(V_i, u_floor) are in play in many cases.
    let floored = cs.iter().filter(|c| c.s[3] + 0.2 * c.p.track_m < c.p.u_floor_m_s).count();
    assert!(floored > 200, "only {floored} cases exercise the u_floor guard");
    check_cases(&cs);
}

fn check_cases(cases: &[Case]) {
    let mut worst = [0.0f64; 5];
    let mut min_sensitivity = f64::INFINITY;
    for (n, c) in cases.iter().enumerate() {
        let ev = evaluate(&c.p, 0.0, &c.s, &c.inputs).unwrap_or_else(|e| panic!("case {n}: {e}"));
        let o = &ev.outputs;
        let RearSteer::Ratio(kl) = c.inputs.rear_steer else { unreachable!() };
        let u = c.s[3];

        // The unknown of each mode: u̇ prescribed in hold/track, solved otherwise.
        match c.inputs.longitudinal {
            Longitudinal::Hold => assert_eq!(o.accelerations[0], 0.0, "case {n}: hold must give u̇ = 0"),
            Longitudinal::Track { target_m_s } => {
                // The tracker's u̇, unless that needs more torque than the drive line has (§9):
                // then T sits at its limit (full throttle, or the retarding limit) and u̇ follows.
                let want = ((target_m_s - u) / c.p.track_tau_s).clamp(-c.p.track_decel_max_m_s2, c.p.track_accel_max_m_s2);
                let omega_rear = 0.5 * (o.wheel_spin_rad_s[2] + o.wheel_spin_rad_s[3]);
                let t_full = fourws_core::engine::drive_torque_nm(&c.p, 1.0, omega_rear);
                let t_retard = -c.p.track_retard_torque_nm;
                let t = o.drive_torque_nm;
                let tol = 1e-12 * t.abs().max(1.0);
                assert!(t <= t_full + tol && t >= t_retard - tol, "case {n}: track torque {t} outside [{t_retard}, {t_full}]");
                let at_limit = (t - t_full).abs() <= tol || (t - t_retard).abs() <= tol;
                if !at_limit {
                    assert!((o.accelerations[0] - want).abs() <= 1e-15 * want.abs().max(1.0), "case {n}: track u̇");
                }
            }
            _ => {}
        }
        let z = o.accelerations;
        let probe = balances(&c.p, &c.s, c.inputs.steer_front_rad, kl, z, 0.0, 0.0, 0.0);
        let (t_drive, xi, tbrk) = drive_of(c, o.drive_torque_nm, probe.spin);
        if let Longitudinal::Throttle { .. } | Longitudinal::Brake { .. } = c.inputs.longitudinal {
            assert!((o.drive_torque_nm - t_drive).abs() <= 1e-12 * t_drive.abs().max(1.0), "case {n}: engine torque (29)");
        }
        let bal = balances(&c.p, &c.s, c.inputs.steer_front_rad, kl, z, t_drive, xi, tbrk);
        for k in 0..5 {
            let rel = bal.g[k].abs() / bal.scale[k];
            worst[k] = worst[k].max(rel);
            assert!(
                rel < TOL,
                "case {n} ({:?}): balance {} residual {:e} (relative {rel:e}); state {:?}, inputs {:?}",
                c.inputs.longitudinal,
                ["surge (D1)", "lateral (38)", "yaw (39)", "roll (41)", "pitch (42)"][k],
                bal.g[k],
                c.s,
                c.inputs
            );
        }

        // The residuals are sensitive: a small change of any unknown shows far above TOL.
        for j in 0..5 {
            let mut z2 = z;
            let mut t2 = t_drive;
            let dz = 1e-6 * (1.0 + z[j].abs());
            if j == 0 && matches!(c.inputs.longitudinal, Longitudinal::Hold | Longitudinal::Track { .. }) {
                t2 += 1e-3 * (1.0 + t_drive.abs());
            } else {
                z2[j] += dz;
            }
            let b2 = balances(&c.p, &c.s, c.inputs.steer_front_rad, kl, z2, t2, xi, tbrk);
            let s = (0..5).map(|k| b2.g[k].abs() / b2.scale[k]).fold(0.0, f64::max);
            min_sensitivity = min_sensitivity.min(s);
        }

        // Derivative vector: kinematics (1), (3) and the accelerations.
        let [_, _, psi, _, v, r, _, pr, _, q] = c.s;
        let want = [u * psi.cos() - v * psi.sin(), u * psi.sin() + v * psi.cos(), r, z[0], z[1], z[2], pr, z[3], q, z[4]];
        for (i, (got, want)) in ev.derivative.iter().zip(want).enumerate() {
            assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "case {n}: derivative[{i}]");
        }
        assert!((o.ax_m_s2 - (z[0] - r * v)).abs() < 1e-12 && (o.ay_m_s2 - (z[1] + r * u)).abs() < 1e-12, "case {n}: ax, ay (2)");

        // §3.9 self-checks and the reported forces.
        let m = c.p.mass_unsprung_kg + c.p.mass_sprung_kg;
        let fz_sum: f64 = o.normal_force_n.iter().sum();
        assert!((fz_sum - m * c.p.gravity_m_s2).abs() < 1e-9 * m * c.p.gravity_m_s2, "case {n}: ΣFz = {fz_sum}");
        for i in 0..4 {
            let fz_scale = bal.fz[i].abs().max(1000.0);
            assert!((o.normal_force_n[i] - bal.fz[i]).abs() < 1e-10 * fz_scale, "case {n}: Fz[{i}] (34)–(37)");
            let d4 = (bal.torque[i] - bal.brake[i] - c.p.rr_offset_m * o.normal_force_n[i] - bal.inertia[i] * bal.spin_dot[i])
                / c.p.wheel_radius_m;
            assert!((o.tangential_force_n[i] - d4).abs() < 1e-10 * d4.abs().max(1000.0), "case {n}: Ft[{i}] violates (D4)");
            assert!((o.tangential_force_n[i] - bal.ft[i]).abs() < 1e-10 * bal.ft[i].abs().max(1000.0), "case {n}: Ft[{i}]");
            assert!((o.lateral_force_n[i] - bal.f_lat[i]).abs() < 1e-10 * bal.f_lat[i].abs().max(1000.0), "case {n}: F[{i}] (22)");
            assert!((o.slip_rad[i] - bal.slip[i]).abs() < 1e-14, "case {n}: α[{i}] (21)");
            assert!((o.wheel_spin_rad_s[i] - bal.spin[i]).abs() < 1e-12 * bal.spin[i], "case {n}: ω[{i}] (32)–(33)");
        }
        assert_eq!(o.dynamic_weight, 1.0, "case {n}: above the blend speed the paper model must hold");
        assert_eq!(o.kl, kl);
        assert!((o.steer_rear_rad - kl * c.inputs.steer_front_rad).abs() < 1e-16);
    }
    eprintln!("worst relative residuals (surge, lateral, yaw, roll, pitch): {}; smallest response to a 1e-6 change: {min_sensitivity:.1e}", worst.map(|w| format!("{w:.1e}")).join(" "));
    assert!(min_sensitivity > 100.0 * TOL, "the residual check is not sensitive enough: {min_sensitivity:e}");
}

#[test]
fn residual_check_rejects_a_wrong_acceleration_or_torque() {
    // The same check on the 2WS paper car at 20 m/s must fail for slightly wrong answers: this
    // is what makes the test above able to fail.
    let p = Params::paper();
    let s = [0.0, 0.0, 0.0, 20.0, 0.3, 0.2, -0.01, 0.05, 0.002, -0.03];
    let inputs = Inputs { steer_front_rad: 0.05, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    let o = evaluate(&p, 0.0, &s, &inputs).unwrap().outputs;
    let ok = balances(&p, &s, 0.05, 0.3, o.accelerations, o.drive_torque_nm, 1.0, 0.0);
    assert!((0..5).all(|k| ok.g[k].abs() / ok.scale[k] < TOL));
    // ξ matters in throttle mode, T in hold mode, and each acceleration in its balances.
    let wrong_t = balances(&p, &s, 0.05, 0.3, o.accelerations, o.drive_torque_nm + 0.01, 1.0, 0.0);
    assert!(wrong_t.g[0].abs() / wrong_t.scale[0] > 10.0 * TOL);
    for j in 1..5 {
        let mut z = o.accelerations;
        z[j] *= 1.0 + 1e-7;
        let b = balances(&p, &s, 0.05, 0.3, z, o.drive_torque_nm, 1.0, 0.0);
        assert!((0..5).any(|k| b.g[k].abs() / b.scale[k] > 10.0 * TOL), "z[{j}] change not detected");
    }
}
