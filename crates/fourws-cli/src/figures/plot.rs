//! One figure as an SVG document, drawn with plotters' SVG backend: a title, axis labels
//! with units, ticks, one line per Kl in its colour (plus the reference line, if the figure
//! has one), and a legend in the corner the data leaves most free.
//!
//! plotters writes text as `<text>` elements (the viewer picks the font) and each series as
//! one `<polyline>` in screen coordinates.

use super::{InputRuns, Settings};
use crate::numfmt::sig;
use fourws_core::experiments::{Figure, KL_CASES, REFERENCE_COLOUR};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Size of every figure, px.
pub const SIZE: (u32, u32) = (820, 520);
/// Font family of every text.
const FONT: &str = "sans-serif";

/// One line: legend label, colour, points in display units.
struct Series {
    label: &'static str,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
}

/// `#rrggbb` → colour (black if malformed: the core's unit tests check every colour).
fn colour(hex: &str) -> RGBColor {
    let byte = |i: usize| {
        hex.get(i..i + 2)
            .and_then(|h| u8::from_str_radix(h, 16).ok())
            .unwrap_or(0)
    };
    RGBColor(byte(1), byte(3), byte(5))
}

/// The y of a point as plotted: a downward axis (the path's Y) is drawn as its negative, and
/// its tick labels negated back, so that larger values sit lower.
fn plotted_y_sign(fig: &Figure) -> f64 {
    if fig.y.downward { -1.0 } else { 1.0 }
}

fn series(fig: &Figure, runs: &InputRuns) -> Vec<Series> {
    let sign = plotted_y_sign(fig);
    let mut out: Vec<Series> = KL_CASES
        .iter()
        .zip(&runs.runs)
        .map(|(case, run)| Series {
            label: case.label,
            colour: colour(case.colour),
            points: run
                .iter()
                .map(|s| (fig.x.value(s), sign * fig.y.value(s)))
                .collect(),
        })
        .collect();
    if let (Some(reference), Some(run)) = (fig.reference, runs.runs.get(1)) {
        out.push(Series {
            label: reference.label,
            colour: colour(REFERENCE_COLOUR),
            points: run
                .iter()
                .map(|s| (fig.x.value(s), sign * reference.value(&fig.y, s)))
                .collect(),
        });
    }
    out
}

/// The data range of one axis over every series, padded by 5 % (time: exactly its span).
fn axis_range(values: impl Iterator<Item = f64>, pad: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(hi.abs()).max(1e-12) {
        let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
        return (lo - half, hi + half);
    }
    if pad {
        (lo - 0.05 * span, hi + 0.05 * span)
    } else {
        (lo, hi)
    }
}

/// Tick labels for an axis spanning `span` with about `n` ticks: enough decimals for the
/// tick step, trailing zeros dropped, a proper minus sign.
fn tick_label(v: f64, span: f64, n: usize) -> String {
    let step = span / n as f64;
    let decimals = if step > 0.0 {
        (-step.log10().floor()).max(0.0) as usize + 1
    } else {
        1
    };
    let mut s = format!("{v:.decimals$}");
    if s.contains('.') {
        s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s.replace('-', "−")
}

/// The legend corner with no data points near it, or `None` if every corner has some.
fn legend_corner(all: &[Series], x: (f64, f64), y: (f64, f64)) -> Option<SeriesLabelPosition> {
    // Corner boxes: 45 % of the width, 30 % of the height (the legend's size, roughly).
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let inside = |right: bool, upper: bool, (px, py): (f64, f64)| {
        let fx = (px - x.0) / (x.1 - x.0);
        let fy = (py - y.0) / (y.1 - y.0);
        (if right { fx >= 0.55 } else { fx <= 0.45 })
            && (if upper { fy >= 0.70 } else { fy <= 0.30 })
    };
    corners
        .into_iter()
        .map(|(pos, right, upper)| {
            let n: usize = all
                .iter()
                .map(|s| {
                    s.points
                        .iter()
                        .filter(|&&p| inside(right, upper, p))
                        .count()
                })
                .sum();
            (n, pos)
        })
        .find(|(n, _)| *n == 0)
        .map(|(_, pos)| pos)
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The frame of every figure: title, margins, label areas, ranges.
fn frame<'a, 'b>(root: &'a DrawingArea<SVGBackend<'b>, Shift>, title: &str, x: (f64, f64), y: (f64, f64)) -> Result<Chart<'a, 'b>, String> {
    ChartBuilder::on(root)
        .caption(title, (FONT, 22))
        .margin(14)
        .x_label_area_size(52)
        .y_label_area_size(78)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| e.to_string())
}

/// Most a same-unit figure's finer axis is coarsened to draw both at one scale.
const SAME_SCALE_MAX_STRETCH: f64 = 2.0;

/// Whether both axes are lengths in one unit (the path), to be drawn at one scale.
fn same_scale(fig: &Figure) -> bool {
    fig.x.unit == fig.y.unit && fig.x.unit == "m" && fig.x.scale == fig.y.scale
}

/// The caption: figure title, input, speed, and the vehicle if it is not the paper's (the index
/// page says how it was modified: a caption has room for the preset's name only).
pub fn caption(fig: &Figure, runs: &InputRuns, settings: &Settings) -> String {
    let v = &settings.vehicle;
    let vehicle = match (settings.paper_params, v.is_preset()) {
        (true, _) => String::new(),
        (false, true) => format!(", {} vehicle", v.preset.name()),
        (false, false) => format!(", {} vehicle, modified", v.preset.name()),
    };
    format!(
        "{} — {} at {} m/s{vehicle}",
        fig.title,
        runs.input.title.to_lowercase(),
        sig(settings.speed_m_s, 6)
    )
}

/// The figure as a standalone SVG document.
pub fn render(fig: &Figure, runs: &InputRuns, settings: &Settings) -> Result<String, String> {
    let all = series(fig, runs);
    let mut x = axis_range(
        all.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        fig.x.channel != "t",
    );
    let mut y = axis_range(all.iter().flat_map(|s| s.points.iter().map(|p| p.1)), true);
    // The legend goes in a free corner; if there is none, headroom is made for it at the top.
    let legend = legend_corner(&all, x, y).unwrap_or_else(|| {
        y.1 += 0.45 * (y.1 - y.0);
        SeriesLabelPosition::UpperRight
    });
    let (nx, ny) = (10, 8);
    let title = caption(fig, runs, settings);
    if same_scale(fig) {
        // A metre as long across as up, so that a turn is drawn round: each range grows about its
        // centre to the coarser of the two scales. Not where that would flatten the figure (a lane
        // change 3 m wide over 200 m would be a straight line): beyond 2:1 the scales stay apart.
        let mut scratch = String::new();
        let (w, h) = frame(&SVGBackend::with_string(&mut scratch, SIZE).into_drawing_area(), &title, x, y)?
            .plotting_area()
            .dim_in_pixel();
        let (sx, sy) = ((x.1 - x.0) / f64::from(w), (y.1 - y.0) / f64::from(h));
        if sx.max(sy) <= SAME_SCALE_MAX_STRETCH * sx.min(sy) {
            let per_px = sx.max(sy);
            let widen = |(lo, hi): (f64, f64), px: u32| {
                let (mid, half) = (0.5 * (lo + hi), 0.5 * per_px * f64::from(px));
                (mid - half, mid + half)
            };
            (x, y) = (widen(x, w), widen(y, h));
        }
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = frame(&root, &title, x, y)?;
        let x_label = |v: &f64| tick_label(*v, x.1 - x.0, nx);
        let sign = plotted_y_sign(fig);
        let y_label = |v: &f64| tick_label(sign * *v, y.1 - y.0, ny);
        chart
            .configure_mesh()
            .x_labels(nx)
            .y_labels(ny)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label)
            .x_desc(fig.x.label)
            .y_desc(fig.y.label)
            .axis_desc_style((FONT, 17))
            .label_style((FONT, 14))
            .bold_line_style(RGBColor(220, 220, 220))
            .light_line_style(RGBColor(244, 244, 244))
            .draw()
            .map_err(|e| e.to_string())?;
        for s in &all {
            let style = s.colour.stroke_width(2);
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), style))
                .map_err(|e| e.to_string())?
                .label(s.label)
                .legend(move |(lx, ly)| PathElement::new(vec![(lx, ly), (lx + 24, ly)], style));
        }
        chart
            .configure_series_labels()
            .position(legend)
            .label_font((FONT, 15))
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(160, 160, 160))
            .margin(12)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_and_ticks() {
        assert_eq!(colour("#d1495b"), RGBColor(0xd1, 0x49, 0x5b));
        assert_eq!(tick_label(-0.25, 2.0, 8), "−0.25");
        assert_eq!(tick_label(2.0, 10.0, 10), "2");
        assert_eq!(tick_label(-0.0000001, 10.0, 10), "0");
        assert_eq!(tick_label(0.005, 0.02, 8), "0.005");
        assert_eq!(axis_range([0.0, 0.0].into_iter(), true), (-1.0, 1.0));
        assert_eq!(axis_range([0.0, 10.0].into_iter(), false), (0.0, 10.0));
    }
}
