//! Parameters from JS objects, field by field, so that every error names its field.

use fourws_core::params::{spec_of, OPTION_SPECS};
use fourws_core::Params;
use serde::Deserialize;
use std::collections::BTreeMap;
use wasm_bindgen::prelude::*;

#[derive(Deserialize)]
#[serde(untagged)]
enum Value {
    Number(f64),
    Text(String),
    Other(serde::de::IgnoredAny),
}

/// Paper defaults overridden by the fields of `obj`; unknown fields, wrong types and
/// out-of-range values throw an Error naming the field.
pub(crate) fn params_from_js(obj: &JsValue) -> Result<Params, JsError> {
    let mut p = Params::paper();
    if obj.is_undefined() || obj.is_null() {
        return Ok(p);
    }
    let fields: BTreeMap<String, Value> = serde_wasm_bindgen::from_value(obj.clone())
        .map_err(|_| JsError::new("parameters must be an object of name: value"))?;
    for (name, value) in fields {
        let is_option = OPTION_SPECS.iter().any(|(n, _)| *n == name);
        match value {
            Value::Number(x) if spec_of(&name).is_some() => p.set(&name, x).map_err(crate::js_err)?,
            Value::Text(s) if is_option => p.set_option(&name, &s).map_err(crate::js_err)?,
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
