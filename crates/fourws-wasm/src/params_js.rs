//! Parameters from JS objects, field by field, so that every error names its field.

use crate::js;
use fourws_core::params::{spec_of, OPTION_SPECS};
use fourws_core::Params;
use wasm_bindgen::prelude::*;

/// Paper defaults overridden by the fields of `obj`; unknown fields, wrong types and
/// out-of-range values throw an Error naming the field (the first bad one, in the object's order).
pub(crate) fn params_from_js(obj: &JsValue) -> Result<Params, JsError> {
    let mut p = Params::paper();
    if obj.is_undefined() || obj.is_null() {
        return Ok(p);
    }
    if !js::is_plain_object(obj) {
        return Err(JsError::new("parameters must be an object of name: value"));
    }
    for name in js::keys(obj) {
        let value = js::get(obj, &name);
        let is_option = OPTION_SPECS.iter().any(|(n, _)| *n == name);
        match (value.as_f64(), value.as_string()) {
            (Some(x), _) if spec_of(&name).is_some() => p.set(&name, x).map_err(crate::js_err)?,
            (_, Some(s)) if is_option => p.set_option(&name, &s).map_err(crate::js_err)?,
            _ if spec_of(&name).is_some() => {
                return Err(JsError::new(&format!("parameter {name} must be a number")));
            }
            _ if is_option => {
                let allowed = OPTION_SPECS.iter().find(|(n, _)| *n == name).map(|(_, v)| v.join(", ")).unwrap_or_default();
                return Err(JsError::new(&format!("option {name} must be one of: {allowed}")));
            }
            _ => return Err(JsError::new(&format!("unknown parameter '{name}'"))),
        }
    }
    p.validate().map_err(crate::js_err)?;
    Ok(p)
}

/// `p` as a plain object: every numeric field, then the options as strings (as `fourws params`).
pub(crate) fn params_to_js(p: &Params) -> JsValue {
    let mut o = js::Obj::new();
    for (spec, value) in fourws_core::PARAM_SPECS.iter().zip(p.values()) {
        o = o.num(spec.name, value);
    }
    for (name, _) in OPTION_SPECS {
        o = o.str(name, p.option(name).unwrap_or(""));
    }
    o.js()
}
