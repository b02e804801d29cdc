//! `experimentCatalog()` under wasm-bindgen-test (Node and headless Chromium): the JS object
//! mirrors fourws-core's `experiments` consts, with camelCase keys, one note per input and
//! channel names that `channelList()` knows.
#![cfg(target_arch = "wasm32")]

use fourws_core::experiments::{FIGURES, INPUTS, KL_CASES};
use fourws_wasm::*;
use js_sys::{Array, Reflect};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

fn get(o: &JsValue, key: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(key)).unwrap()
}

fn array(o: &JsValue, key: &str) -> Array {
    get(o, key).dyn_into::<Array>().unwrap_or_else(|_| panic!("{key} is not an array"))
}

fn string(o: &JsValue, key: &str) -> String {
    get(o, key).as_string().unwrap_or_else(|| panic!("{key} is not a string"))
}

#[wasm_bindgen_test]
fn the_catalog_mirrors_the_core_experiments() {
    let c = experiment_catalog().unwrap();
    assert_eq!(get(&c, "speedMps").as_f64(), Some(20.0));
    assert_eq!(get(&c, "amplitudeDeg").as_f64(), Some(2.0));
    assert_eq!(get(&c, "durationS").as_f64(), Some(10.0));
    assert_eq!(get(&c, "dtS").as_f64(), Some(1.0e-3));
    assert_eq!(get(&c, "plotEvery").as_f64(), Some(10.0));
    assert!(string(&c, "referenceColour").starts_with('#'));

    let kls = array(&c, "kls");
    assert_eq!(kls.length() as usize, KL_CASES.len());
    for (k, case) in kls.iter().zip(KL_CASES.iter()) {
        assert_eq!(get(&k, "kl").as_f64(), Some(case.kl));
        assert_eq!(string(&k, "label"), case.label);
        assert_eq!(string(&k, "colour"), case.colour);
    }

    let inputs = array(&c, "inputs");
    let ids: Vec<String> = inputs.iter().map(|i| string(&i, "id")).collect();
    assert_eq!(ids, INPUTS.iter().map(|i| i.id).collect::<Vec<_>>());
    for i in inputs.iter() {
        assert!(!string(&i, "title").is_empty() && !string(&i, "note").is_empty() && !string(&i, "paper").is_empty());
    }

    let channels = channel_list().unwrap().dyn_into::<Array>().unwrap();
    let names: Vec<String> = channels.iter().map(|ch| string(&ch, "name")).collect();
    let figures = array(&c, "figures");
    assert_eq!(figures.length() as usize, FIGURES.len());
    for (f, core) in figures.iter().zip(FIGURES.iter()) {
        assert_eq!(string(&f, "id"), core.id);
        for axis in ["x", "y"] {
            let a = get(&f, axis);
            assert!(names.contains(&string(&a, "channel")), "{}: {axis} channel", core.id);
            assert!(string(&a, "label").ends_with(&format!("({})", string(&a, "unit"))));
            assert!(get(&a, "scale").as_f64().unwrap() > 0.0);
        }
        let r = get(&f, "reference");
        assert_eq!(r.is_null(), core.reference.is_none(), "{}: reference is null when absent", core.id);
        if !r.is_null() {
            assert!(names.contains(&string(&r, "channel")));
        }
        let notes = array(&f, "notes");
        assert_eq!(notes.length() as usize, INPUTS.len(), "{}: one note per input", core.id);
        for (n, cn) in notes.iter().zip(core.notes.iter()) {
            let pf = get(&n, "paperFigure");
            assert_eq!(pf.as_f64().map(|v| v as u8), cn.paper_figure, "{}: paperFigure", core.id);
            assert_eq!(string(&n, "paper"), cn.paper);
            assert_eq!(string(&n, "model"), cn.model);
        }
    }
}
