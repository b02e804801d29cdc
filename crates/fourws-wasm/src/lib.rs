//! # fourws-wasm
//!
//! A thin wasm-bindgen adapter over `fourws-core` for the page (see `API.md` beside this
//! crate). The per-frame path is one call: [`Simulator::advance`] steps every vehicle in
//! 1 ms RK4 substeps and writes samples into a buffer allocated once, which JS reads through
//! a `Float64Array` view of wasm memory. Plain JS objects (schemas, parameters, run settings,
//! the experiments catalog) are read and built with `js_sys::Reflect` on those rare paths
//! (js.rs), not serde, which keeps the wasm small. JS must call `free()` on a `Simulator` it
//! discards.
#![warn(missing_docs)]

mod bench_js;
mod js;
mod live;
#[doc(hidden)]
pub mod num;
mod params_js;
mod schema;
#[cfg(target_arch = "wasm32")]
mod small_alloc;

#[cfg(target_arch = "wasm32")]
#[global_allocator]
static ALLOC: small_alloc::SmallAlloc = small_alloc::SmallAlloc::new();

pub use bench_js::{bench_evaluate, bench_experiment, bench_ramp, bench_step};
pub use live::Simulator;

use fourws_core::experiments::{DENSE_ATOL, DENSE_RTOL};
use fourws_core::scenario::ScenarioDrive;
use fourws_core::{
    channels, csv, Inputs, Longitudinal, Method, Params, RearSteer, RunConfig, Sample, Scenario, ScenarioKind,
    State,
};
use wasm_bindgen::prelude::*;

/// Version of this build (the crate version).
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Hex digest of the core's golden run: equal on native and wasm when results are bit-identical.
/// For the wasm tests (wasm-bindgen-test, in Node and Chromium), which call it from Rust; it is
/// not exported to JS, so the release build leaves its run out (the page has no use for it, and
/// the scenario CSV, byte for byte the CLI's, checks the same in the page tests).
pub fn golden_digest() -> String {
    format!("{:016x}", fourws_core::digest::golden_run_digest())
}

/// Settings of a scripted scenario run (`scenarioCsv`, `runExperiment`).
struct RunRequest {
    input: String,
    kl: f64,
    kls: Vec<f64>,
    speed: f64,
    duration: f64,
    dt: f64,
    amplitude_deg: f64,
    mode: String,
    throttle: f64,
    brake_torque: f64,
    every: usize,
    /// Params arrive as an arbitrary JS object; they are decoded field by field (see params_js).
    params: Option<JsValue>,
    /// `runExperiment` only: `'dense'` (default) or `'rk4'`.
    method: Option<String>,
}

const RUN_FIELDS: [&str; 13] = [
    "input", "kl", "kls", "speed", "duration", "dt", "amplitudeDeg", "mode", "throttle", "brakeTorque", "every", "params",
    "method",
];

/// A core error as a JS Error, with the CLI's text (numbers formatted through JS: num.rs).
fn js_err(e: fourws_core::Error) -> JsError {
    JsError::new(&num::error_text(&e))
}

fn fmt_err(_: core::fmt::Error) -> JsError {
    JsError::new("the CSV text could not be written")
}

impl RunRequest {
    fn parse(config: JsValue) -> Result<RunRequest, JsError> {
        let f = js::Fields::new(&config, "run settings", &RUN_FIELDS)?;
        Ok(RunRequest {
            input: f.required_string("input")?,
            kl: f.num("kl", 0.0)?,
            kls: f.numbers("kls")?,
            speed: f.num("speed", 20.0)?,
            duration: f.num("duration", 10.0)?,
            dt: f.num("dt", 1.0e-3)?,
            amplitude_deg: f.num("amplitudeDeg", 2.0)?,
            mode: f.string("mode")?.unwrap_or_else(|| "hold".to_string()),
            throttle: f.num("throttle", 0.0)?,
            brake_torque: f.num("brakeTorque", 0.0)?,
            every: f.whole("every", 1)?,
            params: f.value("params"),
            method: f.string("method")?,
        })
    }

    fn params(&self) -> Result<fourws_core::Params, JsError> {
        match &self.params {
            Some(p) => params_js::params_from_js(p),
            None => Ok(fourws_core::Params::paper()),
        }
    }

    fn scenario(&self) -> Result<Scenario<'static>, JsError> {
        let kind = ScenarioKind::from_name(&self.input)
            .filter(|k| *k != ScenarioKind::Table)
            .ok_or_else(|| JsError::new(&format!("input '{}' is not one of: ramp, saw, halfsaw, step, sine, constant, none", self.input)))?;
        let sc = Scenario::new(kind).with_amplitude_deg(self.amplitude_deg);
        sc.validate().map_err(js_err)?;
        if let Some(t0) = sc.start_s().filter(|&t0| t0 >= self.duration) {
            return Err(JsError::new(&format!(
                "duration = {} s ends before the {} input starts at t0 = {} s: give a longer duration",
                num::Disp(self.duration),
                self.input,
                num::Disp(t0)
            )));
        }
        Ok(sc)
    }

    fn longitudinal(&self) -> Result<Longitudinal, JsError> {
        Ok(match self.mode.as_str() {
            "hold" => Longitudinal::Hold,
            "throttle" => Longitudinal::Throttle { throttle: self.throttle },
            "brake" => Longitudinal::Brake { torque_nm: self.brake_torque },
            "track" => Longitudinal::Track { target_m_s: self.speed },
            other => return Err(JsError::new(&format!("mode '{other}' is not one of: hold, throttle, brake, track"))),
        })
    }

    fn config(&self) -> RunConfig {
        RunConfig { duration_s: self.duration, dt_s: self.dt, method: Method::Rk4, every: self.every }
    }
}

fn check_speed(speed: f64) -> Result<(), JsError> {
    if speed.is_finite() && (0.0..=fourws_core::inputs::SPEED_MAX_M_S).contains(&speed) {
        Ok(())
    } else {
        Err(JsError::new(&format!("speed = {} is outside its allowed range [0, 60] m/s", num::Disp(speed))))
    }
}

/// CSV of a scenario run, byte-identical to `fourws simulate` with the same settings.
#[wasm_bindgen(js_name = scenarioCsv)]
pub fn scenario_csv(config: JsValue) -> Result<String, JsError> {
    let req = RunRequest::parse(config)?;
    if req.method.as_deref().is_some_and(|m| m != "rk4") {
        return Err(JsError::new("scenarioCsv runs RK4 only (as fourws simulate): method must be 'rk4' or absent"));
    }
    let params = req.params()?;
    let sc = req.scenario()?;
    check_speed(req.speed)?;
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(req.kl), longitudinal: req.longitudinal()? };
    let drive = sc.drive(base);
    if drive.steers_a_car_held_at_rest(req.speed) {
        return Err(JsError::new(&format!(
            "speed = 0 in hold mode holds the car at rest, so the {} input steers wheels that never roll: give a speed above 0",
            req.input
        )));
    }
    let mut out = String::new();
    csv::write_header(&mut out).map_err(fmt_err)?;
    run_scenario(&params, &State::straight(req.speed), &drive, &req.config(), false, &mut |s| num::csv_row(&mut out, s))?;
    Ok(out)
}

/// The paper's experiments: one scenario in hold mode for several Kl at once.
/// Returns `[vehicle][sample][channel]` as a fresh Float64Array. `method: 'dense'` (default):
/// Dormand–Prince 5(4) with the samples from its continuous extension (fourws-core
/// `run_dense`, the page's tolerances), about 13× cheaper than `'rk4'` (RK4 at `dt`, as the CLI),
/// with curves that agree with it to well within plotting accuracy.
#[wasm_bindgen(js_name = runExperiment)]
pub fn run_experiment(config: JsValue) -> Result<Vec<f64>, JsError> {
    let req = RunRequest::parse(config)?;
    let params = req.params()?;
    let sc = req.scenario()?;
    check_speed(req.speed)?;
    if req.kls.is_empty() || req.kls.len() > 8 {
        return Err(JsError::new("kls must hold 1 to 8 ratios"));
    }
    let dense = match req.method.as_deref() {
        None | Some("dense") => true,
        Some("rk4") => false,
        Some(other) => return Err(JsError::new(&format!("method '{other}' is not one of: dense, rk4"))),
    };
    let cfg = req.config();
    let per_vehicle = (cfg.steps() as usize / cfg.every.max(1) + 1) * channels::N_CHANNELS;
    let mut out = Vec::with_capacity(per_vehicle * req.kls.len());
    for &kl in &req.kls {
        let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(kl), longitudinal: req.longitudinal()? };
        let drive = sc.drive(base);
        run_scenario(&params, &State::straight(req.speed), &drive, &cfg, dense, &mut |s| out.extend_from_slice(s))?;
    }
    Ok(out)
}

/// RK4 (as the CLI) or dense Dormand–Prince (the page's tolerances) into `emit`, through the
/// core's one non-generic instance (which the timing exports of bench_js.rs use too).
fn run_scenario(
    params: &Params,
    start: &State,
    drive: &ScenarioDrive,
    cfg: &RunConfig,
    dense: bool,
    emit: &mut dyn FnMut(&Sample),
) -> Result<(), JsError> {
    fourws_core::run_scenario(params, start, drive, cfg, dense.then_some((DENSE_RTOL, DENSE_ATOL)), emit).map_err(js_err)?;
    Ok(())
}

pub use schema::{channel_list, input_schema, option_schema, param_schema, preset_params, scenario_list, validate_params};
