//! Plain JS values in and out on the rare paths (schemas, parameters, run settings, the
//! experiments catalog), through `js_sys::Reflect` rather than serde: the adapter's release
//! wasm stays small (serde and serde-wasm-bindgen were a quarter of it), and the errors still
//! name the field.

use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

/// A plain object, filled field by field in order.
pub(crate) struct Obj(Object);

impl Obj {
    pub(crate) fn new() -> Obj {
        Obj(Object::new())
    }

    #[inline(never)]
    pub(crate) fn set(self, key: &str, value: JsValue) -> Obj {
        // Setting a data property of a fresh plain object cannot fail.
        let _ = Reflect::set(&self.0, &JsValue::from_str(key), &value);
        self
    }

    #[inline(never)]
    pub(crate) fn str(self, key: &str, value: &str) -> Obj {
        self.set(key, JsValue::from_str(value))
    }

    #[inline(never)]
    pub(crate) fn num(self, key: &str, value: f64) -> Obj {
        self.set(key, JsValue::from_f64(value))
    }

    pub(crate) fn js(self) -> JsValue {
        self.0.into()
    }
}

/// A JS array of the values.
pub(crate) fn array(values: impl IntoIterator<Item = JsValue>) -> JsValue {
    let a = Array::new();
    for v in values {
        a.push(&v);
    }
    a.into()
}

/// A JS array of strings.
pub(crate) fn strings(values: &[&str]) -> JsValue {
    array(values.iter().map(|s| JsValue::from_str(s)))
}

/// Whether `v` is a non-null object that is not an array (what `{...}` gives).
pub(crate) fn is_plain_object(v: &JsValue) -> bool {
    v.is_object() && !Array::is_array(v)
}

/// The own enumerable keys of object `v`.
pub(crate) fn keys(v: &JsValue) -> Vec<String> {
    if !v.is_object() {
        return Vec::new();
    }
    Object::keys(v.unchecked_ref::<Object>()).iter().filter_map(|k| k.as_string()).collect()
}

/// Field `key` of object `v` (undefined when absent).
pub(crate) fn get(v: &JsValue, key: &str) -> JsValue {
    Reflect::get(v, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

/// Reads the fields of a settings object, each error prefixed with `what` and naming the field.
pub(crate) struct Fields<'a> {
    obj: &'a JsValue,
    what: &'a str,
}

impl<'a> Fields<'a> {
    /// `obj` must be a plain object with no keys outside `allowed`.
    pub(crate) fn new(obj: &'a JsValue, what: &'a str, allowed: &[&str]) -> Result<Fields<'a>, JsError> {
        if !is_plain_object(obj) {
            return Err(JsError::new(&format!("{what}: expected an object of settings")));
        }
        for k in keys(obj) {
            if !allowed.contains(&k.as_str()) {
                let list = allowed.iter().map(|a| format!("`{a}`")).collect::<Vec<_>>().join(", ");
                return Err(JsError::new(&format!("{what}: unknown field `{k}`, expected one of {list}")));
            }
        }
        Ok(Fields { obj, what })
    }

    /// The field, or `None` when it is absent or undefined.
    #[inline(never)]
    pub(crate) fn value(&self, key: &str) -> Option<JsValue> {
        let v = get(self.obj, key);
        (!v.is_undefined()).then_some(v)
    }

    #[inline(never)]
    pub(crate) fn num(&self, key: &str, default: f64) -> Result<f64, JsError> {
        match self.value(key) {
            None => Ok(default),
            Some(v) => v.as_f64().ok_or_else(|| JsError::new(&format!("{}: {key} must be a number", self.what))),
        }
    }

    #[inline(never)]
    pub(crate) fn whole(&self, key: &str, default: usize) -> Result<usize, JsError> {
        let x = self.num(key, default as f64)?;
        if x.is_finite() && x >= 0.0 && x.fract() == 0.0 && x <= u32::MAX as f64 {
            Ok(x as usize)
        } else {
            Err(JsError::new(&format!("{}: {key} must be a whole number, not {}", self.what, crate::num::Disp(x))))
        }
    }

    #[inline(never)]
    pub(crate) fn string(&self, key: &str) -> Result<Option<String>, JsError> {
        match self.value(key) {
            None => Ok(None),
            Some(v) if v.is_null() => Ok(None),
            Some(v) => v.as_string().map(Some).ok_or_else(|| JsError::new(&format!("{}: {key} must be a string", self.what))),
        }
    }

    #[inline(never)]
    pub(crate) fn required_string(&self, key: &str) -> Result<String, JsError> {
        self.string(key)?.ok_or_else(|| JsError::new(&format!("{}: missing field `{key}`", self.what)))
    }

    #[inline(never)]
    pub(crate) fn numbers(&self, key: &str) -> Result<Vec<f64>, JsError> {
        let Some(v) = self.value(key) else { return Ok(Vec::new()) };
        let bad = || JsError::new(&format!("{}: {key} must be an array of numbers", self.what));
        let a = v.dyn_into::<Array>().map_err(|_| bad())?;
        a.iter().map(|x| x.as_f64().ok_or_else(bad)).collect()
    }
}
