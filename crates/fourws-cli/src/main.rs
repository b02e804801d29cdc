//! `fourws`: the command line of the fourws four-wheel-steering model.
//!
//! `fourws simulate` runs a scenario and streams CSV or JSON, `fourws figures` draws the
//! paper's 2WS/4WS comparison as SVG figures with notes, `fourws steady` solves for a
//! steady turn, `fourws params` prints the parameters, `fourws scenarios` and
//! `fourws channels` list what can be run and what comes out. The physics is all
//! `fourws_core`; this crate parses options by hand so that every mistake is one line on
//! stderr naming the option and what it accepts (exit status 2), a failed run is one line
//! naming the time (exit status 1), and a closed output pipe ends quietly (exit status 0).

mod args;
mod core_errors;
mod failure;
mod figures;
mod help;
mod listings;
mod numfmt;
mod output;
mod params_cmd;
mod scenario_settings;
mod simulate;
mod steady_cmd;
mod tables;
mod vehicle;

use failure::{usage, Failure};
use std::process::ExitCode;

/// The commands, for dispatch and "did you mean".
const COMMANDS: [&str; 8] = [
    "simulate",
    "figures",
    "steady",
    "params",
    "scenarios",
    "channels",
    "version",
    "help",
];

fn main() -> ExitCode {
    // Safety net: a bug must still end in one line, never a panic dump.
    std::panic::set_hook(Box::new(|info| {
        use std::io::Write;
        let message = info.to_string().replace('\n', " ");
        let _ = writeln!(
            std::io::stderr().lock(),
            "error: internal error (please report): {message}"
        );
    }));
    let status = match arguments().and_then(|argv| dispatch(&argv)) {
        Ok(()) => 0,
        Err(f) => f.report(),
    };
    ExitCode::from(status)
}

/// The arguments after the program name, which must be UTF-8.
fn arguments() -> Result<Vec<String>, Failure> {
    std::env::args_os()
        .skip(1)
        .enumerate()
        .map(|(i, a)| {
            a.into_string().map_err(|a| {
                usage(format!(
                    "argument {} ({}) is not valid UTF-8",
                    i + 1,
                    a.to_string_lossy()
                ))
            })
        })
        .collect()
}

fn dispatch(argv: &[String]) -> Result<(), Failure> {
    let Some((command, rest)) = argv.split_first() else {
        return Err(usage(format!(
            "no command given; commands: {} (see fourws --help)",
            COMMANDS.join(", ")
        )));
    };
    match command.as_str() {
        "simulate" => simulate::command(rest),
        "figures" => figures::command(rest),
        "steady" => steady_cmd::command(rest),
        "params" => params_cmd::command(rest),
        "scenarios" => listings::scenarios(rest),
        "channels" => listings::channels(rest),
        "help" | "--help" | "-h" => help_command(rest),
        "--version" | "-V" | "version" => {
            no_more_arguments(command, rest)?;
            output::print(&format!("fourws {}\n", env!("CARGO_PKG_VERSION")))
        }
        other => Err(unknown_command(other)),
    }
}

fn no_more_arguments(command: &str, rest: &[String]) -> Result<(), Failure> {
    match rest.first() {
        Some(extra) => Err(usage(format!(
            "unexpected argument \"{extra}\" after {command}"
        ))),
        None => Ok(()),
    }
}

/// `fourws help [COMMAND]`.
fn help_command(rest: &[String]) -> Result<(), Failure> {
    match rest {
        [] => output::print(&help::top_level()),
        [c] => {
            let flags = match c.as_str() {
                "simulate" => simulate::flags(),
                "figures" => figures::flags(),
                "steady" => steady_cmd::flags(),
                "params" => params_cmd::flags(),
                "scenarios" | "channels" => Vec::new(),
                "help" => return output::print(&help::top_level()),
                "version" => {
                    return output::print(
                        "fourws version — print the version and exit\n\nUsage: fourws version   (also: fourws --version, fourws -V)\n",
                    )
                }
                other => return Err(unknown_command(other)),
            };
            output::print(&help::command_help(c, &flags))
        }
        [_, extra, ..] => Err(usage(format!(
            "unexpected argument \"{extra}\" after help COMMAND"
        ))),
    }
}

fn unknown_command(name: &str) -> Failure {
    let hint = COMMANDS
        .iter()
        .map(|c| (args::edit_distance(name, c), *c))
        .filter(|(d, _)| *d <= 3)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| format!("; did you mean {c}?"))
        .unwrap_or_default();
    let shown = if name.starts_with('-') {
        format!("option {name}")
    } else {
        format!("command \"{name}\"")
    };
    usage(format!(
        "unknown {shown}{hint} (commands: {}; see fourws --help)",
        COMMANDS.join(", ")
    ))
}
