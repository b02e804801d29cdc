//! Guards `SteadyState::unstable`: `fourws steady` once printed an unstable equilibrium (a
//! rear-weak car past its critical speed, turning left under right steer) as the steady turn,
//! though no run ever reaches it.

mod common;

use common::{at_time, ch, run_scenario, scenario};
use fourws_core::stability::Linearised;
use fourws_core::steady::steady_state;
use fourws_core::{Inputs, Longitudinal, Params, Preset, ScenarioKind};

const DEG: f64 = std::f64::consts::PI / 180.0;

/// The damped car on rear tyres a quarter as stiff as the paper's: it oversteers.
fn rear_weak() -> Params {
    let mut p = Preset::Damped.params();
    p.c1_rear_n_per_rad = 15_000.0;
    p.c3_rear_n_per_rad3 = 15_000.0;
    p
}

/// The linear bicycle model's critical speed `L·√(Cf·Cr / (M·(b·Cr − a·Cf)))`, m/s: above it
/// straight running is unstable (MODEL.md §8 c1: the state matrix's determinant changes sign).
fn critical_speed_m_s(p: &Params) -> f64 {
    let (cf, cr) = (p.axle_stiffness_front_n_per_rad(), p.axle_stiffness_rear_n_per_rad());
    let understeer = p.b_m * cr - p.a_m * cf;
    assert!(understeer < 0.0, "the car must oversteer");
    p.wheelbase_m() * (cf * cr / (p.mass_kg() * -understeer)).sqrt()
}

#[test]
fn an_equilibrium_past_the_critical_speed_is_unstable_and_no_run_reaches_it() {
    let p = rear_weak();
    let ss = steady_state(&p, 20.0, 0.5 * DEG, 0.0).unwrap();
    assert!(ss.unstable() && ss.growth_rate_per_s > 0.1, "growth {}", ss.growth_rate_per_s);
    // A run with the same inputs does not end at that turn.
    let run = run_scenario(&p, &scenario(ScenarioKind::Ramp, 0.5), 0.0, Longitudinal::Hold, 20.0, 10.0);
    let end = at_time(&run, 10.0);
    let r = end[ch("r")];
    assert!(!r.is_finite() || (r - ss.r_rad_s).abs() > 0.1 * ss.r_rad_s.abs(), "r {r} vs unstable steady {}", ss.r_rad_s);
    // Below the critical speed the same car settles, and the solver says so.
    let ss = steady_state(&p, 10.0, 0.5 * DEG, 0.0).unwrap();
    assert!(!ss.unstable(), "growth {}", ss.growth_rate_per_s);
    let run = run_scenario(&p, &scenario(ScenarioKind::Ramp, 0.5), 0.0, Longitudinal::Hold, 10.0, 20.0);
    let r = at_time(&run, 20.0)[ch("r")];
    assert!((r - ss.r_rad_s).abs() < 2e-3 * ss.r_rad_s, "r {r} vs steady {}", ss.r_rad_s);
}

#[test]
fn straight_running_turns_unstable_near_the_bicycle_models_critical_speed() {
    let p = rear_weak();
    let u_crit = critical_speed_m_s(&p);
    let growth = |u: f64| {
        let inputs = Inputs { longitudinal: Longitudinal::Hold, ..Inputs::default() };
        Linearised::straight(&p, &inputs, u).unwrap().growth_rate_per_s()
    };
    // Roll and load transfer shift it a little from the bicycle's value.
    assert!(growth(0.9 * u_crit) < 1e-3, "{} at 0.9 u_crit = {}", growth(0.9 * u_crit), 0.9 * u_crit);
    assert!(growth(1.1 * u_crit) > 1e-2, "{} at 1.1 u_crit = {}", growth(1.1 * u_crit), 1.1 * u_crit);
}

#[test]
fn the_presets_turns_are_stable() {
    // The paper car's roll and pitch are undamped (growth about 0), the damped car's damped:
    // neither is flagged, at any speed or Kl of the paper's range.
    for p in [Params::paper(), Preset::Damped.params()] {
        for u in [5.0, 10.0, 20.0, 30.0, 40.0] {
            for deg in [0.5, 2.0, 4.0] {
                for kl in [-0.3, 0.0, 0.3] {
                    let ss = steady_state(&p, u, deg * DEG, kl).unwrap();
                    assert!(!ss.unstable() && ss.growth_rate_per_s.abs() < 1e-3, "u {u} A {deg} Kl {kl}: growth {}", ss.growth_rate_per_s);
                }
            }
        }
    }
}
