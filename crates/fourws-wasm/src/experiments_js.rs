//! `experimentCatalog()`: the paper's section-6 experiments (fourws-core `experiments`) as a
//! plain JS object, so that the page's experiments view draws the same figures, with the
//! same labels, colours and notes, as `fourws figures`.

use fourws_core::experiments::{
    self, Axis, Figure, FigureNote, Input, KlCase, Reference, FIGURES, INPUTS, KL_CASES,
};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// The whole catalog; field names are camelCase in JS.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct Catalog {
    speed_mps: f64,
    amplitude_deg: f64,
    duration_s: f64,
    dt_s: f64,
    plot_every: usize,
    page_method: &'static str,
    notes_checked_for: &'static str,
    kls: Vec<KlJs>,
    reference_colour: &'static str,
    inputs: Vec<InputJs>,
    figures: Vec<FigureJs>,
}

#[derive(Serialize)]
struct KlJs {
    kl: f64,
    label: &'static str,
    colour: &'static str,
}

#[derive(Serialize)]
struct InputJs {
    id: &'static str,
    title: &'static str,
    paper: &'static str,
    note: &'static str,
}

#[derive(Serialize)]
struct AxisJs {
    channel: &'static str,
    label: &'static str,
    unit: &'static str,
    scale: f64,
}

#[derive(Serialize)]
struct ReferenceJs {
    channel: &'static str,
    label: &'static str,
}

#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct NoteJs {
    paper_figure: Option<u8>,
    paper: &'static str,
    model: &'static str,
}

#[derive(Serialize)]
struct FigureJs {
    id: &'static str,
    title: &'static str,
    x: AxisJs,
    y: AxisJs,
    reference: Option<ReferenceJs>,
    /// One per input, in `inputs` order.
    notes: Vec<NoteJs>,
}

fn kl(k: &KlCase) -> KlJs {
    KlJs { kl: k.kl, label: k.label, colour: k.colour }
}

fn input(i: &Input) -> InputJs {
    InputJs { id: i.id, title: i.title, paper: i.paper, note: i.note }
}

fn axis(a: &Axis) -> AxisJs {
    AxisJs { channel: a.channel, label: a.label, unit: a.unit, scale: a.scale }
}

fn reference(r: &Reference) -> ReferenceJs {
    ReferenceJs { channel: r.channel, label: r.label }
}

fn note(n: &FigureNote) -> NoteJs {
    NoteJs { paper_figure: n.paper_figure, paper: n.paper, model: n.model }
}

fn figure(f: &Figure) -> FigureJs {
    FigureJs {
        id: f.id,
        title: f.title,
        x: axis(&f.x),
        y: axis(&f.y),
        reference: f.reference.as_ref().map(reference),
        notes: f.notes.iter().map(note).collect(),
    }
}

pub(crate) fn catalog() -> Catalog {
    Catalog {
        speed_mps: experiments::SPEED_M_S,
        amplitude_deg: experiments::AMPLITUDE_DEG,
        duration_s: experiments::DURATION_S,
        dt_s: experiments::DT_S,
        plot_every: experiments::PLOT_EVERY,
        page_method: experiments::DENSE_METHOD,
        notes_checked_for: experiments::NOTES_CHECKED_FOR,
        kls: KL_CASES.iter().map(kl).collect(),
        reference_colour: experiments::REFERENCE_COLOUR,
        inputs: INPUTS.iter().map(input).collect(),
        figures: FIGURES.iter().map(figure).collect(),
    }
}

/// The paper's section-6 experiments: `{speedMps, amplitudeDeg, durationS, dtS, plotEvery,
/// pageMethod (how `runExperiment` integrates by default, in words), notesCheckedFor, kls: [{kl, label, colour}], referenceColour, inputs: [{id, title, paper, note}],
/// figures: [{id, title, x: {channel, label, unit, scale}, y: {..}, reference: {channel, label} | null,
/// notes: [{paperFigure, paper, model}] (one per input, in inputs order)}]}`.
#[wasm_bindgen(js_name = experimentCatalog)]
pub fn experiment_catalog() -> Result<JsValue, JsError> {
    catalog().serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(crate::js_err)
}
