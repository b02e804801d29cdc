//! Guards the torque limit of the speed tracker (track mode, MODEL.md §9). Reported: track mode
//! had no torque limit, so at 40 m/s with Kl = −1 and δf = 10° the solved drive torque grew
//! without bound (to ~1e21 N·m) and the run blew up within a second. Required: the drive torque
//! per rear wheel never exceeds what the engine gives at full throttle (on the drive side) nor
//! the tracker's retarding limit `track_retard_torque_nm` (on the retarding side), whatever the
//! target, speed, steer and engine law, and the run completes.

use fourws_core::engine::drive_torque_nm;
use fourws_core::{run, EngineModel, Inputs, Longitudinal, Params, Preset, RearSteer, RunConfig, Sample, State};

fn ch(name: &str) -> usize {
    fourws_core::channels::index_of(name).unwrap_or_else(|| panic!("no channel {name}"))
}

/// The tracker's retarding limit, read by name so that this file names the field it checks.
fn retard_limit(p: &Params) -> f64 {
    p.get("track_retard_torque_nm").expect("Params has the tracker's retarding limit track_retard_torque_nm")
}

#[test]
fn the_tracker_never_asks_more_than_the_engine_or_its_retarding_limit() {
    let (t_ch, om_rr, om_rl) = (ch("drive_torque_nm"), ch("omega_rr_rad_s"), ch("omega_rl_rad_s"));
    let mut failures = Vec::new();
    for preset in [Preset::Paper, Preset::Damped] {
        for engine in [EngineModel::Constant, EngineModel::Curve] {
            let p = Params { engine_model: engine, ..preset.params() };
            let retard = retard_limit(&p);
            for (u0, target) in [(40.0, 40.0), (40.0, 20.0), (40.0, 0.0), (0.0, 40.0), (20.0, 60.0)] {
                for (steer_deg, kl) in [(10.0, -1.0), (-10.0, -1.0), (10.0, 1.0), (0.0, 0.0)] {
                    let inputs = Inputs {
                        steer_front_rad: steer_deg * std::f64::consts::PI / 180.0,
                        rear_steer: RearSteer::Ratio(kl),
                        longitudinal: Longitudinal::Track { target_m_s: target },
                    };
                    let label = format!("{preset:?} {engine:?}, u0 {u0}, target {target}, δf {steer_deg}°, Kl {kl}");
                    let mut worst: Option<String> = None;
                    let mut extremes = (f64::INFINITY, f64::NEG_INFINITY);
                    let result = run(&p, &State::straight(u0), &inputs, &RunConfig { duration_s: 5.0, ..RunConfig::default() }, |s: &Sample| {
                        let t = s[t_ch];
                        extremes = (extremes.0.min(t), extremes.1.max(t));
                        let engine_max = drive_torque_nm(&p, 1.0, 0.5 * (s[om_rr] + s[om_rl]));
                        // 1e-9 relative: the limit is applied in the solve and read back.
                        let slack = 1e-9 * (1.0 + engine_max.abs().max(retard));
                        if worst.is_none() && (t > engine_max + slack || t < -retard - slack) {
                            worst = Some(format!("T = {t:.3} N·m at t = {} s (allowed [{}, {engine_max:.3}])", s[0], -retard));
                        }
                    });
                    eprintln!("{label}: T in [{:.1}, {:.1}] N·m", extremes.0, extremes.1);
                    if let Err(e) = result {
                        failures.push(format!("{label}: the run failed: {e}"));
                    }
                    if let Some(w) = worst {
                        failures.push(format!("{label}: {w}"));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn outputs_say_when_the_tracker_is_held_at_full_throttle() {
    // What the page's speed note reads: the flag agrees with the torque against the engine's limit.
    let p = Params::paper();
    let at = |u: f64, target: f64| {
        let inputs = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Track { target_m_s: target } };
        let out = fourws_core::evaluate(&p, 0.0, &State::straight(u).vector(), &inputs).unwrap().outputs;
        let limit = drive_torque_nm(&p, 1.0, 0.5 * (out.wheel_spin_rad_s[2] + out.wheel_spin_rad_s[3]));
        (out.drive_at_full_throttle(&p), out.drive_torque_nm, limit)
    };
    let (cruising, t, limit) = at(20.0, 20.0);
    assert!(!cruising && t < limit, "holding 20 m/s: T {t} of {limit}");
    let (flat_out, t, limit) = at(55.0, 60.0); // 3 m/s² asked against 1.2 kN of drag
    assert!(flat_out && (t - limit).abs() <= 1e-9 * limit, "speeding up at 55 m/s: T {t} of {limit}");
}
