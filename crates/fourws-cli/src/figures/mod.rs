//! `fourws figures`: the paper's section-6 experiments ("compare 2WS and 4WS") as SVG figures
//! with their notes, and an `index.html` that shows them.
//!
//! What is run and drawn — inputs, Kl values, channels, units, labels, colours, notes — is
//! `fourws_core::experiments`, the same definition the page uses. This module runs each input
//! for the three Kl values (`experiments::experiment_run`, every `PLOT_EVERY`-th 1 ms sample),
//! draws each figure with plotters' SVG backend ([`plot`]) and writes the page ([`page`]).

mod page;
mod plot;

use crate::args::{self, Flag};
use crate::core_errors::input_error;
use crate::failure::{usage, Failure};
use crate::numfmt::{range, sig};
use crate::simulate::DEFAULT_SPEED_M_S;
use crate::vehicle::{self, Vehicle};
use crate::{help, output};
use fourws_core::experiments::{self, Input, FIGURES, INPUTS, KL_CASES, PLOT_EVERY};
use fourws_core::inputs::SPEED_MAX_M_S;
use fourws_core::Sample;
use std::path::{Path, PathBuf};

/// `--input all`.
const ALL: &str = "all";

/// The options of `fourws figures`.
pub fn flags() -> Vec<Flag> {
    let names: Vec<&str> = INPUTS.iter().map(|i| i.id).chain([ALL]).collect();
    let mut f = vec![
        Flag::new("Experiment", "--input", "NAME", "steering input of the paper's section 6: ramp (§6.1, Figs 7–15), saw (§6.2, Figs 16–19), halfsaw (§6.2, Figs 20–23), or all three; each is run with Kl = −0.3, 0 and +0.3 in hold mode, A = 2°, 10 s, RK4 at 1 ms")
            .allowed(format!("one of {}", names.join(", ")))
            .default(ALL),
        Flag::new("Experiment", "--speed", "U", "forward speed, held constant, m/s; the notes were checked at 10, 20 and 30 m/s (their numbers at 20 m/s)")
            .allowed(format!("a number in {}, not 0", range(0.0, SPEED_MAX_M_S)))
            .default(sig(DEFAULT_SPEED_M_S, 6)),
    ];
    f.extend(vehicle::flags_without_engine());
    f.push(
        Flag::new("Output", "--out", "DIR", "directory for the figures (INPUT-FIGURE.svg, e.g. ramp-yaw-rate.svg) and index.html, which shows them with their notes; created if missing, files in it overwritten")
            .allowed("a directory path (required)"),
    );
    f.push(
        Flag::new("Output", "--format", "FMT", "image format of the figures")
            .allowed("svg")
            .default("svg"),
    );
    f
}

/// One input's three runs, in [`KL_CASES`] order.
pub struct InputRuns {
    /// The input.
    pub input: &'static Input,
    /// Every `PLOT_EVERY`-th sample of each Kl run.
    pub runs: Vec<Vec<Sample>>,
}

/// What the figures were made with (shown on the page and in the captions).
pub struct Settings {
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The parameters are exactly the `paper` preset's.
    pub paper_params: bool,
}

/// `fourws figures ARGS`.
pub fn command(argv: &[String]) -> Result<(), Failure> {
    let args = args::parse("figures", argv, flags())?;
    if args.help {
        return output::print(&help::command_help("figures", args.flags()));
    }
    let mut choices: Vec<(&str, Option<&'static Input>)> =
        INPUTS.iter().map(|i| (i.id, Some(i))).collect();
    choices.push((ALL, None));
    let selected: Vec<&'static Input> = match args.choice("--input", &choices)? {
        Some(Some(one)) => vec![one],
        _ => INPUTS.iter().collect(),
    };
    let speed = args
        .number_in("--speed", 0.0, SPEED_MAX_M_S)?
        .unwrap_or(DEFAULT_SPEED_M_S);
    if speed == 0.0 {
        return Err(usage(
            "--speed 0: the car would not move, and every figure would be empty; give a speed above 0 m/s (the notes were checked at 10, 20 and 30 m/s)",
        ));
    }
    args.choice("--format", &[("svg", ())])?;
    let vehicle = vehicle::build(&args)?;
    vehicle.engine_law_only_with(&args, false, "fourws simulate --mode throttle or track: the paper's runs hold their speed, so no engine torque law acts")?;
    let Some(out) = args.text("--out") else {
        return Err(usage(
            "--out DIR is required: the directory to write the figures and index.html to",
        ));
    };
    // `-` means standard output elsewhere in the CLI; a directory named "-" would surprise.
    if out == "-" {
        return Err(usage(
            "--out -: figures writes a directory (the SVG figures and index.html), not one stream to standard output; give a directory path",
        ));
    }
    let dir = PathBuf::from(out);
    std::fs::create_dir_all(&dir).map_err(|e| {
        Failure::Run(format!(
            "--out {out}: cannot create the directory: {}",
            crate::tables::io_reason(&e)
        ))
    })?;

    let paper_params = vehicle.params == fourws_core::Params::paper();
    let settings = Settings {
        speed_m_s: speed,
        vehicle,
        paper_params,
    };
    let mut all = Vec::new();
    for input in selected {
        let mut runs = Vec::new();
        for case in &KL_CASES {
            let mut samples = Vec::with_capacity(
                experiments::run_config(PLOT_EVERY).steps() as usize / PLOT_EVERY + 2,
            );
            experiments::experiment_run(
                input,
                case.kl,
                speed,
                &settings.vehicle.params,
                PLOT_EVERY,
                |s| samples.push(*s),
            )
            .map_err(|e| match input_error(&args, e) {
                Failure::Run(m) => {
                    Failure::Run(format!("the {} run with Kl = {}: {m}", input.id, case.kl))
                }
                other => other,
            })?;
            runs.push(samples);
        }
        all.push(InputRuns { input, runs });
    }

    let mut written = 0;
    for r in &all {
        for fig in &FIGURES {
            let svg = plot::render(fig, r, &settings).map_err(|e| {
                Failure::Run(format!("cannot draw {}: {e}", file_name(r.input, fig.id)))
            })?;
            write(&dir, out, &file_name(r.input, fig.id), &svg)?;
            written += 1;
        }
    }
    write(&dir, out, "index.html", &page::html(&all, &settings))?;
    output::print(&format!(
        "{}: {written} figures ({}) at {} m/s, and index.html\n",
        dir.display(),
        all.iter()
            .map(|r| r.input.id)
            .collect::<Vec<_>>()
            .join(", "),
        sig(speed, 6)
    ))
}

/// `INPUT-FIGURE.svg`.
pub fn file_name(input: &Input, figure_id: &str) -> String {
    format!("{}-{figure_id}.svg", input.id)
}

fn write(dir: &Path, out: &str, name: &str, text: &str) -> Result<(), Failure> {
    std::fs::write(dir.join(name), text).map_err(|e| {
        Failure::Run(format!(
            "--out {out}: cannot write {name}: {}",
            crate::tables::io_reason(&e)
        ))
    })
}
