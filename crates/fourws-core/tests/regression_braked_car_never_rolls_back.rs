//! Guards against a braked car rolling back after it stops (reported: after braking to a stop
//! from 20 m/s at Tbrk = 1000 N·m, u swung by about ±2 mm/s and went negative for several
//! seconds: the undamped pitch oscillation rocked the car against the viscous-regularised
//! brake). MODEL.md §9 asks that a car stop and stay stopped. Required here, from 20 m/s and
//! from 5 m/s, straight and steered, in both presets: u falls monotonically to the stop, and in
//! the 10 s after it (stopped: ground speed < 1 mm/s) u ≥ −1e-4 m/s and the car moves less than 1 mm over the ground (X and Y).

use fourws_core::{run, Inputs, Longitudinal, Preset, RearSteer, RunConfig, Sample, State};

fn ch(name: &str) -> usize {
    fourws_core::channels::index_of(name).unwrap_or_else(|| panic!("no channel {name}"))
}

#[test]
fn after_braking_to_a_stop_the_car_neither_rolls_back_nor_drifts() {
    let (u, x, y, speed) = (ch("u"), ch("x"), ch("y"), ch("speed_m_s"));
    let mut failures = Vec::new();
    for preset in [Preset::Paper, Preset::Damped] {
        let p = preset.params();
        for (u0, torque_nm) in [(20.0, 1000.0), (20.0, 3000.0), (5.0, 1000.0)] {
            for steer_deg in [0.0, 5.0] {
                let inputs = Inputs {
                    steer_front_rad: steer_deg * std::f64::consts::PI / 180.0,
                    rear_steer: RearSteer::Ratio(0.0),
                    longitudinal: Longitudinal::Brake { torque_nm },
                };
                // Stops after ≈ u0·M_eff/((2Tbrk + eMg)/R) ≈ 5.3 s (later when steered); then 10 s standing.
                let mut run_samples: Vec<Sample> = Vec::new();
                let cfg = RunConfig { duration_s: 30.0, every: 2, ..RunConfig::default() };
                run(&p, &State::straight(u0), &inputs, &cfg, |s| run_samples.push(*s)).expect("the run completes");
                let label = format!("{preset:?}, from {u0} m/s, Tbrk {torque_nm} N·m, δf {steer_deg}°");
                // Stopped: ground speed below 1 mm/s (a steered car may still slide sideways
                // for a moment after u reaches 0).
                let Some(i) = run_samples.iter().position(|s| s[speed] < 1e-3) else {
                    failures.push(format!("{label}: never stops"));
                    continue;
                };
                let t_stop = run_samples[i][0];
                let (x_stop, y_stop) = (run_samples[i][x], run_samples[i][y]);
                let window: Vec<&Sample> = run_samples[i..].iter().filter(|s| s[0] <= t_stop + 10.0 + 1e-6).collect();
                assert!(window.last().unwrap()[0] >= t_stop + 10.0 - 0.01, "{label}: the run is too short");
                let i_u = run_samples.iter().position(|s| s[u] < 1e-3).unwrap_or(i);
                let monotone = run_samples[..=i_u].windows(2).all(|w| w[1][u] < w[0][u]);
                let min_u = window.iter().fold(f64::INFINITY, |m, s| m.min(s[u]));
                // Along the ground, not only along X: a steered car stops at an angle.
                let drift = window.iter().fold(0.0f64, |m, s| m.max((s[x] - x_stop).hypot(s[y] - y_stop)));
                eprintln!("{label}: stop at {t_stop:.3} s, then min u {min_u:.3e} m/s, |Δ(X, Y)| ≤ {drift:.3e} m");
                if !monotone {
                    failures.push(format!("{label}: u not monotone before the stop"));
                }
                if min_u < -1e-4 {
                    failures.push(format!("{label}: rolls back after the stop (u reaches {min_u:.3e} m/s)"));
                }
                if drift >= 1e-3 {
                    failures.push(format!("{label}: moves {drift:.3e} m over the ground in the 10 s after the stop"));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
