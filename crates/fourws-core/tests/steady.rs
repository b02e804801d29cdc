//! Guards the steady-state solver (`fourws_core::steady`): the equilibrium it returns is an
//! equilibrium of the full model (all accelerations vanish there), it is the state the
//! time-domain run settles to, and in the small-angle limit it meets MODEL.md §8 (c2).

mod common;

use common::{at_time, ch, run_scenario, scenario};
use fourws_core::steady::steady_state;
use fourws_core::{evaluate, Inputs, Longitudinal, Params, RearSteer, ScenarioKind};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn the_steady_turn_is_an_equilibrium_of_the_full_model() {
    let p = Params::paper();
    for u in [10.0, 20.0, 30.0] {
        for kl in [-0.3, 0.0, 0.3] {
            let ss = steady_state(&p, u, 2.0 * DEG, kl).unwrap();
            let s = [0.0, 0.0, 0.0, u, ss.v_m_s, ss.r_rad_s, ss.phi_rad, 0.0, ss.theta_rad, 0.0];
            let inputs = Inputs { steer_front_rad: 2.0 * DEG, rear_steer: RearSteer::Ratio(kl), longitudinal: Longitudinal::Hold };
            let acc = evaluate(&p, 0.0, &s, &inputs).unwrap().outputs.accelerations;
            assert!(acc.iter().all(|a| a.abs() < 1e-9), "U {u} Kl {kl}: accelerations {acc:?}");
            assert!(ss.residual < 1e-9 && ss.phi_rad < 0.0 && ss.r_rad_s > 0.0);
            assert!((ss.radius_m - u.hypot(ss.v_m_s) / ss.r_rad_s).abs() < 1e-9 * ss.radius_m);
        }
    }
}

#[test]
fn the_time_domain_run_settles_to_the_steady_turn() {
    let p = Params::paper();
    for u in [10.0, 20.0, 30.0] {
        for kl in [-0.3, 0.3] {
            let ss = steady_state(&p, u, 2.0 * DEG, kl).unwrap();
            let run = run_scenario(&p, &scenario(ScenarioKind::Ramp, 2.0), kl, Longitudinal::Hold, u, 10.0);
            let end = at_time(&run, 10.0);
            let (r, v) = (end[ch("r")], end[ch("v")]);
            assert!((r - ss.r_rad_s).abs() < 2e-3 * ss.r_rad_s, "U {u} Kl {kl}: r {r} vs steady {}", ss.r_rad_s);
            assert!((v - ss.v_m_s).abs() < 2e-2 * ss.v_m_s.abs() + 1e-4, "U {u} Kl {kl}: v {v} vs steady {}", ss.v_m_s);
            let t_col = ch("drive_torque_nm");
            assert!((end[t_col] - ss.drive_torque_nm).abs() < 0.01 * ss.drive_torque_nm.abs(), "U {u} Kl {kl}: T");
        }
    }
}

#[test]
fn small_angle_steady_turn_meets_the_extended_linear_limit() {
    let p = Params::paper();
    for u in [10.0, 20.0, 30.0] {
        for kl in [-0.3, 0.0, 0.3] {
            let ss = steady_state(&p, u, 0.5 * DEG, kl).unwrap();
            let (v_ext, r_ext) = fourws_core::bicycle::extended_steady(&p, u, 0.5 * DEG, kl);
            assert!((ss.r_rad_s - r_ext).abs() < 1e-3 * r_ext, "U {u} Kl {kl}: r");
            let dv = (ss.v_m_s - v_ext).abs();
            assert!(dv < 1e-4 || dv < 5e-3 * v_ext.abs(), "U {u} Kl {kl}: v");
        }
    }
}

#[test]
fn no_steady_turn_outside_the_paper_models_range() {
    let p = Params::paper();
    // Below the blend speed the standstill regime, not the paper model, holds.
    assert!(matches!(steady_state(&p, 1.0, 2.0 * DEG, 0.0), Err(fourws_core::Error::InputOutOfRange { name: "speed_m_s", .. })));
    assert!(steady_state(&p, 61.0, 2.0 * DEG, 0.0).is_err());
    assert!(steady_state(&p, 20.0, 2.0, 0.0).is_err());
    assert!(steady_state(&p, 20.0, 0.01, f64::NAN).is_err());
}

#[test]
fn the_steady_turn_reports_its_slip_angles_and_whether_a_tyre_is_past_its_peak() {
    let p = Params::paper();
    // The paper's turn: slip of about 2° front, 1° rear, far below the cubic's peak √(1/3) rad.
    let ss = steady_state(&p, 20.0, 2.0 * DEG, 0.0).unwrap();
    let s = [0.0, 0.0, 0.0, 20.0, ss.v_m_s, ss.r_rad_s, ss.phi_rad, 0.0, ss.theta_rad, 0.0];
    let inputs = Inputs { steer_front_rad: 2.0 * DEG, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Hold };
    assert_eq!(ss.slip_rad, evaluate(&p, 0.0, &s, &inputs).unwrap().outputs.slip_rad);
    assert!((ss.peak_slip_rad[0] - (1.0f64 / 3.0).sqrt()).abs() < 1e-15, "C1 = C3 in Table 1");
    assert!(ss.slip_rad.iter().all(|a| *a < 0.0 && a.abs() < 3.0 * DEG), "{:?}", ss.slip_rad);
    assert!(!ss.past_tyre_peak());
    // 10° at 40 m/s in negative phase: Newton finds a balance with the front tyres past the peak.
    let hard = steady_state(&p, 40.0, 10.0 * DEG, -1.0).unwrap();
    assert!(hard.slip_rad[0].abs() > hard.peak_slip_rad[0], "{:?}", hard.slip_rad);
    assert!(hard.past_tyre_peak());
}

#[test]
fn positive_phase_lines_the_body_up_with_its_path_at_speed_and_crabs_when_slow() {
    // What the page's "What am I looking at?" says of Kl > 0, each clause checked on the steady
    // solver, 2° of steer. (It once said "moves sideways more … at speed", the opposite of the
    // model above ~15 m/s; then "at speed it lines up with its path" for any Kl > 0, false for
    // Kl well past the zero-sideslip ratio, e.g. +0.6 at 72 km/h.)
    let p = Params::paper();
    let steady = |u: f64, kl: f64| steady_state(&p, u, 2.0 * DEG, kl).unwrap();
    let beta = |u: f64, kl: f64| {
        let ss = steady(u, kl);
        ss.v_m_s.atan2(u).abs()
    };
    // "At speed a moderate Kl lines its body up with its path (less sideslip)".
    for u in [20.0, 30.0] {
        assert!(beta(u, 0.3) < 0.7 * beta(u, 0.0), "at {u} m/s positive phase slides less");
        assert!(beta(u, 0.3) < beta(u, -0.3));
    }
    // "exactly at the zero-sideslip ratio (+0.19 at 72 km/h …)", and as much at 108 km/h (+0.37).
    for (u, shown) in [(20.0, 0.19), (30.0, 0.37)] {
        let kl0 = fourws_core::bicycle::zero_sideslip_kl(&p, u);
        assert!((kl0 - shown).abs() <= 0.005, "Kl0({u}) = {kl0}, the page says {shown}");
        // (zero in the linear model; the full model keeps under a tenth of 2WS's: 0.02° at 72 km/h)
        assert!(beta(u, kl0) < 0.1 * beta(u, 0.0), "at {u} m/s, Kl0 = {kl0}: β {}", beta(u, kl0));
    }
    // Well past the ratio, more sideslip than 2WS again.
    assert!(beta(20.0, 0.6) > beta(20.0, 0.0));
    assert!(beta(30.0, 0.9) > beta(30.0, 0.0));
    // "Below about 55 km/h, or well past that ratio, it moves sideways more": Kl0 changes sign
    // near 15.3 m/s.
    assert!(fourws_core::bicycle::zero_sideslip_kl(&p, 55.0 / 3.6 - 0.5) < 0.0);
    assert!(fourws_core::bicycle::zero_sideslip_kl(&p, 55.0 / 3.6 + 0.5) > 0.0);
    for u in [5.0, 10.0, 15.0] {
        for kl in [0.05, 0.3, 0.6, 1.0] {
            assert!(beta(u, kl) > beta(u, 0.0), "at {u} m/s, Kl {kl}: β {} vs 2WS {}", beta(u, kl), beta(u, 0.0));
        }
    }
    // "it slides sideways more …; near Kl = +1 it hardly yaws (a little the wrong way, even)".
    for u in [10.0, 20.0, 30.0] {
        let (one, tws) = (steady(u, 1.0), steady(u, 0.0));
        assert!(one.r_rad_s.abs() < 0.03 * tws.r_rad_s, "at {u} m/s: r {} vs 2WS {}", one.r_rad_s, tws.r_rad_s);
        assert!(one.r_rad_s <= 0.0, "at {u} m/s Kl = +1 yaws the wrong way a little: r {}", one.r_rad_s);
        assert!(beta(u, 1.0) > 1.5 * DEG, "at {u} m/s Kl = +1 moves sideways: β {}", beta(u, 1.0));
    }
}
