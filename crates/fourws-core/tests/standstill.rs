//! Guards the standstill regime of MODEL.md §9 (src/standstill.rs): a car at rest stays at
//! rest for any steer or brake, moves off forwards under throttle, stops under brakes or
//! coasting without reversing and stays stopped, tracks a speed down to 0 and back; the
//! blend bands (2 m/s for the tyre forces and the kinematic yaw/sideslip, 0.1 m/s for the
//! friction-like resistances) introduce no jump in any state or acceleration; above the
//! blend speed the results are bit-identical to the paper model's; and no speed from 0 to
//! 60 m/s with any steer gives a non-finite value.

mod common;

use common::{ch, max_abs, run_drive};
use fourws_core::scenario::Drive;
use fourws_core::{
    evaluate, step_with, Inputs, Longitudinal, Outputs, Params, RearSteer, RunConfig, Sample, Scenario, ScenarioKind, State,
};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn inputs(steer_deg: f64, kl: f64, lon: Longitudinal) -> Inputs {
    Inputs { steer_front_rad: steer_deg * DEG, rear_steer: RearSteer::Ratio(kl), longitudinal: lon }
}

fn cfg(duration_s: f64) -> RunConfig {
    RunConfig { duration_s, ..RunConfig::default() }
}

fn all_finite(run: &[Sample]) -> bool {
    let radius = ch("radius_m");
    run.iter().all(|s| s.iter().enumerate().all(|(i, x)| x.is_finite() || (i == radius && x.is_infinite())))
}

#[test]
fn at_rest_without_input_stays_exactly_at_rest() {
    let p = Params::paper();
    for lon in [
        Longitudinal::Hold,
        Longitudinal::Throttle { throttle: 0.0 },
        Longitudinal::Brake { torque_nm: 0.0 },
        Longitudinal::Brake { torque_nm: 5000.0 },
        Longitudinal::Track { target_m_s: 0.0 },
    ] {
        let run = run_drive(&p, &State::straight(0.0), &inputs(0.0, 0.0, lon), &cfg(10.0));
        for name in ["x", "y", "psi", "u", "v", "r", "phi", "p_rad_s", "theta", "q_rad_s", "ax_m_s2", "ay"] {
            let m = max_abs(&run, ch(name));
            assert!(m < 1e-12, "{lon:?}: {name} moves off 0 at rest ({m:e})");
        }
        assert!(all_finite(&run), "{lon:?}: non-finite output at rest");
    }
}

#[test]
fn at_rest_with_full_steer_nothing_creeps_or_spins() {
    let p = Params::paper();
    for steer in [40.0, -40.0] {
        for kl in [-1.0, 0.0, 0.3, 1.0] {
            for lon in [Longitudinal::Hold, Longitudinal::Throttle { throttle: 0.0 }, Longitudinal::Brake { torque_nm: 1000.0 }] {
                // Constant full lock, and a ramp to full lock (the wheels turned at rest).
                for sc in [
                    Scenario::new(ScenarioKind::Constant).with_amplitude_deg(steer),
                    Scenario::new(ScenarioKind::Ramp).with_amplitude_deg(steer),
                ] {
                    let base = inputs(0.0, kl, lon);
                    let run = run_drive(&p, &State::straight(0.0), &sc.drive(base), &cfg(10.0));
                    assert!(all_finite(&run), "steer {steer} Kl {kl} {lon:?}: non-finite");
                    let end = run.last().unwrap();
                    let (x, y) = (end[ch("x")], end[ch("y")]);
                    assert!(x.abs() < 1e-6 && y.abs() < 1e-6, "steer {steer} Kl {kl} {lon:?}: crept to ({x}, {y})");
                    for name in ["psi", "r", "v", "u"] {
                        let m = max_abs(&run, ch(name));
                        assert!(m < 1e-9, "steer {steer} Kl {kl} {lon:?}: {name} reaches {m:e} at rest");
                    }
                }
            }
        }
    }
}

fn strictly_increasing(run: &[Sample], c: usize) -> Result<(), String> {
    for w in run.windows(2) {
        if w[1][c] <= w[0][c] {
            return Err(format!("t = {}: {} → {}", w[1][0], w[0][c], w[1][c]));
        }
    }
    Ok(())
}

#[test]
fn from_rest_with_throttle_it_moves_off_forwards() {
    let p = Params::paper();
    let u = ch("u");
    for steer in [0.0, 10.0, -25.0] {
        let run = run_drive(&p, &State::straight(0.0), &inputs(steer, 0.3, Longitudinal::Throttle { throttle: 0.3 }), &cfg(10.0));
        assert!(all_finite(&run));
        strictly_increasing(&run[1..], u).unwrap_or_else(|e| panic!("steer {steer}: u not increasing: {e}"));
        assert!(run[1][u] > 0.0, "steer {steer}: does not start forwards");
        let end = run.last().unwrap();
        // Through the whole standstill band and beyond (at 25° the paper's parallel steer scrubs).
        assert!(end[u] > 3.0, "steer {steer}: only {} m/s after 10 s", end[u]);
        // It turns the way it is steered (right for δf > 0), and not at all when straight.
        let psi = end[ch("psi")];
        if steer == 0.0 {
            assert!(psi.abs() < 1e-12);
        } else {
            assert!(psi * steer > 0.0, "steer {steer}: yawed the wrong way ({psi})");
        }
    }
}

/// How a run that ends at rest behaves around and after its stop.
struct Stop {
    /// First time u < 1 mm/s.
    t_stop: f64,
    /// Whether u decreased at every step until then.
    monotone_until_stop: bool,
    /// Smallest u over the run.
    min_u: f64,
    /// Largest |u| after the stop.
    tail_abs_u: f64,
    /// Largest |X − X(t_stop)| after the stop.
    tail_dx: f64,
    /// |u| at the end.
    end_abs_u: f64,
}

fn stop_of(run: &[Sample]) -> Stop {
    let (u, x) = (ch("u"), ch("x"));
    let i = run.iter().position(|s| s[u] < 1e-3).expect("the car never stopped");
    Stop {
        t_stop: run[i][0],
        monotone_until_stop: run[..=i].windows(2).all(|w| w[1][u] < w[0][u]),
        min_u: run.iter().fold(f64::INFINITY, |m, s| m.min(s[u])),
        tail_abs_u: run[i..].iter().fold(0.0f64, |m, s| m.max(s[u].abs())),
        tail_dx: run[i..].iter().fold(0.0f64, |m, s| m.max((s[x] - run[i][x]).abs())),
        end_abs_u: run.last().unwrap()[u].abs(),
    }
}

fn report(label: &str, st: &Stop) {
    eprintln!(
        "{label}: u < 1 mm/s at t = {:.3} s (monotone until then: {}), min u = {:.2e} m/s, after the stop |u| ≤ {:.2e} m/s and |ΔX| ≤ {:.2e} m, |u| at the end {:.1e}",
        st.t_stop, st.monotone_until_stop, st.min_u, st.tail_abs_u, st.tail_dx, st.end_abs_u
    );
}

#[test]
fn braking_to_a_stop_does_not_reverse_and_stays_stopped() {
    // From 5 m/s at Tbrk = 1000 N·m the car stops in ≈ 1.3 s (B = (2Tbrk + eMg)/R ≈ 7.5 kN).
    // After the stop the sprung mass keeps pitching (undamped in the paper preset) and, through
    // the surge–pitch coupling of §8 (f), rocks the car by a fraction of a millimetre: no
    // friction law that is a continuous function of u can hold u at exactly 0 against that
    // (see the ignored test below). What must hold: u falls monotonically to the stop, the car
    // never runs backwards, and it stays where it stopped.
    for (preset, steer) in [(fourws_core::Preset::Paper, 0.0), (fourws_core::Preset::Paper, 5.0), (fourws_core::Preset::Damped, 0.0)] {
        let p = preset.params();
        let run = run_drive(&p, &State::straight(5.0), &inputs(steer, 0.0, Longitudinal::Brake { torque_nm: 1000.0 }), &cfg(15.0));
        assert!(all_finite(&run));
        let st = stop_of(&run);
        report(&format!("braking from 5 m/s, {preset:?}, steer {steer}°"), &st);
        assert!(st.monotone_until_stop, "{preset:?} steer {steer}: u not monotone before the stop");
        assert!(st.t_stop > 1.0 && st.t_stop < 1.6, "{preset:?} steer {steer}: stopped at {} s", st.t_stop);
        assert!(st.min_u > -5e-3, "{preset:?} steer {steer}: runs backwards at {} m/s", st.min_u);
        assert!(st.tail_abs_u < 5e-3, "{preset:?} steer {steer}: moves again after stopping ({} m/s)", st.tail_abs_u);
        assert!(st.tail_dx < 1e-3, "{preset:?} steer {steer}: moves {} m after stopping", st.tail_dx);
        if preset == fourws_core::Preset::Damped {
            // With the pitch damped the rocking dies out and the car comes to rest.
            assert!(st.end_abs_u < 1e-9, "damped: still moving at {} m/s after 15 s", st.end_abs_u);
        }
    }
}

#[test]
fn coasting_from_3_m_s_stops_and_does_not_reverse() {
    // B = eMg/R ≈ 838 N: a ≈ 0.44 m/s² down to the static-friction band u_fric = 0.1 m/s, then
    // u̇ = −a·u/u_fric: u < 1 mm/s after (3 − u_fric)/a + ln(u_fric/1e-3)·u_fric/a ≈ 7.7 s.
    for preset in [fourws_core::Preset::Paper, fourws_core::Preset::Damped] {
        let p = preset.params();
        let run = run_drive(&p, &State::straight(3.0), &inputs(0.0, 0.0, Longitudinal::Throttle { throttle: 0.0 }), &cfg(20.0));
        assert!(all_finite(&run));
        let st = stop_of(&run);
        report(&format!("coasting from 3 m/s, {preset:?}"), &st);
        assert!(st.monotone_until_stop, "{preset:?}: coasting car speeds up before it stops");
        let m_eff = p.mass_kg() + 4.0 * p.i_wheel_front_kgm2 / p.wheel_radius_m.powi(2);
        let a = p.rr_offset_m * p.mass_kg() * p.gravity_m_s2 / p.wheel_radius_m / m_eff;
        let band = p.standstill_friction_m_s;
        let expected = (3.0 - band) / a + (band / 1e-3).ln() * band / a;
        assert!((st.t_stop - expected).abs() < 0.25, "{preset:?}: stopped at {} s, expected {expected} s", st.t_stop);
        assert!(st.min_u > -2e-3, "{preset:?}: runs backwards at {} m/s", st.min_u);
        assert!(st.tail_abs_u < 5e-3 && st.tail_dx < 1e-3, "{preset:?}: moves after the stop ({} m/s, {} m)", st.tail_abs_u, st.tail_dx);
        if preset == fourws_core::Preset::Damped {
            assert!(st.end_abs_u < 1e-9, "damped: still moving at {} m/s", st.end_abs_u);
        }
    }
}

#[test]
fn braked_or_coasting_car_never_has_negative_speed() {
    // The strict form of MODEL.md §9's "stop and stay stopped": u ≥ 0 at every sample, also
    // from 20 m/s where the stop excites the undamped pitch. A continuous friction law f(u)
    // cannot hold the car against the rocking body (f(0) = 0); the static friction of
    // `dynamics::Resistance::Stick` does.
    for (u0, lon) in [
        (5.0, Longitudinal::Brake { torque_nm: 1000.0 }),
        (20.0, Longitudinal::Brake { torque_nm: 1000.0 }),
        (3.0, Longitudinal::Throttle { throttle: 0.0 }),
    ] {
        let run = run_drive(&Params::paper(), &State::straight(u0), &inputs(0.0, 0.0, lon), &cfg(15.0));
        let st = stop_of(&run);
        assert!(st.min_u >= 0.0, "{lon:?}: u reaches {} m/s", st.min_u);
    }
}

/// Track 10 m/s, then 0 from `t_switch` on.
struct UpAndDown {
    t_switch: f64,
    steer_rad: f64,
}

impl Drive for UpAndDown {
    fn inputs_at(&self, t: f64) -> Inputs {
        let target = if t < self.t_switch { 10.0 } else { 0.0 };
        Inputs { steer_front_rad: self.steer_rad, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Track { target_m_s: target } }
    }
    fn next_kink_after(&self, t: f64) -> Option<f64> {
        (t < self.t_switch).then_some(self.t_switch)
    }
}

#[test]
fn track_mode_from_rest_to_10_m_s_and_back_to_rest() {
    // The default a_drive = 3 m/s² asks for more than the engine gives at full throttle
    // (≈ 2.9 m/s² from rest, MODEL.md §4.15), and the tracker's torque is limited to what
    // the drive line can deliver; 2.5 m/s² keeps the tracker's own ODE exact.
    // The stop floor a_stop (which ends the tracker's endless exponential near rest) is off
    // here too, so the whole run follows the tracker's ODE; `track_mode_stops_in_finite_time`
    // checks it.
    let p = Params { track_accel_max_m_s2: 2.5, track_stop_decel_m_s2: 0.0, ..Params::paper() };
    let u = ch("u");
    for steer in [0.0, 3.0] {
        let drive = UpAndDown { t_switch: 20.0, steer_rad: steer * DEG };
        let run = run_drive(&p, &State::straight(0.0), &drive, &cfg(45.0));
        assert!(all_finite(&run));
        // u̇ = clamp((U_set − u)/τ_u, −a_brake, a_drive) (τ_u = 2 s, a_drive = 2.5 m/s²): 2.5 t up
        // to 5 m/s at t = 2 s, then 10 − 5 e^{−(t − 2)/2}; after the switch the decay
        // u(t1) e^{−(t − t1)/2} from the first sample t1 past it (the RK4 step that ends on the
        // switch already sees the new target in its last stage: an O(dt) offset, not physics).
        assert_eq!((p.track_tau_s, p.track_accel_max_m_s2), (2.0, 2.5));
        let i1 = run.iter().position(|s| s[0] > 20.0 + 1e-9).unwrap();
        let (t1, u1) = (run[i1][0], run[i1][u]);
        let closed = |t: f64| {
            if t <= 2.0 {
                2.5 * t
            } else if t <= 20.0 {
                10.0 - 5.0 * (-(t - 2.0) / 2.0).exp()
            } else {
                u1 * (-(t - t1) / 2.0).exp()
            }
        };
        let worst = run.iter().filter(|s| s[0] < 20.0 - 1e-9 || s[0] >= t1).fold(0.0f64, |m, s| m.max((s[u] - closed(s[0])).abs()));
        assert!(worst < 1e-6, "steer {steer}: u deviates from the tracker's ODE by {worst}");
        assert!((u1 - 10.0).abs() < 1e-2, "steer {steer}: u(20 s) = {u1}");
        let min_u = run.iter().fold(f64::INFINITY, |m, s| m.min(s[u]));
        assert!(min_u >= 0.0, "steer {steer}: u goes negative ({min_u})");
        let end = run.last().unwrap();
        assert!(end[u] < 1e-4 || p.track_stop_decel_m_s2 == 0.0 && end[u] < 1e-3, "steer {steer}: u(45 s) = {}", end[u]);
        if steer != 0.0 {
            assert!(end[ch("psi")] > 0.5, "steer {steer}: the car did not turn");
            // Back at rest: the car does not spin or slide.
            assert!(end[ch("r")].abs() < 1e-4 && end[ch("v")].abs() < 1e-4, "steer {steer}: r, v at rest {} {}", end[ch("r")], end[ch("v")]);
        }
        for s in &run {
            let t = s[0];
            let target = if t < 20.0 { 10.0 } else { 0.0 };
            let want = ((target - s[u]) / p.track_tau_s).clamp(-p.track_decel_max_m_s2, p.track_accel_max_m_s2);
            let ax = s[ch("ax_m_s2")] + s[ch("r")] * s[ch("v")];
            assert!((ax - want).abs() < 1e-9, "steer {steer}, t = {t}: u̇ = {ax}, tracker asks {want}");
        }
    }
}

/// Per-step changes of the state and of the accelerations over a run of `dt`, and the speeds.
fn step_changes<D: Drive>(p: &Params, init: State, drive: &D, dt: f64, duration: f64) -> Vec<(f64, [f64; 15])> {
    let mut s = init;
    let mut prev: Option<([f64; 10], Outputs)> = None;
    let mut out = Vec::new();
    let n = (duration / dt).round() as usize;
    for _ in 0..n {
        let before = s.vector();
        let o = step_with(p, &mut s, drive, dt).unwrap();
        if let Some((pv, po)) = prev {
            let mut d = [0.0; 15];
            for i in 0..10 {
                d[i] = (before[i] - pv[i]).abs();
            }
            for i in 0..5 {
                d[10 + i] = (o.accelerations[i] - po.accelerations[i]).abs();
            }
            out.push((before[3], d));
        }
        prev = Some((before, o));
    }
    out
}

#[test]
fn crossing_the_blend_bands_causes_no_jump() {
    // A jump shows as a per-step change that does not shrink with the step; a continuous
    // signal's per-step change halves when the step halves. Compare dt = 1 ms and 0.5 ms near
    // each band edge (u = 2 m/s and u = 0.1 m/s), going down (braking) and up (throttle).
    let p = Params::paper();
    let cases: [(&str, State, Inputs, f64); 3] = [
        ("braking, 5° steer", State::straight(4.0), inputs(5.0, 0.3, Longitudinal::Brake { torque_nm: 1000.0 }), 2.0),
        ("throttle from rest, 10° steer", State::straight(0.0), inputs(10.0, -0.3, Longitudinal::Throttle { throttle: 0.3 }), 4.0),
        ("track down, 8° steer", State::straight(3.0), inputs(8.0, 0.0, Longitudinal::Track { target_m_s: 0.0 }), 8.0),
    ];
    let names = ["X", "Y", "ψ", "u", "v", "r", "φ", "p", "θ", "q", "u̇", "v̇", "ṙ", "ṗ", "q̇"];
    for (label, init, inp, duration) in cases {
        let coarse = step_changes(&p, init, &inp, 1e-3, duration);
        let fine = step_changes(&p, init, &inp, 5e-4, duration);
        for (lo, hi) in [(1.5, 2.5), (0.05, 0.2)] {
            let band = |v: &[(f64, [f64; 15])]| {
                let mut m = [0.0f64; 15];
                let mut seen = false;
                for (u, d) in v {
                    if *u >= lo && *u <= hi {
                        seen = true;
                        for k in 0..15 {
                            m[k] = m[k].max(d[k]);
                        }
                    }
                }
                seen.then_some(m)
            };
            let (Some(mc), Some(mf)) = (band(&coarse), band(&fine)) else {
                panic!("{label}: the run never passes u ∈ [{lo}, {hi}]");
            };
            for k in 0..15 {
                if mc[k] < 1e-12 {
                    continue;
                }
                let ratio = mf[k] / mc[k];
                assert!(
                    ratio < 0.65,
                    "{label}: per-step change of {} near u ∈ [{lo}, {hi}] does not shrink with the step ({:e} → {:e}): a jump",
                    names[k],
                    mc[k],
                    mf[k]
                );
            }
        }
    }
}

#[test]
fn above_the_blend_speed_the_paper_model_holds_bit_for_bit() {
    let base = Params::paper();
    let variants = [
        Params { standstill_blend_m_s: 0.5, ..base },
        Params { standstill_blend_m_s: 4.9, standstill_friction_m_s: 1.0, ..base },
        Params { standstill_friction_m_s: 0.001, kinematic_relax_s: 3.0, ..base },
    ];
    let mut n = 0;
    for u in [5.0, 8.0, 20.0, 40.0] {
        for steer in [-10.0, 0.0, 3.0] {
            for lon in [
                Longitudinal::Hold,
                Longitudinal::Throttle { throttle: 0.4 },
                Longitudinal::Brake { torque_nm: 800.0 },
                Longitudinal::Track { target_m_s: 0.0 },
            ] {
                let s = [0.0, 0.0, 0.1, u, 0.2, -0.1, 0.01, 0.02, -0.003, 0.01];
                let inp = inputs(steer, 0.4, lon);
                let reference = evaluate(&base, 0.0, &s, &inp).unwrap();
                assert_eq!(reference.outputs.dynamic_weight, 1.0);
                for v in &variants {
                    let e = evaluate(v, 0.0, &s, &inp).unwrap();
                    assert_eq!(e.derivative.map(f64::to_bits), reference.derivative.map(f64::to_bits), "u {u} steer {steer} {lon:?}");
                    n += 1;
                }
            }
        }
    }
    assert_eq!(n, 4 * 3 * 4 * 3);
    // A whole manoeuvre at 10 m/s: the same digest whatever the (inactive) standstill settings.
    let drive = Scenario::new(ScenarioKind::Saw).drive(inputs(0.0, 0.3, Longitudinal::Hold));
    let digest = |p: &Params| {
        fourws_core::digest::state_digest(&fourws_core::run(p, &State::straight(10.0), &drive, &cfg(5.0), |_| {}).unwrap().final_state)
    };
    let d0 = digest(&base);
    for v in &variants {
        assert_eq!(digest(v), d0);
    }
}

#[test]
fn speed_and_steer_sweep_stays_finite() {
    let p = Params::paper();
    let mut runs = 0;
    for u0 in [0.0, 0.05, 0.1, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 40.0, 60.0] {
        for steer in [0.0, 5.0, -20.0, 40.0] {
            for (kl, lon) in [
                (0.0, Longitudinal::Hold),
                (-1.0, Longitudinal::Throttle { throttle: 1.0 }),
                (1.0, Longitudinal::Brake { torque_nm: 2000.0 }),
                (0.3, Longitudinal::Track { target_m_s: 30.0 }),
            ] {
                let sc = Scenario::new(ScenarioKind::Ramp).with_amplitude_deg(steer);
                let mut samples = Vec::new();
                let res = fourws_core::run(&p, &State::straight(u0), &sc.drive(inputs(0.0, kl, lon)), &cfg(2.0), |s| samples.push(*s));
                assert!(res.is_ok(), "u0 {u0} steer {steer} Kl {kl} {lon:?}: {}", res.unwrap_err());
                assert!(all_finite(&samples), "u0 {u0} steer {steer} Kl {kl} {lon:?}: non-finite sample");
                runs += 1;
            }
        }
    }
    assert_eq!(runs, 13 * 4 * 4);
}

#[test]
fn track_mode_stops_in_finite_time() {
    // Target 0 from 10 m/s: the tracker's u̇ = −u/τ_u alone would still creep at 1 cm/s after
    // 14 s; with the stop floor (a_stop = 0.5 m/s² down to u_fric = 0.1 m/s, then ∝ u) the car
    // is at rest (u < 1 mm/s) after ≈ 2·ln(10) + (1 − 0.1)/0.5 + ln(100)·0.1/0.5 ≈ 7.3 s.
    let p = Params::paper();
    let u = ch("u");
    for steer in [0.0, 3.0] {
        let lon = Longitudinal::Track { target_m_s: 0.0 };
        let run = run_drive(&p, &State::straight(10.0), &inputs(steer * DEG, 0.0, lon), &cfg(15.0));
        assert!(all_finite(&run));
        assert!(run.windows(2).all(|w| w[1][u] <= w[0][u]), "steer {steer}: u not monotone while stopping");
        let t_stop = run.iter().find(|s| s[u] < 1e-3).map(|s| s[0]).expect("never stopped");
        assert!((t_stop - 7.3).abs() < 0.4, "steer {steer}: at rest at {t_stop} s");
        assert!(run.iter().all(|s| s[u] >= 0.0), "steer {steer}: u went negative");
        assert!(run.last().unwrap()[u] < 1e-9, "steer {steer}: still moving at the end");
    }
}

#[test]
fn a_tracker_stopping_the_car_never_drives_it_against_its_rolling_resistance() {
    // Regression: target 0 left the drive pushing the stopped car with 100–150 N·m for ever, to
    // keep the asked u̇ ≈ 0 against a rolling resistance taken as full (Coulomb) at u = 1e-50 m/s.
    // In the friction band the tracker now lets go and the resistance holds the car; above the
    // band and at its edge the tracker's u̇ and torque are unchanged.
    let p = Params::paper();
    let (u, torque, ax) = (ch("u"), ch("drive_torque_nm"), ch("ax_m_s2"));
    for steer in [0.0, 3.0] {
        let lon = Longitudinal::Track { target_m_s: 0.0 };
        let run = run_drive(&p, &State::straight(10.0), &inputs(steer * DEG, 0.0, lon), &cfg(30.0));
        assert!(all_finite(&run));
        let in_band: Vec<_> = run.iter().filter(|s| s[u] < p.standstill_friction_m_s).collect();
        assert!(in_band.len() > 10_000, "steer {steer}: the car reaches the band early");
        let worst = in_band.iter().fold(0.0f64, |m, s| m.max(s[torque]));
        assert!(worst <= 0.0, "steer {steer}: the tracker drives the stopping car with {worst} N·m");
        // The asked u̇ is still what the car does: −a_stop·u/u_fric in the band.
        for s in &in_band {
            let want = -p.track_stop_decel_m_s2 * s[u] / p.standstill_friction_m_s;
            let got = s[ax] + s[ch("r")] * s[ch("v")];
            assert!((got - want).abs() <= 1e-9 * p.track_stop_decel_m_s2, "steer {steer}, t = {}: u̇ = {got}, asked {want}", s[0]);
        }
        assert_eq!(run.last().unwrap()[torque], 0.0, "steer {steer}: at rest the drive is off");
    }
}
