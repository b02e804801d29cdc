//! Timing exports for `npm run bench` (bench/wasm-bench.mjs): the workloads of
//! `fourws_core::workloads`, which `examples/bench_native.rs` runs natively, so the two can be
//! compared call for call. JS times each call with `performance.now()` (the calls are tens of
//! milliseconds long, far above its resolution). Not used by the page; small (they reuse the
//! code the page runs anyway).

use fourws_core::experiments::{Input, INPUTS, KL_CASES};
use fourws_core::workloads::{self, Checksum, RampMethod};
use fourws_core::Params;
use wasm_bindgen::prelude::*;

/// `n` derivative evaluations of the full model at a mid-manoeuvre state; returns a checksum.
#[wasm_bindgen(js_name = benchEvaluate)]
pub fn bench_evaluate(n: u32) -> f64 {
    workloads::evaluations(&Params::paper(), n)
}

/// `n` library RK4 steps of 1 ms from a mid-manoeuvre state; returns a checksum.
#[wasm_bindgen(js_name = benchStep)]
pub fn bench_step(n: u32) -> f64 {
    workloads::rk4_steps(&Params::paper(), n)
}

/// The paper's 10 s ramp at 20 m/s with `method` = `'rk4'` (1 ms), `'dopri5'` (rtol = atol =
/// 1e-6, landing on 10 ms outputs) or `'dense'` (the page's dense Dormand–Prince). Returns
/// `[evaluations, accepted steps, rejected steps, final yaw rate (rad/s), checksum]`.
#[wasm_bindgen(js_name = benchRamp)]
pub fn bench_ramp(method: &str) -> Result<Vec<f64>, JsError> {
    let m = RampMethod::from_name(method).ok_or_else(|| JsError::new("method must be rk4, dopri5 or dense"))?;
    let mut sum = Checksum::yaw_rate();
    let s = workloads::ramp(&Params::paper(), m, &mut |s| sum.add(s)).map_err(crate::js_err)?;
    Ok(vec![s.evaluations as f64, s.accepted as f64, s.rejected as f64, s.final_state.r_rad_s, sum.sum])
}

/// The page's experiment computed in the core only (no samples collected): the ramp for the
/// three Kl of the paper, dense Dormand–Prince (`dense`) or RK4 at 1 ms. Returns
/// `[evaluations, checksum]`.
#[wasm_bindgen(js_name = benchExperiment)]
pub fn bench_experiment(dense: bool) -> Result<Vec<f64>, JsError> {
    let mut sum = Checksum::yaw_rate();
    let kls = KL_CASES.map(|k| k.kl);
    // The ramp without its catalog texts: they would ship in the wasm (~1.5 KB) for nothing.
    let ramp = Input { title: "", paper: "", note: "", ..INPUTS[0] };
    let ev = workloads::experiment(&Params::paper(), &ramp, &kls, dense, &mut |s| sum.add(s)).map_err(crate::js_err)?;
    Ok(vec![ev as f64, sum.sum])
}
