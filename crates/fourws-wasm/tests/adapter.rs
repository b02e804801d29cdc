//! The adapter under wasm-bindgen-test, in Node and in headless Chromium: the golden digest
//! is bit-identical to the native one, the per-frame path behaves as API.md says, and bad
//! values throw errors that name the field.
#![cfg(target_arch = "wasm32")]

mod common;

use common::{message, obj};
use fourws_wasm::*;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

mod golden {
    include!("../../fourws-core/tests/golden_value.rs");
}

#[wasm_bindgen_test]
fn golden_digest_is_bit_identical_to_native() {
    assert_eq!(golden_digest(), format!("{:016x}", golden::GOLDEN_DIGEST));
}

#[wasm_bindgen_test]
fn bad_parameter_throws_naming_the_field_and_range() {
    let e = Simulator::new(obj(&[("mass_sprung_kg", JsValue::from_f64(-1.0))]), None).err().expect("must throw");
    let m = message(e);
    assert!(m.contains("mass_sprung_kg") && m.contains("-1") && m.contains("[50, 20000]"), "{m}");
    // A huge value reads as the CLI writes it (exponent form), not as 301 digits.
    let e = Simulator::new(obj(&[("mass_sprung_kg", JsValue::from_f64(1e300))]), None).err().expect("must throw");
    let m = message(e);
    let native = fourws_core::Error::ParamOutOfRange { name: "mass_sprung_kg", value: 1e300, min: 50.0, max: 20000.0 }.to_string();
    assert!(m.contains(&native) && native.contains("= 1e300 is"), "{m} / {native}");
    let e = Simulator::new(obj(&[("no_such_field", JsValue::from_f64(1.0))]), None).err().expect("must throw");
    assert!(message(e).contains("no_such_field"));
    let e = Simulator::new(obj(&[("h_m", JsValue::from_str("tall"))]), None).err().expect("must throw");
    assert!(message(e).contains("h_m"));
    let e = Simulator::new(obj(&[("tyre_model", JsValue::from_str("slick"))]), None).err().expect("must throw");
    assert!(message(e).contains("tyre_model"));
}

#[wasm_bindgen_test]
fn frame_dt_is_clamped_and_substeps_counted() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, Some(2)).unwrap();
    sim.set_sample_every(1);
    // A 100 s "frame" (background tab) advances at most 0.25 s.
    let n = sim.advance(100.0);
    assert_eq!(n, 250);
    assert!((sim.time() - 0.25).abs() < 1e-12);
    // Fractions of a substep carry over.
    sim.set_sample_every(10);
    let mut total = 0;
    for _ in 0..60 {
        total += sim.advance(1.0 / 60.0);
    }
    assert!((sim.time() - 1.25).abs() < 1.5e-3, "t = {}", sim.time());
    assert!((99..=101).contains(&total), "{total}");
    assert_eq!(sim.advance(f64::NAN), 0);
}

fn latest(sim: &Simulator, v: usize, channel: &str) -> f64 {
    let i = fourws_core::channels::index_of(channel).unwrap();
    let ptr = sim.latest_ptr() as *const f64;
    // The test runs inside the module's own memory, so the pointer is directly readable.
    unsafe { *ptr.add(v * sim.channels() + i) }
}

#[wasm_bindgen_test]
fn steering_right_turns_right_and_kl_orders_the_yaw_rates() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, Some(3)).unwrap();
    for (i, kl) in [-0.3, 0.0, 0.3].into_iter().enumerate() {
        sim.set_kl(i, kl).unwrap();
    }
    sim.set_steer_deg(2.0).unwrap();
    for _ in 0..(8 * 60) {
        sim.advance(1.0 / 60.0);
    }
    let r: Vec<f64> = (0..3).map(|v| latest(&sim, v, "r")).collect();
    assert!(r[0] > r[1] && r[1] > r[2] && r[2] > 0.0, "{r:?}");
    let radius: Vec<f64> = (0..3).map(|v| latest(&sim, v, "radius_m")).collect();
    assert!(radius[0] < radius[1] && radius[1] < radius[2], "{radius:?}");
    for v in 0..3 {
        assert_eq!(sim.status(v), 0);
    }
    sim.set_steer_deg(-2.0).unwrap();
    for _ in 0..(8 * 60) {
        sim.advance(1.0 / 60.0);
    }
    assert!(latest(&sim, 1, "r") < 0.0);
}

#[wasm_bindgen_test]
fn speed_follows_the_target_through_the_torques() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    sim.set_speed_target(10.0).unwrap();
    for _ in 0..(15 * 60) {
        sim.advance(1.0 / 60.0);
    }
    let u = latest(&sim, 0, "u");
    assert!((u - 10.0).abs() < 0.1, "u = {u}");
    assert!(latest(&sim, 0, "drive_torque_nm") > 0.0, "holding speed needs drive torque");
    assert!(sim.set_speed_target(61.0).is_err());
    sim.reset(0.0).unwrap();
    assert_eq!(sim.time(), 0.0);
    assert_eq!(latest(&sim, 0, "x"), 0.0);
}

#[wasm_bindgen_test]
fn a_hard_turn_at_speed_runs_at_full_throttle_below_the_target() {
    // The page says why the car falls short of the target speed: its drive line is at its limit.
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    sim.reset(30.0).unwrap();
    sim.set_speed_target(30.0).unwrap();
    for _ in 0..(3 * 60) {
        sim.advance(1.0 / 60.0);
    }
    assert!(!sim.at_full_throttle(0), "straight at 30 m/s the engine has torque to spare");
    sim.set_steer_deg(10.0).unwrap();
    for _ in 0..(20 * 60) {
        sim.advance(1.0 / 60.0);
    }
    let u = latest(&sim, 0, "u");
    assert!(sim.at_full_throttle(0) && u < 29.0, "u = {u}");
    assert!(!sim.at_full_throttle(7), "no such car");
}

#[wasm_bindgen_test]
fn presets_drive_the_steering_from_the_current_time() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    for _ in 0..60 {
        sim.advance(1.0 / 60.0);
    }
    sim.set_preset("ramp", 2.0).unwrap();
    for _ in 0..(2 * 60) {
        sim.advance(1.0 / 60.0);
    }
    // 2 s into a ramp that starts at 0.5 s and lasts 1 s: at the amplitude.
    assert!((latest(&sim, 0, "delta_f_rad") - 2f64.to_radians()).abs() < 1e-12);
    assert!(sim.set_preset("wiggle", 2.0).is_err());
    sim.set_preset("manual", 0.0).unwrap();
}

#[wasm_bindgen_test]
fn scenario_csv_has_the_cli_columns() {
    let cfg = |duration: f64| {
        obj(&[
            ("input", JsValue::from_str("saw")),
            ("kl", JsValue::from_f64(0.3)),
            ("duration", JsValue::from_f64(duration)),
            ("every", JsValue::from_f64(100.0)),
        ])
    };
    let csv = scenario_csv(cfg(0.6)).unwrap();
    assert!(csv.starts_with("t,x,y,psi,u,v,r,phi,theta,ay,"));
    assert_eq!(csv.lines().count(), 1 + 7);
    // Over by t0 = 0.5 s, before the saw starts: refused, as `fourws simulate` refuses it.
    let err = scenario_csv(cfg(0.5)).unwrap_err();
    let msg = js_sys::Error::from(JsValue::from(err)).message();
    assert_eq!(String::from(msg), "duration = 0.5 s ends before the saw input starts at t0 = 0.5 s: give a longer duration");
}

#[wasm_bindgen_test]
fn a_scenario_held_at_rest_is_refused_as_the_cli_refuses_it() {
    let cfg = |input: &str| obj(&[("input", JsValue::from_str(input)), ("speed", JsValue::from_f64(0.0)), ("duration", JsValue::from_f64(1.0))]);
    let err = scenario_csv(cfg("ramp")).unwrap_err();
    let msg = String::from(js_sys::Error::from(JsValue::from(err)).message());
    assert_eq!(msg, "speed = 0 in hold mode holds the car at rest, so the ramp input steers wheels that never roll: give a speed above 0");
    // At rest without a steer, the standstill check: accepted.
    assert!(scenario_csv(cfg("none")).is_ok());
}

#[wasm_bindgen_test]
fn prediction_extends_the_current_turn() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    sim.set_steer_deg(3.0).unwrap();
    for _ in 0..(3 * 60) {
        sim.advance(1.0 / 60.0);
    }
    let n = sim.predict(5.0, 0.02);
    assert_eq!(n, 251);
    let p = sim.prediction_ptr() as *const f64;
    let (x0, y0, xn, yn) = unsafe { (*p, *p.add(1), *p.add(2 * (n - 1)), *p.add(2 * (n - 1) + 1)) };
    assert_eq!((x0, y0), (latest(&sim, 0, "x"), latest(&sim, 0, "y")));
    let dist = ((xn - x0).powi(2) + (yn - y0).powi(2)).sqrt();
    assert!(dist > 20.0 && dist < 110.0, "moved {dist} m in 5 s at 20 m/s on a curve");
    assert!(yn > y0, "a right turn moves towards +Y");
}

#[wasm_bindgen_test]
fn prediction_from_a_seed_is_bit_identical_and_bad_seeds_throw() {
    // Three cars, a ramp preset part-way (its steering is frozen into the seed).
    let mut a = Simulator::new(JsValue::UNDEFINED, Some(3)).unwrap();
    a.set_kl(0, -0.3).unwrap();
    a.set_kl(2, 0.3).unwrap();
    a.set_preset("ramp", 2.0).unwrap();
    for _ in 0..60 {
        a.advance(1.0 / 60.0);
    }
    let n = a.predict(5.0, 0.1);
    let len = a.write_prediction_seed();
    assert_eq!(len, 56);
    let seed: Vec<f64> = unsafe { core::slice::from_raw_parts(a.prediction_seed_ptr() as *const f64, len) }.to_vec();
    let mut b = Simulator::new(JsValue::UNDEFINED, Some(1)).unwrap(); // other count, other state
    b.set_steer_deg(-5.0).unwrap();
    let put = |b: &Simulator, s: &[f64]| unsafe { core::ptr::copy_nonoverlapping(s.as_ptr(), b.prediction_seed_ptr() as *mut f64, len) };
    put(&b, &seed);
    assert_eq!(b.predict_from_seed(5.0, 0.1).unwrap(), n);
    assert_eq!(b.vehicles(), 3);
    let stride = a.prediction_stride() * 2;
    for v in 0..3 {
        let pa = unsafe { core::slice::from_raw_parts((a.prediction_ptr() as *const f64).add(v * stride), 2 * n) };
        let pb = unsafe { core::slice::from_raw_parts((b.prediction_ptr() as *const f64).add(v * stride), 2 * n) };
        assert!(pa.iter().zip(pb).all(|(x, y)| x.to_bits() == y.to_bits()), "vehicle {v}: the paths differ");
    }
    // A vehicle count out of range or not whole, a NaN, a status that is not one: refused, saying
    // what a seed must be, and nothing changes.
    for (at, value) in [(0, 5.0), (0, 0.0), (0, 1.5), (5, f64::NAN), (4 + 13 + 3, f64::INFINITY), (4 + 12, 7.0), (4 + 12, 0.5)] {
        let mut bad = seed.clone();
        bad[at] = value;
        put(&b, &bad);
        let m = message(b.predict_from_seed(5.0, 0.1).expect_err("a bad seed must throw"));
        assert!(m.contains("prediction seed: needs 1-4 vehicles, finite numbers, status codes 0-3"), "seed[{at}] = {value}: {m}");
        assert_eq!(b.vehicles(), 3, "a refused seed changes nothing");
    }
    put(&b, &seed);
    assert_eq!(b.predict_from_seed(5.0, 0.1).unwrap(), n);
}

/// Steers a car hard into a spin (30° at 30 m/s, Kl = −1) and advances in frames of `frame_s`
/// until it has spun; returns the simulated time then.
fn time_of_spin(frame_s: f64) -> f64 {
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    sim.reset(30.0).unwrap();
    sim.set_speed_target(30.0).unwrap();
    sim.set_kl(0, -1.0).unwrap();
    sim.set_steer_deg(30.0).unwrap();
    for _ in 0..(5.0 / frame_s) as usize {
        sim.advance(frame_s);
        if sim.status(0) == 2 {
            return sim.time();
        }
    }
    panic!("no spin in 5 s");
}

#[wasm_bindgen_test]
fn advance_stops_at_the_substep_where_a_car_spins() {
    // The page pauses after the frame in which a car spun: at 2× a frame of a quarter second went
    // on past the spin, and the paused car had turned on by 100° or more.
    let exact = time_of_spin(0.001);
    assert!(exact > 0.1 && exact < 1.0, "spun at {exact} s");
    for frame_s in [1.0 / 60.0, 1.0 / 30.0, 0.25] {
        let t = time_of_spin(frame_s);
        assert!((t - exact).abs() < 1e-9, "frames of {frame_s} s: paused at {t} s, spun at {exact} s");
    }
}

#[wasm_bindgen_test]
fn a_car_already_spun_does_not_stop_the_next_frames_early() {
    let mut sim = Simulator::new(JsValue::UNDEFINED, None).unwrap();
    sim.reset(30.0).unwrap();
    sim.set_kl(0, -1.0).unwrap();
    sim.set_steer_deg(30.0).unwrap();
    while sim.status(0) != 2 {
        sim.advance(0.25);
    }
    let t0 = sim.time();
    sim.advance(0.25);
    assert!((sim.time() - t0 - 0.25).abs() < 1e-9, "a whole frame after the spin: {} s", sim.time() - t0);
}
