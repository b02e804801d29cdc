//! Guards the transitions through the standstill regime of MODEL.md §9, as CommonRoad's
//! zero-initial-velocity tests do for their models (tests/standstill.rs covers the single
//! situations; this file covers what it does not):
//!
//! * at rest at full lock (±40°, Kl = ±1) in every mode that applies no drive, *every* state and
//!   both accelerations stay below 1e-12 (not just position and yaw), with both integrators;
//! * at rest with the brake on (up to the largest brake torque), u ≥ −1e-9 throughout;
//! * a full drive-off-and-stop cycle with continuous inputs — throttle from rest up through
//!   2 m/s, then a brake ramp down through 2 m/s and 0.1 m/s to rest, steered, both presets:
//!   u rises monotonically while driving off, never goes below −1e-9, and at every crossing of a
//!   blend edge (u_fric = 0.1 m/s, u_blend = 2 m/s) the second differences of u, v, r and the
//!   sample-to-sample changes of ax and ay shrink with the step as a smooth signal's do
//!   (Δ² ∝ dt², Δ ∝ dt). A jump in an acceleration shows as a Δ that does not shrink when dt
//!   halves, and as a Δ² of u, v or r that only halves instead of quartering.

use fourws_core::scenario::Drive;
use fourws_core::{run, Inputs, Longitudinal, Method, Params, Preset, RearSteer, RunConfig, Sample, Scenario, ScenarioKind, State};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn ch(name: &str) -> usize {
    fourws_core::channels::index_of(name).unwrap_or_else(|| panic!("no channel {name}"))
}

fn samples<D: Drive>(p: &Params, init: &State, drive: &D, cfg: &RunConfig) -> Vec<Sample> {
    let mut out = Vec::new();
    run(p, init, drive, cfg, |s| out.push(*s)).unwrap_or_else(|e| panic!("run failed: {e}"));
    out
}

const STATES_AND_ACCELERATIONS: [&str; 12] = ["x", "y", "psi", "u", "v", "r", "phi", "p_rad_s", "theta", "q_rad_s", "ax_m_s2", "ay"];

#[test]
fn at_rest_at_full_lock_every_state_stays_zero_in_every_mode_without_drive() {
    let modes = [
        Longitudinal::Hold,
        Longitudinal::Throttle { throttle: 0.0 },
        Longitudinal::Brake { torque_nm: 0.0 },
        Longitudinal::Brake { torque_nm: 20_000.0 },
        Longitudinal::Track { target_m_s: 0.0 },
    ];
    let methods = [Method::Rk4, Method::Dopri5 { rtol: 1e-9, atol: 1e-9 }];
    for preset in [Preset::Paper, Preset::Damped] {
        let p = preset.params();
        for steer in [40.0, -40.0] {
            for kl in [-1.0, 1.0] {
                for lon in modes {
                    for method in methods {
                        // Held at full lock from t = 0, and turned to full lock at rest (step at 0.5 s).
                        for kind in [ScenarioKind::Constant, ScenarioKind::Step] {
                            let sc = Scenario::new(kind).with_amplitude_deg(steer);
                            let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(kl), longitudinal: lon };
                            let cfg = RunConfig { duration_s: 5.0, dt_s: 1e-3, method, every: 10 };
                            let run = samples(&p, &State::straight(0.0), &sc.drive(base), &cfg);
                            let label = format!("{preset:?} δf {steer}° Kl {kl} {lon:?} {} {kind:?}", method.name());
                            for s in &run {
                                assert!(s.iter().enumerate().all(|(i, x)| x.is_finite() || i == ch("radius_m")), "{label}: non-finite at t = {}", s[0]);
                                for name in STATES_AND_ACCELERATIONS {
                                    let x = s[ch(name)];
                                    assert!(x.abs() < 1e-12, "{label}: {name} = {x:e} at t = {} (must stay at rest)", s[0]);
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn at_rest_with_the_brake_on_it_never_moves_backwards() {
    for torque_nm in [1.0, 1000.0, 20_000.0] {
        for steer in [0.0, 40.0] {
            let sc = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(steer);
            let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Brake { torque_nm } };
            let run = samples(&Params::paper(), &State::straight(0.0), &sc.drive(base), &RunConfig { duration_s: 10.0, ..RunConfig::default() });
            let min_u = run.iter().fold(f64::INFINITY, |m, s| m.min(s[ch("u")]));
            let max_x = run.iter().fold(0.0f64, |m, s| m.max(s[ch("x")].abs()));
            assert!(min_u >= -1e-9, "Tbrk {torque_nm} δf {steer}°: u reaches {min_u:e}");
            assert!(max_x < 1e-12, "Tbrk {torque_nm} δf {steer}°: moves {max_x:e} m");
        }
    }
}

/// Throttle τ from rest until `t_release`, then no drive and a brake torque that ramps from 0 to
/// `brake_nm` over `ramp_s`: inputs continuous except at the throttle → brake switch (the
/// driveline inertia disengages there, MODEL.md §4.13), which happens well above 2 m/s.
struct DriveOffAndStop {
    steer_rad: f64,
    kl: f64,
    throttle: f64,
    t_release: f64,
    brake_nm: f64,
    ramp_s: f64,
}

impl Drive for DriveOffAndStop {
    fn inputs_at(&self, t: f64) -> Inputs {
        let longitudinal = if t < self.t_release {
            Longitudinal::Throttle { throttle: self.throttle }
        } else {
            Longitudinal::Brake { torque_nm: self.brake_nm * ((t - self.t_release) / self.ramp_s).min(1.0) }
        };
        Inputs { steer_front_rad: self.steer_rad, rear_steer: RearSteer::Ratio(self.kl), longitudinal }
    }
    fn next_kink_after(&self, t: f64) -> Option<f64> {
        [self.t_release, self.t_release + self.ramp_s].into_iter().find(|&k| k > t)
    }
}

/// The largest |Δ²| of u, v, r and |Δ| of ax, ay over the samples whose u lies in `[lo, hi]`,
/// leaving out `skip` (the samples next to the input switch), each with the time it occurs.
fn local_changes(run: &[Sample], lo: f64, hi: f64, skip: impl Fn(f64) -> bool) -> Option<[(f64, f64); 5]> {
    let (u, v, r, ax, ay) = (ch("u"), ch("v"), ch("r"), ch("ax_m_s2"), ch("ay"));
    let mut m = [(0.0f64, 0.0f64); 5];
    let mut seen = false;
    let keep = |slot: &mut (f64, f64), x: f64, t: f64| {
        if x > slot.0 {
            *slot = (x, t);
        }
    };
    for w in run.windows(3) {
        let (mid, t) = (&w[1], w[1][0]);
        if mid[u] < lo || mid[u] > hi || skip(t) {
            continue;
        }
        seen = true;
        for (k, c) in [u, v, r].into_iter().enumerate() {
            keep(&mut m[k], (w[2][c] - 2.0 * w[1][c] + w[0][c]).abs(), t);
        }
        for (k, c) in [ax, ay].into_iter().enumerate() {
            keep(&mut m[3 + k], (w[2][c] - w[1][c]).abs(), t);
        }
    }
    seen.then_some(m)
}

#[test]
fn a_drive_off_and_stop_cycle_crosses_both_blend_edges_without_a_jump() {
    let names = ["Δ²u", "Δ²v", "Δ²r", "Δax", "Δay"];
    // A smooth signal's Δ² quarters and Δ halves when dt halves; a jump in an acceleration
    // makes Δ² only halve and Δ stay. Limits between the two, with room for rounding.
    let limit = [0.4, 0.4, 0.4, 0.7, 0.7];
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for preset in [Preset::Paper, Preset::Damped] {
        let p = preset.params();
        for (steer_deg, kl) in [(0.0, 0.0), (10.0, -0.3), (25.0, 0.3)] {
            let drive = DriveOffAndStop { steer_rad: steer_deg * DEG, kl, throttle: 0.5, t_release: 3.0, brake_nm: 300.0, ramp_s: 1.0 };
            let run_at = |dt_s: f64| samples(&p, &State::straight(0.0), &drive, &RunConfig { duration_s: 9.0, dt_s, ..RunConfig::default() });
            let (coarse, fine) = (run_at(1e-3), run_at(5e-4));
            let label = format!("{preset:?} δf {steer_deg}° Kl {kl}");

            let u = ch("u");
            let min_u = coarse.iter().fold(f64::INFINITY, |m, s| m.min(s[u]));
            assert!(min_u >= -1e-9, "{label}: u reaches {min_u:e}");
            let release = coarse.iter().position(|s| s[0] >= drive.t_release).unwrap();
            assert!(coarse[1..release].windows(2).all(|w| w[1][u] >= w[0][u]), "{label}: u not monotone while driving off");
            let u_release = coarse[release][u];
            assert!(u_release > 3.0, "{label}: only {u_release} m/s at the release: the switch must be above the blend band");
            assert!(coarse.last().unwrap()[u] < 1e-3, "{label}: not stopped at the end ({} m/s)", coarse.last().unwrap()[u]);

            let near_switch = |t: f64| (t - drive.t_release).abs() < 0.01;
            for (edge, lo, hi) in [("u_fric = 0.1 m/s", 0.05, 0.2), ("u_blend = 2 m/s", 1.5, 2.5)] {
                let (Some(mc), Some(mf)) = (local_changes(&coarse, lo, hi, near_switch), local_changes(&fine, lo, hi, near_switch)) else {
                    panic!("{label}: the run never passes u ∈ [{lo}, {hi}]");
                };
                for k in 0..5 {
                    let ((mc_k, t_k), mf_k) = (mc[k], mf[k].0);
                    // Quantities that stay at rounding level (v, r, ay when straight) carry no information.
                    if mc_k < 1e-12 {
                        continue;
                    }
                    let ratio = mf_k / mc_k;
                    let way = if t_k < drive.t_release { "driving off" } else { "braking" };
                    report.push(format!("{label}, {edge}, {way} (t = {t_k:.3} s): {} {mc_k:.2e} → {mf_k:.2e} (×{ratio:.2})", names[k]));
                    if ratio > limit[k] {
                        failures.push(format!(
                            "{label}: at {edge}, {way} (t = {t_k:.3} s), the largest {} is {mc_k:.3e} at dt = 1 ms and {mf_k:.3e} at 0.5 ms (×{ratio:.2}, a smooth signal gives ≤ {}): a jump",
                            names[k], limit[k]
                        ));
                    }
                }
            }
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
