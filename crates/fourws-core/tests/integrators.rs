//! Guards the integrators of MODEL.md §7: classical RK4 must converge with order 4 (on
//! analytic ODEs and on the full vehicle model), Dormand–Prince 5(4) must meet its tolerance
//! against analytic solutions and land exactly on the requested end time, RK4 at 1 ms must
//! match the Dormand–Prince reference (rtol = atol = 1e-9) on the saw case to ≲ 1e-6, and
//! Dormand–Prince must stop on every kink of a piecewise-linear input (a test that fails if
//! `next_kink_after` is ignored).

mod common;

use common::analytic::{ExpSin, Oscillator};
use common::{ch, run_drive, scenario};
use fourws_core::error::Error;
use fourws_core::integrate::System;
use fourws_core::run::VehicleSystem;
use fourws_core::scenario::{Drive, ScenarioDrive};
use fourws_core::{Dopri5, Inputs, Longitudinal, Method, Params, RearSteer, Rk4, RunConfig, Sample, Scenario, ScenarioKind, State};

fn rk4_error_oscillator(h: f64, t_end: f64) -> f64 {
    let omega = 1.3;
    let mut sys = Oscillator { omega };
    let mut y = [1.0, 0.0];
    let mut rk = Rk4::default();
    let n = (t_end / h).round() as usize;
    let mut worst = 0.0f64;
    for i in 0..n {
        rk.step(&mut sys, i as f64 * h, &mut y, h).unwrap();
        let t = (i + 1) as f64 * h;
        worst = worst.max(((y[0] - (omega * t).cos()).powi(2) + (y[1] + omega * (omega * t).sin()).powi(2)).sqrt());
    }
    worst
}

fn rk4_error_expsin(h: f64, t_end: f64) -> f64 {
    let mut y = [1.0];
    let mut rk = Rk4::default();
    let n = (t_end / h).round() as usize;
    let mut worst = 0.0f64;
    for i in 0..n {
        rk.step(&mut ExpSin, i as f64 * h, &mut y, h).unwrap();
        worst = worst.max((y[0] - ((i + 1) as f64 * h).sin().exp()).abs());
    }
    worst
}

fn observed_orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn rk4_has_order_four_on_analytic_odes() {
    let hs = [0.1, 0.05, 0.025, 0.0125];
    for (name, errs) in [
        ("oscillator", hs.map(|h| rk4_error_oscillator(h, 10.0))),
        ("exp(sin t)", hs.map(|h| rk4_error_expsin(h, 10.0))),
    ] {
        let orders = observed_orders(&errs);
        eprintln!("RK4 {name}: errors {errs:?}, observed orders {orders:.3?}");
        for o in orders {
            assert!((3.8..=4.2).contains(&o), "RK4 {name}: observed order {o} (errors {errs:?})");
        }
    }
}

#[test]
fn dopri5_meets_its_tolerance_and_lands_on_the_end_time() {
    let t_end = 10.0;
    let mut prev = f64::INFINITY;
    for tol in [1e-4, 1e-6, 1e-8, 1e-10] {
        // Oscillator
        let omega = 1.3;
        let mut dp = Dopri5::<2>::new(tol, tol);
        dp.h_max = t_end;
        let (mut t, mut y) = (0.0, [1.0, 0.0]);
        let mut sys = Oscillator { omega };
        while t < t_end {
            let t_new = dp.step(&mut sys, t, &mut y, t_end).unwrap();
            assert!(t_new > t && t_new <= t_end, "step went from {t} to {t_new}");
            t = t_new;
        }
        assert_eq!(t, t_end, "Dormand–Prince must land exactly on t_end");
        let err = ((y[0] - (omega * t).cos()).powi(2) + (y[1] + omega * (omega * t).sin()).powi(2)).sqrt();
        // exp(sin t) through advance_to
        let mut dp1 = Dopri5::<1>::new(tol, tol);
        dp1.h_max = t_end;
        let (mut t1, mut y1) = (0.0, [1.0]);
        dp1.advance_to(&mut ExpSin, &mut t1, &mut y1, t_end).unwrap();
        assert_eq!(t1, t_end);
        let err1 = (y1[0] - t_end.sin().exp()).abs();
        let st = dp.stats();
        eprintln!("Dopri5 tol {tol:.0e}: oscillator error {err:.2e} ({} steps, {} rejected), exp(sin t) error {err1:.2e}", st.accepted, st.rejected);
        // Global error of the order of the tolerance (a few tens of steps' local errors).
        assert!(err < 100.0 * tol && err1 < 100.0 * tol, "tol {tol}: errors {err}, {err1}");
        // and it shrinks with the tolerance (about ∝ tol for error-per-step control).
        assert!(err < prev / 30.0, "tol {tol}: error {err} did not shrink from {prev}");
        prev = err;
    }
}

/// The vehicle at 20 m/s, Kl = 0.3, hold or throttle, front steer from `sc`.
fn vehicle_drive(sc: Scenario, lon: Longitudinal) -> ScenarioDrive {
    sc.drive(Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: lon })
}

fn final_state(drive: &ScenarioDrive, dt: f64, duration: f64) -> [f64; 10] {
    let cfg = RunConfig { duration_s: duration, dt_s: dt, method: Method::Rk4, every: 1_000_000 };
    let mut last = None;
    let summary = fourws_core::run(&Params::paper(), &State::straight(20.0), drive, &cfg, |s| last = Some(*s)).unwrap();
    assert!((summary.final_state.t_s - duration).abs() < 1e-12);
    summary.final_state.vector()
}

#[test]
fn rk4_self_convergence_on_the_full_vehicle_model() {
    let mut sine = Scenario::new(ScenarioKind::Sine).with_amplitude_deg(3.0);
    sine.t0_s = 0.0; // smooth from the start: no kink inside the run
    sine.frequency_hz = 0.7;
    for lon in [Longitudinal::Hold, Longitudinal::Throttle { throttle: 0.6 }] {
        let drive = vehicle_drive(sine, lon);
        let dts = [0.008, 0.004, 0.002, 0.001];
        let finals: Vec<[f64; 10]> = dts.iter().map(|&dt| final_state(&drive, dt, 4.0)).collect();
        // Differences of successive refinements, per state scaled by that state's size.
        let scales: Vec<f64> = (0..10).map(|i| finals[3][i].abs().max(1e-3)).collect();
        let diffs: Vec<f64> = finals
            .windows(2)
            .map(|w| (0..10).map(|i| (w[0][i] - w[1][i]).abs() / scales[i]).fold(0.0, f64::max))
            .collect();
        let orders = observed_orders(&diffs);
        eprintln!("RK4 vehicle {lon:?}: successive differences {diffs:?}, observed orders {orders:.3?}");
        for o in &orders {
            assert!((3.8..=4.2).contains(o), "{lon:?}: observed order {o} ({diffs:?})");
        }
    }
}

fn rel_max_diff(a: &[Sample], b: &[Sample], c: usize) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, s| m.max(s[c].abs()));
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| {
        assert!((x[0] - y[0]).abs() < 1e-9, "sample times differ: {} vs {}", x[0], y[0]);
        m.max((x[c] - y[c]).abs())
    }) / scale
}

#[test]
fn rk4_at_1ms_matches_the_dormand_prince_reference_on_the_saw() {
    let p = Params::paper();
    let drive = vehicle_drive(scenario(ScenarioKind::Saw, 2.0), Longitudinal::Hold);
    let init = State::straight(20.0);
    let rk = run_drive(&p, &init, &drive, &RunConfig { duration_s: 6.0, dt_s: 1e-3, method: Method::Rk4, every: 10 });
    let dp = run_drive(
        &p,
        &init,
        &drive,
        &RunConfig { duration_s: 6.0, dt_s: 1e-2, method: Method::Dopri5 { rtol: 1e-9, atol: 1e-9 }, every: 1 },
    );
    for name in ["r", "v", "psi", "y", "phi"] {
        let d = rel_max_diff(&rk, &dp, ch(name));
        eprintln!("RK4 1 ms vs Dopri5 1e-9, saw 20 m/s Kl 0.3: {name} relative max difference {d:.2e}");
        assert!(d < 1e-6, "{name}: RK4 at 1 ms differs from the reference by {d:e} (relative)");
    }
}

/// A system that records the times at which it is evaluated.
struct Recording<'a, D: Drive> {
    inner: VehicleSystem<'a, D>,
    times: Vec<f64>,
}

impl<D: Drive> System<10> for Recording<'_, D> {
    fn derivative(&mut self, t: f64, y: &[f64; 10], dy: &mut [f64; 10]) -> Result<(), Error> {
        self.times.push(t);
        self.inner.derivative(t, y, dy)
    }
    fn next_kink_after(&self, t: f64) -> Option<f64> {
        self.inner.next_kink_after(t)
    }
}

#[test]
fn dopri5_steps_end_on_every_kink_and_never_straddle_one() {
    let p = Params::paper();
    for kind in [ScenarioKind::Saw, ScenarioKind::HalfSaw, ScenarioKind::Ramp] {
        let sc = scenario(kind, 2.0);
        let drive = vehicle_drive(sc, Longitudinal::Hold);
        let mut sys = Recording { inner: VehicleSystem { params: &p, drive: &drive }, times: Vec::new() };
        let mut dp = Dopri5::<10>::new(1e-6, 1e-6);
        let mut y = State::straight(20.0).vector();
        let mut t = 0.0;
        let mut ends = vec![0.0];
        let mut kinks = Vec::new();
        let mut k = sc.next_kink_after(0.0);
        while let Some(kt) = k {
            kinks.push(kt);
            k = sc.next_kink_after(kt);
        }
        assert!(kinks.len() >= 2, "{kind:?} reports kinks {kinks:?}");
        while t < 4.0 {
            sys.times.clear();
            let t_new = dp.step(&mut sys, t, &mut y, 4.0).unwrap();
            // Every stage of this step (rejected trials included) lies after t and sees only the
            // linear piece of δf that starts at t: no stage at or beyond the next kink.
            assert!(t_new > t);
            for &ts in &sys.times {
                assert!(ts >= t, "{kind:?}: stage at {ts} before the step start {t}");
                for &kt in &kinks {
                    assert!(!(kt > t && kt <= ts), "{kind:?}: stage at {ts} crosses the kink at {kt} (step from {t})");
                }
            }
            t = t_new;
            ends.push(t);
        }
        for kt in &kinks {
            assert!(ends.contains(kt), "{kind:?}: no step ends exactly on the kink at {kt} s");
        }
    }
}

/// The saw without its kink list: what an integrator that ignored `next_kink_after` would see.
struct HiddenKinks(ScenarioDrive<'static>);

impl Drive for HiddenKinks {
    fn inputs_at(&self, t_s: f64) -> Inputs {
        self.0.inputs_at(t_s)
    }
}

/// Integrates the vehicle over [0, t_end] with free adaptive steps (no output grid).
fn dopri5_free<D: Drive>(drive: &D, tol: f64, t_end: f64) -> ([f64; 10], fourws_core::integrate::Dopri5Stats) {
    let p = Params::paper();
    let mut sys = VehicleSystem { params: &p, drive };
    let mut dp = Dopri5::<10>::new(tol, tol);
    dp.h_max = 1.0;
    let (mut t, mut y) = (0.0, State::straight(20.0).vector());
    dp.advance_to(&mut sys, &mut t, &mut y, t_end).unwrap();
    (y, dp.stats())
}

#[test]
fn stopping_on_kinks_makes_dopri5_accurate_and_cheap() {
    // Piecewise-linear δf at a moderate tolerance, against a tight reference: with the kinks,
    // each step sees a smooth right-hand side; without them, a step that straddles a kink is
    // only second-order accurate and the controller must reject its way through.
    let drive = vehicle_drive(scenario(ScenarioKind::Saw, 2.0), Longitudinal::Hold);
    let t_end = 3.0;
    let (reference, _) = dopri5_free(&drive, 1e-12, t_end);
    let (with, st_with) = dopri5_free(&drive, 1e-7, t_end);
    let (without, st_without) = dopri5_free(&HiddenKinks(drive), 1e-7, t_end);
    let err = |y: &[f64; 10]| (0..10).map(|i| (y[i] - reference[i]).abs() / reference[i].abs().max(1e-3)).fold(0.0, f64::max);
    let (e_with, e_without) = (err(&with), err(&without));
    eprintln!(
        "Dopri5 1e-7 on the saw, t = 0–{t_end} s: error {e_with:.2e} with kinks ({} steps, {} rejected), {e_without:.2e} without ({} steps, {} rejected)",
        st_with.accepted, st_with.rejected, st_without.accepted, st_without.rejected
    );
    assert!(st_with.rejected < st_without.rejected, "kink stops should save rejected steps");
    assert!(e_with < e_without, "kink stops should not be less accurate");
}

/// y' = |t − 1.3|: a kink at 1.3 s, reported or not.
struct Corner {
    report: bool,
}

impl System<1> for Corner {
    fn derivative(&mut self, t: f64, _y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), Error> {
        dy[0] = (t - 1.3).abs();
        Ok(())
    }
    fn next_kink_after(&self, t: f64) -> Option<f64> {
        (self.report && t < 1.3).then_some(1.3)
    }
}

#[test]
fn dopri5_integrates_a_piecewise_linear_rate_exactly_when_told_its_kink() {
    // The quadrature of Dormand–Prince is exact for polynomials of degree ≤ 4: on each linear
    // piece the result is exact to round-off, but a step across the corner is not.
    let exact = 0.5 * 1.3f64.powi(2) + 0.5 * 1.7f64.powi(2);
    let mut errors = [0.0; 2];
    for (k, report) in [true, false].into_iter().enumerate() {
        let mut dp = Dopri5::<1>::new(1e-6, 1e-6);
        let (mut t, mut y) = (0.0, [0.0]);
        dp.advance_to(&mut Corner { report }, &mut t, &mut y, 3.0).unwrap();
        assert_eq!(t, 3.0);
        errors[k] = (y[0] - exact).abs();
    }
    eprintln!("Dopri5 on y' = |t − 1.3|: error {:.1e} with the kink, {:.1e} without", errors[0], errors[1]);
    assert!(errors[0] < 1e-13, "with the kink reported the integral must be exact to round-off: {}", errors[0]);
    assert!(errors[1] > 1e3 * errors[0].max(1e-16), "ignoring the kink should cost accuracy");
}

/// y' = −2√y, y(0) = 1: y = (1 − t)², which reaches 0 at t = 1. The derivative refuses y < 0
/// (as the vehicle model refuses a non-finite or singular state), and a long trial step near
/// the end puts its later stages below 0.
struct SqrtDecay {
    refused: u32,
}

impl System<1> for SqrtDecay {
    fn derivative(&mut self, t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), Error> {
        if y[0].is_nan() || y[0] < 0.0 {
            self.refused += 1;
            return Err(Error::NonFinite { t_s: t, state: "y" });
        }
        dy[0] = -2.0 * y[0].sqrt();
        Ok(())
    }
}

#[test]
fn regression_dopri5_rejects_a_trial_step_whose_stage_fails_instead_of_ending_the_run() {
    const T_END: f64 = 0.999;
    let mut dp = Dopri5::<1>::new(1e-3, 1e-6);
    dp.h_max = 0.5;
    let mut sys = SqrtDecay { refused: 0 };
    let (mut t, mut y) = (0.0, [1.0]);
    dp.advance_to(&mut sys, &mut t, &mut y, T_END).expect("the exact solution never leaves y ≥ 0");
    assert_eq!(t, T_END);
    let exact = (1.0f64 - T_END).powi(2);
    assert!((y[0] - exact).abs() < 1e-4, "y({T_END}) = {} against {exact}", y[0]);
    assert!(sys.refused > 0, "no trial stage went below 0: the test does not exercise the retry");
}
