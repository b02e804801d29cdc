//! `fourws figures` as users run it: every expected file is written; every SVG is well-formed
//! XML with an `<svg>` root, the figure's title, its axis labels, a legend naming the three Kl
//! values and one polyline per series; the drawn data is the model's (checked against
//! `fourws_core::experiments` runs); index.html shows every figure with its escaped notes; and
//! bad options fail with one line naming the option (exit 2), an unwritable --out with exit 1.

use fourws_core::experiments::{
    self, Figure, Input, FIGURES, INPUTS, KL_CASES, PLOT_EVERY, REFERENCE_COLOUR,
};
use fourws_core::{Params, Sample};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn fourws(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("stderr is UTF-8")
}

/// A fresh directory under the system's temporary directory, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        let dir = std::env::temp_dir().join(format!(
            "fourws-figures-{tag}-{}-{nanos}",
            std::process::id()
        ));
        std::fs::create_dir_all(&dir).expect("temp dir");
        TempDir(dir)
    }
    fn path(&self) -> &Path {
        &self.0
    }
    fn str(&self) -> &str {
        self.0.to_str().expect("UTF-8 temp path")
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Runs `fourws figures ARGS --out DIR`, which must succeed quietly.
fn figures(dir: &TempDir, args: &[&str]) {
    let mut all = vec!["figures", "--out", dir.str()];
    all.extend_from_slice(args);
    let o = fourws(&all);
    assert!(o.status.success(), "fourws {all:?} failed: {}", stderr(&o));
    assert!(
        o.stderr.is_empty(),
        "fourws {all:?} wrote to stderr: {}",
        stderr(&o)
    );
    let out = String::from_utf8(o.stdout).expect("UTF-8");
    assert!(out.contains("index.html"), "{out}");
}

/// One drawn line: its stroke colour (lower case) and its points in screen coordinates.
struct Line {
    colour: String,
    points: Vec<(f64, f64)>,
}

/// An SVG file: parsed, root checked; its texts and lines.
struct Svg {
    texts: Vec<String>,
    /// The right-aligned texts (the y axis's tick labels) with their screen y.
    right_aligned: Vec<(f64, String)>,
    lines: Vec<Line>,
}

fn read_svg(path: &Path) -> Svg {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let doc = roxmltree::Document::parse(&text)
        .unwrap_or_else(|e| panic!("{} is not well-formed XML: {e}", path.display()));
    let root = doc.root_element();
    assert_eq!(
        root.tag_name().name(),
        "svg",
        "{}: root element",
        path.display()
    );
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.w3.org/2000/svg")
    );
    let texts = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect();
    let right_aligned = doc
        .descendants()
        .filter(|n| n.has_tag_name("text") && n.attribute("text-anchor") == Some("end"))
        .map(|n| {
            let y = n.attribute("y").and_then(|y| y.parse().ok()).expect("text y");
            (y, n.text().unwrap_or("").trim().to_string())
        })
        .collect();
    let lines = doc
        .descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .map(|n| Line {
            colour: n.attribute("stroke").unwrap_or("").to_ascii_lowercase(),
            points: n
                .attribute("points")
                .unwrap_or("")
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap_or_else(|| panic!("bad point {p}"));
                    (x.parse().expect("x"), y.parse().expect("y"))
                })
                .collect(),
        })
        .collect();
    Svg { texts, right_aligned, lines }
}

impl Svg {
    /// The data lines of `colour` (the legend's sample lines have two points).
    fn series(&self, colour: &str) -> Vec<&Line> {
        self.lines
            .iter()
            .filter(|l| l.colour == colour && l.points.len() > 2)
            .collect()
    }

    /// The one data line of `colour`.
    fn line(&self, colour: &str) -> &Line {
        let s = self.series(colour);
        assert_eq!(s.len(), 1, "one data line of colour {colour}");
        s[0]
    }

    fn has_text(&self, t: &str) -> bool {
        self.texts.iter().any(|x| x == t)
    }

    /// The y axis's numeric tick labels as (screen y, value), top to bottom.
    fn y_tick_labels(&self) -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = self
            .right_aligned
            .iter()
            .filter_map(|(y, t)| t.replace('−', "-").parse().ok().map(|v| (*y, v)))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    }
}

/// Samples per series: every PLOT_EVERY-th of the 10 000 steps, and t = 0.
fn points_per_series() -> usize {
    experiments::run_config(PLOT_EVERY).steps() as usize / PLOT_EVERY + 1
}

fn check_figure(dir: &Path, input: &Input, fig: &Figure) -> Svg {
    let path = dir.join(format!("{}-{}.svg", input.id, fig.id));
    assert!(path.is_file(), "{} missing", path.display());
    let svg = read_svg(&path);
    let name = path.display();
    assert!(
        svg.texts.iter().any(|t| t.starts_with(fig.title)),
        "{name}: no title \"{}\" in {:?}",
        fig.title,
        svg.texts
    );
    assert!(
        svg.texts
            .iter()
            .any(|t| t.contains(input.title.to_lowercase().as_str())),
        "{name}: title lacks the input"
    );
    assert!(
        svg.has_text(fig.x.label),
        "{name}: no x label {}",
        fig.x.label
    );
    assert!(
        svg.has_text(fig.y.label),
        "{name}: no y label {}",
        fig.y.label
    );
    if fig.id == "steer" {
        // Regression: the steer figure's Kl series were labelled only "Kl = …", not as the rear angles.
        assert!(svg.texts.iter().any(|t| t.starts_with("rear δr")), "{name}: the Kl series are not named as the rear angles");
    }
    for case in &KL_CASES {
        assert!(
            svg.has_text(case.label),
            "{name}: no legend entry {}",
            case.label
        );
        let line = svg.line(case.colour);
        assert_eq!(
            line.points.len(),
            points_per_series(),
            "{name}: points of {}",
            case.label
        );
        // Inside the 820 × 520 picture.
        assert!(
            line.points
                .iter()
                .all(|&(x, y)| (0.0..=820.0).contains(&x) && (0.0..=520.0).contains(&y)),
            "{name}"
        );
    }
    match fig.reference {
        Some(r) => {
            assert!(svg.has_text(r.label), "{name}: no legend entry {}", r.label);
            assert_eq!(svg.line(REFERENCE_COLOUR).points.len(), points_per_series());
        }
        None => assert!(
            svg.series(REFERENCE_COLOUR).is_empty(),
            "{name}: a reference line it should not have"
        ),
    }
    // Time runs left to right over the whole run.
    if fig.x.channel == "t" {
        let p = &svg.line(KL_CASES[0].colour).points;
        assert!(
            p.windows(2).all(|w| w[1].0 >= w[0].0) && p[p.len() - 1].0 - p[0].0 > 600.0,
            "{name}: time axis"
        );
    }
    svg
}

/// The model's runs for `input` at 20 m/s (paper preset), as the CLI samples them.
fn model_runs(input: &Input) -> Vec<Vec<Sample>> {
    KL_CASES
        .iter()
        .map(|k| {
            let mut v = Vec::new();
            experiments::experiment_run(input, k.kl, 20.0, &Params::paper(), PLOT_EVERY, |s| {
                v.push(*s)
            })
            .expect("run");
            v
        })
        .collect()
}

/// Screen y is an affine function of the data, decreasing (rising up the screen) but for a
/// downward axis (the path's Y): check it on the three series.
fn check_screen_matches_data(svg: &Svg, fig: &Figure, runs: &[Vec<Sample>], what: &str) {
    for i in [100, 400, 1000] {
        let data: Vec<f64> = runs.iter().map(|r| fig.y.value(&r[i])).collect();
        let screen: Vec<f64> = KL_CASES
            .iter()
            .map(|k| svg.line(k.colour).points[i].1)
            .collect();
        let scale = (screen[0] - screen[2]) / (data[0] - data[2]);
        if fig.y.downward {
            assert!(scale > 0.0, "{what}: screen y must grow with the data (a downward axis)");
        } else {
            assert!(scale < 0.0, "{what}: screen y must fall as the data rises");
        }
        let predicted = screen[2] + scale * (data[1] - data[2]);
        assert!(
            (predicted - screen[1]).abs() <= 1.5,
            "{what} sample {i}: 2WS drawn at {} but the data puts it at {predicted}",
            screen[1]
        );
    }
}

#[test]
fn every_figure_of_every_input_with_index() {
    let dir = TempDir::new("all");
    figures(&dir, &[]);
    let mut expected: Vec<String> = vec!["index.html".into()];
    for input in &INPUTS {
        for fig in &FIGURES {
            check_figure(dir.path(), input, fig);
            expected.push(format!("{}-{}.svg", input.id, fig.id));
        }
    }
    let mut found: Vec<String> = std::fs::read_dir(dir.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name().into_string().expect("UTF-8"))
        .collect();
    found.sort();
    expected.sort();
    assert_eq!(found, expected, "exactly the figures and index.html");

    // The data: ramp yaw rate, Kl = −0.3 peaks highest (smallest screen y), +0.3 lowest.
    let ramp = Input::from_id("ramp").expect("ramp");
    let yaw = Figure::from_id("yaw-rate").expect("yaw-rate");
    let svg = read_svg(&dir.path().join("ramp-yaw-rate.svg"));
    let top = |colour: &str| {
        svg.line(colour)
            .points
            .iter()
            .map(|p| p.1)
            .fold(f64::INFINITY, f64::min)
    };
    let peaks = KL_CASES.map(|k| top(k.colour));
    assert!(
        peaks[0] < peaks[1] && peaks[1] < peaks[2],
        "ramp yaw-rate peaks on screen: {peaks:?}"
    );
    let runs = model_runs(ramp);
    check_screen_matches_data(&svg, yaw, &runs, "ramp-yaw-rate");
    // Roll: outward (below zero, i.e. larger screen y than at t = 0), most for Kl = −0.3.
    let roll = read_svg(&dir.path().join("ramp-roll.svg"));
    let start = roll.line(KL_CASES[0].colour).points[0].1;
    let lowest = KL_CASES.map(|k| {
        roll.line(k.colour)
            .points
            .iter()
            .map(|p| p.1)
            .fold(f64::NEG_INFINITY, f64::max)
    });
    assert!(
        lowest.iter().all(|&y| y > start + 50.0),
        "roll must go negative: {lowest:?} vs {start}"
    );
    assert!(
        lowest[0] > lowest[1] && lowest[1] > lowest[2],
        "roll most for Kl = −0.3: {lowest:?}"
    );
    check_screen_matches_data(
        &roll,
        Figure::from_id("roll").expect("roll"),
        &runs,
        "ramp-roll",
    );
    // Paths are seen from above, as in the live top view, Y (right of the heading) downwards:
    // the saw's lane change ends furthest right, lowest on screen, for Kl = −0.3 (the figure
    // once drew Y upwards, a mirror image in which a right turn looked like a left one).
    let saw = read_svg(&dir.path().join("saw-path.svg"));
    let ends = KL_CASES.map(|k| saw.line(k.colour).points.last().expect("points").1);
    assert!(
        ends[0] > ends[1] && ends[1] > ends[2],
        "saw lane offsets on screen: {ends:?}"
    );
    let saw_runs = model_runs(Input::from_id("saw").expect("saw"));
    check_screen_matches_data(&saw, Figure::from_id("path").expect("path"), &saw_runs, "saw-path");
    // The ramp's right turn: X to the right, Y down, so the path bends clockwise: its end lies
    // below its start on screen.
    let ramp_path = read_svg(&dir.path().join("ramp-path.svg"));
    for k in &KL_CASES {
        let p = &ramp_path.line(k.colour).points;
        assert!(p[p.len() - 1].1 > p[0].1 + 100.0, "ramp path of {}: {:?} → {:?}", k.label, p[0], p[p.len() - 1]);
    }
    // Its tick labels grow downwards: the lowest label on screen is the largest Y.
    let labels = ramp_path.y_tick_labels();
    assert!(labels.len() >= 3 && labels.windows(2).all(|w| w[1].1 > w[0].1), "ramp-path y ticks, top to bottom: {labels:?}");
    // Steering: the front angle (reference) is drawn above every rear angle once steered.
    let steer = read_svg(&dir.path().join("ramp-steer.svg"));
    let front = steer.line(REFERENCE_COLOUR).points[500].1;
    assert!(KL_CASES
        .iter()
        .all(|k| steer.line(k.colour).points[500].1 > front + 20.0));

    // index.html: every figure, its notes escaped, the settings and the caveat.
    let html = std::fs::read_to_string(dir.path().join("index.html")).expect("index.html");
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    let esc = |s: &str| {
        s.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
            .replace('\'', "&#39;")
    };
    for input in &INPUTS {
        assert!(html.contains(&format!("<section id=\"{}\">", input.id)));
        assert!(
            html.contains(&esc(input.note)),
            "index.html lacks the {} note",
            input.id
        );
        for fig in &FIGURES {
            assert!(html.contains(&format!("<img src=\"{}-{}.svg\"", input.id, fig.id)));
            let note = fig.note(input);
            assert!(
                html.contains(&esc(note.paper)) && html.contains(&esc(note.model)),
                "{} {}: notes missing",
                input.id,
                fig.id
            );
            if let Some(n) = note.paper_figure {
                assert!(html.contains(&format!("(paper Fig. {n})")));
            }
        }
    }
    assert!(
        html.contains("&quot;linear angular turning displacement&quot;")
            && !html.contains("\"linear angular")
    );
    assert!(!html.contains("Han & Dai") && html.contains("Han &amp; Dai"));
    assert!(html.contains("They apply to these figures."));
    // Regression: the notes sent the reader to "MODEL.md §6" and "§8", a file the page is shared
    // without (it goes to a course site or a colleague on its own).
    for needle in ["MODEL.md", "API.md", "`"] {
        assert!(!html.contains(needle), "index.html cites {needle}");
    }
    for k in &KL_CASES {
        assert!(html.contains(k.colour) && html.contains(&esc(k.label)));
    }
}

#[test]
fn the_ramp_path_is_drawn_at_one_scale_so_its_turns_are_round() {
    // Regression: 3.6 px per metre along X against 3.34 across, the turning circles 8 % oval.
    let dir = TempDir::new("path");
    figures(&dir, &["--input", "ramp", "--format", "svg"]);
    let ramp = Input::from_id("ramp").expect("ramp");
    let path = FIGURES.iter().find(|f| f.id == "path").expect("the path figure");
    let svg = read_svg(&dir.path().join("ramp-path.svg"));
    let runs = model_runs(ramp);
    for (k, run) in KL_CASES.iter().zip(&runs) {
        let line = svg.line(k.colour);
        let (a, b) = (300, run.len() - 1);
        let px_per_m = |screen: fn(&(f64, f64)) -> f64, axis: &fourws_core::experiments::Axis| {
            ((screen(&line.points[b]) - screen(&line.points[a])) / (axis.value(&run[b]) - axis.value(&run[a]))).abs()
        };
        let (sx, sy) = (px_per_m(|p| p.0, &path.x), px_per_m(|p| p.1, &path.y));
        assert!((sx / sy - 1.0).abs() < 0.02, "{}: {sx} px/m along X, {sy} across", k.label);
    }
}

#[test]
fn one_input_other_speed_and_vehicle() {
    let dir = TempDir::new("saw");
    figures(
        &dir,
        &[
            "--input", "saw", "--speed", "30", "--preset", "damped", "--format", "svg",
        ],
    );
    let saw = Input::from_id("saw").expect("saw");
    for fig in &FIGURES {
        let svg = check_figure(dir.path(), saw, fig);
        assert!(
            svg.texts
                .iter()
                .any(|t| t.contains("at 30 m/s, damped vehicle")),
            "{}: caption",
            fig.id
        );
    }
    let files = std::fs::read_dir(dir.path()).expect("dir").count();
    assert_eq!(files, FIGURES.len() + 1);
    let html = std::fs::read_to_string(dir.path().join("index.html")).expect("index.html");
    assert!(html.contains("<section id=\"saw\">") && !html.contains("<section id=\"ramp\">"));
    assert!(
        html.contains("the damped preset at 30 m/s, where they were not checked (with damping,"),
        "caveat"
    );
}

#[test]
fn an_undamped_change_is_named_without_the_damping_caveat() {
    // Regression: any change to the paper car was reported as "with damping".
    let dir = TempDir::new("set");
    figures(&dir, &["--input", "ramp", "--set", "h_m=0.3", "--format", "svg"]);
    let html = std::fs::read_to_string(dir.path().join("index.html")).expect("index.html");
    assert!(html.contains("the vehicle paper + --set h_m=0.3 at 20 m/s, where they were not checked: read"), "caveat");
    assert!(!html.contains("with damping"));
}

#[test]
fn a_modified_car_and_the_laws_chosen_are_named_in_the_captions_and_the_index() {
    // Regression: every caption said "paper vehicle" for a 1300 kg car, the index said
    // "preset paper", and --tyre or --aero were named nowhere.
    let dir = TempDir::new("modified");
    figures(&dir, &["--input", "ramp", "--set", "mass_sprung_kg=1300", "--tyre", "saturate", "--format", "svg"]);
    let ramp = Input::from_id("ramp").expect("ramp");
    for fig in &FIGURES {
        let svg = check_figure(dir.path(), ramp, fig);
        assert!(svg.texts.iter().any(|t| t.ends_with("at 20 m/s, paper vehicle, modified")), "{}: caption {:?}", fig.id, svg.texts);
    }
    let html = std::fs::read_to_string(dir.path().join("index.html")).expect("index.html");
    assert!(html.contains("RK4 at 1 ms; vehicle paper + --set mass_sprung_kg=1300 + --tyre saturate."), "header");
    assert!(html.contains("these figures use the vehicle paper + --set mass_sprung_kg=1300 + --tyre saturate at 20 m/s"), "caveat");
    // The damped preset as it is keeps its plain name.
    let dir = TempDir::new("damped-as-is");
    figures(&dir, &["--input", "ramp", "--preset", "damped", "--format", "svg"]);
    let html = std::fs::read_to_string(dir.path().join("index.html")).expect("index.html");
    assert!(html.contains("RK4 at 1 ms; vehicle damped."), "header");
}

/// A command that must fail with `status` and one line on stderr containing each of `needles`.
fn fails(args: &[&str], status: i32, needles: &[&str]) {
    let o = fourws(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(status), "fourws {args:?}: {err}");
    assert_eq!(
        err.lines().count(),
        1,
        "fourws {args:?}: one line expected: {err}"
    );
    assert!(err.starts_with("error: "), "{err}");
    for n in needles {
        assert!(err.contains(n), "fourws {args:?}: \"{n}\" not in {err}");
    }
    assert!(o.stdout.is_empty());
}

#[test]
fn bad_options_name_the_option() {
    let dir = TempDir::new("bad");
    let d = dir.str();
    fails(&["figures"], 2, &["--out"]);
    fails(
        &["figures", "--out", d, "--input", "zigzag"],
        2,
        &["--input", "zigzag", "ramp, saw, halfsaw, all"],
    );
    fails(
        &["figures", "--out", d, "--speed", "100"],
        2,
        &["--speed", "100", "[0, 60]"],
    );
    // Regression: --speed 0 wrote 30 figures of a car standing still.
    fails(
        &["figures", "--out", d, "--speed", "0"],
        2,
        &["--speed 0", "would not move"],
    );
    fails(
        &["figures", "--out", d, "--speed", "fast"],
        2,
        &["--speed", "not a number"],
    );
    fails(
        &["figures", "--out", d, "--format", "png"],
        2,
        &["--format", "svg"],
    );
    fails(
        &["figures", "--out", d, "--preset", "sporty"],
        2,
        &["--preset", "sporty"],
    );
    fails(
        &["figures", "--out", d, "--params", "/no/such/file.json"],
        2,
        &["--params", "no such file"],
    );
    fails(
        &["figures", "--out", d, "--kl", "0.3"],
        2,
        &["--kl", "fourws figures"],
    );
    fails(&["figures", "--out"], 2, &["--out"]);
    assert_eq!(
        std::fs::read_dir(dir.path()).expect("dir").count(),
        0,
        "nothing written on a usage error"
    );
}

#[test]
fn out_dash_is_refused_rather_than_made_a_directory_named_dash() {
    let dir = TempDir::new("dash");
    let o = Command::new(env!("CARGO_BIN_EXE_fourws"))
        .args(["figures", "--out", "-", "--input", "ramp"])
        .current_dir(dir.path())
        .output()
        .expect("the binary runs");
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: ") && err.contains("--out -") && err.contains("directory"), "{err}");
    assert!(o.stdout.is_empty());
    assert_eq!(std::fs::read_dir(dir.path()).expect("dir").count(), 0, "nothing written");
}

#[test]
fn an_unwritable_out_directory_fails_with_status_1() {
    let dir = TempDir::new("unwritable");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "not a directory").expect("file");
    let inside = file.join("figures");
    let inside = inside.to_str().expect("UTF-8");
    fails(
        &["figures", "--out", inside, "--input", "ramp"],
        1,
        &["--out", inside, "cannot create the directory"],
    );
    let f = file.to_str().expect("UTF-8");
    fails(
        &["figures", "--out", f, "--input", "ramp"],
        1,
        &["--out", f],
    );
}

#[test]
fn help_lists_the_command_and_its_options() {
    let top = fourws(&["--help"]);
    let text = String::from_utf8(top.stdout).expect("UTF-8");
    assert!(
        top.status.success() && text.contains("figures") && text.contains("fourws figures --out")
    );
    for args in [&["help", "figures"][..], &["figures", "--help"][..]] {
        let o = fourws(args);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = String::from_utf8(o.stdout).expect("UTF-8");
        for flag in [
            "--out", "--input", "--speed", "--preset", "--params", "--format",
        ] {
            assert!(text.contains(flag), "help lacks {flag}");
        }
        assert!(text.contains("index.html"));
    }
}
