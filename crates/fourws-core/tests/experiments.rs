//! Every claim in the notes of `fourws_core::experiments`, measured on the model, so that a
//! note can never silently become false: orderings at 10, 20 and 30 m/s, numbers at 20 m/s
//! (`paper` preset, hold mode, A = 2°, RK4 at 1 ms, 10 s: `experiments::experiment_run`).
//!
//! A number quoted in a note is checked by [`shows`]: the note must contain the quoted text,
//! and the measured value must round to the number at the precision it is printed with. So
//! editing a note's number, or a change of the model that moves it, fails here.

// Speeds and Kl cases are indices into parallel tables (SPEEDS, KL_CASES, the runs).
#![allow(clippy::needless_range_loop)]

use fourws_core::bicycle::{stability_factor_s2_per_m2, zero_sideslip_kl};
use fourws_core::channels::index_of;
use fourws_core::experiments::{self, Figure, Input, DEG_PER_RAD, FIGURES, INPUTS, KL_CASES};
use fourws_core::{Params, Sample};
use std::sync::OnceLock;

const SPEEDS: [f64; 3] = [10.0, 20.0, 30.0];
/// Index of 20 m/s in [`SPEEDS`].
const U20: usize = 1;
/// Indices of Kl = −0.3, 0, +0.3 in [`KL_CASES`].
const NEG: usize = 0;
const TWS: usize = 1;
const POS: usize = 2;

/// Every sample (1 ms) of every run: `[input][speed][kl]`.
type Runs = Vec<Vec<Vec<Vec<Sample>>>>;

fn runs() -> &'static Runs {
    static RUNS: OnceLock<Runs> = OnceLock::new();
    RUNS.get_or_init(|| {
        let p = Params::paper();
        std::thread::scope(|scope| {
            let handles: Vec<_> = INPUTS
                .iter()
                .map(|input| {
                    let p = &p;
                    scope.spawn(move || {
                        SPEEDS
                            .iter()
                            .map(|&u| {
                                KL_CASES
                                    .iter()
                                    .map(|k| {
                                        let mut v = Vec::with_capacity(10_001);
                                        experiments::experiment_run(input, k.kl, u, p, 1, |s| v.push(*s))
                                            .unwrap_or_else(|e| panic!("{} U {u} Kl {}: {e}", input.id, k.kl));
                                        v
                                    })
                                    .collect()
                            })
                            .collect()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().expect("run thread")).collect()
        })
    })
}

fn input(id: &str) -> &'static Input {
    Input::from_id(id).unwrap_or_else(|| panic!("no input {id}"))
}

/// The run of input `id` at `SPEEDS[u]` with `KL_CASES[k]`.
fn run(id: &str, u: usize, k: usize) -> &'static [Sample] {
    &runs()[input(id).index()][u][k]
}

/// The model note of figure `fig` for input `id`.
fn model_note(fig: &str, id: &str) -> &'static str {
    Figure::from_id(fig).unwrap_or_else(|| panic!("no figure {fig}")).note(input(id)).model
}

fn c(name: &str) -> usize {
    index_of(name).unwrap_or_else(|| panic!("no channel {name}"))
}

/// The sample at time `t` (samples are 1 ms apart from t = 0).
fn at(run: &[Sample], t: f64) -> &Sample {
    let s = &run[(t * 1000.0).round() as usize];
    assert!((s[0] - t).abs() < 1e-9);
    s
}

fn window(run: &[Sample], t0: f64, t1: f64) -> impl Iterator<Item = &Sample> {
    run.iter().filter(move |s| s[0] >= t0 - 1e-9 && s[0] <= t1 + 1e-9)
}

fn max_in(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    window(run, t0, t1).map(|s| s[ch]).fold(f64::NEG_INFINITY, f64::max)
}

fn min_in(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    window(run, t0, t1).map(|s| s[ch]).fold(f64::INFINITY, f64::min)
}

fn max_abs_in(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    window(run, t0, t1).map(|s| s[ch].abs()).fold(0.0, f64::max)
}

fn max_abs(run: &[Sample], ch: usize) -> f64 {
    max_abs_in(run, ch, 0.0, 10.0)
}

fn peak_to_peak(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    max_in(run, ch, t0, t1) - min_in(run, ch, t0, t1)
}

fn mean_in(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    let (sum, n) = window(run, t0, t1).fold((0.0, 0usize), |(a, n), s| (a + s[ch], n + 1));
    sum / n as f64
}

/// Time of the largest value of `ch` in `[t0, t1]`.
fn time_of_max(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    window(run, t0, t1).max_by(|a, b| a[ch].total_cmp(&b[ch])).map(|s| s[0]).expect("samples")
}

fn time_of_min(run: &[Sample], ch: usize, t0: f64, t1: f64) -> f64 {
    window(run, t0, t1).min_by(|a, b| a[ch].total_cmp(&b[ch])).map(|s| s[0]).expect("samples")
}

/// The steady turning radius √(u² + v²)/r at 10 s, m.
fn radius(run: &[Sample]) -> f64 {
    let s = at(run, 10.0);
    s[c("speed_m_s")] / s[c("r")]
}

/// `note` contains `text`, and `value` rounds to the number `text` starts with, at the
/// precision it is printed with (a leading `−` or `+` is the number's sign).
fn shows(note: &str, text: &str, value: f64) {
    assert!(note.contains(text), "the note no longer says \"{text}\": {note}");
    let ascii = text.replace('−', "-");
    let number: String = ascii
        .chars()
        .enumerate()
        .take_while(|&(i, ch)| ch.is_ascii_digit() || ch == '.' || (i == 0 && (ch == '-' || ch == '+')))
        .map(|(_, ch)| ch)
        .collect();
    let shown: f64 = number.parse().unwrap_or_else(|_| panic!("\"{text}\" does not start with a number"));
    let decimals = number.split_once('.').map_or(0, |(_, d)| d.len());
    let half = 0.5 * 10f64.powi(-(decimals as i32));
    assert!(
        (value - shown).abs() <= half + 1e-12,
        "the note says \"{text}\" but the model gives {value} (\"{}\")",
        number
    );
}

/// `xs[0] > xs[1] > xs[2]`.
fn decreasing(xs: [f64; 3]) -> bool {
    xs[0] > xs[1] && xs[1] > xs[2]
}

/// `f` of the three Kl runs of input `id` at `SPEEDS[u]`.
fn per_kl(id: &str, u: usize, f: impl Fn(&[Sample]) -> f64) -> [f64; 3] {
    [f(run(id, u, NEG)), f(run(id, u, TWS)), f(run(id, u, POS))]
}

// ---------------------------------------------------------------------------------------------
// steer
// ---------------------------------------------------------------------------------------------

#[test]
fn steer_front_and_rear_angles() {
    let (df, dr) = (c("delta_f_rad"), c("delta_r_rad"));
    for (id, points) in [
        ("ramp", &[(0.5, 0.0), (1.0, 1.0), (1.5, 2.0), (5.0, 2.0), (10.0, 2.0)][..]),
        ("saw", &[(0.5, 0.0), (1.0, 2.0), (2.0, -2.0), (2.5, 0.0), (5.0, 0.0)][..]),
        ("halfsaw", &[(0.5, 0.0), (1.0, 2.0), (1.5, 0.0), (5.0, 0.0)][..]),
    ] {
        for (k, case) in KL_CASES.iter().enumerate() {
            let r = run(id, U20, k);
            for &(t, deg) in points {
                let s = at(r, t);
                assert!((s[df] * DEG_PER_RAD - deg).abs() < 1e-9, "{id}: δf({t}) = {}", s[df] * DEG_PER_RAD);
            }
            for s in r {
                assert!((s[dr] - case.kl * s[df]).abs() < 1e-15, "{id}: δr ≠ Kl·δf at {}", s[0]);
            }
            assert!((max_abs(r, dr) * DEG_PER_RAD - 0.6 * case.kl.abs() / 0.3).abs() < 1e-9);
        }
    }
    for id in ["ramp", "saw", "halfsaw"] {
        assert!(model_note("steer", id).contains("0.6°"));
    }
    assert!(model_note("steer", "ramp").contains("−0.6°") && model_note("steer", "ramp").contains("+0.6°"));
}

// ---------------------------------------------------------------------------------------------
// path
// ---------------------------------------------------------------------------------------------

#[test]
fn ramp_path_radius_ordering_and_growth_with_speed() {
    let note = model_note("path", "ramp");
    let radii: Vec<[f64; 3]> = (0..3).map(|u| per_kl("ramp", u, radius)).collect();
    eprintln!("ramp R* [m] (rows 10, 20, 30 m/s; columns Kl −0.3, 0, +0.3): {radii:?}");
    for (u, r) in radii.iter().enumerate() {
        assert!(r[0] < r[1] && r[1] < r[2], "U {}: R* not ordered: {r:?}", SPEEDS[u]);
    }
    shows(note, "114 m, 149 m", radii[U20][NEG]);
    shows(note, "149 m and 214 m", radii[U20][TWS]);
    shows(note, "214 m at 20 m/s", radii[U20][POS]);
    shows(note, "93 m, 149 m", radii[0][TWS]);
    shows(note, "242 m for 2WS", radii[2][TWS]);
    // Grows with speed, not in proportion, roughly as 1 + K·u².
    let k = stability_factor_s2_per_m2(&Params::paper());
    shows(note, "0.0024 s²/m²", k);
    for j in 0..3 {
        assert!(radii[0][j] < radii[1][j] && radii[1][j] < radii[2][j], "Kl {}: R* does not grow", KL_CASES[j].kl);
        for u in 1..3 {
            let ratio = radii[u][j] / radii[0][j];
            let speed_ratio = SPEEDS[u] / SPEEDS[0];
            let linear = (1.0 + k * SPEEDS[u] * SPEEDS[u]) / (1.0 + k * SPEEDS[0] * SPEEDS[0]);
            assert!(ratio < 0.9 * speed_ratio, "Kl {}: R* grows like u ({ratio})", KL_CASES[j].kl);
            assert!((ratio / linear - 1.0).abs() < 0.05, "Kl {}: R* ratio {ratio} vs 1 + K u²: {linear}", KL_CASES[j].kl);
        }
    }
}

#[test]
fn saw_path_is_a_lane_change_widest_for_negative_phase() {
    let note = model_note("path", "saw");
    let (y, psi) = (c("y"), c("psi"));
    for u in 0..3 {
        let offsets = per_kl("saw", u, |r| at(r, 10.0)[y]);
        assert!(decreasing(offsets), "U {}: lane offsets {offsets:?}", SPEEDS[u]);
        for k in 0..3 {
            let heading = at(run("saw", u, k), 10.0)[psi] * DEG_PER_RAD;
            assert!(heading.abs() < 0.01, "U {} Kl {}: final heading {heading}°", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let offsets = per_kl("saw", U20, |r| at(r, 10.0)[y]);
    eprintln!("saw lateral offset at 10 s, 20 m/s [m]: {offsets:?}");
    assert!(note.contains("within 0.01°"));
    shows(note, "1.75 m", offsets[NEG]);
    shows(note, "1.34 m", offsets[TWS]);
    shows(note, "0.93 m", offsets[POS]);
}

#[test]
fn halfsaw_path_new_heading_furthest_for_negative_phase() {
    let psi = c("psi");
    for u in 0..3 {
        let headings = per_kl("halfsaw", u, |r| at(r, 10.0)[psi]);
        assert!(decreasing(headings), "U {}: headings {headings:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run("halfsaw", u, k);
            let drift = (at(r, 10.0)[psi] - at(r, 7.0)[psi]) * DEG_PER_RAD;
            assert!(drift.abs() < 0.01, "U {} Kl {}: heading still turning ({drift}° over 7–10 s)", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let headings = per_kl("halfsaw", U20, |r| at(r, 10.0)[psi] * DEG_PER_RAD);
    eprintln!("halfsaw heading at 10 s, 20 m/s [°]: {headings:?}");
    for fig in ["path", "yaw-phase"] {
        let note = model_note(fig, "halfsaw");
        shows(note, "5.02°", headings[NEG]);
        shows(note, "3.85°", headings[TWS]);
        shows(note, "2.68°", headings[POS]);
    }
}

// ---------------------------------------------------------------------------------------------
// lateral velocity
// ---------------------------------------------------------------------------------------------

#[test]
fn ramp_lateral_velocity_settles_and_is_ordered() {
    let note = model_note("lateral-velocity", "ramp");
    let v = c("v");
    for u in 0..3 {
        let finals = per_kl("ramp", u, |r| at(r, 10.0)[v]);
        assert!(finals[0] < finals[1] && finals[1] < finals[2], "U {}: v_ss {finals:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run("ramp", u, k);
            let vss = at(r, 10.0)[v];
            let dev = window(r, 4.0, 10.0).map(|s| (s[v] - vss).abs()).fold(0.0, f64::max);
            assert!(dev < 0.05 * vss.abs(), "U {} Kl {}: v off its final value by {dev} after 4 s", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let finals = per_kl("ramp", U20, |r| at(r, 10.0)[v]);
    eprintln!("ramp v at 10 s, 20 m/s [m/s]: {finals:?}");
    shows(note, "−0.42 m/s", finals[NEG]);
    shows(note, "−0.16 m/s", finals[TWS]);
    shows(note, "+0.10 m/s", finals[POS]);
    // Which is nearest zero depends on speed: Kl = −0.3 at 10 m/s, Kl = +0.3 at 20 m/s.
    let nearest = |u: usize| {
        let f = per_kl("ramp", u, |r| at(r, 10.0)[v].abs());
        (0..3).min_by(|&a, &b| f[a].total_cmp(&f[b])).expect("three")
    };
    assert_eq!((nearest(0), nearest(U20)), (NEG, POS));
    let p = Params::paper();
    shows(note, "+0.19 at 20 m/s", zero_sideslip_kl(&p, 20.0));
    shows(note, "−0.43 at 10 m/s", zero_sideslip_kl(&p, 10.0));
}

fn check_transient_lateral_velocity(id: &str, quoted: [&str; 3]) {
    let note = model_note("lateral-velocity", id);
    let v = c("v");
    for u in 0..3 {
        for k in 0..3 {
            let r = run(id, u, k);
            let peak = max_abs(r, v);
            let late = max_abs_in(r, v, 7.0, 10.0);
            assert!(late < 0.03 * peak, "{id} U {} Kl {}: |v| after 7 s is {late}, peak {peak}", SPEEDS[u], KL_CASES[k].kl);
            if id == "saw" {
                assert!(max_in(r, v, 0.0, 10.0) > 0.5 * peak && min_in(r, v, 0.0, 10.0) < -0.5 * peak, "saw: v must swing both ways");
            }
        }
    }
    let peaks = per_kl(id, U20, |r| max_abs(r, v));
    eprintln!("{id} peak |v|, 20 m/s [m/s]: {peaks:?}");
    assert!(note.contains("below 3 % of its peak after 7 s"));
    for k in 0..3 {
        shows(note, quoted[k], peaks[k]);
    }
    // Regression: the page said the notes' orderings hold at 10 m/s, and this one is reversed there.
    assert!(note.contains("at 30 m/s it is the same, at 10 m/s") && note.contains("the reverse"));
    for u in 0..3 {
        let p = per_kl(id, u, |r| max_abs(r, v));
        let falling = p[NEG] > p[TWS] && p[TWS] > p[POS];
        let rising = p[NEG] < p[TWS] && p[TWS] < p[POS];
        assert!(if SPEEDS[u] == 10.0 { rising } else { falling }, "{id} U {}: peak |v| {p:?}", SPEEDS[u]);
    }
    let kl0 = zero_sideslip_kl(&Params::paper(), 10.0);
    assert!((kl0 - KL_CASES[NEG].kl).abs() < 0.2, "Kl = −0.3 near Kl0(10 m/s) = {kl0}");
}

#[test]
fn saw_lateral_velocity_swings_and_dies_away() {
    check_transient_lateral_velocity("saw", ["0.36 m/s", "0.16 m/s", "0.14 m/s"]);
}

#[test]
fn halfsaw_lateral_velocity_dies_away() {
    check_transient_lateral_velocity("halfsaw", ["0.35 m/s", "0.16 m/s", "0.14 m/s"]);
}

// ---------------------------------------------------------------------------------------------
// yaw rate
// ---------------------------------------------------------------------------------------------

/// First time at which r reaches `fraction` of its value at 10 s.
fn rise_time(r: &[Sample], fraction: f64) -> f64 {
    let rc = c("r");
    let target = fraction * at(r, 10.0)[rc];
    r.iter().find(|s| s[rc] >= target).map(|s| s[0]).expect("r reaches it")
}

#[test]
fn ramp_yaw_rate_ordering_rise_and_overshoot() {
    let note = model_note("yaw-rate", "ramp");
    let rc = c("r");
    for u in 0..3 {
        let finals = per_kl("ramp", u, |r| at(r, 10.0)[rc]);
        assert!(decreasing(finals) && finals[2] > 0.0, "U {}: r_ss {finals:?}", SPEEDS[u]);
        let t50 = per_kl("ramp", u, |r| rise_time(r, 0.5));
        assert!(t50[0] < t50[1] && t50[1] < t50[2], "U {}: half-rise times {t50:?}", SPEEDS[u]);
    }
    let finals = per_kl("ramp", U20, |r| at(r, 10.0)[rc] * DEG_PER_RAD);
    let t50 = per_kl("ramp", U20, |r| rise_time(r, 0.5));
    let overshoot = per_kl("ramp", U20, |r| 100.0 * (max_abs(r, rc) / at(r, 10.0)[rc] - 1.0));
    eprintln!("ramp 20 m/s: r_ss {finals:?} °/s, t50 {t50:?} s, overshoot {overshoot:?} %");
    shows(note, "10.0, 7.7", finals[NEG]);
    shows(note, "7.7 and 5.4", finals[TWS]);
    shows(note, "5.4 °/s", finals[POS]);
    shows(note, "1.03 s, 1.06 s", t50[NEG]);
    shows(note, "1.06 s and 1.12 s", t50[TWS]);
    shows(note, "1.12 s (the ramp", t50[POS]);
    shows(note, "4 %, 3 %", overshoot[NEG]);
    shows(note, "3 % and 1 %", overshoot[TWS]);
    shows(note, "1 % at 20 m/s", overshoot[POS]);
    // The yaw-phase note's heading after 10 s, and r level meanwhile.
    let yaw_note = model_note("yaw-phase", "ramp");
    let psi = c("psi");
    let turned = per_kl("ramp", U20, |r| at(r, 10.0)[psi] * DEG_PER_RAD);
    shows(yaw_note, "90°, 69°", turned[NEG]);
    shows(yaw_note, "69° and 48°", turned[TWS]);
    shows(yaw_note, "48° (Kl", turned[POS]);
    for k in 0..3 {
        let r = run("ramp", U20, k);
        let level = peak_to_peak(r, rc, 7.0, 10.0) / at(r, 10.0)[rc];
        assert!(level < 0.01, "Kl {}: r not level after 7 s ({level})", KL_CASES[k].kl);
    }
}

fn check_transient_yaw_rate(id: &str) -> ([f64; 3], [f64; 3]) {
    let rc = c("r");
    for u in 0..3 {
        let peaks = per_kl(id, u, |r| max_abs(r, rc));
        let ranges = per_kl(id, u, |r| peak_to_peak(r, rc, 0.0, 10.0));
        assert!(decreasing(peaks), "{id} U {}: peak |r| {peaks:?}", SPEEDS[u]);
        assert!(decreasing(ranges), "{id} U {}: r ranges {ranges:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run(id, u, k);
            let late = max_abs_in(r, rc, 7.0, 10.0);
            assert!(late < 0.02 * peaks[k], "{id} U {} Kl {}: |r| after 7 s {late}", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let peaks = per_kl(id, U20, |r| max_abs(r, rc) * DEG_PER_RAD);
    let ranges = per_kl(id, U20, |r| peak_to_peak(r, rc, 0.0, 10.0) * DEG_PER_RAD);
    eprintln!("{id} 20 m/s: peak |r| {peaks:?} °/s, range {ranges:?} °/s");
    assert!(model_note("yaw-rate", id).contains("below 2 % of its peak by 7 s"));
    (peaks, ranges)
}

#[test]
fn saw_yaw_rate_peaks_ranges_and_decay() {
    let note = model_note("yaw-rate", "saw");
    let (peaks, ranges) = check_transient_yaw_rate("saw");
    shows(note, "10.1, 7.4", peaks[NEG]);
    shows(note, "7.4 and 4.7", peaks[TWS]);
    shows(note, "4.7 °/s at 20 m/s", peaks[POS]);
    shows(note, "20.1, 14.7", ranges[NEG]);
    shows(note, "14.7 and 9.4", ranges[TWS]);
    shows(note, "9.4 °/s", ranges[POS]);
}

#[test]
fn halfsaw_yaw_rate_peaks_dip_and_decay() {
    let note = model_note("yaw-rate", "halfsaw");
    let (peaks, _) = check_transient_yaw_rate("halfsaw");
    shows(note, "10.0, 7.3", peaks[NEG]);
    shows(note, "7.3 and 4.7", peaks[TWS]);
    shows(note, "4.7 °/s at 20 m/s", peaks[POS]);
    let rc = c("r");
    for u in 0..3 {
        let dips = per_kl("halfsaw", u, |r| min_in(r, rc, 0.0, 10.0));
        assert!(dips.iter().all(|&d| d < 0.0), "U {}: dips {dips:?}", SPEEDS[u]);
        assert!(dips[NEG] < dips[TWS] && dips[NEG] < dips[POS], "U {}: dips {dips:?}", SPEEDS[u]);
    }
    shows(note, "−0.85 °/s", min_in(run("halfsaw", U20, NEG), rc, 0.0, 10.0) * DEG_PER_RAD);
}

// ---------------------------------------------------------------------------------------------
// roll
// ---------------------------------------------------------------------------------------------

#[test]
fn ramp_roll_outward_most_for_negative_phase_and_ringing_down() {
    let note = model_note("roll", "ramp");
    let phi = c("phi");
    for u in 0..3 {
        let peaks = per_kl("ramp", u, |r| max_abs(r, phi));
        assert!(decreasing(peaks), "U {}: peak |φ| {peaks:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run("ramp", u, k);
            let mean = mean_in(r, phi, 7.0, 10.0);
            assert!(mean < 0.0 && max_in(r, phi, 0.0, 10.0) <= 0.0, "U {} Kl {}: roll not outward", SPEEDS[u], KL_CASES[k].kl);
            let (early, late) = (peak_to_peak(r, phi, 1.5, 2.5), peak_to_peak(r, phi, 7.0, 8.0));
            assert!(late < early, "U {} Kl {}: roll ringing does not decay ({early} → {late})", SPEEDS[u], KL_CASES[k].kl);
            assert!(late > 0.02 * mean.abs(), "U {} Kl {}: roll no longer rings ({late})", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let means = per_kl("ramp", U20, |r| mean_in(r, phi, 7.0, 10.0) * DEG_PER_RAD);
    eprintln!("ramp mean roll over 7–10 s, 20 m/s [°]: {means:?}");
    shows(note, "−0.56°, −0.43°", means[NEG]);
    shows(note, "−0.43° and −0.30°", means[TWS]);
    shows(note, "−0.30° at 20 m/s", means[POS]);
}

fn check_transient_roll(id: &str, quoted: [&str; 3]) {
    let note = model_note("roll", id);
    let phi = c("phi");
    for u in 0..3 {
        let peaks = per_kl(id, u, |r| max_abs(r, phi));
        assert!(decreasing(peaks), "{id} U {}: peak |φ| {peaks:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run(id, u, k);
            // Outward: φ < 0 while steering right (0.5–1.5 s), φ > 0 while steering left (saw).
            assert!(min_in(r, phi, 0.5, 1.5) < -0.5 * peaks[k], "{id}: no outward roll in the right turn");
            if id == "saw" {
                assert!(max_in(r, phi, 1.5, 2.7) > 0.5 * peaks[k], "saw: no outward roll in the left turn");
            } else {
                assert!(max_in(r, phi, 0.0, 10.0) < 0.5 * peaks[k], "halfsaw: rolls the wrong way");
            }
            let (late, later) = (peak_to_peak(r, phi, 7.0, 8.0), peak_to_peak(r, phi, 9.0, 10.0));
            assert!(late > 0.04 * peaks[k], "{id} U {} Kl {}: roll stops ringing ({late})", SPEEDS[u], KL_CASES[k].kl);
            assert!(later < late, "{id} U {} Kl {}: ringing does not die down", SPEEDS[u], KL_CASES[k].kl);
        }
    }
    let peaks = per_kl(id, U20, |r| max_abs(r, phi) * DEG_PER_RAD);
    eprintln!("{id} peak |φ|, 20 m/s [°]: {peaks:?}");
    for k in 0..3 {
        shows(note, quoted[k], peaks[k]);
    }
}

#[test]
fn saw_roll_outward_both_ways_ordered_and_ringing() {
    check_transient_roll("saw", ["0.57°, 0.44°", "0.44° and 0.36°", "0.36° at"]);
}

#[test]
fn halfsaw_roll_outward_ordered_and_ringing() {
    check_transient_roll("halfsaw", ["0.54°, 0.41°", "0.41° and 0.31°", "0.31° at"]);
}

#[test]
fn roll_phase_spirals() {
    let (phi, p) = (c("phi"), c("p_rad_s"));
    for u in 0..3 {
        for k in 0..3 {
            let r = run("ramp", u, k);
            assert!(peak_to_peak(r, p, 7.0, 8.0) < peak_to_peak(r, p, 1.5, 2.5), "ramp: the p–φ spiral does not tighten");
            for id in ["saw", "halfsaw"] {
                let r = run(id, u, k);
                let (late, later) = (peak_to_peak(r, p, 7.0, 8.0), peak_to_peak(r, p, 9.0, 10.0));
                assert!(later < late, "{id}: the p–φ loop does not shrink");
                let centre = mean_in(r, phi, 7.0, 10.0);
                assert!(centre.abs() < 0.2 * peak_to_peak(r, phi, 7.0, 10.0), "{id}: the loop is not about the origin");
            }
        }
    }
    let note = model_note("roll-phase", "ramp");
    let peaks = per_kl("ramp", U20, |r| max_abs(r, p) * DEG_PER_RAD);
    eprintln!("ramp peak |p|, 20 m/s [°/s]: {peaks:?}");
    shows(note, "0.72, 0.59", peaks[NEG]);
    shows(note, "0.59 and 0.54", peaks[TWS]);
    shows(note, "0.54 °/s", peaks[POS]);
}

// ---------------------------------------------------------------------------------------------
// pitch
// ---------------------------------------------------------------------------------------------

#[test]
fn pitch_is_tiny_and_undamped() {
    let (theta, phi, q) = (c("theta"), c("phi"), c("q_rad_s"));
    for input in &INPUTS {
        for u in 0..3 {
            for k in 0..3 {
                let r = run(input.id, u, k);
                let (th, ph) = (max_abs(r, theta), max_abs(r, phi));
                assert!(th < 2e-3 && th < 0.2 * ph, "{} U {} Kl {}: |θ| {th} (|φ| {ph})", input.id, SPEEDS[u], KL_CASES[k].kl);
                if input.id == "ramp" {
                    let (early, late) = (peak_to_peak(r, theta, 1.5, 2.5), peak_to_peak(r, theta, 7.0, 8.0));
                    assert!(late >= 0.5 * early, "ramp U {} Kl {}: pitch swing dies out", SPEEDS[u], KL_CASES[k].kl);
                } else {
                    let late = max_abs_in(r, theta, 7.0, 10.0);
                    assert!(late >= 0.9 * th, "{} U {} Kl {}: pitch swing shrinks ({late} of {th})", input.id, SPEEDS[u], KL_CASES[k].kl);
                }
            }
        }
    }
    let note = |id| model_note("pitch", id);
    assert!(note("ramp").contains("below 0.002 rad (0.11°) and a fifth of the roll"));
    assert!((2e-3 * DEG_PER_RAD - 0.11).abs() < 0.005);
    for (id, bound) in [("ramp", 0.02), ("saw", 0.04), ("halfsaw", 0.02)] {
        assert!(note(id).contains(&format!("below {bound}° at 20 m/s")));
        let worst = (0..3).map(|k| max_abs(run(id, U20, k), theta) * DEG_PER_RAD).fold(0.0, f64::max);
        eprintln!("{id}: max |θ| at 20 m/s = {worst:.4}°");
        assert!(worst < bound, "{id}: |θ| reaches {worst}°");
    }
    // Pitch-rate loops (q–θ).
    let qmax = |id, k| max_abs(run(id, U20, k), q) * DEG_PER_RAD;
    let ramp_q = (0..3).map(|k| qmax("ramp", k)).fold(0.0, f64::max);
    assert!(model_note("pitch-phase", "ramp").contains("below 0.03 °/s at 20 m/s") && ramp_q < 0.03, "{ramp_q}");
    let saw_q = [qmax("saw", NEG), qmax("saw", TWS), qmax("saw", POS)];
    assert!(model_note("pitch-phase", "saw").contains("below 0.25 °/s at 20 m/s, largest for Kl = −0.3"));
    assert!(saw_q[NEG] < 0.25 && saw_q[NEG] > saw_q[TWS] && saw_q[NEG] > saw_q[POS], "{saw_q:?}");
    let half_q = [qmax("halfsaw", NEG), qmax("halfsaw", TWS), qmax("halfsaw", POS)];
    let half_note = model_note("pitch-phase", "halfsaw");
    shows(half_note, "0.10 °/s for Kl = −0.3", half_q[NEG]);
    assert!(half_note.contains("below 0.03 °/s for the others") && half_q[TWS] < 0.03 && half_q[POS] < 0.03, "{half_q:?}");
    eprintln!("max |q| at 20 m/s [°/s]: ramp {ramp_q:.4}, saw {saw_q:?}, halfsaw {half_q:?}");
    // The ordering turns round at 10 m/s, as both notes say.
    assert!(model_note("pitch-phase", "saw").contains("(at 20 and 30 m/s; at 10 m/s, where every |q| stays below 0.04 °/s, smallest)"));
    assert!(half_note.contains("(at 10 m/s every |q| stays below 0.02 °/s, smallest for Kl = −0.3)"));
    for (id, below_at_10) in [("saw", 0.04), ("halfsaw", 0.02)] {
        for u in 0..3 {
            let qs = per_kl(id, u, |r| max_abs(r, q) * DEG_PER_RAD);
            let neg_is_largest = qs[NEG] > qs[TWS] && qs[NEG] > qs[POS];
            let neg_is_smallest = qs[NEG] < qs[TWS] && qs[NEG] < qs[POS];
            if u == 0 {
                assert!(neg_is_smallest && qs.iter().all(|&x| x < below_at_10), "{id} U 10: |q| {qs:?}");
            } else {
                assert!(neg_is_largest, "{id} U {}: |q| {qs:?}", SPEEDS[u]);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// yaw phase (r–ψ) under the saw
// ---------------------------------------------------------------------------------------------

#[test]
fn yaw_phase_loops_under_saw_and_halfsaw() {
    let psi = c("psi");
    let saw = per_kl("saw", U20, |r| max_in(r, psi, 0.0, 10.0) * DEG_PER_RAD);
    let note = model_note("yaw-phase", "saw");
    shows(note, "5.3°, 4.0°", saw[NEG]);
    shows(note, "4.0° and 2.7°", saw[TWS]);
    shows(note, "2.7° (Kl", saw[POS]);
    let half = per_kl("halfsaw", U20, |r| max_in(r, psi, 0.0, 10.0) * DEG_PER_RAD);
    let ends = per_kl("halfsaw", U20, |r| at(r, 10.0)[psi] * DEG_PER_RAD);
    let note = model_note("yaw-phase", "halfsaw");
    shows(note, "5.28°, 3.98°", half[NEG]);
    shows(note, "3.98° and 2.72°", half[TWS]);
    shows(note, "2.72°)", half[POS]);
    for k in 0..3 {
        assert!(half[k] > ends[k], "halfsaw: no heading overshoot");
        let r_end = at(run("halfsaw", U20, k), 10.0)[c("r")] * DEG_PER_RAD;
        assert!(r_end.abs() < 0.01, "halfsaw: r at 10 s = {r_end} °/s");
    }
    eprintln!("max heading at 20 m/s [°]: saw {saw:?}, halfsaw {half:?}");
}

// ---------------------------------------------------------------------------------------------
// lateral acceleration
// ---------------------------------------------------------------------------------------------

#[test]
fn ramp_lateral_acceleration_positive_phase_leads_then_trails() {
    let note = model_note("lateral-acceleration", "ramp");
    let ay = c("ay");
    for u in 0..3 {
        let (neg, tws, pos) = (run("ramp", u, NEG), run("ramp", u, TWS), run("ramp", u, POS));
        let crossing = (510..10_001).find(|&i| neg[i][ay] > pos[i][ay]).map(|i| neg[i][0]).expect("a crossing");
        eprintln!("ramp U {}: ay(−0.3) overtakes ay(+0.3) at {crossing} s", SPEEDS[u]);
        assert!((crossing - 0.73).abs() <= 0.005, "U {}: crossing at {crossing}", SPEEDS[u]);
        for i in (510..=720).chain(800..=10_000) {
            let order = [neg[i][ay], tws[i][ay], pos[i][ay]];
            let ok = if i <= 720 { order[2] > order[1] && order[1] > order[0] } else { decreasing(order) };
            assert!(ok, "U {} t {}: ay {order:?}", SPEEDS[u], neg[i][0]);
        }
    }
    assert!(note.contains("until 0.73 s (the first 0.23 s of the ramp)") && note.contains("from 0.8 s on"));
    let finals = per_kl("ramp", U20, |r| at(r, 10.0)[ay]);
    shows(note, "3.50, 2.68", finals[NEG]);
    shows(note, "2.68 and 1.86", finals[TWS]);
    shows(note, "1.86 m/s²", finals[POS]);
}

#[test]
fn saw_lateral_acceleration_range_symmetry_timing_and_decay() {
    let note = model_note("lateral-acceleration", "saw");
    let ay = c("ay");
    for u in 0..3 {
        let ranges = per_kl("saw", u, |r| peak_to_peak(r, ay, 0.0, 10.0));
        assert!(decreasing(ranges), "U {}: ay ranges {ranges:?}", SPEEDS[u]);
        for k in 0..3 {
            let r = run("saw", u, k);
            let (hi, lo) = (max_in(r, ay, 0.0, 10.0), min_in(r, ay, 0.0, 10.0));
            assert!((hi + lo).abs() < 0.05 * hi.max(-lo), "U {} Kl {}: peaks {hi}, {lo}", SPEEDS[u], KL_CASES[k].kl);
            assert!(max_abs_in(r, ay, 7.0, 10.0) < 0.02, "U {} Kl {}: ay after 7 s", SPEEDS[u], KL_CASES[k].kl);
        }
        let pos = run("saw", u, POS);
        let (t_hi, t_lo) = (time_of_max(pos, ay, 0.0, 10.0), time_of_min(pos, ay, 0.0, 10.0));
        assert!((t_hi - 1.0).abs() < 0.005 && (t_lo - 2.0).abs() < 0.005, "U {}: +0.3 peaks at {t_hi}, {t_lo}", SPEEDS[u]);
    }
    let ranges = per_kl("saw", U20, |r| peak_to_peak(r, ay, 0.0, 10.0));
    eprintln!("saw ay range, 20 m/s [m/s²]: {ranges:?}");
    shows(note, "5.34, 4.10", ranges[NEG]);
    shows(note, "4.10 and 3.28", ranges[TWS]);
    shows(note, "3.28 m/s²", ranges[POS]);
    assert!(note.contains("within 5 % for every Kl") && note.contains("(1.0 s and 2.0 s)"));
    assert!(note.contains("below 0.02 m/s²"));
    let lag = time_of_max(run("saw", U20, NEG), ay, 0.0, 10.0) - 1.0;
    shows(note, "0.14 s at 20 m/s", lag);
}

#[test]
fn halfsaw_lateral_acceleration_range_differs_from_the_paper() {
    let note = model_note("lateral-acceleration", "halfsaw");
    let ay = c("ay");
    let ranges: Vec<[f64; 3]> = (0..3).map(|u| per_kl("halfsaw", u, |r| peak_to_peak(r, ay, 0.0, 10.0))).collect();
    eprintln!("halfsaw ay range [m/s²] (rows 10, 20, 30 m/s): {ranges:?}");
    for u in [1, 2] {
        assert!(decreasing(ranges[u]), "U {}: ranges {:?}", SPEEDS[u], ranges[u]);
    }
    shows(note, "1.67 m/s² against", ranges[U20][POS]);
    shows(note, "2.06 m/s² for 2WS", ranges[U20][TWS]);
    shows(note, "2.70 m/s² for Kl = −0.3", ranges[U20][NEG]);
    assert!((ranges[0][POS] / ranges[0][TWS] - 1.0).abs() < 0.01 && note.contains("equal within 1 %"));
    shows(note, "1.12 m/s²", ranges[0][POS]);
    shows(note, "1.12 m/s²", ranges[0][TWS]);
    shows(note, "−0.19 m/s²", min_in(run("halfsaw", 0, POS), ay, 0.0, 10.0));
    assert!(note.contains("(50–61 %)"));
    for u in 0..3 {
        for k in 0..3 {
            let ratio = ranges[u][k] / peak_to_peak(run("saw", u, k), ay, 0.0, 10.0);
            assert!((0.495..=0.615).contains(&ratio), "U {} Kl {}: halfsaw/saw ay range {ratio}", SPEEDS[u], KL_CASES[k].kl);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// the definitions themselves
// ---------------------------------------------------------------------------------------------

#[test]
fn every_note_is_tested_here() {
    // A new figure or input needs its claims added to this file.
    assert_eq!(FIGURES.len(), 10);
    assert_eq!(INPUTS.map(|i| i.id), ["ramp", "saw", "halfsaw"]);
    for f in &FIGURES {
        assert!(f.x.index().is_some() && f.y.index().is_some(), "{}", f.id);
    }
}
