//! `index.html`: every figure written, grouped by input, each with what the paper reports and
//! what the model shows. Self-contained (inline style, the SVGs beside it); all text escaped.

use super::{file_name, plot, InputRuns, Settings};
use crate::numfmt::sig;
use fourws_core::experiments::{self, FIGURES, KL_CASES, REFERENCE_COLOUR};
use std::fmt::Write as _;

/// `text` with the five HTML-special characters escaped (safe in text and in attributes).
pub fn escape(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            _ => s.push(ch),
        }
    }
    s
}

/// Whether the notes apply to these settings, in a sentence.
fn applicability(settings: &Settings) -> String {
    let checked = format!(
        "The notes were checked by the test suite for the {}.",
        experiments::NOTES_CHECKED_FOR
    );
    let speed = settings.speed_m_s;
    let vehicle = if settings.paper_params {
        String::new()
    } else {
        let v = &settings.vehicle;
        if v.is_preset() {
            format!("the {} preset", v.preset.name())
        } else {
            format!("the vehicle {}", v.origin())
        }
    };
    // The paper's car has neither roll nor pitch damping, and some notes are about that.
    let p = &settings.vehicle.params;
    let damped = if p.c_roll_nms_per_rad > 0.0 || p.c_pitch_nms_per_rad > 0.0 {
        " (with damping, the remarks on undamped roll and pitch do not apply)"
    } else {
        ""
    };
    let differs = match (settings.paper_params, speed == experiments::SPEED_M_S, speed == 10.0 || speed == 30.0) {
        (true, true, _) => return format!("{checked} They apply to these figures."),
        (true, false, true) => format!(
            "these figures are at {} m/s, so the orderings apply but the numbers quoted (at 20 m/s) do not",
            sig(speed, 6)
        ),
        (true, false, false) => format!("these figures are at {} m/s, where they were not checked", sig(speed, 6)),
        (false, _, _) => format!("these figures use {vehicle} at {} m/s, where they were not checked{damped}", sig(speed, 6)),
    };
    format!("{checked} But {differs}: read the figures themselves.")
}

/// The page.
pub fn html(all: &[InputRuns], settings: &Settings) -> String {
    let mut h = String::new();
    let title = "2WS and 4WS compared: the experiments of Han & Dai (2008), section 6";
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{}</title>\n\
         <style>\n\
         body {{ font-family: system-ui, sans-serif; max-width: 60rem; margin: 2rem auto; padding: 0 1rem; \
         line-height: 1.45; color: #222; }}\n\
         figure {{ margin: 2rem 0; }}\n\
         figure img {{ max-width: 100%; height: auto; border: 1px solid #ddd; }}\n\
         figcaption p {{ margin: 0.3rem 0; }}\n\
         .key > span {{ display: inline-block; margin-right: 1.2rem; }}\n\
         .swatch {{ display: inline-block; width: 1.6rem; height: 0.25rem; vertical-align: middle; margin-right: 0.4rem; }}\n\
         .caveat {{ background: #f6f6f0; border-left: 4px solid {}; padding: 0.5rem 0.8rem; }}\n\
         </style>\n</head>\n<body>\n<h1>{}</h1>\n",
        escape(title),
        escape(REFERENCE_COLOUR),
        escape(title)
    );
    let vehicle = format!("vehicle {}", settings.vehicle.origin());
    let _ = writeln!(
        h,
        "<p>Made by <code>fourws figures</code> {}: each steering input run three times, with the rear wheels \
         steered δr = Kl·δf at Kl = −0.3, 0 and +0.3; front amplitude {}°, speed held at {} m/s, {} s, \
         RK4 at {} ms; {}. The paper's own figures are not available to us: what it reports comes from its \
         text, and its inputs are reconstructed from its description (each input's note says how).</p>",
        escape(env!("CARGO_PKG_VERSION")),
        sig(experiments::AMPLITUDE_DEG, 6),
        sig(settings.speed_m_s, 6),
        sig(experiments::DURATION_S, 6),
        sig(experiments::DT_S * 1000.0, 6),
        escape(&vehicle)
    );
    let _ = writeln!(
        h,
        "<p class=\"caveat\">{}</p>",
        escape(&applicability(settings))
    );
    h.push_str("<p class=\"key\">");
    for case in &KL_CASES {
        let _ = write!(
            h,
            "<span><span class=\"swatch\" style=\"background:{}\"></span>{}</span>",
            escape(case.colour),
            escape(case.label)
        );
    }
    h.push_str("</p>\n<nav><ul>\n");
    for r in all {
        let _ = writeln!(
            h,
            "<li><a href=\"#{}\">{}</a> (paper {})</li>",
            escape(r.input.id),
            escape(r.input.title),
            escape(r.input.paper)
        );
    }
    h.push_str("</ul></nav>\n");
    for r in all {
        let input = r.input;
        let _ = write!(
            h,
            "<section id=\"{}\">\n<h2>{} <small>(paper {})</small></h2>\n<p>{}</p>\n",
            escape(input.id),
            escape(input.title),
            escape(input.paper),
            escape(input.note)
        );
        for fig in &FIGURES {
            let note = fig.note(input);
            let file = file_name(input, fig.id);
            let paper_fig = note
                .paper_figure
                .map(|n| format!(" (paper Fig. {n})"))
                .unwrap_or_default();
            let _ = write!(
                h,
                "<figure id=\"{}\">\n<img src=\"{}\" alt=\"{}\" width=\"{}\" height=\"{}\">\n\
                 <figcaption>\n<p><strong>{}</strong>{}</p>\n<p><em>Paper:</em> {}</p>\n<p><em>This model:</em> {}</p>\n\
                 </figcaption>\n</figure>\n",
                escape(file.trim_end_matches(".svg")),
                escape(&file),
                escape(&plot::caption(fig, r, settings)),
                plot::SIZE.0,
                plot::SIZE.1,
                escape(fig.title),
                escape(&paper_fig),
                escape(note.paper),
                escape(note.model)
            );
        }
        h.push_str("</section>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::escape;

    #[test]
    fn escapes_markup() {
        assert_eq!(
            escape("a < b & \"c\" > 'd'"),
            "a &lt; b &amp; &quot;c&quot; &gt; &#39;d&#39;"
        );
        assert_eq!(escape("Kl = −0.3 (négative)"), "Kl = −0.3 (négative)");
    }
}
