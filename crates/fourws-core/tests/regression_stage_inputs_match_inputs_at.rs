//! Regression guard for the inputs the integrators' stages see.
//!
//! A stage asks its drive for the inputs through `Drive::with_inputs_at`, which hands over the
//! front steer and the other inputs apart, so that a scenario's fixed inputs are lent rather
//! than copied (in wasm each copy is a `memory.copy`). What a stage computes must stay what
//! `evaluate` gives for `Drive::inputs_at`, bit for bit: for a scenario whose fixed inputs carry
//! a front steer of their own (which `inputs_at` replaces, so the stage must ignore it), for
//! inputs held constant, and for a drive of the caller's own (the trait's provided method).

use fourws_core::integrate::System;
use fourws_core::run::VehicleSystem;
use fourws_core::scenario::{Drive, ScenarioDrive};
use fourws_core::{evaluate, Inputs, KlTable, Longitudinal, Preset, RearSteer, Scenario, ScenarioKind};

mod common;
use common::Weave;

/// The stage's derivative against `evaluate` at `drive.inputs_at(t)`, over times and states.
fn check<D: Drive>(what: &str, drive: &D) -> usize {
    let mut checked = 0;
    for p in Preset::ALL.map(Preset::params) {
        let mut sys = VehicleSystem { params: &p, drive };
        for &t in &[0.0, 0.5, 0.77, 1.2, 1.5, 2.4, 3.1] {
            for &(u, v, r) in &[(20.0, 0.0, 0.0), (18.0, -0.5, 0.2), (1.0, 0.1, -0.05)] {
                let y = [1.0, 2.0, 0.3, u, v, r, 0.01, -0.02, 0.001, 0.003];
                let mut dy = [f64::NAN; 10];
                let stage = sys.derivative(t, &y, &mut dy);
                let want = evaluate(&p, t, &y, &drive.inputs_at(t));
                match (stage, want) {
                    (Ok(()), Ok(e)) => assert_eq!(dy.map(f64::to_bits), e.derivative.map(f64::to_bits), "{what} at t = {t}, y = {y:?}"),
                    (Err(a), Err(b)) => assert_eq!(a, b, "{what} at t = {t}: the same error"),
                    (a, b) => panic!("{what} at t = {t}: the stage gave {a:?}, evaluate {:?}", b.map(|e| e.derivative)),
                }
                checked += 1;
            }
        }
    }
    checked
}

#[test]
fn a_scenario_stage_steers_with_the_scenario_not_with_its_fixed_inputs_own_steer() {
    let table = KlTable::new(&[(5.0, -0.4), (20.0, 0.0), (35.0, 0.3)]).expect("a valid Kl table");
    for kind in [ScenarioKind::Ramp, ScenarioKind::Saw, ScenarioKind::Sine] {
        for rear_steer in [RearSteer::Ratio(-0.3), RearSteer::Table(table)] {
            // A front steer of 0.2 rad in the fixed inputs: inputs_at replaces it with the scenario's.
            let base = Inputs { steer_front_rad: 0.2, rear_steer, longitudinal: Longitudinal::Track { target_m_s: 20.0 } };
            let drive = ScenarioDrive { scenario: Scenario::new(kind), base };
            assert!(check(&format!("{kind:?}, {rear_steer:?}"), &drive) > 0);
        }
    }
}

#[test]
fn a_held_input_stage_and_a_callers_own_drive_match_inputs_at() {
    let held = Inputs { steer_front_rad: 0.04, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Throttle { throttle: 0.4 } };
    assert!(check("held inputs", &held) > 0);
    assert!(check("a drive of its own", &Weave) > 0);
}
