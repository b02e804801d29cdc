//! Schemas for the page: parameters, options, inputs, channels, scenarios, presets.

use crate::js::{self, Obj};
use crate::params_js::{params_from_js, params_to_js};
use fourws_core::params::OPTION_SPECS;
use fourws_core::{Params, Preset, ScenarioKind, CHANNELS, PARAM_SPECS};
use wasm_bindgen::prelude::*;

/// Every numeric parameter: `{name, unit, min, max, default, symbol, doc}`.
#[wasm_bindgen(js_name = paramSchema)]
pub fn param_schema() -> Result<JsValue, JsError> {
    Ok(js::array(PARAM_SPECS.iter().map(|s| {
        Obj::new()
            .str("name", s.name)
            .str("unit", s.unit)
            .num("min", s.min)
            .num("max", s.max)
            .num("default", s.default)
            .str("symbol", s.symbol)
            .str("doc", s.doc)
            .js()
    })))
}

/// The non-numeric options: `{name, values, default}`.
#[wasm_bindgen(js_name = optionSchema)]
pub fn option_schema() -> Result<JsValue, JsError> {
    let p = Params::paper();
    Ok(js::array(OPTION_SPECS.iter().map(|(name, values)| {
        Obj::new().str("name", name).set("values", js::strings(values)).str("default", p.option(name).unwrap_or("")).js()
    })))
}

struct InputSpec {
    name: &'static str,
    unit: &'static str,
    min: f64,
    max: f64,
    default: f64,
    step: f64,
    limit: f64,
    doc: &'static str,
}

/// The live inputs the page builds its sliders from.
#[wasm_bindgen(js_name = inputSchema)]
pub fn input_schema() -> Result<JsValue, JsError> {
    let steer_limit = fourws_core::inputs::STEER_MAX_RAD.to_degrees();
    let v = [
        InputSpec { name: "steer_deg", unit: "°", min: -10.0, max: 10.0, default: 0.0, step: 0.05, limit: steer_limit,
            doc: "front road-wheel angle δf; positive steers right" },
        InputSpec { name: "kl", unit: "-", min: -1.0, max: 1.0, default: 0.0, step: 0.01, limit: fourws_core::inputs::KL_MAX,
            doc: "rear/front steer ratio Kl: < 0 negative (opposite) phase, 0 2WS, > 0 positive (same) phase" },
        InputSpec { name: "speed_target_m_s", unit: "m/s", min: 0.0, max: 40.0, default: 20.0, step: 0.5,
            limit: fourws_core::inputs::SPEED_MAX_M_S, doc: "target speed; the car reaches it through its own drive and retarding torques" },
        InputSpec { name: "time_scale", unit: "×", min: 0.25, max: 2.0, default: 1.0, step: 0.25, limit: 2.0,
            doc: "simulated seconds per wall-clock second" },
    ];
    Ok(js::array(v.iter().map(|s| {
        Obj::new()
            .str("name", s.name)
            .str("unit", s.unit)
            .num("min", s.min)
            .num("max", s.max)
            .num("default", s.default)
            .num("step", s.step)
            .num("limit", s.limit)
            .str("doc", s.doc)
            .js()
    })))
}

/// The sample layout: `{name, unit, doc}` per channel.
#[wasm_bindgen(js_name = channelList)]
pub fn channel_list() -> Result<JsValue, JsError> {
    Ok(js::array(CHANNELS.iter().map(|c| Obj::new().str("name", c.name).str("unit", c.unit).str("doc", c.doc).js())))
}

/// The steering scenarios: `{name, doc, twoSided}` (twoSided: the steer swings ±A, not 0 → A).
#[wasm_bindgen(js_name = scenarioList)]
pub fn scenario_list() -> Result<JsValue, JsError> {
    Ok(js::array(
        ScenarioKind::ALL
            .iter()
            .filter(|k| **k != ScenarioKind::Table)
            .map(|k| Obj::new().str("name", k.name()).str("doc", k.describe()).set("twoSided", JsValue::from_bool(k.two_sided())).js()),
    ))
}

/// A named parameter set as a plain object (numbers and the option strings).
#[wasm_bindgen(js_name = presetParams)]
pub fn preset_params(name: &str) -> Result<JsValue, JsError> {
    let preset = Preset::from_name(name).ok_or_else(|| JsError::new(&format!("preset '{name}' is not one of: paper, damped")))?;
    Ok(params_to_js(&preset.params()))
}

/// Throws an Error naming the first bad field of `obj`; returns nothing when it is valid.
#[wasm_bindgen(js_name = validateParams)]
pub fn validate_params(obj: JsValue) -> Result<(), JsError> {
    params_from_js(&obj).map(|_| ())
}
