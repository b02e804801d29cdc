//! Regression guard for the samples the runs hand out.
//!
//! `run` (Dormand–Prince) and `run_dense` evaluate each kept sample's outputs through the
//! drive's lent inputs into buffers they reuse from sample to sample, rather than through
//! `outputs_at` (which copies the inputs and builds a fresh evaluation: in wasm each is a call
//! out of the compiled code). A sample must stay what `outputs_at` gives at its own state, bit
//! for bit: with a scenario whose fixed inputs carry a front steer of their own (which the
//! scenario replaces), in every longitudinal mode (standstill friction included), and with a
//! drive of the caller's own. RK4's samples are checked alike.

use fourws_core::channels::sample;
use fourws_core::run::outputs_at;
use fourws_core::scenario::{Drive, ScenarioDrive};
use fourws_core::{run, run_dense, Inputs, Longitudinal, Method, Params, RearSteer, RunConfig, Sample, Scenario, ScenarioKind, State};

mod common;
use common::Weave;

/// The state a sample was taken at (its first twelve channels).
fn state_of(s: &Sample) -> State {
    State {
        t_s: s[0],
        x_m: s[1],
        y_m: s[2],
        psi_rad: s[3],
        u_m_s: s[4],
        v_m_s: s[5],
        r_rad_s: s[6],
        phi_rad: s[7],
        theta_rad: s[8],
        p_rad_s: s[10],
        q_rad_s: s[11],
    }
}

/// Every sample of the three kinds of run against `outputs_at` at its state; returns how many.
fn check<D: Drive>(what: &str, p: &Params, speed_m_s: f64, drive: &D) -> usize {
    let mut checked = 0;
    let mut compare = |kind: &str, s: &Sample| {
        let st = state_of(s);
        let want = sample(&st, &outputs_at(p, &st, drive).expect("outputs at a sampled state"));
        assert_eq!(s.map(f64::to_bits), want.map(f64::to_bits), "{what}, {kind}, at t = {}", s[0]);
        checked += 1;
    };
    let start = State::straight(speed_m_s);
    let cfg = |method| RunConfig { duration_s: 4.0, dt_s: 0.01, method, every: 7 };
    run(p, &start, drive, &cfg(Method::Dopri5 { rtol: 1e-7, atol: 1e-9 }), |s| compare("run, Dormand–Prince", s)).unwrap();
    run_dense(p, &start, drive, &cfg(Method::Rk4), 1e-7, 1e-9, |s| compare("run_dense", s)).unwrap();
    run(p, &start, drive, &cfg(Method::Rk4), |s| compare("run, RK4", s)).unwrap();
    checked
}

#[test]
fn a_runs_samples_are_outputs_at_their_states_bit_for_bit() {
    let p = Params::paper();
    let modes = [
        (Longitudinal::Hold, 20.0),
        (Longitudinal::Track { target_m_s: 25.0 }, 15.0),
        (Longitudinal::Throttle { throttle: 0.6 }, 0.0),
        (Longitudinal::Brake { torque_nm: 800.0 }, 0.3),
    ];
    for (longitudinal, speed) in modes {
        for kind in [ScenarioKind::Ramp, ScenarioKind::Sine] {
            // A front steer of 0.2 rad in the fixed inputs: the scenario's replaces it.
            let base = Inputs { steer_front_rad: 0.2, rear_steer: RearSteer::Ratio(-0.3), longitudinal };
            let drive = ScenarioDrive { scenario: Scenario::new(kind).with_amplitude_deg(3.0), base };
            // 4 s every 7th of 10 ms: 58 samples a run, three runs.
            assert_eq!(check(&format!("{kind:?}, {longitudinal:?}"), &p, speed, &drive), 3 * 58);
        }
    }
    assert_eq!(check("held inputs", &p, 20.0, &Inputs { steer_front_rad: 0.03, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold }), 3 * 58);
    assert_eq!(check("a caller's own drive", &p, 20.0, &Weave), 3 * 58);
}
