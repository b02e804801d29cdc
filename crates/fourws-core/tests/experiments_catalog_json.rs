//! The experiments catalog as the page reads it (`experiments-catalog.json`, written by
//! `write_catalog_json`): valid JSON whose camelCase fields mirror the core's experiments consts,
//! one note per input, channel names that exist. (It replaced the wasm export
//! `experimentCatalog()`, whose text the main page's wasm no longer carries.)

use fourws_core::experiments::{self, write_catalog_json, FIGURES, INPUTS, KL_CASES};
use fourws_core::CHANNELS;
use serde_json::Value;

fn catalog() -> Value {
    let mut s = String::new();
    write_catalog_json(&mut s).unwrap();
    serde_json::from_str(&s).unwrap_or_else(|e| panic!("not JSON: {e}\n{s}"))
}

fn text<'a>(v: &'a Value, key: &str) -> &'a str {
    v[key].as_str().unwrap_or_else(|| panic!("{key} is not a string in {v}"))
}

#[test]
fn the_catalog_mirrors_the_core_experiments() {
    let c = catalog();
    assert_eq!(c["speedMps"].as_f64(), Some(experiments::SPEED_M_S));
    assert_eq!(c["amplitudeDeg"].as_f64(), Some(experiments::AMPLITUDE_DEG));
    assert_eq!(c["durationS"].as_f64(), Some(experiments::DURATION_S));
    assert_eq!(c["dtS"].as_f64(), Some(experiments::DT_S));
    assert_eq!(c["plotEvery"].as_u64(), Some(experiments::PLOT_EVERY as u64));
    assert_eq!(text(&c, "pageMethod"), experiments::DENSE_METHOD);
    assert_eq!(text(&c, "notesCheckedFor"), experiments::NOTES_CHECKED_FOR);
    assert_eq!(text(&c, "referenceColour"), experiments::REFERENCE_COLOUR);

    let kls = c["kls"].as_array().unwrap();
    assert_eq!(kls.len(), KL_CASES.len());
    for (k, case) in kls.iter().zip(KL_CASES.iter()) {
        assert_eq!(k["kl"].as_f64(), Some(case.kl));
        assert_eq!(text(k, "label"), case.label);
        assert_eq!(text(k, "colour"), case.colour);
    }
    let inputs = c["inputs"].as_array().unwrap();
    assert_eq!(inputs.len(), INPUTS.len());
    for (i, core) in inputs.iter().zip(INPUTS.iter()) {
        assert_eq!((text(i, "id"), text(i, "title"), text(i, "paper"), text(i, "note")), (core.id, core.title, core.paper, core.note));
    }
    let names: Vec<&str> = CHANNELS.iter().map(|c| c.name).collect();
    let figures = c["figures"].as_array().unwrap();
    assert_eq!(figures.len(), FIGURES.len());
    for (f, core) in figures.iter().zip(FIGURES.iter()) {
        assert_eq!(text(f, "id"), core.id);
        assert_eq!(text(f, "title"), core.title);
        for (key, a) in [("x", core.x), ("y", core.y)] {
            let v = &f[key];
            assert!(names.contains(&text(v, "channel")), "{}: {key} channel", core.id);
            assert_eq!((text(v, "channel"), text(v, "label"), text(v, "unit")), (a.channel, a.label, a.unit));
            assert_eq!(v["scale"].as_f64(), Some(a.scale), "{}: {key} scale", core.id);
        }
        match core.reference {
            None => assert!(f["reference"].is_null(), "{}: reference is null when absent", core.id),
            Some(r) => {
                assert_eq!((text(&f["reference"], "channel"), text(&f["reference"], "label")), (r.channel, r.label));
                assert!(names.contains(&r.channel));
            }
        }
        let notes = f["notes"].as_array().unwrap();
        assert_eq!(notes.len(), INPUTS.len(), "{}: one note per input", core.id);
        for (n, cn) in notes.iter().zip(core.notes.iter()) {
            assert_eq!(n["paperFigure"].as_u64().map(|v| v as u8), cn.paper_figure, "{}: paperFigure", core.id);
            assert_eq!(text(n, "paper"), cn.paper);
            assert_eq!(text(n, "model"), cn.model);
        }
    }
}
