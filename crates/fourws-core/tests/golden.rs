//! Guards determinism: the golden run (`fourws_core::digest::golden_run_digest`: saw,
//! A = 2°, Kl = +0.3, 20 m/s, hold, 3 s of RK4 at 1 ms, paper preset) must end in a state whose
//! bits hash to the recorded `GOLDEN_DIGEST` (tests/golden_value.rs, shared with the wasm
//! tests, which check the same number on wasm32).

include!("golden_value.rs");

#[test]
fn golden_run_digest_is_unchanged() {
    let got = fourws_core::digest::golden_run_digest();
    assert_eq!(
        got, GOLDEN_DIGEST,
        "the golden run's final state changed bit for bit (got {got:#018x}, recorded {GOLDEN_DIGEST:#018x}). \
         Any change to the equations, the parameters, the scenario definitions, the integrator or even the \
         order of floating-point operations does this. If the change is deliberate (and the physics tests \
         still pass), record the new value in crates/fourws-core/tests/golden_value.rs and say why in the commit."
    );
}

#[test]
fn golden_run_is_reproducible_and_sensitive() {
    use fourws_core::digest::state_digest;
    use fourws_core::{run, Inputs, Longitudinal, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State};
    // The digest is that of the documented run...
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    let drive = Scenario::new(ScenarioKind::Saw).with_amplitude_deg(2.0).drive(base);
    let cfg = RunConfig { duration_s: 3.0, ..RunConfig::default() };
    let fin = run(&Params::paper(), &State::straight(20.0), &drive, &cfg, |_| {}).unwrap().final_state;
    assert_eq!(state_digest(&fin), fourws_core::digest::golden_run_digest());
    assert_eq!(fourws_core::digest::golden_run_digest(), fourws_core::digest::golden_run_digest());
    // ...and one ulp in one state changes it.
    let mut nudged = fin;
    nudged.phi_rad = nudged.phi_rad.next_up();
    assert_ne!(state_digest(&nudged), state_digest(&fin));
    // The golden run is a real manoeuvre, not a trivial state.
    assert!(fin.r_rad_s.abs() > 1e-4 && fin.y_m.abs() > 0.1 && fin.t_s == 3.0);
}
