//! Guards long Dormand–Prince runs: `run` lands a step on every output time, and the
//! integrator's budget of a million steps (there so that a run never hangs) counted those
//! landings, so any run of more than 10⁶ outputs failed with "the adaptive integrator gave up",
//! however loose its tolerances (found with `fourws simulate --method dopri5 --dt 1e-6
//! --duration 1.5`). The budget is now on top of one step per output.

use fourws_core::{run, Inputs, Longitudinal, Method, Params, RearSteer, RunConfig, Scenario, ScenarioKind, State};

#[test]
fn a_run_of_more_outputs_than_the_step_budget_completes() {
    let p = Params::paper();
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Hold };
    let drive = Scenario::new(ScenarioKind::Constant).with_amplitude_deg(1.0).drive(base);
    let cfg = RunConfig { duration_s: 1.05, dt_s: 1e-6, method: Method::Dopri5 { rtol: 1e-3, atol: 1e-3 }, every: 100_000 };
    let mut rows = 0;
    let summary = run(&p, &State::straight(20.0), &drive, &cfg, |_| rows += 1).expect("a long run completes");
    assert_eq!(summary.steps, 1_050_000);
    assert_eq!(rows, 11);
    assert!(summary.accepted >= 1_050_000, "{summary:?}");
}
