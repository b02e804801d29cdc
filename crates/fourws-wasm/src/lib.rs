//! # fourws-wasm
//!
//! A thin wasm-bindgen adapter over `fourws-core` for the page (see `API.md` beside this
//! crate). The per-frame path is one call: [`Simulator::advance`] steps every vehicle in
//! 1 ms RK4 substeps and writes samples into a buffer allocated once, which JS reads through
//! a `Float64Array` view of wasm memory. serde-wasm-bindgen is used only on rare paths
//! (schemas, parameters, experiments). JS must call `free()` on a `Simulator` it discards.
#![warn(missing_docs)]

mod bench_js;
mod experiments_js;
mod live;
mod params_js;
mod schema;

pub use bench_js::{bench_evaluate, bench_experiment, bench_ramp, bench_step};
pub use experiments_js::experiment_catalog;
pub use live::Simulator;

use fourws_core::experiments::{DENSE_ATOL, DENSE_RTOL};
use fourws_core::{channels, csv, run, run_dense, Inputs, Longitudinal, Method, RearSteer, RunConfig, Scenario, ScenarioKind, State};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

/// Version of this build (the crate version).
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// Hex digest of the core's golden run: equal on native and wasm when results are bit-identical.
#[wasm_bindgen(js_name = goldenDigest)]
pub fn golden_digest() -> Result<String, JsError> {
    Ok(format!("{:016x}", fourws_core::digest::golden_run_digest()))
}

/// Settings of a scripted scenario run (`scenarioCsv`, `runExperiment`).
#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct RunRequest {
    input: String,
    #[serde(default)]
    kl: f64,
    #[serde(default)]
    kls: Vec<f64>,
    #[serde(default = "default_speed")]
    speed: f64,
    #[serde(default = "default_duration")]
    duration: f64,
    #[serde(default = "default_dt")]
    dt: f64,
    #[serde(default = "default_amplitude")]
    amplitude_deg: f64,
    #[serde(default = "default_mode")]
    mode: String,
    #[serde(default)]
    throttle: f64,
    #[serde(default)]
    brake_torque: f64,
    #[serde(default = "default_every")]
    every: usize,
    #[serde(default)]
    params: Option<JsValueHolder>,
    /// `runExperiment` only: `'dense'` (default) or `'rk4'`.
    #[serde(default)]
    method: Option<String>,
}

/// Params arrive as an arbitrary JS object; they are decoded field by field (see params_js).
#[derive(Deserialize)]
#[serde(transparent)]
struct JsValueHolder(#[serde(with = "serde_wasm_bindgen::preserve")] JsValue);

fn default_speed() -> f64 {
    20.0
}
fn default_duration() -> f64 {
    10.0
}
fn default_dt() -> f64 {
    1.0e-3
}
fn default_amplitude() -> f64 {
    2.0
}
fn default_mode() -> String {
    "hold".to_string()
}
fn default_every() -> usize {
    1
}

fn js_err(e: impl core::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

impl RunRequest {
    fn parse(config: JsValue) -> Result<RunRequest, JsError> {
        serde_wasm_bindgen::from_value(config).map_err(|e| JsError::new(&format!("run settings: {e}")))
    }

    fn params(&self) -> Result<fourws_core::Params, JsError> {
        match &self.params {
            Some(p) => params_js::params_from_js(&p.0),
            None => Ok(fourws_core::Params::paper()),
        }
    }

    fn scenario(&self) -> Result<Scenario, JsError> {
        let kind = ScenarioKind::from_name(&self.input)
            .filter(|k| *k != ScenarioKind::Table)
            .ok_or_else(|| JsError::new(&format!("input '{}' is not one of: ramp, saw, halfsaw, step, sine, constant, none", self.input)))?;
        let sc = Scenario::new(kind).with_amplitude_deg(self.amplitude_deg);
        sc.validate().map_err(js_err)?;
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
        Err(JsError::new(&format!("speed = {speed} is outside its allowed range [0, 60] m/s")))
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
    let mut out = String::new();
    csv::write_header(&mut out).map_err(js_err)?;
    let mut fmt_err = None;
    run(&params, &State::straight(req.speed), &drive, &req.config(), |s| {
        if let Err(e) = csv::write_row(&mut out, s) {
            fmt_err = Some(e);
        }
    })
    .map_err(js_err)?;
    if let Some(e) = fmt_err {
        return Err(js_err(e));
    }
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
        let start = State::straight(req.speed);
        if dense {
            run_dense(&params, &start, &drive, &cfg, DENSE_RTOL, DENSE_ATOL, |s| out.extend_from_slice(s)).map_err(js_err)?;
        } else {
            run(&params, &start, &drive, &cfg, |s| out.extend_from_slice(s)).map_err(js_err)?;
        }
    }
    Ok(out)
}

pub use schema::{channel_list, input_schema, option_schema, param_schema, preset_params, scenario_list, validate_params};
