//! Regression guard for the integrators' derivative-only evaluation.
//!
//! The integrators' stages call `dynamics::derivative`, which skips the outputs that
//! `evaluate` also computes (sideslip, radius, loads, forces) and returns no `Evaluation`.
//! Both must run the same arithmetic to the derivative: a run's samples come from `evaluate`
//! while its steps come from `derivative`, and the golden digests assume one model. This checks
//! them bit for bit, and their errors, over every longitudinal mode and rear-steer law, both
//! sides of the standstill blend and the static-friction branch, and the damped preset.

use fourws_core::dynamics::derivative;
use fourws_core::{evaluate, Inputs, KlTable, Longitudinal, Preset, RearSteer};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn states() -> Vec<[f64; 10]> {
    let mut out = Vec::new();
    // (X, Y, ψ, u, v, r, φ, p, θ, q): driving, slow (inside the standstill blend), at rest,
    // rolling backwards, rolled and pitched with rates.
    for &u in &[25.0, 12.0, 1.3, 0.4, 0.02, 0.0] {
        for &(v, r, phi, p, th, q) in &[
            (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            (-0.4, 0.18, -0.01, 0.02, 0.0004, -0.003),
            (0.9, -0.35, 0.03, -0.2, -0.002, 0.05),
        ] {
            out.push([3.0, -2.0, 0.4, u, v, r, phi, p, th, q]);
        }
    }
    out
}

fn inputs() -> Vec<Inputs> {
    let table = KlTable::new(&[(5.0, -0.4), (20.0, 0.0), (35.0, 0.3)]).expect("a valid Kl table");
    let rear = [RearSteer::Ratio(-0.3), RearSteer::Ratio(0.0), RearSteer::Ratio(0.3), RearSteer::ZeroSideslip, RearSteer::Table(table)];
    let longitudinal = [
        Longitudinal::Hold,
        Longitudinal::Throttle { throttle: 0.0 },
        Longitudinal::Throttle { throttle: 0.6 },
        Longitudinal::Brake { torque_nm: 0.0 },
        Longitudinal::Brake { torque_nm: 2500.0 },
        Longitudinal::Track { target_m_s: 20.0 },
        Longitudinal::Track { target_m_s: 0.0 },
    ];
    let mut out = Vec::new();
    for steer_deg in [0.0, 2.0, -7.5, 35.0] {
        for rear_steer in rear {
            for longitudinal in longitudinal {
                out.push(Inputs { steer_front_rad: steer_deg * DEG, rear_steer, longitudinal });
            }
        }
    }
    out
}

#[test]
fn the_derivative_alone_is_the_one_evaluate_returns_bit_for_bit() {
    let mut checked = 0;
    for p in Preset::ALL.map(Preset::params) {
        for s in states() {
            for inp in inputs() {
                let full = evaluate(&p, 1.25, &s, &inp);
                let alone = derivative(&p, 1.25, &s, &inp);
                match (full, alone) {
                    (Ok(e), Ok(d)) => {
                        assert_eq!(e.derivative.map(f64::to_bits), d.map(f64::to_bits), "state {s:?}, inputs {inp:?}");
                        checked += 1;
                    }
                    (Err(a), Err(b)) => assert_eq!(a, b, "state {s:?}, inputs {inp:?}"),
                    (a, b) => panic!("state {s:?}, inputs {inp:?}: evaluate gave {a:?}, derivative {b:?}"),
                }
            }
        }
    }
    // The grid must mostly evaluate, or the check above would compare little.
    assert!(checked > 2000, "only {checked} cases evaluated");
}
