//! The performance work of the adapter under wasm-bindgen-test (Node and headless Chromium):
//! numbers formatted through JS are Rust's, bit for bit in text; `runExperiment`'s dense default
//! agrees with its RK4; the timing exports run the core's workloads; the prediction stays
//! accurate at low speed, where it sub-steps.
#![cfg(target_arch = "wasm32")]

mod common;

use common::{message, obj};
use fourws_core::channels::{index_of, N_CHANNELS};
use fourws_wasm::num::{debug, display};
use fourws_wasm::*;
use js_sys::Array;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn js_formatted_numbers_are_rusts() {
    let mut values = vec![
        0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 2.0, 10.0, 100.0, 1e15, 9.999999999999998e15, 1e16, 1e17, 1e21, 1e22, 1e-4,
        9.999999999999999e-5, 1e-5, 1e-7, 123456.789, -0.001, 5e-324, f64::MIN_POSITIVE, f64::MAX, f64::MIN, f64::EPSILON,
        f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 1.0 / 3.0, 2f64.to_radians(), 20000.0, 0.3, -0.3, 1e-3, 4.35e-9,
    ];
    let mut x: u64 = 0x2545_f491_4f6c_dd1d;
    for i in 0..60_000 {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        values.push(if i % 3 == 0 {
            f64::from_bits(x)
        } else {
            // Values like the model's: a few significant digits at every scale.
            let m = (x >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            m * 10f64.powi(((x >> 3) % 40) as i32 - 20)
        });
    }
    // Halfway cases, where JS rounds the last digit to even and Rust up: large values with a
    // quarter fraction, and small dyadic ones.
    for i in 0..5000u64 {
        values.push((1u64 << 50) as f64 + i as f64 * 0.25 + (x >> 40) as f64);
        values.push(-(((1u64 << 52) + i * 7919) as f64) * 0.5);
        values.push((i as f64 + 0.5) * 2f64.powi(-((i % 60) as i32)));
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
    }
    for v in values {
        assert_eq!(display(v), format!("{v}"), "Display of {:e} ({:#x})", v, v.to_bits());
        assert_eq!(debug(v), format!("{v:?}"), "Debug of {:e} ({:#x})", v, v.to_bits());
    }
}

#[wasm_bindgen_test]
fn errors_keep_their_numbers() {
    let msg = message(validate_params(obj(&[("mass_sprung_kg", JsValue::from_f64(-1.5))])).expect_err("must throw"));
    assert_eq!(msg, "parameter mass_sprung_kg = -1.5 is outside its allowed range [50, 20000]");
}


fn experiment(method: Option<&str>, input: &str) -> Vec<f64> {
    let mut f = vec![
        ("input", JsValue::from_str(input)),
        ("kls", Array::of3(&(-0.3).into(), &0.0.into(), &0.3.into()).into()),
        ("speed", JsValue::from_f64(20.0)),
        ("duration", JsValue::from_f64(10.0)),
        ("amplitudeDeg", JsValue::from_f64(2.0)),
        ("every", JsValue::from_f64(10.0)),
    ];
    if let Some(m) = method {
        f.push(("method", JsValue::from_str(m)));
    }
    run_experiment(obj(&f)).unwrap()
}

#[wasm_bindgen_test]
fn run_experiment_dense_agrees_with_rk4() {
    let r = index_of("r").unwrap();
    for input in ["ramp", "saw"] {
        let dense = experiment(None, input);
        assert_eq!(dense, experiment(Some("dense"), input), "dense is the default");
        let rk4 = experiment(Some("rk4"), input);
        assert_eq!(dense.len(), rk4.len());
        assert_eq!(dense.len(), 3 * 1001 * N_CHANNELS);
        let per = dense.len() / 3;
        for car in 0..3 {
            let rows = |d: &[f64]| d[car * per..(car + 1) * per].chunks(N_CHANNELS).map(|s| (s[0], s[r])).collect::<Vec<_>>();
            let (a, b) = (rows(&dense), rows(&rk4));
            let peak = b.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
            for (x, y) in a.iter().zip(&b) {
                assert_eq!(x.0, y.0, "sample times");
                assert!((x.1 - y.1).abs() < 1e-6 * peak, "{input} car {car}: r {} vs {} at t = {}", x.1, y.1, x.0);
            }
        }
    }
    let e = run_experiment(obj(&[
        ("input", JsValue::from_str("ramp")),
        ("kls", Array::of1(&0.0.into()).into()),
        ("method", JsValue::from_str("euler")),
    ]));
    assert!(e.is_err());
    assert!(scenario_csv(obj(&[("input", JsValue::from_str("ramp")), ("method", JsValue::from_str("dense"))])).is_err());
}

#[wasm_bindgen_test]
fn timing_exports_run_the_core_workloads() {
    assert!(bench_evaluate(100).is_finite());
    assert!(bench_step(100).is_finite());
    let rk4 = bench_ramp("rk4").unwrap();
    assert_eq!(rk4[0], 40001.0, "RK4: 4 evaluations per step and one at the end");
    let dense = bench_ramp("dense").unwrap();
    assert!(dense[0] < 4000.0 && dense[1] > 100.0, "{dense:?}");
    assert!((dense[3] - rk4[3]).abs() < 1e-6, "the same yaw rate at 10 s: {} vs {}", dense[3], rk4[3]);
    let dp = bench_ramp("dopri5").unwrap();
    assert!(dp[1] >= 1000.0, "lands on every 10 ms output: {dp:?}");
    assert!(bench_ramp("euler").is_err());
    let ex = bench_experiment(true).unwrap();
    assert!(ex[0] > 3000.0 && ex[0] < 12000.0, "{ex:?}");
}

fn path_end(sim: &mut Simulator, dt: f64) -> (f64, f64) {
    let n = sim.predict(5.0, dt);
    let p = sim.prediction_ptr() as *const f64;
    // The test runs inside the module's own memory, so the pointer is directly readable.
    unsafe { (*p.add(2 * (n - 1)), *p.add(2 * (n - 1) + 1)) }
}

/// After 2 s at `speed` and `steer` (°) with ratio `kl`, how far the end of the page's 5 s
/// prediction at 100 ms lies from one at 5 ms, m.
fn prediction_error(params: JsValue, speed: f64, steer: f64, kl: f64) -> f64 {
    let mut sim = Simulator::new(params, None).unwrap();
    sim.reset(speed).unwrap();
    sim.set_speed_target(speed).unwrap();
    sim.set_kl(0, kl).unwrap();
    sim.set_steer_deg(steer).unwrap();
    for _ in 0..120 {
        sim.advance(1.0 / 60.0);
    }
    let (xa, ya) = path_end(&mut sim, 0.1);
    let (xb, yb) = path_end(&mut sim, 0.005);
    ((xa - xb).powi(2) + (ya - yb).powi(2)).sqrt()
}

#[wasm_bindgen_test]
fn prediction_is_accurate_at_the_pages_step_down_to_low_speed() {
    // The page predicts at 100 ms; a reference at 5 ms must land within 0.2 m after 5 s, from a
    // crawl to motorway speed, straight and at full lock.
    for (speed, steer) in [
        (0.5, 30.0), (1.0, 30.0), (2.0, 30.0), (3.0, 10.0), (4.0, 30.0), (5.5, 30.0), (7.0, 30.0), (10.0, 30.0), (10.0, 10.0),
        (20.0, 3.0), (20.0, 8.0), (35.0, 2.0),
    ] {
        let err = prediction_error(JsValue::UNDEFINED, speed, steer, 0.3);
        assert!(err < 0.2, "{speed} m/s, {steer}°: the 100 ms path ends {err} m from the 5 ms one");
    }
}

#[wasm_bindgen_test]
fn prediction_stays_stable_for_stiff_tyres_and_springs() {
    // Regression: the prediction stepped at 100 ms whatever the car, and from 5 m/s up at once:
    // with tyres five times the paper's the RK4 step was past its stability limit below about
    // 20 m/s and the dashed path flew off (springs 20 times stiffer did the same to the body).
    let cars = [
        ("tyres ×5", obj(&[("c1_front_n_per_rad", JsValue::from_f64(222_000.0)), ("c1_rear_n_per_rad", JsValue::from_f64(218_000.0))])),
        ("springs ×20", obj(&[("k_roll_nm_per_rad", JsValue::from_f64(1.7e6)), ("k_pitch_nm_per_rad", JsValue::from_f64(1.5e6))])),
    ];
    for (name, params) in cars {
        for (speed, steer) in [(3.0, 10.0), (6.0, 10.0), (10.0, 5.0), (20.0, 3.0)] {
            let err = prediction_error(params.clone(), speed, steer, 0.0);
            assert!(err < 0.2, "{name}, {speed} m/s, {steer}°: the 100 ms path ends {err} m from the 5 ms one");
        }
    }
}
