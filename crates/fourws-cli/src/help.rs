//! Usage texts. The option lists are rendered from the same [`Flag`] tables the parser uses,
//! so every option, its accepted values and its default are listed exactly as parsed.

use crate::args::Flag;

/// Width the help text wraps at.
const WIDTH: usize = 100;
/// Column where option descriptions start.
const INDENT: usize = 28;

/// `fourws --help`.
pub fn top_level() -> String {
    format!(
        "fourws {version} — four-wheel-steering vehicle dynamics: the non-linear model of Han & Dai (2008)

Usage: fourws <command> [options]

Commands:
  simulate     run a steering scenario with the full model; every channel as CSV or JSON
  figures      draw the paper's section-6 experiments (2WS vs 4WS: ramp, saw, half-saw at Kl −0.3,
               0, +0.3) as SVG figures, with an index.html of what the paper and the model show
  steady       solve for the steady turn at constant speed and steer
  params       print the vehicle parameters as JSON (the input of --params) or as a table
  scenarios    list the steering scenarios, longitudinal modes and their defaults
  channels     list the output columns with units and meaning
  version      print the version (also: fourws --version)
  help [CMD]   print this help, or the help of a command (also: fourws CMD --help)

Options:
  -h, --help     print help
  -V, --version  print the version

Examples:
  fourws simulate > ramp.csv                               # MODEL.md §6 ramp, 2°, 20 m/s, Kl 0, 10 s
  fourws simulate --input saw --kl 0.3 --speed 30 --every 10 --out saw.csv
  fourws simulate --kl-schedule zero_sideslip --speed 10 --format json --out zs.json
  fourws simulate --speed 0 --mode throttle --throttle 0.3 --input none --duration 20
  fourws figures --out figures                             # 30 SVG figures and figures/index.html
  fourws steady --kl -0.3 --speed 20 --amplitude-deg 2
  fourws params --preset damped > car.json                 # edit, then --params car.json

Conventions: SI units; angles in degrees on the command line, radians in the output; body axes
x forward, y right, z down (SAE); positive steer, yaw rate r and ay mean a right turn.
Exit status: 0 success; 1 the run failed (state became non-finite, RK4's step became unstable
at a speed the run reached, no steady turn found, output not writable); 2 bad command line or
input file (including an RK4 --dt past its stability limit for the car). Errors are one line
on stderr; a run that leaves a car's range adds a warning line for each thing it did.
",
        version = env!("CARGO_PKG_VERSION")
    )
}

/// One command's summary line, usage and examples.
fn about(command: &str) -> (&'static str, &'static str, &'static str) {
    match command {
        "simulate" => (
            "run a steering scenario with the full non-linear model (MODEL.md §2–§7) and stream every \
             channel, one row per sample, as CSV (default) or JSON. Starts driving straight ahead at \
             --speed with all other states 0.",
            "fourws simulate [options]",
            "  fourws simulate > ramp.csv
  fourws simulate --input saw --kl -0.3 --speed 10 --every 10
  fourws simulate --input sine --frequency 1 --amplitude-deg 1 --duration 5 --format json
  fourws simulate --input table --table steer.csv --kl-schedule zero_sideslip
  fourws simulate --mode throttle --throttle 0 --input none              # coast-down, MODEL.md §8 (f)
  fourws simulate --mode brake --brake-torque 1000 --input none --duration 5
  fourws simulate --speed 0 --mode throttle --throttle 0.3 --input none  # drive off from rest
  fourws simulate --method dopri5 --rtol 1e-10 --atol 1e-10 --dt 0.01    # reference run
  fourws simulate --preset damped --set mass_sprung_kg=1300 --tyre saturate --out run.csv",
        ),
        "figures" => (
            "run the paper's section-6 experiments and draw them: each steering input (ramp, saw, \
             halfsaw; A = 2°, hold mode, 10 s, RK4 at 1 ms) with the rear wheels at Kl = −0.3 \
             (negative phase), 0 (2WS) and +0.3 (positive phase). Writes one SVG per input and \
             figure into --out DIR (steering input, path, lateral velocity, yaw rate, roll, pitch, \
             the phase portraits r–ψ, p–φ and q–θ, lateral acceleration: e.g. ramp-yaw-rate.svg) \
             and DIR/index.html, which shows them with what the paper reports and what the model \
             shows, including where the two differ. The experiments, labels, colours and notes \
             are fourws_core::experiments, the same as the page's. Fails (exit status 1) when DIR \
             cannot be created or written.",
            "fourws figures --out DIR [options]",
            "  fourws figures --out figures
  fourws figures --out figures --input saw --speed 30
  fourws figures --out damped --preset damped
  fourws figures --out mine --params car.json",
        ),
        "steady" => (
            "solve for the steady turn of the full model in hold mode: Newton's method on \
             v̇ = ṙ = ṗ = q̇ = 0 over (v, r, φ, θ) with u fixed and p = q = 0, started from the \
             extended linear limit (MODEL.md §8 c2). Prints yaw rate, turning radius, lateral \
             acceleration, sideslip, roll, pitch and drive torque, how they were found, and the \
             linear bicycle model's yaw rate for comparison. A stable turn agrees with `fourws \
             simulate` (ramp, r at 10 s) to well under 1 %; an unstable one (a disturbance of it \
             grows, so no run settles there: a car past its critical speed) is printed with a \
             warning, and `unstable: true` in the JSON. Fails (exit status 1) when Newton does not \
             converge or ends at an implausible turn (|roll| or |pitch| above 0.5 rad, |v| above u).",
            "fourws steady [options]",
            "  fourws steady
  fourws steady --kl -0.3 --speed 20 --amplitude-deg 2
  fourws steady --kl-schedule zero_sideslip --speed 10 --format json",
        ),
        "params" => (
            "print every vehicle parameter: as pretty JSON (default), which --params reads back \
             exactly, or as a table with units, allowed ranges, the paper's symbols and meaning.",
            "fourws params [options]",
            "  fourws params > paper.json
  fourws params --preset damped --format text
  fourws params --params car.json --set krsf=0.5 > car2.json",
        ),
        "scenarios" => (
            "list the steering scenarios with their settings and defaults, the longitudinal modes \
             and the rear-steer laws.",
            "fourws scenarios",
            "  fourws scenarios",
        ),
        "channels" => (
            "list the columns of `fourws simulate` in order, with unit and meaning.",
            "fourws channels",
            "  fourws channels",
        ),
        _ => ("", "", ""),
    }
}

/// The help of one command, its options grouped as in `flags`.
pub fn command_help(command: &str, flags: &[Flag]) -> String {
    let (summary, usage, examples) = about(command);
    let mut s = String::new();
    s.push_str(&wrap(&format!("fourws {command} — {summary}"), 0, 0));
    s.push_str(&format!("\nUsage: {usage}\n"));
    let mut groups: Vec<&str> = Vec::new();
    let flags: Vec<&Flag> = flags.iter().filter(|f| !f.hidden).collect();
    for f in &flags {
        if !groups.contains(&f.group) {
            groups.push(f.group);
        }
    }
    for g in groups {
        s.push_str(&format!("\n{g}:\n"));
        for f in flags.iter().filter(|f| f.group == g) {
            let head = format!("  {} {}", f.name, f.metavar);
            let mut tail = Vec::new();
            if !f.allowed.is_empty() {
                tail.push(format!("values: {}", f.allowed));
            }
            if !f.default.is_empty() {
                tail.push(format!("default: {}", f.default));
            }
            let wrapped = wrap(&f.help, INDENT, INDENT);
            if head.chars().count() + 2 <= INDENT {
                s.push_str(&head);
                s.push_str(&" ".repeat(INDENT - head.chars().count()));
                s.push_str(wrapped.trim_start());
            } else {
                s.push_str(&head);
                s.push('\n');
                s.push_str(&wrapped);
            }
            if !tail.is_empty() {
                s.push_str(&wrap(&tail.join("; "), INDENT, INDENT + 2));
            }
        }
    }
    s.push_str(&format!(
        "\nOther:\n  -h, --help{}print this help\n",
        " ".repeat(INDENT - 12)
    ));
    if !flags.is_empty() {
        s.push('\n');
        let mut note = String::from("Values go as `--name VALUE` or `--name=VALUE`; each option at most once unless repeatable.");
        if command == "simulate" {
            note.push_str(" A setting that has no effect with the other options (e.g. --period with --input ramp) is an error, not silently ignored.");
        }
        s.push_str(&wrap(&note, 0, 0));
    }
    s.push_str(&format!("\nExamples:\n{examples}\n"));
    s
}

/// Word-wraps `text` to [`WIDTH`], the first line indented by `first`, the rest by `rest`.
pub fn wrap(text: &str, first: usize, rest: usize) -> String {
    let mut out = String::new();
    let mut line = " ".repeat(first);
    let mut len = first;
    let mut empty = true;
    for word in text.split_whitespace() {
        let w = word.chars().count();
        if !empty && len + 1 + w > WIDTH {
            out.push_str(&line);
            out.push('\n');
            line = " ".repeat(rest);
            len = rest;
            empty = true;
        }
        if !empty {
            line.push(' ');
            len += 1;
        }
        line.push_str(word);
        len += w;
        empty = false;
    }
    out.push_str(&line);
    out.push('\n');
    out
}
