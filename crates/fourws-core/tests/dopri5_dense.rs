//! Guards the dense output of Dormand–Prince 5(4) (Hairer, Nørsett & Wanner II.6, `dopri5.f`
//! `CONTD5`): between the steps the continuous extension must follow analytic solutions to the
//! tolerance asked for, converge with order ≥ 4 when the steps shrink, and meet the steps' own
//! end values; `run_dense` must sample the same times as `run` and agree with it.

mod common;

use common::analytic::{ExpSin, Oscillator};
use common::ch;
use fourws_core::error::Error;
use fourws_core::integrate::System;
use fourws_core::{run, run_dense, Dopri5, Method, Params, RunConfig, Sample, Scenario, ScenarioKind, State};
use fourws_core::{Inputs, Longitudinal, RearSteer};

/// Integrates to `t_end` and returns the worst error of the interpolant at 7 interior points of
/// every step, and the number of steps.
fn worst_dense_error<const N: usize, S: System<N>>(
    sys: &mut S,
    dp: &mut Dopri5<N>,
    y0: [f64; N],
    t_end: f64,
    exact: impl Fn(f64) -> [f64; N],
) -> (f64, u64) {
    let mut y = y0;
    let mut t = 0.0;
    let mut worst = 0.0f64;
    let mut out = [0.0; N];
    while t < t_end {
        t = dp.step(sys, t, &mut y, t_end).unwrap();
        let (t0, t1) = dp.last_step().expect("a step was taken");
        assert_eq!(t1, t, "last_step ends where the step did");
        for j in 1..8 {
            let ti = t0 + (t1 - t0) * j as f64 / 8.0;
            dp.dense_output(ti, &mut out);
            let ex = exact(ti);
            for i in 0..N {
                worst = worst.max((out[i] - ex[i]).abs());
            }
        }
        // At the step's ends the interpolant is the step's own values.
        dp.dense_output(t1, &mut out);
        for i in 0..N {
            assert!((out[i] - y[i]).abs() <= 1e-14 * y[i].abs().max(1.0), "θ = 1: {} vs {}", out[i], y[i]);
        }
    }
    (worst, dp.stats().accepted)
}

#[test]
fn dense_output_follows_analytic_solutions_within_the_tolerance() {
    let omega = 1.7;
    for tol in [1e-5, 1e-7, 1e-9] {
        let mut dp = Dopri5::<2>::new(tol, tol);
        let (err, steps) = worst_dense_error(&mut Oscillator { omega }, &mut dp, [1.0, 0.0], 10.0, |t| {
            [(omega * t).cos(), -omega * (omega * t).sin()]
        });
        eprintln!("oscillator tol {tol:e}: worst interpolated error {err:.3e} over {steps} steps");
        assert!(err < 50.0 * tol, "oscillator, tol {tol:e}: interpolated error {err:e}");

        let mut dp = Dopri5::<1>::new(tol, tol);
        let (err, steps) = worst_dense_error(&mut ExpSin, &mut dp, [1.0], 10.0, |t| [t.sin().exp()]);
        eprintln!("exp(sin t) tol {tol:e}: worst interpolated error {err:.3e} over {steps} steps");
        assert!(err < 50.0 * tol, "exp(sin t), tol {tol:e}: interpolated error {err:e}");
    }
}

#[test]
fn dense_output_converges_with_order_at_least_four() {
    // Tolerance out of the way, the step pinned by h_max: the error between the steps then
    // shows the order of the continuous extension.
    let omega = 1.3;
    let hs = [0.2, 0.1, 0.05, 0.025];
    let errs = hs.map(|h| {
        let mut dp = Dopri5::<2>::new(1.0, 1.0);
        dp.h_max = h;
        let (err, steps) = worst_dense_error(&mut Oscillator { omega }, &mut dp, [1.0, 0.0], 8.0, |t| {
            [(omega * t).cos(), -omega * (omega * t).sin()]
        });
        assert!(steps as f64 >= (8.0 / h).floor(), "h_max = {h}: only {steps} steps");
        err
    });
    let orders: Vec<f64> = errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!("dense output errors {errs:?}, observed orders {orders:.3?}");
    for o in orders {
        assert!(o >= 3.8, "observed order {o} (errors {errs:?})");
    }
}

#[test]
fn no_dense_output_before_the_first_step() {
    let dp = Dopri5::<2>::new(1e-6, 1e-6);
    assert_eq!(dp.last_step(), None);
    let mut out = [1.0; 2];
    dp.dense_output(0.5, &mut out);
    assert_eq!(out, [0.0; 2]);
}

fn collect<F: FnOnce(&mut dyn FnMut(&Sample))>(f: F) -> Vec<Sample> {
    let mut v = Vec::new();
    f(&mut |s: &Sample| v.push(*s));
    v
}

#[test]
fn run_dense_keeps_the_samples_run_keeps_and_agrees_with_it() {
    let p = Params::paper();
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Track { target_m_s: 15.0 } };
    let drive = Scenario::new(ScenarioKind::Saw).with_amplitude_deg(3.0).drive(base);
    let r = ch("r");
    for (duration_s, dt_s, every) in [(4.0, 1e-3, 10), (4.0, 1e-3, 7), (2.5, 2e-3, 1), (0.0, 1e-3, 1)] {
        let cfg = RunConfig { duration_s, dt_s, method: Method::Rk4, every };
        let a = collect(|e| {
            run(&p, &State::straight(20.0), &drive, &cfg, e).unwrap();
        });
        let mut summary = None;
        let b = collect(|e| {
            summary = Some(run_dense(&p, &State::straight(20.0), &drive, &cfg, 1e-9, 1e-9, e).unwrap());
        });
        assert_eq!(a.len(), b.len(), "{cfg:?}: sample count");
        for (x, y) in a.iter().zip(&b) {
            assert_eq!(x[0], y[0], "{cfg:?}: sample times");
        }
        let rmax = a.iter().map(|s| s[r].abs()).fold(0.0, f64::max).max(1e-3);
        let worst = a.iter().zip(&b).map(|(x, y)| (x[r] - y[r]).abs()).fold(0.0, f64::max) / rmax;
        assert!(worst < 1e-6, "{cfg:?}: r differs by {worst:e} of its peak");
        let s = summary.unwrap();
        assert_eq!(s.steps, cfg.steps());
        assert!((s.final_state.t_s - duration_s).abs() < 1e-12);
    }
}

#[test]
fn run_dense_refuses_what_run_refuses() {
    let p = Params::paper();
    let drive = Scenario::new(ScenarioKind::Ramp).drive(Inputs::default());
    let bad = RunConfig { dt_s: 0.0, ..RunConfig::default() };
    assert!(run_dense(&p, &State::straight(20.0), &drive, &bad, 1e-8, 1e-8, |_| {}).is_err());
    assert!(run_dense(&p, &State::straight(20.0), &drive, &RunConfig::default(), 0.0, 1e-8, |_| {}).is_err());
    let mut nan = State::straight(20.0);
    nan.r_rad_s = f64::NAN;
    assert!(matches!(
        run_dense(&p, &nan, &drive, &RunConfig::default(), 1e-8, 1e-8, |_| {}),
        Err(Error::NonFinite { .. })
    ));
}
