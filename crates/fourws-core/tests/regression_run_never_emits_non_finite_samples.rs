//! Guards `run`'s promise that a run either completes with finite samples or stops with
//! `Error::NonFinite` naming the time. Found by tests/prop_never_panics.rs: the last sample of
//! a run is evaluated at the final state without a check, so a run that is blowing up but whose
//! state is still finite at its last step returned `Ok` and emitted NaN accelerations, forces
//! and drive torque (the CLI then printed NaN and exited 0). Reproducer: the standstill
//! relaxation made too stiff for the step (kinematic_relax_s = 5 ms, dt = 20 ms), from 0.5 m/s,
//! δf = 2°, Kl = 0.3, hold mode, for 0.34 s; and the case the fuzzer found (a finite but
//! absurd initial yaw rate, track mode).

use fourws_core::error::Error;
use fourws_core::{run, Inputs, Longitudinal, Method, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State, CHANNELS};

/// Every sample finite except the radius, which may be ±∞; `Err` names the first bad channel.
fn check(label: &str, p: &Params, init: &State, sc: &Scenario, base: Inputs, cfg: &RunConfig) -> Result<(), String> {
    let radius = fourws_core::channels::index_of("radius_m").unwrap();
    let mut bad: Option<String> = None;
    let result = run(p, init, &sc.drive(base), cfg, |s| {
        if bad.is_none() {
            if let Some((i, x)) = s.iter().enumerate().find(|(i, x)| !(x.is_finite() || (*i == radius && x.is_infinite()))) {
                bad = Some(format!("{} = {x} at t = {} s", CHANNELS[i].name, s[0]));
            }
        }
    });
    match (result, bad) {
        (_, Some(b)) => Err(format!("{label}: emitted a non-finite sample ({b})")),
        (Ok(_), None) => Ok(()),
        (Err(Error::NonFinite { t_s, .. }), None) => {
            eprintln!("{label}: stopped with NonFinite at t = {t_s} s");
            Ok(())
        }
        (Err(e), None) => Err(format!("{label}: unexpected error {e}")),
    }
}

#[test]
fn a_run_that_blows_up_at_its_last_step_reports_it_instead_of_emitting_nan() {
    let mut failures = Vec::new();
    let stiff = Params { kinematic_relax_s: 0.005, ..Params::paper() };
    let sc = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(2.0);
    let hold = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    for steps in [15u32, 16, 17, 18] {
        let cfg = RunConfig { duration_s: f64::from(steps) * 0.02, dt_s: 0.02, ..RunConfig::default() };
        if let Err(m) = check(&format!("stiff relaxation, {steps} steps of 20 ms"), &stiff, &State::straight(0.5), &sc, hold, &cfg) {
            failures.push(m);
        }
    }
    // Adaptive runs evaluate every emitted sample the same unchecked way.
    let cfg = RunConfig { duration_s: 0.34, dt_s: 0.02, method: Method::Dopri5 { rtol: 1.0, atol: 1.0 }, every: 1 };
    if let Err(m) = check("stiff relaxation, dopri5 at rtol = atol = 1", &stiff, &State::straight(0.5), &sc, hold, &cfg) {
        failures.push(m);
    }
    let spinning = State { r_rad_s: -9225.845657154927, ..State::straight(0.0) };
    let sc = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(12.487797654366341);
    let track = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Track { target_m_s: 0.0 } };
    let cfg = RunConfig { duration_s: 0.17436248764111073, dt_s: 0.02906041460685179, ..RunConfig::default() };
    // The fuzzer's state is now refused before the first step: no car yaws at 9226 rad/s.
    let e = run(&Params::paper(), &spinning, &sc.drive(track), &cfg, |_| {}).unwrap_err();
    assert!(matches!(e, Error::InputOutOfRange { name: "initial r_rad_s", .. }), "{e:?}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
