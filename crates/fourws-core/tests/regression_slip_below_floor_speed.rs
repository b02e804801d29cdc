//! Regression: slip angle of a rolling wheel below the floor speed `u_floor` (1 m/s).
//!
//! MODEL.md §7 guards the slip angle (21) with `atan(v_i / max(u_i, u_floor)) − δ_i`. Below the
//! floor this reports a slip of about `−(1 − u_i/u_floor)·δ_i` for a wheel that rolls exactly
//! along its plane (`v_i = u_i·tan δ_i`), and the §9 standstill blend weights those tyre forces
//! in with `w(u) = smoothstep(u/2 m/s)` (0.5 at 1 m/s). The spurious forces fought the kinematic
//! yaw/sideslip relations and their `F·sin δ` components braked the car: from rest at full lock
//! (40°) with 30 % throttle the car crept at 0.30 m/s for ever (and at 25° its speed dipped
//! before picking up). Fixed in `standstill::slip_angle_rad`: below the floor the slip is
//! measured from the rolling direction, `atan(v_i/u_floor) − atan(u_i·tan δ_i/u_floor)`; at and
//! above the floor it is (21) bit for bit, so the paper model is untouched.

mod common;

use common::{at_time, ch, run_drive};
use fourws_core::standstill::slip_angle_rad;
use fourws_core::{evaluate, Inputs, Longitudinal, Params, RearSteer, RunConfig, State};

const DEG: f64 = std::f64::consts::PI / 180.0;

#[test]
fn a_wheel_rolling_along_its_plane_has_no_slip_at_any_speed() {
    let p = Params::paper();
    for delta_deg in [-40.0, -10.0, 3.0, 25.0, 40.0] {
        let d = delta_deg * DEG;
        for u_i in [0.0, 0.01, 0.2, 0.5, 0.9, 0.999, 1.0, 1.5, 5.0] {
            let alpha = slip_angle_rad(&p, u_i, u_i * d.tan(), d);
            assert!(alpha.abs() < 1e-15, "δ {delta_deg}°, u_i {u_i}: rolling wheel shows slip {alpha}");
        }
    }
}

#[test]
fn slip_is_continuous_at_the_floor_and_equation_21_above_it() {
    let p = Params::paper();
    let f = p.u_floor_m_s;
    for (v_i, d) in [(0.3, 0.1), (-0.7, 0.5), (0.05, -0.3)] {
        let below = slip_angle_rad(&p, f * (1.0 - 1e-12), v_i, d);
        let at = slip_angle_rad(&p, f, v_i, d);
        assert!((below - at).abs() < 1e-11, "jump at the floor: {below} vs {at}");
        for u_i in [f, 1.3, 4.0, 30.0] {
            assert_eq!(slip_angle_rad(&p, u_i, v_i, d).to_bits(), ((v_i / u_i).atan() - d).to_bits());
        }
    }
}

#[test]
fn a_slow_car_in_its_kinematic_state_has_no_mean_front_slip() {
    // At 0.5 m/s, 20° front steer, 2WS, with v and r at the single-track kinematic values the
    // front axle rolls without slip; the two front wheels differ only by the parallel-steer
    // scrub (±, no Ackermann in the paper's model). The plain floor gave both about −10°.
    let p = Params::paper();
    let (u, d) = (0.5, 20.0 * DEG);
    let r = u * d.tan() / p.wheelbase_m();
    let v = u * p.b_m * d.tan() / p.wheelbase_m();
    let s = [0.0, 0.0, 0.0, u, v, r, 0.0, 0.0, 0.0, 0.0];
    let inputs = Inputs { steer_front_rad: d, rear_steer: RearSteer::Ratio(0.0), longitudinal: Longitudinal::Throttle { throttle: 0.3 } };
    let o = evaluate(&p, 0.0, &s, &inputs).unwrap().outputs;
    let mean_front = 0.5 * (o.slip_rad[0] + o.slip_rad[1]);
    let mean_rear = 0.5 * (o.slip_rad[2] + o.slip_rad[3]);
    assert!(mean_front.abs() < 0.1 * DEG, "mean front slip {} deg", mean_front / DEG);
    assert!(mean_rear.abs() < 0.1 * DEG, "mean rear slip {} deg", mean_rear / DEG);
}

#[test]
fn from_rest_at_full_lock_part_throttle_gets_going() {
    let p = Params::paper();
    let u = ch("u");
    for steer in [40.0, -40.0] {
        let inputs = Inputs {
            steer_front_rad: steer * DEG,
            rear_steer: RearSteer::Ratio(0.0),
            longitudinal: Longitudinal::Throttle { throttle: 0.3 },
        };
        let run = run_drive(&p, &State::straight(0.0), &inputs, &RunConfig { duration_s: 10.0, ..RunConfig::default() });
        let (u3, u10) = (at_time(&run, 3.0)[u], at_time(&run, 10.0)[u]);
        eprintln!("full lock {steer}°, 30 % throttle: u(3 s) = {u3:.3}, u(10 s) = {u10:.3} m/s (before the fix: 0.30, 0.30)");
        assert!(run[1..3001].windows(2).all(|w| w[1][u] > w[0][u]), "steer {steer}: u not increasing over the first 3 s");
        assert!(u3 > 1.0 && u10 > 1.2, "steer {steer}: the car stalls at u(3 s) = {u3}, u(10 s) = {u10}");
    }
}
