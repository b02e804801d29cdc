//! Regression: a run that blows up was reported as a singular system.
//!
//! When RK4 diverges (a step far too large for the vehicle's fastest mode), an intermediate
//! stage of the failing step already holds ±∞ or NaN. `evaluate` took sines of it, built a NaN
//! matrix, and the solver's pivot check returned `Error::Singular` ("check the masses and
//! inertias") before the step could report the non-finite state. Fixed in `dynamics::evaluate`:
//! when the solve fails and the state is not finite, the error is `Error::NonFinite` naming
//! the first non-finite state; a genuinely singular system is still `Error::Singular`.

use fourws_core::error::Error;
use fourws_core::{evaluate, run, Inputs, Method, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State};

#[test]
fn evaluate_names_a_non_finite_state() {
    let p = Params::paper();
    for (i, name) in ["psi_rad", "v_m_s", "phi_rad", "theta_rad"].into_iter().enumerate() {
        let mut s = State::straight(20.0).vector();
        s[[2, 4, 6, 8][i]] = if i % 2 == 0 { f64::NAN } else { f64::INFINITY };
        match evaluate(&p, 1.5, &s, &Inputs::default()) {
            // Either the solve notices (and says which state), or the derivative carries the
            // non-finite value on to the step's own check; never "singular".
            Err(e) => assert_eq!(e, Error::NonFinite { t_s: 1.5, state: name }),
            Ok(ev) => assert!(ev.derivative.iter().any(|x| !x.is_finite()), "{name}: a non-finite state gave a finite derivative"),
        }
    }
    // NaN roll and pitch make the matrix NaN: this is the path that used to say "singular".
    let mut s = State::straight(20.0).vector();
    s[6] = f64::NAN;
    s[8] = f64::NAN;
    assert_eq!(evaluate(&p, 0.0, &s, &Inputs::default()).unwrap_err(), Error::NonFinite { t_s: 0.0, state: "phi_rad" });
}

#[test]
fn a_diverging_run_ends_with_non_finite() {
    // Feather-light, stiff-tyred car (all values inside their ranges) at the largest step.
    let mut p = Params::paper();
    p.mass_unsprung_kg = 20.0;
    p.mass_sprung_kg = 50.0;
    p.iz_kgm2 = 50.0;
    p.c1_front_n_per_rad = 1.0e6;
    p.c1_rear_n_per_rad = 1.0e6;
    let drive = Scenario::new(ScenarioKind::Step).drive(Inputs { rear_steer: RearSteer::Ratio(0.3), ..Inputs::default() });
    for dt in [0.05, 0.04, 0.03] {
        let cfg = RunConfig { duration_s: 100.0, dt_s: dt, method: Method::Rk4, every: 1 };
        let err = run(&p, &State::straight(30.0), &drive, &cfg, |_| {}).unwrap_err();
        assert!(matches!(err, Error::NonFinite { .. }), "dt {dt}: {err:?}");
    }
}
