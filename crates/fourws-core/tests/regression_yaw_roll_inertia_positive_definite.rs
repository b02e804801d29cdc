//! Regression: a product of inertia that makes the yaw–roll inertia matrix indefinite.
//!
//! `ixz_sprung_kgm2` (Isxz) couples yaw (39) and roll (41). Its range allowed ±5000 kg·m², but
//! past √(Iz·(Isx + Ms·h²)) ≈ 1411 kg·m² for the paper's car the matrix `[[Iz, −Isxz],
//! [−Isxz, Isx + Ms h²]]` is no longer positive definite: the saw at 20 m/s with 1500 kg·m²
//! rolled the body to 418 rad and stopped non-finite at 0.93 s. `Params::validate` now rejects
//! such a value, naming the field and the limit.

use fourws_core::{run, Error, Inputs, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State};

#[test]
fn an_indefinite_yaw_roll_inertia_is_rejected_by_name() {
    let p = Params { ixz_sprung_kgm2: 1500.0, ..Params::paper() };
    match p.validate() {
        Err(Error::ParamConstraint { name: "ixz_sprung_kgm2", limit, .. }) => {
            let expect = (p.iz_kgm2 * (p.ix_sprung_kgm2 + p.mass_sprung_kg * p.h_m * p.h_m)).sqrt();
            assert!((limit - expect).abs() < 1e-9 && (1400.0..1420.0).contains(&limit), "limit {limit}");
        }
        other => panic!("expected a constraint error on ixz_sprung_kgm2, got {other:?}"),
    }
    let negative = Params { ixz_sprung_kgm2: -1500.0, ..Params::paper() };
    assert!(negative.validate().is_err());
}

#[test]
fn a_definite_one_runs_the_saw() {
    let p = Params { ixz_sprung_kgm2: 1369.0, ..Params::paper() };
    p.validate().unwrap();
    let drive = Scenario::new(ScenarioKind::Saw).drive(Inputs { rear_steer: RearSteer::Ratio(0.3), ..Inputs::default() });
    let cfg = RunConfig { duration_s: 3.0, ..RunConfig::default() };
    let summary = run(&p, &State::straight(20.0), &drive, &cfg, |_| {}).unwrap();
    assert!(summary.final_state.phi_rad.abs() < 0.1, "roll {}", summary.final_state.phi_rad);
}
